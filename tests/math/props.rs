//! Property tests: round trips between every representation, for random rotations and for the
//! hard cases (angles 0, ±90°, 180°, 1e-9 from gimbal lock, w ≈ 0, w ≈ −1, 2π − ε).

#![allow(clippy::needless_range_loop)] // index loops read like the math

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DQuat, DVec3};
use proptest::prelude::*;
use rotlab::math::*;

const TOL: f64 = 1e-12;

fn cfg() -> ProptestConfig {
    ProptestConfig { cases: 256, ..ProptestConfig::default() }
}

/// Uniform-ish random unit quaternion (normalized 4-vector away from 0).
fn random_quat() -> impl Strategy<Value = DQuat> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("non-zero", |(x, y, z, w)| x * x + y * y + z * z + w * w > 1e-3)
        .prop_map(|(x, y, z, w)| DQuat::from_xyzw(x, y, z, w).normalize())
}

fn hard_angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(FRAC_PI_2),
        Just(-FRAC_PI_2),
        Just(PI),
        Just(-PI),
        Just(FRAC_PI_2 + 1e-9),
        Just(FRAC_PI_2 - 1e-9),
        Just(-FRAC_PI_2 + 1e-9),
        Just(1e-9),
        Just(PI - 1e-9),
        Just(TAU - 1e-9),
        Just(TAU - 1e-15),
        -PI..PI,
    ]
}

fn seq_strategy() -> impl Strategy<Value = EulerSeq> {
    (0usize..24).prop_map(|i| EulerSeq::ALL[i])
}

/// Hard-case quaternions: Euler angles from the hard set, w ≈ 0, w ≈ −1.
fn hard_quat() -> impl Strategy<Value = DQuat> {
    prop_oneof![
        (seq_strategy(), hard_angle(), hard_angle(), hard_angle())
            .prop_map(|(s, a, b, c)| quat_from_euler(s, [a, b, c])),
        // w ≈ 0 (rotations by ~π), both signs of w.
        (random_quat(), prop_oneof![Just(0.0), Just(1e-9), Just(-1e-9), Just(1e-15)]).prop_map(
            |(q, w): (DQuat, f64)| {
                let v = DVec3::new(q.x, q.y, q.z).normalize_or(DVec3::X);
                let s = (1.0 - w * w).sqrt();
                DQuat::from_xyzw(v.x * s, v.y * s, v.z * s, w)
            }
        ),
        // w ≈ −1 (near-identity on the other sheet).
        (random_quat(), prop_oneof![Just(0.0), Just(1e-9), Just(1e-6)]).prop_map(|(q, e): (DQuat, f64)| {
            let v = DVec3::new(q.x, q.y, q.z).normalize_or(DVec3::X) * e;
            DQuat::from_xyzw(v.x, v.y, v.z, -(1.0 - e * e).sqrt())
        }),
        Just(DQuat::IDENTITY),
        Just(DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)),
        Just(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)),
        Just(DQuat::from_xyzw(0.0, 0.0, -1.0, 0.0)),
    ]
}

fn any_quat() -> impl Strategy<Value = DQuat> {
    prop_oneof![random_quat(), hard_quat()]
}

fn same(a: DQuat, b: DQuat) -> bool {
    is_same_rotation(a, b, TOL)
}

proptest! {
    #![proptest_config(cfg())]

    #[test]
    fn matrix_round_trip(q in any_quat()) {
        let m = matrix_from_quat(q);
        prop_assert!(orthonormality_error(m) < 1e-14);
        prop_assert!((determinant(m) - 1.0).abs() < 1e-14);
        let back = quat_from_matrix(m);
        prop_assert!(is_unit_quat(back, 1e-15));
        prop_assert!(is_canonical(back));
        prop_assert!(same(back, q), "{q:?} -> {back:?}");
        // Rotating a vector agrees.
        let v = DVec3::new(0.3, -0.5, 0.8);
        prop_assert!((m * v - quat_rotate_vector(q, v)).length() < 1e-14);
    }

    #[test]
    fn axis_angle_and_rotvec_round_trip(q in any_quat()) {
        let aa = axis_angle_from_quat(q);
        prop_assert!(aa.angle >= 0.0 && aa.angle <= PI);
        prop_assert!((aa.axis.length() - 1.0).abs() < 1e-15);
        let back = quat_from_axis_angle(aa.axis, aa.angle).unwrap();
        prop_assert!(same(back, q));
        let rv = rotvec_from_quat(q);
        prop_assert!(rv.length() <= PI + 1e-15);
        let back = quat_from_rotvec(rv).unwrap();
        prop_assert!(is_unit_quat(back, 1e-15));
        prop_assert!(same(back, q), "{q:?} rotvec {rv:?} -> {back:?}");
        let m = matrix_from_axis_angle(aa.axis, aa.angle).unwrap();
        prop_assert!(same(quat_from_matrix(m), q));
    }

    #[test]
    fn euler_round_trip_all_sequences(q in any_quat()) {
        for s in EulerSeq::ALL {
            let e = euler_from_quat(s, q);
            let [a, b, c] = e.angles;
            prop_assert!(a > -PI && a <= PI && c > -PI && c <= PI);
            if s.is_proper() {
                prop_assert!((0.0..=PI).contains(&b));
            } else {
                prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&b));
            }
            let back = quat_from_euler(s, e.angles);
            prop_assert!(is_unit_quat(back, 1e-15));
            if e.gimbal_lock {
                prop_assert_eq!(c, 0.0);
                // Third angle forced to 0: exact only at exact lock; within the lock
                // tolerance (scipy's 1e-7 on the middle angle) of the singularity otherwise.
                prop_assert!(quat_angle_between(back, q) <= 2.0 * GIMBAL_LOCK_TOL + TOL);
            } else {
                prop_assert!(same(back, q), "{s} {q:?} -> {:?} -> {back:?}", e.angles);
            }
            // With lock detection only at exact singularity, every case round-trips to 1e-12.
            let e0 = euler_from_quat_with_tol(s, q, 0.0);
            let back0 = quat_from_euler(s, e0.angles);
            prop_assert!(same(back0, q), "{s} tol=0 {q:?} -> {:?}", e0.angles);
            // Through the matrix too.
            let em = euler_from_matrix(s, matrix_from_quat(q));
            prop_assert_eq!(em.gimbal_lock, e.gimbal_lock);
        }
    }

    #[test]
    fn euler_angles_recovered_in_principal_range(
        s in seq_strategy(), a in -3.0f64..3.0, b in 0.05f64..1.5, c in -3.0f64..3.0
    ) {
        // A middle angle strictly inside the principal range, away from lock.
        let mid = if s.is_proper() { b + 0.05 } else { b - 0.775 };
        let q = quat_from_euler(s, [a, mid, c]);
        let e = euler_from_quat(s, q);
        prop_assert!(!e.gimbal_lock);
        for (got, want) in e.angles.iter().zip([a, mid, c]) {
            prop_assert!((got - want).abs() < 1e-9, "{s}: {:?} vs {:?}", e.angles, [a, mid, c]);
        }
    }

    #[test]
    fn algebra_identities(a in any_quat(), b in any_quat()) {
        let ab = a * b;
        prop_assert!(is_unit_quat(ab, 1e-14));
        // R(ab) = R(a) R(b).
        let m = matrix_from_quat(a) * matrix_from_quat(b);
        prop_assert!(frobenius_norm(m - matrix_from_quat(ab)) < 1e-13);
        // (ab)* = b* a*.
        let l = ab.conjugate();
        let r = b.conjugate() * a.conjugate();
        prop_assert!(quat_norm(l + (-r)) < 1e-14);
        // exp(log q) = q for w ≥ 0.
        let c = to_canonical(a);
        prop_assert!(same(quat_exp(quat_log(c).unwrap()), c));
        // Angle between is a metric-ish: symmetric, zero on itself, sign-blind.
        let d1 = quat_angle_between(a, b);
        prop_assert!((d1 - quat_angle_between(b, a)).abs() < 1e-12);
        prop_assert!((d1 - quat_angle_between(a, -b)).abs() < 1e-12);
        prop_assert!((0.0..=PI + 1e-15).contains(&d1));
        // Canonical form is the same rotation.
        prop_assert!(is_canonical(to_canonical(a)) && same(to_canonical(a), a));
    }

    #[test]
    fn slerp_is_unit_and_has_constant_speed(a in any_quat(), b in any_quat(), t in 0.0f64..1.0) {
        for long in [false, true] {
            let f = |u: f64| if long { slerp_long(a, b, u) } else { slerp(a, b, u) };
            let q = f(t);
            prop_assert!(is_unit_quat(q, 1e-14));
            prop_assert!(same(f(0.0), a));
            prop_assert!(same(f(1.0), b) || (long && same(a, b)) || same(f(1.0), -b));
            let path = RotationPath::from_two(InterpMethod::Slerp, a, b, long).unwrap();
            let analytic = path.angular_speed(t);
            let numeric = angular_speed_numeric(f, t);
            prop_assert!((analytic - numeric).abs() < 1e-6 * (1.0 + analytic), "{analytic} vs {numeric}");
            // Constant: same speed at the ends.
            prop_assert!((angular_speed_numeric(f, 0.0) - analytic).abs() < 1e-6 * (1.0 + analytic));
            prop_assert!((angular_speed_numeric(f, 1.0) - analytic).abs() < 1e-6 * (1.0 + analytic));
            // Short way: total turn ≤ π; long way: ≥ π.
            if long { prop_assert!(analytic >= PI - 1e-9); } else { prop_assert!(analytic <= PI + 1e-9); }
        }
    }

    #[test]
    fn near_identical_endpoints_never_nan(a in any_quat(), e in prop_oneof![Just(0.0), Just(1e-300), Just(1e-16), Just(1e-12), Just(1e-8)], t in 0.0f64..1.0) {
        let b = quat_normalize(DQuat::from_xyzw(a.x + e, a.y, a.z - e, a.w)).unwrap();
        for q in [slerp(a, b, t), nlerp(a, b, t), slerp_raw(a, b, t), slerp_long(a, b, t)] {
            prop_assert!(q.is_finite());
            prop_assert!(is_unit_quat(q, 1e-12));
        }
        for m in [InterpMethod::Slerp, InterpMethod::Nlerp, InterpMethod::Lerp] {
            let p = RotationPath::from_two(m, a, b, false).unwrap();
            let s = p.sample(t);
            prop_assert!(s.quat.is_finite() && s.angular_speed.is_finite() && s.angle_from_start.is_finite());
        }
        let sq = SquadSpline::new(&[a, b, a, b]).unwrap();
        prop_assert!(sq.eval(t).is_finite() && sq.angular_speed(t).is_finite());
    }

    #[test]
    fn nlerp_and_lerp_speeds_match_numeric(a in random_quat(), b in random_quat(), t in 0.01f64..0.99) {
        prop_assume!(a.dot(b).abs() > 0.05);
        let p = RotationPath::from_two(InterpMethod::Nlerp, a, b, false).unwrap();
        let n = angular_speed_numeric(|u| p.eval(u), t);
        prop_assert!((p.angular_speed(t) - n).abs() < 1e-5 * (1.0 + n));
        let l = RotationPath::from_two(InterpMethod::Lerp, a, b, false).unwrap();
        prop_assert!((l.angular_speed(t) - p.angular_speed(t)).abs() < 1e-12);
        let s = l.sample(t);
        prop_assert!(s.norm.unwrap() <= 1.0 + 1e-15);
    }

    #[test]
    fn euler_path_speed_matches_numeric(s in seq_strategy(), a in prop::array::uniform3(-3.0f64..3.0), b in prop::array::uniform3(-3.0f64..3.0), t in 0.0f64..=1.0) {
        let p = RotationPath::Euler { seq: s, a, b };
        let n = angular_speed_numeric(|u| p.eval(u), t);
        prop_assert!((p.angular_speed(t) - n).abs() < 1e-5 * (1.0 + n), "{} vs {}", p.angular_speed(t), n);
        let keys = vec![a, b, [0.1, 0.2, 0.3]];
        let c = RotationPath::EulerCubic { seq: s, keys: keys.clone() };
        let n = angular_speed_numeric(|u| c.eval(u), t);
        prop_assert!((c.angular_speed(t) - n).abs() < 1e-4 * (1.0 + n));
        // Catmull-Rom passes through its keys.
        for (i, k) in keys.iter().enumerate() {
            let p = euler_catmull_rom(&keys, i as f64 / 2.0);
            for j in 0..3 { prop_assert!((p[j] - k[j]).abs() < 1e-12); }
        }
    }

    #[test]
    fn squad_passes_through_keys_and_is_c1(keys in prop::collection::vec(random_quat(), 2..6)) {
        let sq = SquadSpline::new(&keys).unwrap();
        let k = keys.len();
        for (i, key) in keys.iter().enumerate() {
            let t = i as f64 / (k - 1) as f64;
            prop_assert!(same(sq.eval(t), *key), "key {i}");
        }
        // C¹ at interior keys: angular velocity from the left equals that from the right.
        let h = 1e-6;
        let omega = |q0: DQuat, q1: DQuat| -> DVec3 {
            // ω ≈ 2 log(q1 q0*) / h (world frame), sign-aligned.
            let d = align_sign(q0, q1) * q0.conjugate();
            let l = quat_log(to_canonical(d)).unwrap();
            DVec3::new(l.x, l.y, l.z) * (2.0 / h)
        };
        for i in 1..k - 1 {
            let t = i as f64 / (k - 1) as f64;
            let left = omega(sq.eval(t - h), sq.eval(t));
            let right = omega(sq.eval(t), sq.eval(t + h));
            let scale = 1.0 + left.length().max(right.length());
            prop_assert!((left - right).length() < 1e-3 * scale, "key {i}: {left:?} vs {right:?}");
        }
        // Speed at a key: the right segment's value equals the left segment's limit.
        for i in 1..k - 1 {
            let t = i as f64 / (k - 1) as f64;
            let (a, b) = (sq.angular_speed(t), sq.angular_speed(t - 1e-12));
            prop_assert!((a - b).abs() < 1e-6 * (1.0 + a), "key {i}: {a} vs {b}");
        }
        // Speed agrees with a fine central difference inside segments (ends included).
        for j in 0..=20 {
            let t = j as f64 / 20.0;
            let h = 1e-6;
            let (lo, hi) = ((t - h).max(0.0), (t + h).min(1.0));
            let fd = quat_angle_between(sq.eval(lo), sq.eval(hi)) / (hi - lo);
            let sp = sq.angular_speed(t);
            prop_assert!((sp - fd).abs() < 1e-4 * (1.0 + sp), "t={t}: {sp} vs {fd}");
        }
        for j in 0..=20 {
            let t = j as f64 / 20.0;
            prop_assert!(is_unit_quat(sq.eval(t), 1e-12));
            prop_assert!(sq.angular_speed(t).is_finite());
        }
    }

    #[test]
    fn trackballs_are_unit_and_sensible(x0 in -1.5f64..1.5, y0 in -1.5f64..1.5, x1 in -1.5f64..1.5, y1 in -1.5f64..1.5) {
        let p0 = glam::DVec2::new(x0, y0);
        let p1 = glam::DVec2::new(x1, y1);
        let a = quat_from_arcball_drag(p0, p1);
        prop_assert!(is_unit_quat(a, 1e-14));
        // Arcball: twice the arc; dragging back undoes it exactly.
        let s0 = sphere_point_from_screen_arcball(p0);
        let s1 = sphere_point_from_screen_arcball(p1);
        let arc = s0.dot(s1).clamp(-1.0, 1.0).acos();
        prop_assert!((quat_rotation_angle(a) - (2.0 * arc).min(TAU - 2.0 * arc)).abs() < 1e-6);
        let back = quat_from_arcball_drag(p1, p0);
        prop_assert!(same(back * a, DQuat::IDENTITY));
        let g = quat_from_gltb_drag(p0, p1);
        prop_assert!(is_unit_quat(g, 1e-14));
    }
}

#[test]
fn hard_case_table_round_trips() {
    // Deterministic sweep of the hard Euler angles in all 24 sequences.
    let hard = [
        0.0,
        FRAC_PI_2,
        -FRAC_PI_2,
        PI,
        -PI,
        FRAC_PI_2 + 1e-9,
        FRAC_PI_2 - 1e-9,
        1e-9,
        PI - 1e-9,
        TAU - 1e-9,
        0.3,
        -2.0,
    ];
    for s in EulerSeq::ALL {
        for &a in &hard {
            for &b in &hard {
                for &c in &hard {
                    let q = quat_from_euler(s, [a, b, c]);
                    let e = euler_from_quat_with_tol(s, q, 0.0);
                    assert!(same(quat_from_euler(s, e.angles), q), "{s} {a} {b} {c}");
                    let e = euler_from_quat(s, q);
                    let err = quat_angle_between(quat_from_euler(s, e.angles), q);
                    if e.gimbal_lock {
                        assert!(err <= 2.0 * GIMBAL_LOCK_TOL + TOL);
                    } else {
                        assert!(err <= 2.0 * TOL, "{s} {a} {b} {c}: {err}");
                    }
                    assert!(same(quat_from_matrix(matrix_from_quat(q)), q));
                }
            }
        }
    }
}

#[test]
fn exact_lock_is_flagged_for_every_sequence() {
    for s in EulerSeq::ALL {
        for mid in s.singular_middle_angles() {
            let q = quat_from_euler(s, [0.4, mid, -0.9]);
            let e = euler_from_quat(s, q);
            assert!(e.gimbal_lock, "{s} mid={mid}");
            assert_eq!(e.angles[2], 0.0);
            assert!(is_euler_of(s, e.angles, q, 1e-12), "{s} {:?}", e.angles);
        }
    }
}
