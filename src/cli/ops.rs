//! The everyday operations beside `convert`: `inverse`, `apply`, `mean`, `align` (scipy's
//! `inv`, `apply`, `mean`, `align_vectors`). The math lives in `crate::math`; this file only
//! reads arguments and prints results the way `convert` does.

use std::io::{BufRead, Write};

use glam::DVec3;

use super::{CliError, OutArgs, parse_all, print_result};
use crate::math::{align_vectors, quat_mean};
use crate::spec::{ParseOptions, excerpt, parse_number_lazy, parse_rotation_with};

/// Longest list of rotations `mean -` reads from stdin (each is 32 bytes: 32 MB at most).
const MAX_MEAN_INPUTS: usize = 1 << 20;

/// Parses `W,W,…` (non-negative finite numbers).
fn parse_weights(s: &str) -> Result<Vec<f64>, CliError> {
    s.split(',')
        .enumerate()
        .map(|(i, f)| parse_number_lazy(f, || format!("--weights field {}", i + 1)).map_err(CliError::from))
        .collect()
}

/// Parses `x,y,z` (three finite numbers); `what` names it in errors.
fn parse_vector(s: &str, what: &str) -> Result<DVec3, CliError> {
    let f: Vec<&str> = s.split(',').collect();
    if f.len() != 3 {
        return Err(CliError::Usage(format!("{what} {}: expected x,y,z (3 numbers), got {}", excerpt(s), f.len())));
    }
    let mut v = [0.0; 3];
    for (k, x) in f.iter().enumerate() {
        v[k] = parse_number_lazy(x, || format!("{what} component {}", k + 1))?;
    }
    Ok(DVec3::from_array(v))
}

/// Parses a vector list `x,y,z;x,y,z;…` (empty pieces skipped).
fn parse_vectors(s: &str, name: char) -> Result<Vec<DVec3>, CliError> {
    s.split(';')
        .filter(|p| !p.trim().is_empty())
        .enumerate()
        .map(|(i, p)| parse_vector(p, &format!("{name} vector {}", i + 1)))
        .collect()
}

/// `rotlab inverse SPEC`.
pub(super) fn inverse(spec: &str, o: &OutArgs, out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    let output = o.output()?;
    let p = parse_rotation_with(spec, &ParseOptions::default())?;
    print_result(spec, p.quat.conjugate(), &p.warnings, &output, &[], out, err)
}

/// `rotlab apply SPEC X,Y,Z`: the rotated vector `R v`.
pub(super) fn apply(spec: &str, vector: &str, json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let p = parse_rotation_with(spec, &ParseOptions::default())?;
    let v = parse_vector(vector, "vector")?;
    let r = (p.quat * v).to_array().map(super::clean);
    let mut fmt = zmij::Buffer::new();
    let nums: Vec<String> = r.iter().map(|x| fmt.format(*x).to_owned()).collect();
    if json {
        writeln!(out, "{{\"vector\":[{}]}}", nums.join(","))?;
    } else {
        writeln!(out, "{}", nums.join(","))?;
    }
    Ok(())
}

/// `rotlab mean [--weights …] SPEC SPEC …` (or `-`: one SPEC per line on stdin).
pub(super) fn mean(
    specs: &[String],
    weights: Option<&str>,
    o: &OutArgs,
    input: &mut dyn BufRead,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let output = o.output()?;
    let mut quats = Vec::new();
    let mut warnings = Vec::new();
    if specs.len() == 1 && specs[0] == "-" {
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
    } else {
        for (i, p) in parse_all(specs, &ParseOptions::default())?.into_iter().enumerate() {
            warnings.extend(p.warnings.iter().map(|w| format!("spec {}: {w}", i + 1)));
            quats.push(p.quat);
        }
    }
    let w = weights.map(parse_weights).transpose()?;
    let q = quat_mean(&quats, w.as_deref()).map_err(|e| CliError::Usage(format!("mean: {e}")))?;
    let input_name = if specs.len() == 1 && specs[0] == "-" { "-".to_owned() } else { specs.join(";") };
    print_result(&input_name, q, &warnings, &output, &[], out, err)
}

/// `rotlab align [--weights …] A B`: R with `aᵢ ≈ R bᵢ`, printed like `convert` plus `rssd`.
pub(super) fn align(
    a: &str,
    b: &str,
    weights: Option<&str>,
    o: &OutArgs,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let output = o.output()?;
    let av = parse_vectors(a, 'A')?;
    let bv = parse_vectors(b, 'B')?;
    let w = weights.map(parse_weights).transpose()?;
    let al = align_vectors(&av, &bv, w.as_deref()).map_err(|e| CliError::Usage(format!("align: {e}")))?;
    let mut fmt = zmij::Buffer::new();
    let rssd = fmt.format(al.rssd).to_owned();
    print_result(&format!("{a} | {b}"), al.quat, &al.warnings, &output, &[("rssd", rssd)], out, err)
}
