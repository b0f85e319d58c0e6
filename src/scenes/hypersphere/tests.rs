//! The hypersphere scene's unit tests: state, steps, the double cover, step 5, drags.

use super::*;
use crate::render::Camera;
use crate::scenes::SceneState;
use crate::scenes::testing::{drag, panel_and_view_run, read, scene};
use crate::spec::hash::HashState;
use crate::ui::viewport::split_rect;
use egui::{Pos2, Vec2};

#[test]
fn state_round_trips_and_bad_values_fall_back() {
    let s: Hypersphere = scene(
        "step=5&rot=axis-angle:0,0,1,90&t=0.25&proj=ortho&pole=euler:xyz:10,0,0&fibres=13&shells=0&act=right&play=1",
    );
    let mut h = HashState::new();
    s.write_state(&mut h);
    let s2: Hypersphere = scene(&h.to_hash_string());
    assert_eq!(
        (s2.step, s2.t, s2.proj, s2.fibres, s2.shells, s2.act, s2.playing),
        (5, 0.25, S3Projection::Ortho, 13, false, Act::Right, true)
    );
    // The hash keeps 6 significant digits.
    assert!(math::is_same_rotation(s2.rot, s.rot, 1e-6), "{:?} vs {:?}", s2.rot, s.rot);
    assert!(math::is_same_rotation(s2.pole, s.pole, 1e-6), "{:?} vs {:?}", s2.pole, s.pole);
    assert_eq!(s2.ortho, 1.0, "a deep link shows its projection at once, not a transition");

    let mut bad = Hypersphere::default();
    let notes = read(&mut bad, "step=0&fibres=25&act=up&shells=2&t=-1&rot=wxyz:0,0,0,0&pole=xyzw:nan,0,0,1&proj=fish");
    assert_eq!(notes.len(), 8, "{notes:?}");
    let d = Hypersphere::default();
    assert_eq!((bad.step, bad.fibres, bad.act, bad.shells, bad.t), (d.step, d.fibres, d.act, d.shells, d.t));
    assert!(math::is_same_rotation(bad.rot, default_rot(), 1e-12) && bad.pole == DQuat::IDENTITY);
}

#[test]
fn presenter_steps_run_one_to_six_and_step_five_multiplies() {
    let mut s: Hypersphere = scene("step=1");
    assert_eq!(s.steps().len(), 6);
    for want in 2..=6 {
        s.show_step(usize::from(want) - 1);
        assert_eq!(s.step, want);
        if want == 5 {
            assert_eq!(s.act, Act::Left, "step 5 shows a multiplication even without act");
        }
    }
    s.show_step(6);
    assert_eq!(s.step, 6, "no step after 6: the presenter moves to the next scene");
}

#[test]
fn the_720_degree_turn_reaches_minus_q_at_360_and_q_again() {
    let mut s: Hypersphere = scene("step=4");
    for (t, sign) in [(0.0, 1.0), (0.5, -1.0), (1.0, 1.0)] {
        s.t = t;
        let (angle, q) = s.turn();
        assert!((angle.to_degrees() - 720.0 * t).abs() < 1e-9);
        assert!((q - TURN_START * sign).length() < 1e-12, "t = {t}: {q:?}");
    }
    // In between, the same orientation is never met: half-way round is the 180° point away.
    s.t = 0.25;
    assert!(s.turn().1.dot(TURN_START).abs() < 1e-12);
}

#[test]
fn step_five_moves_the_identity_to_q_t_and_ends_at_rot() {
    let mut s: Hypersphere = scene("step=5&act=left&rot=axis-angle:1,1,0,120");
    s.t = 1.0;
    assert!(math::is_same_rotation(s.acting(), s.rot, 1e-12));
    s.t = 0.0;
    assert!((s.acting() - DQuat::IDENTITY).length() < 1e-12);
}

#[test]
fn dragging_the_point_on_s3_moves_the_rotation_and_not_the_camera() {
    let mut s: Hypersphere = scene("step=6");
    let before = s.rot;
    let ctx = egui::Context::default();
    let mut camera = Camera::default();
    let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
    let s3_rect = split_rect(rect, 2)[0];
    let cam = Camera { distance: 5.2, ..camera };
    let size = glam::DVec2::new(f64::from(s3_rect.width()), f64::from(s3_rect.height()));
    let screen = |q: DQuat| cam.project(math::stereographic_from_s3(q).expect("finite"), size).expect("visible");
    let start = screen(s.rot);
    let from = s3_rect.min + Vec2::new(start.x as f32, start.y as f32);
    drag(&ctx, &mut s, &mut camera, from, Vec2::new(4.0, 3.0), 5);
    assert_eq!(camera, Camera::default(), "a point drag must not orbit the camera");
    let moved = screen(s.rot) - start;
    // The first frame's movement only starts the drag; the point follows the rest.
    assert!(moved.x > 10.0 && moved.x < 21.0 && moved.y > 7.0 && moved.y < 16.0, "moved {moved:?}");
    assert!(math::quat_angle_between(s.rot, before) > 1e-3);
    // A drag away from the points orbits the camera instead.
    let mut s: Hypersphere = scene("step=6");
    let ctx = egui::Context::default();
    drag(&ctx, &mut s, &mut camera, s3_rect.min + Vec2::new(20.0, 20.0), Vec2::new(4.0, 3.0), 5);
    assert!(math::is_same_rotation(s.rot, before, 1e-12));
    assert_ne!(camera, Camera::default());
}

#[test]
fn idle_unless_playing_or_changing_projection() {
    let mut s: Hypersphere = scene("step=2");
    assert!(!s.is_animating());
    s.proj = S3Projection::Ortho;
    assert!(s.is_animating(), "the stereographic → orthographic blend animates");
    s.animate(0.0);
    for k in 1..=20 {
        s.animate(f64::from(k) * 0.05);
    }
    assert_eq!(s.ortho, 1.0);
    assert!(!s.is_animating(), "and stops when there");
}

#[test]
fn panel_and_view_run_for_a_few_frames() {
    panel_and_view_run::<Hypersphere>(&[
        "",
        "step=1",
        "step=3&fibres=24",
        "step=4&t=0.5",
        "step=5&act=right&fibres=0",
        "step=6&proj=ortho&pole=axis-angle:0,1,0,90",
    ]);
}
