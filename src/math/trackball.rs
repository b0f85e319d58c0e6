//! Virtual trackballs: pure functions from two screen points to a rotation (`f64`, radians).
//!
//! Screen points are normalized: `x, y ∈ [−1, 1]`, **y up**, origin at the ball's centre,
//! unit = ball radius. The returned unit quaternion is an active rotation in the view frame
//! (x right, y up, z toward the viewer); compose it as `q_new = q_drag * q_old` for an object
//! seen through a fixed camera.
//!
//! - [`quat_from_arcball_drag`]: **Shoemake's arcball** (1992). Points go onto the unit sphere
//!   (outside the disc: onto its rim), and the rotation is *twice* the arc `p0 → p1`:
//!   `q = p1 p0*`. Path independent: dragging back returns exactly to the start.
//! - [`quat_from_gltb_drag`]: the **gltb.c-style trackball** (Nate Robins' `gltb.c`, after SGI's
//!   `trackball.c` by Gavin Bell). Points go onto a sphere that blends into a hyperbolic sheet
//!   (`z = 1/(2d)` beyond `d = 1/√2`), axis `p0 × p1`, angle `(π/2)·|p1 − p0|` (gltb's
//!   `90° × distance`). Not path independent.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2};

use glam::{DQuat, DVec2, DVec3};

use super::axis_angle::quat_from_axis_angle;
use super::quat::quat_normalize;

/// Shoemake's arcball mapping of a screen point to the unit sphere: inside the unit disc
/// `(x, y, √(1 − x² − y²))`, outside `(x, y, 0)/|(x, y)|`. Non-finite input → `(0, 0, 1)`.
#[must_use]
pub fn sphere_point_from_screen_arcball(p: DVec2) -> DVec3 {
    if !p.is_finite() {
        return DVec3::Z;
    }
    let r2 = p.length_squared();
    if r2 > 1.0 {
        let r = r2.sqrt();
        DVec3::new(p.x / r, p.y / r, 0.0)
    } else {
        DVec3::new(p.x, p.y, (1.0 - r2).sqrt())
    }
}

/// Arcball rotation for a drag from `p0` to `p1` (Shoemake): `q = p1 p0* = (p0·p1, p0 × p1)`,
/// a rotation by twice the sphere arc about `p0 × p1`. Unit by construction.
#[must_use]
pub fn quat_from_arcball_drag(p0: DVec2, p1: DVec2) -> DQuat {
    let a = sphere_point_from_screen_arcball(p0);
    let b = sphere_point_from_screen_arcball(p1);
    let v = a.cross(b);
    let q = DQuat::from_xyzw(v.x, v.y, v.z, a.dot(b));
    // Both points are unit, so |q| = 1 up to rounding; renormalize to stay exactly unit.
    q.normalize()
}

/// gltb/SGI projection: sphere of radius 1 for `d < 1/√2`, else the hyperbolic sheet
/// `z = 1/(2d)` (continuous at `d = 1/√2`). Non-finite input → `(0, 0, 1)`.
#[must_use]
pub fn sphere_point_from_screen_gltb(p: DVec2) -> DVec3 {
    if !p.is_finite() {
        return DVec3::Z;
    }
    let d = p.length();
    let z = if d < FRAC_1_SQRT_2 { (1.0 - d * d).sqrt() } else { 0.5 / d };
    DVec3::new(p.x, p.y, z)
}

/// gltb.c-style rotation for a drag from `p0` to `p1`: axis `p0 × p1` (projected points),
/// angle `(π/2)·|p1 − p0|` radians. No motion (or parallel points) → identity.
#[must_use]
pub fn quat_from_gltb_drag(p0: DVec2, p1: DVec2) -> DQuat {
    let a = sphere_point_from_screen_gltb(p0);
    let b = sphere_point_from_screen_gltb(p1);
    let axis = a.cross(b);
    let angle = FRAC_PI_2 * (b - a).length();
    quat_from_axis_angle(axis, angle).unwrap_or(DQuat::IDENTITY)
}

/// Shoemake's constraint: `p` projected onto the plane ⟂ `axis` (unit), back onto the sphere.
/// A point on the axis goes to any point of that circle.
#[must_use]
pub fn constrain_to_axis(p: DVec3, axis: DVec3) -> DVec3 {
    let on_plane = p - axis * p.dot(axis);
    let n = on_plane.length();
    if n < 1e-9 || !n.is_finite() { axis.any_orthonormal_vector() } else { on_plane / n }
}

/// The arcball's sphere point for screen point `p`, constrained to the circle ⟂ `axis` (unit,
/// view frame) when one is given.
#[must_use]
pub fn arcball_sphere_point(p: DVec2, axis: Option<DVec3>) -> DVec3 {
    let s = sphere_point_from_screen_arcball(p);
    axis.map_or(s, |a| constrain_to_axis(s, a))
}

/// gltb's point for `p` (sphere, then hyperbolic sheet), projected onto the plane ⟂ `axis`.
#[must_use]
pub fn gltb_sphere_point(p: DVec2, axis: Option<DVec3>) -> DVec3 {
    let s = sphere_point_from_screen_gltb(p);
    axis.map_or(s, |a| s - a * s.dot(a))
}

/// The arcball drag `p0 → p1`, free or turning only about `axis` (unit, view frame): the
/// constrained form is `q = p1' p0'*` of the constrained points, still twice their arc.
#[must_use]
pub fn quat_from_arcball_drag_about(p0: DVec2, p1: DVec2, axis: Option<DVec3>) -> DQuat {
    match axis {
        None => quat_from_arcball_drag(p0, p1),
        Some(a) => {
            let (u, v) = (arcball_sphere_point(p0, Some(a)), arcball_sphere_point(p1, Some(a)));
            let c = u.cross(v);
            quat_normalize(DQuat::from_xyzw(c.x, c.y, c.z, u.dot(v))).unwrap_or(DQuat::IDENTITY)
        }
    }
}

/// The gltb drag `p0 → p1`, free or about `axis`. gltb has no constraint of its own; here its
/// points get the same projection onto the plane ⟂ the axis, so it turns about the axis by 90°
/// per ball radius of projected motion.
#[must_use]
pub fn quat_from_gltb_drag_about(p0: DVec2, p1: DVec2, axis: Option<DVec3>) -> DQuat {
    match axis {
        None => quat_from_gltb_drag(p0, p1),
        Some(a) => {
            let (u, v) = (gltb_sphere_point(p0, Some(a)), gltb_sphere_point(p1, Some(a)));
            quat_from_axis_angle(u.cross(v), FRAC_PI_2 * (v - u).length()).unwrap_or(DQuat::IDENTITY)
        }
    }
}

/// A rotation `d` given in a frame (say the view's), expressed in the frame's parent (the
/// world's): `frame d frame⁻¹`, with `frame` the parent-from-frame rotation.
#[must_use]
pub fn quat_in_frame(frame: DQuat, d: DQuat) -> DQuat {
    frame * d * frame.inverse()
}

/// Angle between unit vectors in radians, in `[0, π]` (atan2: exact near 0 and π).
#[must_use]
pub fn vec_angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

/// The great arc from unit `a` to unit `b`: `n + 1` points (empty when the arc is shorter than
/// 1e-6 rad or not finite).
#[must_use]
pub fn great_arc_points(a: DVec3, b: DVec3, n: usize) -> Vec<DVec3> {
    let omega = vec_angle_between(a, b);
    if omega < 1e-6 || !omega.is_finite() {
        return Vec::new();
    }
    let s = omega.sin();
    (0..=n)
        .map(|i| {
            let t = i as f64 / n.max(1) as f64;
            if s < 1e-9 {
                a.lerp(b, t).normalize_or(a)
            } else {
                (a * ((1.0 - t) * omega).sin() + b * (t * omega).sin()) / s
            }
        })
        .collect()
}

/// The rotation angle of `now · start⁻¹` read with its sign kept, in `[0, 2π)`: `2 atan2(|v|, w)`
/// (for the arcball exactly twice the arc dragged).
#[must_use]
pub fn quat_signed_angle_between(start: DQuat, now: DQuat) -> f64 {
    let d = now * start.inverse();
    2.0 * d.xyz().length().atan2(d.w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::testing::signed_rng as rng;
    use crate::math::{is_same_rotation, quat_rotate_vector};

    #[test]
    fn arcball_turns_by_twice_the_arc() {
        let mut next = rng(3);
        for _ in 0..100 {
            let (p0, p1) = (DVec2::new(next(), next()) * 0.7, DVec2::new(next(), next()) * 0.7);
            let q = quat_from_arcball_drag(p0, p1);
            let (a, b) = (arcball_sphere_point(p0, None), arcball_sphere_point(p1, None));
            let arc = vec_angle_between(a, b);
            assert!((quat_signed_angle_between(DQuat::IDENTITY, q) - 2.0 * arc).abs() < 1e-9);
            // Path independence: via any middle point, the same rotation.
            let m = DVec2::new(next(), next()) * 0.7;
            let via = quat_from_arcball_drag(m, p1) * quat_from_arcball_drag(p0, m);
            assert!(is_same_rotation(via, q, 1e-12));
        }
    }

    #[test]
    fn constrained_drags_turn_about_the_axis_only() {
        let mut next = rng(11);
        for _ in 0..50 {
            let axis = DVec3::new(next(), next(), next()).normalize();
            let (p0, p1) = (DVec2::new(next(), next()) * 0.6, DVec2::new(next(), next()) * 0.6);
            for q in [quat_from_arcball_drag_about(p0, p1, Some(axis)), quat_from_gltb_drag_about(p0, p1, Some(axis))] {
                assert!(q.xyz().cross(axis).length() < 1e-12, "{q:?} not about {axis:?}");
                assert!((q.length() - 1.0).abs() < 1e-12);
            }
            // Constrained points lie on the circle ⟂ the axis.
            let c = arcball_sphere_point(p0, Some(axis));
            assert!(c.dot(axis).abs() < 1e-12 && (c.length() - 1.0).abs() < 1e-12);
        }
        // A point on the axis still gives a unit point on the circle.
        let c = constrain_to_axis(DVec3::Z, DVec3::Z);
        assert!(c.dot(DVec3::Z).abs() < 1e-12 && (c.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn frames_arcs_and_signed_angles() {
        let mut next = rng(5);
        for _ in 0..50 {
            let frame = quat_normalize(DQuat::from_xyzw(next(), next(), next(), next())).unwrap_or(DQuat::IDENTITY);
            let d = DQuat::from_axis_angle(DVec3::Z, next() * 3.0);
            // `d` about the frame's z is, in the parent, a turn about the frame's z seen from outside.
            let world = quat_in_frame(frame, d);
            let axis_world = quat_rotate_vector(frame, DVec3::Z);
            assert!(world.xyz().cross(axis_world).length() < 1e-12);
            let (a, b) =
                (DVec3::new(next(), next(), next()).normalize(), DVec3::new(next(), next(), next()).normalize());
            let arc = great_arc_points(a, b, 16);
            assert_eq!(arc.len(), 17);
            assert!((arc[0] - a).length() < 1e-12 && (arc[16] - b).length() < 1e-12);
            let step = vec_angle_between(a, b) / 16.0;
            for w in arc.windows(2) {
                assert!((w[0].length() - 1.0).abs() < 1e-12);
                assert!((vec_angle_between(w[0], w[1]) - step).abs() < 1e-9, "evenly spaced on the great circle");
            }
        }
        assert!(great_arc_points(DVec3::X, DVec3::X, 8).is_empty());
        // The sign is kept: a 270° turn reads 270°, not 90°.
        let q = DQuat::from_axis_angle(DVec3::Y, 1.5 * std::f64::consts::PI);
        assert!((quat_signed_angle_between(DQuat::IDENTITY, q) - 1.5 * std::f64::consts::PI).abs() < 1e-12);
    }
}
