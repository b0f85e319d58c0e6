//! `axis-angle`: a rotation as a unit axis `n` and an angle `θ` (slides "Axis-angle Notation",
//! "Axis-angle Rotation" steps 1–3). Part `rodrigues` builds `R r` step by step (Rodrigues):
//! `r_par = (n·r) n`, `r_perp = r − r_par`, `v = n × r`, then `R r = cosθ r_perp + sinθ v + r_par`.
//! Part `concat` composes two axis-angle rotations (through quaternions) and shows that adding
//! the rotation vectors `θ1 n1 + θ2 n2` does not give the composition.

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, RodriguesPieces};
use crate::render::draw::Stroke;
use crate::render::{Color, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{SpecForm, format_number, parse_rotation};
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fit_size;
use crate::ui::widgets::slider;
use crate::ui::widgets::{KeyField, fmt_num, key_editor};
use crate::ui::{Theme, View};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "axis-angle",
    title: "Axis-angle and Rodrigues' formula",
    tab: "Axis-angle",
    slides: "Axis-angle Notation · Axis-angle Rotation (steps 1–3)",
    caption: "An axis-angle rotation turns r by θ about the unit axis n (4 numbers for 3 degrees of \
              freedom: n must have length 1). Rodrigues' construction: split r into r_par = (n·r) n along \
              the axis, which does not move, and r_perp = r − r_par, which sweeps a circle about n; \
              v = n × r is r_perp turned 90° about n; then R r = cosθ r_perp + sinθ v + r_par. (The \
              slide's \"v = r_k × r_?\" is garbled: it is n × r_perp, which equals n × r.) Two axis-angle \
              rotations compose into a third, but there is no easy rule for it: adding θ1 n1 + θ2 n2 is \
              wrong; quaternions multiply.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<AxisAngle>] = &[
    Key {
        name: "part",
        read: |s, v, _| {
            let concat = state::choice(v, &["rodrigues", "concat"])? == "concat";
            state::set(&mut s.part, if concat { Part::Concat } else { Part::Rodrigues })
        },
        write: |s| Some(if s.part == Part::Concat { "concat" } else { "rodrigues" }.to_owned()),
    },
    Key {
        name: "rot",
        read: |s, v, _| {
            (s.axis, s.theta_deg) = axis_angle_of(v)?;
            Ok(())
        },
        write: |s| (s.part == Part::Rodrigues).then(|| axis_angle_spec(s.axis, s.theta_deg)),
    },
    Key {
        name: "r",
        read: |s, v, _| state::set(&mut s.r, parse_vector(v)?),
        write: |s| (s.part == Part::Rodrigues).then(|| format_vec3(s.r)),
    },
    Key {
        name: "step",
        read: |s, v, _| state::set(&mut s.step, state::usize_in(v, 1..=4)? as u8),
        write: |s| (s.part == Part::Rodrigues).then(|| s.step.to_string()),
    },
    Key {
        name: "keys",
        read: |s, v, _| {
            let pieces: Vec<&str> = v.split(';').filter(|p| !p.trim().is_empty()).collect();
            let k = pieces.iter().map(|p| axis_angle_of(p)).collect::<Result<Vec<(DVec3, f64)>, String>>()?;
            match k[..] {
                [a, b] => state::set(&mut s.keys, [a, b]),
                _ => Err(format!("need 2 rotations joined by ';', got {}", k.len())),
            }
        },
        write: |s| {
            (s.part == Part::Concat)
                .then(|| s.keys.iter().map(|(a, d)| axis_angle_spec(*a, *d)).collect::<Vec<_>>().join(";"))
        },
    },
    // Only Rodrigues' construction plays.
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)? && s.part == Part::Rodrigues),
        write: |s| state::write_flag(s.part == Part::Rodrigues && s.playing),
    },
];

const DEFAULT_AXIS: DVec3 = DVec3::new(0.2, 1.0, 0.1);
const DEFAULT_THETA_DEG: f64 = 110.0;
const DEFAULT_R: DVec3 = DVec3::new(0.9, 0.45, 0.35);
const DEFAULT_STEP: u8 = 4;
/// Concatenation keys (axis as written, angle in degrees): the slide's kind of example.
const DEFAULT_KEYS: [(DVec3, f64); 2] = [(DVec3::X, 90.0), (DVec3::Y, 90.0)];
/// Longest `r` accepted (keeps the picture in view).
const R_MAX: f64 = 100.0;

/// Which of the slides' points is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Rodrigues,
    Concat,
}

/// The presenter's steps: Rodrigues' construction in four, then the concatenation.
const STEP_TITLES: [&str; 5] = [
    "Step 1: the part along the axis",
    "Step 2: the part that turns",
    "Step 3: r_perp turned 90° about n",
    "Step 4: turn r_perp by θ in its plane",
    "Concatenation: rotation vectors do not add",
];

/// What each drawn vector is (colour and label follow the role).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Axis,
    R,
    RPar,
    RPerp,
    V,
    CosTerm,
    SinTerm,
    Result,
}

impl Role {
    fn color(self, theme: &Theme) -> Color {
        match self {
            Role::Axis => theme.foreground(),
            Role::R => Color::from_srgb_hex(0x0072B2),
            Role::RPar => theme.key_start(),
            Role::RPerp | Role::CosTerm => Color::from_srgb_hex(0x009E73),
            Role::V | Role::SinTerm => Color::from_srgb_hex(0xD55E00),
            Role::Result => theme.key_end(),
        }
    }

    fn label(self) -> &'static str {
        match self {
            Role::Axis => "n",
            Role::R => "r",
            Role::RPar => "r_par",
            Role::RPerp => "r_perp",
            Role::V => "v = n × r",
            Role::CosTerm => "cosθ r_perp",
            Role::SinTerm => "sinθ v",
            Role::Result => "R r",
        }
    }
}

/// One drawn vector: `from` → `to` in world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Drawn {
    pub role: Role,
    pub from: DVec3,
    pub to: DVec3,
}

pub struct AxisAngle {
    part: Part,
    /// The axis as given (non-zero); `n` is it normalized.
    axis: DVec3,
    theta_deg: f64,
    r: DVec3,
    /// 1: r_par, 2: r_perp, 3: v, 4: the result.
    step: u8,
    /// Concatenation: (axis as written, degrees), applied first then second.
    keys: [(DVec3, f64); 2],
    playing: bool,
    last_time: Option<f64>,
    rot_text: String,
    r_text: String,
    keys_text: [String; 2],
    text_error: Option<String>,
}

impl Default for AxisAngle {
    fn default() -> Self {
        let mut s = Self {
            part: Part::Rodrigues,
            axis: DEFAULT_AXIS,
            theta_deg: DEFAULT_THETA_DEG,
            r: DEFAULT_R,
            step: DEFAULT_STEP,
            keys: DEFAULT_KEYS,
            playing: false,
            last_time: None,
            rot_text: String::new(),
            r_text: String::new(),
            keys_text: [String::new(), String::new()],
            text_error: None,
        };
        s.refresh_texts();
        s
    }
}

fn format_vec3(v: DVec3) -> String {
    format!("{},{},{}", format_number(v.x), format_number(v.y), format_number(v.z))
}

fn axis_angle_spec(axis: DVec3, deg: f64) -> String {
    format!("axis-angle:{},{}", format_vec3(axis), format_number(deg))
}

fn fmt_vec(v: DVec3, decimals: usize) -> String {
    format!("({}, {}, {})", fmt_num(v.x, decimals), fmt_num(v.y, decimals), fmt_num(v.z, decimals))
}

/// Parses `X,Y,Z`: finite, non-zero, at most [`R_MAX`] long.
pub(crate) fn parse_vector(s: &str) -> Result<DVec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("r: expected 3 numbers X,Y,Z, got {}", parts.len()));
    }
    let mut v = [0.0; 3];
    for (i, p) in parts.iter().enumerate() {
        v[i] = crate::spec::rotation::parse_number(p.trim(), "r").map_err(|e| format!("r: {}", e.message))?;
    }
    let v = DVec3::from_array(v);
    let l = v.length();
    if l < 1e-9 {
        return Err("r: must not be the zero vector".into());
    }
    if l > R_MAX {
        return Err(format!("r: longer than {R_MAX}"));
    }
    Ok(v)
}

/// An axis-angle (axis as written, degrees) from a spec: kept as written for `axis-angle:`,
/// converted (angle in [0°, 180°]) otherwise.
fn axis_angle_of(spec: &str) -> Result<(DVec3, f64), String> {
    let p = parse_rotation(spec.trim()).map_err(|e| e.to_string())?;
    Ok(match p.form {
        SpecForm::AxisAngle { axis, angle_deg } => (axis, angle_deg),
        _ => {
            let aa = math::axis_angle_from_quat(p.quat);
            (aa.axis, aa.angle.to_degrees())
        }
    })
}

/// The composition "apply `first`, then `second`" and the naive guess `θ1 n1 + θ2 n2` (as a
/// rotation vector), both as quaternions.
pub(crate) fn concat(keys: &[(DVec3, f64); 2]) -> Option<(DQuat, DQuat)> {
    let q1 = math::quat_from_axis_angle(keys[0].0, keys[0].1.to_radians())?;
    let q2 = math::quat_from_axis_angle(keys[1].0, keys[1].1.to_radians())?;
    let truth = math::to_canonical(math::quat_compose(q1, q2));
    let naive_vec = rotvec(keys[0]) + rotvec(keys[1]);
    let naive = math::to_canonical(math::quat_from_rotvec(naive_vec)?);
    Some((truth, naive))
}

fn rotvec(k: (DVec3, f64)) -> DVec3 {
    k.0.normalize_or(DVec3::X) * k.1.to_radians()
}

impl AxisAngle {
    /// Rodrigues' four steps as buttons, with Back and Next.
    fn step_row(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label("Step");
            for s in 1..=4u8 {
                if ui.selectable_label(self.step == s, s.to_string()).clicked() {
                    self.step = s;
                }
            }
            if ui.button("Back").on_hover_text("previous step").clicked() {
                self.step = self.step.saturating_sub(1).max(1);
            }
            if ui.button("Next").on_hover_text("next step").clicked() {
                self.step = (self.step + 1).min(4);
            }
        });
    }

    /// The θ slider and Play; true when θ was moved.
    fn theta_row(&mut self, ui: &mut Ui) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            changed |= slider(ui, &mut self.theta_deg, -360.0..=360.0, false, |s| s.text("θ").suffix("°")).changed();
            if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                self.playing = !self.playing;
                self.last_time = None;
            }
        });
        changed
    }

    fn refresh_texts(&mut self) {
        self.rot_text = axis_angle_spec(self.axis, self.theta_deg);
        self.r_text = format_vec3(self.r);
        self.keys_text = self.keys.map(|(a, d)| axis_angle_spec(a, d));
    }

    pub(crate) fn pieces(&self) -> Option<RodriguesPieces> {
        math::rodrigues_pieces(self.r, self.axis, self.theta_deg.to_radians())
    }

    /// Every vector the Rodrigues view draws at the current step, in drawing order. Those in
    /// the circle's plane start at its centre `r_par`.
    pub(crate) fn drawn(&self) -> Vec<Drawn> {
        let Some(p) = self.pieces() else { return Vec::new() };
        let c = p.r_par;
        let mut v = vec![
            Drawn { role: Role::Axis, from: DVec3::ZERO, to: p.n },
            Drawn { role: Role::R, from: DVec3::ZERO, to: p.r },
        ];
        if self.step >= 1 {
            v.push(Drawn { role: Role::RPar, from: DVec3::ZERO, to: c });
        }
        if self.step >= 2 {
            v.push(Drawn { role: Role::RPerp, from: c, to: c + p.r_perp });
        }
        if self.step >= 3 {
            v.push(Drawn { role: Role::V, from: c, to: c + p.v });
        }
        if self.step >= 4 {
            v.push(Drawn { role: Role::CosTerm, from: c, to: c + p.cos_term });
            v.push(Drawn { role: Role::SinTerm, from: c + p.cos_term, to: c + p.cos_term + p.sin_term });
            v.push(Drawn { role: Role::Result, from: DVec3::ZERO, to: c + p.cos_term + p.sin_term });
        }
        v
    }

    fn step_text(&self) -> (&'static str, &'static str) {
        let i = usize::from(self.step.clamp(1, 4)) - 1;
        let formula =
            ["r_par = (n·r) n", "r_perp = r − (n·r) n", "v = n × r_perp = n × r", "R r = cosθ r_perp + sinθ v + r_par"];
        (STEP_TITLES[i], formula[i])
    }

    fn draw_rodrigues(&self, view: &mut View, theme: &Theme) {
        let d: &mut DrawData = &mut view.draw;
        // Faint world axes with letters (the axis colours are taken by the roles here).
        for i in 0..3 {
            let e = DVec3::AXES[i];
            d.line(DVec3::ZERO, e * 1.1, Stroke::new(theme.faint(), 1.5));
        }
        for (i, name) in ["x", "y", "z"].iter().enumerate() {
            view.reference_label(DVec3::AXES[i] * 1.2, *name, theme.faint());
        }
        let Some(p) = self.pieces() else { return };
        let d = &mut view.draw;
        d.line(-p.n * 1.9, p.n * 1.9, Stroke::new(theme.foreground().with_alpha(0.6), 1.5).dashed(0.1));
        if self.step >= 1 {
            // r's projection onto the axis.
            d.line(p.r, p.r_par, Stroke::new(theme.faint(), 1.5).dashed(0.05));
        }
        if self.step >= 4 {
            let radius = p.r_perp.length();
            if radius > 1e-6 {
                d.disc(p.r_par, p.n, radius, theme.faint().with_alpha(0.12)).unlit = true;
                d.circle(p.r_par, p.n, radius, 96, Stroke::new(theme.faint(), 1.5));
                // The arc r_perp sweeps, from angle 0 to θ.
                let n_arc = 64;
                let pts: Vec<DVec3> = (0..=n_arc)
                    .map(|k| {
                        let a = p.theta * k as f64 / n_arc as f64;
                        p.r_par + a.cos() * p.r_perp + a.sin() * p.v
                    })
                    .collect();
                d.polyline(&pts, Stroke::new(theme.foreground(), 3.0));
                let mid = self.theta_deg.to_radians() * 0.5;
                let at = p.r_par + (mid.cos() * p.r_perp + mid.sin() * p.v) * 1.12;
                view.label(at, format!("θ = {}°", fmt_num(self.theta_deg, 1)), theme.foreground());
            }
        }
        let d = &mut view.draw;
        if self.step >= 3 && p.r_perp.length() > 1e-6 {
            // Right-angle mark between r_perp and v.
            let s = 0.12;
            let (a, b) = (p.r_perp.normalize() * s, p.v.normalize() * s);
            d.polyline(&[p.r_par + a, p.r_par + a + b, p.r_par + b], Stroke::new(theme.foreground(), 1.5));
        }
        for item in self.drawn() {
            let color = item.role.color(theme);
            let dashed = matches!(item.role, Role::CosTerm | Role::SinTerm);
            if dashed {
                view.draw.line(item.from, item.to, Stroke::new(color, 2.5).dashed(0.06).on_top());
            } else {
                let radius = if item.role == Role::Result { 0.016 } else { 0.012 };
                view.draw.arrow(item.from, item.to, radius, color);
            }
            if (item.to - item.from).length() > 1e-6 {
                let (at, offset, align) = match item.role {
                    Role::CosTerm => (0.5 * (item.from + item.to), Vec2::new(0.0, 14.0), Align2::CENTER_TOP),
                    Role::SinTerm => (0.5 * (item.from + item.to), Vec2::new(8.0, 0.0), Align2::LEFT_CENTER),
                    Role::RPar => (0.5 * (item.from + item.to), Vec2::new(-8.0, 0.0), Align2::RIGHT_CENTER),
                    Role::R => (item.to, Vec2::new(6.0, 4.0), Align2::LEFT_TOP),
                    Role::Axis | Role::RPerp | Role::V | Role::Result => {
                        (item.to, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM)
                    }
                };
                view.label_offset(at, item.role.label(), color, offset, align);
            }
        }
    }

    fn view_rodrigues(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let extent = self.r.length().max(1.0);
        // Look at the middle of the construction (the circle sits up the axis).
        let target = self.pieces().map_or(DVec3::ZERO, |p| 0.5 * p.r_par);
        let framing = Framing::at(4.2 * extent).looking_at(target);
        let mut view = cx.view(ui, egui::Id::unique("axis-angle view"), rect, framing);
        self.draw_rodrigues(&mut view, &theme);
        view.finish(ui);
        let painter = ui.painter_at(rect);
        let narrow = rect.width() < 560.0;
        let (title, formula) = self.step_text();
        let big = if narrow { 13.0 } else { 17.0 };
        let text = theme.text();
        let halo_text = |pos: Pos2, s: String, font: FontId| {
            let g = painter.layout_no_wrap(s, font, text);
            let r = Align2::CENTER_BOTTOM.anchor_size(pos, g.size());
            painter.rect_filled(r.expand(2.0), 3.0, theme.halo());
            painter.galley(r.min, g, text);
        };
        let mut y = rect.bottom() - 8.0;
        halo_text(Pos2::new(rect.center().x, y), formula.to_owned(), FontId::monospace(big));
        y -= big + 6.0;
        halo_text(
            Pos2::new(rect.center().x, y),
            format!("{title}  ({}/4)", self.step),
            FontId::proportional(big - 2.0),
        );
        if self.step == 3 {
            y -= big + 4.0;
            halo_text(
                Pos2::new(rect.center().x, y),
                "(the slide's \"v = r_k × r_?\" means n × r_perp)".to_owned(),
                FontId::proportional(if narrow { 11.0 } else { 13.0 }),
            );
        }
        // The numbers, top right (the title sits top left in embed mode).
        // Only where there is room beside the construction (the panel lists them always).
        if let Some(p) = self.pieces().filter(|_| rect.width() >= 900.0) {
            let n_deg = format!("n = {}, θ = {}°", fmt_vec(p.n, 3), fmt_num(self.theta_deg, 1));
            let mut lines =
                vec![(n_deg, theme.foreground()), (format!("r = {}", fmt_vec(p.r, 3)), Role::R.color(&theme))];
            let shown =
                [(1, Role::RPar, p.r_par), (2, Role::RPerp, p.r_perp), (3, Role::V, p.v), (4, Role::Result, p.result)];
            for (s, role, v) in shown {
                if self.step >= s {
                    let name = if role == Role::Result { "R r" } else { role.label().split(' ').next().unwrap_or("") };
                    lines.push((format!("{name} = {}", fmt_vec(v, 3)), role.color(&theme)));
                }
            }
            let size = if narrow { 10.0 } else { 13.0 };
            let mut y = rect.top() + 30.0;
            for (l, c) in lines {
                let g = painter.layout_no_wrap(l, FontId::monospace(size), theme.ink(c));
                let r = Align2::RIGHT_TOP.anchor_size(Pos2::new(rect.right() - 8.0, y), g.size());
                painter.rect_filled(r.expand(1.0), 2.0, theme.halo());
                painter.galley(r.min, g, theme.ink(c));
                y += size + 4.0;
            }
        }
    }

    fn view_concat(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let narrow = rect.width() < 560.0;
        let text_h = if narrow { 78.0 } else { 104.0 };
        let views = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - text_h));
        let text_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - text_h), rect.max);
        let Some((truth, naive)) = concat(&self.keys) else { return };
        let a1 = rotvec(self.keys[0]);
        let a2 = rotvec(self.keys[1]);
        let at = math::rotvec_from_quat(truth);
        // Rotation vectors drawn at 1 unit per 90° (π/2 rad).
        let k = 1.0 / std::f64::consts::FRAC_PI_2;
        let rects = split_rect(views, 2);
        let (c1, c2, warn) = (theme.key_start(), theme.key_end(), theme.warning());
        for (i, r) in rects.iter().enumerate() {
            let framing = Framing::at(if narrow { 6.8 } else { 5.6 });
            let mut view = cx.view(ui, egui::Id::unique(("axis-angle concat", i)), *r, framing);
            for j in 0..3 {
                view.draw.line(DVec3::ZERO, DVec3::AXES[j] * 1.5, Stroke::new(theme.faint(), 1.5));
                view.reference_label(DVec3::AXES[j] * 1.62, ["x", "y", "z"][j], theme.faint());
            }
            view.draw.arrow(DVec3::ZERO, a1 * k, 0.02, c1);
            view.label_offset(a1 * k, "θ1 n1", c1, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
            view.draw.arrow(DVec3::ZERO, a2 * k, 0.02, c2);
            view.label_offset(a2 * k, "θ2 n2", c2, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
            if i == 0 {
                view.draw.airplane(truth, 0.5, theme.foreground(), theme.accent());
                view.draw.arrow(DVec3::ZERO, at * k, 0.026, theme.foreground());
                view.label_offset(
                    at * k,
                    "θ n of q2 q1",
                    theme.foreground(),
                    Vec2::new(6.0, -4.0),
                    Align2::LEFT_BOTTOM,
                );
            } else {
                view.draw.airplane(naive, 0.5, theme.accent(), theme.faint());
                view.draw.airplane(
                    truth,
                    0.49,
                    theme.foreground().with_alpha(0.25),
                    theme.foreground().with_alpha(0.25),
                );
                let sum = (a1 + a2) * k;
                view.draw.line(a1 * k, sum, Stroke::new(c2, 1.5).dashed(0.06));
                view.draw.line(a2 * k, sum, Stroke::new(c1, 1.5).dashed(0.06));
                view.draw.arrow(DVec3::ZERO, sum, 0.026, warn);
                view.label_offset(sum, "θ1 n1 + θ2 n2", warn, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
                view.draw.line(DVec3::ZERO, at * k, Stroke::new(theme.foreground(), 2.0).dashed(0.06));
                view.label_offset(at * k, "truth", theme.foreground(), Vec2::new(6.0, 4.0), Align2::LEFT_TOP);
            }
            view.finish(ui);
            let title = if i == 0 { "true: apply 1, then 2 (q2 q1)" } else { "naive: add the rotation vectors" };
            ui.painter_at(*r).text(
                r.center_bottom() - Vec2::new(0.0, 6.0),
                Align2::CENTER_BOTTOM,
                title,
                FontId::proportional(if narrow { 11.0 } else { 14.0 }),
                if i == 0 { theme.text() } else { to_egui(warn) },
            );
            if i == 1 {
                let stroke = egui::Stroke::new(1.0, to_egui(theme.faint()));
                ui.painter()
                    .line_segment([r.left_top() - Vec2::new(1.0, 0.0), r.left_bottom() - Vec2::new(1.0, 0.0)], stroke);
            }
        }
        let painter = ui.painter_at(text_rect);
        painter.rect_filled(text_rect, 0.0, to_egui(theme.background()));
        painter.line_segment(
            [text_rect.left_top(), text_rect.right_top()],
            egui::Stroke::new(1.0, to_egui(theme.faint())),
        );
        let lines = self.concat_lines(truth, naive, narrow);
        let longest = lines.iter().map(|(l, _)| l.chars().count()).max().unwrap_or(1);
        let size = fit_size(text_rect.width() - 20.0, longest, 0.62, if narrow { 12.0 } else { 14.0 });
        let mut y = text_rect.top() + 6.0;
        for (l, c) in lines {
            let c = if c == egui::Color32::PLACEHOLDER { theme.text() } else { c };
            painter.text(Pos2::new(text_rect.left() + 10.0, y), Align2::LEFT_TOP, l, FontId::monospace(size), c);
            y += size + 5.0;
        }
    }

    /// The concatenation readout (also checked by the tests).
    pub(crate) fn concat_lines(&self, truth: DQuat, naive: DQuat, narrow: bool) -> Vec<(String, egui::Color32)> {
        let theme_less = |q: DQuat| {
            let aa = math::axis_angle_from_quat(q);
            format!("{}° about {}", fmt_num(aa.angle.to_degrees(), 1), fmt_vec(aa.axis, 3))
        };
        let key = |k: (DVec3, f64)| format!("{}° about {}", fmt_num(k.1, 1), fmt_vec(k.0.normalize_or(DVec3::X), 3));
        let off = math::quat_angle_between(truth, naive).to_degrees();
        let dark = egui::Color32::from_rgb(0xE6, 0x9F, 0x00);
        let sky = egui::Color32::from_rgb(0x56, 0xB4, 0xE9);
        let warn = egui::Color32::from_rgb(0xCC, 0x79, 0xA7);
        let plain = egui::Color32::PLACEHOLDER;
        if narrow {
            vec![
                (format!("1: {}", key(self.keys[0])), dark),
                (format!("2: {}", key(self.keys[1])), sky),
                (format!("q2 q1: {}", theme_less(truth)), plain),
                (format!("naive sum is {}° off", fmt_num(off, 1)), warn),
            ]
        } else {
            vec![
                (format!("first:   {}", key(self.keys[0])), dark),
                (format!("then:    {}", key(self.keys[1])), sky),
                (format!("q2 q1:   {}", theme_less(truth)), plain),
                (format!("naive θ1 n1 + θ2 n2: {}   {}° from the truth", theme_less(naive), fmt_num(off, 1)), warn),
            ]
        }
    }
}

impl Scene for AxisAngle {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn caption(&self) -> &'static str {
        match self.part {
            Part::Rodrigues => {
                "An axis-angle rotation turns r by θ about the unit axis n (4 numbers for 3 degrees of \
                 freedom: n must have length 1). Rodrigues' construction: split r into r_par = (n·r) n along \
                 the axis, which does not move, and r_perp = r − r_par, which sweeps a circle about n; \
                 v = n × r is r_perp turned 90° about n; then R r = cosθ r_perp + sinθ v + r_par. (The \
                 slide's \"v = r_k × r_?\" is garbled: it is n × r_perp, which equals n × r.)"
            }
            Part::Concat => {
                "Two axis-angle rotations compose into a third, but there is no easy rule for it: adding \
                 θ1 n1 + θ2 n2 (right) is wrong, and the true axis and angle come out of the \
                 matrices or, far more simply, from multiplying quaternions."
            }
        }
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
        self.refresh_texts();
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        // Rodrigues: the step and θ (the step's formula is in the view); the concatenation's
        // readout is in the view already.
        if self.part == Part::Rodrigues {
            self.step_row(ui);
            if self.theta_row(ui) {
                self.refresh_texts();
            }
        }
    }

    fn has_essentials(&self) -> bool {
        self.part == Part::Rodrigues
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.part_tabs(ui);
        ui.separator();
        match self.part {
            Part::Rodrigues => {
                self.step_row(ui);
                let (title, formula) = self.step_text();
                ui.label(RichText::new(title).strong());
                ui.label(RichText::new(formula).monospace());
                self.rodrigues_inputs(ui, theme);
                ui.separator();
                self.rodrigues_pieces(ui, theme);
                ui.separator();
                about_step_3(ui);
            }
            Part::Concat => {
                self.concat_keys(ui, theme);
                self.concat_readout(ui);
            }
        }
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            let t = self.theta_deg + (cx.time - last).clamp(0.0, 0.1) * 45.0;
            self.theta_deg = if t > 360.0 { t - 360.0 } else { t };
            self.refresh_texts();
        }
        match self.part {
            Part::Rodrigues => self.view_rodrigues(ui, rect, cx),
            Part::Concat => self.view_concat(ui, rect, cx),
        }
    }

    fn is_animating(&self) -> bool {
        self.playing
    }

    fn steps(&self) -> &'static [&'static str] {
        &STEP_TITLES
    }

    fn current_step(&self) -> Option<usize> {
        Some(match self.part {
            Part::Rodrigues => usize::from(self.step.clamp(1, 4)) - 1,
            Part::Concat => 4,
        })
    }

    fn show_step(&mut self, i: usize) {
        match i {
            0..=3 => {
                self.part = Part::Rodrigues;
                self.step = i as u8 + 1;
            }
            4 => {
                self.part = Part::Concat;
                self.playing = false;
            }
            _ => {}
        }
    }

    fn describe(&self) -> String {
        match self.part {
            Part::Rodrigues => match self.pieces() {
                Some(p) => format!(
                    "Rotating r = {} by {} degrees about n = {}: step {} of 4; R r = {}.",
                    fmt_vec(p.r, 3),
                    fmt_num(self.theta_deg, 1),
                    fmt_vec(p.n, 3),
                    self.step,
                    fmt_vec(p.result, 3)
                ),
                None => String::new(),
            },
            Part::Concat => match concat(&self.keys) {
                Some((truth, naive)) => format!(
                    "Composition: {}. Adding the rotation vectors gives a rotation {} degrees away from it.",
                    super::describe_rotation(truth),
                    fmt_num(math::quat_angle_between(truth, naive).to_degrees(), 1)
                ),
                None => String::new(),
            },
        }
    }
}

/// The side panel's pieces (see [`Scene::panel`]).
impl AxisAngle {
    fn part_tabs(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            if ui.selectable_label(self.part == Part::Rodrigues, "Rodrigues, step by step").clicked() {
                self.part = Part::Rodrigues;
            }
            if ui.selectable_label(self.part == Part::Concat, "Concatenation").clicked() {
                self.part = Part::Concat;
                self.playing = false;
            }
        });
    }

    /// θ, the axis and angle as a spec, and r: the inputs of Rodrigues' formula.
    fn rodrigues_inputs(&mut self, ui: &mut Ui, theme: &Theme) {
        let mut changed = self.theta_row(ui);
        changed |= self.rotation_field(ui);
        changed |= self.r_field(ui, theme);
        if changed && self.text_error.is_none() {
            self.refresh_texts();
        }
        if let Some(e) = &self.text_error {
            ui.label(RichText::new(e).color(theme.ink(theme.warning())));
        }
    }

    /// The axis and angle as any rotation spec; true when Enter applied it.
    fn rotation_field(&mut self, ui: &mut Ui) -> bool {
        ui.label(RichText::new("Axis and angle (any spec, Enter to apply)").strong());
        let r1 = ui.add(
            egui::TextEdit::singleline(&mut self.rot_text)
                .font(egui::TextStyle::Monospace)
                .desired_width(f32::INFINITY),
        );
        if !(r1.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))) {
            return false;
        }
        match axis_angle_of(&self.rot_text) {
            Ok((a, d)) => {
                self.axis = a;
                self.theta_deg = d;
                self.text_error = None;
            }
            Err(e) => self.text_error = Some(format!("rot: {e}")),
        }
        true
    }

    /// The vector r as X,Y,Z; true when Enter applied it.
    fn r_field(&mut self, ui: &mut Ui, theme: &Theme) -> bool {
        ui.label(RichText::new("The vector r (X,Y,Z, Enter to apply)").color(theme.ink(Role::R.color(theme))).strong());
        let r2 = ui.add(
            egui::TextEdit::singleline(&mut self.r_text).font(egui::TextStyle::Monospace).desired_width(f32::INFINITY),
        );
        if !(r2.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))) {
            return false;
        }
        match parse_vector(&self.r_text) {
            Ok(r) => {
                self.r = r;
                self.text_error = None;
            }
            Err(e) => self.text_error = Some(e),
        }
        true
    }

    /// The pieces of the formula shown so far (up to the current step), and the matrix check.
    fn rodrigues_pieces(&self, ui: &mut Ui, theme: &Theme) {
        let Some(p) = self.pieces() else { return };
        egui::Grid::new("rodrigues pieces").num_columns(2).spacing([8.0, 3.0]).show(ui, |ui| {
            let rows = [
                (Role::Axis, p.n, 0),
                (Role::R, p.r, 0),
                (Role::RPar, p.r_par, 1),
                (Role::RPerp, p.r_perp, 2),
                (Role::V, p.v, 3),
                (Role::CosTerm, p.cos_term, 4),
                (Role::SinTerm, p.sin_term, 4),
                (Role::Result, p.result, 4),
            ];
            for (role, v, s) in rows {
                if self.step >= s {
                    ui.label(RichText::new(role.label()).color(theme.ink(role.color(theme))).strong());
                    crate::ui::widgets::number_row(ui, &v.to_array(), 4, "");
                    ui.end_row();
                }
            }
        });
        if let Some(m) = math::matrix_from_axis_angle(self.axis, self.theta_deg.to_radians()) {
            let check = m * self.r;
            ui.label(
                RichText::new(format!(
                    "Check: the Rodrigues matrix cosθ I + (1 − cosθ) n n^T + sinθ [n]× gives {} (differs by {}).",
                    fmt_vec(check, 4),
                    crate::spec::rotation::format_number_sci((check - p.result).length())
                ))
                .small(),
            );
        }
    }

    /// The two rotations: their specs and their angles.
    fn concat_keys(&mut self, ui: &mut Ui, theme: &Theme) {
        let [t1, t2] = &mut self.keys_text;
        let fields = [
            KeyField { name: "1", color: Some(theme.key_start()), text: t1 },
            KeyField { name: "2", color: Some(theme.key_end()), text: t2 },
        ];
        let title = "Two rotations, applied 1 then 2 (any spec, Enter to apply)";
        if let Some(keys) = key_editor(ui, theme, title, fields, axis_angle_of, &mut self.text_error) {
            self.keys = keys;
            self.refresh_texts();
        }
        for (i, k) in self.keys.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("θ{}", i + 1));
                slider(ui, &mut k.1, -360.0..=360.0, false, |s| s.suffix("°"));
            });
        }
    }

    /// The composition against the naive sum, and why.
    fn concat_readout(&self, ui: &mut Ui) {
        let Some((truth, naive)) = concat(&self.keys) else { return };
        for (l, c) in self.concat_lines(truth, naive, false) {
            let t = RichText::new(l).monospace();
            ui.label(if c == egui::Color32::PLACEHOLDER { t } else { t.color(c) });
        }
        ui.label(
            "The composition's axis and angle come from the quaternion product q2 q1 (or the matrix \
             product R2 R1); nothing simpler works in general. Adding θ n vectors is right only when the \
             two axes are the same (try it), or to first order for tiny angles.",
        );
    }
}

/// The note on the slide's garbled step 3.
fn about_step_3(ui: &mut Ui) {
    ui.label(RichText::new("About the slide's step 3").strong());
    ui.label(
        "The slide writes \"v = r_k × r_?\", which is garbled. v must be perpendicular to both n and r_perp \
         and as long as r_perp, so v = n × r_perp; and since n × r_par = 0, that is n × r. \
         (r_par × r_perp would point the same way but be (n·r) times too long.)",
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> AxisAngle {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn drawn_result_is_the_math_cores_rodrigues() {
        for st in [
            "",
            "rot=axis-angle:1,2,3,-75&r=0.8,0.3,0.5",
            "rot=euler:xyz:10,20,30&r=-1,2,0.5",
            "rot=axis-angle:0,1,0,30&r=0,2,0",
        ] {
            let s = scene(st);
            let drawn = s.drawn();
            let result = drawn.iter().find(|d| d.role == Role::Result).expect("step 4 draws the result");
            let expect = math::rotate_rodrigues(s.r, s.axis, s.theta_deg.to_radians()).expect("axis");
            assert!((result.to - expect).length() < 1e-12, "{st}");
            let by_matrix = math::matrix_from_axis_angle(s.axis, s.theta_deg.to_radians()).expect("axis") * s.r;
            assert!((result.to - by_matrix).length() < 1e-12, "{st}");
            let q = math::quat_from_axis_angle(s.axis, s.theta_deg.to_radians()).expect("axis");
            assert!((result.to - math::quat_rotate_vector(q, s.r)).length() < 1e-12, "{st}");
            // The pieces drawn are the slide's: r_par along n, r_perp ⟂ n, v = n × r ⟂ both.
            let p = s.pieces().expect("pieces");
            let get = |role| drawn.iter().find(|d| d.role == role).map(|d| d.to - d.from).expect("drawn");
            assert!((get(Role::RPar) - p.n.dot(s.r) * p.n).length() < 1e-12);
            assert!((get(Role::RPar) + get(Role::RPerp) - s.r).length() < 1e-12);
            assert!(get(Role::RPerp).dot(p.n).abs() < 1e-12);
            assert!((get(Role::V) - p.n.cross(get(Role::RPerp))).length() < 1e-12, "v = n × r_perp");
            assert!((get(Role::V) - p.n.cross(s.r)).length() < 1e-12, "= n × r");
            assert!((get(Role::V).length() - get(Role::RPerp).length()).abs() < 1e-12);
            assert!(result.to.is_finite());
        }
    }

    #[test]
    fn steps_add_pieces_one_by_one() {
        let counts: Vec<usize> = (1..=4).map(|k| scene(&format!("step={k}")).drawn().len()).collect();
        assert_eq!(counts, vec![3, 4, 5, 8]);
        assert!(scene("step=3").drawn().iter().all(|d| d.role != Role::Result));
    }

    #[test]
    fn r_along_the_axis_does_not_move_and_draws_nothing_degenerate() {
        let s = scene("rot=axis-angle:0,2,0,77&r=0,1.5,0");
        for d in s.drawn() {
            assert!(d.from.is_finite() && d.to.is_finite());
        }
        let res = s.drawn().iter().find(|d| d.role == Role::Result).map(|d| d.to).expect("result");
        assert!((res - s.r).length() < 1e-12);
    }

    #[test]
    fn concatenation_is_the_quaternion_product_and_the_naive_sum_is_off() {
        let s = scene("part=concat");
        let (truth, naive) = concat(&s.keys).expect("keys");
        // Rx(90°) then Ry(90°): 120° about (1, 1, −1)/√3.
        let q = math::quat_compose(
            DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2),
            DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2),
        );
        assert!(math::is_same_rotation(truth, q, 1e-12));
        let aa = math::axis_angle_from_quat(truth);
        assert!((aa.angle.to_degrees() - 120.0).abs() < 1e-9);
        assert!((aa.axis - DVec3::new(1.0, 1.0, -1.0).normalize()).length() < 1e-9);
        // The matrix product agrees.
        let m = math::matrix_from_quat(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2))
            * math::matrix_from_quat(DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2));
        assert!(math::frobenius_norm(m - math::matrix_from_quat(truth)) < 1e-12);
        let off = math::quat_angle_between(truth, naive).to_degrees();
        assert!(off > 30.0, "{off}");
        let lines = s.concat_lines(truth, naive, false);
        assert!(lines[3].0.contains(&format!("{}° from the truth", fmt_num(off, 1))), "{:?}", lines[3]);
        // Same axis: adding does work.
        let same = scene("part=concat&keys=axis-angle:0,0,1,30;axis-angle:0,0,2,50");
        let (t, n) = concat(&same.keys).expect("keys");
        assert!(math::quat_angle_between(t, n) < 1e-12);
    }

    #[test]
    fn state_round_trips() {
        for st in [
            "part=rodrigues&rot=axis-angle:1,2,3,-75&r=0.8,0.3,0.5&step=2",
            "rot=wxyz:0.9,0.1,0.3,0.2",
            "part=concat&keys=axis-angle:1,0,0,45;euler:xyz:0,0,60",
        ] {
            let a = scene(st);
            let mut h = HashState::new();
            a.write_state(&mut h);
            let b = scene(&h.to_hash_string());
            let mut h2 = HashState::new();
            b.write_state(&mut h2);
            assert_eq!(h.to_hash_string(), h2.to_hash_string(), "{st}");
        }
        let s = scene("rot=axis-angle:1,2,3,-75");
        assert_eq!((s.axis, s.theta_deg), (DVec3::new(1.0, 2.0, 3.0), -75.0), "axis-angle kept as written");
    }

    #[test]
    fn bad_values_fall_back_with_notes() {
        let mut s = AxisAngle::default();
        let mut notes = Vec::new();
        s.read_state(
            &HashState::parse("part=x&rot=axis-angle:0,0,0,30&r=0,0,0&step=5&keys=axis-angle:1,0,0,10&play=yes"),
            &mut notes,
        );
        assert_eq!(notes.len(), 6, "{notes:?}");
        assert_eq!((s.axis, s.theta_deg, s.r, s.step), (DEFAULT_AXIS, DEFAULT_THETA_DEG, DEFAULT_R, DEFAULT_STEP));
        for bad in ["r=1,nan,0", "r=1,2", "r=inf,0,0", "r=1e9,0,0", "r=a,b,c", "step=0", "keys=foo;bar"] {
            notes.clear();
            s.read_state(&HashState::parse(bad), &mut notes);
            assert_eq!(notes.len(), 1, "{bad}: {notes:?}");
        }
        assert!(!scene("").is_animating());
        assert!(scene("play=1").is_animating());
    }
}
