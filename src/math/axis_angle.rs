//! Axis-angle, rotation vectors and Rodrigues' formula (`f64`, radians, active rotations,
//! right-hand rule: positive angle is counter-clockwise looking down the axis at the origin).

use glam::{DMat3, DQuat, DVec3};

use super::matrix::matrix_from_rows;
use super::quat::{ZERO_NORM_TOL, quat_normalize, sinc, to_canonical};

/// A rotation as a unit axis and an angle in radians.
///
/// Output form ([`axis_angle_from_quat`]): angle in `[0, π]`; the identity has angle 0 and
/// axis `[1, 0, 0]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    /// Unit rotation axis.
    pub axis: DVec3,
    /// Angle in radians.
    pub angle: f64,
}

/// Unit quaternion `(cos(θ/2), sin(θ/2) n)` of a rotation by `angle` radians about `axis`
/// (any non-zero length; normalized here). `None` if `|axis| < 1e-12` or not finite.
#[must_use]
pub fn quat_from_axis_angle(axis: DVec3, angle: f64) -> Option<DQuat> {
    let l = scaled_length(axis);
    if !l.is_finite() || l < ZERO_NORM_TOL || !angle.is_finite() {
        return None;
    }
    let m = axis.abs().max_element();
    let n = (axis / m).normalize();
    let (s, c) = (0.5 * angle).sin_cos();
    Some(DQuat::from_xyzw(n.x * s, n.y * s, n.z * s, c))
}

/// Axis-angle of a quaternion: unit axis, angle in `[0, π]` radians (the canonical sign of `q`
/// picks the axis direction at exactly π); identity → axis `[1, 0, 0]`, angle 0.
#[must_use]
pub fn axis_angle_from_quat(q: DQuat) -> AxisAngle {
    let q = to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY));
    let v = DVec3::new(q.x, q.y, q.z);
    let vn = v.length();
    if vn < 1e-300 {
        return AxisAngle { axis: DVec3::X, angle: 0.0 };
    }
    AxisAngle { axis: v / vn, angle: 2.0 * vn.atan2(q.w) }
}

/// `|v|` without overflow for huge finite components (scaled by the largest one); inf only
/// when the true length exceeds `f64::MAX`.
#[must_use]
pub fn scaled_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return if m == 0.0 { 0.0 } else { f64::INFINITY };
    }
    m * (v / m).length()
}

/// Unit quaternion of a rotation vector `r = θ n` (radians); exact near `r = 0`
/// (uses `sin(θ/2)/θ` in its sinc form). Non-finite input gives `None`.
#[must_use]
pub fn quat_from_rotvec(r: DVec3) -> Option<DQuat> {
    if !r.is_finite() {
        return None;
    }
    // Scaled length: |r|² overflows for components beyond ~1e154.
    let theta = scaled_length(r);
    if !theta.is_finite() {
        return None;
    }
    if theta < 1.0 {
        let s = 0.5 * sinc(0.5 * theta);
        return Some(DQuat::from_xyzw(r.x * s, r.y * s, r.z * s, (0.5 * theta).cos()));
    }
    // Large angles: unit axis times sin(θ/2), which stays finite for any finite θ.
    let n = r / theta;
    let (sin, cos) = (0.5 * theta).sin_cos();
    let q = DQuat::from_xyzw(n.x * sin, n.y * sin, n.z * sin, cos);
    q.is_finite().then(|| q.normalize())
}

/// Rotation vector `θ n` (radians, `θ ∈ [0, π]`) of a quaternion; zero for the identity.
#[must_use]
pub fn rotvec_from_quat(q: DQuat) -> DVec3 {
    let q = to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY));
    let v = DVec3::new(q.x, q.y, q.z);
    let vn = v.length();
    let half = vn.atan2(q.w);
    // 2·half/vn, with the sinc form near 0 (half/vn → 1/w).
    let s = if vn < 1e-8 { 2.0 / q.w.max(1e-300) } else { 2.0 * half / vn };
    v * s
}

/// Rotation matrix (column-vector form) by Rodrigues' formula
/// `R = cosθ I + (1 − cosθ) n nᵀ + sinθ [n]×`. `None` for a zero or non-finite axis.
#[must_use]
pub fn matrix_from_axis_angle(axis: DVec3, angle: f64) -> Option<DMat3> {
    let l = axis.length();
    if !l.is_finite() || l < ZERO_NORM_TOL || !angle.is_finite() {
        return None;
    }
    let n = axis / l;
    let (s, c) = angle.sin_cos();
    let k = 1.0 - c;
    Some(matrix_from_rows([
        [c + k * n.x * n.x, k * n.x * n.y - s * n.z, k * n.x * n.z + s * n.y],
        [k * n.y * n.x + s * n.z, c + k * n.y * n.y, k * n.y * n.z - s * n.x],
        [k * n.z * n.x - s * n.y, k * n.z * n.y + s * n.x, c + k * n.z * n.z],
    ]))
}

/// Every piece of the lecture's axis-angle construction for rotating `r` about unit `n` by `θ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodriguesPieces {
    /// The vector being rotated.
    pub r: DVec3,
    /// Unit axis.
    pub n: DVec3,
    /// Angle, radians.
    pub theta: f64,
    /// `r∥ = (n·r) n`, the part along the axis (unchanged by the rotation).
    pub r_par: DVec3,
    /// `r⊥ = r − r∥`, the part in the plane of rotation.
    pub r_perp: DVec3,
    /// `v = n × r` (= `n × r⊥`), `r⊥` turned 90° about `n`.
    pub v: DVec3,
    /// `cosθ r⊥`.
    pub cos_term: DVec3,
    /// `sinθ v`.
    pub sin_term: DVec3,
    /// `R r = cosθ r⊥ + sinθ v + r∥`.
    pub result: DVec3,
}

/// The Rodrigues construction for `r` rotated by `theta` radians about `axis` (normalized
/// here). `None` for a zero or non-finite axis.
#[must_use]
pub fn rodrigues_pieces(r: DVec3, axis: DVec3, theta: f64) -> Option<RodriguesPieces> {
    let l = axis.length();
    if !l.is_finite() || l < ZERO_NORM_TOL {
        return None;
    }
    let n = axis / l;
    let r_par = n.dot(r) * n;
    let r_perp = r - r_par;
    let v = n.cross(r);
    let (s, c) = theta.sin_cos();
    let cos_term = c * r_perp;
    let sin_term = s * v;
    Some(RodriguesPieces { r, n, theta, r_par, r_perp, v, cos_term, sin_term, result: cos_term + sin_term + r_par })
}

/// `r` rotated by `theta` radians about `axis` via Rodrigues; `None` for a zero axis.
#[must_use]
pub fn rotate_rodrigues(r: DVec3, axis: DVec3, theta: f64) -> Option<DVec3> {
    rodrigues_pieces(r, axis, theta).map(|p| p.result)
}
