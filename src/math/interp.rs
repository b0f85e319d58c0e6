//! Interpolation of rotations (`f64`, radians inside; "deg per unit t" only in
//! [`PathSample::angular_speed_deg_per_t`]-style helpers at the edges).
//!
//! Parameter `t ∈ [0, 1]`; with K keys, key `i` sits at `t = i/(K−1)`. Angular speed is the
//! magnitude of the angular velocity `|ω| = 2 |q'|` (for unit `q`), in radians per unit `t`.

use std::f64::consts::PI;

use glam::{DMat3, DQuat, DVec3};

use super::euler::{EulerSeq, quat_from_euler};
use super::matrix::matrix_from_elementary;
use super::quat::{
    quat_add, quat_angle_between, quat_conjugate, quat_dot, quat_exp, quat_log, quat_mul, quat_neg, quat_norm,
    quat_normalize, quat_scale,
};

/// Interpolation methods offered by the CLI and scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum InterpMethod {
    /// Spherical linear interpolation (constant angular speed).
    Slerp,
    /// Normalized chord (fast in the middle).
    Nlerp,
    /// Raw chord in R⁴ (not unit; its norm dips).
    Lerp,
    /// Linear interpolation of Euler angles as given.
    Euler,
    /// Shoemake's spherical cubic through K keys.
    Squad,
}

impl InterpMethod {
    /// All methods, in CLI order.
    pub const ALL: [InterpMethod; 5] =
        [InterpMethod::Slerp, InterpMethod::Nlerp, InterpMethod::Lerp, InterpMethod::Euler, InterpMethod::Squad];

    /// Parses `slerp|nlerp|lerp|euler|squad`.
    pub fn from_name(s: &str) -> Option<InterpMethod> {
        InterpMethod::ALL.into_iter().find(|m| m.name() == s)
    }

    /// The lowercase name used in the CLI and URL hash.
    pub fn name(self) -> &'static str {
        match self {
            InterpMethod::Slerp => "slerp",
            InterpMethod::Nlerp => "nlerp",
            InterpMethod::Lerp => "lerp",
            InterpMethod::Euler => "euler",
            InterpMethod::Squad => "squad",
        }
    }
}

/// `b` or `−b`, whichever is on the same hemisphere as `a` (`a·b ≥ 0`): the short way.
pub fn align_sign(a: DQuat, b: DQuat) -> DQuat {
    if quat_dot(a, b) < 0.0 { quat_neg(b) } else { b }
}

/// `b` or `−b`, whichever makes `a·b ≤ 0`: the long way (through `−q1`).
pub fn align_sign_long(a: DQuat, b: DQuat) -> DQuat {
    if quat_dot(a, b) >= 0.0 { quat_neg(b) } else { b }
}

/// Raw chord `(1−t) a + t b` in R⁴ (no normalization, no sign alignment).
pub fn lerp_quat(a: DQuat, b: DQuat, t: f64) -> DQuat {
    quat_add(quat_scale(a, 1.0 - t), quat_scale(b, t))
}

/// Normalized chord between `a` and the short-way sign of `b`.
pub fn nlerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let b = align_sign(a, b);
    quat_normalize(lerp_quat(a, b, t)).unwrap_or(a)
}

/// Half the S³ arc between unit `a` and `b`: the angle `Ω ∈ [0, π]` with `cos Ω = a·b`
/// (robust form `2 atan2(|a−b|, |a+b|)`).
pub fn s3_angle(a: DQuat, b: DQuat) -> f64 {
    let d = quat_norm(quat_add(a, quat_neg(b)));
    let s = quat_norm(quat_add(a, b));
    2.0 * d.atan2(s)
}

/// A unit quaternion orthogonal to `a` in R⁴ (`(−x, w, −z, y)` pattern).
fn perpendicular(a: DQuat) -> DQuat {
    DQuat::from_xyzw(a.w, -a.z, a.y, -a.x)
}

/// Slerp along the great circle from `a` to `b` **as given** (no sign alignment), written as
/// `cos(tΩ) a + sin(tΩ) u` with `u` the unit direction of `b − (a·b) a` and
/// `Ω = atan2(|b − (a·b) a|, a·b)`: equal to `sin((1−t)Ω)/sinΩ a + sin(tΩ)/sinΩ b` but stable
/// (unit to rounding) for `Ω → 0` and `Ω → π`. For exactly antipodal `b = −a` it turns through a
/// fixed perpendicular direction (a 360° rotation). Inputs should be unit.
pub fn slerp_raw(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let d = quat_dot(a, b);
    let perp = quat_add(b, quat_scale(a, -d));
    // A second Gram–Schmidt pass removes the rounding left along `a`.
    let perp = quat_add(perp, quat_scale(a, -quat_dot(perp, a)));
    let pn = quat_norm(perp);
    if pn.is_nan() || pn <= 1e-12 {
        if d >= 0.0 {
            // Ω < 1e-12: the normalized chord is exact to O(Ω³).
            return quat_normalize(lerp_quat(a, b, t)).unwrap_or(a);
        }
        // Antipodal: any great circle works; take a fixed perpendicular.
        let p = perpendicular(a);
        let (s, c) = (t * PI).sin_cos();
        return quat_add(quat_scale(a, c), quat_scale(p, s));
    }
    let om = pn.atan2(d);
    let u = quat_scale(perp, 1.0 / pn);
    let (s, c) = (t * om).sin_cos();
    quat_add(quat_scale(a, c), quat_scale(u, s))
}

/// Slerp the short way (`b` sign-aligned to `a`).
pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    slerp_raw(a, align_sign(a, b), t)
}

/// Slerp the long way (through `−b`: the rotation turns more than 180°).
pub fn slerp_long(a: DQuat, b: DQuat, t: f64) -> DQuat {
    slerp_raw(a, align_sign_long(a, b), t)
}

/// Linear interpolation of Euler angles (radians) exactly as given: `(1−t) a + t b` then
/// [`quat_from_euler`].
pub fn euler_lerp(seq: EulerSeq, a: [f64; 3], b: [f64; 3], t: f64) -> DQuat {
    quat_from_euler(seq, lerp3(a, b, t))
}

fn lerp3(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

/// Angular velocity (rad per unit t, world frame) of Euler angles `angles` (radians) moving at
/// `rates` (rad per unit t) in `seq`. Extrinsic `abc`: `ω = ṫ3 e_c + ṫ2 R_c e_b + ṫ1 R_c R_b e_a`;
/// intrinsic `ABC`: `ω = ṫ1 e_a + ṫ2 R_a e_b + ṫ3 R_a R_b e_c`.
pub fn euler_angular_velocity(seq: EulerSeq, angles: [f64; 3], rates: [f64; 3]) -> DVec3 {
    let ax = seq.axes();
    let e = |i: usize| -> DVec3 {
        match i {
            0 => DVec3::X,
            1 => DVec3::Y,
            _ => DVec3::Z,
        }
    };
    let r = |k: usize| -> DMat3 { matrix_from_elementary(ax[k], angles[k]) };
    if seq.is_intrinsic() {
        rates[0] * e(ax[0]) + rates[1] * (r(0) * e(ax[1])) + rates[2] * (r(0) * r(1) * e(ax[2]))
    } else {
        rates[2] * e(ax[2]) + rates[1] * (r(2) * e(ax[1])) + rates[0] * (r(2) * r(1) * e(ax[0]))
    }
}

/// Uniform Catmull–Rom spline through Euler-angle keys (radians, any count ≥ 1) at
/// `t ∈ [0, 1]` (key `i` at `i/(K−1)`); end tangents are one-sided differences.
pub fn euler_catmull_rom(keys: &[[f64; 3]], t: f64) -> [f64; 3] {
    euler_catmull_rom_with_rate(keys, t).0
}

/// [`euler_catmull_rom`] and its derivative `d angles / dt` (radians per unit t).
pub fn euler_catmull_rom_with_rate(keys: &[[f64; 3]], t: f64) -> ([f64; 3], [f64; 3]) {
    let k = keys.len();
    if k == 0 {
        return ([0.0; 3], [0.0; 3]);
    }
    if k == 1 {
        return (keys[0], [0.0; 3]);
    }
    let (i, h) = segment(k, t);
    let n = (k - 1) as f64;
    let tangent = |j: usize| -> [f64; 3] {
        let (lo, hi, s) = if j == 0 {
            (0, 1, 1.0)
        } else if j == k - 1 {
            (k - 2, k - 1, 1.0)
        } else {
            (j - 1, j + 1, 0.5)
        };
        [(keys[hi][0] - keys[lo][0]) * s, (keys[hi][1] - keys[lo][1]) * s, (keys[hi][2] - keys[lo][2]) * s]
    };
    let (p0, p1, m0, m1) = (keys[i], keys[i + 1], tangent(i), tangent(i + 1));
    let h2 = h * h;
    let h3 = h2 * h;
    let (b00, b10, b01, b11) = (2.0 * h3 - 3.0 * h2 + 1.0, h3 - 2.0 * h2 + h, -2.0 * h3 + 3.0 * h2, h3 - h2);
    let (d00, d10, d01, d11) = (6.0 * h2 - 6.0 * h, 3.0 * h2 - 4.0 * h + 1.0, -6.0 * h2 + 6.0 * h, 3.0 * h2 - 2.0 * h);
    let mut p = [0.0; 3];
    let mut dp = [0.0; 3];
    for c in 0..3 {
        p[c] = b00 * p0[c] + b10 * m0[c] + b01 * p1[c] + b11 * m1[c];
        dp[c] = (d00 * p0[c] + d10 * m0[c] + d01 * p1[c] + d11 * m1[c]) * n;
    }
    (p, dp)
}

/// Segment index `i ∈ [0, K−2]` and local parameter `h ∈ [0, 1]` of global `t` (clamped) for
/// K ≥ 2 keys at `t = i/(K−1)`.
pub fn segment(k: usize, t: f64) -> (usize, f64) {
    let n = (k.max(2) - 1) as f64;
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let u = t * n;
    let i = (u.floor() as usize).min(k.max(2) - 2);
    (i, u - i as f64)
}

/// Shoemake's squad through K ≥ 2 unit keys: chain sign-aligned (`q_i·q_{i+1} ≥ 0`), control
/// points `s_i = q_i exp(−(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4)`, `s_0 = q_0`,
/// `s_{K−1} = q_{K−1}`.
#[derive(Clone, Debug, PartialEq)]
pub struct SquadSpline {
    /// Sign-aligned unit keys.
    pub keys: Vec<DQuat>,
    /// Inner control points `s_i`, one per key.
    pub controls: Vec<DQuat>,
}

impl SquadSpline {
    /// Builds the spline; `None` with fewer than 2 keys or a zero key.
    pub fn new(keys: &[DQuat]) -> Option<SquadSpline> {
        if keys.len() < 2 {
            return None;
        }
        let mut q: Vec<DQuat> = Vec::with_capacity(keys.len());
        for &k in keys {
            let k = quat_normalize(k)?;
            let k = match q.last() {
                Some(&prev) => align_sign(prev, k),
                None => k,
            };
            q.push(k);
        }
        let n = q.len();
        let mut s = Vec::with_capacity(n);
        for i in 0..n {
            if i == 0 || i == n - 1 {
                s.push(q[i]);
                continue;
            }
            let inv = quat_conjugate(q[i]);
            let l1 = quat_log(quat_mul(inv, q[i + 1])).unwrap_or(DQuat::from_xyzw(0., 0., 0., 0.));
            let l0 = quat_log(quat_mul(inv, q[i - 1])).unwrap_or(DQuat::from_xyzw(0., 0., 0., 0.));
            let e = quat_exp(quat_scale(quat_add(l1, l0), -0.25));
            s.push(quat_mul(q[i], e));
        }
        Some(SquadSpline { keys: q, controls: s })
    }

    /// The rotation at global `t ∈ [0, 1]` (clamped):
    /// `slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1−h))`.
    pub fn eval(&self, t: f64) -> DQuat {
        let (i, h) = segment(self.keys.len(), t);
        squad_segment(self.keys[i], self.keys[i + 1], self.controls[i], self.controls[i + 1], h)
    }

    /// Angular speed `|ω|` in rad per unit t at `t`: 4th-order finite differences inside the
    /// segment that holds `t` (each segment is smooth; at a key the segment to the right, which
    /// agrees since squad is C¹), times `K − 1` for the global parameter. Ends included.
    pub fn angular_speed(&self, t: f64) -> f64 {
        let (i, h) = segment(self.keys.len(), t);
        let (q0, q1, s0, s1) = (self.keys[i], self.keys[i + 1], self.controls[i], self.controls[i + 1]);
        let f = |u: f64| squad_segment(q0, q1, s0, s1, u);
        let q = f(h);
        let d = derivative4(&f, h, 1e-3, 0.0, 1.0);
        let n = (self.keys.len() - 1) as f64;
        2.0 * n * quat_norm(quat_add(d, quat_scale(q, -quat_dot(q, d))))
    }
}

/// One squad segment at local `h ∈ [0, 1]` (no sign alignment inside).
pub fn squad_segment(q0: DQuat, q1: DQuat, s0: DQuat, s1: DQuat, h: f64) -> DQuat {
    slerp_raw(slerp_raw(q0, q1, h), slerp_raw(s0, s1, h), 2.0 * h * (1.0 - h))
}

/// `|ω| = 2 |q' − q (q·q')|` for a unit path `q(t)` on `[0, 1]` by 4th-order finite differences
/// (step 1e-4; central inside, one-sided near the ends), rad per unit t. For smooth paths.
pub fn angular_speed_numeric(f: impl Fn(f64) -> DQuat, t: f64) -> f64 {
    let q = f(t);
    let d = derivative4(&f, t, 1e-4, 0.0, 1.0);
    2.0 * quat_norm(quat_add(d, quat_scale(q, -quat_dot(q, d))))
}

/// 4th-order finite-difference derivative in R⁴ of `f` at `t` with step `h`, staying inside
/// `[lo, hi]` (needs `hi − lo ≥ 4h`); samples are sign-aligned to `f(t)`.
fn derivative4(f: &dyn Fn(f64) -> DQuat, t: f64, h: f64, lo: f64, hi: f64) -> DQuat {
    let q = f(t);
    let at = |k: f64| align_sign(q, f(t + k * h));
    let comb = |terms: &[(f64, f64)]| -> DQuat {
        let mut acc = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        for &(k, c) in terms {
            let p = if k == 0.0 { q } else { at(k) };
            acc = quat_add(acc, quat_scale(p, c));
        }
        quat_scale(acc, 1.0 / (12.0 * h))
    };
    if t - 2.0 * h >= lo && t + 2.0 * h <= hi {
        comb(&[(-2.0, 1.0), (-1.0, -8.0), (1.0, 8.0), (2.0, -1.0)])
    } else if t + 4.0 * h <= hi {
        comb(&[(0.0, -25.0), (1.0, 48.0), (2.0, -36.0), (3.0, 16.0), (4.0, -3.0)])
    } else {
        comb(&[(0.0, 25.0), (-1.0, -48.0), (-2.0, 36.0), (-3.0, -16.0), (-4.0, 3.0)])
    }
}

/// One sample of a path, radians inside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathSample {
    /// Parameter in `[0, 1]`.
    pub t: f64,
    /// The point: unit for every method except the raw chord of [`RotationPath::Lerp`].
    pub quat: DQuat,
    /// `|q|` of the raw chord ([`RotationPath::Lerp`] only).
    pub norm: Option<f64>,
    /// Rotation angle from the path's start rotation, radians in `[0, π]`.
    pub angle_from_start: f64,
    /// Angular speed `|ω|`, radians per unit `t`.
    pub angular_speed: f64,
}

/// A path of rotations over `t ∈ [0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub enum RotationPath {
    /// Raw chord between `a` and `b` (already sign-chosen by the constructor).
    Lerp {
        /// Start (unit).
        a: DQuat,
        /// End (unit, sign chosen).
        b: DQuat,
    },
    /// Normalized chord.
    Nlerp {
        /// Start (unit).
        a: DQuat,
        /// End (unit, sign chosen).
        b: DQuat,
    },
    /// Great-circle arc from `a` to `b` as given (sign chosen by the constructor).
    Slerp {
        /// Start (unit).
        a: DQuat,
        /// End (unit, sign chosen: `−b` for the long way).
        b: DQuat,
    },
    /// Linear Euler angles (radians) in `seq`.
    Euler {
        /// The convention of both keys.
        seq: EulerSeq,
        /// Start angles, radians.
        a: [f64; 3],
        /// End angles, radians.
        b: [f64; 3],
    },
    /// Catmull–Rom cubic on Euler angles (radians) through keys.
    EulerCubic {
        /// The convention of all keys.
        seq: EulerSeq,
        /// Key angles, radians; key `i` at `t = i/(K−1)`.
        keys: Vec<[f64; 3]>,
    },
    /// Squad through keys.
    Squad(SquadSpline),
}

impl RotationPath {
    /// A quaternion path between unit `a` and `b` (`Lerp`, `Nlerp`, `Slerp`): short way unless
    /// `long_way` (then via `−b`). `None` for `Euler`/`Squad` or a zero quaternion.
    pub fn from_two(method: InterpMethod, a: DQuat, b: DQuat, long_way: bool) -> Option<Self> {
        let a = quat_normalize(a)?;
        let b = quat_normalize(b)?;
        let b = if long_way { align_sign_long(a, b) } else { align_sign(a, b) };
        match method {
            InterpMethod::Lerp => Some(RotationPath::Lerp { a, b }),
            InterpMethod::Nlerp => Some(RotationPath::Nlerp { a, b }),
            InterpMethod::Slerp => Some(RotationPath::Slerp { a, b }),
            _ => None,
        }
    }

    /// The (unit, except for `Lerp`) quaternion at `t`.
    pub fn eval(&self, t: f64) -> DQuat {
        match self {
            RotationPath::Lerp { a, b } => lerp_quat(*a, *b, t),
            RotationPath::Nlerp { a, b } => quat_normalize(lerp_quat(*a, *b, t)).unwrap_or(*a),
            RotationPath::Slerp { a, b } => slerp_raw(*a, *b, t),
            RotationPath::Euler { seq, a, b } => euler_lerp(*seq, *a, *b, t),
            RotationPath::EulerCubic { seq, keys } => quat_from_euler(*seq, euler_catmull_rom(keys, t)),
            RotationPath::Squad(s) => s.eval(t),
        }
    }

    /// Angular speed `|ω|` in radians per unit t at `t` (analytic for all but squad).
    pub fn angular_speed(&self, t: f64) -> f64 {
        match self {
            RotationPath::Lerp { a, b } | RotationPath::Nlerp { a, b } => {
                // n = p/|p|, n' = (p' − n (n·p'))/|p|, |ω| = 2|n'|.
                let p = lerp_quat(*a, *b, t);
                let dp = quat_add(*b, quat_neg(*a));
                let np = quat_norm(p);
                if np < 1e-12 {
                    return f64::INFINITY;
                }
                let n = quat_scale(p, 1.0 / np);
                let tang = quat_add(dp, quat_scale(n, -quat_dot(n, dp)));
                2.0 * quat_norm(tang) / np
            }
            RotationPath::Slerp { a, b } => {
                let om = s3_angle(*a, *b);
                2.0 * om
            }
            RotationPath::Euler { seq, a, b } => {
                let rates = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                euler_angular_velocity(*seq, lerp3(*a, *b, t), rates).length()
            }
            RotationPath::EulerCubic { seq, keys } => {
                let (p, dp) = euler_catmull_rom_with_rate(keys, t);
                euler_angular_velocity(*seq, p, dp).length()
            }
            RotationPath::Squad(s) => s.angular_speed(t),
        }
    }

    /// Sample at `t`: point, chord norm (Lerp), angle from the start, angular speed.
    pub fn sample(&self, t: f64) -> PathSample {
        let q = self.eval(t);
        let start = self.eval(0.0);
        let norm = match self {
            RotationPath::Lerp { .. } => Some(quat_norm(q)),
            _ => None,
        };
        let qn = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
        let sn = quat_normalize(start).unwrap_or(DQuat::IDENTITY);
        PathSample {
            t,
            quat: q,
            norm,
            angle_from_start: quat_angle_between(sn, qn),
            angular_speed: self.angular_speed(t),
        }
    }

    /// `n` samples uniform in `t ∈ [0, 1]`, both ends included (`n = 1` gives `t = 0`).
    pub fn samples(&self, n: usize) -> Vec<PathSample> {
        sample_ts(n).into_iter().map(|t| self.sample(t)).collect()
    }
}

/// `n` parameters uniform in `[0, 1]` including both ends (`n = 1` → `[0]`, `n = 0` → `[]`).
pub fn sample_ts(n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![0.0],
        _ => (0..n).map(|i| i as f64 / (n - 1) as f64).collect(),
    }
}
