//! Deterministic test and benchmark inputs (xorshift64, no `rand` dependency), shared by the
//! integration tests and the benches (`#[path]`-included, so each uses what it needs).
#![allow(dead_code)]

use glam::{DQuat, DVec3};
use rotlab::math::quat_from_rotvec;

/// Deterministic numbers in `[−1, 1)` (`seed` non-zero).
pub fn signed_rng(mut s: u64) -> impl FnMut() -> f64 {
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A random walk of `n` keys from the identity, steps of up to `scale` radians per axis.
pub fn random_walk(n: usize, seed: u64, scale: f64) -> Vec<DQuat> {
    let mut next = signed_rng(seed);
    let mut keys = vec![DQuat::IDENTITY];
    while keys.len() < n {
        let r = DVec3::new(next(), next(), next()) * scale;
        let last = keys[keys.len() - 1];
        keys.push((last * quat_from_rotvec(r).unwrap_or(DQuat::IDENTITY)).normalize());
    }
    keys
}
