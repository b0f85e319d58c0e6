//! The `rotlab` command line (native only): this file is the dispatcher, each verb its own file.
//!
//! `rotlab` with no arguments opens the desktop app. The verbs, their help and the verb list
//! of `rotlab --help` all come from clap, from [`Command`] and each verb's `Args`; docs/cli.md
//! carries the same help (`rotlab scenes --write-docs`). Exit codes: 0 success; 1 a batch line
//! failed, rendering failed or a check found something; 2 usage or parse error (message on
//! stderr).
//!
//! Adding a verb is one file plus one enum variant:
//! 1. `src/cli/VERB.rs` with `pub(super) const HELP` (its examples, clap's `after_help`), a
//!    `#[derive(clap::Args)] pub(super) struct Args` (or a `clap::Subcommand` enum for a verb
//!    with sub-verbs, as `exercise` has) and `pub(super) fn run(args, io: Io) -> Result<(),
//!    CliError>`. Bad input is a `CliError::Usage` (exit 2); a verb that reports its own
//!    failures returns `CliError::Failed(code)`.
//! 2. A `mod VERB;` line and a variant of [`Command`] (its doc comment is the one-line about in
//!    `rotlab --help`), and its arm in [`dispatch`].
//!
//! Then `rotlab scenes --write-docs` adds its usage block to docs/cli.md.
//!
//! Conventions in all output: column vectors, active rotations, Hamilton quaternions with the
//! canonical sign, matrices row-major, angles in degrees (`°`) except `rotvec` (radians).

mod align;
mod apply;
mod args;
/// The streaming batch converter behind `convert -` (public for the fuzz target).
pub mod batch;
mod compose;
mod convert;
mod deck;
/// The generated documentation (`rotlab scenes --write-docs` / `--check-docs`).
pub mod docs;
mod exercises;
mod interpolate;
mod inverse;
mod mean;
mod output;
pub mod posters;
mod render;
mod scenes;

use std::io::{self, BufRead, Write};

use clap::{CommandFactory, Parser, Subcommand};

use crate::spec::SpecError;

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

#[derive(Parser, Debug)]
#[command(
    name = "rotlab",
    version,
    about = "Representing rotations: convert, compose, interpolate, render, and exercises",
    after_help = MAIN_HELP
)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Command>,
}

/// The verbs, in the order `rotlab --help` lists them.
#[derive(Subcommand, Debug)]
enum Command {
    /// Print every representation of one rotation (`-` reads one SPEC per line: JSON Lines).
    #[command(after_help = convert::HELP)]
    Convert(convert::Args),
    /// Print the inverse rotation like `convert`.
    #[command(after_help = inverse::HELP)]
    Inverse(inverse::Args),
    /// Rotate a vector: prints R v.
    #[command(after_help = apply::HELP)]
    Apply(apply::Args),
    /// The weighted mean rotation (scipy's Rotation.mean), printed like `convert`.
    #[command(after_help = mean::HELP)]
    Mean(mean::Args),
    /// The rotation R with a_i ≈ R b_i in the least-squares sense (scipy's align_vectors).
    #[command(after_help = align::HELP)]
    Align(align::Args),
    /// Apply rotations in the given order and print the result like `convert`.
    #[command(after_help = compose::HELP)]
    Compose(compose::Args),
    /// Sample an interpolation between key rotations.
    #[command(after_help = interpolate::HELP)]
    Interpolate(interpolate::Args),
    /// Render a URL-hash state offscreen to a PNG, as the page shows it in embed mode.
    #[command(after_help = render::HELP)]
    Render(render::Args),
    /// Render the posters a course page shows before an embed's first frame (web/figure.js).
    #[command(after_help = posters::HELP)]
    Posters(posters::Args),
    /// List the exercises (id, scene, kind, answer, slide, title).
    #[command(after_help = exercises::HELP)]
    Exercises(exercises::ListArgs),
    /// One exercise: show it with its answer key, check an answer, or write a problem sheet.
    #[command(subcommand)]
    Exercise(exercises::ExerciseCmd),
    /// List the scenes in lecture order: name, title, slides and URL keys (the registry).
    #[command(after_help = scenes::HELP)]
    Scenes(scenes::Args),
    /// Decks, a lecturer's own sequence of views: check, link, render, export, the built-in one.
    #[command(subcommand)]
    Deck(deck::Cmd),
}

/// The streams a verb reads and writes.
struct Io<'a> {
    input: &'a mut dyn BufRead,
    out: &'a mut dyn Write,
    err: &'a mut dyn Write,
}

fn dispatch(cmd: Command, io: Io<'_>) -> Result<(), CliError> {
    match cmd {
        Command::Convert(a) => convert::run(a, io),
        Command::Inverse(a) => inverse::run(a, io),
        Command::Apply(a) => apply::run(a, io),
        Command::Mean(a) => mean::run(a, io),
        Command::Align(a) => align::run(a, io),
        Command::Compose(a) => compose::run(a, io),
        Command::Interpolate(a) => interpolate::run(a, io),
        Command::Render(a) => render::run(a, io),
        Command::Posters(a) => posters::run(a, io),
        Command::Exercises(a) => exercises::run_list(a, io),
        Command::Exercise(c) => exercises::run(c, io),
        Command::Scenes(a) => scenes::run(a, io),
        Command::Deck(c) => deck::run(c, io),
    }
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
/// code. Never opens the desktop app (no verb → the generated help on stderr, exit 2).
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
        let _ = write!(err, "error: a subcommand is required\n\n{}", Cli::command().render_help());
        return 2;
    };
    exit_code(dispatch(cmd, Io { input, out, err: &mut *err }), err)
}

/// The exit code of a verb's result, its error (if any) written to `err`.
fn exit_code(res: Result<(), CliError>, err: &mut dyn Write) -> i32 {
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

/// Why a verb did not succeed.
enum CliError {
    /// Bad input: the message, exit 2.
    Usage(String),
    /// Writing the output failed (exit 1; a closed pipe silently).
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
