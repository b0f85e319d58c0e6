//! What several verbs share: the output options (`--json`, `--format`, `--to`), the matrix
//! repair option, and the parsers of rotation lists, weights and vectors.

use clap::ValueEnum;
use glam::DVec3;

use super::CliError;
use super::batch::{self, OutForm};
use crate::math::OrthoMethod;
use crate::spec::{ParseOptions, ParsedRotation, excerpt, parse_number_lazy, parse_rotation_with};

/// The `after_help` of `inverse`, `apply`, `mean` and `align` (one text: they are one family).
pub(super) const OPS_HELP: &str = "\
Examples:
  rotlab inverse euler:xyz:10,20,30
  rotlab apply axis-angle:0,0,1,90 1,0,0          # prints the rotated vector 0,1,0
  rotlab mean --weights 1,3 euler:xyz:0,0,0 euler:xyz:0,0,90
  printf 'wxyz:1,0,0,0\\nrotvec:0,0,0.1\\n' | rotlab mean -
  rotlab align --json '0,1,0;0,0,1' '1,0,0;0,1,0'  # R with a_i ≈ R b_i, plus rssd

mean: the rotation minimising the weighted sum of squared chordal distances (scipy's
Rotation.mean). align A B: the rotation R minimising Σ w_i |a_i − R b_i|² (scipy's
align_vectors(a, b)); one pair gives the smallest rotation turning b onto a.";

#[derive(Clone, Copy, Debug, ValueEnum)]
pub(super) enum OrthoArg {
    /// Polar decomposition (closest orthogonal matrix).
    Polar,
    /// Gram–Schmidt on the columns, in order.
    GramSchmidt,
}

impl OrthoArg {
    fn method(self) -> OrthoMethod {
        match self {
            OrthoArg::Polar => OrthoMethod::Polar,
            OrthoArg::GramSchmidt => OrthoMethod::GramSchmidtColumns,
        }
    }

    /// The parse options `--orthonormalize METHOD` asks for.
    pub(super) fn options(arg: Option<OrthoArg>) -> ParseOptions {
        ParseOptions { orthonormalize: arg.map(OrthoArg::method) }
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub(super) enum FormatArg {
    /// One JSON object per line.
    Jsonl,
    /// A header row, then one row per rotation.
    Csv,
}

/// How a result is printed, shared by every command that prints rotations.
#[derive(Clone, Debug, clap::Args)]
pub(super) struct OutArgs {
    /// Print JSON (one object; JSON Lines in a batch) instead of the labelled table.
    #[arg(long)]
    json: bool,
    /// Output format (jsonl = --json).
    #[arg(long, value_enum, value_name = "FORMAT")]
    format: Option<FormatArg>,
    /// Only these forms, comma-separated: wxyz,xyzw,matrix,axis-angle,rotvec,euler:SEQ,euler-rad:SEQ.
    #[arg(long, value_name = "FORMS")]
    to: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Style {
    Human,
    Json,
    Csv,
}

/// Parsed [`OutArgs`].
pub(super) struct Output {
    pub(super) forms: Vec<OutForm>,
    pub(super) style: Style,
}

impl OutArgs {
    pub(super) fn output(&self) -> Result<Output, CliError> {
        let forms = match &self.to {
            Some(t) => batch::parse_to(t).map_err(CliError::Usage)?,
            None => batch::all_forms(),
        };
        let style = match (self.json, self.format) {
            (true, Some(FormatArg::Csv)) => return Err(CliError::Usage("--json and --format csv disagree".to_owned())),
            (_, Some(FormatArg::Csv)) => Style::Csv,
            (true, _) | (_, Some(FormatArg::Jsonl)) => Style::Json,
            _ => Style::Human,
        };
        Ok(Output { forms, style })
    }
}

/// Parses every spec; with more than one, an error says which (`spec 2 of 3: …`).
pub(super) fn parse_all(specs: &[String], opts: &ParseOptions) -> Result<Vec<ParsedRotation>, CliError> {
    specs
        .iter()
        .enumerate()
        .map(|(i, s)| {
            parse_rotation_with(s, opts).map_err(|e| {
                CliError::Usage(if specs.len() > 1 {
                    format!("spec {} of {}: {e}", i + 1, specs.len())
                } else {
                    e.to_string()
                })
            })
        })
        .collect()
}

/// Parses `W,W,…` (non-negative finite numbers).
pub(super) fn parse_weights(s: &str) -> Result<Vec<f64>, CliError> {
    s.split(',')
        .enumerate()
        .map(|(i, f)| parse_number_lazy(f, || format!("--weights field {}", i + 1)).map_err(CliError::from))
        .collect()
}

/// Parses `x,y,z` (three finite numbers); `what` names it in errors.
pub(super) fn parse_vector(s: &str, what: &str) -> Result<DVec3, CliError> {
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
