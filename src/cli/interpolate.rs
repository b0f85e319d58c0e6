//! `rotlab interpolate --method M --samples N KEY KEY …`: samples of an interpolation between
//! key rotations, with exact angular speed and acceleration (the paths are [`crate::math`]'s).

use std::io::Write;

use clap::ValueEnum;
use glam::DQuat;
use serde::Serialize;

use super::args::parse_all;
use super::batch::{clean, clean_deg, clean_quat};
use super::output::{fx, to_json_line};
use super::{CliError, Io};
use crate::math::{InterpMethod, PathSample, RotationPath, SquadSpline, to_canonical};
use crate::spec::{ParseOptions, ParsedRotation};

pub(super) const HELP: &str = "\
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

#[derive(clap::Args, Debug)]
pub(super) struct Args {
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
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let (method, samples) = (a.method.method(), a.samples);
    if !(1..=1_000_000).contains(&samples) {
        return Err(CliError::Usage(format!("--samples {samples}: must be in 1..=1000000")));
    }
    let parsed = parse_all(&a.keys, &ParseOptions::default())?;
    for (i, p) in parsed.iter().enumerate() {
        for w in &p.warnings {
            let _ = writeln!(io.err, "warning: key {}: {w}", i + 1);
        }
    }
    let times = a.times.as_deref().map(parse_times).transpose()?;
    let path = interpolation_path(method, &parsed, a.long_way)?;
    let path = match &times {
        Some(ts) => path.with_times(ts).map_err(|e| CliError::Usage(format!("--times: {e}")))?,
        None => path,
    };
    let rows: Vec<SampleJson> = path.samples(samples).iter().map(sample_json).collect();
    if a.json {
        writeln!(io.out, "{}", to_json_line(&rows))?;
        return Ok(());
    }
    let at = if times.is_some() { "key i at T_i (--times)" } else { "key i at t = i/(K-1)" };
    let way = way_note(method, a.long_way);
    writeln!(io.out, "method {}{way}, {} keys, {samples} samples; {at}", method.name(), parsed.len())?;
    write_sample_table(io.out, method == InterpMethod::Lerp, &rows)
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
