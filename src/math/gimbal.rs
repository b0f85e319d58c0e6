//! A mechanical gimbal as math: ring frames for an intrinsic Euler sequence, and how many
//! independent directions of turning the angles still give (the "lost DOF" at gimbal lock).

use super::euler::EulerSeq;
use super::interp::euler_angular_velocity;
use super::quat::quat_from_elementary;
use glam::{DMat3, DQuat, DVec3};

/// Orientations (world from ring) of the outer, middle and inner ring of a gimbal realising
/// `seq` with `angles` (radians, in the order written). The gimbal is the intrinsic form: an
/// extrinsic `seq` is realised as its dual (`xyz (a,b,c)` = `ZYX (c,b,a)`), so the outer ring
/// turns about the *last* extrinsic axis. The inner frame equals the whole rotation.
#[must_use]
pub fn gimbal_frames(seq: EulerSeq, angles: [f64; 3]) -> [DQuat; 3] {
    let (axes, a) = gimbal_axes_angles(seq, angles);
    let f0 = quat_from_elementary(axes[0], a[0]);
    let f1 = f0 * quat_from_elementary(axes[1], a[1]);
    let f2 = f1 * quat_from_elementary(axes[2], a[2]);
    [f0, f1, f2]
}

/// The gimbal's ring axes (0 = x, 1 = y, 2 = z; outer first, each in its parent's frame) and
/// ring angles (radians) for `seq` with `angles` in the order written.
#[must_use]
pub fn gimbal_axes_angles(seq: EulerSeq, angles: [f64; 3]) -> ([usize; 3], [f64; 3]) {
    if seq.is_intrinsic() {
        (seq.axes(), angles)
    } else {
        let d = seq.to_dual();
        (d.axes(), [angles[2], angles[1], angles[0]])
    }
}

/// The map from angle rates (rad/s, in the order written) to angular velocity (rad/s, world):
/// column `i` is the world axis that angle `i` turns about at `angles` (radians).
#[must_use]
pub fn euler_rate_jacobian(seq: EulerSeq, angles: [f64; 3]) -> DMat3 {
    let e = |i: usize| {
        let mut r = [0.0; 3];
        r[i] = 1.0;
        r
    };
    DMat3::from_cols(
        euler_angular_velocity(seq, angles, e(0)),
        euler_angular_velocity(seq, angles, e(1)),
        euler_angular_velocity(seq, angles, e(2)),
    )
}

/// Singular values of `m`, largest first (square roots of the eigenvalues of `mᵀm`, by the
/// closed-form trigonometric method for symmetric 3×3 matrices). Non-finite input gives zeros.
#[must_use]
pub fn singular_values(m: DMat3) -> [f64; 3] {
    if !m.is_finite() {
        return [0.0; 3];
    }
    let s = m.transpose() * m;
    let (a, b, c) = (s.x_axis, s.y_axis, s.z_axis);
    let p1 = a.y * a.y + a.z * a.z + b.z * b.z;
    let q = (a.x + b.y + c.z) / 3.0;
    let eig = if p1 < 1e-300 {
        let mut e = [a.x, b.y, c.z];
        super::sort_few_descending(&mut e, |x| x);
        e
    } else {
        let p2 = (a.x - q).powi(2) + (b.y - q).powi(2) + (c.z - q).powi(2) + 2.0 * p1;
        let p = (p2 / 6.0).sqrt();
        let bm = (s - DMat3::from_diagonal(DVec3::splat(q))) * (1.0 / p);
        let r = (bm.determinant() / 2.0).clamp(-1.0, 1.0);
        let phi = r.acos() / 3.0;
        let e1 = q + 2.0 * p * phi.cos();
        let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
        [e1, 3.0 * q - e1 - e3, e3]
    };
    eig.map(|e| e.max(0.0).sqrt())
}

/// How far the gimbal is from lock: the smallest singular value of [`euler_rate_jacobian`].
/// 1 when the three ring axes are mutually perpendicular, 0 at gimbal lock (one direction of
/// turning is lost).
#[must_use]
pub fn gimbal_freedom(seq: EulerSeq, angles: [f64; 3]) -> f64 {
    singular_values(euler_rate_jacobian(seq, angles))[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{quat_from_euler, to_radians3};

    fn seq(s: &str) -> EulerSeq {
        EulerSeq::from_name(s).expect("valid sequence")
    }

    #[test]
    fn inner_frame_is_the_rotation() {
        for s in EulerSeq::ALL {
            let a = to_radians3([25.0, 40.0, -70.0]);
            let [_, _, inner] = gimbal_frames(s, a);
            let q = quat_from_euler(s, a);
            assert!(inner.dot(q).abs() > 1.0 - 1e-12, "{s}");
        }
    }

    #[test]
    fn freedom_is_one_at_rest_and_zero_at_lock() {
        assert!((gimbal_freedom(seq("XYZ"), [0.0; 3]) - 1.0).abs() < 1e-12);
        let locked = gimbal_freedom(seq("XYZ"), to_radians3([30.0, 90.0, 10.0]));
        assert!(locked.abs() < 1e-7, "{locked}");
        let proper = gimbal_freedom(seq("zxz"), to_radians3([30.0, 0.0, 10.0]));
        assert!(proper.abs() < 1e-7, "{proper}");
        let near = gimbal_freedom(seq("XYZ"), to_radians3([0.0, 80.0, 0.0]));
        assert!(near > 0.05 && near < 0.5, "{near}");
    }

    #[test]
    fn singular_values_of_known_matrices() {
        let sv = singular_values(DMat3::from_diagonal(DVec3::new(3.0, -2.0, 0.5)));
        assert!((sv[0] - 3.0).abs() < 1e-12 && (sv[1] - 2.0).abs() < 1e-12 && (sv[2] - 0.5).abs() < 1e-12);
        let r = DMat3::from_quat(DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7));
        let sv = singular_values(r * DMat3::from_diagonal(DVec3::new(1.0, 4.0, 2.0)));
        assert!((sv[0] - 4.0).abs() < 1e-9 && (sv[1] - 2.0).abs() < 1e-9 && (sv[2] - 1.0).abs() < 1e-9, "{sv:?}");
        assert_eq!(singular_values(DMat3::from_diagonal(DVec3::splat(f64::NAN))), [0.0; 3]);
    }
}
