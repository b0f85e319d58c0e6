//! Quaternion algebra (Hamilton convention, `f64`).
//!
//! Conventions: right-handed frame, column vectors, **active** rotations `v' = q v q*`.
//! A [`DQuat`] stores `(x, y, z, w)`; `w` is the scalar part. "Apply `a` then `b`" is
//! `b * a` ([`quat_compose`]; glam's `*` is the Hamilton product `a * b`, `ij = k`, and
//! `+`, `-`, `* f64`, `dot`, `conjugate` are its R⁴ operations, used as they are). Angles are radians.

use glam::{DQuat, DVec3};

/// Norms below this are treated as zero (zero quaternion / zero axis are errors).
pub const ZERO_NORM_TOL: f64 = 1e-12;

/// `sin(x)/x`, accurate near 0 (Taylor series below 1e-4). `x` in radians.
#[must_use]
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        x.sin() / x
    }
}

/// "Apply `first`, then `second`": returns `second * first` (active, column-vector order).
#[must_use]
pub fn quat_compose(first: DQuat, second: DQuat) -> DQuat {
    second * first
}

/// Multiplicative inverse `q* / |q|²`; `None` if `|q| < 1e-12`.
#[must_use]
pub fn quat_inverse(q: DQuat) -> Option<DQuat> {
    let n2 = q.dot(q);
    if n2.sqrt() < ZERO_NORM_TOL || !n2.is_finite() {
        return None;
    }
    let c = q.conjugate();
    Some(DQuat::from_xyzw(c.x / n2, c.y / n2, c.z / n2, c.w / n2))
}

/// Euclidean norm `|q|` in R⁴.
#[must_use]
pub fn quat_norm(q: DQuat) -> f64 {
    // Scaled by the largest component, so huge finite components do not overflow to inf.
    let m = q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs());
    if m == 0.0 || !m.is_finite() {
        return if m == 0.0 { 0.0 } else { f64::INFINITY };
    }
    let s = DQuat::from_xyzw(q.x / m, q.y / m, q.z / m, q.w / m);
    m * s.dot(s).sqrt()
}

/// `q / |q|`, or `None` when `|q| < 1e-12` or not finite.
#[must_use]
pub fn quat_normalize(q: DQuat) -> Option<DQuat> {
    let m = q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs());
    if !m.is_finite() || m == 0.0 {
        return None;
    }
    // Divide by the largest component first: finite for any finite input (and 1/m would
    // overflow for subnormal m).
    let s = DQuat::from_xyzw(q.x / m, q.y / m, q.z / m, q.w / m);
    let ns = s.dot(s).sqrt();
    if m * ns < ZERO_NORM_TOL {
        return None;
    }
    Some(s * (1.0 / ns))
}

/// Quaternion exponential of a general quaternion `(w, v)`:
/// `e^w (cos|v|, sin|v| v/|v|)`. For a pure `(0, (θ/2) n)` this is the unit quaternion of a
/// rotation by `θ` radians about `n`. Safe near `v = 0`.
#[must_use]
pub fn quat_exp(q: DQuat) -> DQuat {
    let v = DVec3::new(q.x, q.y, q.z);
    let a = v.length();
    let ew = q.w.exp();
    let s = ew * sinc(a);
    DQuat::from_xyzw(v.x * s, v.y * s, v.z * s, ew * a.cos())
}

/// Quaternion logarithm: `(ln|q|, atan2(|v|, w) v/|v|)`. For a unit quaternion of a rotation by
/// `θ` about `n` (with `w ≥ 0`) this is the pure `(0, (θ/2) n)`. The log of `0` is `None`.
#[must_use]
pub fn quat_log(q: DQuat) -> Option<DQuat> {
    let n = quat_norm(q);
    if !n.is_finite() || n < ZERO_NORM_TOL {
        return None;
    }
    let v = DVec3::new(q.x, q.y, q.z);
    let vn = v.length();
    let half = vn.atan2(q.w); // in [0, π]
    // half/vn stays well-conditioned for small vn when w > 0 (half ≈ vn/w).
    let s = if vn < 1e-300 { 0.0 } else { half / vn };
    Some(DQuat::from_xyzw(v.x * s, v.y * s, v.z * s, n.ln()))
}

/// `q^t = exp(t log q)` for a unit quaternion (rotation angle scaled by `t`).
#[must_use]
pub fn quat_pow(q: DQuat, t: f64) -> DQuat {
    match quat_log(q) {
        Some(l) => quat_exp(l * t),
        None => DQuat::IDENTITY,
    }
}

/// Angle in radians, in `[0, π]`, of the rotation `a⁻¹ b` (the rotation distance; `q` and `−q`
/// are at distance 0). Robust for nearby and for antipodal inputs (uses `atan2`).
#[must_use]
pub fn quat_angle_between(a: DQuat, b: DQuat) -> f64 {
    let d = a.conjugate() * b;
    let v = DVec3::new(d.x, d.y, d.z).length();
    2.0 * v.atan2(d.w.abs())
}

/// Rotation angle of `q` in radians, in `[0, π]`.
#[must_use]
pub fn quat_rotation_angle(q: DQuat) -> f64 {
    let v = DVec3::new(q.x, q.y, q.z).length();
    2.0 * v.atan2(q.w.abs())
}

/// Rotates `v` by the unit quaternion `q`: `v' = q v q*` (active).
#[must_use]
pub fn quat_rotate_vector(q: DQuat, v: DVec3) -> DVec3 {
    // v' = v + 2w (u×v) + 2 u×(u×v), u = vector part.
    let u = DVec3::new(q.x, q.y, q.z);
    let t = 2.0 * u.cross(v);
    v + q.w * t + u.cross(t)
}

/// Canonical sign: `w > 0`; where `w == 0`, the first non-zero of `x, y, z` is positive.
/// Also maps any `-0.0` component to `+0.0`.
#[must_use]
pub fn to_canonical(q: DQuat) -> DQuat {
    let flip = if q.w != 0.0 {
        q.w < 0.0
    } else if q.x != 0.0 {
        q.x < 0.0
    } else if q.y != 0.0 {
        q.y < 0.0
    } else {
        q.z < 0.0
    };
    let q = if flip { -q } else { q };
    // `x + 0.0` turns -0.0 into +0.0 and leaves every other value unchanged.
    DQuat::from_xyzw(q.x + 0.0, q.y + 0.0, q.z + 0.0, q.w + 0.0)
}

/// True when `q` already has the canonical sign (see [`to_canonical`]).
#[must_use]
pub fn is_canonical(q: DQuat) -> bool {
    if q.w != 0.0 {
        q.w > 0.0
    } else if q.x != 0.0 {
        q.x > 0.0
    } else if q.y != 0.0 {
        q.y > 0.0
    } else {
        q.z >= 0.0
    }
}

/// True when `| |q| − 1 | ≤ tol` (and all components finite).
#[must_use]
pub fn is_unit_quat(q: DQuat, tol: f64) -> bool {
    let n = quat_norm(q);
    n.is_finite() && (n - 1.0).abs() <= tol
}

/// True when `a` and `b` are the same rotation within `tol` (compares up to sign:
/// `min(|a − b|, |a + b|) ≤ tol` in R⁴).
#[must_use]
pub fn is_same_rotation(a: DQuat, b: DQuat, tol: f64) -> bool {
    let d1 = quat_norm(a - b);
    let d2 = quat_norm(a + b);
    d1.min(d2) <= tol
}

/// `[w, x, y, z]` (scalar first).
#[must_use]
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// `[x, y, z, w]` (scalar last, scipy/glam/three.js order).
#[must_use]
pub fn to_xyzw(q: DQuat) -> [f64; 4] {
    [q.x, q.y, q.z, q.w]
}

/// From `[w, x, y, z]` (scalar first); not normalized.
#[must_use]
pub fn quat_from_wxyz(a: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(a[1], a[2], a[3], a[0])
}

/// Unit quaternion of a rotation by `angle` radians about coordinate axis `axis`
/// (0 = x, 1 = y, 2 = z; other values are taken modulo 3).
#[must_use]
pub fn quat_from_elementary(axis: usize, angle: f64) -> DQuat {
    let (s, c) = (0.5 * angle).sin_cos();
    match axis % 3 {
        0 => DQuat::from_xyzw(s, 0.0, 0.0, c),
        1 => DQuat::from_xyzw(0.0, s, 0.0, c),
        _ => DQuat::from_xyzw(0.0, 0.0, s, c),
    }
}

/// The terms of the slide's product (the quaternion scene's card shows them one by one) `q1 * q2 = [w1 v2 + w2 v1 + v1×v2, w1 w2 − v1·v2]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProductTerms {
    pub w1v2: DVec3,
    pub w2v1: DVec3,
    pub cross: DVec3,
    pub w1w2: f64,
    pub dot: f64,
}

impl ProductTerms {
    #[must_use]
    pub fn new(q1: DQuat, q2: DQuat) -> Self {
        let (v1, v2) = (q1.xyz(), q2.xyz());
        Self { w1v2: q1.w * v2, w2v1: q2.w * v1, cross: v1.cross(v2), w1w2: q1.w * q2.w, dot: v1.dot(v2) }
    }

    #[must_use]
    pub fn vector(&self) -> DVec3 {
        self.w1v2 + self.w2v1 + self.cross
    }

    #[must_use]
    pub fn scalar(&self) -> f64 {
        self.w1w2 - self.dot
    }

    #[must_use]
    pub fn quat(&self) -> DQuat {
        let v = self.vector();
        DQuat::from_xyzw(v.x, v.y, v.z, self.scalar())
    }
}

/// The axis / half-angle reading of a unit `q`, sign kept: `θ = 2 atan2(|v|, w) ∈ [0, 360°]`
/// and `n = v/|v|`, so that `w = cos(θ/2)` and `v = sin(θ/2) n` exactly. `−q` reads as
/// `360° − θ` about `−n`: the other way round to the same place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfAngle {
    pub axis: DVec3,
    /// Radians, in `[0, 2π]`.
    pub theta: f64,
}

#[must_use]
pub fn half_angle_from_quat(q: DQuat) -> HalfAngle {
    let v = q.xyz();
    let s = v.length();
    let theta = 2.0 * s.atan2(q.w);
    let axis = if s > 1e-12 && s.is_finite() { v / s } else { DVec3::X };
    HalfAngle { axis, theta: if theta.is_finite() { theta } else { 0.0 } }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::testing::random_unit_quats;

    #[test]
    fn product_term_by_term_is_the_hamilton_product() {
        let qs = random_unit_quats(64);
        for a in &qs {
            for b in qs.iter().take(16) {
                let t = ProductTerms::new(*a, *b);
                assert!(quat_norm(t.quat() - *a * *b) < 1e-14);
            }
        }
    }

    #[test]
    fn product_terms_of_a_worked_example() {
        // q1 = (4, (1, 2, 3)), q2 = (8, (5, 6, 7)), worked by hand: the textbook product
        // (1,2,3,4)(5,6,7,8) = (24, 48, 48, −6) in [x y z w].
        let t = ProductTerms::new(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0), DQuat::from_xyzw(5.0, 6.0, 7.0, 8.0));
        assert_eq!(t.w1v2, DVec3::new(20.0, 24.0, 28.0));
        assert_eq!(t.w2v1, DVec3::new(8.0, 16.0, 24.0));
        assert_eq!(t.cross, DVec3::new(-4.0, 8.0, -4.0));
        assert_eq!((t.w1w2, t.dot), (32.0, 38.0));
        assert_eq!(t.vector(), DVec3::new(24.0, 48.0, 48.0));
        assert_eq!(t.scalar(), -6.0);
        assert_eq!(t.quat(), DQuat::from_xyzw(24.0, 48.0, 48.0, -6.0));
    }

    #[test]
    fn half_angle_reads_w_as_cos_and_v_as_sin_with_the_sign_kept() {
        for q in random_unit_quats(200) {
            for q in [q, -q] {
                let h = half_angle_from_quat(q);
                assert!((0.0..=std::f64::consts::TAU).contains(&h.theta), "{h:?}");
                assert!(((h.theta / 2.0).cos() - q.w).abs() < 1e-12, "w = cos(θ/2): {q:?} {h:?}");
                assert!((h.axis * (h.theta / 2.0).sin() - q.xyz()).length() < 1e-12, "v = sin(θ/2) n");
                assert!((h.axis.length() - 1.0).abs() < 1e-12);
            }
            // −q: 360° − θ about −n.
            let (h, hn) = (half_angle_from_quat(q), half_angle_from_quat(-q));
            assert!((h.theta + hn.theta - std::f64::consts::TAU).abs() < 1e-12);
            assert!((h.axis + hn.axis).length() < 1e-12);
        }
        let h = half_angle_from_quat(DQuat::IDENTITY);
        assert_eq!((h.theta, h.axis), (0.0, DVec3::X), "no axis: x by convention");
        assert_eq!(half_angle_from_quat(-DQuat::IDENTITY).theta, std::f64::consts::TAU);
        assert_eq!(half_angle_from_quat(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).theta, 0.0);
    }
}
