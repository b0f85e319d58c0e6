//! `rotlab convert SPEC` (every representation of one rotation) and `convert -`, the streaming
//! batch ([`super::batch`]).

use super::args::{OrthoArg, OutArgs, Style};
use super::output::print_result;
use super::{CliError, Io, batch};
use crate::spec::{Form, parse_rotation_with};

pub(super) const HELP: &str = "\
Examples:
  rotlab convert euler:zxy:90,45,45
  rotlab convert --json 'wxyz:0.5, 0.5, 0.5, 0.5'
  rotlab convert --to wxyz,euler:ZYX euler:xyz:10,20,30
  rotlab convert --orthonormalize polar matrix:1,0.01,0,0,1,0,0,0,1
  printf 'euler:XYZ:90,90,0\\nbad\\n' | rotlab convert -     # JSON Lines; exit 1 (a line failed)
  rotlab convert --from euler:xyz --to wxyz --format csv - < angles.csv > quats.csv

Batch: `-` reads one rotation per line from stdin: a full SPEC, or with --from FORM only that
form's numbers, separated by commas and/or spaces (a CSV file; blank and # lines skipped, a
first line without numbers is a header). --format csv writes a header, then one row per line
in --to order; a bad line gives a row of empty fields and `line N: …` on stderr (exit 1).
Numbers print in the shortest form that reads back to the same f64. Memory stays flat.

--from / --to forms: wxyz, xyzw, euler:SEQ, euler-rad:SEQ, axis-angle, rotvec, matrix.
JSON keys: input, wxyz, xyzw, matrix (rows), axis_angle {axis, angle_deg}, rotvec (rad),
euler (all 24 sequences: {angles_deg, gimbal_lock, lock_distance_deg}), euler_rad (with
--to euler-rad:SEQ), warnings. A matrix within 1e-6 of orthonormal is projected onto the
nearest rotation (polar decomposition, as scipy's from_matrix).";

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// A rotation spec (with --from: that form's numbers), or `-` for one per line on stdin.
    #[arg(value_name = "SPEC", allow_hyphen_values = true)]
    spec: String,
    #[command(flatten)]
    out: OutArgs,
    /// Input lines hold only this form's numbers (a CSV file), e.g. euler:xyz or wxyz.
    #[arg(long, value_name = "FORM")]
    from: Option<String>,
    /// Accept a non-orthonormal matrix by repairing it.
    #[arg(long, value_enum, value_name = "METHOD")]
    orthonormalize: Option<OrthoArg>,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let opts = OrthoArg::options(a.orthonormalize);
    let output = a.out.output()?;
    let from = a
        .from
        .as_deref()
        .map(|f| Form::from_name(f).map_err(|e| CliError::Usage(format!("--from: {e}"))))
        .transpose()?;
    if a.spec == "-" {
        let format = if output.style == Style::Csv { batch::Format::Csv } else { batch::Format::Jsonl };
        let b = batch::Batch { from, to: output.forms, format, opts };
        return match batch::run(&b, io.input, io.out, io.err) {
            0 => Ok(()),
            code => Err(CliError::Failed(code)),
        };
    }
    let p = match from {
        Some(form) => batch::parse_row(&a.spec, form, &opts)?,
        None => parse_rotation_with(&a.spec, &opts)?,
    };
    print_result(&a.spec, p.quat, &p.warnings, &output, &[], io.out, io.err)
}
