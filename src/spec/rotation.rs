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
    orthonormalize, quat_from_axis_angle, quat_from_euler, quat_from_matrix, quat_from_matrix_nearest,
    quat_from_rotvec, quat_norm, quat_normalize, to_canonical, to_row_major,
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
    parse_number_lazy(field, || what.to_owned())
}

/// [`parse_number`] that builds the field's name only for an error (the batch reader parses
/// millions of fields; the success path allocates nothing).
pub fn parse_number_lazy(field: &str, what: impl Fn() -> String) -> Result<f64, SpecError> {
    let f = field.trim();
    if f.is_empty() {
        return Err(err(what(), "empty field"));
    }
    let bytes = f.as_bytes();
    if bytes.iter().all(|c| c.is_ascii_digit() || matches!(c, b'+' | b'-' | b'.' | b'e' | b'E')) {
        // `str::parse` accepts exactly Rust's float grammar; anything else above is an error.
        return match f.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(err(format!("{} ({})", what(), excerpt(f)), "out of range (not finite)")),
            Err(_) => Err(err(format!("{} ({})", what(), excerpt(f)), "not a decimal number")),
        };
    }
    let stripped = f.trim_start_matches(['+', '-']).as_bytes();
    let starts = |w: &[u8]| stripped.len() >= w.len() && stripped[..w.len()].eq_ignore_ascii_case(w);
    let why = if starts(b"nan") {
        "NaN is not allowed"
    } else if starts(b"inf") {
        "infinity is not allowed"
    } else {
        "not a decimal number"
    };
    Err(err(format!("{} ({})", what(), excerpt(f)), why))
}

/// One rotation form with what precedes its numbers in a spec: `wxyz`, `euler:zxy`, `matrix`, …
/// (the CLI's `--from FORM`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// `wxyz`: quaternion, scalar first.
    Wxyz,
    /// `xyzw`: quaternion, scalar last.
    Xyzw,
    /// `euler:SEQ` (degrees) or `euler-rad:SEQ` (radians).
    Euler {
        /// The convention.
        seq: EulerSeq,
        /// True for degrees (`euler:`), false for radians (`euler-rad:`).
        degrees: bool,
    },
    /// `axis-angle`: axis and angle in degrees.
    AxisAngle,
    /// `rotvec`: rotation vector in radians.
    RotVec,
    /// `matrix`: 9 numbers, row-major.
    Matrix,
}

const FORM_LIST: &str = "wxyz, xyzw, euler, euler-rad, axis-angle, rotvec or matrix";

impl Form {
    /// How many numbers the form takes.
    pub fn arity(self) -> usize {
        match self {
            Form::Wxyz | Form::Xyzw | Form::AxisAngle => 4,
            Form::Euler { .. } | Form::RotVec => 3,
            Form::Matrix => 9,
        }
    }

    /// The prefix as written (`euler-rad`, not the sequence).
    pub fn prefix(self) -> &'static str {
        match self {
            Form::Wxyz => "wxyz",
            Form::Xyzw => "xyzw",
            Form::Euler { degrees: true, .. } => "euler",
            Form::Euler { degrees: false, .. } => "euler-rad",
            Form::AxisAngle => "axis-angle",
            Form::RotVec => "rotvec",
            Form::Matrix => "matrix",
        }
    }

    /// What the numbers are, for error messages.
    fn field_names(self) -> &'static str {
        match self {
            Form::Wxyz => "W,X,Y,Z",
            Form::Xyzw => "X,Y,Z,W",
            Form::Euler { degrees: true, .. } => "A,B,C in degrees",
            Form::Euler { degrees: false, .. } => "A,B,C in radians",
            Form::AxisAngle => "X,Y,Z,DEG",
            Form::RotVec => "X,Y,Z in radians",
            Form::Matrix => "M00,M01,M02,M10,M11,M12,M20,M21,M22 row-major",
        }
    }

    /// The name of the form's numbers in errors (`euler angles`, `matrix`, …).
    fn what(self) -> &'static str {
        match self {
            Form::Euler { degrees: true, .. } => "euler angles",
            Form::Euler { degrees: false, .. } => "euler-rad angles",
            f => f.prefix(),
        }
    }

    /// Parses a prefix and, for Euler forms, its sequence (`"euler:zxy"`, `"wxyz"`).
    pub fn from_name(s: &str) -> Result<Form, SpecError> {
        let s = s.trim();
        let (prefix, seq) = match s.split_once(':') {
            Some((p, q)) => (p.trim(), Some(q.trim())),
            None => (s, None),
        };
        let simple = match prefix {
            "wxyz" => Some(Form::Wxyz),
            "xyzw" => Some(Form::Xyzw),
            "axis-angle" => Some(Form::AxisAngle),
            "rotvec" => Some(Form::RotVec),
            "matrix" => Some(Form::Matrix),
            "euler" | "euler-rad" => None,
            other => return Err(err(format!("form {}", excerpt(other)), format!("unknown (expected {FORM_LIST})"))),
        };
        match (simple, seq) {
            (Some(f), None) => Ok(f),
            (Some(f), Some(_)) => Err(err(format!("form {}", excerpt(s)), format!("{} takes no sequence", f.prefix()))),
            (None, None) => {
                Err(err(format!("form {}", excerpt(s)), format!("expected {prefix}:SEQ (e.g. {prefix}:zxy)")))
            }
            (None, Some(q)) => Ok(Form::Euler { seq: parse_seq(q)?, degrees: prefix == "euler" }),
        }
    }
}

fn parse_seq(seq_t: &str) -> Result<EulerSeq, SpecError> {
    EulerSeq::from_name(seq_t).map_err(|e| {
        err(
            format!("euler sequence {}", excerpt(seq_t)),
            format!(
                "{e} (valid: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz, lowercase = extrinsic, UPPERCASE = intrinsic)"
            ),
        )
    })
}

fn parse_numbers<const N: usize>(body: &str, form: Form) -> Result<[f64; N], SpecError> {
    let mut out = [0.0; N];
    let mut count = 0;
    let mut bad = None;
    for (i, f) in body.split(',').enumerate() {
        if i < N && bad.is_none() {
            match parse_number_lazy(f, || format!("{} field {} of {N}", form.what(), i + 1)) {
                Ok(x) => out[i] = x,
                Err(e) => bad = Some(e),
            }
        }
        count = i + 1;
    }
    if count != N {
        return Err(err(
            form.what().to_owned(),
            format!(
                "expected {N} comma-separated numbers ({}), got {}",
                form.field_names(),
                if body.trim().is_empty() { 0 } else { count }
            ),
        ));
    }
    bad.map_or(Ok(out), Err)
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
    let (form, body) = match prefix {
        "euler" | "euler-rad" => {
            let Some((seq_s, nums)) = body.split_once(':') else {
                return Err(err(
                    format!("{prefix} {}", excerpt(body)),
                    format!("expected {prefix}:SEQ:A,B,C (e.g. {prefix}:zxy:90,45,45)"),
                ));
            };
            (Form::Euler { seq: parse_seq(seq_s.trim())?, degrees: prefix == "euler" }, nums)
        }
        p => (Form::from_name(p)?, body),
    };
    match form.arity() {
        3 => rotation_from_numbers(form, &parse_numbers::<3>(body, form)?, opts),
        4 => rotation_from_numbers(form, &parse_numbers::<4>(body, form)?, opts),
        _ => rotation_from_numbers(form, &parse_numbers::<9>(body, form)?, opts),
    }
}

/// The rotation that `form`'s numbers `n` describe (exactly [`Form::arity`] of them; as in a
/// spec: degrees for `euler` and `axis-angle`, radians for `euler-rad` and `rotvec`). One
/// construction for specs and for the CLI's batch rows (`--from FORM`).
pub fn rotation_from_numbers(form: Form, n: &[f64], opts: &ParseOptions) -> Result<ParsedRotation, SpecError> {
    if n.len() != form.arity() {
        return Err(err(
            form.what().to_owned(),
            format!("expected {} numbers ({}), got {}", form.arity(), form.field_names(), n.len()),
        ));
    }
    let prefix = form.prefix();
    let mut warnings = Vec::new();
    match form {
        Form::Wxyz | Form::Xyzw => {
            let (order, raw) = if form == Form::Wxyz {
                (QuatOrder::Wxyz, [n[0], n[1], n[2], n[3]])
            } else {
                (QuatOrder::Xyzw, [n[3], n[0], n[1], n[2]])
            };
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
        Form::Euler { seq, degrees } => {
            let a = [n[0], n[1], n[2]];
            let angles = if degrees { a.map(f64::to_radians) } else { a };
            let q = quat_from_euler(seq, angles);
            Ok(ParsedRotation {
                quat: to_canonical(quat_normalize(q).unwrap_or(DQuat::IDENTITY)),
                form: SpecForm::Euler { seq, angles, degrees },
                warnings,
            })
        }
        Form::AxisAngle => {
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
        Form::RotVec => {
            let v = DVec3::new(n[0], n[1], n[2]);
            let q = quat_from_rotvec(v).ok_or_else(|| err("rotvec", "not finite"))?;
            Ok(ParsedRotation { quat: to_canonical(q), form: SpecForm::RotVec { rotvec: v }, warnings })
        }
        Form::Matrix => rotation_from_matrix(n, opts),
    }
}

fn rotation_from_matrix(n: &[f64], opts: &ParseOptions) -> Result<ParsedRotation, SpecError> {
    let a: [f64; 9] = [n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8]];
    let m = matrix_from_row_major(&a);
    let rows = [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]];
    if is_rotation_matrix(m, MATRIX_TOL) {
        // Never used as given: the nearest rotation (polar factor, as scipy's from_matrix), so
        // a 7-digit matrix gives scipy's quaternion and not one 0.2·‖MᵀM − I‖ away from it.
        let quat = quat_from_matrix_nearest(m).ok_or_else(|| err("matrix", "could not be orthonormalized"))?;
        return Ok(ParsedRotation {
            quat,
            form: SpecForm::Matrix { rows, orthonormalized: None },
            warnings: Vec::new(),
        });
    }
    let e = orthonormality_error(m);
    let d = determinant(m);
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
            format!("could not be orthonormalized (‖MᵀM − I‖ = {}, det = {})", format_number(e), format_number(d)),
        ));
    };
    let warnings = vec![format!(
        "matrix was not orthonormal (‖MᵀM − I‖ = {}, det = {}); re-orthonormalized by {}",
        format_number(e),
        format_number(d),
        ortho_method_name(method)
    )];
    Ok(ParsedRotation {
        quat: quat_from_matrix(r),
        form: SpecForm::Matrix { rows, orthonormalized: Some(method) },
        warnings,
    })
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

/// `wxyz:W,X,Y,Z` of `q` as it is: its sign kept, not normalized (noise below 1e-12 zeroed), for
/// where the sign is the point (q against −q).
pub fn format_signed_quat_spec(q: DQuat) -> String {
    let c = |x: f64| if x.abs() < 1e-12 { 0.0 } else { x };
    format!("wxyz:{}", join(&[c(q.w), c(q.x), c(q.y), c(q.z)]))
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
