//! `matrix-drift`: a rotation matrix has 9 numbers for 3 degrees of freedom, and spinning it by
//! adding its derivative each frame (`R += dt [ω]× R`) makes it scale and shear (slide
//! "Rotation Matrix": "drifting matrices is very bad", Gram–Schmidt, "difficult to interpolate
//! between matrices"). Three parts: the drift itself (f32 beside f64, with live plots of
//! `‖RᵀR − I‖` and `det R`), four repairs of the same drifted matrix that disagree, and the
//! element-wise lerp between two rotation matrices.

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, DriftSample, OrthoMethod};
use crate::render::draw::Stroke;
use crate::render::mesh::MeshId;
use crate::render::{Color, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{
    format_number, format_number_sci, format_quat_spec, ortho_method_from_name, ortho_method_name, parse_number,
    parse_rotation,
};
use crate::ui::plot::{Curve, LineStyle, Plot};
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fit_size;
use crate::ui::widgets::slider;
use crate::ui::widgets::{KeyField, fmt_num, key_editor};
use crate::ui::{Theme, View};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DMat3, DMat4, DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "matrix-drift",
    title: "Rotation matrices drift",
    tab: "Matrix drift",
    slides: "Rotation Matrix (drift, Gram–Schmidt, interpolation)",
    caption: "Spinning a matrix by adding its derivative, R += dt [ω]× R, is a forward-Euler step: each \
              step multiplies R by I + dt [ω]×, which is not a rotation: it stretches everything \
              perpendicular to ω by √(1 + dt²|ω|²), so det R grows as (1 + dt²|ω|²)^n and the object \
              scales and shears. That drift is the method, not rounding: f32 (left) and f64 (right) \
              drift alike with big steps. Only with tiny steps does f32's rounding take over. \
              Gram–Schmidt (columns or rows), polar decomposition and a trip through a quaternion each \
              repair the matrix, into different rotations. Lerping two rotation matrices entry by entry \
              gives a matrix that is no rotation either.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<MatrixDrift>] = &[
    Key {
        name: "part",
        read: |s, v, _| state::set(&mut s.part, Part::from_name(state::choice(v, &Part::NAMES)?)),
        write: |s| Some(s.part.name().to_owned()),
    },
    Key {
        name: "axis",
        read: |s, v, _| state::set(&mut s.axis, parse_vec3(v, "axis").map_err(|e| e.to_string())?),
        write: |s| s.drifting().then(|| format_vec3(s.axis)),
    },
    Key {
        name: "rate",
        read: |s, v, _| state::set(&mut s.rate_deg, state::f64_in(v, RATE_RANGE)?),
        write: |s| s.drifting().then(|| format_number(s.rate_deg)),
    },
    Key {
        name: "dt",
        read: |s, v, _| state::set(&mut s.dt, state::f64_in(v, DT_RANGE)?),
        write: |s| s.drifting().then(|| format_number(s.dt)),
    },
    Key {
        name: "spf",
        read: |s, v, _| state::set(&mut s.spf, state::usize_in(v, 1..=SPF_MAX)?),
        write: |s| s.drifting().then(|| s.spf.to_string()),
    },
    Key {
        name: "steps",
        read: |s, v, _| state::set(&mut s.steps, state::usize_in(v, 0..=STEPS_MAX)?),
        write: |s| s.drifting().then(|| s.steps.to_string()),
    },
    Key {
        name: "fix",
        read: |s, v, _| {
            let mut fix = [false; 4];
            if v != "none" {
                for name in v.split(',') {
                    let i = ortho_method_from_name(name.trim())
                        .and_then(|m| METHODS.iter().position(|x| *x == m))
                        .ok_or("expected none or a comma list of gram-schmidt, gram-schmidt-rows, polar, quaternion")?;
                    fix[i] = true;
                }
            }
            state::set(&mut s.fix, fix)
        },
        write: |s| {
            let names: Vec<&str> =
                METHODS.iter().zip(s.fix).filter(|(_, on)| *on).map(|(m, _)| ortho_method_name(*m)).collect();
            (s.part == Part::Repair).then(|| if names.is_empty() { "none".to_owned() } else { names.join(",") })
        },
    },
    // The integration plays; a lerp does not.
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)? && s.part != Part::Lerp),
        write: |s| state::write_flag(s.drifting() && s.playing),
    },
    Key {
        name: "from",
        read: |s, v, w| state::set(&mut s.from, math::to_canonical(state::rotation(v, w)?)),
        write: |s| (s.part == Part::Lerp).then(|| format_quat_spec(s.from)),
    },
    Key {
        name: "to",
        read: |s, v, w| state::set(&mut s.to, math::to_canonical(state::rotation(v, w)?)),
        write: |s| (s.part == Part::Lerp).then(|| format_quat_spec(s.to)),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| (s.part == Part::Lerp).then(|| format_number(s.t)),
    },
];

/// Which of the slide's three points is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    /// f32 and f64 drifting side by side, plots below.
    Drift,
    /// The drifted f64 matrix and four repairs of it.
    Repair,
    /// Element-wise lerp between two rotation matrices.
    Lerp,
}

/// The parts in lecture order (the presenter's steps).
const PARTS: [Part; 3] = [Part::Drift, Part::Repair, Part::Lerp];

impl Part {
    const NAMES: [&'static str; 3] = ["drift", "repair", "lerp"];

    fn name(self) -> &'static str {
        match self {
            Part::Drift => "drift",
            Part::Repair => "repair",
            Part::Lerp => "lerp",
        }
    }

    fn from_name(s: &str) -> Part {
        match s {
            "repair" => Part::Repair,
            "lerp" => Part::Lerp,
            _ => Part::Drift,
        }
    }
}

/// The repairs, in table order.
pub(crate) const METHODS: [OrthoMethod; 4] =
    [OrthoMethod::GramSchmidtColumns, OrthoMethod::GramSchmidtRows, OrthoMethod::Polar, OrthoMethod::ViaQuat];
/// Short names for the table and labels.
const SHORT: [&str; 4] = ["GS col", "GS row", "polar", "quat"];
const LONG: [&str; 4] = ["Gram–Schmidt, columns", "Gram–Schmidt, rows", "Polar decomposition", "Via a quaternion"];

const DEFAULT_AXIS: DVec3 = DVec3::new(0.4, 1.0, 0.25);
const DEFAULT_RATE_DEG: f64 = 90.0;
const DEFAULT_DT: f64 = 0.05;
const DEFAULT_SPF: usize = 1;
const DEFAULT_STEPS: usize = 80;
const DT_RANGE: std::ops::RangeInclusive<f64> = 1e-7..=0.5;
const RATE_RANGE: std::ops::RangeInclusive<f64> = -720.0..=720.0;
const SPF_MAX: usize = 100_000;
const STEPS_MAX: usize = 2_000_000;
/// The integration stops when a column of R grows past this length (keeps the picture sane).
const GROWTH_LIMIT: f64 = 2.5;
/// Plot points kept (the stride doubles when exceeded).
const MAX_SAMPLES: usize = 1024;
/// Object scale in the views (the airplane is about 2 long).
const OBJECT_SCALE: f64 = 0.62;

fn default_from() -> DQuat {
    math::quat_from_euler_deg(math::EulerSeq::from_name("xyz").unwrap_or(math::EulerSeq::ALL[0]), [-20.0, 10.0, 0.0])
}

/// 110° from [`default_from`] about an axis oblique to the body, so the lerp shears visibly.
fn default_to() -> DQuat {
    let turn = math::quat_from_axis_angle(DVec3::new(0.2, 1.0, 0.6), 110f64.to_radians()).unwrap_or(DQuat::IDENTITY);
    math::to_canonical(default_from() * turn)
}

/// The integration so far: both precisions from `R = I`, plus plot samples.
pub(crate) type Sim = math::DriftIntegrator;

fn new_sim(omega: DVec3, dt: f64) -> Sim {
    Sim::new(omega, dt, GROWTH_LIMIT, MAX_SAMPLES)
}

/// Each repair of `m`, in [`METHODS`] order (`None` where a method fails).
pub(crate) fn repairs(m: DMat3) -> [Option<DMat3>; 4] {
    METHODS.map(|method| math::orthonormalize(m, method))
}

/// Rotation angle (radians) between two rotation matrices.
pub(crate) fn matrix_angle(a: DMat3, b: DMat3) -> f64 {
    math::quat_angle_between(math::quat_from_matrix(a), math::quat_from_matrix(b))
}

/// The table the scene prints: `[i][j]` = degrees between repair `i` and repair `j`
/// (`j = 4`: the exact rotation). `None` where a repair failed.
pub(crate) fn angle_table(fixed: &[Option<DMat3>; 4], exact: DMat3) -> [[Option<f64>; 5]; 4] {
    let mut t = [[None; 5]; 4];
    for i in 0..4 {
        for j in 0..5 {
            let other = if j < 4 { fixed[j] } else { Some(exact) };
            t[i][j] = fixed[i].zip(other).map(|(a, b)| matrix_angle(a, b).to_degrees());
        }
    }
    t
}

/// The table as printed (view and panel): `·` on the diagonal.
pub(crate) fn table_cells(table: &[[Option<f64>; 5]; 4]) -> [[String; 5]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { "·".to_owned() } else { fmt_deg(table[i][j]) }))
}

/// One table cell as printed.
pub(crate) fn fmt_deg(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{}°", fmt_num(v, 2)),
        _ => "—".to_owned(),
    }
}

/// Angles (degrees) between the columns 0∠1, 1∠2, 0∠2 of `m` (90° each for a rotation).
pub(crate) fn column_angles(m: DMat3) -> [f64; 3] {
    let ang = |a: DVec3, b: DVec3| {
        let d = (a.length() * b.length()).max(1e-300);
        (a.dot(b) / d).clamp(-1.0, 1.0).acos().to_degrees()
    };
    [ang(m.col(0), m.col(1)), ang(m.col(1), m.col(2)), ang(m.col(0), m.col(2))]
}

pub struct MatrixDrift {
    part: Part,
    /// ω's axis as given (non-zero); ω = axis/|axis| · rate.
    axis: DVec3,
    /// Degrees per unit time.
    rate_deg: f64,
    dt: f64,
    spf: usize,
    /// Steps taken (the state shows `R` after this many).
    steps: usize,
    playing: bool,
    /// Which repairs are ghosted, in [`METHODS`] order.
    fix: [bool; 4],
    from: DQuat,
    to: DQuat,
    t: f64,
    sim: Sim,
    jump_text: String,
    from_text: String,
    to_text: String,
    text_error: Option<String>,
}

impl Default for MatrixDrift {
    fn default() -> Self {
        let mut s = Self {
            part: Part::Drift,
            axis: DEFAULT_AXIS,
            rate_deg: DEFAULT_RATE_DEG,
            dt: DEFAULT_DT,
            spf: DEFAULT_SPF,
            steps: DEFAULT_STEPS,
            playing: false,
            fix: [true; 4],
            from: default_from(),
            to: default_to(),
            t: 0.5,
            sim: new_sim(DVec3::ZERO, DEFAULT_DT),
            jump_text: DEFAULT_STEPS.to_string(),
            from_text: format_quat_spec(default_from()),
            to_text: format_quat_spec(default_to()),
            text_error: None,
        };
        s.sync();
        s
    }
}

impl MatrixDrift {
    pub(crate) fn omega(&self) -> DVec3 {
        self.axis.normalize_or(DVec3::Y) * self.rate_deg.to_radians()
    }

    /// Brings the integration to `steps` (restarting if ω or dt changed or `steps` went back);
    /// `steps` becomes the step actually reached (less on divergence).
    fn sync(&mut self) {
        let omega = self.omega();
        if self.sim.omega != omega || self.sim.dt != self.dt || self.sim.step > self.steps {
            self.sim = new_sim(omega, self.dt);
        }
        self.sim.advance_to(self.steps);
        if self.sim.step < self.steps {
            self.steps = self.sim.step;
            self.playing = false;
        }
    }

    /// Resets the integration to `R = I`.
    fn reset(&mut self) {
        self.steps = 0;
        self.playing = false;
        self.sync();
        self.jump_text = "0".into();
    }

    fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The lerp matrix at `t`.
    pub(crate) fn lerp_matrix(&self, t: f64) -> DMat3 {
        math::matrix_lerp(math::matrix_from_quat(self.from), math::matrix_from_quat(self.to), t)
    }

    fn set_preset(&mut self, dt: f64, steps: usize, spf: usize) {
        self.dt = dt;
        self.steps = steps;
        self.spf = spf;
        self.playing = false;
        self.sync();
        self.jump_text = self.steps.to_string();
    }

    // ----- drawing -----

    fn draw_affine_object(d: &mut DrawData, m: DMat3, body: Color, accent: Color) {
        if m.is_finite() {
            d.mesh(MeshId::AIRPLANE, DMat4::from_mat3(m * OBJECT_SCALE), body).accent = accent;
        }
    }

    /// Columns of `m` as solid lines in the axis colours, `exact`'s dashed and faint.
    fn draw_columns(view: &mut View, m: DMat3, exact: Option<DMat3>, theme: &Theme, names: [&str; 3]) {
        let len = 1.45;
        if let Some(e) = exact {
            for i in 0..3 {
                view.draw.line(DVec3::ZERO, e.col(i) * len, Stroke::new(theme.faint(), 1.5).dashed(0.08));
            }
        }
        if !m.is_finite() {
            return;
        }
        for (i, name) in names.iter().enumerate() {
            let tip = m.col(i) * len;
            view.draw.line(DVec3::ZERO, tip, Stroke::new(theme.axis(i), 2.5).on_top());
            view.draw.point(tip, theme.axis(i), 8.0);
            view.label_offset(tip, *name, theme.axis(i), Vec2::new(5.0, -3.0), Align2::LEFT_BOTTOM);
        }
    }

    fn view_drift(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let plot_h = (rect.height() * 0.32).clamp(70.0, 210.0);
        let views_rect = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h));
        let plot_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - plot_h), rect.max);
        let rects = split_rect(views_rect, 2);
        let exact = self.sim.exact(self.time());
        let narrow = views_rect.width() < 560.0;
        // Frame the larger of the two drifted objects.
        let grown = self.sim.growth().max(1.0);
        for (i, r) in rects.iter().enumerate() {
            let (m, name, color) = if i == 0 {
                (self.sim.r32.as_dmat3(), "f32", theme.key_start())
            } else {
                (self.sim.r64, "f64", theme.key_end())
            };
            let framing = Framing::at(5.5 + 2.5 * grown);
            let mut view = cx.view(ui, egui::Id::unique(("matrix-drift view", i)), *r, framing);
            Self::draw_affine_object(&mut view.draw, m, theme.foreground(), color);
            Self::draw_columns(&mut view, m, Some(exact), &theme, ["Rx", "Ry", "Rz"]);
            let w = self.omega().normalize_or(DVec3::Y);
            view.draw.line(-w * 1.9, w * 1.9, Stroke::new(theme.accent(), 1.5).dashed(0.12));
            view.label_offset(w * 1.9, "ω", theme.foreground(), Vec2::new(4.0, 0.0), Align2::LEFT_CENTER);
            view.finish(ui);
            let painter = ui.painter_at(*r);
            let ca = column_angles(m);
            let worst = ca.iter().map(|a| (a - 90.0).abs()).fold(0.0, f64::max);
            let lines = if narrow {
                vec![
                    format!("{name}  det {}", fmt_num(math::determinant(m), 3)),
                    format!("||R^T R−I|| {}", fmt_small(math::orthonormality_error(m))),
                ]
            } else {
                vec![
                    format!("{name}: det R = {}", fmt_num(math::determinant(m), 4)),
                    format!("||R^T R − I|| = {}", fmt_small(math::orthonormality_error(m))),
                    format!("axes off 90° by {}°", fmt_num(worst, 2)),
                ]
            };
            let size = if narrow { 12.0 } else { 14.0 };
            let mut y = r.bottom() - 6.0;
            for line in lines.iter().rev() {
                painter.text(
                    Pos2::new(r.left() + 8.0, y),
                    Align2::LEFT_BOTTOM,
                    line,
                    FontId::monospace(size),
                    if line.starts_with(name) { theme.ink(color) } else { theme.text() },
                );
                y -= size + 3.0;
            }
        }
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        // Step counter over the views (top right; the title sits top left in embed mode).
        let status = format!(
            "step {}  t = {}  dt = {}{}",
            self.steps,
            fmt_num(self.time(), 3),
            format_number(self.dt),
            if self.sim.diverged { "  (stopped: R grew 2.5×)" } else { "" }
        );
        if views_rect.width() >= 900.0 {
            ui.painter_at(views_rect).text(
                views_rect.right_top() + Vec2::new(-8.0, 28.0),
                Align2::RIGHT_TOP,
                status,
                FontId::monospace(13.0),
                theme.text(),
            );
        }
        self.drift_plots(ui, plot_rect, &theme);
    }

    fn drift_plots(&self, ui: &Ui, rect: Rect, theme: &Theme) {
        let halves = [
            Rect::from_min_max(rect.min, Pos2::new(rect.center().x, rect.max.y)),
            Rect::from_min_max(Pos2::new(rect.center().x, rect.min.y), rect.max),
        ];
        let s32 = self.sim.series(false);
        let s64 = self.sim.series(true);
        let xs = |s: &[DriftSample], f: &dyn Fn(&DriftSample) -> f64| -> Vec<(f64, f64)> {
            s.iter().map(|p| (p.step as f64, f(p))).collect()
        };
        let narrow = rect.width() < 560.0;
        let (c32, c64) = (theme.key_start(), theme.key_end());
        // f32 wide and solid under f64 dashed: where they agree (big steps) both still show.
        let pair = |f: &dyn Fn(&DriftSample) -> f64| {
            [
                Curve::new("f32", xs(&s32, f), c32, LineStyle::Solid).width(4.5),
                Curve::new("f64", xs(&s64, f), c64, LineStyle::Dashed),
            ]
        };
        let [e32, e64] = pair(&|p| p.orthonormality_error);
        let err = Plot::new(if narrow { "||R^T R−I|| (log)" } else { "||R^T R − I|| (log scale)" })
            .x_title("steps")
            .log_y(1e-16)
            .curve(e32)
            .curve(e64);
        let k = 1.0 + self.dt * self.dt * self.omega().length_squared();
        let predicted: Vec<(f64, f64)> = s64.iter().map(|p| (p.step as f64, k.powf(p.step as f64))).collect();
        let name = if narrow { "predicted" } else { "(1 + dt²|ω|²)^n" };
        let predicted = Curve::new(name, predicted, theme.foreground(), LineStyle::Dotted);
        let [d32, d64] = pair(&|p| p.det);
        let det_x = format!("dt {} · steps", format_number(self.dt));
        let det = Plot::new("det R").x_title(det_x).curve(d32).curve(d64).curve(predicted);
        let painter = ui.painter_at(rect);
        err.paint(&painter, halves[0], theme);
        det.paint(&painter, halves[1], theme);
        let faint = egui::Stroke::new(1.0, to_egui(theme.faint()));
        painter.line_segment([rect.left_top(), rect.right_top()], faint);
        painter.line_segment(
            [halves[1].left_top() + Vec2::new(0.0, 4.0), halves[1].left_bottom() - Vec2::new(0.0, 4.0)],
            faint,
        );
    }

    fn view_repair(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let wide = rect.width() >= 560.0 && rect.width() > rect.height();
        let (view_rect, table_rect) = if wide {
            let x = rect.left() + rect.width() * 0.46;
            (
                Rect::from_min_max(rect.min, Pos2::new(x, rect.max.y)),
                Rect::from_min_max(Pos2::new(x, rect.min.y), rect.max),
            )
        } else {
            let y = rect.top() + rect.height() * 0.4;
            (
                Rect::from_min_max(rect.min, Pos2::new(rect.max.x, y)),
                Rect::from_min_max(Pos2::new(rect.min.x, y), rect.max),
            )
        };
        let m = self.sim.r64;
        let exact = self.sim.exact(self.time());
        let fixed = repairs(m);
        let colors = repair_colors(&theme);
        let framing = Framing::at(if wide { 5.2 } else { 6.0 });
        let mut view = cx.view(ui, egui::Id::unique("matrix-drift repair"), view_rect, framing);
        Self::draw_affine_object(
            &mut view.draw,
            m,
            theme.foreground().with_alpha(0.18),
            theme.foreground().with_alpha(0.18),
        );
        let len = 1.5;
        for (i, f) in fixed.iter().enumerate() {
            if let (true, Some(r)) = (self.fix[i], f) {
                Self::draw_affine_object(&mut view.draw, *r, colors[i].with_alpha(0.35), colors[i].with_alpha(0.35));
                for k in 0..3 {
                    let tip = r.col(k) * len;
                    view.draw.line(DVec3::ZERO, tip, Stroke::new(colors[i], 2.0).on_top());
                    view.draw.point(tip, colors[i], 8.0);
                }
            }
        }
        if m.is_finite() {
            for (k, name) in ["Rx", "Ry", "Rz"].iter().enumerate() {
                let tip = m.col(k) * len;
                view.draw.line(DVec3::ZERO, tip, Stroke::new(theme.foreground(), 1.5).dashed(0.06).on_top());
                view.draw.point(tip, theme.foreground(), 6.0);
                view.label_offset(
                    tip,
                    format!("drifted {name}"),
                    theme.foreground(),
                    Vec2::new(7.0, -4.0),
                    Align2::LEFT_BOTTOM,
                );
            }
        }
        view.finish(ui);
        let painter = ui.painter_at(table_rect);
        painter.rect_filled(table_rect, 0.0, to_egui(theme.background()));
        let stroke = egui::Stroke::new(1.0, to_egui(theme.faint()));
        if wide {
            painter.line_segment([table_rect.left_top(), table_rect.left_bottom()], stroke);
        } else {
            painter.line_segment([table_rect.left_top(), table_rect.right_top()], stroke);
        }
        self.repair_table(&painter, table_rect, &fixed, exact, &theme);
    }

    fn repair_table(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        fixed: &[Option<DMat3>; 4],
        exact: DMat3,
        theme: &Theme,
    ) {
        let cells = table_cells(&angle_table(fixed, exact));
        let colors = repair_colors(theme);
        let heads = ["", "GS col", "GS row", "polar", "quat", "exact"];
        let col_w = 8usize;
        let chars = 7 + col_w * 5;
        let inner = rect.shrink2(Vec2::new(10.0, 8.0));
        let size = fit_size(inner.width(), chars, 0.62, 15.0);
        let line_h = size + if rect.height() < 220.0 { 3.0 } else { 5.0 };
        let font = FontId::monospace(size);
        let text = theme.text();
        let m = self.sim.r64;
        let mut y = inner.top() + if rect.top() < 40.0 { 24.0 } else { 0.0 };
        let title =
            format!("Repairs of the drifted f64 R (step {}, det {})", self.steps, fmt_num(math::determinant(m), 3));
        let tsize = fit_size(inner.width(), title.chars().count(), 0.55, 15.0);
        painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, title, FontId::proportional(tsize), text);
        y += tsize + 4.0;
        painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, "angle apart", FontId::proportional(size), text);
        let cw = size * 0.6;
        let x0 = inner.left();
        let col_x = |j: usize| x0 + cw * (7 + col_w * j) as f32;
        for (j, h) in heads.iter().enumerate().skip(1) {
            let c = if j <= 4 { theme.ink(colors[j - 1]) } else { text };
            painter.text(Pos2::new(col_x(j), y), Align2::RIGHT_TOP, *h, font.clone(), c);
        }
        y += line_h;
        for i in 0..4 {
            painter.text(Pos2::new(x0, y), Align2::LEFT_TOP, SHORT[i], font.clone(), theme.ink(colors[i]));
            for (j, cell) in cells[i].iter().enumerate() {
                painter.text(Pos2::new(col_x(j + 1), y), Align2::RIGHT_TOP, cell, font.clone(), text);
            }
            y += line_h;
        }
        y += 4.0;
        let worst = fixed.iter().flatten().map(|r| math::orthonormality_error(*r)).fold(0.0, f64::max);
        let detdev = fixed.iter().flatten().map(|r| (math::determinant(*r) - 1.0).abs()).fold(0.0, f64::max);
        let notes = [
            format!("all four: ||R^T R − I|| ≤ {}, |det − 1| ≤ {}", fmt_small(worst), fmt_small(detdev)),
            "exact = exp(t[ω]×), the rotation without drift".to_owned(),
        ];
        for n in notes {
            let s = fit_size(inner.width(), n.chars().count(), 0.55, size);
            painter.text(Pos2::new(x0, y), Align2::LEFT_TOP, n, FontId::proportional(s), text);
            y += s + 5.0;
        }
        let why = "Ghosts in the table's colours; dashed: the drifted matrix's columns. Gram–Schmidt keeps \
                   column (or row) 0's direction and bends the others to fit; polar decomposition finds the \
                   nearest rotation; the quaternion route reads mostly the skew part. Same input, four answers, \
                   and none is the exact rotation: repairing removes the shear, not the error already made.";
        if inner.bottom() - y > 3.0 * size {
            let g = painter.layout(why.to_owned(), FontId::proportional(size.min(14.0)), text, inner.width());
            if g.size().y <= inner.bottom() - y {
                painter.galley(Pos2::new(x0, y + 4.0), g, text);
            }
        }
    }

    fn view_lerp(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let wide = rect.width() > rect.height() * 1.2;
        let (view_rect, plot_rect) = if wide {
            let x = rect.left() + rect.width() * 0.55;
            (
                Rect::from_min_max(rect.min, Pos2::new(x, rect.max.y)),
                Rect::from_min_max(Pos2::new(x, rect.min.y), rect.max),
            )
        } else {
            let y = rect.top() + rect.height() * 0.55;
            (
                Rect::from_min_max(rect.min, Pos2::new(rect.max.x, y)),
                Rect::from_min_max(Pos2::new(rect.min.x, y), rect.max),
            )
        };
        let m = self.lerp_matrix(self.t);
        let mut view = cx.view(ui, egui::Id::unique("matrix-drift lerp"), view_rect, Framing::at(5.5));
        let (a, b) = (math::matrix_from_quat(self.from), math::matrix_from_quat(self.to));
        Self::draw_affine_object(
            &mut view.draw,
            a,
            theme.key_start().with_alpha(0.3),
            theme.key_start().with_alpha(0.3),
        );
        Self::draw_affine_object(&mut view.draw, b, theme.key_end().with_alpha(0.3), theme.key_end().with_alpha(0.3));
        Self::draw_affine_object(&mut view.draw, m, theme.foreground(), theme.accent());
        let slerp = math::matrix_from_quat(math::slerp(self.from, self.to, self.t));
        Self::draw_columns(&mut view, m, Some(slerp), &theme, ["Mx", "My", "Mz"]);
        let nose = DVec3::X * OBJECT_SCALE * 1.3;
        for (r, name, c) in [(a, "R0", theme.key_start()), (b, "R1", theme.key_end())] {
            let tip = r * nose;
            view.draw.point(tip, c, 9.0);
            view.label_offset(tip, name, c, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
        }
        view.finish(ui);
        let painter = ui.painter_at(plot_rect);
        painter.rect_filled(plot_rect, 0.0, to_egui(theme.background()));
        let stroke = egui::Stroke::new(1.0, to_egui(theme.faint()));
        if wide {
            painter.line_segment([plot_rect.left_top(), plot_rect.left_bottom()], stroke);
        } else {
            painter.line_segment([plot_rect.left_top(), plot_rect.right_top()], stroke);
        }
        // Numbers at t, then the plot over t.
        let ca = column_angles(m);
        let narrow = plot_rect.width() < 300.0;
        let lines = if narrow {
            vec![
                format!("t = {}", fmt_num(self.t, 3)),
                format!("||M^T M−I|| {}", fmt_num(math::orthonormality_error(m), 3)),
                format!("det M {}", fmt_num(math::determinant(m), 3)),
                format!("∠ {}° {}° {}°", fmt_num(ca[0], 1), fmt_num(ca[1], 1), fmt_num(ca[2], 1)),
            ]
        } else {
            vec![
                format!("M(t) = (1 − t) R0 + t R1,  t = {}", fmt_num(self.t, 3)),
                format!(
                    "||M^T M − I|| = {}   det M = {}",
                    fmt_num(math::orthonormality_error(m), 4),
                    fmt_num(math::determinant(m), 4)
                ),
                format!(
                    "columns |Mx| {} |My| {} |Mz| {}",
                    fmt_num(m.col(0).length(), 3),
                    fmt_num(m.col(1).length(), 3),
                    fmt_num(m.col(2).length(), 3)
                ),
                format!(
                    "angles Mx∠My {}°  My∠Mz {}°  Mx∠Mz {}°",
                    fmt_num(ca[0], 1),
                    fmt_num(ca[1], 1),
                    fmt_num(ca[2], 1)
                ),
                "dashed: slerp's rotation at the same t".to_owned(),
            ]
        };
        let inner = plot_rect.shrink2(Vec2::new(10.0, 6.0));
        let longest = lines.iter().map(|l| l.chars().count()).max().unwrap_or(1);
        let size = fit_size(inner.width(), longest, 0.62, 14.0);
        let mut y = inner.top() + if wide && plot_rect.top() < 40.0 { 24.0 } else { 0.0 };
        for l in &lines {
            painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, l, FontId::monospace(size), theme.text());
            y += size + 4.0;
        }
        let graph = Rect::from_min_max(Pos2::new(plot_rect.left(), y + 2.0), plot_rect.max);
        let over_t = |f: fn(DMat3) -> f64| -> Vec<(f64, f64)> {
            (0..=64).map(|k| k as f64 / 64.0).map(|t| (t, f(self.lerp_matrix(t)))).collect()
        };
        if graph.height() > 50.0 {
            Plot::new("")
                .x_title("t")
                .x_range(0.0, 1.0)
                .y_include(0.0)
                .curve(Curve::new(
                    if narrow { "||M^T M−I||" } else { "||M^T M − I||" },
                    over_t(math::orthonormality_error),
                    theme.warning(),
                    LineStyle::Solid,
                ))
                .curve(Curve::new(
                    if narrow { "det" } else { "det M" },
                    over_t(math::determinant),
                    theme.foreground(),
                    LineStyle::Dashed,
                ))
                .cursor(self.t, None)
                .paint(&painter, graph, &theme);
        }
    }
}

fn repair_colors(theme: &Theme) -> [Color; 4] {
    [theme.key_start(), theme.key_end(), theme.axis(1), theme.axis(2)]
}

/// Small numbers in exponent form, others with 4 decimals.
fn fmt_small(x: f64) -> String {
    if x != 0.0 && x.abs() < 1e-3 { format_number_sci(x) } else { fmt_num(x, 4) }
}

/// Parses `X,Y,Z` (finite, non-zero).
pub(crate) fn parse_vec3(s: &str, what: &str) -> Result<DVec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("{what}: expected 3 numbers X,Y,Z, got {}", parts.len()));
    }
    let mut v = [0.0; 3];
    for (i, p) in parts.iter().enumerate() {
        v[i] = parse_number(p.trim(), what).map_err(|e| format!("{what}: {}", e.message))?;
    }
    let v = DVec3::from_array(v);
    if v.length() < math::ZERO_NORM_TOL {
        return Err(format!("{what}: must not be zero"));
    }
    Ok(v)
}

fn format_vec3(v: DVec3) -> String {
    format!("{},{},{}", format_number(v.x), format_number(v.y), format_number(v.z))
}

impl MatrixDrift {
    /// Whether the part integrates (drift, and the repairs of the drifted matrix).
    fn drifting(&self) -> bool {
        self.part != Part::Lerp
    }

    /// Play / Pause, one Step and Reset of the integration.
    fn play_row(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                self.playing = !self.playing && !self.sim.diverged;
            }
            if ui.button("Step").clicked() {
                self.steps = (self.steps + self.spf).min(STEPS_MAX);
            }
            if ui.button("Reset").clicked() {
                self.reset();
            }
        });
    }

    /// The lerp parameter and its midpoint.
    fn t_row(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            slider(ui, &mut self.t, 0.0..=1.0, false, |s| s.text("t").fixed_decimals(3));
            if ui.button("t = ½").clicked() {
                self.t = 0.5;
            }
        });
    }
}

impl Scene for MatrixDrift {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn caption(&self) -> &'static str {
        match self.part {
            Part::Drift => {
                "Spinning a matrix by adding its derivative, R += dt [ω]× R, is a forward-Euler step: each \
                 step multiplies R by I + dt [ω]×, which is not a rotation: it stretches everything \
                 perpendicular to ω by √(1 + dt²|ω|²), so det R grows as (1 + dt²|ω|²)^n and the object \
                 scales and shears. That drift is the method, not rounding: f32 (left) and f64 (right) \
                 drift alike with big steps. Only with tiny steps does f32's rounding take over."
            }
            Part::Repair => {
                "A drifted matrix is no rotation, and there is more than one way back: Gram–Schmidt \
                 (on the columns or on the rows), polar decomposition (the nearest rotation) and a trip \
                 through a quaternion each repair it, into different rotations. The table gives how far \
                 apart they land, in degrees."
            }
            Part::Lerp => {
                "Lerping two rotation matrices entry by entry, (1 − t) R0 + t R1, gives a matrix that is \
                 no rotation: half way between two 180°-apart rotations it can even collapse to a \
                 squashed, singular matrix. Rotations need their own interpolation (slerp)."
            }
        }
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        // det R and ‖RᵀR − I‖ are in the view; the embed adds what makes them move.
        match self.part {
            Part::Drift | Part::Repair => {
                self.play_row(ui);
                self.sync();
            }
            Part::Lerp => self.t_row(ui),
        }
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
        self.from_text = format_quat_spec(self.from);
        self.to_text = format_quat_spec(self.to);
        let asked = self.steps;
        let playing = self.playing;
        self.sync();
        if self.steps < asked {
            notes.push(format!("steps={asked}: R grew past {GROWTH_LIMIT}× at step {}, so it stops there", self.steps));
            self.playing = false;
        } else {
            self.playing = playing && !self.sim.diverged;
        }
        self.jump_text = self.steps.to_string();
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        ui.horizontal(|ui| {
            for (p, label) in [(Part::Drift, "Drift"), (Part::Repair, "Repair"), (Part::Lerp, "Lerp")] {
                if ui.selectable_label(self.part == p, label).clicked() {
                    self.part = p;
                    if p == Part::Lerp {
                        self.playing = false;
                    }
                }
            }
        });
        ui.separator();
        match self.part {
            Part::Drift | Part::Repair => {
                ui.label(RichText::new("Angular velocity ω (world frame)").strong());
                let mut axis = self.axis.to_array();
                let mut changed = false;
                ui.horizontal(|ui| {
                    ui.label("axis");
                    for (i, a) in axis.iter_mut().enumerate() {
                        ui.label(RichText::new(["x", "y", "z"][i]).color(theme.ink(theme.axis(i))).strong());
                        changed |=
                            ui.add(egui::DragValue::new(a).speed(0.02).range(-10.0..=10.0).max_decimals(3)).changed();
                    }
                });
                let new_axis = DVec3::from_array(axis);
                if changed && new_axis.is_finite() && new_axis.length() > 1e-6 {
                    self.axis = new_axis;
                }
                slider(ui, &mut self.rate_deg, RATE_RANGE, false, |s| s.text("rate").suffix("°/s"));
                slider(ui, &mut self.dt, DT_RANGE, true, |s| {
                    s.text("dt (s)").custom_formatter(|v, _| format_number(v))
                });
                slider(ui, &mut self.spf, 1..=SPF_MAX, true, |s| s.text("steps per frame"));
                self.play_row(ui);
                ui.horizontal(|ui| {
                    ui.label("Jump to step");
                    let r = ui.add(egui::TextEdit::singleline(&mut self.jump_text).desired_width(90.0));
                    let go =
                        ui.button("Go").clicked() || (r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
                    if go {
                        match self.jump_text.trim().parse::<usize>() {
                            Ok(n) if n <= STEPS_MAX => {
                                self.steps = n;
                                self.playing = false;
                                self.text_error = None;
                            }
                            _ => self.text_error = Some(format!("a whole number of steps, 0..={STEPS_MAX}")),
                        }
                    }
                });
                ui.label("Presets:");
                ui.horizontal_wrapped(|ui| {
                    if ui
                        .button("Big steps (dt = 0.05)")
                        .on_hover_text("f32 and f64 drift alike: the method's error")
                        .clicked()
                    {
                        self.set_preset(0.05, 80, 1);
                    }
                    if ui.button("Huge steps (dt = 0.1)").clicked() {
                        self.set_preset(0.1, 60, 1);
                    }
                    if ui
                        .button("Tiny steps (dt = 1e-6)")
                        .on_hover_text("The method's error is tiny; f32 rounding now dominates")
                        .clicked()
                    {
                        self.set_preset(1e-6, 100_000, 2000);
                    }
                });
                self.sync();
                if self.sim.diverged {
                    ui.label(
                        RichText::new(format!(
                            "Stopped at step {}: a column of R grew past {GROWTH_LIMIT}×.",
                            self.steps
                        ))
                        .color(warn),
                    );
                }
                if let Some(e) = &self.text_error {
                    ui.label(RichText::new(e).color(warn));
                }
                let k = 1.0 + self.dt * self.dt * self.omega().length_squared();
                ui.label(format!(
                    "Each step multiplies R by I + dt[ω]×: det grows by (1 + dt²|ω|²) = {} per step, so after {} steps det R = {} (f64 shows {}).",
                    format_number(k),
                    self.steps,
                    format_number(k.powf(self.steps as f64)),
                    format_number(math::determinant(self.sim.r64))
                ));
                ui.separator();
                if self.part == Part::Repair {
                    ui.label(RichText::new("Repairs of the drifted f64 matrix (toggle the ghosts)").strong());
                    let colors = repair_colors(theme);
                    for i in 0..4 {
                        let label = RichText::new(LONG[i]).color(theme.ink(colors[i])).strong();
                        if ui.selectable_label(self.fix[i], label).clicked() {
                            self.fix[i] = !self.fix[i];
                        }
                    }
                    let fixed = repairs(self.sim.r64);
                    let cells = table_cells(&angle_table(&fixed, self.sim.exact(self.time())));
                    egui::Grid::new("repair table").striped(true).show(ui, |ui| {
                        ui.label("°");
                        for h in SHORT.iter().chain(["exact"].iter()) {
                            ui.label(RichText::new(*h).monospace());
                        }
                        ui.end_row();
                        for i in 0..4 {
                            ui.label(RichText::new(SHORT[i]).color(theme.ink(colors[i])).monospace());
                            for cell in &cells[i] {
                                ui.label(RichText::new(cell).monospace());
                            }
                            ui.end_row();
                        }
                    });
                    ui.label(
                        RichText::new(
                            "Gram–Schmidt keeps column (or row) 0's direction and bends the others; polar gives the \
                             nearest rotation (Frobenius); the quaternion route depends on which diagonal Shepperd picks. \
                             For a matrix with no drift all four agree.",
                        )
                        .small(),
                    );
                } else {
                    if ui.button("Show the repairs").clicked() {
                        self.part = Part::Repair;
                    }
                    let m = self.sim.r64;
                    ui.label(RichText::new("f64 R (column-vector form)").strong());
                    for row in math::to_rows(m) {
                        crate::ui::widgets::number_row(ui, &row, 5, "");
                    }
                }
            }
            Part::Lerp => {
                self.t_row(ui);
                let fields = [
                    KeyField { name: "R0", color: Some(theme.key_start()), text: &mut self.from_text },
                    KeyField { name: "R1", color: Some(theme.key_end()), text: &mut self.to_text },
                ];
                let title = "Keys R0, R1 (any spec, Enter to apply)";
                if let Some([a, b]) = key_editor(ui, theme, title, fields, parse_rotation, &mut self.text_error) {
                    self.from = math::to_canonical(a.quat);
                    self.to = math::to_canonical(b.quat);
                }
                let m = self.lerp_matrix(self.t);
                ui.label(RichText::new("M(t) = (1 − t) R0 + t R1").strong());
                for row in math::to_rows(m) {
                    crate::ui::widgets::number_row(ui, &row, 4, "");
                }
                ui.label(
                    RichText::new(format!(
                        "||M^T M − I|| = {}, det M = {}",
                        fmt_num(math::orthonormality_error(m), 4),
                        fmt_num(math::determinant(m), 4)
                    ))
                    .monospace(),
                );
                ui.label(
                    "Entry-by-entry lerp cuts the chord between the two matrices: the object shrinks and shears \
                     (the dashed axes are slerp's rotation at the same t). Between R and a half-turn from it, \
                     M(½) is singular.",
                );
            }
        }
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        if self.playing && self.part != Part::Lerp {
            self.steps = (self.steps + self.spf).min(STEPS_MAX);
            self.sync();
            if self.steps >= STEPS_MAX {
                self.playing = false;
            }
        }
        self.sync();
        match self.part {
            Part::Drift => self.view_drift(ui, rect, cx),
            Part::Repair => self.view_repair(ui, rect, cx),
            Part::Lerp => self.view_lerp(ui, rect, cx),
        }
    }

    fn is_animating(&self) -> bool {
        self.playing
    }

    fn steps(&self) -> &'static [&'static str] {
        &["Drift: f32 and f64 side by side", "Repairing the drifted matrix", "Lerping two rotation matrices"]
    }

    fn current_step(&self) -> Option<usize> {
        PARTS.iter().position(|p| *p == self.part)
    }

    fn show_step(&mut self, i: usize) {
        if let Some(p) = PARTS.get(i) {
            self.part = *p;
            self.playing = false;
        }
    }

    fn describe(&self) -> String {
        match self.part {
            Part::Drift | Part::Repair => {
                let (m32, m64) = (self.sim.r32.as_dmat3(), self.sim.r64);
                format!(
                    "After {} steps of R += dt [ω]× R with dt = {}: f32 det R = {}, error {}; f64 det R = {}, error {}.",
                    self.steps,
                    format_number(self.dt),
                    fmt_num(math::determinant(m32), 4),
                    fmt_small(math::orthonormality_error(m32)),
                    fmt_num(math::determinant(m64), 4),
                    fmt_small(math::orthonormality_error(m64))
                )
            }
            Part::Lerp => {
                let m = self.lerp_matrix(self.t);
                format!(
                    "Element-wise lerp of two rotation matrices at t = {}: ||M^T M − I|| = {}, det M = {}.",
                    fmt_num(self.t, 3),
                    fmt_num(math::orthonormality_error(m), 4),
                    fmt_num(math::determinant(m), 4)
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> MatrixDrift {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn integration_matches_the_math_cores_drift_experiment() {
        let s = scene("axis=0.4,1,0.25&rate=90&dt=0.05&steps=80");
        let series = math::drift_experiment(s.omega(), 0.05, 80, 1);
        let (e32, e64) = (series.f32.last().expect("f32"), series.f64.last().expect("f64"));
        assert_eq!(math::orthonormality_error(s.sim.r64), e64.orthonormality_error);
        assert_eq!(math::determinant(s.sim.r64), e64.det);
        assert_eq!(math::orthonormality_error(s.sim.r32.as_dmat3()), e32.orthonormality_error);
        assert_eq!(math::determinant(s.sim.r32.as_dmat3()), e32.det);
        // det grows as (1 + dt²|ω|²)^n: forward Euler, not rounding.
        let k = 1.0 + 0.05f64.powi(2) * s.omega().length_squared();
        assert!((e64.det - k.powi(80)).abs() < 1e-12, "{} vs {}", e64.det, k.powi(80));
        assert!((e32.det - e64.det).abs() < 1e-5, "big steps: f32 and f64 drift alike");
        assert!(e64.det > 1.5, "the default state has visibly drifted: det {}", e64.det);
        // The plot samples are the math core's too.
        let plotted = s.sim.series(true);
        assert_eq!(plotted.len(), series.f64.len());
        for (a, b) in plotted.iter().zip(&series.f64) {
            assert_eq!(a, b);
        }
    }

    #[test]
    fn jumping_and_playing_reach_the_same_state() {
        let jumped = scene("dt=0.01&steps=3000");
        let mut played = scene("dt=0.01&steps=0&spf=7");
        while played.steps < 3000 {
            played.steps = (played.steps + played.spf).min(3000);
            played.sync();
        }
        assert_eq!(jumped.sim.r64, played.sim.r64);
        assert_eq!(jumped.sim.r32, played.sim.r32);
        assert_eq!(jumped.sim.series(true), played.sim.series(true), "plot samples do not depend on the path");
        assert!(jumped.sim.series(true).len() <= MAX_SAMPLES + 2);
    }

    #[test]
    fn tiny_steps_let_f32_rounding_dominate() {
        let s = scene("dt=0.000001&steps=100000");
        let e32 = math::orthonormality_error(s.sim.r32.as_dmat3());
        let e64 = math::orthonormality_error(s.sim.r64);
        assert!(e32 > 100.0 * e64, "f32 {e32} vs f64 {e64}");
    }

    #[test]
    fn repairs_are_rotations_that_disagree_and_the_table_prints_their_angles() {
        let s = MatrixDrift::default();
        let m = s.sim.r64;
        let fixed = repairs(m);
        for (i, r) in fixed.iter().enumerate() {
            let r = r.expect("repair succeeds");
            assert!(math::orthonormality_error(r) < 1e-12, "{}", SHORT[i]);
            assert!((math::determinant(r) - 1.0).abs() < 1e-12, "{}", SHORT[i]);
        }
        let exact = s.sim.exact(s.time());
        let table = angle_table(&fixed, exact);
        for i in 0..4 {
            for j in 0..4 {
                let a = fixed[i].zip(fixed[j]).map(|(a, b)| {
                    // Independent check: the angle from the trace of AᵀB.
                    let c = ((a.transpose() * b).to_cols_array()[0]
                        + (a.transpose() * b).to_cols_array()[4]
                        + (a.transpose() * b).to_cols_array()[8]
                        - 1.0)
                        / 2.0;
                    c.clamp(-1.0, 1.0).acos().to_degrees()
                });
                let t = table[i][j].expect("cell");
                assert!((t - a.expect("angle")).abs() < 1e-5, "[{i}][{j}] {t} vs {a:?}");
                let printed = &table_cells(&table)[i][j];
                if i != j {
                    assert_eq!(*printed, format!("{}°", fmt_num(t, 2)), "the printed cell is the angle");
                }
                assert!((t - table[j][i].expect("cell")).abs() < 1e-9);
                if i != j {
                    assert!(t > 0.05, "{} and {} should differ: {t}°", SHORT[i], SHORT[j]);
                }
            }
        }
        // Polar of a forward-Euler matrix is the rotation about ω by n·atan(dt|ω|).
        let w = s.omega().length();
        let polar = fixed[2].expect("polar");
        let expect = DMat3::from_axis_angle(s.omega() / w, 80.0 * (0.05 * w).atan());
        assert!(math::frobenius_norm(polar - expect) < 1e-9);
    }

    #[test]
    fn lerp_at_half_is_sheared_and_measured() {
        let s = scene("part=lerp");
        let m = s.lerp_matrix(0.5);
        assert!(math::orthonormality_error(m) > 0.3, "{}", math::orthonormality_error(m));
        assert!(math::determinant(m) < 0.9);
        let ca = column_angles(m);
        assert!(ca.iter().any(|a| (a - 90.0).abs() > 3.0), "{ca:?}");
        // Half-way between I and a half turn the lerp is singular.
        let z = math::matrix_lerp(DMat3::IDENTITY, DMat3::from_rotation_z(std::f64::consts::PI), 0.5);
        assert!(math::determinant(z).abs() < 1e-12);
        assert_eq!(s.lerp_matrix(0.0), math::matrix_from_quat(s.from));
    }

    #[test]
    fn state_round_trips() {
        for st in [
            "part=drift&axis=1,2,3&rate=45&dt=0.02&spf=5&steps=123",
            "part=repair&fix=polar,quaternion&steps=50",
            "part=repair&fix=none",
            "part=lerp&from=axis-angle:0,0,1,10&to=euler:xyz:90,0,0&t=0.25",
        ] {
            let a = scene(st);
            let mut h = HashState::new();
            a.write_state(&mut h);
            let b = scene(&h.to_hash_string());
            let mut h2 = HashState::new();
            b.write_state(&mut h2);
            assert_eq!(h.to_hash_string(), h2.to_hash_string(), "{st}");
            assert_eq!(a.fix, b.fix);
            assert_eq!(a.steps, b.steps);
        }
        assert_eq!(scene("part=repair&fix=polar,quaternion").fix, [false, false, true, true]);
    }

    #[test]
    fn bad_values_fall_back_with_notes() {
        let mut s = MatrixDrift::default();
        let mut notes = Vec::new();
        s.read_state(
            &HashState::parse("part=x&axis=0,0,0&rate=nan&dt=0&spf=0&steps=-1&fix=gs&t=2&from=wxyz:0,0,0,0&play=2"),
            &mut notes,
        );
        assert_eq!(notes.len(), 10, "{notes:?}");
        assert_eq!((s.axis, s.rate_deg, s.dt, s.steps), (DEFAULT_AXIS, DEFAULT_RATE_DEG, DEFAULT_DT, DEFAULT_STEPS));
        notes.clear();
        s.read_state(&HashState::parse("axis=1,nan,0"), &mut notes);
        assert_eq!(notes.len(), 1, "{notes:?}");
        notes.clear();
        // Divergence stops the integration with a note; nothing non-finite remains.
        s.read_state(&HashState::parse("dt=0.5&rate=720&steps=2000000&play=1"), &mut notes);
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert!(s.sim.diverged && !s.playing && s.steps < 100);
        assert!(s.sim.r64.is_finite() && s.sim.r32.is_finite());
    }

    #[test]
    fn nothing_plays_on_load_unless_asked() {
        assert!(!scene("").is_animating());
        assert!(scene("play=1").is_animating());
        assert!(!scene("part=lerp&play=1").is_animating());
    }
}
