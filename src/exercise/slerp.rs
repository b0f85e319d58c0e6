//! Exercises of the `slerp` scene: short or long way, nlerp's speed, slerp itself.

use glam::DQuat;

use super::check::signed_spec;
use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target};
use crate::math::{quat_angle_between, slerp, slerp_long, to_canonical};
use crate::spec::rotation::format_quat_spec;

/// Two rotations at least 40° apart, canonical.
fn pair(rng: &mut Rng) -> (DQuat, DQuat) {
    loop {
        let a = rng.axis_angle(0.0, 120.0).2;
        let b = rng.axis_angle(40.0, 170.0).2;
        let d = quat_angle_between(a, b).to_degrees();
        if (40.0..=160.0).contains(&d) {
            return (to_canonical(a), to_canonical(b));
        }
    }
}

fn keys(a: DQuat, b: DQuat, method: &str) -> Vec<(&'static str, String)> {
    vec![
        ("from", format_quat_spec(a)),
        ("to", format_quat_spec(b)),
        ("method", method.to_owned()),
        ("t", "0".to_owned()),
    ]
}

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&SHORT_OR_LONG, &NLERP_FASTEST, &MIDWAY];

pub(super) static SHORT_OR_LONG: Exercise = Exercise {
    id: "slerp-way",
    scene: "slerp",
    kind: Kind::Predict,
    answer: AnswerKind::Choice,
    slide: "SLERP (any rotation is defined by 2 quaternions: pick the shortest)",
    title: "Short way or long way?",
    setup: short_or_long,
};

fn short_or_long(rng: &mut Rng, _seed: u64) -> Setup {
    let (a, b) = loop {
        let (a, b) = pair(rng);
        let (a, b) = (a * rng.sign(), b * rng.sign());
        if a.dot(b).abs() > 0.15 {
            break (a, b);
        }
    };
    let dot = a.dot(b);
    let long = dot < 0.0;
    let angle = quat_angle_between(a, b).to_degrees();
    // The keys as written (signs kept); the way itself only in the reveal.
    let mut k = keys(a, b, "slerp");
    k[0].1 = signed_spec(a);
    k[1].1 = signed_spec(b);
    let mut reveal = vec![("t", "0.5".to_owned())];
    if long {
        reveal.push(("long", "1".to_owned()));
    }
    Setup {
        question: format!(
            "Slerp exactly these two quaternions, signs as written, q(t) = q0 (q0⁻¹ q1)^t: q0 = {}, q1 = {} \
             (w, x, y, z). Does the object turn the short way (less than 180°) or the long way? Answer short or long.",
            text::quat4(a),
            text::quat4(b)
        ),
        keys: k,
        reveal,
        target: Target::Choice {
            options: vec!["short", "long"],
            correct: usize::from(long),
            why_not: if long {
                vec![
                    "slerp code usually flips q1 to take the short way, but this q(t) = q0 (q0⁻¹ q1)^t keeps the \
                     signs as written: what is the sign of q0 · q1?"
                        .to_owned(),
                    String::new(),
                ]
            } else {
                vec![
                    String::new(),
                    "the long way needs q0 · q1 < 0 with the signs as written (q1 on the far side of S³); \
                     compute the 4-D dot product"
                        .to_owned(),
                ]
            },
        },
        hints: [
            "The arc on S³ from q0 to q1 is half the turn of the object; the arc is shorter than 90° exactly when…"
                .to_owned(),
            "…q0 · q1 > 0. Compute the 4-D dot product.".to_owned(),
        ],
        why: format!(
            "q0 · q1 = {}{}: the great arc from q0 to q1 is {}° on S³, so the object turns {}. Flip q1 to −q1 (the \
             same rotation) to take the other way: {} against {}.",
            text::round(dot, 4),
            if long { " < 0" } else { " > 0" },
            text::round(dot.clamp(-1.0, 1.0).acos().to_degrees(), 2),
            if long {
                format!("the long way, {}", text::deg(360.0 - angle))
            } else {
                format!("the short way, {}", text::deg(angle))
            },
            text::deg(angle),
            text::deg(360.0 - angle)
        ),
    }
}

pub(super) static NLERP_FASTEST: Exercise = Exercise {
    id: "slerp-nlerp-fastest",
    scene: "slerp",
    kind: Kind::Predict,
    answer: AnswerKind::Number,
    slide: "Quaternion Interpolation (lerp speeds up in the middle)",
    title: "Where is nlerp fastest?",
    setup: nlerp_fastest,
};

fn nlerp_fastest(rng: &mut Rng, _seed: u64) -> Setup {
    let (a, b) = pair(rng);
    let omega = quat_angle_between(a, b) / 2.0;
    let ratio = 2.0 * (omega / 2.0).tan() / omega;
    Setup {
        question: format!(
            "Nlerp from q0 = {} to q1 = {} (w, x, y, z): normalize((1 − t) q0 + t q1). At which t in [0, 1] does the \
             object turn fastest? Answer before you press play.",
            text::quat4(a),
            text::quat4(b)
        ),
        keys: keys(a, b, "nlerp"),
        reveal: vec![("t", "0.5".to_owned())],
        target: Target::Number {
            x: 0.5,
            tol: 0.02,
            degrees: false,
            period: None,
            traps: [0.0, 1.0]
                .map(|t| (t, "at the ends nlerp is slowest: there the chord is farthest from the centre".to_owned()))
                .to_vec(),
        },
        hints: [
            "The chord's points move at an even pace; their projections onto the sphere do not.".to_owned(),
            "Swap q0 and q1 and run t backwards: the same path. What does that say about the speed curve?".to_owned(),
        ],
        why: format!(
            "t = 0.5: the chord is closest to the centre there (|(1 − t) q0 + t q1|² = 1 − 2t(1 − t)(1 − cos Ω)), so \
             its projection sweeps the arc fastest; by symmetry the speed curve is mirror-symmetric about 0.5. \
             There nlerp turns 2 tan(Ω/2)/Ω = {} times slerp's constant speed (Ω = {} on S³).",
            text::round(ratio, 4),
            text::deg(omega.to_degrees())
        ),
    }
}

pub(super) static MIDWAY: Exercise = Exercise {
    id: "slerp-at-t",
    scene: "slerp",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "SLERP (constant angular velocity along the great circle)",
    title: "Slerp at t",
    setup: midway,
};

fn midway(rng: &mut Rng, _seed: u64) -> Setup {
    let (a, b) = pair(rng);
    let t = rng.pick(&[0.25, 0.5, 0.75, 0.2, 0.4, 0.6, 0.8]);
    let q = slerp(a, b, t);
    Setup {
        question: format!(
            "Slerp (the short way) from q0 = {} to q1 = {} (w, x, y, z). Which rotation is at t = {t}? Any spec form.",
            signed_spec(a),
            signed_spec(b)
        ),
        keys: keys(a, b, "slerp"),
        reveal: vec![("t", text::num(t))],
        target: Target::Rotation {
            q,
            tol_deg: 0.5,
            rule: RotRule::Any,
            traps: vec![
                super::Trap {
                    q: slerp(a, b, 1.0 - t),
                    message: format!(
                        "that is t = {} from q0: slerp(q0, q1, t) starts at q0 at t = 0",
                        text::num(1.0 - t)
                    ),
                },
                super::Trap {
                    q: slerp_long(a, b, t),
                    message: "that is the long way round, through −q1: the short way keeps q0 · q1 ≥ 0".to_owned(),
                },
            ],
        },
        hints: [
            "slerp(q0, q1, t) = q0 (q0⁻¹ q1)^t: a rotation about one axis at constant speed.".to_owned(),
            format!(
                "q0⁻¹ q1 turns {} in all; at t = {t} the object has turned {} of it, about the same axis.",
                text::deg(quat_angle_between(a, b).to_degrees()),
                text::deg(t * quat_angle_between(a, b).to_degrees())
            ),
        ],
        why: format!(
            "slerp = (sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω with cos Ω = q0 · q1 = {}: at t = {t} it is {}.",
            text::round(a.dot(b), 4),
            format_quat_spec(q)
        ),
    }
}
