//! Exercises of the `hypersphere` scene: S³, the double cover, multiplication as a 4-D rotation.

use super::check::signed_spec;
use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target, Trap};
use crate::math::quat_rotation_angle;
use crate::spec::rotation::format_quat_spec;

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&TO_THE_POLE, &DOUBLE_COVER, &SHELL];

pub(super) static TO_THE_POLE: Exercise = Exercise {
    id: "s3-pole",
    scene: "hypersphere",
    kind: Kind::Make,
    answer: AnswerKind::Rotation,
    slide: "Quaternion (a 4-D unit vector on the hypersphere)",
    title: "Left-multiply q to the pole",
    setup: to_the_pole,
};

fn to_the_pole(rng: &mut Rng, _seed: u64) -> Setup {
    let q = rng.axis_angle(40.0, 160.0).2 * rng.sign();
    let p = q.conjugate();
    Setup {
        question: format!(
            "Left multiplication by a unit quaternion p turns all of S³: x ↦ p x. Which p moves q = {} (w, x, y, z) \
             to the pole 1 = (1, 0, 0, 0)? On S³ the sign matters: answer wxyz:… or xyzw:….",
            text::quat4(q)
        ),
        keys: vec![
            ("step", "5".to_owned()),
            ("act", "left".to_owned()),
            ("rot", "wxyz:1,0,0,0".to_owned()),
            ("t", "1".to_owned()),
        ],
        reveal: vec![("rot", format_quat_spec(p))],
        target: Target::Rotation {
            q: p,
            tol_deg: 0.5,
            rule: RotRule::Signed,
            traps: vec![
                Trap { q: -p, message: "that moves q to −1, the antipode of the pole".to_owned() },
                Trap { q, message: "that is q itself: p q = q², not 1".to_owned() },
            ],
        },
        hints: [
            "You need p q = 1: p is the inverse of q.".to_owned(),
            "For a unit quaternion the inverse is the conjugate: (w, −x, −y, −z).".to_owned(),
        ],
        why: format!(
            "p = q⁻¹ = q* = {}: then p q = q* q = |q|² = 1. −q* would take q to −1 (the same rotation as 1, but the \
             opposite point of S³).",
            signed_spec(p)
        ),
    }
}

pub(super) static DOUBLE_COVER: Exercise = Exercise {
    id: "s3-double-cover",
    scene: "hypersphere",
    kind: Kind::Predict,
    answer: AnswerKind::Number,
    slide: "Quaternion (q and −q: the double cover)",
    title: "Keep turning: where on S³?",
    setup: double_cover,
};

fn double_cover(rng: &mut Rng, _seed: u64) -> Setup {
    let (axis, theta, _) = rng.axis_angle(20.0, 160.0);
    let turns = rng.pick(&[1.0, 2.0, 3.0]);
    let phi = theta + 360.0 * turns;
    let w = (phi.to_radians() / 2.0).cos();
    Setup {
        question: format!(
            "An object turns about {} from 0° on, and its quaternion (cos(φ/2), sin(φ/2) n) moves on S³. At φ = {} \
             (that is {} plus {}×360°), what is the w component?",
            text::vec3(axis),
            text::deg(phi),
            text::deg(theta),
            turns
        ),
        keys: vec![("step", "4".to_owned()), ("rot", text::axis_angle(axis, theta))],
        reveal: Vec::new(),
        target: Target::Number {
            x: w,
            tol: 0.01,
            degrees: false,
            period: None,
            traps: vec![
                (
                    phi.to_radians().cos(),
                    "that is cos φ: the quaternion's w is cos(φ/2) — it turns half as fast as the object".to_owned(),
                ),
                (
                    (theta.to_radians() / 2.0).cos(),
                    format!("that is w at {}: the extra turns flip the sign each 360°", text::deg(theta)),
                ),
            ],
        },
        hints: [
            "The quaternion uses half the angle: 360° of turning is 180° along the great circle of S³.".to_owned(),
            "Each extra 360° flips the sign of the quaternion; 720° brings it back.".to_owned(),
        ],
        why: format!(
            "w = cos(φ/2) = cos({}) = {}: {} full turn(s) {} the sign of cos(θ/2) = {}. The object looks the same \
             either way (q and −q), but the path on S³ closes only after 720°.",
            text::deg(phi / 2.0),
            text::round(w, 4),
            turns,
            if turns == 2.0 { "keep" } else { "flip" },
            text::round((theta.to_radians() / 2.0).cos(), 4)
        ),
    }
}

pub(super) static SHELL: Exercise = Exercise {
    id: "s3-shell",
    scene: "hypersphere",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Quaternion (the unit hypersphere)",
    title: "On which shell?",
    setup: shell,
};

fn shell(rng: &mut Rng, _seed: u64) -> Setup {
    let q = rng.axis_angle(20.0, 175.0).2;
    let theta = quat_rotation_angle(q);
    let r = (theta / 4.0).tan();
    Setup {
        question: format!(
            "The stereographic view projects S³ from −1: a rotation by θ lands on the sphere of radius tan(θ/4). \
             On which radius does q = {} (w, x, y, z) sit?",
            text::quat4(q)
        ),
        keys: vec![("step", "2".to_owned()), ("shells", "1".to_owned()), ("rot", format_quat_spec(q))],
        reveal: Vec::new(),
        target: Target::Number {
            x: r,
            tol: 0.005,
            degrees: false,
            period: None,
            traps: vec![
                (
                    (theta / 2.0).tan(),
                    "that is tan(θ/2): the stereographic radius is tan(θ/4), a quarter of θ".to_owned(),
                ),
                (
                    (theta / 2.0).sin(),
                    "that is |(x, y, z)| = sin(θ/2), where q sits with w dropped (orthographic); stereographic is \
                     tan(θ/4)"
                        .to_owned(),
                ),
            ],
        },
        hints: [
            "First the rotation angle: w = cos(θ/2).".to_owned(),
            format!("θ = 2 acos({}) = {}°; now tan(θ/4).", text::round(q.w, 4), text::round(theta.to_degrees(), 2)),
        ],
        why: format!(
            "θ = {}, r = tan(θ/4) = {} (= |v| / (1 + w), the stereographic image's length): the identity sits in the \
             middle, 180° turns on the unit sphere, and −1 at infinity.",
            text::deg(theta.to_degrees()),
            text::round(r, 4)
        ),
    }
}
