//! `∫‖dω/dt‖² dt` of squad, the C² spline and min-accel on three key sets, and the min-accel
//! solve time (median of 200 solves):
//!
//!     cargo bench --bench spline_energies
//!
//! Energies in rad²/t³ over t ∈ [0, 1] (keys at i/(K−1)), by 5-point Gauss–Legendre on 64
//! pieces per key segment (2 per optimised sample interval for min-accel).

use std::time::Instant;

use glam::{DQuat, DVec3};
use rotlab::math::*;

#[path = "../tests/common/random.rs"]
mod random;
use random::random_walk;

fn aa(x: f64, y: f64, z: f64, deg: f64) -> DQuat {
    quat_from_axis_angle(DVec3::new(x, y, z), deg.to_radians()).unwrap_or(DQuat::IDENTITY)
}

fn main() -> Result<(), SplineError> {
    // EulerSeq::ALL[0] is extrinsic xyz.
    let euler = |a: [f64; 3]| quat_from_euler_deg(EulerSeq::ALL[0], a);
    let sets: Vec<(&str, Vec<DQuat>)> = vec![
        (
            "A: squad scene defaults (4 keys)",
            vec![
                aa(-0.84, -0.47, 0.28, 113.0),
                aa(-0.9, 0.3, 0.3, 73.0),
                aa(0.74, 0.64, -0.21, 101.0),
                aa(0.81, -0.12, 0.58, 94.0),
            ],
        ),
        (
            "B: euler xyz 0,0,0 / 90,0,0 / 90,90,0 / 0,90,90",
            vec![euler([0.0, 0.0, 0.0]), euler([90.0, 0.0, 0.0]), euler([90.0, 90.0, 0.0]), euler([0.0, 90.0, 90.0])],
        ),
        ("C: random walk, 8 keys", random_walk(8, 0x5EED, 1.2)),
    ];
    println!("{:<50} {:>12} {:>12} {:>12} {:>6} {:>10}", "key set", "squad", "spline", "min-accel", "iters", "solve");
    for (name, keys) in sets {
        let times = uniform_times(keys.len());
        let squad = RotationPath::Squad(SquadSpline::new(&keys).ok_or(SplineError::TooFewKeys(keys.len()))?);
        let spline = RotationSpline::new(&times, &keys)?;
        let min = MinAccelSpline::new(&times, &keys)?;
        let e_squad = accel_energy(|t| squad.motion(t).alpha, &times, 64);
        let e_spline = accel_energy(|t| spline.motion(t).alpha, &times, 64);
        let e_min = accel_energy(|t| min.motion(t).alpha, min.sample_times(), 2);
        let mut runs: Vec<f64> = (0..200)
            .map(|_| {
                let t0 = Instant::now();
                let m = MinAccelSpline::new(&times, &keys);
                let dt = t0.elapsed().as_secs_f64();
                std::hint::black_box(m.is_ok());
                dt
            })
            .collect();
        runs.sort_by(f64::total_cmp);
        let ms = runs[runs.len() / 2] * 1e3;
        println!(
            "{name:<50} {e_squad:>12.2} {e_spline:>12.2} {e_min:>12.2} {:>6} {:>8.3}ms",
            min.report().iterations,
            ms
        );
    }
    Ok(())
}
