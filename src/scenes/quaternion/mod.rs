//! `quaternion`: what a unit quaternion says (slides "Quaternion", "Quaternion Multiplication",
//! "Quaternion Example"): `q = (s, v) = [x y z w]` on the unit sphere, the axis / half-angle
//! reading, the product `q1 * q2` term by term by the slide's formula, what it does to an object
//! (apply q1, then q2: `q2 * q1` in the spec's convention) and the matrix of a quaternion in both
//! the column-vector form and the lecture's row-vector form.
//!
//! URL keys: `from` / `to` (q1, q2) or `keys` (`q1;q2`), `preset` (the slide's examples),
//! `part` (what the card under the views explains: `product`, `matrix` or `angle`). A `wxyz:` or
//! `xyzw:` key keeps its sign (so `−q` can be typed); other forms give the canonical sign.

//!
//! Here: the info, URL keys, presets and state; `card.rs` the card's lines, `panel.rs` the side
//! panel, `view.rs` the two views.

mod card;
mod panel;
#[cfg(test)]
mod tests;
mod view;

use card::{about, degrees, num, slide_form};

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, half_angle_from_quat as half_angle};
use crate::spec::rotation::{ParsedRotation, SpecForm, format_signed_quat_spec};
use crate::ui::Theme;
use egui::{Rect, Ui};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "quaternion",
    title: "Quaternions: half-angles, products, matrices",
    tab: "Quaternions",
    slides: "Quaternion · Quaternion Multiplication · Quaternion Example",
    caption: "A unit quaternion q = (s, v) = [x y z w] with x² + y² + z² + w² = 1 is a rotation by θ \
              about the unit axis n: w = cos(θ/2), [x y z] = sin(θ/2) n. Half angles: turning a \
              further 360° adds 180° to θ/2 and flips every sign, so q and −q are the same rotation. \
              Left: the object after q1 (orange ghost), then after q2. Right: the same result as one \
              rotation. The card multiplies by the slide's formula, term by term. Rotating by q1 and \
              then q2 is q2 * q1 here (column vectors, v' = q v q*); the slide writes q1 * q2. For \
              the slide's Ry(π) then Rz(π) the two orders give (0, (−1, 0, 0)) and (0, (1, 0, 0)): \
              q and −q, both 180° about x.",
    keys: state::names_of::<Quaternion>,
    route: Stop {
        intro: "A unit quaternion (cos θ/2, sin θ/2 n) is the rotation by θ about n. Multiplying quaternions \
                composes rotations, the order matters, and q and −q are the same rotation.",
        tasks: &[
            "X-roll of π: q = (0, 1, 0, 0). Why is w = 0?",
            "Y-roll of π: compare its quaternion with the x-roll's.",
            "Z-roll of π: which number moved?",
            "Ry(π) then Rz(π): the slide writes q1 q2, but applying q1 then q2 is q2 q1. How do they differ?",
            "Rz(π) then Ry(π): the other order. Is it the same rotation?",
            "X-roll twice: 360° gives q = −1. Is the object back where it started?",
        ],
    },
    label_states: &["", "preset=x-twice&part=angle", "part=matrix"],
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Quaternion>] = &[
    // A preset sets both keys; `keys`, `from` and `to` then override them.
    Key {
        name: "preset",
        read: |s, v, _| match Preset::from_name(v) {
            Some(p) => {
                s.apply_preset(p);
                Ok(())
            }
            None => Err(format!("expected one of {}", Preset::ALL.map(Preset::name).join(", "))),
        },
        write: |s| s.current_preset().map(|p| p.name().to_owned()),
    },
    Key {
        name: "keys",
        read: |s, v, w| match &state::rotation_list(v, w)?[..] {
            [a, b] => {
                (s.q1, s.typed_norm1) = signed_quat(a);
                s.q2 = signed_quat(b).0;
                Ok(())
            }
            list => Err(format!("need 2 specs (q1;q2), got {}", list.len())),
        },
        write: |_| None,
    },
    Key {
        name: "from",
        read: |s, v, w| {
            (s.q1, s.typed_norm1) = signed_quat(&state::parsed_rotation(v, w)?);
            Ok(())
        },
        write: |s| Some(format_signed_quat_spec(s.q1)),
    },
    Key {
        name: "to",
        read: |s, v, w| state::set(&mut s.q2, signed_quat(&state::parsed_rotation(v, w)?).0),
        write: |s| Some(format_signed_quat_spec(s.q2)),
    },
    Key {
        name: "part",
        read: |s, v, _| {
            let p = state::choice(v, &["product", "matrix", "angle"])?;
            state::set(&mut s.part, Part::ALL.into_iter().find(|x| x.name() == p).unwrap_or(Part::Product))
        },
        write: |s| Some(s.part.name().to_owned()),
    },
];

/// What the card under the views explains.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Product,
    Matrix,
    Angle,
}

impl Part {
    const ALL: [Part; 3] = [Part::Product, Part::Matrix, Part::Angle];

    fn name(self) -> &'static str {
        match self {
            Part::Product => "product",
            Part::Matrix => "matrix",
            Part::Angle => "angle",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Part::Product => "q1 * q2, term by term",
            Part::Matrix => "quaternion → matrix",
            Part::Angle => "axis and half-angle",
        }
    }
}

/// The slide "Quaternion Example", as (q1, q2) pairs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Preset {
    XRoll,
    YRoll,
    ZRoll,
    YThenZ,
    ZThenY,
    XTwice,
}

impl Preset {
    const ALL: [Preset; 6] =
        [Preset::XRoll, Preset::YRoll, Preset::ZRoll, Preset::YThenZ, Preset::ZThenY, Preset::XTwice];

    fn name(self) -> &'static str {
        match self {
            Preset::XRoll => "x-roll",
            Preset::YRoll => "y-roll",
            Preset::ZRoll => "z-roll",
            Preset::YThenZ => "y-then-z",
            Preset::ZThenY => "z-then-y",
            Preset::XTwice => "x-twice",
        }
    }

    /// What each preset shows, in the order of [`Preset::ALL`] (the presenter's steps).
    const LABELS: [&'static str; 6] = [
        "X-roll of π",
        "Y-roll of π",
        "Z-roll of π",
        "Ry(π) followed by Rz(π) (the slide)",
        "Rz(π) followed by Ry(π)",
        "X-roll of π twice: 360° gives −1",
    ];

    fn label(self) -> &'static str {
        // The variants are declared in the order of `ALL`.
        Self::LABELS[self as usize]
    }

    fn from_name(s: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name() == s)
    }

    /// `(q1, q2)`, exact: `(cos(π/2), sin(π/2) n) = (0, n)`.
    fn keys(self) -> (DQuat, DQuat) {
        let roll = |i: usize| {
            let n = DVec3::AXES[i];
            DQuat::from_xyzw(n.x, n.y, n.z, 0.0)
        };
        match self {
            Preset::XRoll => (roll(0), DQuat::IDENTITY),
            Preset::YRoll => (roll(1), DQuat::IDENTITY),
            Preset::ZRoll => (roll(2), DQuat::IDENTITY),
            Preset::YThenZ => (roll(1), roll(2)),
            Preset::ZThenY => (roll(2), roll(1)),
            Preset::XTwice => (roll(0), roll(0)),
        }
    }
}

const DEFAULT_PRESET: Preset = Preset::YThenZ;

/// What each preset step shows (the caption at that step), in the order of `Preset::ALL`.
const STEP_CAPTIONS: [&str; 6] = [
    "q1 = (0, (1, 0, 0)) is the quaternion of a half turn about x: w = cos(θ/2) = cos 90° = 0, and the axis x scaled \
     by sin 90° = 1 (q2 = 1 does nothing). Left: the object after q1 (orange ghost), then after \
     q2; right: the same as one rotation. Under the views, the card works q1 * q2 term by term.",
    "q1 = (0, (0, 1, 0)): the quaternion of a half turn about y, the lecture's Ry(π). Only the vector part says which \
     axis; w = 0 says the angle is 180°. Compare the X-roll: the same angle, another axis.",
    "q1 = (0, (0, 0, 1)): a half turn about z, Rz(π). Each half turn is a pure vector quaternion, \
     i, j or k: the next two steps multiply two of them.",
    "The slide's example: Ry(π), then Rz(π). Applying q1 then q2 is q2 * q1 = k j = −i = (0, (−1, 0, \
     0)) with our column vectors; the slide's q1 * q2 = j k = i = (0, (1, 0, 0)). The two are q and \
     −q: the same rotation, 180° about x, and the card works the product term by term.",
    "The other order: Rz(π), then Ry(π) is j k = i = (0, (1, 0, 0)), the negative of the step \
     before. Half turns about perpendicular axes commute as rotations, but their quaternions differ \
     in sign: ij = −ji.",
    "A half turn about x twice: i i = −1 = (−1, (0, 0, 0)). A 360° turn leaves every object as it \
     was, yet its quaternion is −1, not 1: θ/2 has reached 180°. Turning another 360° brings it \
     back to 1.",
];

/// How `q1 * q2` (the slide's written order) relates to `q2 * q1` (apply q1, then q2).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Order {
    /// The two commute (same axis, or one is ±1).
    Equal,
    /// `q2 * q1 = −(q1 * q2)`: the same rotation with the other sign.
    Negated,
    /// Different rotations, this many radians apart.
    Different(f64),
}

fn order_relation(q12: DQuat, q21: DQuat) -> Order {
    let d = |a: DQuat, b: DQuat| math::quat_norm(a - b);
    if d(q12, q21) < 1e-9 {
        Order::Equal
    } else if d(q12, -q21) < 1e-9 {
        Order::Negated
    } else {
        Order::Different(math::quat_angle_between(q12, q21))
    }
}

/// The unit quaternion of a parsed spec, keeping the sign of a typed `wxyz:`/`xyzw:`; also the
/// typed norm (1 for other forms).
fn signed_quat(r: &ParsedRotation) -> (DQuat, f64) {
    if let SpecForm::Quat { raw, .. } = &r.form {
        let q = math::quat_from_wxyz(*raw);
        if let Some(u) = math::quat_normalize(q) {
            return (u, math::quat_norm(q));
        }
    }
    (r.quat, 1.0)
}

/// One of the two keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Which {
    Q1,
    Q2,
}

pub struct Quaternion {
    q1: DQuat,
    q2: DQuat,
    /// A question about q1 and q2 is open: the card shows the keys, not their product.
    answers_hidden: bool,
    /// Norm of q1 as typed (a non-unit quaternion is normalized).
    typed_norm1: f64,
    preset: Option<Preset>,
    part: Part,
    text1: String,
    text2: String,
    text_error: Option<String>,
}

impl Default for Quaternion {
    fn default() -> Self {
        let (q1, q2) = DEFAULT_PRESET.keys();
        Self {
            q1,
            q2,
            typed_norm1: 1.0,
            preset: Some(DEFAULT_PRESET),
            part: Part::Product,
            text1: format_signed_quat_spec(q1),
            text2: format_signed_quat_spec(q2),
            text_error: None,
            answers_hidden: false,
        }
    }
}

impl Quaternion {
    /// The slide's written product `q1 * q2`.
    fn slide_product(&self) -> DQuat {
        self.q1 * self.q2
    }

    /// "Apply q1, then q2": `q2 * q1` (the spec's convention), what the object shows.
    fn applied(&self) -> DQuat {
        math::quat_compose(self.q1, self.q2)
    }

    fn set_keys(&mut self, q1: DQuat, q2: DQuat) {
        self.q1 = q1;
        self.q2 = q2;
        self.typed_norm1 = 1.0;
        self.text1 = format_signed_quat_spec(q1);
        self.text2 = format_signed_quat_spec(q2);
        self.text_error = None;
    }

    fn apply_preset(&mut self, p: Preset) {
        let (a, b) = p.keys();
        self.set_keys(a, b);
        self.preset = Some(p);
    }

    fn key(&self, which: Which) -> DQuat {
        match which {
            Which::Q1 => self.q1,
            Which::Q2 => self.q2,
        }
    }

    /// Sets one key, the other kept; q1's typed norm becomes `norm1` where given, else stays.
    fn set_key(&mut self, which: Which, q: DQuat, norm1: Option<f64>) {
        let kept = self.typed_norm1;
        match which {
            Which::Q1 => self.set_keys(q, self.q2),
            Which::Q2 => self.set_keys(self.q1, q),
        }
        self.typed_norm1 = norm1.unwrap_or(kept);
    }

    /// The preset that the keys still equal, if any.
    fn current_preset(&self) -> Option<Preset> {
        self.preset.filter(|p| {
            let (a, b) = p.keys();
            math::quat_norm(a - self.q1) < 1e-9 && math::quat_norm(b - self.q2) < 1e-9
        })
    }
}

impl Lesson for Quaternion {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn fresh() -> Self {
        Self { typed_norm1: 1.0, ..Self::default() }
    }

    fn after_read(&mut self, _notes: &mut Vec<String>) {
        // The texts follow the keys as read; the preset and the typed norm stay as given.
        let (preset, norm) = (self.preset, self.typed_norm1);
        self.set_keys(self.q1, self.q2);
        (self.preset, self.typed_norm1) = (preset, norm);
    }
}

impl Scene for Quaternion {
    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        panel::panel(self, ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        view::view(self, ui, rect, cx);
    }

    fn steps(&self) -> &'static [&'static str] {
        &Preset::LABELS
    }

    fn step_caption(&self, i: usize) -> Option<&'static str> {
        STEP_CAPTIONS.get(i).copied()
    }

    fn current_step(&self) -> Option<usize> {
        self.current_preset().and_then(|p| Preset::ALL.iter().position(|x| *x == p))
    }

    fn show_step(&mut self, i: usize) {
        if let Some(p) = Preset::ALL.get(i) {
            self.apply_preset(*p);
        }
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn describe(&self) -> String {
        if self.answers_hidden {
            // The products are the open question's answer: a screen reader hears them later too.
            return format!(
                "q1 = {} ({}), q2 = {} ({}).",
                slide_form(self.q1),
                about(self.q1),
                slide_form(self.q2),
                about(self.q2)
            );
        }
        format!(
            "q1 = {} ({}), q2 = {} ({}). Slide's product q1 * q2 = {}; applying q1 then q2 gives q2 * q1 = {}, {}.",
            slide_form(self.q1),
            about(self.q1),
            slide_form(self.q2),
            about(self.q2),
            slide_form(self.slide_product()),
            slide_form(self.applied()),
            about(self.applied())
        )
    }
}
