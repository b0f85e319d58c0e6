//! The exercises' own small deterministic random numbers (splitmix64), seeded from the seed and
//! the exercise id, so one link gives every student the same parameters on every platform.

use glam::{DQuat, DVec3};

use crate::math::{EulerSeq, quat_from_axis_angle, quat_from_euler_deg, to_canonical};

/// splitmix64 (Steele, Lea, Flood 2014): 64-bit state, one multiply-xorshift per draw.
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
}

/// FNV-1a of `s` (mixes the exercise id into the seed).
fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

impl Rng {
    /// The generator for exercise `id` at `seed`.
    pub fn new(id: &str, seed: u64) -> Rng {
        let mut r = Rng { state: fnv1a(id) ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) };
        r.next_u64();
        r
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A whole number in `lo..=hi` (`hi < lo` gives `lo`).
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        if hi <= lo {
            return lo;
        }
        let span = (hi - lo) as u64 + 1;
        lo + (self.next_u64() % span) as i64
    }

    /// An index below `n` (0 for `n == 0`).
    pub fn index(&mut self, n: usize) -> usize {
        if n == 0 { 0 } else { (self.next_u64() % n as u64) as usize }
    }

    /// One of `items` (`items` must not be empty; the first for an empty slice is impossible).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.index(items.len())]
    }

    /// True or false, evenly.
    pub fn coin(&mut self) -> bool {
        self.next_u64() & 1 == 1
    }

    /// `±1`.
    pub fn sign(&mut self) -> f64 {
        if self.coin() { 1.0 } else { -1.0 }
    }

    /// A multiple of `step` in `lo..=hi` (degrees, say).
    pub fn step(&mut self, lo: f64, hi: f64, step: f64) -> f64 {
        let n = ((hi - lo) / step).floor() as i64;
        lo + step * self.int(0, n) as f64
    }

    /// A rotation axis with small whole-number components (shown as typed; not unit).
    pub fn axis(&mut self) -> DVec3 {
        const AXES: [[f64; 3]; 16] = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
            [1.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [1.0, 1.0, 1.0],
            [1.0, 2.0, 2.0],
            [2.0, 1.0, 2.0],
            [2.0, 2.0, 1.0],
            [1.0, 2.0, 3.0],
            [3.0, 1.0, 2.0],
            [2.0, 3.0, 6.0],
            [0.0, 3.0, 4.0],
            [3.0, 0.0, 4.0],
            [4.0, 3.0, 0.0],
        ];
        let a = self.pick(&AXES);
        DVec3::new(a[0] * self.sign(), a[1] * self.sign(), a[2] * self.sign())
    }

    /// A vector with whole-number components in `-3..=3`, at least one non-zero.
    pub fn small_vector(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.int(-3, 3) as f64, self.int(-3, 3) as f64, self.int(-3, 3) as f64);
            if v.length() >= 1.0 {
                return v;
            }
        }
    }

    /// An axis (whole numbers) and an angle (a multiple of 5° in `lo..=hi`) and their quaternion.
    pub fn axis_angle(&mut self, lo: f64, hi: f64) -> (DVec3, f64, DQuat) {
        let axis = self.axis();
        let deg = self.step(lo, hi, 5.0);
        let q = quat_from_axis_angle(axis, deg.to_radians()).unwrap_or(DQuat::IDENTITY);
        (axis, deg, to_canonical(q))
    }

    /// One of the 12 extrinsic (lowercase) sequences, Tait–Bryan twice as often as proper Euler.
    pub fn extrinsic_seq(&mut self) -> EulerSeq {
        let i = if self.int(0, 2) < 2 { self.index(6) } else { 6 + self.index(6) };
        EulerSeq::ALL[i]
    }

    /// One of the 6 extrinsic Tait–Bryan sequences.
    pub fn tait_bryan_seq(&mut self) -> EulerSeq {
        EulerSeq::ALL[self.index(6)]
    }

    /// Euler angles in degrees (multiples of 5) in `seq`'s principal ranges, the middle at
    /// least `margin` degrees from its singular values (no accidental gimbal lock).
    pub fn euler_deg(&mut self, seq: EulerSeq, margin: f64) -> [f64; 3] {
        let (lo, hi) = if seq.is_proper() { (margin, 180.0 - margin) } else { (-90.0 + margin, 90.0 - margin) };
        let lo = (lo / 5.0).ceil() * 5.0;
        [self.step(-175.0, 180.0, 5.0), self.step(lo, hi, 5.0), self.step(-175.0, 180.0, 5.0)]
    }

    /// The quaternion of [`Rng::euler_deg`] angles.
    pub fn euler_quat(seq: EulerSeq, deg: [f64; 3]) -> DQuat {
        to_canonical(quat_from_euler_deg(seq, deg))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_numbers_other_id_other_numbers() {
        let a: Vec<u64> = (0..4).map(|_| 0).scan(Rng::new("x", 7), |r, _| Some(r.next_u64())).collect();
        let b: Vec<u64> = (0..4).map(|_| 0).scan(Rng::new("x", 7), |r, _| Some(r.next_u64())).collect();
        let c: Vec<u64> = (0..4).map(|_| 0).scan(Rng::new("y", 7), |r, _| Some(r.next_u64())).collect();
        assert_eq!(a, b);
        assert_ne!(a, c);
        let mut r = Rng::new("x", 1);
        for _ in 0..1000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
            let k = r.int(-3, 3);
            assert!((-3..=3).contains(&k));
        }
    }
}
