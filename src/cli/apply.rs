//! `rotlab apply SPEC X,Y,Z`: the rotated vector `R v` (scipy's `apply`).

use super::args::{OPS_HELP, parse_vector};
use super::{CliError, Io};
use crate::spec::{ParseOptions, parse_rotation_with};

pub(super) const HELP: &str = OPS_HELP;

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// A rotation spec.
    #[arg(value_name = "SPEC", allow_hyphen_values = true)]
    spec: String,
    /// The vector `x,y,z`.
    #[arg(value_name = "X,Y,Z", allow_hyphen_values = true)]
    vector: String,
    /// Print `{"vector": [x, y, z]}`.
    #[arg(long)]
    json: bool,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let p = parse_rotation_with(&a.spec, &ParseOptions::default())?;
    let v = parse_vector(&a.vector, "vector")?;
    let r = (p.quat * v).to_array().map(super::batch::clean);
    let mut fmt = zmij::Buffer::new();
    let nums: Vec<String> = r.iter().map(|x| fmt.format(*x).to_owned()).collect();
    if a.json {
        writeln!(io.out, "{{\"vector\":[{}]}}", nums.join(","))?;
    } else {
        writeln!(io.out, "{}", nums.join(","))?;
    }
    Ok(())
}
