//! The slerp scene's unit tests: the drawn arc, state, the pole, drags on S³.

use super::*;
use crate::render::Camera;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;
use crate::ui::viewport::split_rect;
use egui::{Pos2, Vec2};

#[test]
fn the_way_readout_follows_the_long_way_box() {
    for dot in [-0.5, 0.0, 0.5] {
        assert!(way_note(dot, true).starts_with("Long way") && !way_note(dot, true).contains("short way"));
        assert!(way_note(dot, false).contains("the short way"));
    }
}

#[test]
fn drawn_arc_is_the_math_cores_slerp() {
    let s = Slerp::default();
    let path = s.path(InterpMethod::Slerp).expect("path");
    // Against the textbook formula, written out here: (sin((1−t)Ω) q0 + sin(tΩ) q1) / sin Ω,
    // Ω the angle between q0 and q1 on S³ (the default pair is less than 90° apart).
    let (q0, q1) = (s.from, s.to);
    let cos = q0.x * q1.x + q0.y * q1.y + q0.z * q1.z + q0.w * q1.w;
    assert!(cos > 0.0 && cos < 0.999, "the default pair is a short arc, not a point: cos Ω = {cos}");
    let omega = cos.acos();
    for i in 0..=SAMPLES {
        let t = i as f64 / SAMPLES as f64;
        let (a, b) = (((1.0 - t) * omega).sin() / omega.sin(), (t * omega).sin() / omega.sin());
        let expect = [a * q0.x + b * q1.x, a * q0.y + b * q1.y, a * q0.z + b * q1.z, a * q0.w + b * q1.w];
        let got = path.eval(t).to_array();
        let err = got.iter().zip(expect).map(|(g, e)| (g - e).abs()).fold(0.0, f64::max);
        assert!(err < 1e-12, "t = {t}: {got:?} vs {expect:?}");
    }
    let runs = s.picture().runs(s.arc(&path));
    let drawn: usize = runs.iter().map(Vec::len).sum();
    assert_eq!(drawn, SAMPLES + 1, "every sample of the short arc is drawn");
    for (i, p) in runs[0].iter().enumerate() {
        let t = i as f64 / SAMPLES as f64;
        let expect = math::stereographic_from_s3(math::slerp(s.from, s.to, t)).expect("finite");
        assert!((*p - expect).length() < 1e-12);
    }
}

#[test]
fn state_round_trips_and_bad_values_fall_back() {
    let mut s = Slerp::default();
    let mut notes = Vec::new();
    s.read_state(
        &HashState::parse("from=axis-angle:0,0,1,10&to=euler:xyz:0,0,170&t=0.8&proj=ortho&long=1&method=nlerp"),
        &mut notes,
    );
    assert!(notes.is_empty(), "{notes:?}");
    let mut h = HashState::new();
    s.write_state(&mut h);
    let mut s2 = Slerp::default();
    s2.read_state(&h, &mut notes);
    assert!(notes.is_empty(), "{notes:?}");
    assert!(s.from.dot(s2.from) > 1.0 - 1e-9 && s.to.dot(s2.to) > 1.0 - 1e-9);
    assert_eq!((s2.t, s2.proj, s2.long_way, s2.method), (0.8, Projection::Ortho, true, InterpMethod::Nlerp));
    s.read_state(&HashState::parse("t=7&proj=fisheye&method=squad&from=wxyz:0,0,0,0"), &mut notes);
    assert_eq!(notes.len(), 4, "{notes:?}");
    assert_eq!(s.t, 0.35);
}

#[test]
fn s3_keys_round_trip_and_default_off() {
    let mut s = Slerp::default();
    let mut h = HashState::new();
    s.write_state(&mut h);
    let text = h.to_hash_string();
    assert!(!text.contains("pole") && !text.contains("shells") && !text.contains("fibres"), "{text}");
    let mut notes = Vec::new();
    s.read_state(&HashState::parse("pole=axis-angle:0,1,0,120&shells=1&fibres=7"), &mut notes);
    assert!(notes.is_empty(), "{notes:?}");
    let mut h = HashState::new();
    s.write_state(&mut h);
    let mut s2 = Slerp::default();
    s2.read_state(&h, &mut notes);
    assert!(math::is_same_rotation(s2.pole, s.pole, 1e-6) && s2.shells && s2.fibres == 7, "{notes:?}");
    s.read_state(&HashState::parse("pole=wxyz:0,0,0,0&fibres=30&shells=2"), &mut notes);
    assert_eq!(notes.len(), 3, "{notes:?}");
}

#[test]
fn with_the_pole_at_q0_slerp_is_a_straight_line_from_the_centre() {
    let s = Slerp { pole: default_from(), ..Slerp::default() };
    let path = s.path(InterpMethod::Slerp).expect("path");
    let runs = s.picture().runs(s.arc(&path));
    let pts: Vec<DVec3> = runs.into_iter().flatten().collect();
    assert!(pts[0].length() < 1e-12, "q0 at the centre");
    let dir = pts[pts.len() - 1].normalize();
    for p in &pts {
        assert!(p.cross(dir).length() < 1e-9, "{p:?} off the line");
    }
}

/// The S³ view's rect in the test harness's 800×600 frame.
fn s3_rect() -> Rect {
    let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
    let plot_h = (rect.height() * 0.24).clamp(64.0, 170.0);
    split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h)), 2)[0]
}

#[test]
fn dragging_q0_on_s3_moves_it_and_shift_drag_turns_the_picture() {
    use crate::scenes::testing::drag;
    let ctx = egui::Context::default();
    let mut s = Slerp { t: 0.6, ..Slerp::default() };
    let mut camera = Camera::default();
    let cam = Camera { distance: 5.2, ..camera };
    let from = s.picture().screen(&cam, s3_rect(), s.from).expect("visible");
    let (q0, q1) = (s.from, s.to);
    drag(&ctx, &mut s, &mut camera, from, Vec2::new(5.0, 4.0), 5);
    assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
    let moved = s.picture().screen(&cam, s3_rect(), s.from).expect("visible") - from;
    assert!(moved.x > 12.0 && moved.x < 26.0 && moved.y > 9.0 && moved.y < 21.0, "moved {moved:?}");
    assert!(math::is_same_rotation(s.to, q1, 1e-12) && !math::is_same_rotation(s.from, q0, 1e-4));

    // The marker: dragging it along the arc changes t only.
    let ctx = egui::Context::default();
    let mut s = Slerp { t: 0.5, ..Slerp::default() };
    let at = s.picture().screen(&cam, s3_rect(), s.current()).expect("visible");
    let towards = s.picture().screen(&cam, s3_rect(), s.from).expect("visible") - at;
    drag(&ctx, &mut s, &mut camera, at, towards / 6.0, 5);
    assert!(s.t < 0.3, "t = {}", s.t);
    assert!(math::is_same_rotation(s.from, q0, 1e-12));

    // Shift + drag anywhere: the pole moves, the keys stay.
    let ctx = egui::Context::default();
    let mut s = Slerp::default();
    let shift = egui::Modifiers { shift: true, ..Default::default() };
    let p = s3_rect().min + Vec2::new(30.0, 30.0);
    // Modifiers stay held from the event that changes them.
    let first = vec![egui::Event::ModifiersChanged(shift), egui::Event::PointerMoved(p)];
    crate::scenes::testing::frame(&ctx, &mut s, &mut camera, first, 0.0);
    let press =
        egui::Event::PointerButton { pos: p, button: egui::PointerButton::Primary, pressed: true, modifiers: shift };
    crate::scenes::testing::frame(&ctx, &mut s, &mut camera, vec![press], 0.1);
    for k in 0..5 {
        let m = p + Vec2::new(6.0 * (k + 1) as f32, 0.0);
        crate::scenes::testing::frame(
            &ctx,
            &mut s,
            &mut camera,
            vec![egui::Event::PointerMoved(m)],
            0.2 + 0.05 * f64::from(k),
        );
    }
    assert!(s.has_pole(), "the picture turned in 4-D");
    assert!(math::is_same_rotation(s.from, q0, 1e-12) && math::is_same_rotation(s.to, q1, 1e-12));
}
