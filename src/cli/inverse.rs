//! `rotlab inverse SPEC`: the inverse rotation, printed like `convert` (scipy's `inv`).

use super::args::{OPS_HELP, OutArgs};
use super::output::print_result;
use super::{CliError, Io};
use crate::spec::{ParseOptions, parse_rotation_with};

pub(super) const HELP: &str = OPS_HELP;

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// A rotation spec.
    #[arg(value_name = "SPEC", allow_hyphen_values = true)]
    spec: String,
    #[command(flatten)]
    out: OutArgs,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let output = a.out.output()?;
    let p = parse_rotation_with(&a.spec, &ParseOptions::default())?;
    print_result(&a.spec, p.quat.conjugate(), &p.warnings, &output, &[], io.out, io.err)
}
