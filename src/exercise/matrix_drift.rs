//! Exercises of the `matrix-drift` scene: R += dt [ω]× R drifts; element-wise lerp is no rotation.

use glam::Mat3;

use super::rng::Rng;
use super::text::{self, round};
use super::{AnswerKind, Exercise, Kind, Setup, Target};
use crate::math::{drift_step_f32, orthonormality_error};

/// Rates (°/s) and steps (s) the drift exercises draw from.
const RATES: [f64; 4] = [45.0, 90.0, 180.0, 360.0];
const DTS: [f64; 6] = [0.002, 0.005, 0.01, 0.02, 0.05, 0.1];

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&STEPS_TO_DRIFT, &DET_AFTER_STEPS, &LERP_DET];

pub(super) static STEPS_TO_DRIFT: Exercise = Exercise {
    id: "drift-steps",
    scene: "matrix-drift",
    kind: Kind::Predict,
    answer: AnswerKind::Number,
    slide: "Rotation Matrix (drifting matrices)",
    title: "When does the matrix stop being a rotation?",
    setup: steps_to_drift,
};

/// Steps of `R += dt [ω]× R` in f32 from I until ‖RᵀR − I‖_F first exceeds `limit` (at most `max`).
pub fn f32_steps_past(omega: glam::DVec3, dt: f64, limit: f64, max: usize) -> Option<usize> {
    let (o, d) = (omega.as_vec3(), dt as f32);
    let mut r = Mat3::IDENTITY;
    for n in 1..=max {
        r = drift_step_f32(r, o, d);
        if orthonormality_error(r.as_dmat3()) > limit {
            return Some(n);
        }
    }
    None
}

fn drift_keys(axis: glam::DVec3, rate: f64, dt: f64) -> Vec<(&'static str, String)> {
    vec![
        ("part", "drift".to_owned()),
        ("axis", text::csv3(axis)),
        ("rate", text::num(rate)),
        ("dt", text::num(dt)),
        ("spf", "1".to_owned()),
        ("steps", "0".to_owned()),
    ]
}

fn steps_to_drift(rng: &mut Rng, _seed: u64) -> Setup {
    let axis = rng.axis();
    // ‖RᵀR − I‖_F = √2 ((1 + dt²|ω|²)^n − 1): draw until it passes 1e-3 after 10 to 3000 steps.
    let (rate, dt, n) = loop {
        let rate = rng.pick(&RATES);
        let dt = rng.pick(&DTS);
        let x = dt * rate.to_radians();
        let n_exact = (1.0 + 1e-3 / 2f64.sqrt()).ln() / (x * x).ln_1p();
        if (10.0..=3000.0).contains(&n_exact) {
            let omega = axis.normalize() * rate.to_radians();
            if let Some(n) = f32_steps_past(omega, dt, 1e-3, 4000) {
                break (rate, dt, n as f64);
            }
        }
    };
    let x2 = (dt * rate.to_radians()).powi(2);
    Setup {
        question: format!(
            "R starts at I and is spun by adding its derivative, R += dt [ω]× R, in f32, with ω = {rate}°/s about \
             {} and dt = {dt} s. After how many steps does ‖RᵀR − I‖ (Frobenius) first pass 1e-3? Answer before \
             you press play.",
            text::vec3(axis)
        ),
        keys: drift_keys(axis, rate, dt),
        reveal: vec![("steps", format!("{n}"))],
        target: Target::Number { x: n, tol: (0.03 * n).max(1.0), degrees: false, period: None, traps: Vec::new() },
        hints: [
            "Each step multiplies R by M = I + dt [ω]×, so RᵀR picks up MᵀM = I − dt² [ω]×² every step.".to_owned(),
            format!(
                "‖RᵀR − I‖ = √2 ((1 + dt²|ω|²)^n − 1) with dt|ω| in radians: here dt²|ω|² = {}. Solve for n.",
                text::num(x2)
            ),
        ],
        why: format!(
            "MᵀM = I − dt²[ω]×² stretches the plane perpendicular to ω by 1 + dt²|ω|² = 1 + {} per step, so \
             ‖RᵀR − I‖ = √2 ((1 + dt²|ω|²)^n − 1) passes 1e-3 at n = ln(1 + 1e-3/√2) / ln(1 + dt²|ω|²) ≈ {}; \
             the f32 run crosses it at step {n}. The drift is the method (forward Euler), not rounding: f64 drifts \
             the same way.",
            text::num(x2),
            round((1.0 + 1e-3 / 2f64.sqrt()).ln() / x2.ln_1p(), 1)
        ),
    }
}

pub(super) static DET_AFTER_STEPS: Exercise = Exercise {
    id: "drift-det",
    scene: "matrix-drift",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Rotation Matrix (drifting matrices)",
    title: "The determinant of a drifting matrix",
    setup: det_after_steps,
};

fn det_after_steps(rng: &mut Rng, _seed: u64) -> Setup {
    let axis = rng.axis();
    let (rate, dt, n, det) = loop {
        let rate = rng.pick(&RATES);
        let dt = rng.pick(&DTS);
        let n = rng.pick(&[10.0, 20.0, 50.0, 100.0, 200.0, 500.0]);
        let x2 = (dt * rate.to_radians()).powi(2);
        let det = (n * x2.ln_1p()).exp();
        if (1.02..=2.2).contains(&det) {
            break (rate, dt, n, det);
        }
    };
    Setup {
        question: format!(
            "R starts at I and takes {n} steps of R += dt [ω]× R with ω = {rate}°/s about {} and dt = {dt} s. \
             What is det R then (in exact arithmetic)?",
            text::vec3(axis)
        ),
        keys: drift_keys(axis, rate, dt),
        reveal: vec![("steps", format!("{n}"))],
        target: Target::Number {
            x: det,
            tol: 0.002 * det,
            degrees: false,
            period: None,
            traps: vec![(
                1.0,
                "1 is a rotation's determinant, but I + dt [ω]× is no rotation: each step multiplies det by \
                 1 + dt²|ω|²"
                    .to_owned(),
            )],
        },
        hints: [
            "Each step multiplies R by I + dt [ω]×; the determinant of a product is the product of determinants."
                .to_owned(),
            "det(I + dt [ω]×) = 1 + dt²|ω|² (its eigenvalues are 1 and 1 ± i dt|ω|), with |ω| in rad/s.".to_owned(),
        ],
        why: format!(
            "det(I + dt [ω]×) = 1 + dt²|ω|² = 1 + {}, so after {n} steps det R = (1 + dt²|ω|²)^{n} = {}: the object \
             grows though every step \"only adds the derivative\".",
            text::num((dt * rate.to_radians()).powi(2)),
            text::num(det)
        ),
    }
}

pub(super) static LERP_DET: Exercise = Exercise {
    id: "drift-lerp-det",
    scene: "matrix-drift",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Rotation Matrix (difficult to interpolate)",
    title: "Lerping matrices entry by entry",
    setup: lerp_det,
};

fn lerp_det(rng: &mut Rng, _seed: u64) -> Setup {
    let (axis, theta, _) = rng.axis_angle(60.0, 170.0);
    let t = rng.pick(&[0.25, 0.5, 0.75]);
    let c = theta.to_radians().cos();
    let det = (1.0 - t) * (1.0 - t) + 2.0 * t * (1.0 - t) * c + t * t;
    Setup {
        question: format!(
            "Interpolate entry by entry from I to the rotation by {} : M = (1 − t) I + t R at t = {t}. What is \
             det M? (A rotation would have 1.)",
            text::about(axis, theta)
        ),
        keys: vec![
            ("part", "lerp".to_owned()),
            ("from", "wxyz:1,0,0,0".to_owned()),
            ("to", text::axis_angle(axis, theta)),
            ("t", "0".to_owned()),
        ],
        reveal: vec![("t", text::num(t))],
        target: Target::Number {
            x: det,
            tol: 0.002,
            degrees: false,
            period: None,
            traps: vec![(
                1.0,
                "1 is a rotation's determinant; a mix of two rotations' entries is no rotation".to_owned(),
            )],
        },
        hints: [
            "In a frame with the rotation axis first, R has eigenvalues 1 and e^{±iθ}; so does the lerp's M, \
             mixed with I."
                .to_owned(),
            "det M = 1 · |(1 − t) + t e^{iθ}|² = (1 − t)² + 2t(1 − t) cos θ + t².".to_owned(),
        ],
        why: format!(
            "det M = (1 − t)² + 2t(1 − t) cos θ + t² = {} at t = {t}, θ = {}: the lerp shrinks the object (at \
             θ = 180°, t = 0.5 it is flat). Lerped matrices are not rotations; repair them or interpolate \
             quaternions.",
            text::num(det),
            text::deg(theta)
        ),
    }
}
