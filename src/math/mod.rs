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

/// Sorts a few items (eigenvalues, their indices) in place, largest `key` first; stable, NaN
/// ordered as `f64::total_cmp` does. An insertion sort: for three or four items std's sort does
/// the same, with several KB of code per caller in the page's wasm.
pub(crate) fn sort_few_descending<T: Copy>(items: &mut [T], key: impl Fn(T) -> f64) {
    for i in 1..items.len() {
        let mut j = i;
        while j > 0 && key(items[j - 1]).total_cmp(&key(items[j])).is_lt() {
            items.swap(j - 1, j);
            j -= 1;
        }
    }
}

/// Converts all three angles from degrees to radians.
pub fn to_radians3(a: [f64; 3]) -> [f64; 3] {
    a.map(f64::to_radians)
}

/// Converts all three angles from radians to degrees.
pub fn to_degrees3(a: [f64; 3]) -> [f64; 3] {
    a.map(f64::to_degrees)
}

#[cfg(test)]
mod tests {
    use super::sort_few_descending;

    #[test]
    fn sort_few_descending_agrees_with_std_and_is_stable() {
        let cases: [&[f64]; 5] =
            [&[], &[1.0], &[3.0, -1.0, 2.0], &[0.5, 2.0, 2.0, -0.0, 0.0], &[f64::NAN, 1.0, -f64::NAN, 4.0]];
        for case in cases {
            // (value, original index): equal values must keep their order.
            let mut ours: Vec<(f64, usize)> = case.iter().copied().zip(0..).collect();
            let mut std = ours.clone();
            sort_few_descending(&mut ours, |(v, _)| v);
            std.sort_by(|a, b| b.0.total_cmp(&a.0));
            let bits = |v: &[(f64, usize)]| v.iter().map(|(x, i)| (x.to_bits(), *i)).collect::<Vec<_>>();
            assert_eq!(bits(&ours), bits(&std), "{case:?}");
        }
    }
}
