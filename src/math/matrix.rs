//! 3×3 rotation matrices (`f64`, column-vector convention `v' = R v`, active rotations).
//!
//! Text and arrays are **row-major** (`m00, m01, m02, m10, …`) in the column-vector convention.
//! The lecture's quaternion→matrix slide is the row-vector form, i.e. the transpose
//! ([`matrix_from_quat_row_vector`]). glam stores [`DMat3`] column-major; the helpers here hide
//! that.

use glam::{DMat3, DQuat, DVec3, Mat3, Vec3};

use super::quat::{quat_normalize, to_canonical};

/// Default tolerance for [`is_rotation_matrix`]: `‖MᵀM − I‖_F ≤ 1e-6` and `|det − 1| ≤ 1e-6`.
pub const ROTATION_MATRIX_TOL: f64 = 1e-6;

/// Builds a matrix from rows `m[r][c]` (row-major, column-vector convention).
#[must_use]
pub fn matrix_from_rows(m: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(m[0][0], m[1][0], m[2][0]),
        DVec3::new(m[0][1], m[1][1], m[2][1]),
        DVec3::new(m[0][2], m[1][2], m[2][2]),
    )
}

/// Builds a matrix from 9 numbers in row-major order (`m00, m01, m02, m10, …, m22`).
#[must_use]
pub fn matrix_from_row_major(a: &[f64; 9]) -> DMat3 {
    matrix_from_rows([[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]])
}

/// Rows `m[r][c]` of `m` (row-major, column-vector convention).
#[must_use]
pub fn to_rows(m: DMat3) -> [[f64; 3]; 3] {
    let r0 = m.row(0);
    let r1 = m.row(1);
    let r2 = m.row(2);
    [r0.to_array(), r1.to_array(), r2.to_array()]
}

/// The 9 entries in row-major order.
#[must_use]
pub fn to_row_major(m: DMat3) -> [f64; 9] {
    let r = to_rows(m);
    [r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]]
}

/// Rotation matrix (column-vector form, `v' = R v`) of the unit quaternion `q`:
/// `[[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)], [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]]`.
/// A non-unit `q` is normalized first; a zero `q` gives the identity.
#[must_use]
pub fn matrix_from_quat(q: DQuat) -> DMat3 {
    let q = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    matrix_from_rows([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
    ])
}

/// The lecture's slide form: the **row-vector** matrix (`v'ᵀ = vᵀ M`), the transpose of
/// [`matrix_from_quat`]. Row 0 is `[1−2y²−2z², 2xy+2wz, 2xz−2wy]`.
#[must_use]
pub fn matrix_from_quat_row_vector(q: DQuat) -> DMat3 {
    matrix_from_quat(q).transpose()
}

/// Unit quaternion (canonical sign) of a rotation matrix (column-vector form), stable for every
/// trace: Shepperd/Markley — picks the largest of `4w², 4x², 4y², 4z²` to divide by. A slightly
/// non-orthonormal input gives the normalized result; a non-finite one gives the identity.
#[must_use]
pub fn quat_from_matrix(m: DMat3) -> DQuat {
    let r = to_rows(m);
    let (m00, m01, m02) = (r[0][0], r[0][1], r[0][2]);
    let (m10, m11, m12) = (r[1][0], r[1][1], r[1][2]);
    let (m20, m21, m22) = (r[2][0], r[2][1], r[2][2]);
    let tr = m00 + m11 + m22;
    // Candidates proportional to 4w², 4x², 4y², 4z² (minus a common 1).
    let q = if tr >= m00 && tr >= m11 && tr >= m22 {
        let t = 1.0 + tr;
        DQuat::from_xyzw(m21 - m12, m02 - m20, m10 - m01, t)
    } else if m00 >= m11 && m00 >= m22 {
        let t = 1.0 + m00 - m11 - m22;
        DQuat::from_xyzw(t, m01 + m10, m02 + m20, m21 - m12)
    } else if m11 >= m22 {
        let t = 1.0 - m00 + m11 - m22;
        DQuat::from_xyzw(m01 + m10, t, m12 + m21, m02 - m20)
    } else {
        let t = 1.0 - m00 - m11 + m22;
        DQuat::from_xyzw(m02 + m20, m12 + m21, t, m10 - m01)
    };
    to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY))
}

/// Unit quaternion (canonical sign) of the rotation **nearest** to `m` in Frobenius norm: the
/// orthogonal polar factor of `m` ([`orthonormalize_polar`]), then [`quat_from_matrix`]. This is
/// scipy's `Rotation.from_matrix` (SVD `U Vᵀ`); for an exact rotation it changes nothing beyond
/// rounding. `None` when `m` is not finite, (near) singular, or its polar factor is a reflection
/// (`det m < 0`).
pub fn quat_from_matrix_nearest(m: DMat3) -> Option<DQuat> {
    if !to_row_major(m).iter().all(|x| x.is_finite()) || m.determinant() <= 0.0 {
        return None;
    }
    orthonormalize_polar(m).map(quat_from_matrix)
}

/// Elementary rotation matrix about coordinate axis `axis` (0 = x, 1 = y, 2 = z) by `angle`
/// radians (column-vector form; e.g. `Rz(θ) = [[c, −s, 0], [s, c, 0], [0, 0, 1]]`).
#[must_use]
pub fn matrix_from_elementary(axis: usize, angle: f64) -> DMat3 {
    match axis % 3 {
        0 => DMat3::from_rotation_x(angle),
        1 => DMat3::from_rotation_y(angle),
        _ => DMat3::from_rotation_z(angle),
    }
}

/// Skew-symmetric cross-product matrix `[v]×` (so `[v]× r = v × r`).
#[must_use]
pub fn skew(v: DVec3) -> DMat3 {
    matrix_from_rows([[0.0, -v.z, v.y], [v.z, 0.0, -v.x], [-v.y, v.x, 0.0]])
}

/// Frobenius norm `sqrt(Σ m_ij²)`.
#[must_use]
pub fn frobenius_norm(m: DMat3) -> f64 {
    to_row_major(m).iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Orthonormality error `‖MᵀM − I‖_F` (Frobenius); 0 for an exact rotation or reflection.
#[must_use]
pub fn orthonormality_error(m: DMat3) -> f64 {
    frobenius_norm(m.transpose() * m - DMat3::IDENTITY)
}

/// Determinant (`+1` for a rotation, `−1` for a reflection).
#[must_use]
pub fn determinant(m: DMat3) -> f64 {
    m.determinant()
}

/// True when all entries are finite, `‖MᵀM − I‖_F ≤ tol` and `|det − 1| ≤ tol`.
#[must_use]
pub fn is_rotation_matrix(m: DMat3, tol: f64) -> bool {
    let fin = to_row_major(m).iter().all(|x| x.is_finite());
    fin && orthonormality_error(m) <= tol && (determinant(m) - 1.0).abs() <= tol
}

/// Re-orthonormalization methods (their results differ for a drifted matrix).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OrthoMethod {
    /// Polar decomposition `M = R S` (the closest orthogonal matrix in Frobenius norm).
    Polar,
    /// Gram–Schmidt on columns 0, 1, 2 in that order (the lecture's fix).
    GramSchmidtColumns,
    /// Gram–Schmidt on rows 0, 1, 2 in that order.
    GramSchmidtRows,
    /// Through a quaternion: Shepperd extraction, normalize, back to a matrix.
    ViaQuat,
}

/// Re-orthonormalizes `m` with `method`; `None` if `m` is (near) singular or not finite.
/// Polar and Gram–Schmidt keep the sign of `det` (a reflection stays a reflection);
/// [`OrthoMethod::ViaQuat`] always returns a rotation.
#[must_use]
pub fn orthonormalize(m: DMat3, method: OrthoMethod) -> Option<DMat3> {
    match method {
        OrthoMethod::Polar => orthonormalize_polar(m),
        OrthoMethod::GramSchmidtColumns => orthonormalize_gram_schmidt_columns(m),
        OrthoMethod::GramSchmidtRows => orthonormalize_gram_schmidt_rows(m),
        OrthoMethod::ViaQuat => {
            if to_row_major(m).iter().all(|x| x.is_finite()) {
                Some(matrix_from_quat(quat_from_matrix(m)))
            } else {
                None
            }
        }
    }
}

fn gram_schmidt(c0: DVec3, c1: DVec3, c2: DVec3) -> Option<[DVec3; 3]> {
    let n = |v: DVec3| -> Option<DVec3> {
        let l = v.length();
        if l.is_finite() && l > 1e-12 { Some(v / l) } else { None }
    };
    let e0 = n(c0)?;
    let e1 = n(c1 - c1.dot(e0) * e0)?;
    let e2 = n(c2 - c2.dot(e0) * e0 - c2.dot(e1) * e1)?;
    Some([e0, e1, e2])
}

/// Classical Gram–Schmidt on the columns (column 0 keeps its direction, then 1, then 2).
/// `None` if the columns are (near) linearly dependent.
#[must_use]
pub fn orthonormalize_gram_schmidt_columns(m: DMat3) -> Option<DMat3> {
    let [a, b, c] = gram_schmidt(m.col(0), m.col(1), m.col(2))?;
    Some(DMat3::from_cols(a, b, c))
}

/// Classical Gram–Schmidt on the rows (row 0 keeps its direction, then 1, then 2).
/// `None` if the rows are (near) linearly dependent.
#[must_use]
pub fn orthonormalize_gram_schmidt_rows(m: DMat3) -> Option<DMat3> {
    let [a, b, c] = gram_schmidt(m.row(0), m.row(1), m.row(2))?;
    Some(DMat3::from_cols(a, b, c).transpose())
}

/// Orthogonal polar factor (the closest orthogonal matrix in Frobenius norm, `M = R S`) by
/// Newton iteration `R ← (R + R⁻ᵀ)/2`, quadratically convergent. It stops when a step is at
/// rounding level (`‖ΔR‖_F < 1e-15`) or no longer shrinks (after the first, every Newton step
/// is smaller than the one before until rounding noise), at most 100 steps. `None` if
/// `|det| < 1e-12` or not finite.
#[must_use]
pub fn orthonormalize_polar(m: DMat3) -> Option<DMat3> {
    let mut r = m;
    let mut last_step = f64::INFINITY;
    for i in 0..100 {
        let d = r.determinant();
        if !d.is_finite() || d.abs() < 1e-12 {
            return None;
        }
        let next = (r + r.inverse().transpose()) * 0.5;
        let step = frobenius_norm(next - r);
        if !step.is_finite() {
            return None;
        }
        if i > 1 && step >= last_step {
            break; // stagnating in rounding noise: keep the last iterate
        }
        r = next;
        if step < 1e-15 {
            break;
        }
        last_step = step;
    }
    Some(r)
}

/// Element-wise matrix lerp `(1−t) a + t b` (shows why matrices don't interpolate: the result
/// shears and shrinks; at `t = ½` between `I` and `Rz(π)` it is singular).
#[must_use]
pub fn matrix_lerp(a: DMat3, b: DMat3, t: f64) -> DMat3 {
    a * (1.0 - t) + b * t
}

/// One drift step in f64: `R ← R + dt [ω]× R` (adding the derivative; ω in rad per unit time,
/// world frame).
#[must_use]
pub fn drift_step_f64(r: DMat3, omega: DVec3, dt: f64) -> DMat3 {
    r + skew(omega) * r * dt
}

/// One drift step in f32: `R ← R + dt [ω]× R` (ω in rad per unit time, world frame).
#[must_use]
pub fn drift_step_f32(r: Mat3, omega: Vec3, dt: f32) -> Mat3 {
    let s = Mat3::from_cols(
        Vec3::new(0.0, omega.z, -omega.y),
        Vec3::new(-omega.z, 0.0, omega.x),
        Vec3::new(omega.y, -omega.x, 0.0),
    );
    r + s * r * dt
}

/// One point of the drift series (errors measured in f64).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftSample {
    /// Steps taken so far.
    pub step: usize,
    /// Time `step · dt` (same unit as `1/ω`).
    pub t: f64,
    /// `‖RᵀR − I‖_F` of the integrated matrix.
    pub orthonormality_error: f64,
    /// `det R` (starts at 1; grows as `(1 + dt²|ω|²)^step`: `det(I + dt [ω]×) = 1 + dt²|ω|²`).
    pub det: f64,
    /// `‖R − exp(t[ω]×)‖_F`, distance from the exact rotation.
    pub deviation_from_exact: f64,
}

/// The lecture's drift experiment, in f32 and in f64 side by side.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftSeries {
    /// Integrated in `f32` (glam `Mat3`).
    pub f32: Vec<DriftSample>,
    /// Integrated in `f64` (glam `DMat3`).
    pub f64: Vec<DriftSample>,
}

/// The lecture's drift experiment run step by step, in f32 and f64 side by side from `R = I`:
/// `R += dt [ω]× R` (ω in rad per unit time, world frame). It keeps a bounded record for plots
/// (samples at multiples of a stride that doubles when more than `max_samples` are kept), and
/// stops when a column of either matrix grows past `growth_limit` or goes non-finite.
/// Deterministic: the same `(ω, dt, n)` gives the same matrices and samples however it got there.
#[derive(Clone, Debug)]
pub struct DriftIntegrator {
    pub omega: DVec3,
    pub dt: f64,
    /// Steps taken.
    pub step: usize,
    pub r32: Mat3,
    pub r64: DMat3,
    /// Stopped at [`Self::growth_limit`] (or on a non-finite entry).
    pub diverged: bool,
    growth_limit: f64,
    max_samples: usize,
    stride: usize,
    s32: Vec<DriftSample>,
    s64: Vec<DriftSample>,
}

fn max_column(m: DMat3) -> f64 {
    (0..3).map(|i| m.col(i).length()).fold(0.0, f64::max)
}

impl DriftIntegrator {
    /// Starts at `R = I`, step 0 recorded.
    #[must_use]
    pub fn new(omega: DVec3, dt: f64, growth_limit: f64, max_samples: usize) -> Self {
        let mut d = Self {
            omega,
            dt,
            step: 0,
            r32: Mat3::IDENTITY,
            r64: DMat3::IDENTITY,
            diverged: false,
            growth_limit,
            max_samples: max_samples.max(2),
            stride: 1,
            s32: Vec::new(),
            s64: Vec::new(),
        };
        d.record();
        d
    }

    /// The exact rotation `exp(t [ω]×)`.
    #[must_use]
    pub fn exact(&self, t: f64) -> DMat3 {
        let w = self.omega.length();
        if w < 1e-300 || !w.is_finite() { DMat3::IDENTITY } else { DMat3::from_axis_angle(self.omega / w, w * t) }
    }

    /// The sample of matrix `m` at the current step (errors measured in f64).
    #[must_use]
    pub fn sample(&self, m: DMat3) -> DriftSample {
        let t = self.step as f64 * self.dt;
        DriftSample {
            step: self.step,
            t,
            orthonormality_error: orthonormality_error(m),
            det: m.determinant(),
            deviation_from_exact: frobenius_norm(m - self.exact(t)),
        }
    }

    fn record(&mut self) {
        let (a, b) = (self.sample(self.r32.as_dmat3()), self.sample(self.r64));
        self.s32.push(a);
        self.s64.push(b);
    }

    /// The largest column length of either matrix (1 for a rotation).
    #[must_use]
    pub fn growth(&self) -> f64 {
        max_column(self.r64).max(max_column(self.r32.as_dmat3()))
    }

    /// Integrates on to step `n` (stopping early on divergence).
    pub fn advance_to(&mut self, n: usize) {
        let (o32, dt32) = (self.omega.as_vec3(), self.dt as f32);
        while self.step < n && !self.diverged {
            self.r64 = drift_step_f64(self.r64, self.omega, self.dt);
            self.r32 = drift_step_f32(self.r32, o32, dt32);
            self.step += 1;
            let (a, b) = (self.r64, self.r32.as_dmat3());
            if !a.is_finite() || !b.is_finite() || self.growth() > self.growth_limit {
                self.diverged = true;
            }
            if self.step.is_multiple_of(self.stride) {
                self.record();
                if self.s64.len() > self.max_samples {
                    self.stride *= 2;
                    let keep = |s: &DriftSample| s.step.is_multiple_of(self.stride);
                    self.s32.retain(keep);
                    self.s64.retain(keep);
                }
            }
        }
    }

    /// The recorded samples (f64 or f32), ending at the current step.
    #[must_use]
    pub fn series(&self, f64_series: bool) -> Vec<DriftSample> {
        let (s, m) = if f64_series { (&self.s64, self.r64) } else { (&self.s32, self.r32.as_dmat3()) };
        let mut v = s.clone();
        if v.last().is_none_or(|l| l.step != self.step) {
            v.push(self.sample(m));
        }
        v
    }
}

/// Integrates constant angular velocity `omega` (rad per unit time) from `R = I` by adding the
/// derivative `R += dt [ω]× R`, `steps` times, recording every `record_every` steps (and steps 0
/// and `steps`); stops early only on a non-finite entry.
#[must_use]
pub fn drift_experiment(omega: DVec3, dt: f64, steps: usize, record_every: usize) -> DriftSeries {
    let every = record_every.max(1);
    let mut d = DriftIntegrator::new(omega, dt, f64::INFINITY, usize::MAX);
    let mut s64 = vec![d.sample(d.r64)];
    let mut s32 = vec![d.sample(d.r32.as_dmat3())];
    for step in (every..steps).step_by(every).chain(std::iter::once(steps)).filter(|s| *s > 0) {
        d.advance_to(step);
        if d.step != step {
            break;
        }
        s64.push(d.sample(d.r64));
        s32.push(d.sample(d.r32.as_dmat3()));
    }
    DriftSeries { f32: s32, f64: s64 }
}
