//! Every worked example of lecture 21 ("Representing Rotations") as a test.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test
#![allow(clippy::needless_range_loop)] // index loops read like the math

use std::f64::consts::{FRAC_PI_2, PI};

use glam::{DMat3, DQuat, DVec3};
use rotlab::math::*;

fn seq(s: &str) -> EulerSeq {
    EulerSeq::from_name(s).unwrap()
}

fn close3(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).length() <= tol
}

fn deg(a: [f64; 3]) -> [f64; 3] {
    a.map(f64::to_radians)
}

#[test]
fn zxy_90_45_45_and_45_0_m45_send_x_to_the_same_point_but_differ() {
    // Slide: (z, x, y) = (90, 45, 45) = (45, 0, −45) takes +x to "(1, 1, 1)"; precisely both
    // send +x to (0.5, 0.70711, 0.5).
    let a = quat_from_euler(seq("zxy"), deg([90.0, 45.0, 45.0]));
    let b = quat_from_euler(seq("zxy"), deg([45.0, 0.0, -45.0]));
    let want = DVec3::new(0.5, std::f64::consts::FRAC_1_SQRT_2, 0.5);
    assert!(close3(quat_rotate_vector(a, DVec3::X), want, 1e-12));
    assert!(close3(quat_rotate_vector(b, DVec3::X), want, 1e-12));
    assert!(!is_same_rotation(a, b, 1e-3), "they are different rotations");
    // Same with matrices.
    let ma = matrix_from_quat(a);
    assert!(close3(ma * DVec3::X, want, 1e-12));
    assert!(quat_angle_between(a, b) > 0.5);
}

#[test]
fn extrinsic_xyz_is_rz_ry_rx_and_intrinsic_xyz_is_rx_ry_rz() {
    let (a, b, c) = (0.3, -0.7, 1.1);
    let ext = matrix_from_quat(quat_from_euler(seq("xyz"), [a, b, c]));
    let want = DMat3::from_rotation_z(c) * DMat3::from_rotation_y(b) * DMat3::from_rotation_x(a);
    assert!(frobenius_norm(ext - want) < 1e-12);
    let int = matrix_from_quat(quat_from_euler(seq("XYZ"), [a, b, c]));
    let want = DMat3::from_rotation_x(a) * DMat3::from_rotation_y(b) * DMat3::from_rotation_z(c);
    assert!(frobenius_norm(int - want) < 1e-12);
    // Duality: extrinsic xyz (a,b,c) == intrinsic ZYX (c,b,a).
    let dual = quat_from_euler(seq("xyz").to_dual(), [c, b, a]);
    assert_eq!(seq("xyz").to_dual().name(), "ZYX");
    assert!(is_same_rotation(dual, quat_from_euler(seq("xyz"), [a, b, c]), 1e-12));
}

#[test]
fn gimbal_lock_xyz_y90_changing_z_equals_changing_x_negatively() {
    // Slide: Rot x, Rot y, Rot z; if Rot y = 90°, Rot z == −Rot x.
    let s = seq("xyz");
    for &(x, z, d) in &[(10.0, 20.0, 5.0), (-40.0, 75.0, -33.0), (0.0, 0.0, 90.0)] {
        let a = quat_from_euler(s, deg([x, 90.0, z + d]));
        let b = quat_from_euler(s, deg([x - d, 90.0, z]));
        assert!(is_same_rotation(a, b, 1e-12), "x={x} z={z} d={d}");
    }
    // And extraction flags the lock, third angle 0, first carries the rest.
    let e = euler_from_quat_deg(s, quat_from_euler(s, deg([10.0, 90.0, 20.0])));
    assert!(e.gimbal_lock);
    assert_eq!(e.angles[2], 0.0);
    assert!((e.angles[1] - 90.0).abs() < 1e-9);
    assert!((e.angles[0] - (-10.0)).abs() < 1e-9, "{:?}", e.angles);
    assert!(is_euler_of(s, deg(e.angles), quat_from_euler(s, deg([10.0, 90.0, 20.0])), 1e-12));
}

#[test]
fn intrinsic_xyz_90_90_0_is_half_half_half_half() {
    let q = to_canonical(quat_from_euler(seq("XYZ"), deg([90.0, 90.0, 0.0])));
    let w = to_wxyz(q);
    for v in w {
        assert!((v - 0.5).abs() < 1e-15, "{w:?}");
    }
}

#[test]
fn pi_rolls_about_x_y_z() {
    // Slide: x-roll of π = (0, (1, 0, 0)), y-roll (0, (0, 1, 0)), z-roll (0, (0, 0, 1)).
    let want = [
        DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
        DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
        DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
    ];
    for (axis, w) in want.iter().enumerate() {
        let q = to_canonical(quat_from_elementary(axis, PI));
        assert!(is_same_rotation(q, *w, 1e-15));
        let aa = axis_angle_from_quat(q);
        assert!((aa.angle - PI).abs() < 1e-15);
        let e = [DVec3::X, DVec3::Y, DVec3::Z][axis];
        assert!(close3(aa.axis, e, 1e-15));
        assert!(is_same_rotation(quat_from_axis_angle(e, PI).unwrap(), *w, 1e-15));
    }
}

#[test]
fn ry_pi_then_rz_pi_is_an_x_roll_of_pi() {
    let qy = quat_from_elementary(1, PI);
    let qz = quat_from_elementary(2, PI);
    // "Apply a then b" is b * a: y first, then z.
    let q = quat_compose(qy, qz);
    assert!(is_same_rotation(q, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1e-15));
    assert!(is_same_rotation(qz * qy, q, 0.0));
    // The slide multiplies j * k = i directly; Hamilton: j k = i, k j = −i (same rotation).
    let j = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    let k = DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
    assert_eq!(j * k, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
    assert_eq!(k * j, DQuat::from_xyzw(-1.0, 0.0, 0.0, 0.0));
    // Per convention: extrinsic xyz (0,180,180) applies y then z about fixed axes; intrinsic
    // YZ… applies y then z about moving axes, which here is the same x-roll.
    let ext = quat_from_euler(seq("xyz"), deg([0.0, 180.0, 180.0]));
    assert!(is_same_rotation(ext, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1e-12));
    let int = quat_from_euler(seq("YZY"), deg([180.0, 180.0, 0.0]));
    assert!(is_same_rotation(int, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1e-12));
    // Matrices agree: R = Rz(π) Ry(π) = Rx(π).
    let m = DMat3::from_rotation_z(PI) * DMat3::from_rotation_y(PI);
    assert!(frobenius_norm(m - DMat3::from_rotation_x(PI)) < 1e-12);
    // And the lecture's interpolation example: (0,0,0)→(180,0,0) vs (0,0,0)→(0,180,180)
    // end at the same rotation.
    assert!(is_same_rotation(quat_from_euler(seq("xyz"), deg([180.0, 0.0, 0.0])), ext, 1e-12));
}

#[test]
fn euler_interpolation_between_equal_endpoints_is_not_unique() {
    // (0,0,0)→(180,0,0) vs (0,0,0)→(0,180,180): same endpoints, different middles.
    let s = seq("xyz");
    let a = euler_lerp(s, [0.0; 3], deg([180.0, 0.0, 0.0]), 0.5);
    let b = euler_lerp(s, [0.0; 3], deg([0.0, 180.0, 180.0]), 0.5);
    assert!(is_same_rotation(a, quat_from_elementary(0, FRAC_PI_2), 1e-12));
    assert!(quat_angle_between(a, b) > 1.0);
}

#[test]
fn slerp_identity_to_z90_at_half() {
    let a = DQuat::IDENTITY;
    let b = quat_from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
    let m = slerp(a, b, 0.5);
    let w = to_wxyz(m);
    let want = [0.923_879_532_511_286_7, 0.0, 0.0, 0.382_683_432_365_089_8];
    for i in 0..4 {
        assert!((w[i] - want[i]).abs() < 1e-12, "{w:?}");
    }
    assert!((quat_norm(m) - 1.0).abs() < 1e-15);
}

#[test]
fn nlerp_at_quarter_is_21_598_degrees_where_slerp_is_22_5() {
    let a = DQuat::IDENTITY;
    let b = quat_from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
    let n = quat_angle_between(a, nlerp(a, b, 0.25)).to_degrees();
    let s = quat_angle_between(a, slerp(a, b, 0.25)).to_degrees();
    assert!((n - 21.598).abs() < 1e-3, "nlerp {n}");
    assert!((s - 22.5).abs() < 1e-12, "slerp {s}");
}

#[test]
fn quaternion_matrix_slide_is_the_row_vector_form() {
    // Slide row 0: [1−2y²−2z², 2xy+2wz, 2xz−2wy].
    let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 1.0).normalize();
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let m = to_rows(matrix_from_quat_row_vector(q));
    let row0 = [1.0 - 2.0 * y * y - 2.0 * z * z, 2.0 * x * y + 2.0 * w * z, 2.0 * x * z - 2.0 * w * y];
    for k in 0..3 {
        assert!((m[0][k] - row0[k]).abs() < 1e-15);
    }
    // Row-vector form: v'ᵀ = vᵀ M equals the column form R v.
    let v = DVec3::new(0.3, -1.2, 2.0);
    let r = matrix_from_quat(q);
    let mrow = matrix_from_quat_row_vector(q);
    assert!(close3(mrow.transpose() * v, r * v, 1e-14));
    assert!(close3(quat_rotate_vector(q, v), r * v, 1e-14));
}

#[test]
fn quaternion_product_slide_formula() {
    // q1 * q2 = [w1 v2 + w2 v1 + v1 × v2, w1 w2 − v1 · v2].
    let a = DQuat::from_xyzw(0.3, -0.2, 0.9, 0.5);
    let b = DQuat::from_xyzw(-0.7, 0.1, 0.4, -0.2);
    let (va, vb) = (DVec3::new(a.x, a.y, a.z), DVec3::new(b.x, b.y, b.z));
    let v = a.w * vb + b.w * va + va.cross(vb);
    let w = a.w * b.w - va.dot(vb);
    let p = a * b;
    assert!(close3(DVec3::new(p.x, p.y, p.z), v, 1e-15));
    assert!((p.w - w).abs() < 1e-15);
    // glam agrees (Hamilton).
    let g = a * b;
    assert!(quat_norm(g - p) < 1e-15);
}

#[test]
fn rodrigues_construction_pieces() {
    let r = DVec3::new(1.0, 2.0, 3.0);
    let n = DVec3::new(0.0, 0.0, 2.0); // normalized inside
    let p = rodrigues_pieces(r, n, FRAC_PI_2).unwrap();
    assert!(close3(p.r_par, DVec3::new(0.0, 0.0, 3.0), 1e-15));
    assert!(close3(p.r_perp, DVec3::new(1.0, 2.0, 0.0), 1e-15));
    assert!(close3(p.v, DVec3::new(-2.0, 1.0, 0.0), 1e-15));
    assert!(close3(p.result, DVec3::new(-2.0, 1.0, 3.0), 1e-15));
    // v ⟂ r_par and r_perp; result = cosθ r + (1−cosθ) n (n·r) + sinθ n×r.
    assert!(p.v.dot(p.r_par).abs() < 1e-15 && p.v.dot(p.r_perp).abs() < 1e-15);
    for &th in &[0.0, 0.4, 2.0, PI, -1.3] {
        let p = rodrigues_pieces(r, n, th).unwrap();
        let nn = n.normalize();
        let f = th.cos() * r + (1.0 - th.cos()) * nn * nn.dot(r) + th.sin() * nn.cross(r);
        assert!(close3(p.result, f, 1e-14));
        let q = quat_from_axis_angle(n, th).unwrap();
        assert!(close3(p.result, quat_rotate_vector(q, r), 1e-14));
        let m = matrix_from_axis_angle(n, th).unwrap();
        assert!(close3(p.result, m * r, 1e-14));
    }
    assert!(rodrigues_pieces(r, DVec3::ZERO, 1.0).is_none());
}

#[test]
fn axis_angle_identity_and_ranges() {
    let aa = axis_angle_from_quat(DQuat::IDENTITY);
    assert_eq!(aa.axis, DVec3::X);
    assert_eq!(aa.angle, 0.0);
    // 270° about z is 90° about −z.
    let aa = axis_angle_from_quat(quat_from_axis_angle(DVec3::Z, 1.5 * PI).unwrap());
    assert!((aa.angle - FRAC_PI_2).abs() < 1e-14);
    assert!(close3(aa.axis, -DVec3::Z, 1e-14));
    assert!(quat_from_axis_angle(DVec3::splat(1e-13), 1.0).is_none());
}

#[test]
fn canonical_sign_rule() {
    let q = to_canonical(DQuat::from_xyzw(0.1, 0.2, 0.3, -0.9));
    assert!(q.w > 0.0);
    let q = to_canonical(DQuat::from_xyzw(-0.6, 0.8, 0.0, 0.0));
    assert_eq!(to_wxyz(q), [0.0, 0.6, -0.8, 0.0]);
    let q = to_canonical(DQuat::from_xyzw(0.0, -0.6, 0.8, -0.0));
    assert_eq!(to_wxyz(q), [0.0, 0.0, 0.6, -0.8]);
    assert!(is_canonical(q));
    let q = to_canonical(DQuat::from_xyzw(-0.0, 0.0, -1.0, 0.0));
    assert_eq!(to_wxyz(q), [0.0, 0.0, 0.0, 1.0]);
    assert!(to_wxyz(q).iter().all(|x| x.is_sign_positive()));
}

#[test]
fn exp_log_inverse_and_angle_between() {
    let q = quat_from_axis_angle(DVec3::new(1.0, -2.0, 0.5), 1.234).unwrap();
    let l = quat_log(q).unwrap();
    assert!(l.w.abs() < 1e-15);
    assert!((DVec3::new(l.x, l.y, l.z).length() - 0.617).abs() < 1e-12);
    assert!(is_same_rotation(quat_exp(l), q, 1e-15));
    let inv = quat_inverse(q).unwrap();
    assert!(is_same_rotation(q * inv, DQuat::IDENTITY, 1e-15));
    assert!(quat_inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_none());
    assert!((quat_angle_between(DQuat::IDENTITY, q) - 1.234).abs() < 1e-14);
    assert!(quat_angle_between(q, -q) < 1e-15);
    // Non-unit inverse.
    let p = DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0);
    let pi = quat_inverse(p).unwrap();
    assert!(is_same_rotation(p * pi, DQuat::IDENTITY, 1e-15));
    // pow: half the angle.
    assert!((quat_rotation_angle(quat_pow(q, 0.5)) - 0.617).abs() < 1e-14);
}

#[test]
fn euler_seq_parsing() {
    assert_eq!(EulerSeq::ALL.len(), 24);
    let names: Vec<&str> = EulerSeq::ALL.iter().map(|s| s.name()).collect();
    assert_eq!(
        names.join(" "),
        "xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ"
    );
    for s in EulerSeq::ALL {
        assert_eq!(EulerSeq::from_name(s.name()), Ok(s));
    }
    assert_eq!(EulerSeq::from_name("xXy"), Err(EulerSeqError::MixedCase));
    assert_eq!(EulerSeq::from_name("xxy"), Err(EulerSeqError::RepeatedAxis));
    assert_eq!(EulerSeq::from_name("xyy"), Err(EulerSeqError::RepeatedAxis));
    assert_eq!(EulerSeq::from_name("abc"), Err(EulerSeqError::BadLetter('a')));
    assert_eq!(EulerSeq::from_name("xy"), Err(EulerSeqError::Length(2)));
    assert_eq!(EulerSeq::from_name(""), Err(EulerSeqError::Length(0)));
    assert!(seq("zxz").is_proper() && seq("ZYX").is_tait_bryan() && seq("ZYX").is_intrinsic());
}

#[test]
fn second_solution_and_lock_family() {
    for s in EulerSeq::ALL {
        let q = quat_from_euler(s, [0.4, 0.3 + if s.is_proper() { 0.5 } else { 0.0 }, -1.1]);
        let e = euler_from_quat(s, q);
        assert!(!e.gimbal_lock);
        let e2 = euler_second_solution(s, q).unwrap();
        assert!(is_euler_of(s, e2, q, 1e-12), "{s}");
        assert!((e2[0] - e.angles[0]).abs() > 1.0, "a different solution");
        // At lock: every member of the family is the same rotation.
        let mid = s.singular_middle_angles()[1];
        let ql = quat_from_euler(s, [0.7, mid, -0.2]);
        assert!(euler_second_solution(s, ql).is_none());
        assert!(euler_lock_family(s, q, 0.3).is_none());
        for &first in &[-2.0, 0.0, 0.3, 3.0] {
            let f = euler_lock_family(s, ql, first).unwrap();
            assert_eq!(f[0], first);
            assert!(is_euler_of(s, f, ql, 1e-12), "{s} first={first} {f:?}");
        }
    }
}
