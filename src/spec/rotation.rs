//! The rotation spec: one rotation as text (parser and printers).
//!
//! ```text
//! wxyz:W,X,Y,Z            quaternion, scalar first
//! xyzw:X,Y,Z,W            quaternion, scalar last (scipy, glam, three.js order)
//! euler:SEQ:A,B,C         Euler angles in degrees (SEQ: scipy string, e.g. zxy or ZXY)
//! euler-rad:SEQ:A,B,C     Euler angles in radians
//! axis-angle:X,Y,Z,DEG    any non-zero axis, angle in degrees
//! rotvec:X,Y,Z            rotation vector (unit axis × angle), radians
//! matrix:M00,M01,…,M22    9 numbers, row-major, column-vector convention
//! ```
//! Numbers are finite decimals; whitespace around fields is allowed. Every error names the
//! offending part. The parser never panics (fuzzed). Conventions: active rotations, column
//! vectors, Hamilton quaternions; the parsed quaternion is unit with canonical sign.

use std::fmt;

use glam::{DMat3, DQuat, DVec3};

use crate::math::{
    EulerSeq, OrthoMethod, ZERO_NORM_TOL, determinant, is_rotation_matrix, matrix_from_row_major, orthonormality_error,
    orthonormalize, quat_from_axis_angle, quat_from_euler, quat_from_matrix, quat_from_rotvec, quat_norm,
    quat_normalize, to_canonical, to_row_major,
};

/// Longest accepted spec, in bytes (longer input is an error, not a slow parse).
pub const MAX_SPEC_LEN: usize = 4096;

/// Tolerance on `| |q| − 1 |` below which a quaternion is normalized silently.
pub const QUAT_NORM_WARN_TOL: f64 = 1e-6;

/// Orthonormality tolerance of a `matrix:` spec (`‖MᵀM − I‖_F` and `|det − 1|`).
pub const MATRIX_TOL: f64 = 1e-6;

/// Which quaternion order the text used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuatOrder {
    /// `wxyz:` scalar first.
    Wxyz,
    /// `xyzw:` scalar last.
    Xyzw,
}

/// How the rotation was written (kept so it can be shown and re-printed as given).
#[derive(Clone, Debug, PartialEq)]
pub enum SpecForm {
    /// A quaternion as written.
    Quat {
        /// `wxyz:` or `xyzw:`.
        order: QuatOrder,
        /// `[w, x, y, z]` exactly as written (not normalized).
        raw: [f64; 4],
    },
    /// Euler angles.
    Euler {
        /// The convention (scipy string).
        seq: EulerSeq,
        /// Angles in radians, in the order written.
        angles: [f64; 3],
        /// True for `euler:` (degrees in the text), false for `euler-rad:`.
        degrees: bool,
    },
    /// Axis-angle as written.
    AxisAngle {
        /// The axis as written (non-zero, not normalized).
        axis: DVec3,
        /// Angle in degrees.
        angle_deg: f64,
    },
    /// Rotation vector.
    RotVec {
        /// Unit axis × angle, radians.
        rotvec: DVec3,
    },
    /// A matrix (row-major, column-vector convention).
    Matrix {
        /// Rows as written.
        rows: [[f64; 3]; 3],
        /// Whether (and how) it was repaired by `--orthonormalize`.
        orthonormalized: Option<OrthoMethod>,
    },
}

/// A parsed rotation: the canonical unit quaternion, the original form and any warnings.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedRotation {
    /// Unit quaternion, canonical sign (`w > 0`, …).
    pub quat: DQuat,
    /// The form the text used.
    pub form: SpecForm,
    /// Non-fatal notes (e.g. "quaternion normalized").
    pub warnings: Vec<String>,
}

impl ParsedRotation {
    /// The rotation as a spec string in its original form (numbers re-printed with
    /// [`format_number`]); a repaired matrix prints as the repaired matrix.
    pub fn to_spec_string(&self) -> String {
        match &self.form {
            SpecForm::Quat { order: QuatOrder::Wxyz, raw } => format!("wxyz:{}", join(raw)),
            SpecForm::Quat { order: QuatOrder::Xyzw, raw } => {
                format!("xyzw:{}", join(&[raw[1], raw[2], raw[3], raw[0]]))
            }
            SpecForm::Euler { seq, angles, degrees: true } => format_euler_spec(*seq, angles.map(f64::to_degrees)),
            SpecForm::Euler { seq, angles, degrees: false } => format!("euler-rad:{}:{}", seq.name(), join(angles)),
            SpecForm::AxisAngle { axis, angle_deg } => {
                format!("axis-angle:{},{}", join(&axis.to_array()), format_number(*angle_deg))
            }
            SpecForm::RotVec { rotvec } => format!("rotvec:{}", join(&rotvec.to_array())),
            SpecForm::Matrix { rows, orthonormalized: None } => {
                format!("matrix:{}", join(&to_row_major(crate::math::matrix_from_rows(*rows))))
            }
            SpecForm::Matrix { .. } => {
                format!("matrix:{}", join(&to_row_major(crate::math::matrix_from_quat(self.quat))))
            }
        }
    }

    /// Euler keys (radians) when the text was `euler:`/`euler-rad:`.
    pub fn euler(&self) -> Option<(EulerSeq, [f64; 3])> {
        match &self.form {
            SpecForm::Euler { seq, angles, .. } => Some((*seq, *angles)),
            _ => None,
        }
    }
}

/// A spec that could not be parsed: `part` names the offending piece, `message` says why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpecError {
    /// The offending part, e.g. `euler angle 2 ("abc")` or `form "foo"`.
    pub part: String,
    /// What is wrong with it.
    pub message: String,
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.part, self.message)
    }
}

impl std::error::Error for SpecError {}

fn err(part: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError { part: part.into(), message: message.into() }
}

/// Parser options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ParseOptions {
    /// Accept a non-orthonormal `matrix:` by repairing it with this method (a reflection or a
    /// singular matrix is still an error).
    pub orthonormalize: Option<OrthoMethod>,
}

/// A short, printable excerpt of user text for messages (at most 40 chars, escaped).
pub fn excerpt(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().count() > 40 {
        out.push('…');
    }
    format!("{out:?}")
}

/// The form names, as written before the first `:`.
pub const FORMS: [&str; 7] = ["wxyz", "xyzw", "euler", "euler-rad", "axis-angle", "rotvec", "matrix"];

/// Parses one spec with default options (see the module docs).
pub fn parse_rotation(s: &str) -> Result<ParsedRotation, SpecError> {
    parse_rotation_with(s, &ParseOptions::default())
}

/// Parses one finite decimal number; `what` names it in errors.
pub fn parse_number(field: &str, what: &str) -> Result<f64, SpecError> {
    let f = field.trim();
    if f.is_empty() {
        return Err(err(what.to_owned(), "empty field"));
    }
    let lower = f.to_ascii_lowercase();
    let stripped = lower.trim_start_matches(['+', '-']);
    if stripped.starts_with("nan") {
        return Err(err(format!("{what} ({})", excerpt(f)), "NaN is not allowed"));
    }
    if stripped.starts_with("inf") {
        return Err(err(format!("{what} ({})", excerpt(f)), "infinity is not allowed"));
    }
    if !f.chars().all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E')) {
        return Err(err(format!("{what} ({})", excerpt(f)), "not a decimal number"));
    }
    match f.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(err(format!("{what} ({})", excerpt(f)), "out of range (not finite)")),
        Err(_) => Err(err(format!("{what} ({})", excerpt(f)), "not a decimal number")),
    }
}

fn parse_numbers<const N: usize>(body: &str, form: &str, names: &str) -> Result<[f64; N], SpecError> {
    let fields: Vec<&str> = body.split(',').collect();
    if fields.len() != N {
        return Err(err(
            form.to_owned(),
            format!(
                "expected {N} comma-separated numbers ({names}), got {}",
                if body.trim().is_empty() { 0 } else { fields.len() }
            ),
        ));
    }
    let mut out = [0.0; N];
    for (i, f) in fields.iter().enumerate() {
        out[i] = parse_number(f, &format!("{form} field {} of {N}", i + 1))?;
    }
    Ok(out)
}

/// Parses one spec with `opts`. Never panics; every error names the offending part.
pub fn parse_rotation_with(s: &str, opts: &ParseOptions) -> Result<ParsedRotation, SpecError> {
    if s.len() > MAX_SPEC_LEN {
        return Err(err("spec", format!("too long ({} bytes; at most {MAX_SPEC_LEN})", s.len())));
    }
    let s = s.trim();
    if s.is_empty() {
        return Err(err("spec", "empty (expected e.g. euler:xyz:10,20,30)"));
    }
    let Some((prefix, body)) = s.split_once(':') else {
        return Err(err(
            format!("spec {}", excerpt(s)),
            "missing ':' after the form name (wxyz, xyzw, euler, euler-rad, axis-angle, rotvec, matrix)",
        ));
    };
    let prefix = prefix.trim();
    let mut warnings = Vec::new();
    match prefix {
        "wxyz" | "xyzw" => {
            let n: [f64; 4] = parse_numbers(body, prefix, if prefix == "wxyz" { "W,X,Y,Z" } else { "X,Y,Z,W" })?;
            let (order, raw) =
                if prefix == "wxyz" { (QuatOrder::Wxyz, n) } else { (QuatOrder::Xyzw, [n[3], n[0], n[1], n[2]]) };
            let q = DQuat::from_xyzw(raw[1], raw[2], raw[3], raw[0]);
            let norm = quat_norm(q);
            let Some(u) = quat_normalize(q).filter(|_| norm >= ZERO_NORM_TOL) else {
                return Err(err(
                    format!("{prefix} quaternion"),
                    format!("zero quaternion (norm {} < 1e-12) is not a rotation", format_number_sci(norm)),
                ));
            };
            if (norm - 1.0).abs() > QUAT_NORM_WARN_TOL {
                warnings.push(format!("quaternion norm {} is not 1; normalized", format_number(norm)));
            }
            Ok(ParsedRotation { quat: to_canonical(u), form: SpecForm::Quat { order, raw }, warnings })
        }
        "euler" | "euler-rad" => {
            let Some((seq_s, nums)) = body.split_once(':') else {
                return Err(err(
                    format!("{prefix} {}", excerpt(body)),
                    format!("expected {prefix}:SEQ:A,B,C (e.g. {prefix}:zxy:90,45,45)"),
                ));
            };
            let seq_t = seq_s.trim();
            let seq = EulerSeq::from_name(seq_t).map_err(|e| {
                err(
                    format!("euler sequence {}", excerpt(seq_t)),
                    format!(
                        "{e} (valid: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz, lowercase = extrinsic, UPPERCASE = intrinsic)"
                    ),
                )
            })?;
            let degrees = prefix == "euler";
            let a: [f64; 3] = parse_numbers(
                nums,
                if degrees { "euler angles" } else { "euler-rad angles" },
                if degrees { "A,B,C in degrees" } else { "A,B,C in radians" },
            )?;
            let angles = if degrees { a.map(f64::to_radians) } else { a };
            let q = quat_from_euler(seq, angles);
            Ok(ParsedRotation {
                quat: to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY)),
                form: SpecForm::Euler { seq, angles, degrees },
                warnings,
            })
        }
        "axis-angle" => {
            let n: [f64; 4] = parse_numbers(body, "axis-angle", "X,Y,Z,DEG")?;
            let axis = DVec3::new(n[0], n[1], n[2]);
            let l = crate::math::scaled_length(axis);
            if !l.is_finite() || l < ZERO_NORM_TOL {
                return Err(err(
                    "axis-angle axis",
                    format!("zero axis (norm {} < 1e-12) has no direction", format_number_sci(l)),
                ));
            }
            let q = quat_from_axis_angle(axis, n[3].to_radians())
                .ok_or_else(|| err("axis-angle axis", "zero or non-finite axis"))?;
            Ok(ParsedRotation { quat: to_canonical(q), form: SpecForm::AxisAngle { axis, angle_deg: n[3] }, warnings })
        }
        "rotvec" => {
            let n: [f64; 3] = parse_numbers(body, "rotvec", "X,Y,Z in radians")?;
            let v = DVec3::from_array(n);
            let q = quat_from_rotvec(v).ok_or_else(|| err("rotvec", "not finite"))?;
            Ok(ParsedRotation { quat: to_canonical(q), form: SpecForm::RotVec { rotvec: v }, warnings })
        }
        "matrix" => {
            let n: [f64; 9] = parse_numbers(body, "matrix", "M00,M01,M02,M10,M11,M12,M20,M21,M22 row-major")?;
            let m = matrix_from_row_major(&n);
            let rows = [[n[0], n[1], n[2]], [n[3], n[4], n[5]], [n[6], n[7], n[8]]];
            let e = orthonormality_error(m);
            let d = determinant(m);
            if is_rotation_matrix(m, MATRIX_TOL) {
                return Ok(ParsedRotation {
                    quat: quat_from_matrix(m),
                    form: SpecForm::Matrix { rows, orthonormalized: None },
                    warnings,
                });
            }
            let Some(method) = opts.orthonormalize else {
                return Err(err(
                    "matrix",
                    format!(
                        "not a rotation: ‖MᵀM − I‖ = {}, det = {} (must be orthonormal with det +1 within 1e-6; orthonormalize with polar or gram-schmidt to accept it)",
                        format_number(e),
                        format_number(d)
                    ),
                ));
            };
            if d <= 0.0 {
                return Err(err(
                    "matrix",
                    format!(
                        "det = {} ≤ 0 (‖MᵀM − I‖ = {}): a reflection or singular matrix cannot be orthonormalized into a rotation",
                        format_number(d),
                        format_number(e)
                    ),
                ));
            }
            let r: Option<DMat3> = orthonormalize(m, method);
            let Some(r) = r.filter(|r| is_rotation_matrix(*r, 1e-9)) else {
                return Err(err(
                    "matrix",
                    format!(
                        "could not be orthonormalized (‖MᵀM − I‖ = {}, det = {})",
                        format_number(e),
                        format_number(d)
                    ),
                ));
            };
            warnings.push(format!(
                "matrix was not orthonormal (‖MᵀM − I‖ = {}, det = {}); re-orthonormalized by {}",
                format_number(e),
                format_number(d),
                ortho_method_name(method)
            ));
            Ok(ParsedRotation {
                quat: quat_from_matrix(r),
                form: SpecForm::Matrix { rows, orthonormalized: Some(method) },
                warnings,
            })
        }
        other => Err(err(
            format!("form {}", excerpt(other)),
            "unknown (expected wxyz, xyzw, euler, euler-rad, axis-angle, rotvec or matrix)",
        )),
    }
}

/// The CLI/user name of a re-orthonormalization method.
pub fn ortho_method_name(m: OrthoMethod) -> &'static str {
    match m {
        OrthoMethod::Polar => "polar",
        OrthoMethod::GramSchmidtColumns => "gram-schmidt",
        OrthoMethod::GramSchmidtRows => "gram-schmidt-rows",
        OrthoMethod::ViaQuat => "quaternion",
    }
}

/// Parses `polar`, `gram-schmidt` (columns), `gram-schmidt-rows`, `quaternion`.
pub fn ortho_method_from_name(s: &str) -> Option<OrthoMethod> {
    match s {
        "polar" => Some(OrthoMethod::Polar),
        "gram-schmidt" => Some(OrthoMethod::GramSchmidtColumns),
        "gram-schmidt-rows" => Some(OrthoMethod::GramSchmidtRows),
        "quaternion" => Some(OrthoMethod::ViaQuat),
        _ => None,
    }
}

/// Parses specs joined by `;` (the URL hash `keys`); empty pieces are skipped. Errors name
/// the key index (`key 2: …`).
pub fn parse_rotation_list(s: &str, opts: &ParseOptions) -> Result<Vec<ParsedRotation>, SpecError> {
    if s.len() > MAX_SPEC_LEN * 16 {
        return Err(err("keys", "too long"));
    }
    let mut out = Vec::new();
    for (i, piece) in s.split(';').enumerate() {
        if piece.trim().is_empty() {
            continue;
        }
        let r = parse_rotation_with(piece, opts)
            .map_err(|e| SpecError { part: format!("key {} {}", i + 1, e.part), message: e.message })?;
        out.push(r);
    }
    Ok(out)
}

/// Formats a number for specs and humans: about 6 significant digits, trailing zeros trimmed,
/// `|x| < 1e-12` → `0`, never `-0`; exponent form outside `[1e-6, 1e15)`.
pub fn format_number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() < 1e-12 {
        return "0".to_owned();
    }
    let ax = x.abs();
    if !(1e-6..1e15).contains(&ax) {
        let short = format_number_sci(x);
        // Rounding near f64::MAX can overflow on re-parse (1.79e308 → "1.8e308" = inf): fall
        // back to Rust's shortest round-trip form there.
        return if short.parse::<f64>().is_ok_and(f64::is_finite) { short } else { format!("{x:e}") };
    }
    let mag = ax.log10().floor() as i32;
    let prec = (5 - mag).max(0) as usize;
    let s = format!("{x:.prec$}");
    let s = trim_zeros(&s);
    if s == "-0" { "0".to_owned() } else { s }
}

/// Exponent form with 3 significant digits (e.g. `3.2e-7`), `0` for exact zero.
pub fn format_number_sci(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let s = format!("{x:.2e}");
    match s.split_once('e') {
        Some((m, e)) => format!("{}e{}", trim_zeros(m), e),
        None => s,
    }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s.to_owned() }
}

fn join(v: &[f64]) -> String {
    v.iter().map(|x| format_number(*x)).collect::<Vec<_>>().join(",")
}

/// `wxyz:W,X,Y,Z` of `q` with the canonical sign (normalized; zero → identity).
pub fn format_quat_spec(q: DQuat) -> String {
    let q = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    // Zero the noise first so that a `w` of 1e-17 does not decide the sign.
    let c = |x: f64| if x.abs() < 1e-12 { 0.0 } else { x };
    let q = to_canonical(DQuat::from_xyzw(c(q.x), c(q.y), c(q.z), c(q.w)));
    format!("wxyz:{}", join(&[q.w, q.x, q.y, q.z]))
}

/// `euler:SEQ:A,B,C` with angles in **degrees**.
pub fn format_euler_spec(seq: EulerSeq, angles_deg: [f64; 3]) -> String {
    format!("euler:{}:{}", seq.name(), join(&angles_deg))
}

/// `axis-angle:X,Y,Z,DEG` of `q` (unit axis, angle in `[0°, 180°]`).
pub fn format_axis_angle_spec(q: DQuat) -> String {
    let aa = crate::math::axis_angle_from_quat(q);
    format!("axis-angle:{},{}", join(&aa.axis.to_array()), format_number(aa.angle.to_degrees()))
}

/// `rotvec:X,Y,Z` of `q` (radians).
pub fn format_rotvec_spec(q: DQuat) -> String {
    format!("rotvec:{}", join(&crate::math::rotvec_from_quat(q).to_array()))
}

/// `matrix:M00,…,M22` (row-major, column-vector convention) of `q`.
pub fn format_matrix_spec(q: DQuat) -> String {
    format!("matrix:{}", join(&to_row_major(crate::math::matrix_from_quat(q))))
}
