//! The quaternion scene's card under the views, as lines of text: the product term by term by
//! the slide's formula, the matrix in both forms symbol by symbol, or the axis and half-angle.

use super::{Order, Part, Quaternion, half_angle, order_relation};
use crate::math::{self, ProductTerms};
use crate::ui::Theme;
use crate::ui::figure::{Card, CardLine, CardLook};
use crate::ui::widgets::fmt_num;
use glam::{DQuat, DVec3};

/// The nine entries of the quaternion→matrix slide, symbolic, for `[x y z w]`. Index `[r][c]`
/// of the **column-vector** form (`v' = R v`, math `matrix_from_quat`); the row-vector form (the
/// slide) is its transpose.
pub(super) const SYMBOLIC_COLUMN_FORM: [[&str; 3]; 3] =
    [["1−2y²−2z²", "2xy−2wz", "2xz+2wy"], ["2xy+2wz", "1−2x²−2z²", "2yz−2wx"], ["2xz−2wy", "2yz+2wx", "1−2x²−2y²"]];

/// Evaluates a label of [`SYMBOLIC_COLUMN_FORM`] as written (`1−2y²−2z²`, `2xy−2wz`: terms
/// joined by `+`/`−`, each an optional whole coefficient times `x y z w`, `²` squaring), so
/// the tests check the strings on screen against the math core.
#[cfg(test)]
pub(super) fn eval_symbolic(label: &str, q: DQuat) -> f64 {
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
pub(super) fn num(x: f64) -> String {
    if !x.is_finite() {
        return "?".to_owned();
    }
    let s = fmt_num(x, 3);
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
    if s == "-0" { "0".to_owned() } else { s.replacen('-', "−", 1) }
}

pub(super) fn vec3(v: DVec3) -> String {
    format!("({}, {}, {})", num(v.x), num(v.y), num(v.z))
}

pub(super) fn degrees(rad: f64) -> String {
    let s = fmt_num(rad.to_degrees(), 1);
    let s = s.strip_suffix(".0").unwrap_or(&s).to_owned();
    format!("{}°", s.replacen('-', "−", 1))
}

/// `[x, y, z, w]`.
fn xyzw(q: DQuat) -> String {
    format!("[{}, {}, {}, {}]", num(q.x), num(q.y), num(q.z), num(q.w))
}

/// `q` read as its half-angle turn: "θ about n".
pub(super) fn about(q: DQuat) -> String {
    let h = half_angle(q);
    format!("{} about {}", degrees(h.theta), vec3(h.axis))
}

/// `[v, w]` as the slide writes a quaternion.
pub(super) fn slide_form(q: DQuat) -> String {
    format!("[{}, {}]", vec3(q.xyz()), num(q.w))
}

impl Quaternion {
    /// The card for the current part; only the keys while an exercise asks about them.
    pub(super) fn card(&self, compact: bool, theme: &Theme) -> Card {
        let mut lines = self.card_lines(compact, theme);
        if self.answers_hidden {
            lines.truncate(2);
        }
        Card { lines, look: CardLook::Swatched { max: if compact { 13.0 } else { 15.0 } } }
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

    pub(super) fn card_lines(&self, compact: bool, theme: &Theme) -> Vec<CardLine> {
        match self.part {
            Part::Product => self.product_lines(compact, theme),
            Part::Matrix => self.matrix_lines(compact),
            Part::Angle => self.angle_lines(compact, theme),
        }
    }

    /// The card for the product: q1, q2, and the slide's formula term by term.
    fn product_lines(&self, compact: bool, theme: &Theme) -> Vec<CardLine> {
        let (q1, q2) = (self.q1, self.q2);
        let t = ProductTerms::new(q1, q2);
        let (w1, w2) = (num(q1.w), num(q2.w));
        let (v1, v2) = (vec3(q1.xyz()), vec3(q2.xyz()));
        let mut out = Vec::new();
        if compact {
            out.push(CardLine::swatched(format!("q1 = [v1, w1] = {}", slide_form(q1)), theme.key_start()));
            out.push(CardLine::swatched(format!("q2 = [v2, w2] = {}", slide_form(q2)), theme.key_end()));
            out.push(CardLine::new("q1*q2 = [w1v2 + w2v1 + v1×v2, w1w2 − v1·v2]"));
            out.push(CardLine::new(format!("  w1v2 = {}   w2v1 = {}", vec3(t.w1v2), vec3(t.w2v1))));
            out.push(CardLine::new(format!("  v1×v2 = {v1}×{v2} = {}", vec3(t.cross))));
            out.push(CardLine::new(format!("  w1w2 − v1·v2 = {} − {} = {}", num(t.w1w2), num(t.dot), num(t.scalar()))));
            out.push(CardLine::new(format!("  q1*q2 = {}", slide_form(t.quat()))));
        } else {
            out.push(CardLine::swatched(
                format!("q1 = [v1, w1] = {}   {}", slide_form(q1), about(q1)),
                theme.key_start(),
            ));
            out.push(CardLine::swatched(
                format!("q2 = [v2, w2] = {}   {}", slide_form(q2), about(q2)),
                theme.key_end(),
            ));
            out.push(CardLine::new("q1 * q2 = [w1 v2 + w2 v1 + v1×v2,  w1 w2 − v1·v2]   (the slide's formula)"));
            out.push(CardLine::new(format!("  w1 v2  = {w1}·{v2} = {}", vec3(t.w1v2))));
            out.push(CardLine::new(format!("  w2 v1  = {w2}·{v1} = {}", vec3(t.w2v1))));
            out.push(CardLine::new(format!("  v1×v2  = {v1}×{v2} = {}", vec3(t.cross))));
            out.push(CardLine::new(format!("  w1 w2 − v1·v2 = {w1}·{w2} − {} = {}", num(t.dot), num(t.scalar()))));
            out.push(CardLine::new(format!("  q1 * q2 = {}   {}", slide_form(t.quat()), about(t.quat()))));
        }
        out.push(CardLine::swatched(self.order_line(compact), theme.foreground()));
        out
    }

    /// The card for the matrix: q = q2 * q1, and its matrix in column- and row-vector form,
    /// symbol by symbol.
    fn matrix_lines(&self, compact: bool) -> Vec<CardLine> {
        let q = self.applied();
        let col = math::to_rows(math::matrix_from_quat(q));
        let row = math::to_rows(math::matrix_from_quat_row_vector(q));
        let cell = |x: f64| format!("{:>7}", num(x));
        let mut out = vec![CardLine::new(format!("q = q2 * q1 = [x y z w] = {}", xyzw(q)))];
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
            out.push(CardLine::new(if compact { title.to_owned() } else { format!("{title}   {source}") }));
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
                out.push(CardLine::new(s));
            }
        }
        out
    }

    /// The card for the angle: q1 as (s, v), its axis and half angle, and −q1; and a note
    /// where q1 was typed with another norm.
    fn angle_lines(&self, compact: bool, theme: &Theme) -> Vec<CardLine> {
        let mut out = if compact { self.angle_lines_compact(theme) } else { self.angle_lines_full(theme) };
        if (self.typed_norm1 - 1.0).abs() > 1e-9 {
            out.push(CardLine::new(if compact {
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

    fn angle_lines_compact(&self, theme: &Theme) -> Vec<CardLine> {
        let (q1, neg) = (self.q1, -self.q1);
        let h = half_angle(q1);
        let half = 0.5 * h.theta;
        vec![
            CardLine::swatched(format!("q1 = (s, v) = ({}, {})", num(q1.w), vec3(q1.xyz())), theme.key_start()),
            CardLine::new(format!("[x y z w] = {}, |q1|² = {}", xyzw(q1), num(q1.dot(q1)))),
            CardLine::new(format!("n = {}, θ = {}, θ/2 = {}", vec3(h.axis), degrees(h.theta), degrees(half))),
            CardLine::new(format!("w = cos(θ/2) = {}", num(half.cos()))),
            CardLine::new(format!("[x y z] = sin(θ/2) n = {}", vec3(h.axis * half.sin()))),
            CardLine::new(format!("θ + 360°: −q1 = ({}, {}), same rotation", num(neg.w), vec3(neg.xyz()))),
        ]
    }

    fn angle_lines_full(&self, theme: &Theme) -> Vec<CardLine> {
        let (q1, neg) = (self.q1, -self.q1);
        let h = half_angle(q1);
        let half = 0.5 * h.theta;
        let (axis, sin) = (vec3(h.axis), half.sin());
        vec![
            CardLine::swatched(
                format!("q1 = (s, v) = s + vx i + vy j + vz k = ({}, {})", num(q1.w), vec3(q1.xyz())),
                theme.key_start(),
            ),
            CardLine::new(format!("   = [x y z w] = {},  x² + y² + z² + w² = {}", xyzw(q1), num(q1.dot(q1)))),
            CardLine::new(format!("axis n = {axis}, θ = {}, so θ/2 = {}", degrees(h.theta), degrees(half))),
            CardLine::new(format!("w = cos(θ/2) = cos({}) = {}", degrees(half), num(half.cos()))),
            CardLine::new(format!("[x y z] = sin(θ/2) n = {}·{axis} = {}", num(sin), vec3(h.axis * sin))),
            CardLine::new(format!(
                "θ + 360° → θ/2 + 180°: cos, sin flip → −q1 = ({}, {}), same rotation",
                num(neg.w),
                vec3(neg.xyz())
            )),
        ]
    }
}
