//! The arcball scene's tests: closed loops, the loop key, state round trips, drags.

use super::*;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;
use egui::{Pos2, Vec2};

fn scene(state: &str) -> Arcball {
    crate::scenes::testing::scene(state)
}

/// Deterministic numbers in [−1, 1].
fn rng(seed: u64) -> impl FnMut() -> f64 {
    crate::math::testing::signed_rng(seed | 1)
}

/// A random closed loop inside the ball: a wobbly closed curve, last point = first.
fn random_loop(next: &mut impl FnMut() -> f64) -> Vec<DVec2> {
    let c = DVec2::new(next(), next()) * 0.3;
    let (r, wob, k) = (0.15 + 0.3 * next().abs(), 0.08 * next(), 1 + (3.0 * next().abs()) as usize);
    let n = 60 + (100.0 * next().abs()) as usize;
    let mut pts: Vec<DVec2> = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * TAU;
            let rr = r + wob * (k as f64 * a).sin();
            c + rr * DVec2::new(a.cos(), (a * 1.0).sin())
        })
        .collect();
    pts.push(pts[0]);
    assert!(pts.iter().all(|p| p.length() < 1.0));
    pts
}

#[test]
fn closed_loops_bring_the_arcball_home_but_not_gltb() {
    let cam = Camera::default_orientation();
    let start = [default_rot(), default_rot()];
    // The scripted loop.
    let end = run_path(&loop_path(), start, None, cam);
    assert!(math::quat_angle_between(start[ARCBALL], end[ARCBALL]) < 1e-9);
    let gltb = math::quat_angle_between(start[GLTB], end[GLTB]);
    assert!(gltb.to_degrees() > 5.0, "gltb should not return: {}°", gltb.to_degrees());
    // Any closed loop inside the ball, free or constrained, from any start.
    let mut next = rng(7);
    for k in 0..200 {
        let path = random_loop(&mut next);
        let q0 = math::quat_normalize(DQuat::from_xyzw(next(), next(), next(), next())).unwrap_or_default();
        let axis = match k % 4 {
            3 => None,
            a => Some(cam.inverse() * DVec3::AXES[a]),
        };
        let end = run_path(&path, [q0, q0], axis, cam);
        let back = math::quat_angle_between(q0, end[ARCBALL]);
        assert!(back < 1e-9, "loop {k}: arcball {back} rad from home");
    }
}

#[test]
fn loop_key_runs_the_loop_at_the_first_frame() {
    let mut s = scene("loop=1&rot=axis-angle:0,1,0,40&axis=none");
    assert_eq!(s.run, LoopRun::Pending);
    s.finish_loop_now();
    let res = s.loop_result().expect("done");
    assert!(res[ARCBALL] < 1e-9 && res[GLTB].to_degrees() > 5.0, "{res:?}");
    // The state names the start and the loop, so it round-trips.
    let mut h = HashState::new();
    s.write_state(&mut h);
    assert_eq!(h.get("loop"), Some("1"));
    let s2 = scene(&h.to_hash_string());
    assert!(math::quat_angle_between(s2.loop_start[0], s.loop_start[0]) < 1e-6);
    // Played, it ends at the same place.
    let mut p = scene("loop=1&play=1&rot=axis-angle:0,1,0,40");
    assert!(p.is_animating(), "play=1 plays");
    p.rot = p.loop_start;
    p.start_loop();
    p.advance_loop(0.0);
    p.advance_loop(1.3);
    assert!(matches!(p.run, LoopRun::Playing { .. }));
    p.advance_loop(LOOP_SECONDS + 0.1);
    assert_eq!(p.run, LoopRun::Done);
    for i in 0..2 {
        assert!(math::quat_angle_between(p.rot[i], s.rot[i]) < 1e-9);
    }
    // Nothing plays on load without it.
    assert!(!scene("rot=axis-angle:0,1,0,40").is_animating());
}

#[test]
fn state_round_trips_and_bad_values_fall_back() {
    let s = scene("rot=euler:xyz:10,20,30;axis-angle:1,0,0,50&axis=y");
    assert_eq!(s.axis, Some(1));
    assert!(math::quat_angle_between(s.rot[0], s.rot[1]) > 0.1);
    let mut h = HashState::new();
    s.write_state(&mut h);
    let s2 = scene(&h.to_hash_string());
    for i in 0..2 {
        assert!(math::quat_angle_between(s.rot[i], s2.rot[i]) < 1e-6);
    }
    assert_eq!(s2.axis, Some(1));
    let mut b = Arcball::default();
    let mut notes = Vec::new();
    b.read_state(&HashState::parse("rot=wxyz:0,0,0,0&axis=w&loop=2&play=yes"), &mut notes);
    assert_eq!(notes.len(), 4, "{notes:?}");
    assert_eq!(b.rot, Arcball::default().rot);
    assert_eq!(b.run, LoopRun::Off);
    notes.clear();
    b.read_state(&HashState::parse("rot=wxyz:1,0,0,0;wxyz:1,0,0,0;wxyz:1,0,0,0"), &mut notes);
    assert_eq!(notes.len(), 1, "{notes:?}");
}

#[test]
fn a_drag_in_either_view_turns_both_objects_and_not_the_camera() {
    for start_x in [200.0f32, 600.0] {
        let mut s = Arcball::default();
        let ctx = egui::Context::default();
        let mut camera = Camera::default();
        let p0 = Pos2::new(start_x, 250.0);
        crate::scenes::testing::drag(&ctx, &mut s, &mut camera, p0, Vec2::new(7.0, 4.0), 8);
        assert_eq!(camera, Camera::default(), "a drag must not orbit the camera");
        assert!(!s.dragging);
        let start = default_rot();
        for i in 0..2 {
            assert!(math::quat_angle_between(start, s.rot[i]) > 0.05, "view {i} did not turn");
        }
        // The arcball's total is the one drag from the trace's first point to its last.
        let (first, last) = (s.trace[0], s.trace[s.trace.len() - 1]);
        let expect = compose(start, math::quat_from_arcball_drag(first, last), camera.world_from_camera);
        assert!(math::is_same_rotation(expect, s.rot[ARCBALL], 1e-9));
        let (arc, rot) = s.arc_and_rotation(ARCBALL).expect("a drag");
        assert!((rot - 2.0 * arc).abs() < 1e-9);
    }
}

#[test]
fn panel_runs_before_and_after_the_loop() {
    let ctx = egui::Context::default();
    let mut s = scene("loop=1&axis=z");
    for _ in 0..2 {
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| s.panel(ui, &Theme { dark: true }));
        out.textures_delta.clear();
        s.finish_loop_now();
    }
    assert!(s.describe().contains("closed loop"));
}
