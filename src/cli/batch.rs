//! What `rotlab convert` prints, and its streaming batch form.
//!
//! One value pipeline for every output: a rotation becomes the numbers of each requested form
//! ([`OutForm`], the CLI's `--to`), cleaned the same way for the human table, JSON and CSV.
//! The batch reader takes one rotation per line — a full SPEC, or with `--from FORM` just that
//! form's numbers (a CSV file) — and writes one JSON object or CSV row per line as it goes:
//! memory stays flat however long the input, a bad line becomes an error object or a row of
//! empty fields (rows stay aligned with the input) and `line N: …` on stderr.

use std::io::{self, BufRead, Write};

use glam::DQuat;

use crate::math::{
    EulerSeq, axis_angle_from_quat, euler_from_quat, matrix_from_quat, quat_normalize, rotvec_from_quat, to_canonical,
    to_rows,
};
use crate::spec::{Form, ParseOptions, ParsedRotation, SpecError, excerpt, parse_rotation_with, rotation_from_numbers};

/// Longest input line the batch reader holds, in bytes; the rest of a longer line is skipped
/// unread (that line is an error), so one huge line cannot grow memory.
pub const MAX_LINE: usize = 64 * 1024;

/// One output form (`--to`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutForm {
    /// Quaternion `w, x, y, z`.
    Wxyz,
    /// Quaternion `x, y, z, w`.
    Xyzw,
    /// Matrix rows, row-major.
    Matrix,
    /// Unit axis and angle in degrees.
    AxisAngle,
    /// Rotation vector, radians.
    RotVec,
    /// Euler angles in `seq`, degrees or radians.
    Euler {
        /// The convention.
        seq: EulerSeq,
        /// Degrees (`euler:SEQ`) or radians (`euler-rad:SEQ`).
        degrees: bool,
    },
}

/// Everything, in the order of the spec's JSON: what `convert` prints without `--to`.
pub fn all_forms() -> Vec<OutForm> {
    let mut v = vec![OutForm::Wxyz, OutForm::Xyzw, OutForm::Matrix, OutForm::AxisAngle, OutForm::RotVec];
    v.extend(EulerSeq::ALL.iter().map(|&seq| OutForm::Euler { seq, degrees: true }));
    v
}

/// Parses `--to`: a comma-separated list of `wxyz, xyzw, matrix, axis-angle, rotvec,
/// euler:SEQ, euler-rad:SEQ`.
pub fn parse_to(s: &str) -> Result<Vec<OutForm>, String> {
    let mut out = Vec::new();
    for piece in s.split(',') {
        let p = piece.trim();
        let f = match Form::from_name(p) {
            Ok(Form::Wxyz) => OutForm::Wxyz,
            Ok(Form::Xyzw) => OutForm::Xyzw,
            Ok(Form::Matrix) => OutForm::Matrix,
            Ok(Form::AxisAngle) => OutForm::AxisAngle,
            Ok(Form::RotVec) => OutForm::RotVec,
            Ok(Form::Euler { seq, degrees }) => OutForm::Euler { seq, degrees },
            Err(e) => {
                return Err(format!(
                    "--to {}: {e} (forms: wxyz, xyzw, matrix, axis-angle, rotvec, euler:SEQ, euler-rad:SEQ)",
                    excerpt(p)
                ));
            }
        };
        out.push(f);
    }
    Ok(out)
}

/// Cleans float noise for output: `|x| < eps` → 0 and never `-0`.
pub fn clean_eps(x: f64, eps: f64) -> f64 {
    if x.abs() < eps { 0.0 } else { x + 0.0 }
}

/// [`clean_eps`] for unit-scale numbers (quaternion, matrix, axis, radians): 1e-15.
pub fn clean(x: f64) -> f64 {
    clean_eps(x, 1e-15)
}

/// [`clean_eps`] for degrees: 1e-12.
pub fn clean_deg(x: f64) -> f64 {
    clean_eps(x, 1e-12)
}

/// Unit quaternion with float noise cleaned, then the canonical sign (so a `w` of 1e-17 does not
/// decide the sign).
pub fn clean_quat(q: DQuat) -> DQuat {
    let q = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    to_canonical(DQuat::from_xyzw(clean(q.x), clean(q.y), clean(q.z), clean(q.w)))
}

/// The numbers of one form of a (cleaned) rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Values {
    /// `w, x, y, z` or `x, y, z, w`.
    Quat([f64; 4]),
    /// Rows.
    Matrix([[f64; 3]; 3]),
    /// Unit axis and angle (degrees).
    AxisAngle([f64; 3], f64),
    /// Radians.
    RotVec([f64; 3]),
    /// Angles (degrees or radians as the form says), lock flag, distance from lock in degrees
    /// (0 at lock, where f64 cannot resolve it).
    Euler([f64; 3], bool, f64),
}

impl Values {
    /// The form's numbers flat, in CSV column order (at most 9).
    pub fn flat(&self, out: &mut [f64; 9]) -> usize {
        match *self {
            Values::Quat(q) => {
                out[..4].copy_from_slice(&q);
                4
            }
            Values::Matrix(m) => {
                for (r, row) in m.iter().enumerate() {
                    out[3 * r..3 * r + 3].copy_from_slice(row);
                }
                9
            }
            Values::AxisAngle(a, d) => {
                out[..3].copy_from_slice(&a);
                out[3] = d;
                4
            }
            Values::RotVec(v) | Values::Euler(v, _, _) => {
                out[..3].copy_from_slice(&v);
                3
            }
        }
    }
}

/// The numbers of `form` for `q` (already [`clean_quat`]ed).
pub fn values(q: DQuat, form: OutForm) -> Values {
    match form {
        OutForm::Wxyz => Values::Quat([q.w, q.x, q.y, q.z].map(clean)),
        OutForm::Xyzw => Values::Quat([q.x, q.y, q.z, q.w].map(clean)),
        OutForm::Matrix => Values::Matrix(to_rows(matrix_from_quat(q)).map(|r| r.map(clean))),
        OutForm::AxisAngle => {
            let aa = axis_angle_from_quat(q);
            Values::AxisAngle(aa.axis.to_array().map(clean), clean_deg(aa.angle.to_degrees()))
        }
        OutForm::RotVec => Values::RotVec(rotvec_from_quat(q).to_array().map(clean)),
        OutForm::Euler { seq, degrees } => {
            let e = euler_from_quat(seq, q);
            let angles = if degrees { e.angles.map(|a| clean_deg(a.to_degrees())) } else { e.angles.map(clean) };
            let dist = if e.gimbal_lock { 0.0 } else { e.lock_distance.to_degrees() };
            Values::Euler(angles, e.gimbal_lock, dist)
        }
    }
}

/// CSV column names of `form`.
fn header_of(form: OutForm, out: &mut Vec<String>) {
    let names: &[&str] = match form {
        OutForm::Wxyz => &["w", "x", "y", "z"],
        OutForm::Xyzw => &["x", "y", "z", "w"],
        OutForm::Matrix => &["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"],
        OutForm::AxisAngle => &["axis_x", "axis_y", "axis_z", "angle_deg"],
        OutForm::RotVec => &["rotvec_x", "rotvec_y", "rotvec_z"],
        OutForm::Euler { seq, .. } => {
            out.extend((1..=3).map(|k| format!("{}_{k}", seq.name())));
            return;
        }
    };
    out.extend(names.iter().map(|s| (*s).to_owned()));
}

/// The CSV header row for `forms` (no newline).
pub fn csv_header(forms: &[OutForm]) -> String {
    let mut cols = Vec::new();
    for f in forms {
        header_of(*f, &mut cols);
    }
    cols.join(",")
}

fn columns(form: OutForm) -> usize {
    match form {
        OutForm::Wxyz | OutForm::Xyzw | OutForm::AxisAngle => 4,
        OutForm::Matrix => 9,
        OutForm::RotVec | OutForm::Euler { .. } => 3,
    }
}

/// Appends `x` in the shortest form that reads back to the same f64 (`0.1`, `1e-20`, `1.0`).
pub fn push_f64(buf: &mut Vec<u8>, fmt: &mut zmij::Buffer, x: f64) {
    buf.extend_from_slice(fmt.format(x).as_bytes());
}

/// Appends one CSV row (no newline) of `q` (cleaned) in `forms`.
pub fn push_csv_row(buf: &mut Vec<u8>, fmt: &mut zmij::Buffer, q: DQuat, forms: &[OutForm]) {
    let mut first = true;
    let mut nums = [0.0; 9];
    for f in forms {
        let n = values(q, *f).flat(&mut nums);
        for x in &nums[..n] {
            if !first {
                buf.push(b',');
            }
            first = false;
            push_f64(buf, fmt, *x);
        }
    }
}

/// Appends a row of empty fields (a failed line keeps its place).
pub fn push_empty_row(buf: &mut Vec<u8>, forms: &[OutForm]) {
    let n: usize = forms.iter().map(|f| columns(*f)).sum();
    buf.extend(std::iter::repeat_n(b',', n.saturating_sub(1)));
}

fn push_json_str(buf: &mut Vec<u8>, s: &str) {
    // serde_json's escaping; a plain string cannot fail to serialize.
    match serde_json::to_vec(s) {
        Ok(v) => buf.extend_from_slice(&v),
        Err(_) => buf.extend_from_slice(b"\"\""),
    }
}

fn push_json_array(buf: &mut Vec<u8>, fmt: &mut zmij::Buffer, xs: &[f64]) {
    buf.push(b'[');
    for (i, x) in xs.iter().enumerate() {
        if i > 0 {
            buf.push(b',');
        }
        push_f64(buf, fmt, *x);
    }
    buf.push(b']');
}

/// Appends one JSON object (no newline) as the spec's `convert --json` lays it out, with only
/// `forms`: `input`, then `wxyz`, `xyzw`, `matrix`, `axis_angle`, `rotvec`, `euler` (degrees)
/// and `euler_rad` (radians) in that order when asked for, then `warnings` (and any `extra`
/// members, pre-rendered JSON, before them).
pub fn push_json_object(
    buf: &mut Vec<u8>,
    fmt: &mut zmij::Buffer,
    input: &str,
    q: DQuat,
    forms: &[OutForm],
    extra: &[(&str, String)],
    warnings: &[String],
) {
    buf.extend_from_slice(b"{\"input\":");
    push_json_str(buf, input);
    let simple = [
        (OutForm::Wxyz, "wxyz"),
        (OutForm::Xyzw, "xyzw"),
        (OutForm::Matrix, "matrix"),
        (OutForm::AxisAngle, "axis_angle"),
        (OutForm::RotVec, "rotvec"),
    ];
    for (form, key) in simple {
        if !forms.contains(&form) {
            continue;
        }
        buf.extend_from_slice(format!(",\"{key}\":").as_bytes());
        match values(q, form) {
            Values::Quat(v) => push_json_array(buf, fmt, &v),
            Values::RotVec(v) => push_json_array(buf, fmt, &v),
            Values::Matrix(m) => {
                buf.push(b'[');
                for (i, row) in m.iter().enumerate() {
                    if i > 0 {
                        buf.push(b',');
                    }
                    push_json_array(buf, fmt, row);
                }
                buf.push(b']');
            }
            Values::AxisAngle(axis, deg) => {
                buf.extend_from_slice(b"{\"axis\":");
                push_json_array(buf, fmt, &axis);
                buf.extend_from_slice(b",\"angle_deg\":");
                push_f64(buf, fmt, deg);
                buf.push(b'}');
            }
            Values::Euler(..) => {}
        }
    }
    push_json_euler(buf, fmt, q, forms);
    for (k, v) in extra {
        buf.extend_from_slice(format!(",\"{k}\":{v}").as_bytes());
    }
    buf.extend_from_slice(b",\"warnings\":[");
    for (i, w) in warnings.iter().enumerate() {
        if i > 0 {
            buf.push(b',');
        }
        push_json_str(buf, w);
    }
    buf.extend_from_slice(b"]}");
}

/// Appends the `euler` (degrees) and `euler_rad` (radians) members that `forms` asks for.
fn push_json_euler(buf: &mut Vec<u8>, fmt: &mut zmij::Buffer, q: DQuat, forms: &[OutForm]) {
    for (degrees, key, unit) in [(true, "euler", "angles_deg"), (false, "euler_rad", "angles_rad")] {
        let seqs: Vec<EulerSeq> = forms
            .iter()
            .filter_map(|f| match f {
                OutForm::Euler { seq, degrees: d } if *d == degrees => Some(*seq),
                _ => None,
            })
            .collect();
        if seqs.is_empty() {
            continue;
        }
        buf.extend_from_slice(format!(",\"{key}\":{{").as_bytes());
        for (i, seq) in seqs.iter().enumerate() {
            if let Values::Euler(a, lock, dist) = values(q, OutForm::Euler { seq: *seq, degrees }) {
                let sep = if i > 0 { "," } else { "" };
                buf.extend_from_slice(format!("{sep}\"{}\":{{\"{unit}\":", seq.name()).as_bytes());
                push_json_array(buf, fmt, &a);
                buf.extend_from_slice(format!(",\"gimbal_lock\":{lock},\"lock_distance_deg\":").as_bytes());
                push_f64(buf, fmt, dist);
                buf.push(b'}');
            }
        }
        buf.push(b'}');
    }
}

/// Appends `{"input": …, "error": …}` (no newline).
pub fn push_json_error(buf: &mut Vec<u8>, input: &str, error: &str) {
    buf.extend_from_slice(b"{\"input\":");
    push_json_str(buf, input);
    buf.extend_from_slice(b",\"error\":");
    push_json_str(buf, error);
    buf.push(b'}');
}

/// Batch output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// One JSON object per line.
    Jsonl,
    /// A header row, then one row per input line.
    Csv,
}

/// What the batch reads and writes.
#[derive(Clone, Debug)]
pub struct Batch {
    /// `Some(form)`: lines hold only that form's numbers; `None`: each line is a SPEC.
    pub from: Option<Form>,
    /// The output forms, in order.
    pub to: Vec<OutForm>,
    /// JSON Lines or CSV.
    pub format: Format,
    /// Options for the parser (matrix repair).
    pub opts: ParseOptions,
}

/// Splits a `--from` row into its numbers: fields separated by commas and/or whitespace.
/// An empty field between two commas is an error; so is a wrong count.
pub fn parse_row(line: &str, form: Form, opts: &ParseOptions) -> Result<ParsedRotation, SpecError> {
    let mut n = [0.0f64; 9];
    let want = form.arity();
    let mut count = 0;
    let mut push = |field: &str, count: &mut usize| -> Result<(), SpecError> {
        if *count < want {
            let k = *count;
            n[k] = crate::spec::parse_number_lazy(field, || format!("field {}", k + 1))?;
        }
        *count += 1;
        Ok(())
    };
    let has_comma = line.contains(',');
    if has_comma {
        for piece in line.split(',') {
            let p = piece.trim();
            if p.is_empty() {
                // An empty field (e.g. `1,,2`): reported with its position.
                push(p, &mut count)?;
                continue;
            }
            for f in p.split_ascii_whitespace() {
                push(f, &mut count)?;
            }
        }
    } else {
        for f in line.split_ascii_whitespace() {
            push(f, &mut count)?;
        }
    }
    if count != want {
        return Err(SpecError {
            part: form.prefix().to_owned(),
            message: format!("expected {want} numbers, got {count}"),
        });
    }
    rotation_from_numbers(form, &n[..want], opts)
}

/// True when no field of the line reads as a number: a header row (only the first data line
/// may be one).
fn is_header(line: &str) -> bool {
    !line.split(|c: char| c == ',' || c.is_ascii_whitespace()).any(|f| f.trim().parse::<f64>().is_ok())
}

/// Reads one line into `buf` (without the newline), holding at most [`MAX_LINE`] bytes; returns
/// `Ok(None)` at the end, `Ok(Some(true))` for a line that was cut (the rest was skipped).
fn read_line_capped(input: &mut dyn BufRead, buf: &mut Vec<u8>) -> io::Result<Option<bool>> {
    buf.clear();
    let mut cut = false;
    let mut any = false;
    loop {
        let chunk = match input.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if chunk.is_empty() {
            return Ok(if any { Some(cut) } else { None });
        }
        any = true;
        let (take, done) = match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => (i, true),
            None => (chunk.len(), false),
        };
        let room = MAX_LINE.saturating_sub(buf.len());
        if take > room {
            cut = true;
        }
        buf.extend_from_slice(&chunk[..take.min(room)]);
        input.consume(if done { take + 1 } else { take });
        if done {
            return Ok(Some(cut));
        }
    }
}

/// Appends the output row of one input line (`s`, line `line_no`) and reports its warnings or
/// error on `err`; false when the line failed.
fn push_result(
    batch: &Batch,
    row: &mut Vec<u8>,
    fmt: &mut zmij::Buffer,
    s: &str,
    line_no: usize,
    result: Result<ParsedRotation, String>,
    err: &mut dyn Write,
) -> bool {
    let ok = result.is_ok();
    match result {
        Ok(p) => {
            let q = clean_quat(p.quat);
            match batch.format {
                Format::Csv => {
                    push_csv_row(row, fmt, q, &batch.to);
                    for w in &p.warnings {
                        let _ = writeln!(err, "line {line_no}: warning: {w}");
                    }
                }
                Format::Jsonl => push_json_object(row, fmt, s, q, &batch.to, &[], &p.warnings),
            }
        }
        Err(e) => match batch.format {
            Format::Csv => {
                push_empty_row(row, &batch.to);
                let _ = writeln!(err, "line {line_no}: {e}");
            }
            Format::Jsonl => push_json_error(row, s, &e),
        },
    }
    ok
}

/// Runs the batch over `input`; returns the exit code (0 all lines ok, 1 a line failed or the
/// input could not be read).
pub fn run(batch: &Batch, input: &mut dyn BufRead, out: &mut dyn Write, err: &mut dyn Write) -> i32 {
    // The caller's stdout is line-buffered: batch output goes through one larger buffer.
    let mut out = io::BufWriter::with_capacity(1 << 16, out);
    let mut err = io::BufWriter::new(err);
    let mut fmt = zmij::Buffer::new();
    let mut line_buf = Vec::with_capacity(256);
    let mut row = Vec::with_capacity(256);
    let mut failed = false;
    let mut line_no = 0usize;
    let mut seen_data = false;
    if batch.format == Format::Csv && writeln!(out, "{}", csv_header(&batch.to)).is_err() {
        return 1;
    }
    loop {
        let cut = match read_line_capped(input, &mut line_buf) {
            Ok(None) => break,
            Ok(Some(c)) => c,
            Err(e) => {
                let _ = writeln!(err, "rotlab: error: reading input: {e}");
                failed = true;
                break;
            }
        };
        line_no += 1;
        row.clear();
        // Invalid UTF-8 is an error for that line, judged after the same skips as text.
        let lossy = String::from_utf8_lossy(&line_buf);
        let utf8_ok = matches!(lossy, std::borrow::Cow::Borrowed(_));
        let s = lossy.trim_end_matches('\r');
        let t = s.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let result = if !utf8_ok {
            Err("not UTF-8 text".to_owned())
        } else if cut {
            Err(format!("line too long (more than {MAX_LINE} bytes)"))
        } else if batch.from.is_some() && !seen_data && is_header(t) {
            seen_data = true;
            continue;
        } else {
            seen_data = true;
            let r = match batch.from {
                Some(form) => parse_row(t, form, &batch.opts),
                None => parse_rotation_with(t, &batch.opts),
            };
            r.map_err(|e| e.to_string())
        };
        failed |= !push_result(batch, &mut row, &mut fmt, s, line_no, result, &mut err);
        row.push(b'\n');
        if out.write_all(&row).is_err() {
            return 1;
        }
    }
    if out.flush().is_err() {
        return 1;
    }
    let _ = err.flush();
    i32::from(failed)
}
