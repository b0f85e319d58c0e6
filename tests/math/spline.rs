//! The C² rotation spline against scipy's `RotationSpline` (values generated once by
//! `tests/gen_spline_scipy.py`, embedded; no Python needed), the minimum-acceleration curve's
//! energy against spline and squad, and exact angular velocity/acceleration for every method.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

#[path = "../data/spline_scipy.rs"]
mod data;

use glam::{DQuat, DVec3};
use rotlab::math::*;

#[path = "../common/random.rs"]
mod random;
use random::random_walk;

fn q(x: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(x[0], x[1], x[2], x[3])
}

fn v(x: [f64; 3]) -> DVec3 {
    DVec3::new(x[0], x[1], x[2])
}

#[test]
fn spline_matches_scipy_rotation_spline() {
    let mut checked = 0;
    for (ci, c) in data::CASES.iter().enumerate() {
        let keys: Vec<DQuat> = c.keys.iter().map(|k| q(*k)).collect();
        let s = RotationSpline::new(c.times, &keys).expect("spline");
        for (j, &t) in c.ts.iter().enumerate() {
            let got = s.eval(t);
            let want = q(c.xyzw[j]);
            let d = (got - want).length().min((got + want).length());
            assert!(d < 1e-9, "case {ci} t={t}: quaternion off by {d:e}");
            let (rate, accel) = s.body_rates(t);
            let (wr, wa) = (v(c.rate[j]), v(c.accel[j]));
            assert!((rate - wr).length() <= 1e-9 * (1.0 + wr.length()), "case {ci} t={t}: rate {rate} vs {wr}");
            assert!((accel - wa).length() <= 1e-9 * (1.0 + wa.length()), "case {ci} t={t}: accel {accel} vs {wa}");
            // The world-frame motion is the same rates carried by the rotation.
            let m = s.motion(t);
            assert!((m.omega - got * rate).length() < 1e-12 * (1.0 + rate.length()));
            assert!((m.alpha - got * accel).length() < 1e-12 * (1.0 + accel.length()));
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} samples");
}

/// `∫‖dω/dt‖²` of `path` by Gauss–Legendre between the given breaks, 64 pieces each.
fn energy(path: &RotationPath, breaks: &[f64]) -> f64 {
    accel_energy(|t| path.motion(t).alpha, breaks, 64)
}

fn key_sets() -> Vec<(Vec<DQuat>, Vec<f64>)> {
    let mut sets = Vec::new();
    for (k, seed, scale) in [(3, 1, 1.0), (4, 2, 1.5), (5, 3, 0.8), (8, 4, 1.2), (6, 5, 2.0), (8, 6, 0.4)] {
        sets.push((random_walk(k, seed, scale), uniform_times(k)));
    }
    // The squad scene's defaults and a set with uneven times.
    let aa = |x: f64, y: f64, z: f64, d: f64| quat_from_axis_angle(DVec3::new(x, y, z), d.to_radians()).expect("axis");
    sets.push((
        vec![
            aa(-0.84, -0.47, 0.28, 113.0),
            aa(-0.9, 0.3, 0.3, 73.0),
            aa(0.74, 0.64, -0.21, 101.0),
            aa(0.81, -0.12, 0.58, 94.0),
        ],
        uniform_times(4),
    ));
    sets.push((random_walk(5, 7, 1.0), vec![0.0, 0.2, 1.1, 1.5, 3.0]));
    sets
}

#[test]
fn min_accel_has_less_acceleration_than_spline_and_squad() {
    for (si, (keys, times)) in key_sets().into_iter().enumerate() {
        let spline = RotationPath::Spline(RotationSpline::new(&times, &keys).expect("spline"));
        let m = MinAccelSpline::new(&times, &keys).expect("min-accel");
        let report = m.report();
        assert!(report.converged, "set {si}: {report:?}");
        assert!(report.energy <= report.start_energy, "set {si}: {report:?}");
        // Through the keys.
        for (k, t) in keys.iter().zip(&times) {
            assert!(quat_angle_between(m.eval(*t), *k) < 1e-9, "set {si}: misses a key");
        }
        let ma = RotationPath::MinAccel(m.clone());
        let e_min = energy(&ma, m.sample_times());
        let e_spline = energy(&spline, &times);
        assert!(e_min < e_spline, "set {si}: min-accel {e_min} vs spline {e_spline}");
        // The drawn curve's energy is the optimised discrete energy (to discretisation error).
        assert!((e_min - report.energy).abs() < 0.02 * e_min, "set {si}: {e_min} vs discrete {}", report.energy);
        // A dense uniform Riemann sum says the same (no quadrature artefact).
        let n = 20000;
        let (lo, hi) = ma.domain();
        let dense: f64 =
            (0..n).map(|i| ma.motion(lo + (hi - lo) * (i as f64 + 0.5) / n as f64).alpha.length_squared()).sum::<f64>()
                * (hi - lo)
                / n as f64;
        assert!((dense - e_min).abs() < 1e-3 * e_min, "set {si}: dense {dense} vs {e_min}");
        // Natural ends: no angular acceleration at the first and last key.
        let peak = (0..200).map(|i| ma.motion(lo + (hi - lo) * i as f64 / 199.0).accel()).fold(0.0, f64::max);
        for t in [lo, hi] {
            assert!(ma.motion(t).accel() < 1e-6 * (1.0 + peak), "set {si}: |α({t})| = {}", ma.motion(t).accel());
        }
        if times == uniform_times(keys.len()) {
            let squad = RotationPath::Squad(SquadSpline::new(&keys).expect("squad"));
            let e_squad = energy(&squad, &times);
            assert!(e_min < e_squad, "set {si}: min-accel {e_min} vs squad {e_squad}");
        }
    }
}

#[test]
fn min_accel_refines_towards_a_limit_and_beats_perturbations() {
    let keys = random_walk(5, 11, 1.0);
    let times = uniform_times(5);
    let e = |sub: usize| {
        let opts = MinAccelOptions { substeps: sub, ..MinAccelOptions::default() };
        MinAccelSpline::with_options(&times, &keys, opts).expect("solve").report().energy
    };
    let (e8, e16, e32) = (e(8), e(16), e(32));
    // Second-order convergence of the discrete energy: the differences shrink by about 4.
    let (d1, d2) = ((e8 - e16).abs(), (e16 - e32).abs());
    assert!(d2 < 0.5 * d1 && d2 < 1e-2 * e32, "{e8} {e16} {e32}");
    // Any smooth bump of the optimum (keys fixed) has more energy.
    let m = MinAccelSpline::new(&times, &keys).expect("solve");
    let path = RotationPath::MinAccel(m.clone());
    let base = energy(&path, m.sample_times());
    for dir in [DVec3::X, DVec3::Y, DVec3::new(0.3, -0.5, 0.8)] {
        let ts = m.sample_times().to_vec();
        let bumped: Vec<DQuat> = ts
            .iter()
            .zip(m.samples())
            .map(|(t, q)| {
                let b = (std::f64::consts::PI * 4.0 * t).sin() * 0.02;
                *q * quat_from_rotvec(dir * b).expect("finite")
            })
            .collect();
        let other = RotationPath::Spline(RotationSpline::with_solver(&ts, &bumped, 100, 1e-14).expect("spline"));
        assert!(energy(&other, &ts) > base, "{dir}");
    }
}

/// Central finite differences of `q(t)` for checking the closed forms (h = 1e-5).
fn numeric(path: &RotationPath, t: f64) -> (DVec3, DVec3) {
    let h = 1e-5;
    let w = |t: f64| {
        let a = path.eval(t - h).normalize();
        let b = path.eval(t + h).normalize();
        let c = path.eval(t).normalize();
        let b = if b.dot(c) < 0.0 { -b } else { b };
        let a = if a.dot(c) < 0.0 { -a } else { a };
        let d = (b - a) * (1.0 / (2.0 * h));
        let o = d * c.conjugate();
        DVec3::new(o.x, o.y, o.z) * 2.0
    };
    let dh = 1e-4;
    (w(t), (w(t + dh) - w(t - dh)) / (2.0 * dh))
}

#[test]
fn every_method_has_exact_rates_matching_finite_differences() {
    let keys = random_walk(4, 21, 1.0);
    let seq = EulerSeq::from_name("ZXZ").expect("seq");
    let two = |m| RotationPath::from_two(m, keys[0], keys[1], false).expect("two");
    let paths = vec![
        ("slerp", two(InterpMethod::Slerp)),
        ("nlerp", two(InterpMethod::Nlerp)),
        ("lerp", two(InterpMethod::Lerp)),
        ("euler", RotationPath::Euler { seq, a: [0.1, 0.9, -0.4], b: [2.0, 0.3, 1.1] }),
        (
            "euler-cubic",
            RotationPath::EulerCubic { seq, keys: vec![[0.1, 0.9, -0.4], [2.0, 0.3, 1.1], [0.5, 1.3, 0.2]] },
        ),
        ("squad", RotationPath::Squad(SquadSpline::new(&keys).expect("squad"))),
        ("spline", RotationPath::Spline(RotationSpline::uniform(&keys).expect("spline"))),
        ("min-accel", RotationPath::MinAccel(MinAccelSpline::uniform(&keys).expect("min"))),
        (
            "squad timed",
            RotationPath::Squad(SquadSpline::new(&keys).expect("squad")).with_times(&[0.0, 0.5, 2.0, 2.2]).expect("t"),
        ),
        ("nlerp timed", two(InterpMethod::Nlerp).with_times(&[1.0, 3.0]).expect("times")),
    ];
    for (name, p) in &paths {
        let (lo, hi) = p.domain();
        for k in 1..12 {
            // Off the keys (rates may jump there).
            let t = lo + (hi - lo) * (k as f64 / 12.0 + 0.013);
            let m = p.motion(t);
            let (w, a) = numeric(p, t);
            assert!((m.omega - w).length() < 1e-6 * (1.0 + w.length()), "{name} t={t}: ω {} vs {w}", m.omega);
            assert!((m.alpha - a).length() < 1e-4 * (1.0 + a.length()), "{name} t={t}: α {} vs {a}", m.alpha);
        }
    }
}

#[test]
fn constant_paths_have_exactly_zero_rates() {
    let k = quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).expect("axis");
    let squad = RotationPath::Squad(SquadSpline::new(&[k; 10]).expect("squad"));
    let spline = RotationPath::Spline(RotationSpline::uniform(&[k; 10]).expect("spline"));
    let min = RotationPath::MinAccel(MinAccelSpline::uniform(&[k; 5]).expect("min"));
    for p in [&squad, &spline, &min] {
        for s in p.samples(101) {
            assert_eq!((s.angular_speed, s.angular_accel), (0.0, 0.0), "{p:?} at {}", s.t);
        }
    }
    // Slerp turns at a constant rate: zero acceleration, exactly.
    let slerp = RotationPath::from_two(InterpMethod::Slerp, DQuat::IDENTITY, k, false).expect("slerp");
    for s in slerp.samples(11) {
        assert_eq!(s.angular_accel, 0.0);
        assert!((s.angular_speed - 0.7).abs() < 1e-15);
    }
}

#[test]
fn spline_is_c2_and_squad_is_only_c1() {
    for (si, (keys, times)) in key_sets().into_iter().enumerate() {
        // scipy stops its key-rate iteration after 10 passes; on big steps (set 4) that is short
        // of convergence and its acceleration keeps a small jump. Solved to convergence the
        // construction is C²; on the other sets the two agree.
        let s = RotationSpline::with_solver(&times, &keys, 200, 1e-15).expect("spline");
        let scipy = RotationSpline::new(&times, &keys).expect("spline");
        let sq = SquadSpline::new(&keys).expect("squad");
        let uniform = times == uniform_times(keys.len());
        let mut squad_jump: f64 = 0.0;
        for &t in &times[1..times.len() - 1] {
            let (a, b) = (s.motion(t - 1e-9), s.motion(t + 1e-9));
            assert!((a.omega - b.omega).length() < 1e-6 * (1.0 + a.speed()), "set {si}: spline ω jumps at {t}");
            assert!((a.alpha - b.alpha).length() < 1e-5 * (1.0 + a.accel()), "set {si}: spline α jumps at {t}");
            if si != 4 {
                let (c, d) = (s.motion(t), scipy.motion(t));
                assert!(
                    (c.alpha - d.alpha).length() < 1e-7 * (1.0 + c.accel()),
                    "set {si}: {} vs {}",
                    c.alpha,
                    d.alpha
                );
            }
            if uniform {
                let (a, b) = (sq.motion(t - 1e-9), sq.motion(t + 1e-9));
                assert!((a.omega - b.omega).length() < 1e-6 * (1.0 + a.speed()), "squad ω jumps at {t}");
                squad_jump = squad_jump.max((a.alpha - b.alpha).length());
            }
        }
        if uniform {
            assert!(squad_jump > 1e-2, "set {si}: squad's acceleration should jump at some key");
        }
    }
}

#[test]
fn timed_paths_keep_their_shape_and_hit_keys_at_their_times() {
    let keys = random_walk(4, 31, 1.0);
    let times = [0.0, 0.5, 2.0, 2.2];
    let squad = RotationPath::Squad(SquadSpline::new(&keys).expect("squad"));
    let timed = squad.clone().with_times(&times).expect("times");
    assert_eq!(timed.domain(), (0.0, 2.2));
    for (k, t) in keys.iter().zip(times) {
        assert!(quat_angle_between(timed.eval(t), *k) < 1e-12);
    }
    // Halfway through a segment in time is halfway in the parameter.
    let a = timed.eval(1.25);
    let b = squad.eval((1.0 + 0.5) / 3.0);
    assert!(quat_angle_between(a, b) < 1e-12);
    // Rates scale by the segment's du/dt = (1/3)/1.5.
    let k = (1.0 / 3.0) / 1.5;
    let (ma, mb) = (timed.motion(1.25), squad.motion(0.5));
    assert!((ma.speed() - mb.speed() * k).abs() < 1e-12 * (1.0 + mb.speed()));
    assert!((ma.accel() - mb.accel() * k * k).abs() < 1e-9 * (1.0 + mb.accel()));
    // Bad times are typed errors.
    assert_eq!(squad.clone().with_times(&[0.0, 1.0, 1.0, 2.0]), Err(SplineError::TimesNotIncreasing(2)));
    assert_eq!(squad.with_times(&[0.0, 1.0]), Err(SplineError::TimesCount { keys: 4, times: 2 }));
    assert!(RotationSpline::new(&[0.0, f64::NAN], &keys[..2]).is_err());
    assert_eq!(RotationSpline::uniform(&keys[..1]), Err(SplineError::TooFewKeys(1)));
}
