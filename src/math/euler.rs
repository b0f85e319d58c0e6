//! Euler angles in all 24 conventions (scipy's strings), both directions (`f64`, radians).
//!
//! **Lowercase = extrinsic** (fixed axes), **UPPERCASE = intrinsic** (moving axes).
//! Extrinsic `xyz` with angles `(a, b, c)`: `R = Rz(c) Ry(b) Rx(a)` (the lecture's
//! `(θx, θy, θz) = Rz Ry Rx`); intrinsic `XYZ`: `R = Rx(a) Ry(b) Rz(c)`. Active rotations,
//! column vectors.
//!
//! Extraction follows scipy (Bernardes & Viollet 2022, quaternion based): first and third angles
//! in `(−π, π]`, the middle in `[−π/2, π/2]` (Tait–Bryan) or `[0, π]` (proper Euler). At gimbal
//! lock the third angle is 0, the first carries the remaining rotation, and `gimbal_lock` is set.
//! Unlike scipy (which locks within 1e-7 rad and then reproduces the rotation only to ~1e-8),
//! "at lock" here means that f64 cannot separate the first and third angles: the middle angle is
//! within [`GIMBAL_LOCK_TOL`] (a few ulps) of its singular value. Anywhere else all three angles
//! are returned and reproduce the rotation to ~1e-15, however close to lock.

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;

use glam::DQuat;

use super::matrix::quat_from_matrix;
use super::quat::{is_same_rotation, quat_from_elementary, quat_normalize, to_canonical};

/// Gimbal-lock tolerance in radians on the middle angle's distance from its singular value:
/// `4 ε ≈ 8.9e-16` rad. Below it the half-angle difference (or sum) of the first and third
/// angles is a ratio of two numbers at rounding level, so f64 cannot tell them apart; the third
/// angle is then set to 0. (scipy uses 1e-7 rad.) No hysteresis band.
pub const GIMBAL_LOCK_TOL: f64 = 4.0 * f64::EPSILON;

/// Distance (radians) from gimbal lock below which the scenes say "gimbal lock": the readouts
/// print angles to a few decimals, so closer than this the student cannot see a difference.
pub const DISPLAY_LOCK_TOL: f64 = 1e-7;

/// One of the 24 Euler conventions: three axes (0 = x, 1 = y, 2 = z, neighbours distinct) and
/// intrinsic (UPPERCASE) or extrinsic (lowercase).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSeq {
    axes: [u8; 3],
    intrinsic: bool,
}

/// Why a sequence string is not one of the 24.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EulerSeqError {
    /// Not exactly three characters.
    Length(usize),
    /// A letter other than x, y, z (either case).
    BadLetter(char),
    /// Mixed upper and lower case.
    MixedCase,
    /// Two equal neighbouring axes (e.g. `xxy`).
    RepeatedAxis,
}

impl fmt::Display for EulerSeqError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EulerSeqError::Length(n) => write!(f, "expected 3 axis letters, got {n}"),
            EulerSeqError::BadLetter(c) => {
                write!(f, "axis letter {c:?} is not one of x, y, z (or X, Y, Z)")
            }
            EulerSeqError::MixedCase => {
                write!(f, "mixed case: use all lowercase (extrinsic) or all UPPERCASE (intrinsic)")
            }
            EulerSeqError::RepeatedAxis => write!(f, "two equal neighbouring axes"),
        }
    }
}

impl std::error::Error for EulerSeqError {}

const ORDER: [[u8; 3]; 12] = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
    [0, 1, 0],
    [0, 2, 0],
    [1, 0, 1],
    [1, 2, 1],
    [2, 0, 2],
    [2, 1, 2],
];

const NAMES: [&str; 24] = [
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",
    "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
];

impl EulerSeq {
    /// All 24 in output order: lowercase (extrinsic) then UPPERCASE (intrinsic), each as
    /// `xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz`.
    pub const ALL: [EulerSeq; 24] = {
        let mut out = [EulerSeq { axes: [0, 1, 2], intrinsic: false }; 24];
        let mut i = 0;
        while i < 24 {
            out[i] = EulerSeq { axes: ORDER[i % 12], intrinsic: i >= 12 };
            i += 1;
        }
        out
    };

    /// Parses scipy's string (`"xyz"`, `"ZXZ"`, …). Mixed case, `xxy`, other letters → error.
    pub fn from_name(s: &str) -> Result<EulerSeq, EulerSeqError> {
        let chars: Vec<char> = s.chars().collect();
        if chars.len() != 3 {
            return Err(EulerSeqError::Length(chars.len()));
        }
        let mut axes = [0u8; 3];
        let mut upper = [false; 3];
        for (k, c) in chars.iter().enumerate() {
            let (a, u) = match c {
                'x' => (0, false),
                'y' => (1, false),
                'z' => (2, false),
                'X' => (0, true),
                'Y' => (1, true),
                'Z' => (2, true),
                _ => return Err(EulerSeqError::BadLetter(*c)),
            };
            axes[k] = a;
            upper[k] = u;
        }
        if upper[0] != upper[1] || upper[1] != upper[2] {
            return Err(EulerSeqError::MixedCase);
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(EulerSeqError::RepeatedAxis);
        }
        Ok(EulerSeq { axes, intrinsic: upper[0] })
    }

    /// scipy's string, e.g. `"zxy"` or `"ZXY"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        let i = ORDER.iter().position(|o| *o == self.axes).unwrap_or(0);
        NAMES[i + if self.intrinsic { 12 } else { 0 }]
    }

    /// Axis indices in the order they are written (0 = x, 1 = y, 2 = z).
    #[must_use]
    pub fn axes(self) -> [usize; 3] {
        [self.axes[0] as usize, self.axes[1] as usize, self.axes[2] as usize]
    }

    /// UPPERCASE: rotations about the moving (body) axes.
    #[must_use]
    pub fn is_intrinsic(self) -> bool {
        self.intrinsic
    }

    /// lowercase: rotations about the fixed (world) axes.
    #[must_use]
    pub fn is_extrinsic(self) -> bool {
        !self.intrinsic
    }

    /// Proper Euler (first axis == third, e.g. `zxz`); middle angle in `[0, π]`.
    #[must_use]
    pub fn is_proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// Tait–Bryan (three distinct axes, e.g. `xyz`); middle angle in `[−π/2, π/2]`.
    #[must_use]
    pub fn is_tait_bryan(self) -> bool {
        !self.is_proper()
    }

    /// Reversed axis order with the other case: extrinsic `xyz (a,b,c)` equals intrinsic
    /// `ZYX (c,b,a)`.
    #[must_use]
    pub fn to_dual(self) -> EulerSeq {
        EulerSeq { axes: [self.axes[2], self.axes[1], self.axes[0]], intrinsic: !self.intrinsic }
    }

    /// Singular values of the middle angle in radians: `±π/2` (Tait–Bryan) or `0, π` (proper).
    #[must_use]
    pub fn singular_middle_angles(self) -> [f64; 2] {
        if self.is_proper() { [0.0, PI] } else { [-FRAC_PI_2, FRAC_PI_2] }
    }
}

impl fmt::Display for EulerSeq {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for EulerSeq {
    type Err = EulerSeqError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        EulerSeq::from_name(s)
    }
}

/// Extracted Euler angles (radians) and whether gimbal lock was detected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// `[first, middle, third]` in radians, in the order the sequence is written.
    pub angles: [f64; 3],
    /// True when the middle angle is at its singular value (then `angles[2] == 0`).
    pub gimbal_lock: bool,
    /// Distance in radians of the middle angle from its nearest singular value (`±π/2` for
    /// Tait–Bryan, `0` or `π` for proper Euler), computed to full relative precision.
    pub lock_distance: f64,
}

/// Wraps an angle in radians into `(−π, π]`.
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    let mut y = a % TAU;
    if y <= -PI {
        y += TAU;
    } else if y > PI {
        y -= TAU;
    }
    y
}

/// Unit quaternion of Euler angles `angles` (radians) in `seq`:
/// extrinsic `abc`: `q = q_c(θ3) q_b(θ2) q_a(θ1)`; intrinsic `ABC`: `q = q_a(θ1) q_b(θ2) q_c(θ3)`.
/// Not canonicalized (continuous in the angles).
#[must_use]
pub fn quat_from_euler(seq: EulerSeq, angles: [f64; 3]) -> DQuat {
    let ax = seq.axes();
    let q1 = quat_from_elementary(ax[0], angles[0]);
    let q2 = quat_from_elementary(ax[1], angles[1]);
    let q3 = quat_from_elementary(ax[2], angles[2]);
    if seq.is_intrinsic() { (q1 * q2) * q3 } else { (q3 * q2) * q1 }
}

/// [`quat_from_euler`] with angles in degrees.
pub fn quat_from_euler_deg(seq: EulerSeq, angles_deg: [f64; 3]) -> DQuat {
    quat_from_euler(seq, angles_deg.map(f64::to_radians))
}

/// Euler angles of `q` in `seq` with scipy's ranges and lock rule (tolerance
/// [`GIMBAL_LOCK_TOL`]). See the module docs. Radians.
#[must_use]
pub fn euler_from_quat(seq: EulerSeq, q: DQuat) -> EulerAngles {
    euler_from_quat_with_tol(seq, q, GIMBAL_LOCK_TOL)
}

/// Euler angles of a rotation matrix (column-vector form) via [`quat_from_matrix`]. Radians.
#[must_use]
pub fn euler_from_matrix(seq: EulerSeq, m: glam::DMat3) -> EulerAngles {
    euler_from_quat(seq, quat_from_matrix(m))
}

/// [`euler_from_quat`] with an explicit lock tolerance `tol` (radians; `0` = lock only when
/// exactly singular, which round-trips to ~1e-15 everywhere). A zero/non-finite `q` is treated as
/// the identity.
#[must_use]
pub fn euler_from_quat_with_tol(seq: EulerSeq, q: DQuat, tol: f64) -> EulerAngles {
    let q = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    let extrinsic = seq.is_extrinsic();
    let mut ax = seq.axes();
    if !extrinsic {
        ax.reverse();
    }
    let (i, j) = (ax[0], ax[1]);
    let proper = i == ax[2];
    let k = if proper { 3 - i - j } else { ax[2] };
    // Parity of the permutation (i, j, k): +1 even, −1 odd.
    let sign = {
        let (i, j, k) = (i as i32, j as i32, k as i32);
        ((i - j) * (j - k) * (k - i) / 2) as f64
    };
    let v = [q.x, q.y, q.z];
    let w = q.w;
    let (a, b, c, d) = if proper {
        (w, v[i], v[j], v[k] * sign)
    } else {
        (w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i])
    };
    let (hab, hcd) = (a.hypot(b), c.hypot(d));
    let mut mid = 2.0 * hcd.atan2(hab);
    // Both distances straight from the half-angle terms: `mid` and `π − mid` would lose the
    // relative precision that a lock test at ulp level needs.
    let dist0 = mid;
    let dist_pi = 2.0 * hab.atan2(hcd);
    let lock_distance = dist0.min(dist_pi);
    let case1 = dist0 <= tol;
    let case2 = !case1 && dist_pi <= tol;
    let locked = case1 || case2;
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    // In the (possibly reversed) extrinsic formulation, "first" is the angle applied first.
    let (mut first, mut third) = if !locked {
        (half_sum - half_diff, half_sum + half_diff)
    } else {
        let a0 = if case1 { 2.0 * half_sum } else { 2.0 * half_diff * if extrinsic { -1.0 } else { 1.0 } };
        // Output angle 0 carries a0, output angle 2 is zero (scipy's layout).
        if extrinsic { (a0, 0.0) } else { (0.0, a0) }
    };
    if !proper {
        third *= sign;
        mid -= FRAC_PI_2;
    }
    if !extrinsic {
        std::mem::swap(&mut first, &mut third);
    }
    EulerAngles { angles: [wrap_angle(first), wrap_angle(mid), wrap_angle(third)], gimbal_lock: locked, lock_distance }
}

/// The other Euler solution away from gimbal lock (radians): `(θ1 + π, π − θ2, θ3 + π)` for
/// Tait–Bryan, `(θ1 + π, −θ2, θ3 + π)` for proper Euler, first/middle/third wrapped into
/// `(−π, π]` (so its middle is outside the principal range). `None` at gimbal lock (there the
/// solutions form a one-parameter family: [`euler_lock_family`]).
#[must_use]
pub fn euler_second_solution(seq: EulerSeq, q: DQuat) -> Option<[f64; 3]> {
    let e = euler_from_quat(seq, q);
    if e.gimbal_lock {
        return None;
    }
    let [a, b, c] = e.angles;
    let mid = if seq.is_proper() { -b } else { PI - b };
    Some([wrap_angle(a + PI), wrap_angle(mid), wrap_angle(c + PI)])
}

/// At gimbal lock, the member of the one-parameter family of solutions whose first angle is
/// `first` (radians): returns `[first, middle, third]` with the third chosen so the rotation is
/// still `q` (the first and third axes coincide there, so only their sum or difference
/// matters). `None` when `q` is not at lock in `seq`.
#[must_use]
pub fn euler_lock_family(seq: EulerSeq, q: DQuat, first: f64) -> Option<[f64; 3]> {
    let e = euler_from_quat(seq, q);
    if !e.gimbal_lock {
        return None;
    }
    let [a0, mid, _] = e.angles;
    let qn = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    // Either third = a0 − first (sum conserved) or third = first − a0 (difference conserved).
    let c1 = [first, mid, wrap_angle(a0 - first)];
    let c2 = [first, mid, wrap_angle(first - a0)];
    let d1 = quat_from_euler(seq, c1).dot(qn).abs();
    let d2 = quat_from_euler(seq, c2).dot(qn).abs();
    Some(if d1 >= d2 { c1 } else { c2 })
}

/// Euler angles in degrees (see [`euler_from_quat`]); `lock_distance` stays in radians.
pub fn euler_from_quat_deg(seq: EulerSeq, q: DQuat) -> EulerAngles {
    let e = euler_from_quat(seq, q);
    EulerAngles { angles: e.angles.map(f64::to_degrees), ..e }
}

/// True when Euler angles (radians) in `seq` reproduce `q` within `tol` (up to sign).
#[must_use]
pub fn is_euler_of(seq: EulerSeq, angles: [f64; 3], q: DQuat, tol: f64) -> bool {
    is_same_rotation(
        to_canonical(quat_from_euler(seq, angles)),
        to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY)),
        tol,
    )
}
