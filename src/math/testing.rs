//! Test support for the math (and the scenes' tests): deterministic pseudo-random numbers
//! (xorshift64, so no `rand` dependency) and unit quaternions drawn from them.

use glam::DQuat;

use super::quat::quat_normalize;

/// Deterministic numbers in `[0, 1)` (xorshift64; `seed` must be non-zero).
pub(crate) fn unit_rng(mut s: u64) -> impl FnMut() -> f64 {
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Deterministic numbers in `[−1, 1)` (the same stream as [`unit_rng`], mapped).
pub(crate) fn signed_rng(seed: u64) -> impl FnMut() -> f64 {
    let mut next = unit_rng(seed);
    move || next() * 2.0 - 1.0
}

/// `n` unit quaternions (fewer only if a draw lands on zero), uniform in each component before
/// normalising, from a fixed seed.
pub(crate) fn random_unit_quats(n: usize) -> Vec<DQuat> {
    let mut next = signed_rng(0x9E37_79B9_7F4A_7C15);
    (0..n).filter_map(|_| quat_normalize(DQuat::from_xyzw(next(), next(), next(), next()))).collect()
}
