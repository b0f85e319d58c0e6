//! `rotlab interpolate` with many keys: `--method spline|min-accel`, `--times`, and the exact
//! `angular_speed_deg_per_t` / `angular_accel_deg_per_t2` of every method.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use std::process::{Command, Output};

use glam::DQuat;
use rotlab::math::*;
use serde_json::Value;

fn run(args: &[&str]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rotlab"));
    c.env_remove("ROTLAB_STATE");
    c.args(args).output().expect("run rotlab")
}

fn json(args: &[&str]) -> Vec<Value> {
    let o = run(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    v.as_array().expect("array").clone()
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"))
}

fn wxyz(v: &Value) -> DQuat {
    let a: Vec<f64> = v["wxyz"].as_array().expect("wxyz").iter().map(|x| x.as_f64().expect("num")).collect();
    DQuat::from_xyzw(a[1], a[2], a[3], a[0])
}

const KEYS: [&str; 4] = ["euler:xyz:0,0,0", "euler:xyz:90,0,0", "euler:xyz:90,90,0", "euler:xyz:0,90,90"];

fn key_quats() -> Vec<DQuat> {
    let seq = EulerSeq::from_name("xyz").expect("seq");
    [[0.0, 0.0, 0.0], [90.0, 0.0, 0.0], [90.0, 90.0, 0.0], [0.0, 90.0, 90.0]]
        .map(|a| quat_from_euler_deg(seq, a))
        .to_vec()
}

#[test]
fn spline_and_min_accel_through_the_cli_are_the_math_cores() {
    let times = [0.0, 0.5, 2.0, 2.5];
    let mut args = vec!["interpolate", "--method", "spline", "--samples", "11", "--times", "0,0.5,2,2.5", "--json"];
    args.extend(KEYS);
    let rows = json(&args);
    let spline = RotationSpline::new(&times, &key_quats()).expect("spline");
    assert_eq!(rows.len(), 11);
    for (i, r) in rows.iter().enumerate() {
        let t = f(r, "t");
        assert!((t - 2.5 * i as f64 / 10.0).abs() < 1e-12, "samples are uniform over [T0, Tlast]");
        let m = spline.motion(t);
        assert!(quat_angle_between(wxyz(r), m.quat) < 1e-9);
        assert!((f(r, "angular_speed_deg_per_t") - m.speed().to_degrees()).abs() < 1e-9);
        assert!((f(r, "angular_accel_deg_per_t2") - m.accel().to_degrees()).abs() < 1e-9);
    }
    // min-accel passes through every key at its time (samples land on the keys here).
    args[2] = "min-accel";
    args[4] = "6";
    args[6] = "0,1,2,5";
    let rows = json(&args);
    for (r, k) in [(0, 0), (1, 1), (2, 2), (5, 3)] {
        assert!(quat_angle_between(wxyz(&rows[r]), key_quats()[k]) < 1e-9, "row {r} vs key {k}");
    }
}

#[test]
fn every_method_reports_exact_speed_and_acceleration() {
    let two = ["wxyz:1,0,0,0", "axis-angle:0,0,1,90"];
    for m in ["slerp", "nlerp", "lerp", "squad", "spline", "min-accel"] {
        let mut args = vec!["interpolate", "--method", m, "--samples", "5", "--json"];
        args.extend(two);
        for r in json(&args) {
            assert!(f(&r, "angular_accel_deg_per_t2") >= 0.0, "{m}");
        }
    }
    // Slerp: 90° over t ∈ [0, 2] is 45°/t, and no acceleration at all.
    let mut args = vec!["interpolate", "--method", "slerp", "--samples", "3", "--times", "0,2", "--json"];
    args.extend(two);
    for r in json(&args) {
        assert!((f(&r, "angular_speed_deg_per_t") - 45.0).abs() < 1e-12);
        assert_eq!(f(&r, "angular_accel_deg_per_t2"), 0.0);
    }
    // Ten equal squad keys: exactly still (issue 14 saw 3.9e-12 °/t from finite differences).
    let mut args = vec!["interpolate", "--method", "squad", "--samples", "37", "--json"];
    args.extend(["axis-angle:1,2,3,40"; 10]);
    for r in json(&args) {
        assert_eq!((f(&r, "angular_speed_deg_per_t"), f(&r, "angular_accel_deg_per_t2")), (0.0, 0.0));
    }
    // The human table has the acceleration column.
    let mut args = vec!["interpolate", "--method", "min-accel", "--samples", "3"];
    args.extend(KEYS);
    let o = run(&args);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("accel (°/t²)") && s.contains("method min-accel"), "{s}");
}

#[test]
fn bad_times_and_key_counts_are_usage_errors() {
    let k3 = ["wxyz:1,0,0,0", "wxyz:0,1,0,0", "wxyz:0,0,1,0"];
    for (times, method, want) in [
        ("0,1", "spline", "2 times for 3 keys"),
        ("0,2,1", "min-accel", "strictly increasing"),
        ("0,1,1", "squad", "strictly increasing"),
        ("0,x,2", "spline", "'x' is not a finite number"),
        ("0,inf,2", "spline", "not a finite number"),
    ] {
        let mut args = vec!["interpolate", "--method", method, "--samples", "3", "--times", times];
        args.extend(k3);
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{times}: {err}");
        assert!(err.contains(want), "{times}: {err}");
    }
    let o = run(&["interpolate", "--method", "min-accel", "--samples", "3", "wxyz:1,0,0,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("min-accel needs at least 2 keys"));
}

#[test]
fn hostile_keys_and_times_never_crash() {
    let k3 = ["wxyz:1,0,0,0", "axis-angle:0,0,1,180", "wxyz:-1,0,0,0"];
    for times in ["0,1e-300,2e-300", "-1e300,0,1e300", "0,1,2"] {
        for m in ["squad", "spline", "min-accel"] {
            let mut args = vec!["interpolate", "--method", m, "--samples", "7", "--json", "--times", times];
            args.extend(k3);
            let o = run(&args);
            assert!(matches!(o.status.code(), Some(0) | Some(2)), "{m} {times}: {:?}", o.status);
        }
    }
}
