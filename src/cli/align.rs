//! `rotlab align [--weights …] A B`: the rotation R with `aᵢ ≈ R bᵢ` in the least-squares
//! sense (scipy's `align_vectors(a, b)`), printed like `convert` plus `rssd`.

use glam::DVec3;

use super::args::{OPS_HELP, OutArgs, parse_vector, parse_weights};
use super::output::print_result;
use super::{CliError, Io};
use crate::math::align_vectors;

pub(super) const HELP: &str = OPS_HELP;

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// Vectors a_i: `x,y,z;x,y,z;…`.
    #[arg(value_name = "A", allow_hyphen_values = true)]
    a: String,
    /// Vectors b_i, as many as in A.
    #[arg(value_name = "B", allow_hyphen_values = true)]
    b: String,
    /// One non-negative weight per pair, comma-separated.
    #[arg(long, value_name = "W,W,…", allow_hyphen_values = true)]
    weights: Option<String>,
    #[command(flatten)]
    out: OutArgs,
}

/// Parses a vector list `x,y,z;x,y,z;…` (empty pieces skipped).
fn parse_vectors(s: &str, name: char) -> Result<Vec<DVec3>, CliError> {
    s.split(';')
        .filter(|p| !p.trim().is_empty())
        .enumerate()
        .map(|(i, p)| parse_vector(p, &format!("{name} vector {}", i + 1)))
        .collect()
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let output = a.out.output()?;
    let av = parse_vectors(&a.a, 'A')?;
    let bv = parse_vectors(&a.b, 'B')?;
    let w = a.weights.as_deref().map(parse_weights).transpose()?;
    let al = align_vectors(&av, &bv, w.as_deref()).map_err(|e| CliError::Usage(format!("align: {e}")))?;
    let mut fmt = zmij::Buffer::new();
    let rssd = fmt.format(al.rssd).to_owned();
    let input = format!("{} | {}", a.a, a.b);
    print_result(&input, al.quat, &al.warnings, &output, &[("rssd", rssd)], io.out, io.err)
}
