//! Rotation math core (glam, `f64` everywhere).
//!
//! Conventions (see `shared/spec/rotations.md`): right-handed frame, **column vectors**,
//! **active** rotations `v' = R v = q v q*`; Hamilton quaternions (`ij = k`); "apply `a` then
//! `b`" is `b * a`. Angles are **radians inside**; degrees appear only at the edges (functions
//! named `*_deg`, the text spec and the CLI). Canonical quaternion sign on output: `w > 0`
//! (where `w == 0`, the first non-zero of `x, y, z` is positive). Euler sequences use scipy's
//! strings (lowercase extrinsic, UPPERCASE intrinsic).
//!
//! Everything is re-exported flat, e.g. `rotlab::math::quat_from_euler`.
//!
//! Every pure function here is `#[must_use]` (enforced below): a result computed and dropped is
//! always a bug.
#![warn(clippy::must_use_candidate)]

pub mod axis_angle;
pub mod euler;
pub mod fit;
pub mod gimbal;
pub mod interp;
pub mod matrix;
pub mod motion;
pub mod quat;
pub mod s3;
pub mod spline;
#[cfg(test)]
pub(crate) mod testing;
pub mod trackball;

pub use axis_angle::*;
pub use euler::*;
pub use fit::*;
pub use gimbal::*;
pub use interp::*;
pub use matrix::*;
pub use motion::*;
pub use quat::*;
pub use s3::*;
pub use spline::*;
pub use trackball::*;

/// Converts all three angles from degrees to radians.
pub fn to_radians3(a: [f64; 3]) -> [f64; 3] {
    a.map(f64::to_radians)
}

/// Converts all three angles from radians to degrees.
pub fn to_degrees3(a: [f64; 3]) -> [f64; 3] {
    a.map(f64::to_degrees)
}
