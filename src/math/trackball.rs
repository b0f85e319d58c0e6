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
