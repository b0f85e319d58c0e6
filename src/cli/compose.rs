//! `rotlab compose SPEC SPEC …`: the rotations applied first to last, printed like `convert`.

use glam::DQuat;

use super::args::{OrthoArg, Output, Style, parse_all};
use super::output::print_result;
use super::{CliError, Io, batch};
use crate::math::quat_compose;

pub(super) const HELP: &str = "\
\"Apply A, then B\" is q = B * A (R = R_B R_A). The result prints like `convert`.

Examples:
  rotlab compose euler:xyz:0,180,0 euler:xyz:0,0,180   # y-roll then z-roll = x-roll of 180°
  rotlab compose --json axis-angle:1,0,0,90 axis-angle:0,1,0,90";

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// Rotation specs, applied first to last.
    #[arg(value_name = "SPEC", required = true, num_args = 1.., allow_hyphen_values = true)]
    specs: Vec<String>,
    /// Print one JSON object instead of the labelled table.
    #[arg(long)]
    json: bool,
    /// Accept a non-orthonormal matrix by repairing it.
    #[arg(long, value_enum, value_name = "METHOD")]
    orthonormalize: Option<OrthoArg>,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let parsed = parse_all(&a.specs, &OrthoArg::options(a.orthonormalize))?;
    let mut q = DQuat::IDENTITY;
    let mut warnings = Vec::new();
    for (i, p) in parsed.iter().enumerate() {
        q = quat_compose(q, p.quat);
        for w in &p.warnings {
            warnings.push(format!("spec {}: {w}", i + 1));
        }
    }
    let o = Output { forms: batch::all_forms(), style: if a.json { Style::Json } else { Style::Human } };
    print_result(&a.specs.join(";"), q, &warnings, &o, &[], io.out, io.err)
}
