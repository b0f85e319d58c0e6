//! Rotations fitted to data: the weighted mean of rotations (scipy's `Rotation.mean`) and the
//! rotation that best aligns two vector sets (scipy's `align_vectors`, Wahba's problem).
//!
//! Both reduce to the top eigenvector of a symmetric 4×4 matrix in quaternion space (Markley's
//! mean; Davenport's q-method / Horn's method for Wahba), solved here by cyclic Jacobi rotations:
//! no SVD needed, the determinant correction of Kabsch comes for free (a unit quaternion is
//! always a proper rotation), and the optimum's value gives the residual directly.
//! Conventions: active rotations, column vectors, Hamilton quaternions, canonical sign on output.

use std::fmt;

use glam::{DQuat, DVec3, DVec4};

use super::quat::{quat_normalize, to_canonical};

/// Eigen-decomposition of a symmetric 4×4 matrix `a` (row-major `a[r][c]`; only symmetry is
/// assumed, the upper triangle is read) by cyclic Jacobi sweeps until the off-diagonal mass is
/// below `1e-30` of the total (at most 64 sweeps; 6–10 are typical). Returns the eigenvalues in
/// descending order and the matching unit eigenvectors.
#[allow(clippy::needless_range_loop)] // index loops read like the textbook algorithm
#[must_use]
pub fn symmetric_eigen4(a: [[f64; 4]; 4]) -> ([f64; 4], [DVec4; 4]) {
    let mut m = a;
    for r in 0..4 {
        for c in 0..r {
            m[r][c] = m[c][r];
        }
    }
    let mut v = [[0.0f64; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let total: f64 = m.iter().flatten().map(|x| x * x).sum();
    for _ in 0..64 {
        let off: f64 = (0..4)
            .flat_map(|r| (0..4).filter(move |&c| c != r).map(move |c| (r, c)))
            .map(|(r, c)| m[r][c] * m[r][c])
            .sum();
        if off.is_nan() || off <= 1e-30 * total {
            break;
        }
        for p in 0..3 {
            for q in p + 1..4 {
                let apq = m[p][q];
                if apq == 0.0 {
                    continue;
                }
                // The rotation angle that zeroes m[p][q] (Golub & Van Loan, the stable form).
                let theta = (m[q][q] - m[p][p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..4 {
                    let (mkp, mkq) = (m[k][p], m[k][q]);
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for k in 0..4 {
                    let (mpk, mqk) = (m[p][k], m[q][k]);
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    let mut idx = [0usize, 1, 2, 3];
    super::sort_few_descending(&mut idx, |i| m[i][i]);
    let vals = idx.map(|i| m[i][i]);
    let vecs = idx.map(|i| DVec4::new(v[0][i], v[1][i], v[2][i], v[3][i]).normalize_or_zero());
    (vals, vecs)
}

/// Why a fit has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum FitError {
    /// No rotations or vector pairs were given.
    Empty,
    /// The weights do not match the inputs one to one.
    WeightCount {
        /// Number of weights.
        weights: usize,
        /// Number of inputs.
        inputs: usize,
    },
    /// A weight is negative or not finite (index from 0).
    BadWeight(usize),
    /// Every weight is zero (or every pair has a zero vector or weight): nothing to fit.
    NothingToFit,
    /// The two vector lists differ in length.
    LengthMismatch {
        /// Length of A.
        a: usize,
        /// Length of B.
        b: usize,
    },
    /// A vector has a non-finite component (list `A` or `B`, index from 0).
    NonFinite(char, usize),
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::Empty => write!(f, "nothing to fit: no inputs"),
            FitError::WeightCount { weights, inputs } => {
                write!(f, "{weights} weights for {inputs} inputs (need one weight per input)")
            }
            FitError::BadWeight(i) => write!(f, "weight {} is negative or not finite", i + 1),
            FitError::NothingToFit => {
                write!(f, "every input has zero weight or a zero vector: the rotation is undetermined")
            }
            FitError::LengthMismatch { a, b } => write!(f, "A has {a} vectors but B has {b} (they pair up one to one)"),
            FitError::NonFinite(l, i) => write!(f, "vector {} of {l} is not finite", i + 1),
        }
    }
}

impl std::error::Error for FitError {}

fn check_weights(weights: Option<&[f64]>, n: usize) -> Result<Vec<f64>, FitError> {
    if n == 0 {
        return Err(FitError::Empty);
    }
    let w = match weights {
        None => vec![1.0; n],
        Some(w) if w.len() != n => return Err(FitError::WeightCount { weights: w.len(), inputs: n }),
        Some(w) => w.to_vec(),
    };
    if let Some(i) = w.iter().position(|x| !x.is_finite() || *x < 0.0) {
        return Err(FitError::BadWeight(i));
    }
    if w.iter().all(|x| *x == 0.0) {
        return Err(FitError::NothingToFit);
    }
    Ok(w)
}

/// The weighted mean of unit quaternions `qs` (weights `≥ 0`, default all 1): the rotation
/// minimising `Σ wᵢ ‖R − Rᵢ‖²_F` (chordal L2 mean), i.e. the top eigenvector of
/// `Σ wᵢ qᵢ qᵢᵀ` (Markley et al. 2007; scipy's `Rotation.mean`). Independent of each `qᵢ`'s
/// sign. Canonical sign. A non-unit input is normalized first.
#[must_use = "the mean is returned, not stored"]
pub fn quat_mean(qs: &[DQuat], weights: Option<&[f64]>) -> Result<DQuat, FitError> {
    let w = check_weights(weights, qs.len())?;
    let mut k = [[0.0f64; 4]; 4];
    for (q, wi) in qs.iter().zip(&w) {
        let q = quat_normalize(*q).unwrap_or(DQuat::IDENTITY);
        let v = [q.w, q.x, q.y, q.z];
        for r in 0..4 {
            for c in 0..4 {
                k[r][c] += wi * v[r] * v[c];
            }
        }
    }
    let (_, vecs) = symmetric_eigen4(k);
    let e = vecs[0];
    Ok(to_canonical(quat_normalize(DQuat::from_xyzw(e.y, e.z, e.w, e.x)).unwrap_or(DQuat::IDENTITY)))
}

/// The best rotation aligning vector set `b` onto `a`, with its residual and notes.
#[derive(Clone, Debug, PartialEq)]
pub struct Alignment {
    /// The rotation `R` minimising `Σ wᵢ ‖aᵢ − R bᵢ‖²` (canonical sign).
    pub quat: DQuat,
    /// Root of the weighted sum of squared distances `sqrt(Σ wᵢ ‖aᵢ − R bᵢ‖²)` (scipy's `rssd`;
    /// the vectors as given, not normalized).
    pub rssd: f64,
    /// What makes the answer less than unique (parallel vectors, zero vectors, …).
    pub warnings: Vec<String>,
}

/// Solves Wahba's problem as scipy's `align_vectors(a, b, weights)` does: the rotation `R`
/// with `aᵢ ≈ R bᵢ` minimising `Σ wᵢ ‖aᵢ − R bᵢ‖²` (vectors as given; weights `≥ 0`, default
/// 1). With a single pair it returns the minimal rotation turning `b₀`'s direction onto `a₀`'s
/// (as scipy does); with more it is the Kabsch solution, always a proper rotation. Parallel or
/// zero vectors that leave the rotation undetermined about an axis give a warning saying so;
/// when nothing at all constrains it, an error.
pub fn align_vectors(a: &[DVec3], b: &[DVec3], weights: Option<&[f64]>) -> Result<Alignment, FitError> {
    if a.len() != b.len() {
        return Err(FitError::LengthMismatch { a: a.len(), b: b.len() });
    }
    let w = check_weights(weights, a.len())?;
    for (l, set) in [('A', a), ('B', b)] {
        if let Some(i) = set.iter().position(|v| !v.is_finite()) {
            return Err(FitError::NonFinite(l, i));
        }
    }
    let mut warnings = Vec::new();
    let zero = |v: &DVec3| v.length() < 1e-300 || !v.length().is_finite();
    let used: Vec<usize> = (0..a.len()).filter(|&i| w[i] > 0.0 && !zero(&a[i]) && !zero(&b[i])).collect();
    for i in 0..a.len() {
        if zero(&a[i]) || zero(&b[i]) {
            warnings.push(format!("pair {}: a zero vector constrains nothing", i + 1));
        }
    }
    if used.is_empty() {
        return Err(FitError::NothingToFit);
    }
    let ssd_of = |q: DQuat| -> f64 { (0..a.len()).map(|i| w[i] * (a[i] - q * b[i]).length_squared()).sum::<f64>() };
    if a.len() == 1 {
        let (ua, ub) = (a[0].normalize(), b[0].normalize());
        let q = minimal_rotation(ub, ua, &mut warnings);
        let q = to_canonical(q);
        return Ok(Alignment { quat: q, rssd: ssd_of(q).max(0.0).sqrt(), warnings });
    }
    // Horn's matrix for b → a: S = Σ wᵢ bᵢ aᵢᵀ.
    let mut s = [[0.0f64; 3]; 3];
    for &i in &used {
        let (bi, ai) = (b[i].to_array(), a[i].to_array());
        for r in 0..3 {
            for c in 0..3 {
                s[r][c] += w[i] * bi[r] * ai[c];
            }
        }
    }
    let [[sxx, sxy, sxz], [syx, syy, syz], [szx, szy, szz]] = s;
    let n = [
        [sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
        [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
        [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
        [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz],
    ];
    let (vals, vecs) = symmetric_eigen4(n);
    let e = vecs[0];
    let q: DQuat = to_canonical(quat_normalize(DQuat::from_xyzw(e.y, e.z, e.w, e.x)).unwrap_or(DQuat::IDENTITY));
    // The top two eigenvalues meet when a one-parameter family of rotations fits equally well
    // (all pairs parallel to one line, or antiparallel sets).
    let scale = vals.iter().map(|x| x.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    if (vals[0] - vals[1]) <= 1e-10 * scale {
        warnings.push(
            "all vector pairs lie along one line: the rotation about that line is not determined (one of many answers shown)"
                .to_owned(),
        );
    }
    // The residual summed directly, not as scipy's Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2 λ_max: that
    // difference cancels to rounding noise (~1e-7 after the square root) for a good fit.
    Ok(Alignment { quat: q, rssd: ssd_of(q).sqrt(), warnings })
}

/// The smallest rotation taking unit `from` to unit `to` (about `from × to`). Antiparallel
/// vectors have no unique one: a 180° turn about an axis perpendicular to `from` is chosen and
/// a warning is pushed.
fn minimal_rotation(from: DVec3, to: DVec3, warnings: &mut Vec<String>) -> DQuat {
    let d = from.dot(to);
    if d < -1.0 + 1e-15 {
        warnings.push(
            "the two vectors are antiparallel: any 180° turn about a perpendicular axis aligns them (one shown)"
                .to_owned(),
        );
        let axis = from.any_orthonormal_vector();
        return DQuat::from_axis_angle(axis, std::f64::consts::PI);
    }
    // Half-way quaternion: q = (1 + from·to, from × to) normalized (exact at small angles).
    let c = from.cross(to);
    quat_normalize(DQuat::from_xyzw(c.x, c.y, c.z, 1.0 + d)).unwrap_or(DQuat::IDENTITY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{quat_angle_between, quat_from_axis_angle, slerp};

    #[test]
    fn eigen_of_diagonal_and_rotated() {
        let (vals, vecs) =
            symmetric_eigen4([[1.0, 0.0, 0.0, 0.0], [0.0, 5.0, 0.0, 0.0], [0.0, 0.0, -2.0, 0.0], [0.0, 0.0, 0.0, 3.0]]);
        assert_eq!(vals, [5.0, 3.0, 1.0, -2.0]);
        assert!((vecs[0].y.abs() - 1.0).abs() < 1e-15);
        // A dense symmetric matrix: A v = λ v for every pair.
        let a = [[4.0, 1.0, -2.0, 0.5], [1.0, 3.0, 0.25, 1.5], [-2.0, 0.25, -1.0, 2.0], [0.5, 1.5, 2.0, 0.0]];
        let (vals, vecs) = symmetric_eigen4(a);
        for (l, v) in vals.iter().zip(vecs) {
            let av = DVec4::new(
                a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z + a[0][3] * v.w,
                a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z + a[1][3] * v.w,
                a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z + a[2][3] * v.w,
                a[3][0] * v.x + a[3][1] * v.y + a[3][2] * v.z + a[3][3] * v.w,
            );
            assert!((av - v * *l).length() < 1e-13, "{l} {v:?}");
        }
        assert!((vals.iter().sum::<f64>() - 6.0).abs() < 1e-13, "trace");
    }

    #[test]
    fn mean_of_two_is_the_slerp_midpoint() {
        let a = quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.4).unwrap();
        let b = quat_from_axis_angle(DVec3::new(-1.0, 0.5, 0.0), 2.1).unwrap();
        let m = quat_mean(&[a, -b], None).unwrap();
        let mid = slerp(a, b, 0.5);
        assert!(quat_angle_between(m, mid) < 1e-12, "{m:?} vs {mid:?}");
        // Weights pull towards the heavier one, and order does not matter.
        let m3 = quat_mean(&[b, a], Some(&[3.0, 1.0])).unwrap();
        assert!(quat_angle_between(m3, b) < quat_angle_between(m3, a));
        assert!(quat_angle_between(quat_mean(&[a], None).unwrap(), a) < 1e-15);
    }

    #[test]
    fn mean_rejects_bad_weights() {
        let q = DQuat::IDENTITY;
        assert_eq!(quat_mean(&[], None), Err(FitError::Empty));
        assert_eq!(quat_mean(&[q, q], Some(&[1.0])), Err(FitError::WeightCount { weights: 1, inputs: 2 }));
        assert_eq!(quat_mean(&[q, q], Some(&[1.0, -1.0])), Err(FitError::BadWeight(1)));
        assert_eq!(quat_mean(&[q, q], Some(&[0.0, 0.0])), Err(FitError::NothingToFit));
        assert_eq!(quat_mean(&[q], Some(&[f64::NAN])), Err(FitError::BadWeight(0)));
    }

    #[test]
    fn align_recovers_a_known_rotation_exactly() {
        let r = quat_from_axis_angle(DVec3::new(0.3, -1.0, 0.7), 2.5).unwrap();
        let b = [DVec3::X, DVec3::new(0.0, 2.0, 1.0), DVec3::new(-1.0, 0.5, 3.0)];
        let a: Vec<DVec3> = b.iter().map(|v| r * *v).collect();
        let al = align_vectors(&a, &b, None).unwrap();
        assert!(quat_angle_between(al.quat, r) < 1e-13);
        assert!(al.rssd < 1e-14, "{}", al.rssd); // summed directly: no cancellation
        assert!(al.warnings.is_empty());
        // A reflection-like input still yields a proper rotation (Kabsch's det correction).
        let am: Vec<DVec3> = a.iter().map(|v| DVec3::new(-v.x, v.y, v.z)).collect();
        let al = align_vectors(&am, &b, None).unwrap();
        assert!(al.quat.is_finite() && (al.quat.length() - 1.0).abs() < 1e-15);
        assert!(al.rssd > 0.1);
    }

    #[test]
    fn align_one_pair_is_the_minimal_rotation() {
        let al = align_vectors(&[DVec3::Y * 2.0], &[DVec3::X], None).unwrap();
        let want = quat_from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
        assert!(quat_angle_between(al.quat, want) < 1e-15);
        assert!((al.rssd - 1.0).abs() < 1e-15); // |2y − y| = 1: lengths are not normalized
        let anti = align_vectors(&[-DVec3::X], &[DVec3::X], None).unwrap();
        assert_eq!(anti.warnings.len(), 1);
        assert!(((anti.quat * DVec3::X) + DVec3::X).length() < 1e-15);
    }

    #[test]
    fn align_degenerate_inputs_say_why() {
        let par = align_vectors(&[DVec3::X, DVec3::X * 2.0], &[DVec3::Y, DVec3::Y * 3.0], None).unwrap();
        assert!(par.warnings.iter().any(|w| w.contains("one line")), "{:?}", par.warnings);
        assert!(((par.quat * DVec3::Y) - DVec3::X).length() < 1e-12);
        let z = align_vectors(&[DVec3::ZERO, DVec3::X], &[DVec3::Y, DVec3::ZERO], None);
        assert_eq!(z, Err(FitError::NothingToFit));
        assert_eq!(align_vectors(&[DVec3::X], &[], None), Err(FitError::LengthMismatch { a: 1, b: 0 }));
        assert_eq!(align_vectors(&[DVec3::NAN], &[DVec3::X], None), Err(FitError::NonFinite('A', 0)));
    }
}
