//! Exercises of the `quaternion` scene: half angles, products and their order, q and −q.

use super::check::signed_spec;
use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target, Trap};
use crate::math::{quat_angle_between, quat_compose, quat_from_elementary};
use crate::spec::rotation::{format_axis_angle_spec, format_quat_spec};

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&PRODUCT, &OTHER_QUATERNION, &ANGLE, &ORDER];

pub(super) static PRODUCT: Exercise = Exercise {
    id: "quat-product",
    scene: "quaternion",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "Quaternion Multiplication",
    title: "q1 then q2",
    setup: product,
};

fn product(rng: &mut Rng, _seed: u64) -> Setup {
    let (q1, q2) = loop {
        let q1 = rng.axis_angle(60.0, 150.0).2;
        let q2 = rng.axis_angle(60.0, 150.0).2;
        if quat_angle_between(q2 * q1, q1 * q2).to_degrees() > 5.0 {
            break (q1, q2);
        }
    };
    let q = quat_compose(q1, q2);
    Setup {
        question: format!(
            "Rotate by q1 = {}, then by q2 = {} (w, x, y, z). Give the one quaternion that does both (any spec form).",
            text::quat4(q1),
            text::quat4(q2)
        ),
        keys: vec![("part", "product".to_owned()), ("from", signed_spec(q1)), ("to", signed_spec(q2))],
        reveal: Vec::new(),
        target: Target::Rotation {
            q,
            tol_deg: 0.5,
            rule: RotRule::Any,
            traps: vec![Trap { q: q1 * q2, message: "that is q1 * q2: the order is reversed".to_owned() }],
        },
        hints: [
            "With column vectors (v' = q v q*), q1 then q2 is q2 * q1: the first rotation stands on the right."
                .to_owned(),
            "[v2, w2] * [v1, w1] = [w2 v1 + w1 v2 + v2 × v1, w2 w1 − v2 · v1].".to_owned(),
        ],
        why: format!(
            "q2 * q1 = {} (= {}). The slide writes q1 * q2, which here is {} — a different rotation, {} away.",
            format_quat_spec(q),
            format_axis_angle_spec(q),
            format_quat_spec(q1 * q2),
            super::check::deg_text(quat_angle_between(q, q1 * q2).to_degrees())
        ),
    }
}

pub(super) static OTHER_QUATERNION: Exercise = Exercise {
    id: "quat-other",
    scene: "quaternion",
    kind: Kind::Make,
    answer: AnswerKind::Rotation,
    slide: "Quaternion (q and −q)",
    title: "The other quaternion of a rotation",
    setup: other_quaternion,
};

fn other_quaternion(rng: &mut Rng, _seed: u64) -> Setup {
    let q = rng.axis_angle(30.0, 170.0).2 * rng.sign();
    Setup {
        question: format!(
            "q = {} (w, x, y, z) is one of the two unit quaternions of its rotation. Give the other one (wxyz:… or \
             xyzw:…).",
            text::quat4(q)
        ),
        keys: vec![("part", "angle".to_owned()), ("from", signed_spec(q))],
        reveal: vec![("from", signed_spec(-q))],
        target: Target::Rotation {
            q: -q,
            tol_deg: 0.5,
            rule: RotRule::Signed,
            traps: vec![Trap { q, message: "that is q itself; the other one is a different point of S³".to_owned() }],
        },
        hints: [
            "Turning a further 360° gives the same rotation; what does it do to θ/2?".to_owned(),
            "θ/2 grows by 180°, so cos(θ/2) and sin(θ/2) both change sign.".to_owned(),
        ],
        why: format!(
            "−q = {}: a rotation by θ + 360° about the same axis, so every component changes sign. q v q* = (−q) v \
             (−q)*, so both are the same rotation: unit quaternions cover the rotations twice.",
            signed_spec(-q)
        ),
    }
}

pub(super) static ANGLE: Exercise = Exercise {
    id: "quat-angle",
    scene: "quaternion",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Quaternion (scalar part = cos θ/2)",
    title: "The angle of a quaternion",
    setup: angle,
};

fn angle(rng: &mut Rng, _seed: u64) -> Setup {
    let q = rng.axis_angle(20.0, 170.0).2 * rng.sign();
    let v = glam::DVec3::new(q.x, q.y, q.z);
    let theta = 2.0 * v.length().atan2(q.w).to_degrees();
    Setup {
        question: format!(
            "q = {} (w, x, y, z). By what angle θ (degrees) does it rotate about the axis n = (x, y, z) / |(x, y, z)|?",
            text::quat4(q)
        ),
        keys: vec![("part", "angle".to_owned()), ("from", signed_spec(q))],
        reveal: Vec::new(),
        target: Target::Number {
            x: theta,
            tol: 0.5,
            degrees: true,
            period: Some(360.0),
            traps: vec![
                (theta / 2.0, "that is θ/2: w = cos(θ/2), so the angle is twice atan2(|v|, w)".to_owned()),
                (-theta, "that is the angle about −n; the axis asked for is n = (x, y, z) / |(x, y, z)|".to_owned()),
            ],
        },
        hints: [
            "w = cos(θ/2) and (x, y, z) = sin(θ/2) n.".to_owned(),
            format!(
                "|(x, y, z)| = {} = sin(θ/2), w = {} = cos(θ/2): θ/2 = atan2(|v|, w).",
                text::round(v.length(), 4),
                text::round(q.w, 4)
            ),
        ],
        why: format!(
            "θ = 2 atan2(|v|, w) = {}{}",
            text::round(theta, 3),
            if q.w < 0.0 {
                format!("°: w < 0, so more than 180° about n, which is {}° about −n.", text::round(360.0 - theta, 3))
            } else {
                "°.".to_owned()
            }
        ),
    }
}

pub(super) static ORDER: Exercise = Exercise {
    id: "quat-order",
    scene: "quaternion",
    kind: Kind::Predict,
    answer: AnswerKind::Choice,
    slide: "Quaternion Example (Ry(π) followed by Rz(π))",
    title: "Two half-turns: which quaternion?",
    setup: order,
};

const NAMES: [&str; 3] = ["x", "y", "z"];

fn order(rng: &mut Rng, seed: u64) -> Setup {
    let (a, b) = if seed == 0 {
        (1, 2)
    } else {
        let a = rng.index(3);
        (a, (a + 1 + rng.index(2)) % 3)
    };
    let unit = |i: usize| quat_from_elementary(i, std::f64::consts::PI);
    let (qa, qb) = (unit(a), unit(b));
    let p = qb * qa;
    let c = 3 - a - b;
    let comp = [p.x, p.y, p.z][c];
    let options = vec!["+x", "-x", "+y", "-y", "+z", "-z"];
    let correct = 2 * c + usize::from(comp < 0.0);
    Setup {
        question: order_question(a, b),
        keys: vec![("part", "product".to_owned()), ("from", signed_spec(qa)), ("to", signed_spec(qb))],
        reveal: Vec::new(),
        target: Target::Choice { why_not: order_why_not(options.len(), correct, a, b), options, correct },
        hints: [
            "First then second is second * first. Use ij = k, jk = i, ki = j and ji = −k, kj = −i, ik = −j.".to_owned(),
            format!("The product is {} * {} with i, j, k for x, y, z.", ["i", "j", "k"][b], ["i", "j", "k"][a]),
        ],
        why: order_why(a, b, p, seed),
    }
}

/// The pure quaternion of a half turn about axis `i` (x, y, z), as `(0, (…))` text.
fn half_turn_text(i: usize) -> String {
    let mut v = [0.0; 3];
    v[i] = 1.0;
    format!("(0, ({}, {}, {}))", v[0], v[1], v[2])
}

/// [`ORDER`]'s question: a half turn about axis `a`, then one about axis `b`.
fn order_question(a: usize, b: usize) -> String {
    format!(
        "R{}(π) is {} and R{}(π) is {}. Rotate by R{}(π), then by R{}(π). Which quaternion is that, with our \
         column vectors? +x means (0, (1, 0, 0)), −x (0, (−1, 0, 0)), and so on: answer one of +x, -x, +y, -y, \
         +z, -z.",
        NAMES[a],
        half_turn_text(a),
        NAMES[b],
        half_turn_text(b),
        NAMES[a],
        NAMES[b]
    )
}

/// Why each of the `n` options `±x, ±y, ±z` (in that order) is wrong, empty for `correct`: the
/// other sign on the third axis is the other order of the product, an option on axis `a` or `b`
/// is one of the factors.
fn order_why_not(n: usize, correct: usize, a: usize, b: usize) -> Vec<String> {
    let c = 3 - a - b;
    (0..n)
        .map(|i| {
            let (axis, minus) = (i / 2, i % 2 == 1);
            if i == correct {
                String::new()
            } else if axis == c {
                // The same axis, the other sign: the other order of the product.
                format!(
                    "that is {} * {}, first times second: the slide's row-vector order. With column \
                     vectors the second rotation stands on the left; both orders are 180° about {} \
                     (q and −q)",
                    ["i", "j", "k"][a],
                    ["i", "j", "k"][b],
                    NAMES[c]
                )
            } else {
                format!(
                    "a half turn about {}{} is one of the two factors, not their product: two half \
                     turns about perpendicular axes make a half turn about the third axis, {}",
                    if minus { "−" } else { "" },
                    NAMES[axis],
                    NAMES[c]
                )
            }
        })
        .collect()
}

/// [`ORDER`]'s explanation of the product `p = q_b q_a`; the first exercise (seed 0) is the
/// slide's own example, so it also says what the slide computed.
fn order_why(a: usize, b: usize, p: glam::DQuat, seed: u64) -> String {
    let c = 3 - a - b;
    let comp = [p.x, p.y, p.z][c];
    format!(
        "q2 * q1 = {} * {} = {}{}: (0, {}). The other order gives its negative; both are 180° about {}: q and \
         −q.{}",
        ["i", "j", "k"][b],
        ["i", "j", "k"][a],
        if comp < 0.0 { "−" } else { "" },
        ["i", "j", "k"][c],
        text::vec3(glam::DVec3::new(p.x, p.y, p.z)),
        NAMES[c],
        if seed == 0 { " The slide multiplies q1 * q2 = j k = i = (0, (1, 0, 0)): the row-vector order." } else { "" }
    )
}
