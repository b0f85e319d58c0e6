//! The `rotlab` command line (native only).
//!
//! `rotlab` with no arguments opens the desktop app. Subcommands: `convert`, `compose`,
//! `interpolate`, `render` (see `shared/spec/rotations.md`). Exit codes: 0 success; 1 a batch
//! line failed or rendering failed; 2 usage or parse error (message on stderr).
//!
//! Conventions in all output: column vectors, active rotations, Hamilton quaternions with the
//! canonical sign, matrices row-major, angles in degrees (`°`) except `rotvec` (radians).

use std::io::{self, BufRead, Write};
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};
use glam::DQuat;
use serde::Serialize;
use serde::ser::SerializeMap;

use crate::math::{
    EulerSeq, InterpMethod, OrthoMethod, RotationPath, SquadSpline, axis_angle_from_quat, euler_from_quat,
    matrix_from_quat, quat_compose, quat_normalize, rotvec_from_quat, sample_ts, to_canonical, to_rows,
};
use crate::spec::{ParseOptions, ParsedRotation, SpecError, parse_rotation_with};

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
  rotlab compose euler:xyz:0,180,0 euler:xyz:0,0,180
  rotlab interpolate --method slerp --samples 5 wxyz:1,0,0,0 axis-angle:0,0,1,90
  rotlab render 'scene=slerp&t=0.5' --out slerp.png

Exit status: 0 ok, 1 a batch line or the render failed, 2 usage or parse error.
With no arguments, rotlab opens the desktop app.";

const CONVERT_HELP: &str = "\
Examples:
  rotlab convert euler:zxy:90,45,45
  rotlab convert --json 'wxyz:0.5, 0.5, 0.5, 0.5'
  rotlab convert --orthonormalize polar matrix:1,0.01,0,0,1,0,0,0,1
  printf 'euler:XYZ:90,90,0\\nbad\\n' | rotlab convert -     # JSON Lines; exit 1 (a line failed)

JSON keys: input, wxyz, xyzw, matrix (rows), axis_angle {axis, angle_deg}, rotvec (rad),
euler (all 24 sequences: {angles_deg, gimbal_lock}), warnings.";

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

#[derive(Parser, Debug)]
#[command(
    name = "rotlab",
    version,
    about = "Representing rotations: convert, compose, interpolate and render",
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
        /// A rotation spec, or `-` for one spec per line on stdin.
        #[arg(value_name = "SPEC", allow_hyphen_values = true)]
        spec: String,
        /// Print one JSON object instead of the labelled table.
        #[arg(long)]
        json: bool,
        /// Accept a non-orthonormal matrix by repairing it.
        #[arg(long, value_enum, value_name = "METHOD")]
        orthonormalize: Option<OrthoArg>,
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
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("expected WxH (e.g. 1280x720), got {s:?}"))?;
    let p = |v: &str| -> Result<u32, String> {
        match v.trim().parse::<u32>() {
            Ok(n) if (1..=16384).contains(&n) => Ok(n),
            _ => Err(format!("size {v:?} must be a whole number of pixels in 1..=16384")),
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
        Cmd::Convert { spec, json, orthonormalize } => {
            let opts = ParseOptions { orthonormalize: orthonormalize.map(OrthoArg::method) };
            if spec == "-" {
                return convert_batch(input, out, err, &opts);
            }
            cmd_convert(&spec, json, &opts, out, err)
        }
        Cmd::Compose { specs, json, orthonormalize } => {
            let opts = ParseOptions { orthonormalize: orthonormalize.map(OrthoArg::method) };
            cmd_compose(&specs, json, &opts, out, err)
        }
        Cmd::Interpolate { method, samples, times, long_way, json, keys } => {
            cmd_interpolate(method.method(), samples, times.as_deref(), long_way, json, &keys, out, err)
        }
        Cmd::Render { state, out: file, size } => {
            let r = crate::headless::render_state_to_png(&state, &file, size.0, size.1);
            match r {
                Ok(()) => {
                    let _ = writeln!(out, "wrote {} ({}x{})", file.display(), size.0, size.1);
                    Ok(())
                }
                Err(e) => {
                    let _ = writeln!(err, "rotlab render: error: {e}");
                    return 1;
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

// ---------------------------------------------------------------- JSON output

/// Cleans float noise for output: `|x| < eps` → 0 and never `-0`.
fn clean_eps(x: f64, eps: f64) -> f64 {
    if x.abs() < eps { 0.0 } else { x + 0.0 }
}

fn clean(x: f64) -> f64 {
    clean_eps(x, 1e-15)
}

fn clean_deg(x: f64) -> f64 {
    clean_eps(x, 1e-12)
}

#[derive(Serialize)]
struct AxisAngleJson {
    axis: [f64; 3],
    angle_deg: f64,
}

#[derive(Serialize)]
struct EulerJson {
    angles_deg: [f64; 3],
    gimbal_lock: bool,
}

struct EulerMap(Vec<(&'static str, EulerJson)>);

impl Serialize for EulerMap {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

#[derive(Serialize)]
struct ConvertJson {
    input: String,
    wxyz: [f64; 4],
    xyzw: [f64; 4],
    matrix: [[f64; 3]; 3],
    axis_angle: AxisAngleJson,
    rotvec: [f64; 3],
    euler: EulerMap,
    warnings: Vec<String>,
}

#[derive(Serialize)]
struct ErrorJson<'a> {
    input: &'a str,
    error: String,
}

/// Unit quaternion with float noise cleaned, then the canonical sign (so a `w` of 1e-17 does not
/// decide the sign).
fn clean_quat(q: DQuat) -> DQuat {
    let q = quat_normalize(q).unwrap_or(DQuat::IDENTITY);
    to_canonical(DQuat::from_xyzw(clean(q.x), clean(q.y), clean(q.z), clean(q.w)))
}

fn convert_json(input: String, q: DQuat, warnings: Vec<String>) -> ConvertJson {
    let q = clean_quat(q);
    let rows = to_rows(matrix_from_quat(q));
    let aa = axis_angle_from_quat(q);
    let rv = rotvec_from_quat(q);
    let euler = EulerSeq::ALL
        .iter()
        .map(|&seq| {
            let e = euler_from_quat(seq, q);
            (
                seq.name(),
                EulerJson { angles_deg: e.angles.map(|a| clean_deg(a.to_degrees())), gimbal_lock: e.gimbal_lock },
            )
        })
        .collect();
    ConvertJson {
        input,
        wxyz: [q.w, q.x, q.y, q.z].map(clean),
        xyzw: [q.x, q.y, q.z, q.w].map(clean),
        matrix: rows.map(|r| r.map(clean)),
        axis_angle: AxisAngleJson { axis: aa.axis.to_array().map(clean), angle_deg: clean_deg(aa.angle.to_degrees()) },
        rotvec: rv.to_array().map(clean),
        euler: EulerMap(euler),
        warnings,
    }
}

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

fn write_human(out: &mut dyn Write, input: &str, j: &ConvertJson) -> io::Result<()> {
    writeln!(out, "input        {input}")?;
    writeln!(out, "quaternion   wxyz {}", vec_str(&j.wxyz, 10, 6))?;
    writeln!(out, "             xyzw {}", vec_str(&j.xyzw, 10, 6))?;
    writeln!(out, "matrix       {}   (row-major, column vectors: v' = R v)", vec_str(&j.matrix[0], 10, 6))?;
    writeln!(out, "             {}", vec_str(&j.matrix[1], 10, 6))?;
    writeln!(out, "             {}", vec_str(&j.matrix[2], 10, 6))?;
    writeln!(
        out,
        "axis-angle   axis {}   angle {}°",
        vec_str(&j.axis_angle.axis, 10, 6),
        fx(j.axis_angle.angle_deg, 0, 6)
    )?;
    let rv = glam::DVec3::from_array(j.rotvec).length();
    writeln!(out, "rotvec       {} rad   (|r| = {} rad)", vec_str(&j.rotvec, 10, 6), fx(rv, 0, 6))?;
    writeln!(out, "euler        degrees; lowercase = extrinsic (fixed axes), UPPERCASE = intrinsic (moving axes)")?;
    for (k, e) in &j.euler.0 {
        writeln!(
            out,
            "  {k}        {}°  {}°  {}°{}",
            fx(e.angles_deg[0], 11, 6),
            fx(e.angles_deg[1], 11, 6),
            fx(e.angles_deg[2], 11, 6),
            if e.gimbal_lock { "   gimbal lock (third angle set to 0)" } else { "" }
        )?;
    }
    Ok(())
}

fn print_result(
    input: String,
    q: DQuat,
    warnings: Vec<String>,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let j = convert_json(input.clone(), q, warnings);
    if json {
        writeln!(out, "{}", to_json_line(&j))?;
    } else {
        for w in &j.warnings {
            let _ = writeln!(err, "warning: {w}");
        }
        write_human(out, &input, &j)?;
    }
    Ok(())
}

fn cmd_convert(
    spec: &str,
    json: bool,
    opts: &ParseOptions,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let p = parse_rotation_with(spec, opts)?;
    print_result(spec.to_owned(), p.quat, p.warnings, json, out, err)
}

fn convert_batch(input: &mut dyn BufRead, out: &mut dyn Write, err: &mut dyn Write, opts: &ParseOptions) -> i32 {
    let mut failed = false;
    let mut buf = Vec::new();
    loop {
        buf.clear();
        match input.read_until(b'\n', &mut buf) {
            Ok(0) => break,
            Ok(_) => {}
            Err(e) => {
                let _ = writeln!(err, "rotlab: error: reading stdin: {e}");
                return 1;
            }
        }
        let line = String::from_utf8_lossy(&buf);
        let line = line.trim_end_matches(['\n', '\r']);
        if line.trim().is_empty() {
            continue;
        }
        let text = match parse_rotation_with(line, opts) {
            Ok(p) => to_json_line(&convert_json(line.to_owned(), p.quat, p.warnings)),
            Err(e) => {
                failed = true;
                to_json_line(&ErrorJson { input: line, error: e.to_string() })
            }
        };
        if writeln!(out, "{text}").is_err() {
            return 1;
        }
    }
    let _ = out.flush();
    i32::from(failed)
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
    print_result(specs.join(";"), q, warnings, json, out, err)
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
    let many = matches!(method, InterpMethod::Squad | InterpMethod::Spline | InterpMethod::MinAccel);
    if many && parsed.len() < 2 {
        return Err(CliError::Usage(format!("{} needs at least 2 keys, got {}", method.name(), parsed.len())));
    }
    let qs: Vec<DQuat> = parsed.iter().map(|p| p.quat).collect();
    let bad = |e: crate::math::SplineError| CliError::Usage(format!("{}: {e}", method.name()));
    let path = match method {
        InterpMethod::Squad => {
            RotationPath::Squad(SquadSpline::new(&qs).ok_or_else(|| CliError::Usage("squad: invalid keys".to_owned()))?)
        }
        InterpMethod::Spline => RotationPath::Spline(crate::math::RotationSpline::uniform(&qs).map_err(bad)?),
        InterpMethod::MinAccel => RotationPath::MinAccel(crate::math::MinAccelSpline::uniform(&qs).map_err(bad)?),
        _ if parsed.len() != 2 => {
            return Err(CliError::Usage(format!("{} takes exactly 2 keys, got {}", method.name(), parsed.len())));
        }
        InterpMethod::Euler => {
            let (Some((s0, a)), Some((s1, b))) = (parsed[0].euler(), parsed[1].euler()) else {
                return Err(CliError::Usage("euler interpolation needs two euler: (or euler-rad:) keys".to_owned()));
            };
            if s0 != s1 {
                return Err(CliError::Usage(format!(
                    "euler interpolation needs keys of one sequence, got {} and {}",
                    s0.name(),
                    s1.name()
                )));
            }
            RotationPath::Euler { seq: s0, a, b }
        }
        m => RotationPath::from_two(m, parsed[0].quat, parsed[1].quat, long_way)
            .ok_or_else(|| CliError::Usage("invalid keys".to_owned()))?,
    };
    let path = match &times {
        Some(ts) => path.with_times(ts).map_err(|e| CliError::Usage(format!("--times: {e}")))?,
        None => path,
    };
    let (lo, hi) = path.domain();
    let rows: Vec<SampleJson> = sample_ts(samples)
        .into_iter()
        .map(|u| {
            let t = if u >= 1.0 { hi } else { lo + (hi - lo) * u };
            let s = path.sample(t);
            // The raw chord (lerp) keeps its length; every other path is unit.
            let q = match s.norm {
                Some(_) => {
                    let c = |x: f64| clean(x);
                    to_canonical(DQuat::from_xyzw(c(s.quat.x), c(s.quat.y), c(s.quat.z), c(s.quat.w)))
                }
                None => clean_quat(s.quat),
            };
            SampleJson {
                t,
                wxyz: [q.w, q.x, q.y, q.z].map(clean),
                angle_from_start_deg: clean_deg(s.angle_from_start.to_degrees()),
                angular_speed_deg_per_t: clean_deg(s.angular_speed.to_degrees()),
                angular_accel_deg_per_t2: clean_deg(s.angular_accel.to_degrees()),
                norm: s.norm.map(clean),
            }
        })
        .collect();
    if json {
        writeln!(out, "{}", to_json_line(&rows))?;
        return Ok(());
    }
    let way = match method {
        InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp => {
            if long_way {
                " (long way)"
            } else {
                " (short way)"
            }
        }
        _ => "",
    };
    let at = if times.is_some() { "key i at T_i (--times)" } else { "key i at t = i/(K-1)" };
    writeln!(out, "method {}{way}, {} keys, {} samples; {at}", method.name(), parsed.len(), samples)?;
    let lerp = method == InterpMethod::Lerp;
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
        if lerp { "        norm" } else { "" }
    )?;
    for r in &rows {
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
