//! How verbs print: the labelled table, JSON and CSV of a result rotation, and the fixed-width
//! numbers of the human tables.

use std::io::{self, Write};

use glam::DQuat;
use serde::Serialize;

use super::CliError;
use super::args::{Output, Style};
use super::batch::{self, OutForm, Values, clean_quat};

// ---------------------------------------------------------------- output

pub(super) fn to_json_line<T: Serialize>(v: &T) -> String {
    // Serializing plain structs of finite f64s, strings and bools cannot fail; fall back to an
    // error object rather than panicking if it ever did.
    serde_json::to_string(v).unwrap_or_else(|e| format!("{{\"error\": {:?}}}", e.to_string()))
}

// ---------------------------------------------------------------- human output

/// Fixed-width number with `decimals` places; never prints `-0.000…`.
pub(super) fn fx(x: f64, width: usize, decimals: usize) -> String {
    let s = format!("{:.*}", decimals, x);
    let s = if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') { s[1..].to_owned() } else { s };
    format!("{s:>width$}")
}

fn vec_str(v: &[f64], width: usize, decimals: usize) -> String {
    let parts: Vec<String> = v.iter().map(|x| fx(*x, width, decimals)).collect();
    format!("[{}]", parts.join(", "))
}

/// The labelled table of `q` (cleaned) in `forms`.
fn write_human(out: &mut dyn Write, input: &str, q: DQuat, forms: &[OutForm]) -> io::Result<()> {
    writeln!(out, "input        {input}")?;
    let mut euler_note = false;
    for f in forms {
        match (f, batch::values(q, *f)) {
            (OutForm::Wxyz, Values::Quat(v)) => writeln!(out, "quaternion   wxyz {}", vec_str(&v, 10, 6))?,
            (OutForm::Xyzw, Values::Quat(v)) => writeln!(out, "quaternion   xyzw {}", vec_str(&v, 10, 6))?,
            (_, Values::Matrix(m)) => {
                writeln!(out, "matrix       {}   (row-major, column vectors: v' = R v)", vec_str(&m[0], 10, 6))?;
                writeln!(out, "             {}", vec_str(&m[1], 10, 6))?;
                writeln!(out, "             {}", vec_str(&m[2], 10, 6))?;
            }
            (_, Values::AxisAngle(axis, deg)) => {
                writeln!(out, "axis-angle   axis {}   angle {}°", vec_str(&axis, 10, 6), fx(deg, 0, 6))?
            }
            (_, Values::RotVec(v)) => {
                let len = glam::DVec3::from_array(v).length();
                writeln!(out, "rotvec       {} rad   (|r| = {} rad)", vec_str(&v, 10, 6), fx(len, 0, 6))?
            }
            (OutForm::Euler { seq, degrees }, Values::Euler(a, lock, dist)) => {
                if !euler_note {
                    writeln!(
                        out,
                        "euler        lowercase = extrinsic (fixed axes), UPPERCASE = intrinsic (moving axes)"
                    )?;
                    euler_note = true;
                }
                let unit = if *degrees { "°" } else { " rad" };
                let note = if lock {
                    "   gimbal lock (third angle set to 0)".to_owned()
                } else if dist < 0.01 {
                    format!("   {}° from gimbal lock", crate::spec::format_number_sci(dist))
                } else {
                    String::new()
                };
                writeln!(
                    out,
                    "  {:<9}  {}{unit}  {}{unit}  {}{unit}{note}",
                    if *degrees { seq.name().to_owned() } else { format!("{} rad", seq.name()) },
                    fx(a[0], 11, 6),
                    fx(a[1], 11, 6),
                    fx(a[2], 11, 6),
                )?;
            }
            _ => {}
        }
    }
    Ok(())
}

/// Prints one result rotation (`input` names where it came from) in `o`'s style; `extra` are
/// pre-rendered JSON members (e.g. `rssd`) that the table shows as `key value` lines.
pub(super) fn print_result(
    input: &str,
    q: DQuat,
    warnings: &[String],
    o: &Output,
    extra: &[(&str, String)],
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let q = clean_quat(q);
    let mut fmt = zmij::Buffer::new();
    let mut buf = Vec::new();
    match o.style {
        Style::Json => batch::push_json_object(&mut buf, &mut fmt, input, q, &o.forms, extra, warnings),
        Style::Csv => {
            buf.extend_from_slice(batch::csv_header(&o.forms).as_bytes());
            buf.push(b'\n');
            batch::push_csv_row(&mut buf, &mut fmt, q, &o.forms);
        }
        Style::Human => {
            for w in warnings {
                let _ = writeln!(err, "warning: {w}");
            }
            write_human(out, input, q, &o.forms)?;
            for (k, v) in extra {
                writeln!(out, "{k:<12} {v}")?;
            }
            return Ok(());
        }
    }
    buf.push(b'\n');
    out.write_all(&buf)?;
    if o.style == Style::Csv {
        for w in warnings {
            let _ = writeln!(err, "warning: {w}");
        }
    }
    Ok(())
}
