//! The `rotlab` command line (native only).
//!
//! `rotlab` with no arguments opens the desktop app. Subcommands: `convert`, `compose`,
//! `interpolate`, `render`, `scenes` (see `shared/spec/rotations.md`). Exit codes: 0 success; 1 a batch
//! line failed or rendering failed; 2 usage or parse error (message on stderr).
//!
//! Conventions in all output: column vectors, active rotations, Hamilton quaternions with the
//! canonical sign, matrices row-major, angles in degrees (`°`) except `rotvec` (radians).

/// The streaming batch converter behind `convert -` (public for the fuzz target).
pub mod batch;
mod exercises;
mod ops;

use std::io::{self, BufRead, Write};
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};
use glam::DQuat;
use serde::Serialize;

use crate::math::{InterpMethod, OrthoMethod, PathSample, RotationPath, SquadSpline, quat_compose, to_canonical};
use crate::spec::{Form, ParseOptions, ParsedRotation, SpecError, parse_rotation_with};
use batch::{OutForm, Values, clean, clean_deg, clean_quat};

const MAIN_HELP: &str = "\
Conventions: right-handed, column vectors, active rotations (v' = R v = q v q*), Hamilton
quaternions printed with w > 0; matrices row-major; Euler sequences as in scipy
(lowercase = extrinsic, UPPERCASE = intrinsic); degrees except euler-rad and rotvec (radians).

Rotation SPEC forms:
  wxyz:W,X,Y,Z          quaternion, scalar first
  xyzw:X,Y,Z,W          quaternion, scalar last
  euler:SEQ:A,B,C       Euler angles in degrees, e.g. euler:zxy:90,45,45
  euler-rad:SEQ:A,B,C   Euler angles in radians
  axis-angle:X,Y,Z,DEG  axis (any length) and angle in degrees
  rotvec:X,Y,Z          rotation vector, radians
  matrix:M00,…,M22      9 numbers, row-major

Examples:
  rotlab convert euler:zxy:90,45,45
  rotlab convert --json axis-angle:0,0,1,90
  echo 'wxyz:1,0,0,0' | rotlab convert -
  rotlab convert --from euler:xyz --to wxyz --format csv - < angles.csv > quats.csv
  rotlab inverse euler:xyz:10,20,30
  rotlab apply axis-angle:0,0,1,90 1,0,0
  rotlab mean euler:xyz:0,0,10 euler:xyz:0,0,20
  rotlab align '0,1,0;0,0,1' '1,0,0;0,1,0'
  rotlab compose euler:xyz:0,180,0 euler:xyz:0,0,180
  rotlab interpolate --method slerp --samples 5 wxyz:1,0,0,0 axis-angle:0,0,1,90
  rotlab render 'scene=slerp&t=0.5' --out slerp.png
  rotlab exercises
  rotlab exercise show gimbal-lock --seed 7
  rotlab exercise check quat-product --seed 7 axis-angle:0,0,1,90
  rotlab exercise sheet --seed 3 --scenes gimbal,slerp > sheet.md
  rotlab scenes --json

Exit status: 0 ok, 1 a batch line or the render failed, 2 usage or parse error.
With no arguments, rotlab opens the desktop app.";

const CONVERT_HELP: &str = "\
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

const OPS_HELP: &str = "\
Examples:
  rotlab inverse euler:xyz:10,20,30
  rotlab apply axis-angle:0,0,1,90 1,0,0          # prints the rotated vector 0,1,0
  rotlab mean --weights 1,3 euler:xyz:0,0,0 euler:xyz:0,0,90
  printf 'wxyz:1,0,0,0\\nrotvec:0,0,0.1\\n' | rotlab mean -
  rotlab align --json '0,1,0;0,0,1' '1,0,0;0,1,0'  # R with a_i ≈ R b_i, plus rssd

mean: the rotation minimising the weighted sum of squared chordal distances (scipy's
Rotation.mean). align A B: the rotation R minimising Σ w_i |a_i − R b_i|² (scipy's
align_vectors(a, b)); one pair gives the smallest rotation turning b onto a.";

const COMPOSE_HELP: &str = "\
\"Apply A, then B\" is q = B * A (R = R_B R_A). The result prints like `convert`.

Examples:
  rotlab compose euler:xyz:0,180,0 euler:xyz:0,0,180   # y-roll then z-roll = x-roll of 180°
  rotlab compose --json axis-angle:1,0,0,90 axis-angle:0,1,0,90";

const INTERP_HELP: &str = "\
Samples are uniform in t ∈ [0, 1], both ends included; with K keys key i sits at t = i/(K−1),
or at the --times given (then samples are uniform over [T_0, T_last], t in those units).
slerp, nlerp, lerp take two keys (the short way unless --long-way); euler takes two euler:
keys of one SEQ and interpolates the angles as given; squad, spline (the C² rotation spline,
scipy's RotationSpline) and min-accel (least ∫|dω/dt|² dt, natural ends) take ≥ 2 keys.
Each JSON sample: {t, wxyz, angle_from_start_deg, angular_speed_deg_per_t,
angular_accel_deg_per_t2} (+ norm for lerp); rates are exact, not finite differences.

Examples:
  rotlab interpolate --method slerp --samples 5 wxyz:1,0,0,0 axis-angle:0,0,1,90
  rotlab interpolate --method euler --samples 9 euler:xyz:0,0,0 euler:xyz:180,0,0
  rotlab interpolate --method squad --samples 21 --json euler:xyz:0,0,0 euler:xyz:90,0,0 euler:xyz:90,90,0
  rotlab interpolate --method min-accel --samples 11 --times 0,1,3 euler:xyz:0,0,0 euler:xyz:90,0,0 euler:xyz:90,90,0";

const RENDER_HELP: &str = "\
STATE uses the URL-hash grammar (scene=NAME&key=value&…), as in index.html#STATE.

Examples:
  rotlab render 'scene=slerp&from=wxyz:1,0,0,0&to=axis-angle:0,0,1,90&t=0.5' --out slerp.png
  rotlab render 'scene=gimbal&rot=euler:xyz:10,90,20&embed=1' --out gimbal.png --size 800x600";

const EXERCISE_HELP: &str = "\
Exercises: make (reach a target in the scene; answer: its URL-hash state or a rotation), predict
(answer before the animation) and compute (a rotation in any SPEC form, a vector x,y,z, a number,
a choice). The parameters come from --seed (a whole number): the same seed gives every student the
same problem, as the deep link #scene=…&ex=ID&seed=N does on the page.

Examples:
  rotlab exercises --json
  rotlab exercise show euler-where --seed 0          # the lecture's own example, answer key
  rotlab exercise show gimbal-lock --seed 7 --json   # id, scene, kind, answer, question, link, solution, …
  rotlab exercise check quat-product --seed 7 'axis-angle:1,2,3,45'
  rotlab exercise check gimbal-lock --seed 7 'scene=gimbal&seq=xyz&rot=euler:xyz:10,90,5'
  rotlab exercise check euler-where --seed 0 0.5,0.7071,0.5
  rotlab exercise sheet --seed 3 --scenes gimbal,slerp > sheet.md

check exits 0 when correct, 1 when incorrect (it says how far off), 2 when the answer does not
parse (it names the part; that is no attempt) or the id or seed is bad.";

#[derive(Subcommand, Debug)]
enum ExerciseCmd {
    /// Print one exercise at a seed: the question, its deep link, hints and the solution.
    #[command(after_help = EXERCISE_HELP)]
    Show {
        /// The exercise id (rotlab exercises lists them).
        #[arg(value_name = "ID")]
        id: String,
        /// The seed its parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Check an answer: exit 0 correct, 1 incorrect, 2 bad input.
    #[command(after_help = EXERCISE_HELP)]
    Check {
        /// The exercise id.
        #[arg(value_name = "ID")]
        id: String,
        /// The seed its parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// The answer as a student would type it (a spec, x,y,z, a number, a choice or a state).
        #[arg(value_name = "ANSWER", allow_hyphen_values = true)]
        answer: String,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Write a Markdown problem sheet (a deep link per problem), then its answer key.
    #[command(after_help = EXERCISE_HELP)]
    Sheet {
        /// The seed every problem's parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// Only these scenes, comma-separated (default: all).
        #[arg(long, value_name = "A,B,…")]
        scenes: Option<String>,
        /// What the links start with, before `#` (your copy of the page).
        #[arg(long, value_name = "URL", default_value = "index.html")]
        base: String,
    },
}
const SCENES_HELP: &str = "\
The scene registry itself, in lecture order (the order PageDown steps through): the names
`scene=` accepts in a STATE (slerp is the default), each with its title, the lecture slides
it serves and the URL keys the scene reads (besides scene, cam, embed and controls, which
every scene has). Tests and tools read the list from here (web/build.sh writes
dist/scenes.json with --json).

Plain text: one line per scene, `NAME  TITLE  (slides: …; keys: …)`.
JSON: an array of {\"name\", \"title\", \"slides\", \"keys\": [...]}, one object a line.

Examples:
  rotlab scenes
  rotlab scenes --json
  rotlab scenes | cut -d' ' -f1     # the names alone";

#[derive(Parser, Debug)]
#[command(
    name = "rotlab",
    version,
    about = "Representing rotations: convert, compose, interpolate, render, and exercises",
    after_help = MAIN_HELP
)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum OrthoArg {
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
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum FormatArg {
    /// One JSON object per line.
    Jsonl,
    /// A header row, then one row per rotation.
    Csv,
}

/// How a result is printed, shared by every command that prints rotations.
#[derive(Clone, Debug, clap::Args)]
struct OutArgs {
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
enum Style {
    Human,
    Json,
    Csv,
}

/// Parsed [`OutArgs`].
struct Output {
    forms: Vec<OutForm>,
    style: Style,
}

impl OutArgs {
    fn output(&self) -> Result<Output, CliError> {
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

#[derive(Clone, Copy, Debug, ValueEnum)]
enum MethodArg {
    Slerp,
    Nlerp,
    Lerp,
    Euler,
    Squad,
    Spline,
    MinAccel,
}

impl MethodArg {
    fn method(self) -> InterpMethod {
        match self {
            MethodArg::Slerp => InterpMethod::Slerp,
            MethodArg::Nlerp => InterpMethod::Nlerp,
            MethodArg::Lerp => InterpMethod::Lerp,
            MethodArg::Euler => InterpMethod::Euler,
            MethodArg::Squad => InterpMethod::Squad,
            MethodArg::Spline => InterpMethod::Spline,
            MethodArg::MinAccel => InterpMethod::MinAccel,
        }
    }
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// Print every representation of one rotation (`-` reads one SPEC per line: JSON Lines).
    #[command(after_help = CONVERT_HELP)]
    Convert {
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
    },
    /// Print the inverse rotation like `convert`.
    #[command(after_help = OPS_HELP)]
    Inverse {
        /// A rotation spec.
        #[arg(value_name = "SPEC", allow_hyphen_values = true)]
        spec: String,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Rotate a vector: prints R v.
    #[command(after_help = OPS_HELP)]
    Apply {
        /// A rotation spec.
        #[arg(value_name = "SPEC", allow_hyphen_values = true)]
        spec: String,
        /// The vector `x,y,z`.
        #[arg(value_name = "X,Y,Z", allow_hyphen_values = true)]
        vector: String,
        /// Print `{"vector": [x, y, z]}`.
        #[arg(long)]
        json: bool,
    },
    /// The weighted mean rotation (scipy's Rotation.mean), printed like `convert`.
    #[command(after_help = OPS_HELP)]
    Mean {
        /// Rotation specs, or `-` for one per line on stdin.
        #[arg(value_name = "SPEC", required = true, num_args = 1.., allow_hyphen_values = true)]
        specs: Vec<String>,
        /// One non-negative weight per rotation, comma-separated.
        #[arg(long, value_name = "W,W,…", allow_hyphen_values = true)]
        weights: Option<String>,
        #[command(flatten)]
        out: OutArgs,
    },
    /// The rotation R with a_i ≈ R b_i in the least-squares sense (scipy's align_vectors).
    #[command(after_help = OPS_HELP)]
    Align {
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
    },
    /// Apply rotations in the given order and print the result like `convert`.
    #[command(after_help = COMPOSE_HELP)]
    Compose {
        /// Rotation specs, applied first to last.
        #[arg(value_name = "SPEC", required = true, num_args = 1.., allow_hyphen_values = true)]
        specs: Vec<String>,
        /// Print one JSON object instead of the labelled table.
        #[arg(long)]
        json: bool,
        /// Accept a non-orthonormal matrix by repairing it.
        #[arg(long, value_enum, value_name = "METHOD")]
        orthonormalize: Option<OrthoArg>,
    },
    /// Sample an interpolation between key rotations.
    #[command(after_help = INTERP_HELP)]
    Interpolate {
        /// Interpolation method.
        #[arg(long, value_enum)]
        method: MethodArg,
        /// Number of samples (uniform in t ∈ [0, 1], ends included), 1..=1000000.
        #[arg(long, value_name = "N")]
        samples: usize,
        /// Key times, strictly increasing, one per key (default i/(K−1)).
        #[arg(long, value_name = "T,T,…", allow_hyphen_values = true)]
        times: Option<String>,
        /// Slerp/nlerp/lerp: go the long way round (via −q1).
        #[arg(long)]
        long_way: bool,
        /// Print a JSON array of samples.
        #[arg(long)]
        json: bool,
        /// Key rotation specs.
        #[arg(value_name = "KEY", required = true, num_args = 1.., allow_hyphen_values = true)]
        keys: Vec<String>,
    },
    /// Render a URL-hash state offscreen to a PNG, as the page shows it in embed mode.
    #[command(after_help = RENDER_HELP)]
    Render {
        /// URL-hash state, e.g. `scene=slerp&t=0.5`.
        #[arg(value_name = "STATE", allow_hyphen_values = true)]
        state: String,
        /// Output PNG file.
        #[arg(long, value_name = "FILE.png")]
        out: PathBuf,
        /// Image size in physical pixels.
        #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = parse_size)]
        size: (u32, u32),
    },
    /// List the exercises (id, scene, kind, answer, slide, title).
    #[command(after_help = EXERCISE_HELP)]
    Exercises {
        /// Print a JSON array.
        #[arg(long)]
        json: bool,
    },
    /// One exercise: show it with its answer key, check an answer, or write a problem sheet.
    #[command(subcommand)]
    Exercise(ExerciseCmd),
    /// List the scenes in lecture order: name, title, slides and URL keys (the registry).
    #[command(after_help = SCENES_HELP)]
    Scenes {
        /// Print a JSON array of {name, title, slides, keys}.
        #[arg(long)]
        json: bool,
    },
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("expected WxH (e.g. 1280x720), got {s:?}"))?;
    // Exactly the sides rendering accepts, so a bad size is a usage error (exit 2) here.
    let range = crate::render::error::OUTPUT_SIDE;
    let p = |v: &str| -> Result<u32, String> {
        match v.trim().parse::<u32>() {
            Ok(n) if range.contains(&n) => Ok(n),
            _ => Err(format!("size {v:?} must be a whole number of pixels in {}..={}", range.start(), range.end())),
        }
    };
    Ok((p(w)?, p(h)?))
}

/// Runs the CLI on the process arguments; returns the exit code. With no arguments it opens the
/// desktop app ([`crate::native::run_desktop`]).
pub fn main() -> i32 {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    if args.len() <= 1 {
        return crate::native::run_desktop();
    }
    let stdin = io::stdin();
    let stdout = io::stdout();
    let stderr = io::stderr();
    run(args, &mut stdin.lock(), &mut stdout.lock(), &mut stderr.lock())
}

/// Runs the CLI on `args` (including the program name) with the given streams; returns the exit
/// code. Never opens the desktop app (no arguments → help, exit 2).
pub fn run(args: Vec<std::ffi::OsString>, input: &mut dyn BufRead, out: &mut dyn Write, err: &mut dyn Write) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = e.exit_code();
            let text = e.render().to_string();
            if code == 0 {
                let _ = write!(out, "{text}");
            } else {
                let _ = write!(err, "{text}");
            }
            return code;
        }
    };
    let Some(cmd) = cli.cmd else {
        let _ =
            writeln!(err, "error: a subcommand is required (convert, compose, interpolate, render); see rotlab --help");
        return 2;
    };
    let res = match cmd {
        Cmd::Convert { spec, out: o, from, orthonormalize } => {
            let opts = ParseOptions { orthonormalize: orthonormalize.map(OrthoArg::method) };
            cmd_convert(&spec, &o, from.as_deref(), &opts, input, out, err)
        }
        Cmd::Inverse { spec, out: o } => ops::inverse(&spec, &o, out, err),
        Cmd::Apply { spec, vector, json } => ops::apply(&spec, &vector, json, out),
        Cmd::Mean { specs, weights, out: o } => ops::mean(&specs, weights.as_deref(), &o, input, out, err),
        Cmd::Align { a, b, weights, out: o } => ops::align(&a, &b, weights.as_deref(), &o, out, err),
        Cmd::Compose { specs, json, orthonormalize } => {
            let opts = ParseOptions { orthonormalize: orthonormalize.map(OrthoArg::method) };
            cmd_compose(&specs, json, &opts, out, err)
        }
        Cmd::Interpolate { method, samples, times, long_way, json, keys } => {
            cmd_interpolate(method.method(), samples, times.as_deref(), long_way, json, &keys, out, err)
        }
        Cmd::Exercises { json } => exercises::list(json, out),
        Cmd::Exercise(ExerciseCmd::Show { id, seed, json }) => exercises::show(&id, seed, json, out),
        Cmd::Exercise(ExerciseCmd::Check { id, seed, answer, json }) => {
            exercises::check(&id, seed, &answer, json, out, err)
        }
        Cmd::Exercise(ExerciseCmd::Sheet { seed, scenes, base }) => {
            exercises::sheet(seed, scenes.as_deref(), &base, out)
        }
        Cmd::Scenes { json } => cmd_scenes(json, out),
        Cmd::Render { state, out: file, size } => {
            let r = crate::headless::render_state_to_png(&state, &file, size.0, size.1);
            match r {
                Ok(()) => {
                    let _ = writeln!(out, "wrote {} ({}x{})", file.display(), size.0, size.1);
                    Ok(())
                }
                Err(e) => {
                    let _ = writeln!(err, "rotlab render: error: {e}");
                    return if e.is_usage() { 2 } else { 1 };
                }
            }
        }
    };
    match res {
        Ok(()) => 0,
        Err(CliError::Usage(m)) => {
            let _ = writeln!(err, "rotlab: error: {m}");
            2
        }
        Err(CliError::Failed(code)) => code,
        Err(CliError::Io(e)) => {
            if e.kind() != io::ErrorKind::BrokenPipe {
                let _ = writeln!(err, "rotlab: error: writing output: {e}");
            }
            1
        }
    }
}

enum CliError {
    Usage(String),
    Io(io::Error),
    /// A batch ran and reported its own errors; exit with this code.
    Failed(i32),
}

impl From<io::Error> for CliError {
    fn from(e: io::Error) -> Self {
        CliError::Io(e)
    }
}

impl From<SpecError> for CliError {
    fn from(e: SpecError) -> Self {
        CliError::Usage(e.to_string())
    }
}

// ---------------------------------------------------------------- output

fn to_json_line<T: Serialize>(v: &T) -> String {
    // Serializing plain structs of finite f64s, strings and bools cannot fail; fall back to an
    // error object rather than panicking if it ever did.
    serde_json::to_string(v).unwrap_or_else(|e| format!("{{\"error\": {:?}}}", e.to_string()))
}

// ---------------------------------------------------------------- human output

/// Fixed-width number with `decimals` places; never prints `-0.000…`.
fn fx(x: f64, width: usize, decimals: usize) -> String {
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
fn print_result(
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

fn cmd_convert(
    spec: &str,
    o: &OutArgs,
    from: Option<&str>,
    opts: &ParseOptions,
    input: &mut dyn BufRead,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let output = o.output()?;
    let from = from.map(|f| Form::from_name(f).map_err(|e| CliError::Usage(format!("--from: {e}")))).transpose()?;
    if spec == "-" {
        let format = if output.style == Style::Csv { batch::Format::Csv } else { batch::Format::Jsonl };
        let b = batch::Batch { from, to: output.forms, format, opts: *opts };
        return match batch::run(&b, input, out, err) {
            0 => Ok(()),
            code => Err(CliError::Failed(code)),
        };
    }
    let p = match from {
        Some(form) => batch::parse_row(spec, form, opts)?,
        None => parse_rotation_with(spec, opts)?,
    };
    print_result(spec, p.quat, &p.warnings, &output, &[], out, err)
}

fn parse_all(specs: &[String], opts: &ParseOptions) -> Result<Vec<ParsedRotation>, CliError> {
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

/// One scene as `rotlab scenes --json` prints it.
#[derive(Serialize)]
struct SceneJson {
    name: &'static str,
    title: &'static str,
    slides: &'static str,
    keys: Vec<&'static str>,
}

/// `rotlab scenes [--json]`: the registry, in lecture order.
fn cmd_scenes(json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let scenes: Vec<SceneJson> = crate::scenes::REGISTRY
        .iter()
        .map(|e| SceneJson { name: e.info.name, title: e.info.title, slides: e.info.slides, keys: (e.info.keys)() })
        .collect();
    if json {
        let lines: Vec<String> = scenes.iter().map(to_json_line).collect();
        writeln!(out, "[\n{}\n]", lines.join(",\n"))?;
    } else {
        let width = scenes.iter().map(|s| s.name.len()).max().unwrap_or(0);
        for s in &scenes {
            let keys = if s.keys.is_empty() { "none".to_owned() } else { s.keys.join(", ") };
            writeln!(out, "{:<width$}  {}  (slides: {}; keys: {keys})", s.name, s.title, s.slides)?;
        }
    }
    Ok(())
}

fn cmd_compose(
    specs: &[String],
    json: bool,
    opts: &ParseOptions,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let parsed = parse_all(specs, opts)?;
    let mut q = DQuat::IDENTITY;
    let mut warnings = Vec::new();
    for (i, p) in parsed.iter().enumerate() {
        q = quat_compose(q, p.quat);
        for w in &p.warnings {
            warnings.push(format!("spec {}: {w}", i + 1));
        }
    }
    let o = Output { forms: batch::all_forms(), style: if json { Style::Json } else { Style::Human } };
    print_result(&specs.join(";"), q, &warnings, &o, &[], out, err)
}

#[derive(Serialize)]
struct SampleJson {
    t: f64,
    wxyz: [f64; 4],
    angle_from_start_deg: f64,
    angular_speed_deg_per_t: f64,
    angular_accel_deg_per_t2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    norm: Option<f64>,
}

/// `--times T,T,…`: finite numbers (checked for order and count by the path).
fn parse_times(text: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|p| {
            let p = p.trim();
            p.parse::<f64>()
                .ok()
                .filter(|t| t.is_finite())
                .ok_or_else(|| CliError::Usage(format!("--times: '{p}' is not a finite number")))
        })
        .collect()
}

#[allow(clippy::too_many_arguments)] // one per CLI option
fn cmd_interpolate(
    method: InterpMethod,
    samples: usize,
    times: Option<&str>,
    long_way: bool,
    json: bool,
    keys: &[String],
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    if !(1..=1_000_000).contains(&samples) {
        return Err(CliError::Usage(format!("--samples {samples}: must be in 1..=1000000")));
    }
    let parsed = parse_all(keys, &ParseOptions::default())?;
    for (i, p) in parsed.iter().enumerate() {
        for w in &p.warnings {
            let _ = writeln!(err, "warning: key {}: {w}", i + 1);
        }
    }
    let times = times.map(parse_times).transpose()?;
    let path = interpolation_path(method, &parsed, long_way)?;
    let path = match &times {
        Some(ts) => path.with_times(ts).map_err(|e| CliError::Usage(format!("--times: {e}")))?,
        None => path,
    };
    let rows: Vec<SampleJson> = path.samples(samples).iter().map(sample_json).collect();
    if json {
        writeln!(out, "{}", to_json_line(&rows))?;
        return Ok(());
    }
    let at = if times.is_some() { "key i at T_i (--times)" } else { "key i at t = i/(K-1)" };
    let way = way_note(method, long_way);
    writeln!(out, "method {}{way}, {} keys, {samples} samples; {at}", method.name(), parsed.len())?;
    write_sample_table(out, method == InterpMethod::Lerp, &rows)
}

/// The path `interpolate` samples: the K-key methods through every key, the two-key ones
/// between exactly two (Euler's from two keys written as Euler angles of one sequence).
fn interpolation_path(
    method: InterpMethod,
    parsed: &[ParsedRotation],
    long_way: bool,
) -> Result<RotationPath, CliError> {
    let usage = |m: String| CliError::Usage(m);
    let qs: Vec<DQuat> = parsed.iter().map(|p| p.quat).collect();
    let bad = |e: crate::math::SplineError| usage(format!("{}: {e}", method.name()));
    let two_keys = || match parsed {
        [a, b] => Ok((a, b)),
        _ => Err(usage(format!("{} takes exactly 2 keys, got {}", method.name(), parsed.len()))),
    };
    let at_least_two = || match parsed.len() {
        0 | 1 => Err(usage(format!("{} needs at least 2 keys, got {}", method.name(), parsed.len()))),
        _ => Ok(()),
    };
    match method {
        InterpMethod::Squad => {
            at_least_two()?;
            SquadSpline::new(&qs).map(RotationPath::Squad).ok_or_else(|| usage("squad: invalid keys".to_owned()))
        }
        InterpMethod::Spline => {
            at_least_two()?;
            crate::math::RotationSpline::uniform(&qs).map(RotationPath::Spline).map_err(bad)
        }
        InterpMethod::MinAccel => {
            at_least_two()?;
            crate::math::MinAccelSpline::uniform(&qs).map(RotationPath::MinAccel).map_err(bad)
        }
        InterpMethod::Euler => {
            let (k0, k1) = two_keys()?;
            let (Some((s0, a)), Some((s1, b))) = (k0.euler(), k1.euler()) else {
                return Err(usage("euler interpolation needs two euler: (or euler-rad:) keys".to_owned()));
            };
            if s0 != s1 {
                return Err(usage(format!(
                    "euler interpolation needs keys of one sequence, got {} and {}",
                    s0.name(),
                    s1.name()
                )));
            }
            Ok(RotationPath::Euler { seq: s0, a, b })
        }
        InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp => {
            let (k0, k1) = two_keys()?;
            RotationPath::from_two(method, k0.quat, k1.quat, long_way).ok_or_else(|| usage("invalid keys".to_owned()))
        }
    }
}

/// One output row: the raw chord (lerp) keeps its length; every other path is unit.
fn sample_json(s: &PathSample) -> SampleJson {
    let q = match s.norm {
        Some(_) => to_canonical(DQuat::from_xyzw(clean(s.quat.x), clean(s.quat.y), clean(s.quat.z), clean(s.quat.w))),
        None => clean_quat(s.quat),
    };
    SampleJson {
        t: s.t,
        wxyz: [q.w, q.x, q.y, q.z].map(clean),
        angle_from_start_deg: clean_deg(s.angle_from_start.to_degrees()),
        angular_speed_deg_per_t: clean_deg(s.angular_speed.to_degrees()),
        angular_accel_deg_per_t2: clean_deg(s.angular_accel.to_degrees()),
        norm: s.norm.map(clean),
    }
}

/// " (short way)" / " (long way)" for the two-key chord methods, where the way is a choice.
fn way_note(method: InterpMethod, long_way: bool) -> &'static str {
    match method {
        InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp if long_way => " (long way)",
        InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp => " (short way)",
        InterpMethod::Euler | InterpMethod::Squad | InterpMethod::Spline | InterpMethod::MinAccel => "",
    }
}

/// The human table: t, w x y z, angle from the start, speed, acceleration (and the chord's norm).
fn write_sample_table(out: &mut dyn Write, with_norm: bool, rows: &[SampleJson]) -> Result<(), CliError> {
    writeln!(
        out,
        "{:>8}  {:>10} {:>10} {:>10} {:>10}  {:>16}  {:>16}  {:>16}{}",
        "t",
        "w",
        "x",
        "y",
        "z",
        "from start (°)",
        "speed (°/t)",
        "accel (°/t²)",
        if with_norm { "        norm" } else { "" }
    )?;
    for r in rows {
        write!(
            out,
            "{}  {} {} {} {}  {}  {}  {}",
            fx(r.t, 8, 4),
            fx(r.wxyz[0], 10, 6),
            fx(r.wxyz[1], 10, 6),
            fx(r.wxyz[2], 10, 6),
            fx(r.wxyz[3], 10, 6),
            fx(r.angle_from_start_deg, 16, 6),
            fx(r.angular_speed_deg_per_t, 16, 6),
            fx(r.angular_accel_deg_per_t2, 16, 6),
        )?;
        if let Some(n) = r.norm {
            write!(out, "  {}", fx(n, 10, 6))?;
        }
        writeln!(out)?;
    }
    Ok(())
}
