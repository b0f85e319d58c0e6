//! Exercises of the `gimbal` scene: gimbal lock.

use super::check::{gimbal_state, locked_triple};
use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, Setup, Target};
use crate::math::{EulerSeq, quat_angle_between, quat_from_euler_deg};
use crate::spec::rotation::format_euler_spec;

const AXIS: [&str; 3] = ["x", "y", "z"];

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&LOCK, &SAME_EFFECT];

pub(super) static LOCK: Exercise = Exercise {
    id: "gimbal-lock",
    scene: "gimbal",
    kind: Kind::Make,
    answer: AnswerKind::State,
    slide: "Gimbal Lock (occurs when two axes are aligned)",
    title: "Put the gimbal in lock",
    setup: lock,
};

fn keys(seq: EulerSeq, a: [f64; 3]) -> Vec<(&'static str, String)> {
    vec![("seq", seq.name().to_owned()), ("rot", format_euler_spec(seq, a))]
}

fn lock(rng: &mut Rng, _seed: u64) -> Setup {
    let seq = rng.extrinsic_seq();
    let start = rng.euler_deg(seq, 25.0);
    let locked = locked_triple(seq, start, false);
    let singular = seq.singular_middle_angles().map(f64::to_degrees);
    let ax = seq.axes();
    Setup {
        question: format!(
            "The {} gimbal stands at ({}, {}, {}). Turn only the middle ring ({}) until the gimbal locks: two \
             ring axes line up and one degree of freedom is gone. Within 1°.",
            seq.name(),
            text::num(start[0]),
            text::num(start[1]),
            text::num(start[2]),
            AXIS[ax[1]]
        ),
        keys: keys(seq, start),
        reveal: keys(seq, locked),
        target: Target::GimbalLock { seq, start, tol_deg: 1.0 },
        hints: [
            "Lock comes when the middle ring turns the inner ring's axis onto the outer ring's axis.".to_owned(),
            format!(
                "For {} ({}) that is a middle angle of {} or {}.",
                seq.name(),
                if seq.is_proper() { "proper Euler" } else { "Tait–Bryan" },
                text::deg(singular[0]),
                text::deg(singular[1])
            ),
        ],
        why: format!(
            "At a middle angle of {} the first axis ({}) is turned onto the third ({}): turning the outer or the \
             inner ring then does the same thing, and no ring can turn the object about the axis perpendicular to \
             both. {} is the state.",
            text::deg(locked[1]),
            AXIS[ax[0]],
            AXIS[ax[2]],
            gimbal_state(seq, locked)
        ),
    }
}

pub(super) static SAME_EFFECT: Exercise = Exercise {
    id: "gimbal-same-effect",
    scene: "gimbal",
    kind: Kind::Predict,
    answer: AnswerKind::Number,
    slide: "Gimbal Lock (if Rot y = 90, Rot z == −Rot x)",
    title: "At lock, two rings do one job",
    setup: same_effect,
};

fn same_effect(rng: &mut Rng, seed: u64) -> Setup {
    let seq = if seed == 0 { EulerSeq::ALL[0] } else { rng.tait_bryan_seq() };
    let mid = if seed == 0 { 90.0 } else { rng.pick(&[90.0, -90.0]) };
    let a = [rng.step(-150.0, 150.0, 10.0), mid, rng.step(-150.0, 150.0, 10.0)];
    let d = rng.pick(&[10.0, 20.0, 30.0, 40.0, -10.0, -20.0, -30.0]);
    let q = quat_from_euler_deg(seq, [a[0] + d, a[1], a[2]]);
    let k = if quat_angle_between(q, quat_from_euler_deg(seq, [a[0], a[1], a[2] + d])) < 1e-9 { d } else { -d };
    let ax = seq.axes();
    let (first, third) = (AXIS[ax[0]], AXIS[ax[2]]);
    Setup {
        question: format!(
            "The {} gimbal is locked at ({}, {}, {}). Adding {} to the first angle ({first}) moves the object \
             exactly as adding k to the third angle ({third}) would. What is k (degrees)?",
            seq.name(),
            text::num(a[0]),
            text::num(a[1]),
            text::num(a[2]),
            text::deg(d)
        ),
        keys: keys(seq, a),
        // At the question's own lock, the demonstration with δ = k: its ghosts "θ3 + δ" and
        // "θ1 ± δ" (that is θ1 + d) are one orientation.
        reveal: vec![("demo", "1".to_owned()), ("delta", text::num(k))],
        target: Target::Number { x: k, tol: 0.5, degrees: true, period: Some(360.0), traps: Vec::new() },
        hints: [
            format!(
                "At lock the middle ring has turned the {first} axis onto the {third} axis: do they now point the \
                 same way or opposite ways?"
            ),
            format!(
                "Turn the {first} axis by the middle rotation ({} about {}) and compare it with {third}.",
                text::deg(a[1]),
                AXIS[ax[1]]
            ),
        ],
        why: format!(
            "The middle rotation by {} turns the {first} axis onto {} the {third} axis, so the first and third \
             rings turn about one line{}: adding {} to the first angle is adding {} to the third. (The slide's \
             \"Rot z == −Rot x\" is xyz at +90°.)",
            text::deg(a[1]),
            if k == d { "" } else { "minus" },
            if k == d { ", the same way" } else { ", opposite ways" },
            text::deg(d),
            text::deg(k)
        ),
    }
}
