//! Smooth rotation curves through many keys at given times (`f64`; radians, time `t` in the keys'
//! own unit, angular rates in rad per unit `t`, accelerations in rad per unit `t²`).
//!
//! - [`RotationSpline`]: the C² cubic rotation spline, the same curve as scipy's
//!   `RotationSpline(times, rotations)`: on segment `i`, `R(t) = R_i exp([r(t − t_i)]×)` with `r` a
//!   cubic in the rotation vector, angular rate and acceleration continuous at the keys. As in
//!   scipy, the end angular rates are the end chords' mean rates `log(R_0ᵀR_1)/Δt_0` and
//!   `log(R_{K−2}ᵀR_{K−1})/Δt_{K−2}` (scipy's construction; not "natural" ends).
//! - [`MinAccelSpline`]: the curve through the keys that minimises `∫‖dω/dt‖² dt` (a Riemannian
//!   cubic spline on SO(3), natural ends), computed on a fine grid by Gauss–Newton and drawn as the
//!   C² spline through the optimised grid rotations.
//!
//! Frames: `ω` and `dω/dt` are returned in the world frame ([`Motion`]); scipy reports the body
//! frame (`Rᵀω`), see [`RotationSpline::body_rates`]. `‖dω/dt‖` is the same in both frames.

use std::fmt;

use glam::{DMat3, DQuat, DVec3};

use super::axis_angle::{quat_from_rotvec, rotvec_from_quat};
use super::matrix::skew;
use super::motion::Motion;
use super::quat::quat_normalize;

/// Why a spline could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum SplineError {
    /// Fewer than two keys.
    TooFewKeys(usize),
    /// `times` and keys differ in count.
    TimesCount {
        /// Number of keys.
        keys: usize,
        /// Number of times.
        times: usize,
    },
    /// `times[index]` is not finite or not greater than the time before it.
    TimesNotIncreasing(usize),
    /// Key `index` is zero or not finite.
    BadKey(usize),
    /// The linear solve for the key rates broke down (non-finite input reached it).
    Singular,
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::TooFewKeys(n) => write!(f, "needs at least 2 keys, got {n}"),
            SplineError::TimesCount { keys, times } => write!(f, "{times} times for {keys} keys (need one per key)"),
            SplineError::TimesNotIncreasing(i) => {
                write!(f, "times must be finite and strictly increasing (time {} is not)", i + 1)
            }
            SplineError::BadKey(i) => write!(f, "key {} is zero or not finite", i + 1),
            SplineError::Singular => write!(f, "the key-rate system is singular"),
        }
    }
}

impl std::error::Error for SplineError {}

/// Key times `i/(K−1)`, `i = 0..K` (the default parameter `t ∈ [0, 1]`); `[0]` for one key.
#[must_use]
pub fn uniform_times(k: usize) -> Vec<f64> {
    match k {
        0 => Vec::new(),
        1 => vec![0.0],
        _ => (0..k).map(|i| i as f64 / (k - 1) as f64).collect(),
    }
}

/// Checks that `times` has one finite, strictly increasing entry per key.
pub fn check_times(times: &[f64], keys: usize) -> Result<(), SplineError> {
    if times.len() != keys {
        return Err(SplineError::TimesCount { keys, times: times.len() });
    }
    for (i, t) in times.iter().enumerate() {
        if !t.is_finite() || (i > 0 && *t <= times[i - 1]) {
            return Err(SplineError::TimesNotIncreasing(i));
        }
    }
    Ok(())
}

/// Segment `i` (`t_i ≤ t < t_{i+1}`, the last segment for `t ≥ t_{K−2}`) and `τ = t − t_i`, for
/// `t` clamped to `[t_0, t_{K−1}]`; `times` has ≥ 2 increasing entries.
#[must_use]
pub fn locate(times: &[f64], t: f64) -> (usize, f64) {
    let n = times.len();
    let (lo, hi) = (times[0], times[n - 1]);
    let t = if t.is_finite() { t.clamp(lo, hi) } else { lo };
    // The first key after t (scipy's searchsorted(side="right")), minus one.
    let i = times.partition_point(|&x| x <= t).saturating_sub(1).min(n - 2);
    (i, t - times[i])
}

/// Rotation vector of `aᵀb` (radians, the short way); below 1e-15 rad, rounding of equal keys,
/// exactly zero.
fn relative_rotvec(a: DQuat, b: DQuat) -> DVec3 {
    let r = rotvec_from_quat(a.conjugate() * b);
    if r.length() < 1e-15 { DVec3::ZERO } else { r }
}

/// `exp` of a rotation vector `r` (radians) as a unit quaternion, for the bounded `r` of a
/// spline segment (no overflow guard needed): `(cos(θ/2), sin(θ/2) r/θ)`, series below 1e-4.
#[inline]
fn exp_rotvec(r: DVec3) -> DQuat {
    let th = r.length();
    let (s, c) = (0.5 * th).sin_cos();
    let k = if th < 1e-4 { 0.5 - th * th / 48.0 } else { s / th };
    DQuat::from_xyzw(r.x * k, r.y * k, r.z * k, c)
}

/// `(1 − cos θ)/θ²` and `(θ − sin θ)/θ³` for `θ = |r|` (series below 1e-2, where the closed
/// forms cancel).
fn jr_coeffs(theta: f64) -> (f64, f64) {
    if theta < 1e-2 {
        let t2 = theta * theta;
        (0.5 - t2 / 24.0 + t2 * t2 / 720.0, 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0)
    } else {
        let (s, c) = theta.sin_cos();
        ((1.0 - c) / (theta * theta), (theta - s) / (theta * theta * theta))
    }
}

/// `(1 − (θ/2) cot(θ/2))/θ²` for `θ = |r|` (series below 1e-2).
fn jr_inv_coeff(theta: f64) -> f64 {
    if theta < 1e-2 {
        let t2 = theta * theta;
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        (1.0 - 0.5 * theta / (0.5 * theta).tan()) / (theta * theta)
    }
}

/// The right Jacobian `J_r(r) = I − k₁[r]× + k₂[r]×²` of `exp` on SO(3): body angular rate
/// `ω_b = J_r(r) r'` of `R = exp([r]×)` (scipy's `_rotvec_dot_to_angular_rate_matrix`).
#[must_use]
pub fn right_jacobian(r: DVec3) -> DMat3 {
    let (k1, k2) = jr_coeffs(r.length());
    let s = skew(r);
    DMat3::IDENTITY - s * k1 + s * s * k2
}

/// `J_r(r)⁻¹ = I + ½[r]× + k[r]×²`: `r' = J_r⁻¹ ω_b` (scipy's `_angular_rate_to_rotvec_dot_matrix`).
#[must_use]
pub fn right_jacobian_inv(r: DVec3) -> DMat3 {
    let k = jr_inv_coeff(r.length());
    let s = skew(r);
    DMat3::IDENTITY + s * 0.5 + s * s * k
}

/// `J_r(r) v` without forming the matrix.
fn jr_apply(r: DVec3, v: DVec3) -> DVec3 {
    let (k1, k2) = jr_coeffs(r.length());
    let c = r.cross(v);
    v - c * k1 + r.cross(c) * k2
}

/// The part of `dω_b/dt` quadratic in `r'`: `dω_b/dt = J_r(r) r'' + n(r, r')` (scipy's
/// `_angular_acceleration_nonlinear_term`; its small-angle series is taken one order further
/// and with the exact `x⁷/1260` coefficient).
fn accel_nonlinear(r: DVec3, rd: DVec3) -> DVec3 {
    let x = r.length();
    let dp = r.dot(rd);
    let cp = r.cross(rd);
    let ccp = r.cross(cp);
    let dccp = rd.cross(cp);
    let (k1, k2, k3) = if x < 2e-2 {
        let x2 = x * x;
        (
            1.0 / 12.0 - x2 / 180.0 + x2 * x2 / 6720.0,
            -1.0 / 60.0 + x2 / 1260.0 - x2 * x2 / 60480.0,
            1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0,
        )
    } else {
        let (s, c) = x.sin_cos();
        let x2 = x * x;
        ((-x * s - 2.0 * (c - 1.0)) / (x2 * x2), (-2.0 * x + 3.0 * s - x * c) / (x2 * x2 * x), (x - s) / (x2 * x))
    };
    (cp * k1 + ccp * k2) * dp + dccp * k3
}

/// Solves the block-tridiagonal system `sub_j x_{j−1} + diag_j x_j + sup_j x_{j+1} = b_j`
/// (3×3 blocks; `sub[0]` and `sup[m−1]` unused) by block elimination. `None` if a pivot block is
/// singular or a result is not finite.
fn solve_block_tridiagonal(sub: &[DMat3], diag: &[DMat3], sup: &[DMat3], b: &[DVec3]) -> Option<Vec<DVec3>> {
    let m = diag.len();
    let mut c = Vec::with_capacity(m);
    let mut y = Vec::with_capacity(m);
    for j in 0..m {
        let (s, rhs) = if j == 0 { (diag[0], b[0]) } else { (diag[j] - sub[j] * c[j - 1], b[j] - sub[j] * y[j - 1]) };
        let det = s.determinant();
        if !det.is_finite() || det.abs() < 1e-300 {
            return None;
        }
        let inv = s.inverse();
        c.push(if j + 1 < m { inv * sup[j] } else { DMat3::ZERO });
        y.push(inv * rhs);
    }
    for j in (0..m.saturating_sub(1)).rev() {
        let next = y[j + 1];
        y[j] -= c[j] * next;
    }
    y.iter().all(|v| v.is_finite()).then_some(y)
}

/// The keys normalised to unit quaternions; [`SplineError::BadKey`] names the first that is zero
/// or not finite.
fn unit_keys(keys: &[DQuat]) -> Result<Vec<DQuat>, SplineError> {
    let mut q = Vec::with_capacity(keys.len());
    for (i, key) in keys.iter().enumerate() {
        q.push(quat_normalize(*key).ok_or(SplineError::BadKey(i))?);
    }
    Ok(q)
}

/// The cubic of each segment, `[c₃, c₂, c₁]` (see [`RotationSpline`]'s `coeffs`): segment `i`
/// starts at the rate of key `i` (`first` for key 0, else `rates[i − 1]`) and ends at
/// rotation-vector rate `A_i ω_{i+1}`, with `r(h) = rv[i]`.
fn segment_coeffs(rv: &[DVec3], dt: &[f64], a: &[DMat3], first: DVec3, rates: &[DVec3]) -> Vec<[DVec3; 3]> {
    (0..rv.len())
        .map(|i| {
            let start = if i == 0 { first } else { rates[i - 1] };
            let end = a[i] * rates[i];
            let (r, h) = (rv[i], dt[i]);
            [(r * -2.0 + (start + end) * h) / (h * h * h), (r * 3.0 - (start * 2.0 + end) * h) / (h * h), start]
        })
        .collect()
}

/// The key-rate system of a spline with at least two segments: angular acceleration matched at
/// each interior key, a block-tridiagonal system in the interior rates whose right-hand side
/// carries the nonlinear term at the current rates (so it is solved by fixed-point passes).
struct RateSystem<'a> {
    /// Relative rotation vector of each segment.
    rv: &'a [DVec3],
    /// Length in time of each segment.
    dt: &'a [f64],
    /// `J_r(rv_i)⁻¹` per segment.
    a: &'a [DMat3],
    /// `J_r(rv_i)` per segment.
    ainv: Vec<DMat3>,
    /// Row `j` (the acceleration match at key `j + 1`): the blocks below, on and above the diagonal.
    sub: Vec<DMat3>,
    diag: Vec<DMat3>,
    sup: Vec<DMat3>,
    /// The right-hand side's linear part, before the end rates and the nonlinear term.
    base: Vec<DVec3>,
}

impl<'a> RateSystem<'a> {
    /// The system's blocks for segments `rv` of lengths `dt` (`rv.len() ≥ 2`), `a = J_r(rv)⁻¹`.
    fn new(rv: &'a [DVec3], dt: &'a [f64], a: &'a [DMat3]) -> RateSystem<'a> {
        let m = rv.len() - 1;
        let ainv: Vec<DMat3> = rv.iter().map(|r| right_jacobian(*r)).collect();
        // Row j is the acceleration match at key j + 1.
        let sub: Vec<DMat3> = (0..m).map(|j| if j == 0 { DMat3::ZERO } else { ainv[j] * (2.0 / dt[j]) }).collect();
        let diag: Vec<DMat3> = (0..m).map(|j| DMat3::IDENTITY * (4.0 * (1.0 / dt[j] + 1.0 / dt[j + 1]))).collect();
        let sup: Vec<DMat3> =
            (0..m).map(|j| if j + 1 < m { a[j + 1] * (2.0 / dt[j + 1]) } else { DMat3::ZERO }).collect();
        let base: Vec<DVec3> =
            (0..m).map(|j| (rv[j] / (dt[j] * dt[j]) + rv[j + 1] / (dt[j + 1] * dt[j + 1])) * 6.0).collect();
        RateSystem { rv, dt, a, ainv, sub, diag, sup, base }
    }

    /// The right-hand side's linear part with the end rates moved over: `first` at key 0 and
    /// `last` at key K−1.
    fn ends(&self, first: DVec3, last: DVec3) -> Vec<DVec3> {
        let (m, segs) = (self.base.len(), self.rv.len());
        let mut b0 = self.base.clone();
        b0[0] -= self.ainv[0] * first * (2.0 / self.dt[0]);
        b0[m - 1] -= self.a[segs - 1] * last * (2.0 / self.dt[segs - 1]);
        b0
    }

    /// One pass of the fixed-point iteration: solve for the interior rates with the nonlinear
    /// term at the current ones; true when no component moved by `tol·(1 + |ω|)`.
    fn pass(&self, rates: &mut [DVec3], b0: &[DVec3], tol: f64) -> Result<bool, SplineError> {
        let (rv, a) = (self.rv, self.a);
        let b: Vec<DVec3> = (0..self.base.len()).map(|j| b0[j] - accel_nonlinear(rv[j], a[j] * rates[j])).collect();
        let new = solve_block_tridiagonal(&self.sub, &self.diag, &self.sup, &b).ok_or(SplineError::Singular)?;
        let mut done = true;
        for (old, n) in rates.iter_mut().zip(&new) {
            let d = (*n - *old).abs();
            done &= (0..3).all(|c| d[c] < tol * (1.0 + n[c].abs()));
            *old = *n;
        }
        Ok(done)
    }

    /// scipy's ends: the end rates stay at the end chords' mean rates (`first`, and the last
    /// entry of `rates`), the interior rates are iterated until they settle.
    fn solve_chord_ends(
        &self,
        first: DVec3,
        rates: &mut [DVec3],
        max_iter: usize,
        tol: f64,
    ) -> Result<(), SplineError> {
        let b0 = self.ends(first, rates[self.rv.len() - 1]);
        for _ in 0..max_iter {
            if self.pass(rates, &b0, tol)? {
                break;
            }
        }
        Ok(())
    }

    /// Natural ends: the end rates join the iteration, each pass setting them so the end
    /// accelerations vanish. Start: `r''(0) = 2c₂ = 0`. End: `J_r r''(h) + n(r, r'(h)) = 0` with
    /// `r''(h) = (−6r + 2hω_s + 4hr'_e)/h²`, solved for `r'_e` at the current `r'_e`.
    fn solve_natural(
        &self,
        first: &mut DVec3,
        rates: &mut [DVec3],
        max_iter: usize,
        tol: f64,
    ) -> Result<(), SplineError> {
        let (rv, dt, a) = (self.rv, self.dt, self.a);
        let l = rv.len() - 1;
        for _ in 0..max_iter {
            let b0 = self.ends(*first, rates[l]);
            let inner = self.pass(rates, &b0, tol)?;
            let (r0, h0) = (rv[0], dt[0]);
            let new_first = (r0 * (3.0 / h0) - a[0] * rates[0]) * 0.5;
            let (r, h) = (rv[l], dt[l]);
            let nl = a[l] * accel_nonlinear(r, a[l] * rates[l]);
            let new_end = (r * 6.0 - rates[l - 1] * (2.0 * h) - nl * (h * h)) / (4.0 * h);
            let new_last = jr_apply(r, new_end);
            let moved = (new_first - *first).abs().max((new_last - rates[l]).abs());
            let scale = DVec3::ONE + new_first.abs().max(new_last.abs());
            *first = new_first;
            rates[l] = new_last;
            if inner && (0..3).all(|c| moved[c] < tol * scale[c]) {
                break;
            }
        }
        Ok(())
    }
}

/// scipy's fixed-point iteration limits for the key rates (`RotationSpline.MAX_ITER`, `TOL`).
const SCIPY_MAX_ITER: usize = 10;
const SCIPY_TOL: f64 = 1e-9;

/// The C² cubic rotation spline through keys at `times` (scipy's `RotationSpline`). Evaluation
/// clamps `t` to `[t_0, t_{K−1}]`.
#[derive(Clone, Debug, PartialEq)]
pub struct RotationSpline {
    times: Vec<f64>,
    /// Unit keys (signs as given; only the rotation matters).
    keys: Vec<DQuat>,
    /// Per segment, the rotation-vector cubic `r(τ) = ((c₃τ + c₂)τ + c₁)τ`, as `[c₃, c₂, c₁]`.
    coeffs: Vec<[DVec3; 3]>,
    /// `1/Δt` when the keys are evenly spaced (to 1e-12), so a segment is found without a search.
    inv_step: Option<f64>,
}

impl RotationSpline {
    /// The spline through `keys` at strictly increasing `times` (one per key, ≥ 2), solved
    /// exactly as scipy does (10 fixed-point passes at most, tolerance 1e-9).
    pub fn new(times: &[f64], keys: &[DQuat]) -> Result<RotationSpline, SplineError> {
        Self::with_solver(times, keys, SCIPY_MAX_ITER, SCIPY_TOL)
    }

    /// [`RotationSpline::new`] with keys at [`uniform_times`] (`t ∈ [0, 1]`).
    pub fn uniform(keys: &[DQuat]) -> Result<RotationSpline, SplineError> {
        Self::new(&uniform_times(keys.len()), keys)
    }

    /// As [`RotationSpline::new`] with the key-rate iteration's limits given: at most `max_iter`
    /// passes, stopping once every rate component moves by less than `tol·(1 + |rate|)`.
    pub fn with_solver(
        times: &[f64],
        keys: &[DQuat],
        max_iter: usize,
        tol: f64,
    ) -> Result<RotationSpline, SplineError> {
        Self::build(times, keys, max_iter, tol, false)
    }

    /// The same construction with natural ends instead of scipy's chord rates: `dω/dt = 0` at
    /// the first and last key (the end rates are iterated with the interior ones, to `tol`).
    pub fn natural(times: &[f64], keys: &[DQuat], max_iter: usize, tol: f64) -> Result<RotationSpline, SplineError> {
        Self::build(times, keys, max_iter, tol, true)
    }

    fn build(
        times: &[f64],
        keys: &[DQuat],
        max_iter: usize,
        tol: f64,
        natural: bool,
    ) -> Result<RotationSpline, SplineError> {
        let k = keys.len();
        if k < 2 {
            return Err(SplineError::TooFewKeys(k));
        }
        check_times(times, k)?;
        let q = unit_keys(keys)?;
        let segs = k - 1;
        let dt: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        // Relative rotation vector of each segment (the short way, |r| ≤ π).
        let rv: Vec<DVec3> = q.windows(2).map(|w| relative_rotvec(w[0], w[1])).collect();
        // rates[i]: body rate at key i + 1 while solving (the last one, at key K−1, stays fixed).
        let mut rates: Vec<DVec3> = rv.iter().zip(&dt).map(|(r, d)| *r / *d).collect();
        let mut first = rates[0];
        let a: Vec<DMat3> = rv.iter().map(|r| right_jacobian_inv(*r)).collect();
        if segs > 1 {
            let system = RateSystem::new(&rv, &dt, &a);
            if natural {
                system.solve_natural(&mut first, &mut rates, max_iter, tol)?;
            } else {
                system.solve_chord_ends(first, &mut rates, max_iter, tol)?;
            }
        }
        let coeffs = segment_coeffs(&rv, &dt, &a, first, &rates);
        let step = (times[segs] - times[0]) / segs as f64;
        let even = dt.iter().all(|d| (d - step).abs() <= 1e-12 * step);
        Ok(RotationSpline { times: times.to_vec(), keys: q, coeffs, inv_step: even.then(|| 1.0 / step) })
    }

    /// The key times.
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The unit keys.
    #[must_use]
    pub fn keys(&self) -> &[DQuat] {
        &self.keys
    }

    /// `[t_0, t_{K−1}]`.
    #[must_use]
    pub fn domain(&self) -> (f64, f64) {
        (self.times[0], self.times[self.times.len() - 1])
    }

    /// [`locate`], with a direct guess for evenly spaced keys (then corrected by comparisons,
    /// so the segment is exactly the searched one).
    #[inline]
    fn segment_of(&self, t: f64) -> (usize, f64) {
        let Some(inv) = self.inv_step else { return locate(&self.times, t) };
        let n = self.times.len();
        let (lo, hi) = (self.times[0], self.times[n - 1]);
        let t = if t.is_finite() { t.clamp(lo, hi) } else { lo };
        let mut i = (((t - lo) * inv) as usize).min(n - 2);
        while i > 0 && t < self.times[i] {
            i -= 1;
        }
        while i + 2 < n && t >= self.times[i + 1] {
            i += 1;
        }
        (i, t - self.times[i])
    }

    /// Segment, rotation vector and its first and second `t`-derivatives at `t`.
    fn local(&self, t: f64) -> (usize, DVec3, DVec3, DVec3) {
        let (i, tau) = self.segment_of(t);
        let [c3, c2, c1] = self.coeffs[i];
        let r = ((c3 * tau + c2) * tau + c1) * tau;
        let rd = (c3 * (3.0 * tau) + c2 * 2.0) * tau + c1;
        let rdd = c3 * (6.0 * tau) + c2 * 2.0;
        (i, r, rd, rdd)
    }

    /// The unit quaternion at `t` (clamped to the domain): `q_i · exp(r/2)`.
    #[must_use]
    pub fn eval(&self, t: f64) -> DQuat {
        let (i, tau) = self.segment_of(t);
        let [c3, c2, c1] = self.coeffs[i];
        let r = ((c3 * tau + c2) * tau + c1) * tau;
        self.keys[i] * exp_rotvec(r)
    }

    /// scipy's `spline(t, 1)` and `spline(t, 2)`: body-frame angular rate (rad per unit t) and
    /// its derivative (rad per unit t²).
    #[must_use]
    pub fn body_rates(&self, t: f64) -> (DVec3, DVec3) {
        let (_, r, rd, rdd) = self.local(t);
        (jr_apply(r, rd), jr_apply(r, rdd) + accel_nonlinear(r, rd))
    }

    /// Rotation, world angular velocity (rad per unit t) and its derivative (rad per unit t²)
    /// at `t`; `ω_world = R ω_b`, and `dω_world/dt = R dω_b/dt` because `ω_b × ω_b = 0`.
    #[must_use]
    pub fn motion(&self, t: f64) -> Motion {
        let (i, r, rd, rdd) = self.local(t);
        let q = self.keys[i] * exp_rotvec(r);
        let wb = jr_apply(r, rd);
        let ab = jr_apply(r, rdd) + accel_nonlinear(r, rd);
        Motion { quat: q, omega: q * wb, alpha: q * ab }
    }
}

/// Settings of the [`MinAccelSpline`] solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinAccelOptions {
    /// Grid intervals per key segment (the optimised curve has `(K−1)·substeps + 1` samples).
    pub substeps: usize,
    /// Gauss–Newton iterations at most.
    pub max_iter: usize,
    /// Converged when the largest sample update of a step is below this (radians).
    pub step_tol: f64,
}

impl Default for MinAccelOptions {
    fn default() -> Self {
        MinAccelOptions { substeps: 16, max_iter: 60, step_tol: 1e-10 }
    }
}

/// How a [`MinAccelSpline`] solve went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinAccelReport {
    /// Gauss–Newton steps taken.
    pub iterations: usize,
    /// Whether the last step moved every sample by less than [`MinAccelOptions::step_tol`].
    pub converged: bool,
    /// Discrete energy `Σ_j hm_j ‖a_j‖²` of the start (the C² spline's samples), rad² per unit t³.
    pub start_energy: f64,
    /// Discrete energy at the end, rad² per unit t³.
    pub energy: f64,
    /// Largest sample update of the last step, radians.
    pub last_step: f64,
    /// `‖∇E‖_∞` at the end (rad per unit t³ per radian of update).
    pub gradient: f64,
}

/// The minimum-angular-acceleration curve through keys at given times (natural ends):
/// minimises `∫‖dω/dt‖² dt` over curves through the keys.
///
/// Discretisation: samples `R_j` at `t_j`, [`MinAccelOptions::substeps`] equal steps per key
/// segment, keys held fixed. With `φ_j = log(R_jᵀR_{j+1})` (a vector equally in `R_j`'s and
/// `R_{j+1}`'s body frame) the acceleration at `t_j` is `a_j = (φ_j/h_j − φ_{j−1}/h_{j−1})/hm_j`,
/// `hm_j = (h_{j−1} + h_j)/2`, and `E = Σ_{interior j} hm_j ‖a_j‖²`; no end terms, which gives the
/// natural end conditions. `E` is minimised by Gauss–Newton in right-perturbation charts
/// `R_j exp([δ_j]×)` (block-banded normal equations, exact Jacobians `J_r⁻¹`), with a
/// halving line search so `E` never rises; started from [`RotationSpline`]. The curve between
/// samples is the C² spline through them ([`RotationSpline::natural`], the samples as keys), which
/// gives `ω` and `dω/dt` in closed form and passes through every key exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct MinAccelSpline {
    curve: RotationSpline,
    /// The original keys and times.
    key_times: Vec<f64>,
    report: MinAccelReport,
}

impl MinAccelSpline {
    /// Solves with [`MinAccelOptions::default`].
    pub fn new(times: &[f64], keys: &[DQuat]) -> Result<MinAccelSpline, SplineError> {
        Self::with_options(times, keys, MinAccelOptions::default())
    }

    /// [`MinAccelSpline::new`] at [`uniform_times`].
    pub fn uniform(keys: &[DQuat]) -> Result<MinAccelSpline, SplineError> {
        Self::new(&uniform_times(keys.len()), keys)
    }

    /// Solves with the given grid and stopping rule.
    pub fn with_options(times: &[f64], keys: &[DQuat], opts: MinAccelOptions) -> Result<MinAccelSpline, SplineError> {
        let start = RotationSpline::new(times, keys)?;
        let sub = opts.substeps.max(1);
        let segs = keys.len() - 1;
        let mut ts = Vec::with_capacity(segs * sub + 1);
        let mut fixed = Vec::with_capacity(segs * sub + 1);
        for i in 0..segs {
            let (a, b) = (times[i], times[i + 1]);
            for s in 0..sub {
                ts.push(a + (b - a) * s as f64 / sub as f64);
                fixed.push(s == 0);
            }
        }
        ts.push(times[segs]);
        fixed.push(true);
        let mut q: Vec<DQuat> = ts.iter().map(|t| start.eval(*t)).collect();
        // The keys themselves, not the spline's rounding of them.
        for (i, key) in start.keys().iter().enumerate() {
            q[i * sub] = *key;
        }
        let report = gauss_newton(&ts, &mut q, &fixed, &opts);
        // Dense samples: the key-rate iteration converges in a few passes; let it finish.
        let curve = RotationSpline::natural(&ts, &q, 100, 1e-13)?;
        Ok(MinAccelSpline { curve, key_times: times.to_vec(), report })
    }

    /// The solve's outcome.
    #[must_use]
    pub fn report(&self) -> MinAccelReport {
        self.report
    }

    /// The keys' times.
    #[must_use]
    pub fn key_times(&self) -> &[f64] {
        &self.key_times
    }

    /// The optimised samples' times (keys included).
    #[must_use]
    pub fn sample_times(&self) -> &[f64] {
        self.curve.times()
    }

    /// The optimised samples (unit; keys included, exactly as given up to normalisation).
    #[must_use]
    pub fn samples(&self) -> &[DQuat] {
        self.curve.keys()
    }

    /// `[t_0, t_{K−1}]`.
    #[must_use]
    pub fn domain(&self) -> (f64, f64) {
        self.curve.domain()
    }

    /// The rotation at `t` (clamped).
    #[must_use]
    pub fn eval(&self, t: f64) -> DQuat {
        self.curve.eval(t)
    }

    /// Rotation, world `ω` (rad per unit t) and `dω/dt` (rad per unit t²) at `t`.
    #[must_use]
    pub fn motion(&self, t: f64) -> Motion {
        self.curve.motion(t)
    }
}

/// Discrete chords `φ_j = log(R_jᵀR_{j+1})` and the energy `Σ hm_j ‖a_j‖²`.
fn chords_and_energy(ts: &[f64], q: &[DQuat]) -> (Vec<DVec3>, f64) {
    let phi: Vec<DVec3> = q.windows(2).map(|w| relative_rotvec(w[0], w[1])).collect();
    let mut e = 0.0;
    for j in 1..q.len() - 1 {
        let (h0, h1) = (ts[j] - ts[j - 1], ts[j + 1] - ts[j]);
        let d = phi[j] / h1 - phi[j - 1] / h0;
        e += d.length_squared() / (0.5 * (h0 + h1));
    }
    (phi, e)
}

/// Symmetric positive-definite band matrix, lower band stored: `l[p][d] = A[p][p−d]`.
struct Band {
    n: usize,
    w: usize,
    l: Vec<f64>,
}

impl Band {
    fn new(n: usize, w: usize) -> Band {
        Band { n, w, l: vec![0.0; n * (w + 1)] }
    }

    fn add(&mut self, p: usize, q: usize, v: f64) {
        if p >= q && p - q <= self.w {
            self.l[p * (self.w + 1) + (p - q)] += v;
        }
    }

    fn get(&self, p: usize, q: usize) -> f64 {
        self.l[p * (self.w + 1) + (p - q)]
    }

    /// Solves `A x = b` by band Cholesky in place; `None` if not positive definite.
    #[allow(clippy::needless_range_loop)] // index loops read like the factorisation
    fn solve(mut self, b: &mut [f64]) -> Option<()> {
        let (n, w) = (self.n, self.w);
        for p in 0..n {
            let lo = p.saturating_sub(w);
            for q in lo..=p {
                let mut s = self.get(p, q);
                for k in lo.max(q.saturating_sub(w))..q {
                    s -= self.get(p, k) * self.get(q, k);
                }
                let idx = p * (w + 1) + (p - q);
                if p == q {
                    if s.is_nan() || s <= 0.0 {
                        return None;
                    }
                    self.l[idx] = s.sqrt();
                } else {
                    self.l[idx] = s / self.get(q, q);
                }
            }
        }
        for p in 0..n {
            let mut s = b[p];
            for k in p.saturating_sub(w)..p {
                s -= self.get(p, k) * b[k];
            }
            b[p] = s / self.get(p, p);
        }
        for p in (0..n).rev() {
            let mut s = b[p];
            for k in p + 1..(p + w + 1).min(n) {
                s -= self.get(k, p) * b[k];
            }
            b[p] = s / self.get(p, p);
        }
        b.iter().all(|v| v.is_finite()).then_some(())
    }
}

/// Minimises the discrete energy over the samples not `fixed`, in place.
fn gauss_newton(ts: &[f64], q: &mut [DQuat], fixed: &[bool], opts: &MinAccelOptions) -> MinAccelReport {
    let (mut phi, mut energy) = chords_and_energy(ts, q);
    let mut report = MinAccelReport {
        iterations: 0,
        converged: fixed.iter().all(|f| *f),
        start_energy: energy,
        energy,
        last_step: 0.0,
        gradient: 0.0,
    };
    if report.converged {
        return report;
    }
    for it in 0..opts.max_iter {
        let (band, g) = normal_equations(ts, &phi, fixed);
        report.gradient = g.iter().fold(0.0, |m, v| m.max(v.abs()));
        let mut step: Vec<f64> = g.iter().map(|v| -v).collect();
        if band.solve(&mut step).is_none() {
            break;
        }
        let accepted = line_search(ts, q, fixed, &step, energy);
        report.iterations = it + 1;
        let longest = (0..q.len()).map(|j| sample_step(&step, j).length()).fold(0.0, f64::max);
        report.last_step = accepted.as_ref().map_or(0.0, |a| longest * a.scale);
        let Some(a) = accepted else {
            // No decrease possible along the Gauss–Newton direction: at the minimum to rounding
            // (unless the energy itself overflowed).
            report.converged = energy.is_finite();
            break;
        };
        q.copy_from_slice(&a.q);
        (phi, energy) = (a.phi, a.energy);
        report.energy = energy;
        if report.last_step < opts.step_tol {
            report.converged = energy.is_finite();
            break;
        }
    }
    report.energy = energy;
    report
}

/// Sample `j`'s 3 unknowns of a step (a rotation vector, radians).
fn sample_step(step: &[f64], j: usize) -> DVec3 {
    DVec3::new(step[3 * j], step[3 * j + 1], step[3 * j + 2])
}

/// The Gauss–Newton normal equations `JᵀJ δ = −Jᵀr` of the discrete energy at chords `phi`:
/// the banded `JᵀJ` and the gradient `Jᵀr`. Unknowns 3j..3j+3 per sample; residual j couples
/// samples j−1, j, j+1, so the matrix has blocks two apart: scalar half-bandwidth 8. Fixed
/// samples get an identity block (their step is 0).
fn normal_equations(ts: &[f64], phi: &[DVec3], fixed: &[bool]) -> (Band, Vec<f64>) {
    let n = fixed.len();
    let dim = 3 * n;
    let mut band = Band::new(dim, 8);
    let mut g = vec![0.0; dim];
    let jinv: Vec<DMat3> = phi.iter().map(|p| right_jacobian_inv(*p)).collect();
    for j in 1..n - 1 {
        let (h0, h1) = (ts[j] - ts[j - 1], ts[j + 1] - ts[j]);
        let s = 1.0 / (0.5 * (h0 + h1)).sqrt();
        let res = (phi[j] / h1 - phi[j - 1] / h0) * s;
        // ∂φ_{j−1}/∂δ_{j−1} = −J_r⁻¹(φ_{j−1})ᵀ, ∂φ_{j−1}/∂δ_j = J_r⁻¹(φ_{j−1}); same for φ_j.
        let blocks = [
            (j - 1, jinv[j - 1].transpose() * (s / h0)),
            (j, (jinv[j].transpose() * (-1.0 / h1) - jinv[j - 1] * (1.0 / h0)) * s),
            (j + 1, jinv[j] * (s / h1)),
        ];
        for (a, ja) in blocks.iter().filter(|(a, _)| !fixed[*a]) {
            let jt_r = ja.transpose() * res;
            for (r, gr) in g[3 * a..3 * a + 3].iter_mut().enumerate() {
                *gr += jt_r[r];
            }
            for (b, jb) in blocks.iter().filter(|(b, _)| !fixed[*b] && b <= a) {
                let m = ja.transpose() * *jb;
                for r in 0..3 {
                    for c in 0..3 {
                        band.add(3 * a + r, 3 * b + c, m.col(c)[r]);
                    }
                }
            }
        }
    }
    let free_diag = (0..dim).filter(|i| !fixed[i / 3]);
    let maxdiag = free_diag.clone().map(|i| band.get(i, i)).fold(0.0, f64::max);
    for i in 0..dim {
        // A whisper of damping keeps the factorisation safe when the grid is nearly degenerate.
        band.add(i, i, if fixed[i / 3] { 1.0 } else { maxdiag * 1e-14 });
    }
    (band, g)
}

/// A step the line search took: its scale on the Gauss–Newton step and the samples, chords and
/// energy it reached.
struct Accepted {
    scale: f64,
    q: Vec<DQuat>,
    phi: Vec<DVec3>,
    energy: f64,
}

/// Halves the step (up to 30 times) until the energy does not rise; `None` where none does.
fn line_search(ts: &[f64], q: &[DQuat], fixed: &[bool], step: &[f64], energy: f64) -> Option<Accepted> {
    let mut scale = 1.0;
    for _ in 0..30 {
        let trial: Vec<DQuat> = q
            .iter()
            .enumerate()
            .map(|(j, &qj)| {
                if fixed[j] {
                    return qj;
                }
                (qj * quat_from_rotvec(sample_step(step, j) * scale).unwrap_or(DQuat::IDENTITY)).normalize()
            })
            .collect();
        let (phi, e) = chords_and_energy(ts, &trial);
        if e.is_finite() && e <= energy {
            return Some(Accepted { scale, q: trial, phi, energy: e });
        }
        scale *= 0.5;
    }
    None
}

/// `∫ ‖α(t)‖² dt` over `[breaks[0], breaks.last()]` by 5-point Gauss–Legendre on `per` equal
/// sub-intervals of every break interval (put the breaks where `α` may jump). Units: those of
/// `α` squared times t.
pub fn accel_energy(alpha: impl Fn(f64) -> DVec3, breaks: &[f64], per: usize) -> f64 {
    // Nodes ±√(5 ∓ 2√(10/7))/3, 0 and their weights (322 ± 13√70)/900, 128/225.
    const X: [f64; 5] =
        [-0.906_179_845_938_664, -0.538_469_310_105_683_1, 0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
    const W: [f64; 5] = [
        0.236_926_885_056_189_1,
        0.478_628_670_499_366_5,
        128.0 / 225.0,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
    ];
    let per = per.max(1);
    let mut e = 0.0;
    for w in breaks.windows(2) {
        let h = (w[1] - w[0]) / per as f64;
        for s in 0..per {
            let mid = w[0] + h * (s as f64 + 0.5);
            for (x, wt) in X.iter().zip(W) {
                e += wt * 0.5 * h * alpha(mid + 0.5 * h * x).length_squared();
            }
        }
    }
    e
}
