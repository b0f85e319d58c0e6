//! `rotlab mean [--weights …] SPEC SPEC …` (or `-`): the weighted mean rotation, scipy's
//! `Rotation.mean`, printed like `convert`.

use std::io::BufRead;

use glam::DQuat;

use super::args::{OPS_HELP, OutArgs, parse_all, parse_weights};
use super::output::print_result;
use super::{CliError, Io};
use crate::math::quat_mean;
use crate::spec::{ParseOptions, parse_rotation_with};

pub(super) const HELP: &str = OPS_HELP;

/// Longest list of rotations `mean -` reads from stdin (each is 32 bytes: 32 MB at most).
const MAX_MEAN_INPUTS: usize = 1 << 20;

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// Rotation specs, or `-` for one per line on stdin.
    #[arg(value_name = "SPEC", required = true, num_args = 1.., allow_hyphen_values = true)]
    specs: Vec<String>,
    /// One non-negative weight per rotation, comma-separated.
    #[arg(long, value_name = "W,W,…", allow_hyphen_values = true)]
    weights: Option<String>,
    #[command(flatten)]
    out: OutArgs,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let output = a.out.output()?;
    let from_stdin = a.specs.len() == 1 && a.specs[0] == "-";
    let (quats, warnings) = if from_stdin { read_stdin(io.input)? } else { from_args(&a.specs)? };
    let w = a.weights.as_deref().map(parse_weights).transpose()?;
    let q = quat_mean(&quats, w.as_deref()).map_err(|e| CliError::Usage(format!("mean: {e}")))?;
    let input_name = if from_stdin { "-".to_owned() } else { a.specs.join(";") };
    print_result(&input_name, q, &warnings, &output, &[], io.out, io.err)
}

/// The rotations and their warnings from one SPEC per line (blank and `#` lines skipped).
fn read_stdin(input: &mut dyn BufRead) -> Result<(Vec<DQuat>, Vec<String>), CliError> {
    let (mut quats, mut warnings) = (Vec::new(), Vec::new());
    for (i, line) in input.lines().enumerate() {
        // A read error here is the input's fault (e.g. not UTF-8), not the output's.
        let line = line.map_err(|e| CliError::Usage(format!("line {}: reading stdin: {e}", i + 1)))?;
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let p = parse_rotation_with(t, &ParseOptions::default())
            .map_err(|e| CliError::Usage(format!("line {}: {e}", i + 1)))?;
        warnings.extend(p.warnings.iter().map(|w| format!("line {}: {w}", i + 1)));
        quats.push(p.quat);
        if quats.len() > MAX_MEAN_INPUTS {
            return Err(CliError::Usage(format!("more than {MAX_MEAN_INPUTS} rotations")));
        }
    }
    Ok((quats, warnings))
}

/// The rotations and their warnings from the arguments.
fn from_args(specs: &[String]) -> Result<(Vec<DQuat>, Vec<String>), CliError> {
    let (mut quats, mut warnings) = (Vec::new(), Vec::new());
    for (i, p) in parse_all(specs, &ParseOptions::default())?.into_iter().enumerate() {
        warnings.extend(p.warnings.iter().map(|w| format!("spec {}: {w}", i + 1)));
        quats.push(p.quat);
    }
    Ok((quats, warnings))
}
