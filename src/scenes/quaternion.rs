//! `quaternion`: what a unit quaternion says (slides "Quaternion", "Quaternion Multiplication",
//! "Quaternion Example"): `q = (s, v) = [x y z w]` on the unit sphere, the axis / half-angle
//! reading, the product `q1 * q2` term by term by the slide's formula, what it does to an object
//! (apply q1, then q2: `q2 * q1` in the spec's convention) and the matrix of a quaternion in both
//! the column-vector form and the lecture's row-vector form.
//!
//! URL keys: `from` / `to` (q1, q2) or `keys` (`q1;q2`), `preset` (the slide's examples),
//! `part` (what the card under the views explains: `product`, `matrix` or `angle`). A `wxyz:` or
//! `xyzw:` key keeps its sign (so `−q` can be typed); other forms give the canonical sign.

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, HalfAngle, ProductTerms, half_angle_from_quat as half_angle};
use crate::render::Color;
use crate::render::draw::Stroke;
use crate::spec::hash::HashState;
use crate::spec::rotation::{ParsedRotation, SpecForm, format_signed_quat_spec, parse_rotation};
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use crate::ui::widgets::{MIN_VIEW_TEXT, fit_size};
use crate::ui::{Theme, View};
use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Ui, Vec2};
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
    keys: || state::names(KEYS),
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
/// A body point (on the right of the nose, above the left wing) whose path the views trace.
const TRACER: DVec3 = DVec3::new(0.62, 0.5, 0.72);
const PLANE_SCALE: f64 = 0.6;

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

/// The nine entries of the quaternion→matrix slide, symbolic, for `[x y z w]`. Index `[r][c]`
/// of the **column-vector** form (`v' = R v`, math `matrix_from_quat`); the row-vector form (the
/// slide) is its transpose.
pub(crate) const SYMBOLIC_COLUMN_FORM: [[&str; 3]; 3] =
    [["1−2y²−2z²", "2xy−2wz", "2xz+2wy"], ["2xy+2wz", "1−2x²−2z²", "2yz−2wx"], ["2xz−2wy", "2yz+2wx", "1−2x²−2y²"]];

/// Evaluates a label of [`SYMBOLIC_COLUMN_FORM`] as written (`1−2y²−2z²`, `2xy−2wz`: terms
/// joined by `+`/`−`, each an optional whole coefficient times `x y z w`, `²` squaring), so
/// the tests check the strings on screen against the math core.
#[cfg(test)]
fn eval_symbolic(label: &str, q: DQuat) -> f64 {
    let mut total = 0.0;
    let mut sign = 1.0;
    let mut rest = label;
    loop {
        let (term, tail) = rest.split_at(rest.find(['+', '−']).unwrap_or(rest.len()));
        let digits = term.chars().take_while(char::is_ascii_digit).count();
        let mut value: f64 = if digits == 0 { 1.0 } else { term[..digits].parse().unwrap_or(f64::NAN) };
        let mut last = f64::NAN;
        for ch in term[digits..].chars() {
            last = match ch {
                'x' => q.x,
                'y' => q.y,
                'z' => q.z,
                'w' => q.w,
                '²' => last,
                _ => f64::NAN, // an unknown symbol fails every comparison
            };
            value *= last;
        }
        total += sign * value;
        let mut next = tail.chars();
        sign = match next.next() {
            Some('+') => 1.0,
            Some('−') => -1.0,
            _ => return total,
        };
        rest = next.as_str();
    }
}

/// `x` with up to 3 decimals, trailing zeros trimmed, a true minus sign, never `−0`.
pub(crate) fn num(x: f64) -> String {
    if !x.is_finite() {
        return "?".to_owned();
    }
    let s = fmt_num(x, 3);
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
    if s == "-0" { "0".to_owned() } else { s.replacen('-', "−", 1) }
}

pub(crate) fn vec3(v: DVec3) -> String {
    format!("({}, {}, {})", num(v.x), num(v.y), num(v.z))
}

pub(crate) fn degrees(rad: f64) -> String {
    let s = fmt_num(rad.to_degrees(), 1);
    let s = s.strip_suffix(".0").unwrap_or(&s).to_owned();
    format!("{}°", s.replacen('-', "−", 1))
}

/// `[v, w]` as the slide writes a quaternion.
fn slide_form(q: DQuat) -> String {
    format!("[{}, {}]", vec3(q.xyz()), num(q.w))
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

/// One line of the card: text, and an optional colour swatch in front.
struct Line {
    text: String,
    swatch: Option<Color32>,
}

fn line(text: impl Into<String>) -> Line {
    Line { text: text.into(), swatch: None }
}

fn swatch_line(text: impl Into<String>, c: Color) -> Line {
    Line { text: text.into(), swatch: Some(to_egui(c)) }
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

    /// The preset that the keys still equal, if any.
    fn current_preset(&self) -> Option<Preset> {
        self.preset.filter(|p| {
            let (a, b) = p.keys();
            math::quat_norm(a - self.q1) < 1e-9 && math::quat_norm(b - self.q2) < 1e-9
        })
    }

    fn order_line(&self, compact: bool) -> String {
        let (q12, q21) = (self.slide_product(), self.applied());
        match order_relation(q12, q21) {
            Order::Equal => format!("q2 * q1 = q1 * q2 = {}: these two commute", slide_form(q21)),
            Order::Negated if compact => format!("q1 then q2 = q2 * q1 = {} = −(q1 * q2)", slide_form(q21)),
            Order::Negated => {
                format!("apply q1, then q2: q2 * q1 = {} = −(q1 * q2): the same rotation, other sign", slide_form(q21))
            }
            Order::Different(a) if compact => {
                format!("q1 then q2 = q2 * q1 = {}, {} from q1 * q2", slide_form(q21), degrees(a))
            }
            Order::Different(a) => format!(
                "apply q1, then q2: q2 * q1 = {}: a different rotation, {} from q1 * q2",
                slide_form(q21),
                degrees(a)
            ),
        }
    }

    fn card_lines(&self, compact: bool, theme: &Theme) -> Vec<Line> {
        match self.part {
            Part::Product => self.product_lines(compact, theme),
            Part::Matrix => self.matrix_lines(compact),
            Part::Angle => self.angle_lines(compact, theme),
        }
    }

    /// The card for the product: q1, q2, and the slide's formula term by term.
    fn product_lines(&self, compact: bool, theme: &Theme) -> Vec<Line> {
        let (q1, q2) = (self.q1, self.q2);
        let about = |q: DQuat| {
            let h = half_angle(q);
            format!("{} about {}", degrees(h.theta), vec3(h.axis))
        };
        let t = ProductTerms::new(q1, q2);
        let (w1, w2) = (num(q1.w), num(q2.w));
        let (v1, v2) = (vec3(q1.xyz()), vec3(q2.xyz()));
        let mut out = Vec::new();
        if compact {
            out.push(swatch_line(format!("q1 = [v1, w1] = {}", slide_form(q1)), theme.key_start()));
            out.push(swatch_line(format!("q2 = [v2, w2] = {}", slide_form(q2)), theme.key_end()));
            out.push(line("q1*q2 = [w1v2 + w2v1 + v1×v2, w1w2 − v1·v2]"));
            out.push(line(format!("  w1v2 = {}   w2v1 = {}", vec3(t.w1v2), vec3(t.w2v1))));
            out.push(line(format!("  v1×v2 = {v1}×{v2} = {}", vec3(t.cross))));
            out.push(line(format!("  w1w2 − v1·v2 = {} − {} = {}", num(t.w1w2), num(t.dot), num(t.scalar()))));
            out.push(line(format!("  q1*q2 = {}", slide_form(t.quat()))));
        } else {
            out.push(swatch_line(format!("q1 = [v1, w1] = {}   {}", slide_form(q1), about(q1)), theme.key_start()));
            out.push(swatch_line(format!("q2 = [v2, w2] = {}   {}", slide_form(q2), about(q2)), theme.key_end()));
            out.push(line("q1 * q2 = [w1 v2 + w2 v1 + v1×v2,  w1 w2 − v1·v2]   (the slide's formula)"));
            out.push(line(format!("  w1 v2  = {w1}·{v2} = {}", vec3(t.w1v2))));
            out.push(line(format!("  w2 v1  = {w2}·{v1} = {}", vec3(t.w2v1))));
            out.push(line(format!("  v1×v2  = {v1}×{v2} = {}", vec3(t.cross))));
            out.push(line(format!("  w1 w2 − v1·v2 = {w1}·{w2} − {} = {}", num(t.dot), num(t.scalar()))));
            out.push(line(format!("  q1 * q2 = {}   {}", slide_form(t.quat()), about(t.quat()))));
        }
        out.push(swatch_line(self.order_line(compact), theme.foreground()));
        out
    }

    /// The card for the matrix: q = q2 * q1, and its matrix in column- and row-vector form,
    /// symbol by symbol.
    fn matrix_lines(&self, compact: bool) -> Vec<Line> {
        let q = self.applied();
        let col = math::to_rows(math::matrix_from_quat(q));
        let row = math::to_rows(math::matrix_from_quat_row_vector(q));
        let cell = |x: f64| format!("{:>7}", num(x));
        let mut out =
            vec![line(format!("q = q2 * q1 = [x y z w] = [{}, {}, {}, {}]", num(q.x), num(q.y), num(q.z), num(q.w)))];
        let forms: [(&str, &str, [[f64; 3]; 3], bool); 2] = [
            ("column-vector form R, v' = R v", "(math matrix_from_quat)", col, false),
            (
                "row-vector form M = R transposed, v' = v M (v a row)",
                "(the slide; matrix_from_quat_row_vector)",
                row,
                true,
            ),
        ];
        for (title, source, m, transposed) in forms {
            out.push(line(if compact { title.to_owned() } else { format!("{title}   {source}") }));
            for (r, values) in m.iter().enumerate() {
                let mut s = String::from("  ");
                for c in 0..3 {
                    let (sr, sc) = if transposed { (c, r) } else { (r, c) };
                    // 11: the longest label (`1−2x²−2z²`) and two spaces.
                    s.push_str(&format!("{:<11}", SYMBOLIC_COLUMN_FORM[sr][sc]));
                }
                s.push_str("   ");
                for v in values {
                    s.push_str(&cell(*v));
                }
                out.push(line(s));
            }
        }
        out
    }

    /// The card for the angle: q1 as (s, v), its axis and half angle, and −q1.
    fn angle_lines(&self, compact: bool, theme: &Theme) -> Vec<Line> {
        let q1 = self.q1;
        let h = half_angle(q1);
        let half = 0.5 * h.theta;
        let neg = -q1;
        let xyzw = format!("[{}, {}, {}, {}]", num(q1.x), num(q1.y), num(q1.z), num(q1.w));
        let norm2 = num(q1.dot(q1));
        let mut out = if compact {
            vec![
                swatch_line(format!("q1 = (s, v) = ({}, {})", num(q1.w), vec3(q1.xyz())), theme.key_start()),
                line(format!("[x y z w] = {xyzw}, |q1|² = {norm2}")),
                line(format!("n = {}, θ = {}, θ/2 = {}", vec3(h.axis), degrees(h.theta), degrees(half))),
                line(format!("w = cos(θ/2) = {}", num(half.cos()))),
                line(format!("[x y z] = sin(θ/2) n = {}", vec3(h.axis * half.sin()))),
                line(format!("θ + 360°: −q1 = ({}, {}), same rotation", num(neg.w), vec3(neg.xyz()))),
            ]
        } else {
            vec![
                swatch_line(
                    format!("q1 = (s, v) = s + vx i + vy j + vz k = ({}, {})", num(q1.w), vec3(q1.xyz())),
                    theme.key_start(),
                ),
                line(format!("   = [x y z w] = {xyzw},  x² + y² + z² + w² = {norm2}")),
                line(format!("axis n = {}, θ = {}, so θ/2 = {}", vec3(h.axis), degrees(h.theta), degrees(half))),
                line(format!("w = cos(θ/2) = cos({}) = {}", degrees(half), num(half.cos()))),
                line(format!(
                    "[x y z] = sin(θ/2) n = {}·{} = {}",
                    num(half.sin()),
                    vec3(h.axis),
                    vec3(h.axis * half.sin())
                )),
                line(format!(
                    "θ + 360° → θ/2 + 180°: cos, sin flip → −q1 = ({}, {}), same rotation",
                    num(neg.w),
                    vec3(neg.xyz())
                )),
            ]
        };
        if (self.typed_norm1 - 1.0).abs() > 1e-9 {
            out.push(line(if compact {
                format!("typed |q1| = {}: normalized", num(self.typed_norm1))
            } else {
                format!(
                    "typed |q1| = {}: only a unit quaternion is a rotation, so q1 was normalized",
                    num(self.typed_norm1)
                )
            }));
        }
        out
    }

    /// The object, ghosts and traced paths of the left view (q1, then q2).
    fn draw_steps(&self, view: &mut View, theme: &Theme) {
        let (q1, q2) = (self.q1, self.q2);
        let q = self.applied();
        let d = &mut view.draw;
        d.airplane(DQuat::IDENTITY, PLANE_SCALE * 0.98, theme.faint().with_alpha(0.35), theme.faint().with_alpha(0.35));
        d.airplane(q1, PLANE_SCALE * 0.99, theme.key_start().with_alpha(0.45), theme.key_start().with_alpha(0.45));
        d.airplane(q, PLANE_SCALE, theme.foreground(), theme.accent());
        let h1 = half_angle(q1);
        let h2 = half_angle(q2);
        for (h, c) in [(h1, theme.key_start()), (h2, theme.key_end())] {
            if h.theta > 1e-9 {
                d.line(-h.axis * 1.45, h.axis * 1.45, Stroke::new(c.with_alpha(0.9), 2.0).dashed(0.1));
            }
        }
        let p0 = TRACER;
        let step1 = arc_points(h1, p0);
        let step2 = arc_points(h2, q1 * p0);
        d.polyline(&step1, Stroke::new(theme.key_start(), 3.0).on_top());
        d.polyline(&step2, Stroke::new(theme.key_end(), 3.0).on_top());
        d.point(p0, theme.faint(), 10.0);
        d.point(q1 * p0, theme.key_start(), 11.0);
        d.point(q * p0, theme.foreground(), 12.0);
        for (pts, name, c) in [(&step1, "q1", theme.key_start()), (&step2, "q2", theme.key_end())] {
            if let Some(mid) = pts.get(pts.len() / 2)
                && pts.len() > 2
            {
                view.label_offset(*mid, name, c, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
            }
        }
    }

    /// The right view: the product as one rotation, and −q the other way round.
    fn draw_product(&self, view: &mut View, theme: &Theme) {
        let q = self.applied();
        let d = &mut view.draw;
        d.airplane(DQuat::IDENTITY, PLANE_SCALE * 0.98, theme.faint().with_alpha(0.35), theme.faint().with_alpha(0.35));
        if self.answers_hidden {
            return;
        }
        d.airplane(q, PLANE_SCALE, theme.foreground(), theme.accent());
        let h = half_angle(q);
        let hn = half_angle(-q);
        if h.theta > 1e-9 && h.theta < std::f64::consts::TAU - 1e-9 {
            d.line(-h.axis * 1.45, h.axis * 1.45, Stroke::new(theme.foreground().with_alpha(0.8), 2.0).dashed(0.1));
            d.arrow(DVec3::ZERO, h.axis * 1.35, 0.018, theme.foreground());
        }
        let solid = arc_points(h, TRACER);
        let dashed = arc_points(hn, TRACER);
        d.polyline(&dashed, Stroke::new(theme.foreground().with_alpha(0.6), 2.5).dashed(0.09).on_top());
        d.polyline(&solid, Stroke::new(theme.foreground(), 3.0).on_top());
        d.point(TRACER, theme.faint(), 10.0);
        d.point(q * TRACER, theme.foreground(), 12.0);
        if solid.len() > 2 {
            view.label_offset(
                solid[solid.len() / 2],
                format!("q: {}", degrees(h.theta)),
                theme.foreground(),
                Vec2::new(6.0, -4.0),
                Align2::LEFT_BOTTOM,
            );
        }
        if dashed.len() > 2 {
            view.label_offset(
                dashed[dashed.len() / 2],
                format!("−q: {}", degrees(hn.theta)),
                theme.foreground(),
                Vec2::new(6.0, 4.0),
                Align2::LEFT_TOP,
            );
        }
    }
}

/// The path of `p` under a rotation by `t·θ` about `n`, `t ∈ [0, 1]` (a full turn draws the
/// whole circle). Empty when the point is on the axis or there is no turn.
fn arc_points(h: HalfAngle, p: DVec3) -> Vec<DVec3> {
    let off_axis = (p - h.axis * p.dot(h.axis)).length();
    if h.theta.abs() < 1e-9 || off_axis < 1e-6 {
        return Vec::new();
    }
    let n = ((h.theta.abs() / std::f64::consts::TAU) * 96.0).ceil().max(2.0) as usize;
    (0..=n)
        .map(|i| DQuat::from_axis_angle(h.axis, h.theta * i as f64 / n as f64) * p)
        .filter(|v| v.is_finite())
        .collect()
}

/// World axes with letters, the frame every view shares.
fn draw_axes(view: &mut View, theme: &Theme) {
    view.draw.world_axes(1.25, 0.01);
    for (a, name) in ["x", "y", "z"].iter().enumerate() {
        view.label(DVec3::AXES[a] * 1.4, *name, theme.axis(a));
    }
}

/// Paints `lines` into `rect` in the monospace font, shrinking to fit (at most `max_size`).
fn paint_card(ui: &Ui, rect: Rect, lines: &[Line], theme: &Theme, max_size: f32) {
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, to_egui(theme.background()));
    painter.line_segment([rect.left_top(), rect.right_top()], egui::Stroke::new(1.0, to_egui(theme.faint())));
    if lines.is_empty() || rect.width() < 40.0 || rect.height() < 12.0 {
        return;
    }
    let pad = 8.0;
    let swatch = 14.0;
    let probe = FontId::monospace(max_size);
    let widest = lines
        .iter()
        .map(|l| painter.layout_no_wrap(l.text.clone(), probe.clone(), theme.text()).size().x)
        .fold(1.0f32, f32::max);
    let by_width = max_size * (0.96 * (rect.width() - 2.0 * pad - swatch) / widest).min(1.0);
    let by_height = (rect.height() - 2.0 * pad) / (lines.len() as f32 * 1.22);
    let size = by_width.min(by_height).clamp(MIN_VIEW_TEXT, max_size.max(MIN_VIEW_TEXT));
    let font = FontId::monospace(size);
    let step = size * 1.22;
    let mut y = rect.top() + pad;
    for l in lines {
        if let Some(c) = l.swatch {
            let r = Rect::from_min_size(Pos2::new(rect.left() + pad, y + size * 0.2), Vec2::new(9.0, size * 0.75));
            painter.rect_filled(r, 2.0, c);
        }
        painter.text(Pos2::new(rect.left() + pad + swatch, y), Align2::LEFT_TOP, &l.text, font.clone(), theme.text());
        y += step;
    }
}

impl Scene for Quaternion {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        self.typed_norm1 = 1.0;
        state::read(KEYS, self, hash, notes);
        // The texts follow the keys as read; the preset and the typed norm stay as given.
        let (preset, norm) = (self.preset, self.typed_norm1);
        self.set_keys(self.q1, self.q2);
        (self.preset, self.typed_norm1) = (preset, norm);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.presets(ui);
        ui.separator();
        self.key_texts(ui, theme);
        if let Some(e) = &self.text_error {
            ui.label(RichText::new(e).color(theme.ink(theme.warning())));
        }
        self.key_sliders(ui, theme);
        ui.separator();
        ui.label(RichText::new("The card under the views explains:").strong());
        ui.horizontal_wrapped(|ui| {
            for p in Part::ALL {
                ui.selectable_value(&mut self.part, p, p.label());
            }
        });
        ui.separator();
        self.products(ui);
        ui.separator();
        ui.heading("The object's rotation, every way");
        crate::ui::widgets::representation_readout(
            ui,
            self.applied(),
            math::EulerSeq::from_name("xyz").unwrap_or(math::EulerSeq::ALL[0]),
            theme.ink(theme.warning()),
        );
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let compact = rect.width() < 760.0;
        let mut lines = self.card_lines(compact, &theme);
        if self.answers_hidden {
            lines.truncate(2);
        }
        let max_size = if compact { 13.0 } else { 15.0 };
        let want = lines.len() as f32 * max_size * 1.22 + 16.0;
        let card_h = want.min(rect.height() * if compact { 0.42 } else { 0.46 });
        let views_rect = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - card_h));
        let card_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - card_h), rect.max);
        let rects = split_rect(views_rect, 2);
        // While a question is open the product's view is the answer (its axis, "q: 172.6°"): it
        // waits, as the readouts do.
        let product =
            if self.answers_hidden { "as one rotation: once you answer" } else { "as one rotation q = q2 * q1" };
        let titles = ["q1 (orange), then q2 (blue)", product];
        for (i, r) in rects.iter().enumerate() {
            let mut view = cx.view(ui, egui::Id::unique(("quaternion view", i)), *r, Framing::at(5.0));
            draw_axes(&mut view, &theme);
            if i == 0 {
                self.draw_steps(&mut view, &theme);
            } else {
                self.draw_product(&mut view, &theme);
            }
            let title = titles[i];
            let size = fit_size(r.width(), title.chars().count(), 0.55, 15.0);
            let galley = ui.painter().layout_no_wrap(title.to_owned(), FontId::proportional(size), theme.text());
            let title_rect = Align2::CENTER_BOTTOM.anchor_size(r.center_bottom() - Vec2::new(0.0, 6.0), galley.size());
            crate::ui::viewport::keep_clear(ui.ctx(), title_rect);
            view.finish(ui);
            ui.painter_at(*r).galley(title_rect.min, galley, theme.text());
        }
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        paint_card(ui, card_rect, &lines, &theme, max_size);
    }

    fn steps(&self) -> &'static [&'static str] {
        &Preset::LABELS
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
        let about = |q: DQuat| {
            let h = half_angle(q);
            format!("{} about {}", degrees(h.theta), vec3(h.axis))
        };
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

/// The side panel's pieces (see [`Scene::panel`]).
impl Quaternion {
    /// The slide's examples, the current one selected.
    fn presets(&mut self, ui: &mut Ui) {
        ui.heading("The slide's examples");
        let current = self.current_preset();
        for p in Preset::ALL {
            if ui.selectable_label(current == Some(p), p.label()).clicked() {
                self.apply_preset(p);
            }
        }
    }

    /// q1 and q2 as specs (Enter applies one), each with a −q button.
    fn key_texts(&mut self, ui: &mut Ui, theme: &Theme) {
        ui.label("q1 and q2 as specs (wxyz:, xyzw:, axis-angle:, euler:…), then Enter:");
        let mut changed = None;
        for (i, name, color) in [(0, "q1", theme.key_start()), (1, "q2", theme.key_end())] {
            ui.horizontal(|ui| {
                ui.label(RichText::new(name).color(theme.ink(color)).strong());
                let text = if i == 0 { &mut self.text1 } else { &mut self.text2 };
                let resp =
                    ui.add(egui::TextEdit::singleline(text).font(egui::TextStyle::Monospace).desired_width(200.0));
                if resp.lost_focus() && ui.input(|inp| inp.key_pressed(egui::Key::Enter)) {
                    changed = Some((i, text.trim().to_owned()));
                }
                if ui
                    .button("−q")
                    .on_hover_text("Negate: the same rotation (θ + 360°), the other sheet of the double cover")
                    .clicked()
                {
                    let (a, b) = if i == 0 { (-self.q1, self.q2) } else { (self.q1, -self.q2) };
                    let norm = self.typed_norm1;
                    self.set_keys(a, b);
                    self.typed_norm1 = norm;
                }
            });
        }
        if let Some((i, text)) = changed {
            match parse_rotation(&text) {
                Ok(r) => {
                    let (q, n) = signed_quat(&r);
                    if i == 0 {
                        self.set_keys(q, self.q2);
                        self.typed_norm1 = n;
                    } else {
                        let norm = self.typed_norm1;
                        self.set_keys(self.q1, q);
                        self.typed_norm1 = norm;
                    }
                    self.text_error = r.warnings.first().cloned();
                }
                Err(e) => self.text_error = Some(e.to_string()),
            }
        }
    }

    /// q1 and q2 as w, x, y, z sliders, kept unit.
    fn key_sliders(&mut self, ui: &mut Ui, theme: &Theme) {
        egui::CollapsingHeader::new("q1 and q2 as w, x, y, z (kept unit as you slide)").show(ui, |ui| {
            let (mut a, mut b) = (self.q1, self.q2);
            let mut changed = false;
            for (name, color, key) in [("q1", theme.key_start(), &mut a), ("q2", theme.key_end(), &mut b)] {
                ui.label(RichText::new(name).color(theme.ink(color)).strong());
                changed |= crate::ui::widgets::unit_quat_sliders(ui, key);
            }
            if changed {
                self.set_keys(a, b);
            }
        });
    }

    /// Both keys and both products as [x y z w], and whether the order mattered.
    fn products(&self, ui: &mut Ui) {
        egui::Grid::new("quaternion readout").num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
            for (name, q) in [
                ("q1", self.q1),
                ("q2", self.q2),
                ("q1 * q2 (slide)", self.slide_product()),
                ("q2 * q1 (q1 then q2)", self.applied()),
            ] {
                ui.label(name);
                ui.label(RichText::new(format!("[x y z w] = [{}]", math::to_xyzw(q).map(num).join(", "))).monospace());
                ui.end_row();
            }
        });
        let (q12, q21) = (self.slide_product(), self.applied());
        ui.label(match order_relation(q12, q21) {
            Order::Equal => "Here q1 and q2 commute: both orders give the same quaternion.".to_owned(),
            Order::Negated => "Here the two orders give q and −q: opposite points of the 4-D sphere, one \
                               rotation (the views: q one way round, −q the other, to the same place)."
                .to_owned(),
            Order::Different(a) => {
                format!("Order matters: the two products are different rotations, {} apart.", degrees(a))
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> Quaternion {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn slide_example_y_then_z_is_pi_about_x_with_either_sign() {
        let s = scene("preset=y-then-z");
        // The slide: (0, (0, 1, 0)) times (0, (0, 0, 1)) = (0, (0,1,0) × (0,0,1)) = (0, (1, 0, 0)).
        let t = ProductTerms::new(s.q1, s.q2);
        assert_eq!(t.w1v2, DVec3::ZERO);
        assert_eq!(t.w2v1, DVec3::ZERO);
        assert_eq!(t.cross, DVec3::X);
        assert_eq!(t.scalar(), 0.0);
        assert_eq!(s.slide_product(), DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
        // Apply Ry(π), then Rz(π): the spec's q2 * q1 = −(slide's product).
        assert_eq!(s.applied(), DQuat::from_xyzw(-1.0, 0.0, 0.0, 0.0));
        assert_eq!(order_relation(s.slide_product(), s.applied()), Order::Negated);
        // Both are π about x, the same matrix: Rz(π) Ry(π) = Rx(π).
        let expect = math::matrix_from_elementary(2, std::f64::consts::PI)
            * math::matrix_from_elementary(1, std::f64::consts::PI);
        for q in [s.slide_product(), s.applied()] {
            let m = math::matrix_from_quat(q);
            let rx = math::matrix_from_elementary(0, std::f64::consts::PI);
            assert!(m.abs_diff_eq(expect, 1e-12) && m.abs_diff_eq(rx, 1e-12), "{m:?}");
        }
        // The views: q and −q read as 180° about −x and about +x, ending at the same point.
        let (h, hn) = (half_angle(s.applied()), half_angle(-s.applied()));
        assert!((h.theta - std::f64::consts::PI).abs() < 1e-12 && (hn.theta - std::f64::consts::PI).abs() < 1e-12);
        assert!((h.axis + DVec3::X).length() < 1e-12 && (hn.axis - DVec3::X).length() < 1e-12);
        let (a, b) = (arc_points(h, TRACER), arc_points(hn, TRACER));
        let (ea, eb) = (a.last().copied().unwrap_or(DVec3::NAN), b.last().copied().unwrap_or(DVec3::NAN));
        assert!((ea - eb).length() < 1e-9 && (ea - s.applied() * TRACER).length() < 1e-9);
    }

    #[test]
    fn single_rolls_are_cos_half_pi_sin_half_pi_axis() {
        for (p, i) in [(Preset::XRoll, 0), (Preset::YRoll, 1), (Preset::ZRoll, 2)] {
            let (q1, q2) = p.keys();
            assert_eq!(q2, DQuat::IDENTITY);
            let h = half_angle(q1);
            assert!((h.theta - std::f64::consts::PI).abs() < 1e-15);
            assert_eq!(h.axis, DVec3::AXES[i]);
            assert!(math::is_same_rotation(q1, math::quat_from_elementary(i, std::f64::consts::PI), 1e-15));
        }
        // Twice 180° about x is 360°: the product is −1, the identity rotation.
        let s = scene("preset=x-twice");
        assert_eq!(s.applied(), DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0));
        assert!(math::is_same_rotation(s.applied(), DQuat::IDENTITY, 0.0));
        assert!((half_angle(s.applied()).theta - std::f64::consts::TAU).abs() < 1e-15);
    }

    #[test]
    fn a_further_full_turn_negates_q() {
        for q in crate::math::testing::random_unit_quats(32) {
            let h = half_angle(q);
            let back = DQuat::from_axis_angle(h.axis, h.theta);
            assert!(math::quat_norm(back - q) < 1e-12, "the half-angle reading gives q back, sign included");
            let turned = DQuat::from_axis_angle(h.axis, h.theta + std::f64::consts::TAU);
            assert!(math::quat_norm(turned + q) < 1e-12, "θ + 360° gives −q");
            let hn = half_angle(-q);
            assert!((h.theta + hn.theta - std::f64::consts::TAU).abs() < 1e-12);
        }
    }

    #[test]
    fn row_vector_matrix_is_the_transpose_and_matches_the_slides_entries() {
        for q in crate::math::testing::random_unit_quats(32) {
            let col = math::matrix_from_quat(q);
            let row = math::matrix_from_quat_row_vector(q);
            assert!((row - col.transpose()).to_cols_array().iter().all(|x| x.abs() < 1e-15));
            let (c, r) = (math::to_rows(col), math::to_rows(row));
            for i in 0..3 {
                for j in 0..3 {
                    let label = SYMBOLIC_COLUMN_FORM[i][j];
                    assert!((eval_symbolic(label, q) - c[i][j]).abs() < 1e-12, "{label} at [{i}][{j}]");
                    assert!((eval_symbolic(label, q) - r[j][i]).abs() < 1e-12, "{label} transposed");
                }
            }
            // The slide's first row, row-vector form: [1−2y²−2z², 2xy+2wz, 2xz−2wy].
            let (x, y, z, w) = (q.x, q.y, q.z, q.w);
            let slide = [1.0 - 2.0 * y * y - 2.0 * z * z, 2.0 * x * y + 2.0 * w * z, 2.0 * x * z - 2.0 * w * y];
            for j in 0..3 {
                assert!((slide[j] - r[0][j]).abs() < 1e-12);
            }
        }
        // The evaluator reads what it is given (so the checks above could fail).
        let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9);
        assert!((eval_symbolic("1−2y²−2z²", q) - (1.0 - 0.08 - 0.18)).abs() < 1e-15);
        assert!((eval_symbolic("2xy−2wz", q) - (0.04 - 0.54)).abs() < 1e-15);
        assert!(eval_symbolic("2xq", q).is_nan());
    }

    #[test]
    fn state_round_trips_with_the_sign_kept() {
        let s = scene("from=wxyz:-0.5,0.5,-0.5,0.5&to=axis-angle:1,1,0,75&part=matrix");
        assert!(s.q1.w < 0.0, "a typed wxyz keeps its sign");
        assert_eq!(s.preset, Some(DEFAULT_PRESET));
        assert_eq!(s.current_preset(), None);
        let mut h = HashState::new();
        s.write_state(&mut h);
        assert_eq!(h.get("preset"), None);
        let s2 = scene(&h.to_hash_string());
        assert!(math::quat_norm(s.q1 - s2.q1) < 1e-6 && math::quat_norm(s.q2 - s2.q2) < 1e-6);
        assert_eq!(s2.part, Part::Matrix);
        // A preset writes itself and reads back.
        let p = scene("preset=z-then-y");
        let mut h = HashState::new();
        p.write_state(&mut h);
        assert_eq!(h.get("preset"), Some("z-then-y"));
        let p2 = scene(&h.to_hash_string());
        assert_eq!((p2.q1, p2.q2, p2.current_preset()), (p.q1, p.q2, Some(Preset::ZThenY)));
        // keys= sets both.
        let k = scene("keys=wxyz:0,0,0,1;wxyz:0,1,0,0");
        assert_eq!(k.applied(), (DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0) * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)));
    }

    #[test]
    fn bad_values_fall_back_with_notes() {
        let mut s = Quaternion::default();
        let mut notes = Vec::new();
        s.read_state(
            &HashState::parse("preset=w-roll&from=wxyz:0,0,0,0&to=euler:xyz:nan,0,0&part=bogus&keys=wxyz:1,0,0,0"),
            &mut notes,
        );
        assert_eq!(notes.len(), 5, "{notes:?}");
        let d = Quaternion::default();
        assert_eq!((s.q1, s.q2, s.part), (d.q1, d.q2, d.part));
        // A non-unit quaternion is normalized, with a note, and the card says so.
        let mut notes = Vec::new();
        s.read_state(&HashState::parse("from=wxyz:2,0,0,0&part=angle"), &mut notes);
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert_eq!(s.q1, DQuat::IDENTITY);
        assert!((s.typed_norm1 - 2.0).abs() < 1e-12);
        let text: Vec<String> = s.card_lines(false, &Theme { dark: false }).into_iter().map(|l| l.text).collect();
        assert!(text.iter().any(|t| t.contains("normalized")), "{text:?}");
    }

    #[test]
    fn card_numbers_are_finite_for_every_part_and_preset() {
        for p in Preset::ALL {
            for part in Part::ALL {
                for compact in [false, true] {
                    let mut s = Quaternion::default();
                    s.apply_preset(p);
                    s.part = part;
                    for l in s.card_lines(compact, &Theme { dark: true }) {
                        assert!(!l.text.contains('?') && !l.text.contains("NaN"), "{}", l.text);
                    }
                }
            }
        }
    }

    #[test]
    fn panel_and_steps_run_for_every_preset_and_part() {
        let ctx = egui::Context::default();
        let mut s = Quaternion::default();
        s.show_step(0);
        assert_eq!(s.current_preset(), Some(Preset::ALL[0]));
        let mut seen = 1;
        for i in 1..s.steps().len() {
            s.show_step(i);
            seen += 1;
            for part in Part::ALL {
                s.part = part;
                let mut out = ctx.run_ui(egui::RawInput::default(), |ui| s.panel(ui, &Theme { dark: false }));
                out.textures_delta.clear();
            }
            assert!(!s.describe().is_empty());
        }
        assert_eq!(seen, Preset::ALL.len());
    }
}
