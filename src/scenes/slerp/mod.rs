//! `slerp` (the default scene): unit quaternions live on the 4-D unit sphere S³; slerp moves
//! along the great arc between two of them at constant speed (slides "Quaternion
//! Interpolation", "SLERP"). Left: S³ projected to 3-D; right: the gimbal holding the object at
//! the same interpolated rotation; below: angular speed against t.
//!
//! Here: the info, URL keys, state and the two keys' path; `panel.rs` the side panel,
//! `picture.rs` what S³ shows (data for `ui::s3`), `view.rs` the views, drags and the plot.

mod panel;
mod picture;
#[cfg(test)]
mod tests;
mod view;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
/// How S³ is squashed into 3-D (`proj` in the URL).
use crate::math::S3Projection as Projection;
use crate::math::{self, EulerSeq, InterpMethod, RotationPath};
use crate::spec::rotation::{format_number, format_quat_spec, format_signed_quat_spec};
use crate::ui::Theme;
use crate::ui::s3::{FibreCache, S3Picture};
use crate::ui::widgets::fmt_num;
use egui::{Rect, Ui};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "slerp",
    title: "Slerp on the 4-D sphere of unit quaternions",
    tab: "Slerp",
    slides: "Quaternion Interpolation · SLERP",
    caption: "Every rotation is a unit quaternion, a point on the 4-D sphere S³, and q and −q are \
              the same rotation. Left: S³ squashed into 3-D (stereographic: the identity at the \
              centre, 180° rotations on the shell, −1 at infinity; or orthographic: drop w). \
              Slerp follows the great arc from q0 to q1 at constant speed (equal ticks); nlerp \
              normalizes the straight chord and speeds up in the middle (uneven ticks). Right: the \
              gimbal holds the object at the same rotation. Below: angular speed against t.",
    keys: state::names_of::<Slerp>,
    route: Stop {
        intro: "To turn smoothly from one orientation to another, slerp follows the great arc between \
                the two quaternions on S³ at constant speed; nlerp takes the straight chord and scales it \
                back to unit length, which runs faster in the middle.",
        tasks: &[
            "Move t and watch the ticks: equal steps along the arc. Switch to nlerp: where do they crowd?",
            "The orthographic picture drops w: the same arc seen flat.",
            "Tick Long way: slerp goes to −q1 instead and turns more than 180°.",
        ],
    },
    label_states: &["", "proj=ortho", "proj=ortho&long=1", "from=wxyz:1,0,0,0"],
};

/// The scene's URL keys (spec/rotations.md), each declared once.
static KEYS: &[Key<Slerp>] = &[
    Key {
        name: "from",
        // Signs as typed: q0 · q1 < 0 is what the long way is about.
        read: |s, v, w| state::set(&mut s.from, state::signed_rotation(v, w)?),
        write: |s| Some(format_signed_quat_spec(s.from)),
    },
    Key {
        name: "to",
        read: |s, v, w| state::set(&mut s.to, state::signed_rotation(v, w)?),
        write: |s| Some(format_signed_quat_spec(s.to)),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "method",
        read: |s, v, _| match state::method(v)? {
            m @ (InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp) => state::set(&mut s.method, m),
            m => Err(format!("this scene shows slerp, nlerp or lerp, not {}", m.name())),
        },
        write: |s| Some(s.method.name().to_owned()),
    },
    Key {
        name: "proj",
        read: |s, v, _| state::set(&mut s.proj, state::projection(v)?),
        write: |s| state::projection_name(s.proj),
    },
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "long",
        read: |s, v, _| state::set(&mut s.long_way, state::flag(v)?),
        write: |s| state::write_flag(s.long_way),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
    Key {
        name: "pole",
        read: |s, v, w| state::set(&mut s.pole, state::rotation(v, w)?),
        write: |s| s.has_pole().then(|| format_quat_spec(s.pole)),
    },
    Key {
        name: "shells",
        read: |s, v, _| state::set(&mut s.shells, state::flag(v)?),
        write: |s| state::write_flag(s.shells),
    },
    Key {
        name: "fibres",
        read: |s, v, _| state::set(&mut s.fibres, state::usize_in(v, 0..=24)?),
        write: |s| (s.fibres > 0).then(|| s.fibres.to_string()),
    },
];

/// The presenter's steps: (projection, long way).
const SLERP_STEPS: [(Projection, bool); 3] =
    [(Projection::Stereo, false), (Projection::Ortho, false), (Projection::Ortho, true)];

/// What each step shows (the caption at that step).
const STEP_CAPTIONS: [&str; 3] = [
    "S³ squashed into 3-D stereographically: the identity 1 at the centre, rotations by θ on the \
     shell of radius tan(θ/4), 180° turns on the unit sphere, −1 at infinity. Slerp follows the \
     great arc from q0 to q1 at constant speed: its ticks for equal steps of t are evenly spaced \
     and its speed (below) is flat; nlerp's ticks are not, and its speed bumps in the middle. \
     Right: the gimbal holds the object at q(t).",
    "The same arc with w dropped (orthographic): S³ lands on the unit ball, q and −q mirrored \
     through the centre. Straight lines stay straight, so the raw chord (1 − t) q0 + t q1 is the \
     dashed segment inside the ball: lerp runs along it, off the sphere (|q| < 1), and nlerp \
     pushes each point back out to the arc, unevenly.",
    "The long way round: slerp to −q1 instead of q1 — the same rotation, the other point of S³ — \
     so the arc runs more than half the great circle and the object turns more than 180°, still \
     at constant speed (the flat line below is higher). Slerp normally takes the short way by \
     flipping q1 when q0 · q1 < 0; here q1 stays on the far side.",
];

const SAMPLES: usize = 128;
const TICKS: usize = 10;

/// What a press in the S³ view grabbed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S3Grab {
    /// The q(t) marker: moves `t` along the arc.
    Marker,
    From,
    To,
    /// Shift + drag: the picture turns in 4-D (the pole moves).
    Turn,
}

/// What a drag in the gimbal view turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum DragTarget {
    Camera,
    From,
    To,
}

pub struct Slerp {
    from: DQuat,
    to: DQuat,
    t: f64,
    method: InterpMethod,
    proj: Projection,
    seq: EulerSeq,
    long_way: bool,
    playing: bool,
    last_time: Option<f64>,
    drag: DragTarget,
    from_text: String,
    to_text: String,
    text_error: Option<String>,
    /// The rotation at the centre of the S³ picture (`pole`).
    pole: DQuat,
    shells: bool,
    fibres: usize,
    s3_grab: Option<S3Grab>,
    fibre_cache: FibreCache,
    /// A question about the way or the speed is open: no arc, trail or speed plot answers it.
    answers_hidden: bool,
}

/// Default keys: 120° about y and 140° about a tilted x, far enough apart that the arc curves
/// visibly and both antipodes stay in view.
fn default_from() -> DQuat {
    math::quat_from_axis_angle(DVec3::Y, 120f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

fn default_to() -> DQuat {
    math::quat_from_axis_angle(DVec3::new(1.0, 0.0, 0.35), 140f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

impl Default for Slerp {
    fn default() -> Self {
        let (from, to) = (default_from(), default_to());
        Self {
            from,
            to,
            t: 0.35,
            method: InterpMethod::Slerp,
            proj: Projection::Stereo,
            seq: EulerSeq::from_name("xyz").unwrap_or(EulerSeq::ALL[0]),
            long_way: false,
            playing: false,
            last_time: None,
            drag: DragTarget::Camera,
            from_text: format_quat_spec(from),
            to_text: format_quat_spec(to),
            text_error: None,
            pole: DQuat::IDENTITY,
            shells: false,
            fibres: 0,
            s3_grab: None,
            fibre_cache: FibreCache::default(),
            answers_hidden: false,
        }
    }
}

/// Which way the drawn arc goes and why, for `q0·q1 = dot` (the readout follows "Long way").
fn way_note(dot: f64, long_way: bool) -> &'static str {
    match (dot < 0.0, long_way) {
        (true, false) => "q0·q1 < 0, so slerp flips q1 to −q1 (the same rotation) to take the short way.",
        (false, false) => "q0·q1 ≥ 0: q1 is already on q0's side, so slerp's arc is the short way.",
        (true, true) => "Long way: q1 is kept on the far side of S³ (q0·q1 < 0), so the arc turns the long way round.",
        (false, true) => "Long way: slerp goes to −q1 (the same rotation), so the arc turns the long way round.",
    }
}

impl Slerp {
    fn path(&self, method: InterpMethod) -> Option<RotationPath> {
        RotationPath::from_two(method, self.from, self.to, self.long_way)
    }

    /// The rotation the object shows at `t` (the raw chord is normalized: it is nlerp's).
    fn current(&self) -> DQuat {
        self.path(self.method).map_or(self.from, |p| p.eval(self.t).normalize())
    }

    fn picture(&self) -> S3Picture {
        S3Picture { pole: self.pole, ..S3Picture::of(self.proj) }
    }

    fn has_pole(&self) -> bool {
        self.pole.dot(DQuat::IDENTITY).abs() < 1.0 - 1e-12
    }

    /// q1 as drawn: on q0's side of S³ (the short way), or opposite for the long way.
    fn to_drawn(&self) -> DQuat {
        let aligned = math::align_sign(self.from, self.to);
        if self.long_way { -aligned } else { aligned }
    }

    /// The slerp arc's samples on S³ (unit: what the picture projects).
    fn arc(&self, path: &RotationPath) -> Vec<DQuat> {
        (0..=SAMPLES).map(|i| path.eval(i as f64 / SAMPLES as f64).normalize()).collect()
    }
}

impl Lesson for Slerp {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn after_read(&mut self, _notes: &mut Vec<String>) {
        self.from_text = format_signed_quat_spec(self.from);
        self.to_text = format_signed_quat_spec(self.to);
    }
}

impl Scene for Slerp {
    fn steps(&self) -> &'static [&'static str] {
        &["Slerp on S³, stereographic", "The same arc, orthographic (drop w)", "The long way round"]
    }

    fn current_step(&self) -> Option<usize> {
        SLERP_STEPS.iter().position(|s| *s == (self.proj, self.long_way))
    }

    fn step_caption(&self, i: usize) -> Option<&'static str> {
        STEP_CAPTIONS.get(i).copied()
    }

    fn title(&self) -> String {
        match (self.long_way, self.proj) {
            (false, Projection::Stereo) => INFO.title,
            (false, Projection::Ortho) => "Slerp on S³, orthographic (w dropped)",
            (true, Projection::Stereo) => "Slerp the long way round on S³",
            (true, Projection::Ortho) => "Slerp the long way round, w dropped",
        }
        .to_owned()
    }

    fn show_step(&mut self, i: usize) {
        if let Some(&(proj, long)) = SLERP_STEPS.get(i) {
            self.proj = proj;
            self.long_way = long;
        }
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn describe(&self) -> String {
        format!(
            "{} from q0 to q1{}, t = {}: rotation {}.",
            self.method.name(),
            if self.long_way { " the long way" } else { "" },
            fmt_num(self.t, 2),
            super::describe_rotation(self.current())
        )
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
        self.views(ui, rect, cx);
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}
