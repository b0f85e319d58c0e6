use super::repair::{SHORT, angle_table, repairs, table_cells};
use super::*;
use crate::math::OrthoMethod;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;

fn scene(state: &str) -> MatrixDrift {
    crate::scenes::testing::scene(state)
}

#[test]
fn integration_matches_the_math_cores_drift_experiment() {
    let s = scene("axis=0.4,1,0.25&rate=90&dt=0.05&steps=80");
    let series = math::drift_experiment(s.omega(), 0.05, 80, 1);
    let (e32, e64) = (series.f32.last().expect("f32"), series.f64.last().expect("f64"));
    assert_eq!(math::orthonormality_error(s.sim.r64), e64.orthonormality_error);
    assert_eq!(math::determinant(s.sim.r64), e64.det);
    assert_eq!(math::orthonormality_error(s.sim.r32.as_dmat3()), e32.orthonormality_error);
    assert_eq!(math::determinant(s.sim.r32.as_dmat3()), e32.det);
    // det grows as (1 + dt²|ω|²)^n: forward Euler, not rounding.
    let k = 1.0 + 0.05f64.powi(2) * s.omega().length_squared();
    assert!((e64.det - k.powi(80)).abs() < 1e-12, "{} vs {}", e64.det, k.powi(80));
    assert!((e32.det - e64.det).abs() < 1e-5, "big steps: f32 and f64 drift alike");
    assert!(e64.det > 1.5, "the default state has visibly drifted: det {}", e64.det);
    // The plot samples are the math core's too.
    let plotted = s.sim.series(true);
    assert_eq!(plotted.len(), series.f64.len());
    for (a, b) in plotted.iter().zip(&series.f64) {
        assert_eq!(a, b);
    }
}

#[test]
fn jumping_and_playing_reach_the_same_state() {
    let jumped = scene("dt=0.01&steps=3000");
    let mut played = scene("dt=0.01&steps=0&spf=7");
    while played.steps < 3000 {
        played.steps = (played.steps + played.spf).min(3000);
        played.sync();
    }
    assert_eq!(jumped.sim.r64, played.sim.r64);
    assert_eq!(jumped.sim.r32, played.sim.r32);
    assert_eq!(jumped.sim.series(true), played.sim.series(true), "plot samples do not depend on the path");
    assert!(jumped.sim.series(true).len() <= MAX_SAMPLES + 2);
}

#[test]
fn tiny_steps_let_f32_rounding_dominate() {
    let s = scene("dt=0.000001&steps=100000");
    let e32 = math::orthonormality_error(s.sim.r32.as_dmat3());
    let e64 = math::orthonormality_error(s.sim.r64);
    assert!(e32 > 100.0 * e64, "f32 {e32} vs f64 {e64}");
}

#[test]
fn repairs_are_rotations_that_disagree_and_the_table_prints_their_angles() {
    let s = MatrixDrift::default();
    let m = s.sim.r64;
    let fixed = repairs(m);
    for (i, r) in fixed.iter().enumerate() {
        let r = r.expect("repair succeeds");
        assert!(math::orthonormality_error(r) < 1e-12, "{}", SHORT[i]);
        assert!((math::determinant(r) - 1.0).abs() < 1e-12, "{}", SHORT[i]);
    }
    let exact = s.sim.exact(s.time());
    let table = angle_table(&fixed, exact);
    for i in 0..4 {
        for j in 0..4 {
            let a = fixed[i].zip(fixed[j]).map(|(a, b)| {
                // Independent check: the angle from the trace of AᵀB.
                let c = ((a.transpose() * b).to_cols_array()[0]
                    + (a.transpose() * b).to_cols_array()[4]
                    + (a.transpose() * b).to_cols_array()[8]
                    - 1.0)
                    / 2.0;
                c.clamp(-1.0, 1.0).acos().to_degrees()
            });
            let t = table[i][j].expect("cell");
            assert!((t - a.expect("angle")).abs() < 1e-5, "[{i}][{j}] {t} vs {a:?}");
            let printed = &table_cells(&table)[i][j];
            if i != j {
                assert_eq!(*printed, format!("{}°", fmt_num(t, 2)), "the printed cell is the angle");
            }
            assert!((t - table[j][i].expect("cell")).abs() < 1e-9);
            if i != j {
                assert!(t > 0.05, "{} and {} should differ: {t}°", SHORT[i], SHORT[j]);
            }
        }
    }
    // Polar of a forward-Euler matrix is the rotation about ω by n·atan(dt|ω|).
    let w = s.omega().length();
    let polar = fixed[2].expect("polar");
    let expect = DMat3::from_axis_angle(s.omega() / w, 80.0 * (0.05 * w).atan());
    assert!(math::frobenius_norm(polar - expect) < 1e-9);
}

#[test]
fn lerp_at_half_is_sheared_and_measured() {
    let s = scene("part=lerp");
    let m = s.lerp_matrix(0.5);
    assert!(math::orthonormality_error(m) > 0.3, "{}", math::orthonormality_error(m));
    assert!(math::determinant(m) < 0.9);
    let ca = column_angles(m);
    assert!(ca.iter().any(|a| (a - 90.0).abs() > 3.0), "{ca:?}");
    // Half-way between I and a half turn the lerp is singular.
    let z = math::matrix_lerp(DMat3::IDENTITY, DMat3::from_rotation_z(std::f64::consts::PI), 0.5);
    assert!(math::determinant(z).abs() < 1e-12);
    assert_eq!(s.lerp_matrix(0.0), math::matrix_from_quat(s.from));
}

#[test]
fn state_round_trips() {
    for st in [
        "part=drift&axis=1,2,3&rate=45&dt=0.02&spf=5&steps=123",
        "part=repair&fix=polar,quaternion&steps=50",
        "part=repair&fix=none",
        "part=lerp&from=axis-angle:0,0,1,10&to=euler:xyz:90,0,0&t=0.25",
    ] {
        let a = scene(st);
        let mut h = HashState::new();
        a.write_state(&mut h);
        let b = scene(&h.to_hash_string());
        let mut h2 = HashState::new();
        b.write_state(&mut h2);
        assert_eq!(h.to_hash_string(), h2.to_hash_string(), "{st}");
        assert_eq!(a.fix, b.fix);
        assert_eq!(a.steps, b.steps);
    }
    let ghosts = Ghosts::NONE.with(OrthoMethod::Polar).with(OrthoMethod::ViaQuat);
    assert_eq!(scene("part=repair&fix=polar,quaternion").fix, ghosts);
}

#[test]
fn bad_values_fall_back_with_notes() {
    let mut s = MatrixDrift::default();
    let mut notes = Vec::new();
    s.read_state(
        &HashState::parse("part=x&axis=0,0,0&rate=nan&dt=0&spf=0&steps=-1&fix=gs&t=2&from=wxyz:0,0,0,0&play=2"),
        &mut notes,
    );
    assert_eq!(notes.len(), 10, "{notes:?}");
    assert_eq!((s.axis, s.rate_deg, s.dt, s.steps), (DEFAULT_AXIS, DEFAULT_RATE_DEG, DEFAULT_DT, DEFAULT_STEPS));
    notes.clear();
    s.read_state(&HashState::parse("axis=1,nan,0"), &mut notes);
    assert_eq!(notes.len(), 1, "{notes:?}");
    notes.clear();
    // Divergence stops the integration with a note; nothing non-finite remains.
    s.read_state(&HashState::parse("dt=0.5&rate=720&steps=2000000&play=1"), &mut notes);
    assert_eq!(notes.len(), 1, "{notes:?}");
    assert!(s.sim.diverged && !s.playing && s.steps < 100);
    assert!(s.sim.r64.is_finite() && s.sim.r32.is_finite());
}

#[test]
fn nothing_plays_on_load_unless_asked() {
    assert!(!scene("").is_animating());
    assert!(scene("play=1").is_animating());
    assert!(!scene("part=lerp&play=1").is_animating());
}
