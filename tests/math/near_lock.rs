//! Euler angles next to gimbal lock: "at lock" only where f64 cannot separate the first and
//! third angles; 1e-6°, 1e-9° and 1e-12° away, all three angles come back and reproduce the
//! rotation to 1e-12 (scipy's own round trip is off by ~6e-9 at 1e-6°), in all 24 conventions,
//! on both sides of both singular values.

use glam::DQuat;
use rotlab::math::*;

/// min(|p − q|, |p + q|): the quaternion distance of the spec.
fn quat_dist(p: DQuat, q: DQuat) -> f64 {
    (p - q).length().min((p + q).length())
}

#[test]
fn near_lock_round_trips_to_1e_12_in_all_24_conventions() {
    let firsts: [f64; 5] = [-170.0, -33.3, 0.0, 12.5, 100.0];
    let mut worst = 0.0f64;
    for seq in EulerSeq::ALL {
        for singular in seq.singular_middle_angles() {
            for delta_deg in [1e-6f64, 1e-9, 1e-12] {
                for side in [-1.0, 1.0] {
                    let mid = singular + side * delta_deg.to_radians();
                    // Only the side inside the principal range is a principal triple; the
                    // other side is still a rotation to reproduce.
                    for &a in &firsts {
                        for &c in &firsts {
                            let q = quat_from_euler(seq, [a.to_radians(), mid, (c * 0.7f64).to_radians()]);
                            let e = euler_from_quat(seq, q);
                            assert!(!e.gimbal_lock, "{seq} {delta_deg}° from lock flagged locked");
                            let back = quat_from_euler(seq, e.angles);
                            let d = quat_dist(back, q);
                            worst = worst.max(d);
                            assert!(d <= 1e-12, "{seq} mid={mid} δ={delta_deg}°: {d:e} ({:?})", e.angles);
                            // The distance from lock is resolved to rounding level (~1e-15 rad: the
                            // quaternion's own components are only that precise).
                            let err = (e.lock_distance - delta_deg.to_radians()).abs();
                            assert!(err < 2e-15, "{seq} δ={delta_deg}°: lock_distance {:e}", e.lock_distance);
                        }
                    }
                }
            }
        }
    }
    eprintln!("worst round trip near lock: {worst:e}");
}

#[test]
fn exact_lock_still_locks() {
    for seq in EulerSeq::ALL {
        for mid in seq.singular_middle_angles() {
            for (a, c) in [(0.4, -0.9), (2.0, 1.0), (-3.0, 0.1)] {
                let q = quat_from_euler(seq, [a, mid, c]);
                let e = euler_from_quat(seq, q);
                assert!(e.gimbal_lock, "{seq} at its singular middle angle must lock ({:e})", e.lock_distance);
                assert!(e.lock_distance <= GIMBAL_LOCK_TOL);
                assert_eq!(e.angles[2], 0.0);
                assert!(quat_dist(quat_from_euler(seq, e.angles), q) <= 1e-15, "{seq}");
            }
        }
    }
}

#[test]
fn the_display_threshold_is_looser_than_the_flag() {
    // The scenes say "gimbal lock" within DISPLAY_LOCK_TOL; the CLI flag is exact.
    let seq = EulerSeq::from_name("xyz").unwrap();
    let q = quat_from_euler_deg(seq, [10.0, 90.0 - 1e-6, 20.0]);
    let e = euler_from_quat(seq, q);
    assert!(!e.gimbal_lock && e.lock_distance < DISPLAY_LOCK_TOL);
    let far = euler_from_quat(seq, quat_from_euler_deg(seq, [10.0, 80.0, 20.0]));
    assert!((far.lock_distance - 10f64.to_radians()).abs() < 1e-14);
}
