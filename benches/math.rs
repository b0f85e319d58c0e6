//! Criterion benchmarks of the math core over 1 M inputs each (`cargo bench --bench math`).
//! Reported per batch of 1 M; divide by 1e6 for ns/op. `min_accel/*` are per single solve. Compare with
//! `python3 benches/scipy_compare.py` (scipy's vectorized `from_euler(...).as_quat()`).

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use glam::DQuat;
use rotlab::math::*;

#[path = "../tests/common/random.rs"]
mod random;

const N: usize = 1_000_000;

/// Deterministic pseudo-random numbers in [-1, 1) (xorshift), no extra dependency.
fn rand_vals(n: usize, seed: u64) -> Vec<f64> {
    let mut next = random::signed_rng(seed);
    (0..n).map(|_| next()).collect()
}

fn angles(n: usize) -> Vec<[f64; 3]> {
    let v = rand_vals(3 * n, 0x9E37_79B9_7F4A_7C15);
    v.chunks_exact(3).map(|c| [c[0] * 3.1, c[1] * 1.5, c[2] * 3.1]).collect()
}

fn quats(n: usize) -> Vec<DQuat> {
    let v = rand_vals(4 * n, 0xD1B5_4A32_D192_ED03);
    v.chunks_exact(4)
        .map(|c| quat_normalize(DQuat::from_xyzw(c[0], c[1], c[2], c[3])).unwrap_or(DQuat::IDENTITY))
        .collect()
}

fn benches(c: &mut Criterion) {
    math_1m(c);
    min_accel(c);
}

/// The `math_1M` group: conversions, slerp and spline sampling, each over 1 M inputs.
fn math_1m(c: &mut Criterion) {
    let seq = EulerSeq::from_name("xyz").unwrap_or(EulerSeq::ALL[0]);
    let a = angles(N);
    let q = quats(N);
    let m: Vec<_> = q.iter().map(|&q| matrix_from_quat(q)).collect();
    let ts = rand_vals(N, 42);
    let mut g = c.benchmark_group("math_1M");
    g.sample_size(10);
    g.bench_function("euler_to_quat_xyz", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in &a {
                acc += quat_from_euler(seq, *x).w;
            }
            black_box(acc)
        })
    });
    g.bench_function("matrix_to_euler_xyz", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in &m {
                acc += euler_from_matrix(seq, *x).angles[0];
            }
            black_box(acc)
        })
    });
    g.bench_function("slerp", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for i in 0..N {
                acc += slerp(q[i], q[(i + 1) % N], ts[i].abs()).w;
            }
            black_box(acc)
        })
    });
    spline_sample_benches(&mut g, &q[..64], &ts);
    g.finish();
}

/// In `g`, sampling squad and the C² spline through `keys` (64) at `|t|` for each of `ts`.
fn spline_sample_benches(g: &mut BenchmarkGroup<'_, WallTime>, keys: &[DQuat], ts: &[f64]) {
    let spline = SquadSpline::new(keys);
    g.bench_function("squad_sample_64_keys", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            if let Some(s) = &spline {
                for t in ts {
                    acc += s.eval(t.abs()).w;
                }
            }
            black_box(acc)
        })
    });
    let ts01: Vec<f64> = ts.iter().map(|t| t.abs()).collect();
    let spline = RotationSpline::uniform(keys);
    g.bench_function("spline_sample_64_keys", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            if let Ok(s) = &spline {
                for t in &ts01 {
                    acc += s.eval(*t).w;
                }
            }
            black_box(acc)
        })
    });
    g.bench_function("spline_motion_64_keys", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            if let Ok(s) = &spline {
                for t in &ts01 {
                    acc += s.motion(*t).alpha.x;
                }
            }
            black_box(acc)
        })
    });
}

/// The `min_accel` group: one min-accel solve through 8 keys (the squad scene's maximum), per
/// call: what a key drag recomputes each frame. Keys a random walk of up to ~100° steps.
fn min_accel(c: &mut Criterion) {
    let mut m = c.benchmark_group("min_accel");
    let walk = rand_vals(24, 7);
    let mut keys = vec![DQuat::IDENTITY];
    for c in walk.chunks_exact(3).skip(1) {
        let r = glam::DVec3::new(c[0], c[1], c[2]) * 1.2;
        let last = keys[keys.len() - 1];
        keys.push((last * quat_from_rotvec(r).unwrap_or(DQuat::IDENTITY)).normalize());
    }
    m.bench_function("solve_8_keys", |b| b.iter(|| black_box(MinAccelSpline::uniform(black_box(&keys)).is_ok())));
    m.bench_function("spline_build_8_keys", |b| {
        b.iter(|| black_box(RotationSpline::uniform(black_box(&keys)).is_ok()))
    });
    m.finish();
}

criterion_group!(math, benches);
criterion_main!(math);
