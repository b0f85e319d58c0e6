//! `axis-angle`: a rotation as a unit axis `n` and an angle `θ` (slides "Axis-angle Notation",
//! "Axis-angle Rotation" steps 1–3). Part `rodrigues` builds `R r` step by step (Rodrigues):
//! `r_par = (n·r) n`, `r_perp = r − r_par`, `v = n × r`, then `R r = cosθ r_perp + sinθ v + r_par`.
//! Part `concat` composes two axis-angle rotations (through quaternions) and shows that adding
//! the rotation vectors `θ1 n1 + θ2 n2` does not give the composition.

//!
//! Here: the info, URL keys, state and the construction's pieces; `view.rs` the Rodrigues view,
//! `concat.rs` the concatenation part, `panel.rs` the side panel.

mod concat;
mod panel;
#[cfg(test)]
mod tests;
mod view;

use concat::concat;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, RodriguesPieces};
use crate::render::Color;
use crate::spec::rotation::{SpecForm, format_number, parse_rotation};
use crate::ui::Theme;
use crate::ui::widgets::fmt_num;
use egui::{Rect, Ui};
use glam::DVec3;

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
    keys: state::names_of::<AxisAngle>,
    route: Stop {
        intro: "Any rotation is one turn by an angle θ about one axis n. Rodrigues' formula turns a vector r \
                in four steps: split r into the part along n and the part across it, turn the part across \
                by θ in its plane, and add the two back.",
        tasks: &[
            "Move r: its part along the axis, r_par, never changes under the rotation.",
            "r_perp = r − r_par lies in the plane across the axis: that is the part that turns.",
            "v = n × r is r_perp turned by 90°: with r_perp it spans the plane of the turn.",
            "Move θ: cos θ r_perp + sin θ v + r_par runs round a circle. Where is it at θ = 180°?",
            "Add two rotation vectors and compare with doing one rotation, then the other: the same?",
        ],
    },
    label_states: &["step=1", "step=2", "step=3", "step=4", "part=concat"],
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

/// What each of Rodrigues' four steps shows (the caption at that step).
const RODRIGUES_CAPTIONS: [&str; 4] = [
    "An axis-angle rotation turns r by θ about the unit axis n (4 numbers for 3 degrees of freedom: n \
     must have length 1). Step 1, the part along the axis: r_par = (n·r) n, the shadow of r on the \
     axis. It does not move under the rotation.",
    "Step 2, the part that turns: r_perp = r − r_par lies in the plane across the axis, and it is \
     all that the rotation moves: it sweeps a circle about n while r_par stays put (Rodrigues' \
     formula turns only this part).",
    "Step 3: v = n × r_perp (which equals n × r) is r_perp turned 90° about the axis n, the same \
     length: with r_perp it spans the plane of the axis-angle turn. (The slide's \"v = r_k × r_?\" is garbled: it is this \
     n × r_perp.)",
    "Step 4: turn r_perp by θ in its plane, cos θ r_perp + sin θ v, and add back r_par: R r = cos θ \
     r_perp + sin θ v + r_par, Rodrigues' formula. Move θ and the tip runs round the circle.",
];

/// What each drawn vector is (colour and label follow the role).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Role {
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
pub(super) struct Drawn {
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
    /// A question about these numbers is open: the pieces and the composition wait.
    answers_hidden: bool,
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
            answers_hidden: false,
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
pub(super) fn parse_vector(s: &str) -> Result<DVec3, String> {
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

impl AxisAngle {
    fn refresh_texts(&mut self) {
        self.rot_text = axis_angle_spec(self.axis, self.theta_deg);
        self.r_text = format_vec3(self.r);
        self.keys_text = self.keys.map(|(a, d)| axis_angle_spec(a, d));
    }

    pub(super) fn pieces(&self) -> Option<RodriguesPieces> {
        math::rodrigues_pieces(self.r, self.axis, self.theta_deg.to_radians())
    }

    /// Every vector the Rodrigues view draws at the current step, in drawing order. Those in
    /// the circle's plane start at its centre `r_par`.
    pub(super) fn drawn(&self) -> Vec<Drawn> {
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

    /// While playing, θ runs on by the time since the last frame (45° a second, wrapping).
    fn advance(&mut self, time: f64) {
        if self.playing {
            let last = self.last_time.replace(time).unwrap_or(time);
            let t = self.theta_deg + (time - last).clamp(0.0, 0.1) * 45.0;
            self.theta_deg = if t > 360.0 { t - 360.0 } else { t };
            self.refresh_texts();
        }
    }

    fn step_text(&self) -> (&'static str, &'static str) {
        let i = usize::from(self.step.clamp(1, 4)) - 1;
        let formula =
            ["r_par = (n·r) n", "r_perp = r − (n·r) n", "v = n × r_perp = n × r", "R r = cosθ r_perp + sinθ v + r_par"];
        (STEP_TITLES[i], formula[i])
    }
}

impl Lesson for AxisAngle {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn after_read(&mut self, _notes: &mut Vec<String>) {
        self.refresh_texts();
    }
}

impl Scene for AxisAngle {
    fn step_caption(&self, i: usize) -> Option<&'static str> {
        RODRIGUES_CAPTIONS.get(i).copied().or((i == 4).then_some(
            "Two axis-angle rotations compose into a third, but there is no easy rule for it: adding \
             θ1 n1 + θ2 n2 (right) is wrong, and the true axis and angle come out of the \
             matrices or, far more simply, from multiplying quaternions.",
        ))
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        self.essentials_strip(ui);
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn has_essentials(&self) -> bool {
        self.part == Part::Rodrigues
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.side_panel(ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        self.advance(cx.time);
        match self.part {
            Part::Rodrigues => view::view(self, ui, rect, cx),
            Part::Concat => concat::view(self, ui, rect, cx),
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
