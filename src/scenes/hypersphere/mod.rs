//! `hypersphere`: S³ itself (slides "Quaternion": "4-D complex numbers", "q and −q"), in six
//! presenter steps: the same projection one dimension down twice (circle → line, sphere →
//! plane, S³ → space); S³ in space with its shells; Hopf fibres; the double cover (a 720° turn
//! is a whole great circle through −q); multiplication as a rotation of S³ (left and right
//! slide along the two fibre families); and your own rotation dragged in 4-D.
//!
//! URL keys: `step` (1–6), `rot` (the rotation: its axis turns the object in step 4, and
//! `act` multiplies by it in step 5), `t` and `play` (the animation), `proj`, `pole`, `fibres`
//! (0–24), `shells`, `act` (`none|left|right`).
//!
//! Here: the info, URL keys, state and the step model; `captions.rs` the words of each step,
//! `panel.rs` the side panel, `picture.rs` what each step shows on S³ (data for `ui::s3`),
//! `view.rs` the views and drags.

mod captions;
mod panel;
mod picture;
#[cfg(test)]
mod tests;
mod view;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, S3Projection, S3Side};
use crate::spec::rotation::{format_number, format_quat_spec};
use crate::ui::Theme;
use crate::ui::s3::{FibreCache, S3Picture};
use crate::ui::widgets::fmt_num;
use captions::{STEP_TITLES, step_text};
use egui::{Rect, Ui};
use glam::{DQuat, DVec3};
use std::f64::consts::{PI, TAU};

pub static INFO: SceneInfo = SceneInfo {
    name: "hypersphere",
    title: "S³: the sphere of unit quaternions",
    tab: "S³",
    slides: "Quaternion (4-D complex numbers) · q and −q",
    caption: "A unit quaternion is a point on S³, the 3-D sphere in 4-D. We see it as we see the \
              Earth on a flat map: project from the point opposite the centre (stereographic). The \
              identity sits in the middle, rotations by θ on a shell of radius tan(θ/4), the 180° \
              turns on the unit sphere and −1 at infinity. Step through: the projection one \
              dimension down, the shells, Hopf fibres (every circle a great circle of S³), the \
              double cover (a 720° turn goes once round a great circle, through −q at 360°), and \
              multiplication by a unit quaternion as a rotation of S³ itself.",
    keys: state::names_of::<Hypersphere>,
    route: Stop {
        intro: "Unit quaternions are the points of S³, a sphere one dimension up, in 4-D. To see it, we \
                project it into space, the way a circle is projected onto a line and a sphere onto a plane.",
        tasks: &[
            "Watch a point go round the circle and land on the line: the same rule brings S³ into space.",
            "Drag q: −q is always on the far side. Both are the same rotation.",
            "Each coloured circle holds the rotations that point the nose at its dot. Do two circles ever \
             meet?",
            "Play the 720° turn: where is q after 360°? After 720°?",
            "Multiply by q(t) from the left, then from the right: how do the points move each time?",
            "Drag the object, then its point on S³: q and −q move together.",
        ],
    },
    label_states: &["step=1", "step=2", "step=3", "step=4", "step=5", "step=5&act=right", "step=6"],
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Hypersphere>] = &[
    Key {
        name: "step",
        read: |s, v, _| state::set(&mut s.step, state::usize_in(v, 1..=usize::from(STEPS))? as u8),
        write: |s| Some(s.step.to_string()),
    },
    Key {
        name: "rot",
        read: |s, v, w| {
            s.set_rot(state::rotation(v, w)?);
            Ok(())
        },
        write: |s| Some(format_quat_spec(s.rot)),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "proj",
        read: |s, v, _| state::set(&mut s.proj, state::projection(v)?),
        write: |s| state::projection_name(s.proj),
    },
    Key {
        name: "pole",
        read: |s, v, w| state::set(&mut s.pole, state::rotation(v, w)?),
        write: |s| (s.pole.dot(DQuat::IDENTITY).abs() < 1.0 - 1e-12).then(|| format_quat_spec(s.pole)),
    },
    Key {
        name: "fibres",
        read: |s, v, _| state::set(&mut s.fibres, state::usize_in(v, 0..=MAX_FIBRES)?),
        write: |s| Some(s.fibres.to_string()),
    },
    Key {
        name: "shells",
        read: |s, v, _| state::set(&mut s.shells, state::flag(v)?),
        write: |s| Some(if s.shells { "1" } else { "0" }.to_owned()),
    },
    Key {
        name: "act",
        read: |s, v, _| {
            let a = state::choice(v, &["none", "left", "right"])?;
            state::set(&mut s.act, Act::ALL.into_iter().find(|x| x.name() == a).unwrap_or(Act::None))
        },
        // Step 5's alone (it acts nowhere else): the other steps' views do not carry it.
        write: |s| (s.step == 5 && s.act != Act::None).then(|| s.act.name().to_owned()),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
];

const STEPS: u8 = 6;
const DEFAULT_STEP: u8 = 2;
const DEFAULT_FIBRES: usize = 8;
const MAX_FIBRES: usize = 24;
const DEFAULT_T: f64 = 0.35;
/// Seconds for a full run of `t` when playing (a 720° turn in step 4).
const PLAY_SECONDS: f64 = 8.0;
/// Seconds the stereographic ↔ orthographic blend takes.
const BLEND_SECONDS: f64 = 0.6;
/// Where the object starts in step 4, so that its great circle misses −1 (stays finite).
/// (150° about x: q and −q both in view, at radii tan(37.5°) and 1/tan(37.5°).)
const TURN_START: DQuat = DQuat::from_xyzw(0.965_925_826_289_068_3, 0.0, 0.0, 0.258_819_045_102_520_8);
/// The object's nose (body x): the fibres of step 3 are the rotations that point it one way.
const NOSE: DVec3 = DVec3::X;
/// The object's size in its view (world units).
const OBJECT_SCALE: f64 = 0.85;

/// The default rotation: 120° about a tilted axis (its point sits well inside the 180° shell).
fn default_rot() -> DQuat {
    math::quat_from_axis_angle(DVec3::new(0.3, 1.0, 0.2), 120f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

/// `act`: what multiplies every drawn point in step 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Act {
    None,
    Left,
    Right,
}

impl Act {
    const ALL: [Act; 3] = [Act::None, Act::Left, Act::Right];

    fn name(self) -> &'static str {
        match self {
            Act::None => "none",
            Act::Left => "left",
            Act::Right => "right",
        }
    }

    /// The side that step 5 shows (left when none is chosen).
    fn side(self) -> S3Side {
        if self == Act::Right { S3Side::Right } else { S3Side::Left }
    }

    /// That side in words.
    fn side_name(self) -> &'static str {
        if self == Act::Right { "right" } else { "left" }
    }
}

/// Which marked point a drag in the S³ view moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Grab {
    Q,
    MinusQ,
    /// Shift + drag: the picture turns in 4-D (the pole moves).
    Turn,
}

pub struct Hypersphere {
    step: u8,
    rot: DQuat,
    t: f64,
    playing: bool,
    last_time: Option<f64>,
    proj: S3Projection,
    /// The drawn blend, 0 (stereographic) → 1 (orthographic), easing towards `proj`.
    ortho: f64,
    pole: DQuat,
    fibres: usize,
    shells: bool,
    act: Act,
    rot_text: String,
    pole_text: String,
    text_error: Option<String>,
    grab: Option<Grab>,
    /// The view is a small embed (fewer labels, the companion as an inset).
    compact: bool,
    fibre_cache: FibreCache,
    /// Recent points of a drag on S³ (a fading trail; not state).
    trail: Vec<DQuat>,
}

impl Default for Hypersphere {
    fn default() -> Self {
        let rot = default_rot();
        Self {
            step: DEFAULT_STEP,
            rot,
            t: DEFAULT_T,
            playing: false,
            last_time: None,
            proj: S3Projection::Stereo,
            ortho: 0.0,
            pole: DQuat::IDENTITY,
            fibres: DEFAULT_FIBRES,
            shells: true,
            act: Act::None,
            rot_text: format_quat_spec(rot),
            pole_text: format_quat_spec(DQuat::IDENTITY),
            text_error: None,
            grab: None,
            compact: false,
            fibre_cache: FibreCache::default(),
            trail: Vec::new(),
        }
    }
}

impl Hypersphere {
    fn picture(&self) -> S3Picture {
        S3Picture { ortho: self.ortho, pole: self.pole }
    }

    fn set_rot(&mut self, q: DQuat) {
        if let Some(q) = math::quat_normalize(q) {
            self.rot = q;
            self.rot_text = format_quat_spec(q);
        }
    }

    /// The angle from the pole in step 1 (radians): `t` runs it from 0 to just short of −1.
    fn psi(&self) -> f64 {
        self.t * PI * 0.94
    }

    /// Step 4: the turn so far (radians, 0..4π) and the quaternion it gives.
    fn turn(&self) -> (f64, DQuat) {
        let angle = self.t * 2.0 * TAU;
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let e = math::quat_exp_axis(axis, angle * 0.5).unwrap_or(DQuat::IDENTITY);
        (angle, e * TURN_START)
    }

    /// Step 5: `q(t)`, from 1 to `rot` along slerp (`exp(u α t)`).
    fn acting(&self) -> DQuat {
        math::slerp(DQuat::IDENTITY, math::align_sign(DQuat::IDENTITY, self.rot), self.t)
    }

    /// Step 5: the rotation axis of `rot` (fibres of the acting family go along it).
    fn act_axis(&self) -> DVec3 {
        math::axis_angle_from_quat(self.rot).axis
    }

    fn go_to(&mut self, step: u8) {
        self.step = step.clamp(1, STEPS);
        if self.step == 5 && self.act == Act::None {
            self.act = Act::Left;
        }
    }

    fn animate(&mut self, time: f64) {
        let last = self.last_time.replace(time).unwrap_or(time);
        let dt = (time - last).clamp(0.0, 0.1);
        if self.playing {
            self.t = (self.t + dt / PLAY_SECONDS) % 1.0;
        }
        let target = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
        let step = dt / BLEND_SECONDS;
        self.ortho =
            if (target - self.ortho).abs() <= step { target } else { self.ortho + step.copysign(target - self.ortho) };
    }

    fn blending(&self) -> bool {
        let target = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
        (self.ortho - target).abs() > 1e-9
    }

    fn push_trail(&mut self) {
        const TRAIL: usize = 48;
        if self.trail.last().is_none_or(|l| l.dot(self.rot).abs() < 1.0 - 1e-7) {
            self.trail.push(self.rot);
        }
        if self.trail.len() > TRAIL {
            self.trail.remove(0);
        }
    }
}

impl Lesson for Hypersphere {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn after_read(&mut self, _notes: &mut Vec<String>) {
        self.pole_text = format_quat_spec(self.pole);
        self.ortho = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
    }
}

impl Scene for Hypersphere {
    fn step_caption(&self, i: usize) -> Option<&'static str> {
        let step = u8::try_from(i + 1).ok().filter(|s| *s <= STEPS)?;
        Some(step_text(step, self.act).1)
    }

    fn steps(&self) -> &'static [&'static str] {
        &STEP_TITLES
    }

    fn current_step(&self) -> Option<usize> {
        Some(usize::from(self.step.clamp(1, STEPS)) - 1)
    }

    fn show_step(&mut self, i: usize) {
        if i < usize::from(STEPS) {
            self.go_to(i as u8 + 1);
        }
    }

    fn describe(&self) -> String {
        let (title, _) = step_text(self.step, self.act);
        let what = match self.step {
            1 => format!(
                "a point {}° from 1 lands at tan(θ/2) = {}",
                fmt_num(self.psi().to_degrees(), 0),
                fmt_num((self.psi() * 0.5).tan(), 3)
            ),
            4 => {
                let (a, q) = self.turn();
                format!(
                    "turned {}° so far, quaternion {}",
                    fmt_num(a.to_degrees(), 0),
                    if q.dot(TURN_START) < 0.0 { "−q" } else { "q" }
                )
            }
            5 => {
                format!("every point multiplied on the {} by q(t) at t = {}", self.act.side_name(), fmt_num(self.t, 2))
            }
            _ => format!("the rotation is {}", super::describe_rotation(self.rot)),
        };
        format!("Step {} of {STEPS}, {title}: {what}.", self.step)
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        self.essentials_row(ui);
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.panel_rows(ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        self.animate(cx.time);
        // Reserved before the views, so their labels keep out of it; painted over them.
        let text = self.step_text_overlay(ui, rect, &cx.theme);
        if self.step == 1 {
            self.view_down(ui, rect, cx);
        } else {
            self.view_s3(ui, rect, cx);
        }
        text.paint(ui);
    }

    fn is_animating(&self) -> bool {
        self.playing || self.blending()
    }
}
