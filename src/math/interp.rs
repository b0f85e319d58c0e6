//! Interpolation of rotations (`f64`, radians inside; "deg per unit t" only in
//! [`PathSample::angular_speed_deg_per_t`]-style helpers at the edges).
//!
//! Parameter `t ∈ [0, 1]`; with K keys, key `i` sits at `t = i/(K−1)` unless key times are given
//! ([`RotationPath::with_times`]; then `t` is in the times' unit). Angular speed is the magnitude
//! of the angular velocity `|ω| = 2 |q'|` (for unit `q`), in radians per unit `t`; angular
//! acceleration is `|dω/dt|`, radians per unit `t²`. Both are exact (closed forms, or the chain
//! rule carried through the formulas by [`Jet`]s), never finite differences.

use std::f64::consts::PI;

use glam::{DMat3, DQuat, DVec3};

use super::euler::{EulerSeq, quat_from_euler};
use super::matrix::matrix_from_elementary;
use super::motion::Motion;
use super::quat::{quat_angle_between, quat_exp, quat_log, quat_norm, quat_normalize};
use super::spline::{MinAccelSpline, RotationSpline, SplineError, check_times, locate};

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
    /// The C² cubic rotation spline (scipy's `RotationSpline`).
    Spline,
    /// The minimum-angular-acceleration curve (a Riemannian cubic spline, natural ends).
    MinAccel,
}

impl InterpMethod {
    /// All methods, in CLI order.
    pub const ALL: [InterpMethod; 7] = [
        InterpMethod::Slerp,
        InterpMethod::Nlerp,
        InterpMethod::Lerp,
        InterpMethod::Euler,
        InterpMethod::Squad,
        InterpMethod::Spline,
        InterpMethod::MinAccel,
    ];

    /// Parses `slerp|nlerp|lerp|euler|squad|spline|min-accel`.
    #[must_use]
    pub fn from_name(s: &str) -> Option<InterpMethod> {
        InterpMethod::ALL.into_iter().find(|m| m.name() == s)
    }

    /// The lowercase name used in the CLI and URL hash.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            InterpMethod::Slerp => "slerp",
            InterpMethod::Nlerp => "nlerp",
            InterpMethod::Lerp => "lerp",
            InterpMethod::Euler => "euler",
            InterpMethod::Squad => "squad",
            InterpMethod::Spline => "spline",
            InterpMethod::MinAccel => "min-accel",
        }
    }
}

/// A scalar with its first and second derivatives along the path parameter (`v`, `dv/dt`,
/// `d²v/dt²`): forward-mode differentiation, so every rate below is the exact chain rule of the
/// formula it is computed with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet {
    /// Value.
    pub v: f64,
    /// First derivative.
    pub d1: f64,
    /// Second derivative.
    pub d2: f64,
}

impl Jet {
    /// A constant (zero derivatives).
    #[must_use]
    pub const fn constant(v: f64) -> Jet {
        Jet { v, d1: 0.0, d2: 0.0 }
    }

    /// A parameter moving at constant `rate` (`d2 = 0`).
    #[must_use]
    pub const fn var(v: f64, rate: f64) -> Jet {
        Jet { v, d1: rate, d2: 0.0 }
    }

    /// `f(self)` given `f`, `f'` and `f''` at `self.v`.
    #[must_use]
    pub fn chain(self, f: f64, f1: f64, f2: f64) -> Jet {
        Jet { v: f, d1: f1 * self.d1, d2: f2 * self.d1 * self.d1 + f1 * self.d2 }
    }

    /// `sin`.
    #[must_use]
    pub fn sin(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        self.chain(s, c, -s)
    }

    /// `cos`.
    #[must_use]
    pub fn cos(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        self.chain(c, -s, -c)
    }

    /// `√self` (for `self.v > 0`).
    #[must_use]
    pub fn sqrt(self) -> Jet {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r, -0.25 / (r * self.v))
    }

    /// `atan2(self, x)` (radians).
    #[must_use]
    pub fn atan2(self, x: Jet) -> Jet {
        let y = self;
        let d = x.v * x.v + y.v * y.v;
        let n = x.v * y.d1 - y.v * x.d1;
        let n1 = x.v * y.d2 - y.v * x.d2;
        let dd = 2.0 * (x.v * x.d1 + y.v * y.d1);
        Jet { v: y.v.atan2(x.v), d1: n / d, d2: (n1 * d - n * dd) / (d * d) }
    }
}

impl std::ops::Add for Jet {
    type Output = Jet;
    fn add(self, o: Jet) -> Jet {
        Jet { v: self.v + o.v, d1: self.d1 + o.d1, d2: self.d2 + o.d2 }
    }
}

impl std::ops::Sub for Jet {
    type Output = Jet;
    fn sub(self, o: Jet) -> Jet {
        Jet { v: self.v - o.v, d1: self.d1 - o.d1, d2: self.d2 - o.d2 }
    }
}

impl std::ops::Mul for Jet {
    type Output = Jet;
    fn mul(self, o: Jet) -> Jet {
        Jet {
            v: self.v * o.v,
            d1: self.d1 * o.v + self.v * o.d1,
            d2: self.d2 * o.v + 2.0 * self.d1 * o.d1 + self.v * o.d2,
        }
    }
}

impl std::ops::Mul<f64> for Jet {
    type Output = Jet;
    fn mul(self, k: f64) -> Jet {
        Jet { v: self.v * k, d1: self.d1 * k, d2: self.d2 * k }
    }
}

impl std::ops::Div for Jet {
    type Output = Jet;
    fn div(self, o: Jet) -> Jet {
        let r = 1.0 / o.v;
        self * o.chain(r, -r * r, 2.0 * r * r * r)
    }
}

/// A quaternion path point with its first and second derivatives (R⁴), see [`Jet`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QJet {
    /// Value.
    pub v: DQuat,
    /// `dq/dt`.
    pub d1: DQuat,
    /// `d²q/dt²`.
    pub d2: DQuat,
}

const QZERO: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);

impl QJet {
    /// A fixed quaternion.
    #[must_use]
    pub const fn constant(q: DQuat) -> QJet {
        QJet { v: q, d1: QZERO, d2: QZERO }
    }

    fn comp(self, i: usize) -> Jet {
        let c = |q: DQuat| match i {
            0 => q.x,
            1 => q.y,
            2 => q.z,
            _ => q.w,
        };
        Jet { v: c(self.v), d1: c(self.d1), d2: c(self.d2) }
    }

    fn from_comps(x: Jet, y: Jet, z: Jet, w: Jet) -> QJet {
        QJet {
            v: DQuat::from_xyzw(x.v, y.v, z.v, w.v),
            d1: DQuat::from_xyzw(x.d1, y.d1, z.d1, w.d1),
            d2: DQuat::from_xyzw(x.d2, y.d2, z.d2, w.d2),
        }
    }

    /// Conjugate.
    #[must_use]
    pub fn conj(self) -> QJet {
        QJet { v: self.v.conjugate(), d1: self.d1.conjugate(), d2: self.d2.conjugate() }
    }

    /// `self / |self|`; non-finite where `|self| = 0`.
    #[must_use]
    pub fn normalize(self) -> QJet {
        let c = [self.comp(0), self.comp(1), self.comp(2), self.comp(3)];
        let n2 = c.iter().fold(Jet::constant(0.0), |a, x| a + *x * *x);
        let inv = Jet::constant(1.0) / n2.sqrt();
        QJet::from_comps(c[0] * inv, c[1] * inv, c[2] * inv, c[3] * inv)
    }

    /// `self^u` for a unit `self` (the rotation angle scaled by `u`): `(cos uθ, sin uθ n)` with
    /// `θ = atan2(|v|, w)`; below `|v|² = 1e-8` a series in `|v|²` keeps the derivatives exact
    /// through the identity.
    #[must_use]
    pub fn pow(self, u: Jet) -> QJet {
        let (x, y, z, w) = (self.comp(0), self.comp(1), self.comp(2), self.comp(3));
        let s = x * x + y * y + z * z;
        let (cos_part, factor) = if s.v < 1e-8 && w.v > 0.0 {
            // θ² = asin²|v| = s + s²/3 + …; cos uθ and sin uθ / sin θ as series in θ².
            let th2 = s + s * s * (1.0 / 3.0);
            let u2 = u * u;
            let one = Jet::constant(1.0);
            let c = one - u2 * th2 * 0.5 + u2 * u2 * th2 * th2 * (1.0 / 24.0);
            let a = one - u2;
            let f = u * (one + a * th2 * (1.0 / 6.0) + a * (Jet::constant(7.0) - u2 * 3.0) * th2 * th2 * (1.0 / 360.0));
            (c, f)
        } else {
            let n = s.sqrt();
            let ut = u * n.atan2(w);
            (ut.cos(), ut.sin() / n)
        };
        QJet::from_comps(x * factor, y * factor, z * factor, cos_part)
    }

    /// World angular velocity `ω = 2 vec(q' q*)` (per unit t) and its derivative
    /// `dω/dt = 2 vec(q'' q* + q' q*')` (per unit t²) of a unit path.
    #[must_use]
    pub fn motion(self) -> Motion {
        let vec = |q: DQuat| DVec3::new(q.x, q.y, q.z) * 2.0;
        let omega = vec(self.d1 * self.v.conjugate());
        let alpha = vec(self.d2 * self.v.conjugate() + self.d1 * self.d1.conjugate());
        Motion { quat: self.v, omega, alpha }
    }
}

impl std::ops::Mul for QJet {
    type Output = QJet;
    /// Hamilton product (product rule).
    fn mul(self, o: QJet) -> QJet {
        let m = |a: DQuat, b: DQuat| a * b;
        QJet {
            v: m(self.v, o.v),
            d1: m(self.d1, o.v) + m(self.v, o.d1),
            d2: m(self.d2, o.v) + m(self.d1, o.d1) * 2.0 + m(self.v, o.d2),
        }
    }
}

/// `slerp_raw(a, b, u)` as `a (a* b)^u` on jets. Fixed ends equal to rounding (`|vec(a* b)| <
/// 1e-15`) give the constant `a`, so equal keys have exactly zero rates.
#[must_use]
pub fn slerp_jet(a: QJet, b: QJet, u: Jet) -> QJet {
    let c = a.conj() * b;
    let fixed = [a.d1, a.d2, b.d1, b.d2].iter().all(|d| *d == QZERO);
    if fixed && DVec3::new(c.v.x, c.v.y, c.v.z).length() < 1e-15 {
        return QJet::constant(a.v);
    }
    a * c.pow(u)
}

/// Unit quaternion jet of a rotation by angle jet `a` (radians) about coordinate axis `axis`.
fn elementary_jet(axis: usize, a: Jet) -> QJet {
    let half = a * 0.5;
    let (s, c) = (half.sin(), half.cos());
    let z = Jet::constant(0.0);
    match axis % 3 {
        0 => QJet::from_comps(s, z, z, c),
        1 => QJet::from_comps(z, s, z, c),
        _ => QJet::from_comps(z, z, s, c),
    }
}

/// [`quat_from_euler`] on angle jets (radians).
fn euler_jet(seq: EulerSeq, a: [Jet; 3]) -> QJet {
    let ax = seq.axes();
    let (q1, q2, q3) = (elementary_jet(ax[0], a[0]), elementary_jet(ax[1], a[1]), elementary_jet(ax[2], a[2]));
    if seq.is_intrinsic() { q1 * q2 * q3 } else { q3 * q2 * q1 }
}

/// `b` or `−b`, whichever is on the same hemisphere as `a` (`a·b ≥ 0`): the short way.
#[must_use]
pub fn align_sign(a: DQuat, b: DQuat) -> DQuat {
    if a.dot(b) < 0.0 { -b } else { b }
}

/// `b` or `−b`, whichever makes `a·b ≤ 0`: the long way (through `−q1`).
#[must_use]
pub fn align_sign_long(a: DQuat, b: DQuat) -> DQuat {
    if a.dot(b) >= 0.0 { -b } else { b }
}

/// Raw chord `(1−t) a + t b` in R⁴ (no normalization, no sign alignment).
#[must_use]
pub fn lerp_quat(a: DQuat, b: DQuat, t: f64) -> DQuat {
    a * (1.0 - t) + b * t
}

/// Normalized chord between `a` and the short-way sign of `b`.
#[must_use]
pub fn nlerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let b = align_sign(a, b);
    quat_normalize(lerp_quat(a, b, t)).unwrap_or(a)
}

/// Piecewise slerp at global `t` through `aligned` keys (sign-aligned along the chain, as in
/// [`SquadSpline::keys`]); key `i` at `t = i/(K−1)`.
#[must_use]
pub fn piecewise_slerp(aligned: &[DQuat], t: f64) -> DQuat {
    match aligned {
        [] => DQuat::IDENTITY,
        [only] => *only,
        _ => {
            let (i, h) = segment(aligned.len(), t);
            slerp_raw(aligned[i], aligned[i + 1], h)
        }
    }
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
#[must_use]
pub fn slerp_raw(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let d = a.dot(b);
    let perp = b - a * d;
    // A second Gram–Schmidt pass removes the rounding left along `a`.
    let perp = perp - a * perp.dot(a);
    let pn = quat_norm(perp);
    if pn.is_nan() || pn <= 1e-12 {
        if d >= 0.0 {
            // Ω < 1e-12: the normalized chord is exact to O(Ω³).
            return quat_normalize(lerp_quat(a, b, t)).unwrap_or(a);
        }
        // Antipodal: any great circle works; take a fixed perpendicular.
        let p = perpendicular(a);
        let (s, c) = (t * PI).sin_cos();
        return (a * c) + (p * s);
    }
    let om = pn.atan2(d);
    let u = perp * (1.0 / pn);
    let (s, c) = (t * om).sin_cos();
    (a * c) + (u * s)
}

/// `Ω vec(û a*)` for [`slerp_raw`]`(a, b, ·)`: half its (constant) world angular velocity per
/// unit t, from the same Gram–Schmidt frame (`û` the unit tangent at `a`, `Ω` the S³ arc).
fn slerp_velocity(a: DQuat, b: DQuat) -> DVec3 {
    let d = a.dot(b);
    let perp = b - a * d;
    let perp = perp - a * perp.dot(a);
    let pn = quat_norm(perp);
    let (om, u) = if pn.is_nan() || pn <= 1e-12 {
        if d >= 0.0 {
            // The chord: Ω û ≈ b − a.
            (1.0, b - a)
        } else {
            (PI, perpendicular(a))
        }
    } else {
        (pn.atan2(d), (perp * (1.0 / pn)))
    };
    let v = u * a.conjugate();
    DVec3::new(v.x, v.y, v.z) * om
}

/// Slerp the short way (`b` sign-aligned to `a`).
#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    slerp_raw(a, align_sign(a, b), t)
}

/// Slerp the long way (through `−b`: the rotation turns more than 180°).
#[must_use]
pub fn slerp_long(a: DQuat, b: DQuat, t: f64) -> DQuat {
    slerp_raw(a, align_sign_long(a, b), t)
}

/// Linear interpolation of Euler angles (radians) exactly as given: `(1−t) a + t b` then
/// [`quat_from_euler`].
#[must_use]
pub fn euler_lerp(seq: EulerSeq, a: [f64; 3], b: [f64; 3], t: f64) -> DQuat {
    quat_from_euler(seq, lerp3(a, b, t))
}

fn lerp3(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

/// Angular velocity (rad per unit t, world frame) of Euler angles `angles` (radians) moving at
/// `rates` (rad per unit t) in `seq`. Extrinsic `abc`: `ω = ṫ3 e_c + ṫ2 R_c e_b + ṫ1 R_c R_b e_a`;
/// intrinsic `ABC`: `ω = ṫ1 e_a + ṫ2 R_a e_b + ṫ3 R_a R_b e_c`.
#[must_use]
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
#[must_use]
pub fn euler_catmull_rom(keys: &[[f64; 3]], t: f64) -> [f64; 3] {
    euler_catmull_rom_with_rate(keys, t).0
}

/// [`euler_catmull_rom`] and its derivative `d angles / dt` (radians per unit t).
#[must_use]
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
    let tangent = |j: usize| catmull_rom_tangent(keys, j);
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

/// Catmull–Rom tangent of the angle triples at key `j` (per unit of the local parameter): the
/// central difference inside, the one-sided one at the ends. Needs at least 2 keys.
fn catmull_rom_tangent(keys: &[[f64; 3]], j: usize) -> [f64; 3] {
    let k = keys.len();
    let (lo, hi, s) = if j == 0 {
        (0, 1, 1.0)
    } else if j == k - 1 {
        (k - 2, k - 1, 1.0)
    } else {
        (j - 1, j + 1, 0.5)
    };
    [(keys[hi][0] - keys[lo][0]) * s, (keys[hi][1] - keys[lo][1]) * s, (keys[hi][2] - keys[lo][2]) * s]
}

/// [`euler_catmull_rom`] on segment `i` at the local parameter jet `h` (rates `dh/dt`): the
/// angles (radians) as jets, for exact angular velocity and acceleration.
fn euler_catmull_rom_jet(keys: &[[f64; 3]], i: usize, h: Jet) -> [Jet; 3] {
    let k = keys.len();
    if k < 2 {
        return keys.first().copied().unwrap_or([0.0; 3]).map(Jet::constant);
    }
    let i = i.min(k - 2);
    let tangent = |j: usize| catmull_rom_tangent(keys, j);
    let (p0, p1, m0, m1) = (keys[i], keys[i + 1], tangent(i), tangent(i + 1));
    let one = Jet::constant(1.0);
    let h2 = h * h;
    let h3 = h2 * h;
    let b00 = h3 * 2.0 - h2 * 3.0 + one;
    let b10 = h3 - h2 * 2.0 + h;
    let b01 = h3 * -2.0 + h2 * 3.0;
    let b11 = h3 - h2;
    std::array::from_fn(|c| b00 * p0[c] + b10 * m0[c] + b01 * p1[c] + b11 * m1[c])
}

/// Segment index `i ∈ [0, K−2]` and local parameter `h ∈ [0, 1]` of global `t` (clamped) for
/// K ≥ 2 keys at `t = i/(K−1)`.
#[must_use]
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
    #[must_use]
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
            let inv = q[i].conjugate();
            let l1 = quat_log(inv * q[i + 1]).unwrap_or(DQuat::from_xyzw(0., 0., 0., 0.));
            let l0 = quat_log(inv * q[i - 1]).unwrap_or(DQuat::from_xyzw(0., 0., 0., 0.));
            let e = quat_exp((l1 + l0) * -0.25);
            s.push(q[i] * e);
        }
        Some(SquadSpline { keys: q, controls: s })
    }

    /// The rotation at global `t ∈ [0, 1]` (clamped):
    /// `slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1−h))`.
    #[must_use]
    pub fn eval(&self, t: f64) -> DQuat {
        let (i, h) = segment(self.keys.len(), t);
        squad_segment(self.keys[i], self.keys[i + 1], self.controls[i], self.controls[i + 1], h)
    }

    /// Rotation, world `ω` (rad per unit t) and `dω/dt` (rad per unit t²) at global `t ∈ [0, 1]`
    /// (clamped), exact. At a key, the segment to the right (the last segment at `t = 1`).
    #[must_use]
    pub fn motion(&self, t: f64) -> Motion {
        let (i, h) = segment(self.keys.len(), t);
        self.motion_in_segment(i, Jet::var(h, (self.keys.len() - 1) as f64))
    }

    /// [`SquadSpline::motion`] on segment `i` at local parameter jet `h` (its rates are
    /// `dh/dt`): `slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1−h))` on jets.
    #[must_use]
    pub fn motion_in_segment(&self, i: usize, h: Jet) -> Motion {
        let i = i.min(self.keys.len() - 2);
        let c = QJet::constant;
        let a = slerp_jet(c(self.keys[i]), c(self.keys[i + 1]), h);
        let b = slerp_jet(c(self.controls[i]), c(self.controls[i + 1]), h);
        let u = h * (Jet::constant(1.0) - h) * 2.0;
        let m = slerp_jet(a, b, u).motion();
        Motion { quat: squad_segment(self.keys[i], self.keys[i + 1], self.controls[i], self.controls[i + 1], h.v), ..m }
    }

    /// Angular speed `|ω|` in rad per unit t at `t` (exact; at a key, the segment to the right,
    /// which agrees since squad is C¹).
    #[must_use]
    pub fn angular_speed(&self, t: f64) -> f64 {
        self.motion(t).speed()
    }

    /// `|dω/dt|` in rad per unit t² at `t` (exact; it jumps at the keys: squad is not C²).
    #[must_use]
    pub fn angular_accel(&self, t: f64) -> f64 {
        self.motion(t).accel()
    }
}

/// One squad segment at local `h ∈ [0, 1]` (no sign alignment inside).
#[must_use]
pub fn squad_segment(q0: DQuat, q1: DQuat, s0: DQuat, s1: DQuat, h: f64) -> DQuat {
    slerp_raw(slerp_raw(q0, q1, h), slerp_raw(s0, s1, h), 2.0 * h * (1.0 - h))
}

/// `|ω| = 2 |q' − q (q·q')|` for a unit path `q(t)` on `[0, 1]` by 4th-order finite differences
/// (step 1e-4; central inside, one-sided near the ends), rad per unit t. For smooth paths.
pub fn angular_speed_numeric(f: impl Fn(f64) -> DQuat, t: f64) -> f64 {
    let q = f(t);
    let d = derivative4(&f, t, 1e-4, 0.0, 1.0);
    2.0 * quat_norm(d - q * q.dot(d))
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
            acc += p * c;
        }
        acc * (1.0 / (12.0 * h))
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
    /// Parameter: in `[0, 1]`, or in the key times' unit for a timed path.
    pub t: f64,
    /// The point: unit for every method except the raw chord of [`RotationPath::Lerp`].
    pub quat: DQuat,
    /// `|q|` of the raw chord ([`RotationPath::Lerp`] only).
    pub norm: Option<f64>,
    /// Rotation angle from the path's start rotation, radians in `[0, π]`.
    pub angle_from_start: f64,
    /// Angular speed `|ω|`, radians per unit `t`.
    pub angular_speed: f64,
    /// Angular acceleration `|dω/dt|`, radians per unit `t²`.
    pub angular_accel: f64,
}

/// A path of rotations over `t ∈ [0, 1]`, or over its key times ([`RotationPath::domain`]).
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
    /// The C² rotation spline through keys at its own times (uniform `i/(K−1)` by default).
    Spline(RotationSpline),
    /// The minimum-acceleration curve through keys at its own times.
    MinAccel(MinAccelSpline),
    /// One of the `[0, 1]` paths above with its keys moved to `times` (one per key, strictly
    /// increasing): `t ∈ [T_0, T_{K−1}]` maps linearly on each segment onto that segment's
    /// `[i/(K−1), (i+1)/(K−1)]`, so the shape is kept and the rates are rescaled per segment.
    Timed {
        /// The path in its own parameter `[0, 1]`.
        path: Box<RotationPath>,
        /// Key times.
        times: Vec<f64>,
    },
}

impl RotationPath {
    /// A quaternion path between unit `a` and `b` (`Lerp`, `Nlerp`, `Slerp`): short way unless
    /// `long_way` (then via `−b`). `None` for the other methods or a zero quaternion.
    #[must_use]
    pub fn from_two(method: InterpMethod, a: DQuat, b: DQuat, long_way: bool) -> Option<Self> {
        let a = quat_normalize(a)?;
        let b = quat_normalize(b)?;
        let b = if long_way { align_sign_long(a, b) } else { align_sign(a, b) };
        match method {
            InterpMethod::Lerp => Some(RotationPath::Lerp { a, b }),
            InterpMethod::Nlerp => Some(RotationPath::Nlerp { a, b }),
            InterpMethod::Slerp => Some(RotationPath::Slerp { a, b }),
            InterpMethod::Euler | InterpMethod::Squad | InterpMethod::Spline | InterpMethod::MinAccel => None,
        }
    }

    /// The same path with its keys at `times` (strictly increasing, one per key): spline and
    /// min-accel are rebuilt at those times (their shape depends on them); the others are
    /// reparametrised segment by segment ([`RotationPath::Timed`]).
    pub fn with_times(self, times: &[f64]) -> Result<RotationPath, SplineError> {
        check_times(times, self.key_count())?;
        match self {
            RotationPath::Spline(s) => Ok(RotationPath::Spline(RotationSpline::new(times, s.keys())?)),
            RotationPath::MinAccel(m) => {
                let keys: Vec<DQuat> = key_samples(&m);
                Ok(RotationPath::MinAccel(MinAccelSpline::new(times, &keys)?))
            }
            RotationPath::Timed { path, .. } => Ok(RotationPath::Timed { path, times: times.to_vec() }),
            p => Ok(RotationPath::Timed { path: Box::new(p), times: times.to_vec() }),
        }
    }

    /// Number of keys (2 for the two-key paths).
    #[must_use]
    pub fn key_count(&self) -> usize {
        match self {
            RotationPath::EulerCubic { keys, .. } => keys.len(),
            RotationPath::Squad(s) => s.keys.len(),
            RotationPath::Spline(s) => s.keys().len(),
            RotationPath::MinAccel(m) => m.key_times().len(),
            RotationPath::Timed { times, .. } => times.len(),
            _ => 2,
        }
    }

    /// The parameter range: `[0, 1]`, or the first and last key times.
    #[must_use]
    pub fn domain(&self) -> (f64, f64) {
        match self {
            RotationPath::Spline(s) => s.domain(),
            RotationPath::MinAccel(m) => m.domain(),
            RotationPath::Timed { times, .. } => (times[0], times[times.len() - 1]),
            _ => (0.0, 1.0),
        }
    }

    /// The (unit, except for `Lerp`) quaternion at `t` (clamped to the domain).
    #[must_use]
    pub fn eval(&self, t: f64) -> DQuat {
        match self {
            RotationPath::Lerp { a, b } => lerp_quat(*a, *b, t),
            RotationPath::Nlerp { a, b } => quat_normalize(lerp_quat(*a, *b, t)).unwrap_or(*a),
            RotationPath::Slerp { a, b } => slerp_raw(*a, *b, t),
            RotationPath::Euler { seq, a, b } => euler_lerp(*seq, *a, *b, t),
            RotationPath::EulerCubic { seq, keys } => quat_from_euler(*seq, euler_catmull_rom(keys, t)),
            RotationPath::Squad(s) => s.eval(t),
            RotationPath::Spline(s) => s.eval(t),
            RotationPath::MinAccel(m) => m.eval(t),
            RotationPath::Timed { path, times } => {
                let (i, tau) = locate(times, t);
                let h = tau / (times[i + 1] - times[i]);
                path.eval((i as f64 + h.clamp(0.0, 1.0)) / (times.len() - 1) as f64)
            }
        }
    }

    /// Rotation (normalised for `Lerp`), world angular velocity (rad per unit t) and angular
    /// acceleration (rad per unit t²) at `t`, exact. Where a path's rate jumps (at keys) this is
    /// the segment to the right, the last segment at the end. A raw chord through zero (lerp
    /// of antipodal keys at its middle) has infinite rates there.
    #[must_use]
    pub fn motion(&self, t: f64) -> Motion {
        match self {
            RotationPath::Spline(s) => s.motion(t),
            RotationPath::MinAccel(m) => m.motion(t),
            RotationPath::Timed { path, times } => {
                let (i, tau) = locate(times, t);
                let dt = times[i + 1] - times[i];
                path.segment_motion(i, Jet::var(tau / dt, 1.0 / dt))
            }
            p => {
                let k = p.key_count();
                let (i, h) = segment(k, t);
                p.segment_motion(i, Jet::var(h, (k - 1) as f64))
            }
        }
    }

    /// Motion on key segment `i` at local parameter jet `h ∈ [0, 1]` (whose rates are `dh/dt`)
    /// for the `[0, 1]`-parameter paths.
    fn segment_motion(&self, i: usize, h: Jet) -> Motion {
        let n = (self.key_count().max(2) - 1) as f64;
        // The global parameter u = (i + h)/(K−1) as a jet.
        let u = Jet { v: (i as f64 + h.v) / n, d1: h.d1 / n, d2: h.d2 / n };
        match self {
            RotationPath::Lerp { a, b } | RotationPath::Nlerp { a, b } => {
                let p = lerp_quat(*a, *b, u.v);
                if quat_norm(p) < 1e-12 {
                    let inf = DVec3::splat(f64::INFINITY);
                    return Motion { quat: p, omega: inf, alpha: inf };
                }
                let d = *b - *a;
                let pj = QJet { v: p, d1: (d * u.d1), d2: (d * u.d2) };
                pj.normalize().motion()
            }
            RotationPath::Slerp { a, b } => {
                // ω is constant: 2Ω vec(û a*), û the arc's unit tangent at `a` (as in slerp_raw).
                let q = slerp_raw(*a, *b, u.v);
                let w = 2.0 * slerp_velocity(*a, *b);
                Motion { quat: q, omega: w * u.d1, alpha: w * u.d2 }
            }
            RotationPath::Euler { seq, a, b } => {
                let ang: [Jet; 3] = std::array::from_fn(|c| Jet::constant(a[c]) + u * (b[c] - a[c]));
                Motion { quat: euler_lerp(*seq, *a, *b, u.v), ..euler_jet(*seq, ang).motion() }
            }
            RotationPath::EulerCubic { seq, keys } => {
                let m = euler_jet(*seq, euler_catmull_rom_jet(keys, i, h)).motion();
                Motion { quat: quat_from_euler(*seq, m_angles(keys, i, h.v)), ..m }
            }
            RotationPath::Squad(s) => s.motion_in_segment(i, h),
            RotationPath::Spline(_) | RotationPath::MinAccel(_) | RotationPath::Timed { .. } => {
                let (lo, hi) = self.domain();
                let t = lo + u.v * (hi - lo);
                self.motion(t).rescaled(u.d1 * (hi - lo))
            }
        }
    }

    /// Angular speed `|ω|` in radians per unit t at `t` (exact).
    #[must_use]
    pub fn angular_speed(&self, t: f64) -> f64 {
        self.motion(t).speed()
    }

    /// Angular acceleration `|dω/dt|` in radians per unit t² at `t` (exact).
    #[must_use]
    pub fn angular_accel(&self, t: f64) -> f64 {
        self.motion(t).accel()
    }

    /// Sample at `t`: point, chord norm (Lerp), angle from the start, angular speed and
    /// acceleration.
    #[must_use]
    pub fn sample(&self, t: f64) -> PathSample {
        let q = self.eval(t);
        let start = self.eval(self.domain().0);
        let norm = match self {
            RotationPath::Lerp { .. } => Some(quat_norm(q)),
            RotationPath::Timed { path, .. } if matches!(**path, RotationPath::Lerp { .. }) => Some(quat_norm(q)),
            _ => None,
        };
        let qn = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
        let sn = quat_normalize(start).unwrap_or(DQuat::IDENTITY);
        let m = self.motion(t);
        PathSample {
            t,
            quat: q,
            norm,
            angle_from_start: quat_angle_between(sn, qn),
            angular_speed: m.speed(),
            angular_accel: m.accel(),
        }
    }

    /// `n` samples uniform over the domain, both ends included (`n = 1` gives its start).
    #[must_use]
    pub fn samples(&self, n: usize) -> Vec<PathSample> {
        let (lo, hi) = self.domain();
        sample_ts(n).into_iter().map(|u| self.sample(if u >= 1.0 { hi } else { lo + (hi - lo) * u })).collect()
    }
}

/// The keys of a min-accel curve (its samples at the key times).
fn key_samples(m: &MinAccelSpline) -> Vec<DQuat> {
    let per = (m.samples().len() - 1) / (m.key_times().len() - 1);
    m.samples().iter().step_by(per.max(1)).copied().collect()
}

/// Catmull–Rom angles on segment `i` at local `h` (radians).
fn m_angles(keys: &[[f64; 3]], i: usize, h: f64) -> [f64; 3] {
    euler_catmull_rom_jet(keys, i, Jet::constant(h)).map(|j| j.v)
}

/// `n` parameters uniform in `[0, 1]` including both ends (`n = 1` → `[0]`, `n = 0` → `[]`).
#[must_use]
pub fn sample_ts(n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![0.0],
        _ => (0..n).map(|i| i as f64 / (n - 1) as f64).collect(),
    }
}
