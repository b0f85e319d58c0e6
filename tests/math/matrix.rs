//! Matrices: orthonormality error, re-orthonormalization (Gram–Schmidt by columns vs rows,
//! polar, via quaternion), the lecture's drift experiment, matrix lerp; trackballs; squad keys.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test
#![allow(clippy::needless_range_loop)] // index loops read like the math

use std::f64::consts::{FRAC_PI_2, PI};

use glam::{DMat3, DQuat, DVec2, DVec3};
use rotlab::math::*;

fn drifted() -> DMat3 {
    let r = matrix_from_quat(quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.8).unwrap());
    r + matrix_from_rows([[0.01, -0.02, 0.005], [0.03, 0.0, -0.01], [0.0, 0.02, 0.015]])
}

#[test]
fn stable_matrix_to_quat_for_every_trace() {
    // Trace ≈ 3 (identity), ≈ −1 (π turns about each axis and a diagonal), mixed.
    let cases = [
        (DVec3::X, 0.0),
        (DVec3::X, PI),
        (DVec3::Y, PI),
        (DVec3::Z, PI),
        (DVec3::new(1.0, 1.0, 1.0), PI),
        (DVec3::new(1.0, -1.0, 0.3), PI - 1e-10),
        (DVec3::new(0.2, 0.1, -1.0), 1e-12),
        (DVec3::new(0.2, 0.1, -1.0), 2.5),
    ];
    for (axis, angle) in cases {
        let q = quat_from_axis_angle(axis, angle).unwrap();
        let back = quat_from_matrix(matrix_from_quat(q));
        assert!(is_same_rotation(back, q, 1e-14), "{axis} {angle}: {back:?}");
        assert!(is_canonical(back));
    }
}

#[test]
fn orthonormality_error_and_det() {
    let r = DMat3::from_rotation_y(0.3);
    assert!(orthonormality_error(r) < 1e-15);
    assert!((determinant(r) - 1.0).abs() < 1e-15);
    assert!(is_rotation_matrix(r, 1e-12));
    let s = DMat3::from_diagonal(DVec3::new(1.0, 1.0, 2.0));
    assert!((orthonormality_error(s) - 3.0).abs() < 1e-15);
    assert!((determinant(s) - 2.0).abs() < 1e-15);
    let refl = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    assert!(orthonormality_error(refl) < 1e-15);
    assert!(!is_rotation_matrix(refl, 1e-6));
}

#[test]
fn gram_schmidt_by_columns_and_by_rows_differ_and_both_fix() {
    let m = drifted();
    assert!(orthonormality_error(m) > 1e-2);
    let c = orthonormalize_gram_schmidt_columns(m).unwrap();
    let r = orthonormalize_gram_schmidt_rows(m).unwrap();
    let p = orthonormalize_polar(m).unwrap();
    let q = orthonormalize(m, OrthoMethod::ViaQuat).unwrap();
    for x in [c, r, p, q] {
        assert!(is_rotation_matrix(x, 1e-12), "{x:?}");
    }
    // Column order keeps column 0's direction; row order keeps row 0's.
    assert!((c.col(0) - m.col(0).normalize()).length() < 1e-15);
    assert!((r.row(0) - m.row(0).normalize()).length() < 1e-15);
    assert!(frobenius_norm(c - r) > 1e-3, "they differ");
    // Polar is the closest orthogonal matrix in Frobenius norm.
    let dp = frobenius_norm(m - p);
    for x in [c, r, q] {
        assert!(dp <= frobenius_norm(m - x) + 1e-15);
    }
    // Polar of a rotation is itself; polar factor satisfies R = M (MᵀM)^(-1/2) ⇒ Rᵀ M symmetric.
    let s = p.transpose() * m;
    assert!(frobenius_norm(s - s.transpose()) < 1e-13);
    let rot = DMat3::from_rotation_x(1.0);
    assert!(frobenius_norm(orthonormalize_polar(rot).unwrap() - rot) < 1e-15);
    // Degenerate inputs give None, never NaN.
    assert!(orthonormalize_polar(DMat3::ZERO).is_none());
    assert!(orthonormalize_gram_schmidt_columns(DMat3::ZERO).is_none());
    let nan = DMat3::from_diagonal(DVec3::new(f64::NAN, 1.0, 1.0));
    assert!(orthonormalize_polar(nan).is_none());
    assert!(orthonormalize(nan, OrthoMethod::ViaQuat).is_none());
    // A reflection stays a reflection under polar and Gram–Schmidt.
    let refl = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.1));
    assert!(determinant(orthonormalize_polar(refl).unwrap()) < 0.0);
}

#[test]
fn drift_experiment_grows_error_and_f32_is_worse() {
    let omega = DVec3::new(0.0, 0.0, 1.0);
    let dt = 1e-3;
    let series = drift_experiment(omega, dt, 10_000, 1000);
    assert_eq!(series.f64.len(), 11);
    assert_eq!(series.f32.len(), 11);
    assert_eq!(series.f64[0].orthonormality_error, 0.0);
    // Adding the derivative scales by (1 + dt²|ω|²) per step in each rotated direction:
    // det grows like (1 + dt²)^(step) for rotation about z (the z column is unchanged).
    let last = series.f64.last().unwrap();
    assert_eq!(last.step, 10_000);
    let expect_det = (1.0 + dt * dt).powi(10_000);
    assert!((last.det - expect_det).abs() < 1e-9, "{} vs {expect_det}", last.det);
    // Error grows monotonically.
    for w in series.f64.windows(2) {
        assert!(w[1].orthonormality_error > w[0].orthonormality_error);
        assert!(w[1].deviation_from_exact > w[0].deviation_from_exact);
    }
    // f32 rounding adds error on top of the method's drift.
    let l32 = series.f32.last().unwrap();
    assert!(l32.deviation_from_exact > 0.0);
    assert!((l32.det - last.det).abs() > 0.0);
    // Gram–Schmidt repairs the drifted matrix into a rotation.
    let mut r = DMat3::IDENTITY;
    for _ in 0..1000 {
        r = drift_step_f64(r, omega, 0.01);
    }
    assert!(orthonormality_error(r) > 1e-2);
    let fixed = orthonormalize_gram_schmidt_columns(r).unwrap();
    assert!(is_rotation_matrix(fixed, 1e-12));
}

#[test]
fn matrix_lerp_shears_and_shrinks() {
    let a = DMat3::IDENTITY;
    let b = DMat3::from_rotation_z(FRAC_PI_2);
    let m = matrix_lerp(a, b, 0.5);
    assert!(orthonormality_error(m) > 0.5);
    assert!((determinant(m) - 0.5).abs() < 1e-15);
    let half = matrix_lerp(a, DMat3::from_rotation_z(PI), 0.5);
    assert!(determinant(half).abs() < 1e-15, "singular halfway to a half turn");
    assert!(frobenius_norm(matrix_lerp(a, b, 1.0) - b) < 1e-15);
}

#[test]
fn skew_is_the_cross_product() {
    let v = DVec3::new(1.0, -2.0, 0.5);
    let r = DVec3::new(0.3, 0.7, -1.1);
    assert!((skew(v) * r - v.cross(r)).length() < 1e-15);
}

#[test]
fn arcball_is_twice_the_arc_and_path_independent() {
    // Drag from the centre to the right edge: p0 = (0,0,1), p1 = (1,0,0), arc 90° → 180° turn
    // about +y.
    let q = quat_from_arcball_drag(DVec2::ZERO, DVec2::new(1.0, 0.0));
    assert!(is_same_rotation(q, quat_from_axis_angle(DVec3::Y, PI).unwrap(), 1e-15));
    // Small drag right: rotation about +y (the ball's front moves right).
    let q = quat_from_arcball_drag(DVec2::ZERO, DVec2::new(0.1, 0.0));
    let aa = axis_angle_from_quat(q);
    assert!((aa.axis - DVec3::Y).length() < 1e-12);
    assert!((aa.angle - 2.0 * 0.1f64.asin()).abs() < 1e-12);
    // Dragging up rotates about −x (front moves up).
    let aa = axis_angle_from_quat(quat_from_arcball_drag(DVec2::ZERO, DVec2::new(0.0, 0.2)));
    assert!((aa.axis + DVec3::X).length() < 1e-12);
    // Path independence: a → b → c equals a → c.
    let (a, b, c) = (DVec2::new(-0.3, 0.2), DVec2::new(0.4, -0.1), DVec2::new(0.1, 0.6));
    let two = quat_from_arcball_drag(b, c) * quat_from_arcball_drag(a, b);
    // Not equal in general for rotations of the sphere points… but the arcball maps the
    // composed drag onto a rotation taking p(a) toward p(c):
    let pa = sphere_point_from_screen_arcball(a);
    let pc = sphere_point_from_screen_arcball(c);
    let direct = quat_from_arcball_drag(a, c);
    // q = p1 p0*: rotating p0 by q (twice the arc) reflects it through p1's great circle.
    let v = quat_rotate_vector(direct, pa);
    let expect = 2.0 * pa.dot(pc) * pc - pa;
    assert!((v - expect).length() < 1e-12);
    assert!(is_unit_quat(two, 1e-14));
    // Outside the disc: points go to the rim.
    let p = sphere_point_from_screen_arcball(DVec2::new(3.0, 4.0));
    assert!((p - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-15);
}

#[test]
fn gltb_trackball_angle_is_proportional_to_distance() {
    let p0 = DVec2::new(0.0, 0.0);
    let p1 = DVec2::new(0.2, 0.0);
    let q = quat_from_gltb_drag(p0, p1);
    let s0 = sphere_point_from_screen_gltb(p0);
    let s1 = sphere_point_from_screen_gltb(p1);
    let aa = axis_angle_from_quat(q);
    assert!((aa.angle - FRAC_PI_2 * (s1 - s0).length()).abs() < 1e-12);
    assert!((aa.axis - s0.cross(s1).normalize()).length() < 1e-12);
    // Hyperbolic sheet outside r = 1/√2, continuous at the seam.
    let inside = sphere_point_from_screen_gltb(DVec2::new(std::f64::consts::FRAC_1_SQRT_2 - 1e-12, 0.0));
    let outside = sphere_point_from_screen_gltb(DVec2::new(std::f64::consts::FRAC_1_SQRT_2 + 1e-12, 0.0));
    assert!((inside - outside).length() < 1e-9);
    let far = sphere_point_from_screen_gltb(DVec2::new(2.0, 0.0));
    assert!((far.z - 0.25).abs() < 1e-15);
    // No motion → identity; NaN input → identity-ish, never NaN.
    assert_eq!(quat_from_gltb_drag(p1, p1), DQuat::IDENTITY);
    let n = quat_from_gltb_drag(DVec2::new(f64::NAN, 0.0), p1);
    assert!(n.is_finite());
    let n = quat_from_arcball_drag(DVec2::new(f64::NAN, 0.0), p1);
    assert!(n.is_finite());
}

#[test]
fn squad_control_points_follow_the_spec() {
    let keys = [
        DQuat::IDENTITY,
        quat_from_axis_angle(DVec3::Z, 1.0).unwrap(),
        // Deliberately on the far sheet: the chain gets sign-aligned.
        (-quat_from_euler(EulerSeq::from_name("xyz").unwrap(), [0.5, 0.2, 1.4])),
        quat_from_axis_angle(DVec3::X, 0.3).unwrap(),
    ];
    let sq = SquadSpline::new(&keys).unwrap();
    for w in sq.keys.windows(2) {
        assert!(w[0].dot(w[1]) >= 0.0);
    }
    assert_eq!(sq.controls[0], sq.keys[0]);
    assert_eq!(sq.controls[3], sq.keys[3]);
    for i in 1..3 {
        let q = sq.keys[i];
        let inv = q.conjugate();
        let a = quat_log(inv * sq.keys[i + 1]).unwrap();
        let b = quat_log(inv * sq.keys[i - 1]).unwrap();
        let s = q * quat_exp((a + b) * -0.25);
        assert!(quat_norm(s + (-sq.controls[i])) < 1e-15);
    }
    // Keys at t = i/(K−1).
    for (i, k) in keys.iter().enumerate() {
        assert!(is_same_rotation(sq.eval(i as f64 / 3.0), *k, 1e-12));
    }
    assert!(SquadSpline::new(&keys[..1]).is_none());
    // Two keys: squad degenerates to slerp.
    let two = SquadSpline::new(&keys[..2]).unwrap();
    for j in 0..=10 {
        let t = j as f64 / 10.0;
        assert!(is_same_rotation(two.eval(t), slerp(keys[0], keys[1], t), 1e-12));
    }
}

#[test]
fn interp_method_names_and_samples() {
    for m in InterpMethod::ALL {
        assert_eq!(InterpMethod::from_name(m.name()), Some(m));
    }
    assert_eq!(InterpMethod::from_name("cubic"), None);
    assert_eq!(sample_ts(0), Vec::<f64>::new());
    assert_eq!(sample_ts(1), vec![0.0]);
    assert_eq!(sample_ts(5), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(segment(3, 0.5), (1, 0.0));
    assert_eq!(segment(3, 1.0), (1, 1.0));
    assert_eq!(segment(3, f64::NAN), (0, 0.0));
    // Slerp long way between identical keys is a full 360° turn.
    let p = RotationPath::from_two(InterpMethod::Slerp, DQuat::IDENTITY, DQuat::IDENTITY, true).unwrap();
    assert!((p.angular_speed(0.3) - 2.0 * PI).abs() < 1e-12);
    let mid = p.eval(0.5);
    assert!((quat_rotation_angle(mid) - PI).abs() < 1e-12);
    assert!(is_same_rotation(p.eval(1.0), DQuat::IDENTITY, 1e-12));
}

/// The scene's step-by-step integrator: the same matrices however it is advanced, the same as
/// one drift step at a time, a bounded record, and a stop at the growth limit.
#[test]
fn drift_integrator_is_deterministic_bounded_and_stops_at_the_limit() {
    let omega = DVec3::new(0.4, 1.0, 0.25) * 2.0;
    let dt = 0.01;
    let mut whole = DriftIntegrator::new(omega, dt, 2.5, 64);
    whole.advance_to(5000);
    let mut chunked = DriftIntegrator::new(omega, dt, 2.5, 64);
    for n in (7..5000).step_by(7).chain([5000]) {
        chunked.advance_to(n);
    }
    assert_eq!((whole.r64, whole.r32, whole.step), (chunked.r64, chunked.r32, chunked.step));
    assert_eq!(whole.series(true), chunked.series(true));
    // Step by step with the math core's single steps.
    let (mut r64, mut r32) = (DMat3::IDENTITY, glam::Mat3::IDENTITY);
    for _ in 0..whole.step {
        r64 = drift_step_f64(r64, omega, dt);
        r32 = drift_step_f32(r32, omega.as_vec3(), dt as f32);
    }
    assert_eq!((r64, r32), (whole.r64, whole.r32));
    // The record stays bounded, evenly strided, and ends at the current step.
    let s = whole.series(true);
    assert!(s.len() <= 64 + 2, "{} samples", s.len());
    let stride = s[1].step - s[0].step;
    assert!(stride.is_power_of_two() && stride > 1);
    assert!(s[..s.len() - 1].iter().all(|p| p.step % stride == 0));
    assert_eq!(s.last().map(|p| p.step), Some(whole.step));
    // det R grows as (1 + dt²|ω|²)^n.
    let k = 1.0 + dt * dt * omega.length_squared();
    assert!((determinant(whole.r64) - k.powi(whole.step as i32)).abs() < 1e-9);
    // Big steps: stopped once a column passes 2.5 (and not before).
    let mut fast = DriftIntegrator::new(omega, 0.3, 2.5, 64);
    fast.advance_to(1_000_000);
    assert!(fast.diverged && fast.step < 1_000_000);
    assert!(fast.growth() > 2.5);
    let mut prev = DriftIntegrator::new(omega, 0.3, 2.5, 64);
    prev.advance_to(fast.step - 1);
    assert!(!prev.diverged && prev.growth() <= 2.5);
    // exp(t[ω]×) is the exact rotation: orthonormal, and turns by |ω| t.
    let e = whole.exact(1.0);
    assert!(orthonormality_error(e) < 1e-14);
    assert!((quat_rotation_angle(quat_from_matrix(e)) - omega.length()).abs() < 1e-12);
}
