//! Exercises of the `paths` scene: Euler-angle paths against slerp (Figure 15.25).

use glam::DVec3;

use super::check::fmt_vec;
use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, Setup, Target};
use crate::math::{EulerSeq, euler_lerp, quat_angle_between, quat_from_euler_deg, slerp, to_radians3};
use crate::spec::rotation::format_euler_spec;

/// The point fixed on the object that the scene traces (object space).
const R: DVec3 = DVec3::new(1.0, 0.4, 0.3);

/// Three keys in `seq`, neighbours 30°–150° apart, whose Euler and slerp midpoints differ by ≥ 3°.
fn draw(rng: &mut Rng) -> (EulerSeq, [[f64; 3]; 3]) {
    loop {
        let seq = rng.tait_bryan_seq();
        let k = [rng.euler_deg(seq, 20.0), rng.euler_deg(seq, 20.0), rng.euler_deg(seq, 20.0)];
        let q: Vec<_> = k.iter().map(|a| quat_from_euler_deg(seq, *a)).collect();
        let ok = q.windows(2).all(|w| (30.0..=150.0).contains(&quat_angle_between(w[0], w[1]).to_degrees()));
        let gap =
            quat_angle_between(euler_lerp(seq, to_radians3(k[0]), to_radians3(k[1]), 0.5), slerp(q[0], q[1], 0.5));
        if ok && gap.to_degrees() >= 3.0 {
            return (seq, k);
        }
    }
}

fn keys(seq: EulerSeq, k: &[[f64; 3]; 3]) -> Vec<(&'static str, String)> {
    vec![
        ("seq", seq.name().to_owned()),
        ("keys", k.iter().map(|a| format_euler_spec(seq, *a)).collect::<Vec<_>>().join(";")),
        ("t", "0".to_owned()),
    ]
}

fn list(seq: EulerSeq, k: &[[f64; 3]; 3]) -> String {
    k.iter().map(|a| format_euler_spec(seq, *a)).collect::<Vec<_>>().join(", ")
}

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&EULER_VS_SLERP, &POINT_ON_PATH];

pub(super) static EULER_VS_SLERP: Exercise = Exercise {
    id: "paths-gap",
    scene: "paths",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Quaternion Interpolation (quaternion vs Euler, Figure 15.25)",
    title: "How far apart are the two interpolations?",
    setup: euler_vs_slerp,
};

fn euler_vs_slerp(rng: &mut Rng, _seed: u64) -> Setup {
    let (seq, k) = draw(rng);
    let h = rng.pick(&[0.25, 0.5, 0.75]);
    let qe = euler_lerp(seq, to_radians3(k[0]), to_radians3(k[1]), h);
    let qs = slerp(quat_from_euler_deg(seq, k[0]), quat_from_euler_deg(seq, k[1]), h);
    let gap = quat_angle_between(qe, qs).to_degrees();
    let t = h / 2.0;
    Setup {
        question: format!(
            "Keys {} at t = 0, 0.5, 1. Between the first two keys, interpolate once by lerping the Euler angles and \
             once by slerp. At t = {}, how many degrees apart are the two orientations?",
            list(seq, &k),
            text::num(t)
        ),
        keys: keys(seq, &k),
        reveal: vec![("t", text::num(t))],
        target: Target::Number { x: gap, tol: 0.5, degrees: true, period: None, traps: Vec::new() },
        hints: [
            format!("t = {} is {} of the way from key 0 to key 1.", text::num(t), text::num(h)),
            "Build both rotations at that point and take the angle of q_a⁻¹ q_b: 2 acos |q_a · q_b|.".to_owned(),
        ],
        why: format!(
            "Euler lerp: {}; slerp: {}: {} apart. Both pass through the keys, but lerping the angles is not a \
             great arc: the white and black paths part between keys.",
            crate::spec::rotation::format_quat_spec(qe),
            crate::spec::rotation::format_quat_spec(qs),
            super::check::deg_text(gap)
        ),
    }
}

pub(super) static POINT_ON_PATH: Exercise = Exercise {
    id: "paths-point",
    scene: "paths",
    kind: Kind::Compute,
    answer: AnswerKind::Vector,
    slide: "Quaternion Interpolation (quaternion vs Euler, Figure 15.25)",
    title: "Where is R on the path?",
    setup: point_on_path,
};

fn point_on_path(rng: &mut Rng, _seed: u64) -> Setup {
    let (seq, k) = draw(rng);
    let euler = rng.coin();
    let h = rng.pick(&[0.25, 0.5, 0.75]);
    let seg = rng.index(2);
    let q = if euler {
        euler_lerp(seq, to_radians3(k[seg]), to_radians3(k[seg + 1]), h)
    } else {
        slerp(quat_from_euler_deg(seq, k[seg]), quat_from_euler_deg(seq, k[seg + 1]), h)
    };
    let p = q * R;
    let t = (seg as f64 + h) / 2.0;
    let (line, how) = if euler { ("black", "lerping the Euler angles") } else { ("white", "slerp") };
    Setup {
        question: format!(
            "Keys {} at t = 0, 0.5, 1, linear interpolation. The point R = {} is fixed on the object. Where is it at \
             t = {} on the {line} path ({how})? Answer x,y,z.",
            list(seq, &k),
            text::vec3(R),
            text::num(t)
        ),
        keys: keys(seq, &k),
        reveal: vec![("t", text::num(t))],
        target: Target::Vector { v: p, tol: 0.01 },
        hints: [
            format!(
                "t = {} lies between key {seg} and key {}, a fraction {} of the way.",
                text::num(t),
                seg + 1,
                text::num(h)
            ),
            format!("Build the rotation by {how} there and apply it to R (column vector: R' = q R q*)."),
        ],
        why: format!(
            "The rotation at t = {} is {}; it takes R to {}.",
            text::num(t),
            crate::spec::rotation::format_quat_spec(q),
            fmt_vec(p)
        ),
    }
}
