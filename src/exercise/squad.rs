//! Exercises of the `squad` scene: Shoemake's control points; slerp's corners at the keys.

use glam::DQuat;

use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target};
use crate::math::{SquadSpline, quat_angle_between};
use crate::spec::rotation::format_quat_spec;

/// `n` keys, neighbours 40°–150° apart.
fn chain(rng: &mut Rng, n: usize) -> Vec<DQuat> {
    loop {
        let keys: Vec<DQuat> = (0..n).map(|_| rng.axis_angle(0.0, 150.0).2).collect();
        if keys.windows(2).all(|w| (40.0..=150.0).contains(&quat_angle_between(w[0], w[1]).to_degrees())) {
            return keys;
        }
    }
}

fn keys_value(keys: &[DQuat]) -> String {
    keys.iter().map(|q| format_quat_spec(*q)).collect::<Vec<_>>().join(";")
}

fn list(keys: &[DQuat]) -> String {
    keys.iter().enumerate().map(|(i, q)| format!("q{i} = {}", text::quat4(*q))).collect::<Vec<_>>().join(", ")
}

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&CONTROL_POINT, &SLERP_SPEED];

pub(super) static CONTROL_POINT: Exercise = Exercise {
    id: "squad-control",
    scene: "squad",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "SLERP (to interpolate more than two points: Shoemake)",
    title: "Squad's inner control point",
    setup: control_point,
};

fn control_point(rng: &mut Rng, _seed: u64) -> Setup {
    let keys = chain(rng, 3);
    // Three non-zero keys always make a spline.
    let s1 = SquadSpline::new(&keys).map_or(keys[1], |sp| sp.controls[1]);
    Setup {
        question: format!(
            "Keys {} (w, x, y, z). What is squad's inner control point s1 at q1? Any spec form.",
            list(&keys)
        ),
        keys: vec![("keys", keys_value(&keys)), ("method", "squad".to_owned()), ("t", "0".to_owned())],
        reveal: vec![("t", "0.5".to_owned())],
        target: Target::Rotation { q: s1, tol_deg: 0.5, rule: RotRule::Any, traps: Vec::new() },
        hints: [
            "Shoemake: s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4), keys sign-aligned first."
                .to_owned(),
            "log of a unit quaternion (cos(θ/2), sin(θ/2) n) is (0, θ/2 · n); exp turns it back.".to_owned(),
        ],
        why: format!(
            "s1 = q1 exp(−(log(q1⁻¹ q2) + log(q1⁻¹ q0)) / 4) = {}: it bends the curve through q1 so that the \
             angular velocity runs on smoothly (C¹) from one segment to the next.",
            format_quat_spec(s1)
        ),
    }
}

pub(super) static SLERP_SPEED: Exercise = Exercise {
    id: "squad-slerp-speed",
    scene: "squad",
    kind: Kind::Predict,
    answer: AnswerKind::Number,
    slide: "SLERP (to interpolate more than two points)",
    title: "Slerp key to key: the speed after a key",
    setup: slerp_speed,
};

fn slerp_speed(rng: &mut Rng, _seed: u64) -> Setup {
    let n = rng.pick(&[3usize, 4]);
    let keys = loop {
        let k = chain(rng, n);
        let a: Vec<f64> = k.windows(2).map(|w| quat_angle_between(w[0], w[1]).to_degrees()).collect();
        if a.windows(2).all(|p| (p[0] - p[1]).abs() > 10.0) {
            break k;
        }
    };
    let seg = rng.index(n - 1);
    let angle = quat_angle_between(keys[seg], keys[seg + 1]).to_degrees();
    let speed = angle * (n - 1) as f64;
    let t_mid = (seg as f64 + 0.5) / (n - 1) as f64;
    Setup {
        question: format!(
            "Slerp from key to key through {} at the key times 0, 1/{m}, …, 1 (t ∈ [0, 1]). What is the angular \
             speed, in degrees per unit t, between key {seg} and key {}? Answer before you look at the plot.",
            list(&keys),
            seg + 1,
            m = n - 1
        ),
        keys: vec![("keys", keys_value(&keys)), ("method", "slerp".to_owned()), ("t", "0".to_owned())],
        reveal: vec![("t", text::num(t_mid))],
        target: Target::Number {
            x: speed,
            tol: (0.01 * speed).max(0.5),
            degrees: false,
            period: None,
            traps: vec![(
                angle,
                format!(
                    "that is the angle between the keys; it is covered in 1/{} of t, so per unit t it is more",
                    n - 1
                ),
            )],
        },
        hints: [
            "Slerp turns at a constant rate on each segment: the segment's angle over its length in t.".to_owned(),
            format!("The segment is 1/{} of t long; the angle between the keys is 2 acos |q_i · q_(i+1)|.", n - 1),
        ],
        why: format!(
            "The keys are {} apart and the segment lasts 1/{} of t: {} °/t. The rate jumps at every interior key \
             (other segments have other angles): slerp key to key has corners; squad, the spline and min-accel \
             do not.",
            text::deg(angle),
            n - 1,
            text::round(speed, 3)
        ),
    }
}
