//! `matrix-drift`: a rotation matrix has 9 numbers for 3 degrees of freedom, and spinning it by
//! adding its derivative each frame (`R += dt [ω]× R`) makes it scale and shear (slide
//! "Rotation Matrix": "drifting matrices is very bad", Gram–Schmidt, "difficult to interpolate
//! between matrices"). Three parts: the drift itself (f32 beside f64, with live plots of
//! `‖RᵀR − I‖` and `det R`), four repairs of the same drifted matrix that disagree, and the
//! element-wise lerp between two rotation matrices.

mod drift;
mod lerp;
mod panel;
mod repair;
#[cfg(test)]
mod tests;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math;
use crate::render::draw::Stroke;
use crate::render::mesh::MeshId;
use crate::render::{Color, DrawData};
use crate::spec::rotation::{
    format_number, format_number_sci, format_quat_spec, ortho_method_from_name, ortho_method_name, parse_number,
};
use crate::ui::theme::to_egui;
use crate::ui::widgets::fmt_num;
use crate::ui::{Theme, View};
use egui::{Align2, Pos2, Rect, Ui, Vec2};
use glam::{DMat3, DMat4, DQuat, DVec3};
use repair::{Ghosts, METHODS};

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
    keys: state::names_of::<MatrixDrift>,
    route: Stop {
        intro: "A rotation matrix must stay orthonormal: unit columns at right angles. Updating it a little \
                at a time (R += dt [ω]× R) slowly breaks that, faster in f32 than in f64, and the object \
                starts to shear and grow.",
        tasks: &[
            "Press Play and watch det R and ‖RᵀR − I‖ for f32 and f64: which drifts first, and how fast?",
            "Compare the four repairs of the drifted matrix: do they agree with each other, and with the \
             exact rotation?",
            "Move t: is the entry-by-entry mix of two rotation matrices still a rotation? Watch det.",
        ],
    },
    label_states: &["", "part=repair", "part=lerp"],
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
            let mut fix = Ghosts::NONE;
            if v != "none" {
                for name in v.split(',') {
                    let m = ortho_method_from_name(name.trim())
                        .ok_or("expected none or a comma list of gram-schmidt, gram-schmidt-rows, polar, quaternion")?;
                    fix = fix.with(m);
                }
            }
            state::set(&mut s.fix, fix)
        },
        write: |s| {
            let names: Vec<&str> =
                METHODS.iter().filter(|m| s.fix.contains(**m)).map(|m| ortho_method_name(*m)).collect();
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
    /// Which repairs are ghosted.
    fix: Ghosts,
    from: DQuat,
    to: DQuat,
    t: f64,
    sim: Sim,
    jump_text: String,
    from_text: String,
    to_text: String,
    text_error: Option<String>,
    /// A question about det or the drift is open: no plot over t answers it.
    answers_hidden: bool,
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
            fix: Ghosts::ALL,
            from: default_from(),
            to: default_to(),
            t: 0.5,
            sim: new_sim(DVec3::ZERO, DEFAULT_DT),
            jump_text: DEFAULT_STEPS.to_string(),
            from_text: format_quat_spec(default_from()),
            to_text: format_quat_spec(default_to()),
            text_error: None,
            answers_hidden: false,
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

    /// Whether the part integrates (drift, and the repairs of the drifted matrix).
    fn drifting(&self) -> bool {
        self.part != Part::Lerp
    }

    fn set_preset(&mut self, dt: f64, steps: usize, spf: usize) {
        self.dt = dt;
        self.steps = steps;
        self.spf = spf;
        self.playing = false;
        self.sync();
        self.jump_text = self.steps.to_string();
    }
}

/// The object transformed by `m` (a drifted matrix scales and shears it).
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

/// `rect` split into a view and a side panel: side by side where `wide` (the view takes `fx` of
/// the width), else stacked (the view takes `fy` of the height).
fn split(rect: Rect, wide: bool, fx: f32, fy: f32) -> (Rect, Rect) {
    if wide {
        let x = rect.left() + rect.width() * fx;
        (Rect::from_min_max(rect.min, Pos2::new(x, rect.max.y)), Rect::from_min_max(Pos2::new(x, rect.min.y), rect.max))
    } else {
        let y = rect.top() + rect.height() * fy;
        (Rect::from_min_max(rect.min, Pos2::new(rect.max.x, y)), Rect::from_min_max(Pos2::new(rect.min.x, y), rect.max))
    }
}

/// The side panel of a [`split`]: the background, and a faint line along the edge it shares
/// with the view.
fn paint_side_backdrop(painter: &egui::Painter, rect: Rect, wide: bool, theme: &Theme) {
    painter.rect_filled(rect, 0.0, to_egui(theme.background()));
    let stroke = egui::Stroke::new(1.0, to_egui(theme.faint()));
    if wide {
        painter.line_segment([rect.left_top(), rect.left_bottom()], stroke);
    } else {
        painter.line_segment([rect.left_top(), rect.right_top()], stroke);
    }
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

impl Lesson for MatrixDrift {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn after_read(&mut self, notes: &mut Vec<String>) {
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
}

impl Scene for MatrixDrift {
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
        panel::essentials(self, ui);
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        panel::panel(self, ui, theme);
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
