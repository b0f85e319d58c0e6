//! rotlab against scipy, run live on random inputs (scipy from PyPI; tests/run.sh installs it).
//! tests/scipy_ref.py computes each case with `scipy.spatial.transform.Rotation` as an engineer
//! would call it. Without scipy these tests fail with a message saying how to install it
//! (`ROTLAB_NO_SCIPY=1` skips them deliberately, for machines without Python).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use std::io::Write;
use std::process::{Command, Stdio};

use glam::{DMat3, DQuat, DVec3};
use rotlab::math::*;
use rotlab::spec::{ParseOptions, parse_rotation_with};
use serde_json::{Value, json};

/// xorshift64*: deterministic inputs without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
    fn quat(&mut self) -> DQuat {
        loop {
            let q = DQuat::from_xyzw(self.sym(), self.sym(), self.sym(), self.sym());
            let n = q.length();
            if n > 0.1 && n <= 1.0 {
                return q / n;
            }
        }
    }
    fn vec(&mut self) -> DVec3 {
        DVec3::new(self.sym(), self.sym(), self.sym())
    }
}

fn scipy(req: Value) -> Option<Value> {
    if std::env::var_os("ROTLAB_NO_SCIPY").is_some() {
        eprintln!("ROTLAB_NO_SCIPY set: skipping the scipy comparison");
        return None;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scipy_ref.py");
    let python = std::env::var("ROTLAB_PYTHON").unwrap_or_else(|_| "python3".to_owned());
    let mut child = Command::new(&python)
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{python} not found ({e}): install Python 3 with scipy (tests/run.sh does)"));
    child.stdin.take().unwrap().write_all(req.to_string().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "scipy_ref.py failed (is scipy installed? `python3 -m pip install scipy`, or ROTLAB_NO_SCIPY=1 to skip): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(serde_json::from_slice(&out.stdout).expect("scipy_ref.py JSON"))
}

fn xyzw(v: &Value) -> DQuat {
    let a: Vec<f64> = v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    DQuat::from_xyzw(a[0], a[1], a[2], a[3])
}

/// Largest component difference after aligning signs (q and −q are one rotation).
fn quat_diff(a: DQuat, b: DQuat) -> f64 {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    (a - b).to_array().iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

fn row_major(m: DMat3) -> Vec<f64> {
    to_row_major(m).to_vec()
}

#[test]
fn near_orthonormal_matrices_give_scipys_quaternion() {
    let mut rng = Rng(7);
    let polar = ParseOptions { orthonormalize: Some(OrthoMethod::Polar) };
    let noises = [1e-9, 1e-8, 1e-7, 3e-7, 1e-3];
    let mut mats = Vec::new();
    let mut ours = Vec::new();
    let mut as_given = Vec::new();
    for noise in noises {
        for _ in 0..200 {
            let r = matrix_from_quat(rng.quat());
            let mut a = to_row_major(r);
            for x in a.iter_mut() {
                *x += noise * rng.sym();
            }
            let spec = format!("matrix:{}", a.map(|x| format!("{x:e}")).join(","));
            // Within 1e-6 of orthonormal the default path projects; beyond it --orthonormalize polar.
            let m = matrix_from_row_major(&a);
            let opts = if is_rotation_matrix(m, 1e-6) { ParseOptions::default() } else { polar };
            let p = parse_rotation_with(&spec, &opts).unwrap_or_else(|e| panic!("noise {noise}: {e}"));
            ours.push(p.quat);
            as_given.push(quat_from_matrix(m));
            mats.push(row_major(m));
        }
    }
    let Some(s) = scipy(json!({"op": "from_matrix", "matrices": mats})) else { return };
    let want = s["xyzw"].as_array().unwrap();
    for (k, noise) in noises.iter().enumerate() {
        let (mut worst, mut worst_given) = (0.0f64, 0.0f64);
        for i in k * 200..(k + 1) * 200 {
            worst = worst.max(quat_diff(ours[i], xyzw(&want[i])));
            worst_given = worst_given.max(quat_diff(as_given[i], xyzw(&want[i])));
        }
        eprintln!("noise {noise:e}: max |q - scipy| = {worst:.1e} (unprojected: {worst_given:.1e})");
        assert!(worst <= 1e-12, "noise {noise}: {worst}");
    }
}

fn angle_diff_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

#[test]
fn euler_angles_match_scipy_away_from_lock() {
    let mut rng = Rng(11);
    let qs: Vec<DQuat> = (0..300).map(|_| rng.quat()).collect();
    let list: Vec<[f64; 4]> = qs.iter().map(|q| [q.x, q.y, q.z, q.w]).collect();
    let seqs: Vec<&str> = EulerSeq::ALL.iter().map(|s| s.name()).collect();
    let Some(s) = scipy(json!({"op": "as_euler", "seqs": seqs, "xyzw": list})) else { return };
    for seq in EulerSeq::ALL {
        for (q, want) in qs.iter().zip(s["deg"][seq.name()].as_array().unwrap()) {
            let e = euler_from_quat_deg(seq, *q);
            if e.lock_distance < 1e-6 {
                continue; // scipy's own lock band (1e-7 rad): there it gives up on precision
            }
            for k in 0..3 {
                let w = want[k].as_f64().unwrap();
                assert!(angle_diff_deg(e.angles[k], w) <= 1e-12, "{seq} {q:?}: {:?} vs scipy {want}", e.angles);
            }
        }
    }
}

#[test]
fn mean_matches_scipy() {
    let mut rng = Rng(3);
    for n in [1usize, 2, 3, 5, 20] {
        for weighted in [false, true] {
            // A cluster (the usual case) and spread-out inputs.
            let centre = rng.quat();
            let qs: Vec<DQuat> = (0..n)
                .map(|i| {
                    let q = if i % 2 == 0 { centre * quat_from_rotvec(rng.vec() * 0.3).unwrap() } else { rng.quat() };
                    if rng.next() < 0.5 { -q } else { q }
                })
                .collect();
            let w: Option<Vec<f64>> = weighted.then(|| (0..n).map(|_| 0.1 + rng.next()).collect());
            let ours = quat_mean(&qs, w.as_deref()).unwrap();
            let list: Vec<[f64; 4]> = qs.iter().map(|q| [q.x, q.y, q.z, q.w]).collect();
            let Some(s) = scipy(json!({"op": "mean", "xyzw": list, "weights": w})) else { return };
            let d = quat_diff(ours, xyzw(&s["xyzw"]));
            assert!(d <= 1e-10, "n={n} weighted={weighted}: {d}");
        }
    }
}

#[test]
fn align_matches_scipy() {
    let mut rng = Rng(5);
    for n in [1usize, 2, 3, 4, 10] {
        for noise in [0.0, 0.05] {
            let r = rng.quat();
            let b: Vec<DVec3> = (0..n).map(|_| rng.vec() * 2.0).collect();
            let a: Vec<DVec3> = b.iter().map(|v| r * *v + rng.vec() * noise).collect();
            let w: Option<Vec<f64>> = (n > 1).then(|| (0..n).map(|_| 0.5 + rng.next()).collect());
            let ours = align_vectors(&a, &b, w.as_deref()).unwrap();
            let av: Vec<[f64; 3]> = a.iter().map(|v| v.to_array()).collect();
            let bv: Vec<[f64; 3]> = b.iter().map(|v| v.to_array()).collect();
            let Some(s) = scipy(json!({"op": "align", "a": av, "b": bv, "weights": w})) else { return };
            let d = quat_diff(ours.quat, xyzw(&s["xyzw"]));
            assert!(d <= 1e-10, "n={n} noise={noise}: {d}");
            let rssd = s["rssd"].as_f64().unwrap();
            // At zero noise both are the square root of a rounding-level difference.
            let tol = if noise == 0.0 { 1e-6 } else { 1e-10 };
            assert!((ours.rssd - rssd).abs() <= tol, "n={n}: {} vs {rssd}", ours.rssd);
        }
    }
}

#[test]
fn inverse_and_apply_match_scipy() {
    let mut rng = Rng(9);
    let qs: Vec<DQuat> = (0..100).map(|_| rng.quat()).collect();
    let vs: Vec<DVec3> = (0..100).map(|_| rng.vec() * 10.0).collect();
    let list: Vec<[f64; 4]> = qs.iter().map(|q| [q.x, q.y, q.z, q.w]).collect();
    let vl: Vec<[f64; 3]> = vs.iter().map(|v| v.to_array()).collect();
    let Some(s) = scipy(json!({"op": "inv_apply", "xyzw": list, "v": vl})) else { return };
    for i in 0..qs.len() {
        assert!(quat_diff(qs[i].conjugate(), xyzw(&s["inv"][i])) <= 1e-15);
        let got = qs[i] * vs[i];
        let want: Vec<f64> = s["applied"][i].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert!((got - DVec3::new(want[0], want[1], want[2])).length() <= 1e-10, "{i}");
    }
}
