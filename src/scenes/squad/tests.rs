use super::curves::Energies;
use super::view::plot_rects;
use super::*;
use crate::math::{MinAccelSpline, RotationSpline, SquadSpline, project_s3};
use crate::render::Camera;
use crate::scenes::Scene;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;
use crate::ui::viewport::split_rect;
use egui::{Pos2, Vec2};

fn scene(state: &str) -> Squad {
    crate::scenes::testing::scene(state)
}

fn math_stereo(q: DQuat) -> DVec3 {
    DVec3::new(q.x, q.y, q.z) / (1.0 + q.w)
}

#[test]
fn drawn_curves_are_the_math_cores() {
    let s = Squad::default();
    let spline = SquadSpline::new(&s.keys).expect("spline");
    let times = math::uniform_times(s.keys.len());
    let c2 = RotationSpline::new(&times, &s.keys).expect("c2");
    let min = MinAccelSpline::new(&times, &s.keys).expect("min");
    let segs = s.keys.len() - 1;
    for (t, q) in s.samples(Method::Squad) {
        assert!(q.dot(spline.eval(t)).abs() > 1.0 - 1e-12, "squad at t = {t}");
    }
    for (t, q) in s.samples(Method::Spline) {
        assert!(q.dot(c2.eval(t)).abs() > 1.0 - 1e-12, "spline at t = {t}");
    }
    for (t, q) in s.samples(Method::MinAccel) {
        assert!(q.dot(min.eval(t)).abs() > 1.0 - 1e-12, "min-accel at t = {t}");
    }
    for (t, q) in s.samples(Method::Slerp) {
        let (i, h) = math::segment(s.keys.len(), t);
        let expect = math::slerp(s.keys[i], s.keys[i + 1], h);
        assert!(q.dot(expect).abs() > 1.0 - 1e-12, "slerp at t = {t}");
    }
    // The default keys stay well inside the stereographic picture: nothing is cut.
    for m in Method::ALL {
        let runs = s.s3_runs(m);
        assert_eq!(runs.len(), 1, "{}", m.short_name());
        assert_eq!(runs[0].len(), segs * SEG_SAMPLES + 1);
        for (p, (_, q)) in runs[0].iter().zip(s.samples(m)) {
            assert!((*p - math_stereo(q)).length() < 1e-12);
        }
    }
}

#[test]
fn all_four_curves_pass_through_the_keys() {
    for state in [
        "",
        "keys=euler:xyz:0,0,0;euler:xyz:170,0,0;wxyz:0,0,1,0;axis-angle:1,1,1,-120;rotvec:0,3,0",
        "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0;euler:xyz:0,90,90&times=0,0.15,0.8,1",
    ] {
        let s = if state.is_empty() { Squad::default() } else { scene(state) };
        for (i, k) in s.keys.iter().enumerate() {
            let t = s.key_t(i);
            for m in Method::ALL {
                let q = s.eval_method(m, t);
                assert!(math::quat_angle_between(q, *k) < 1e-9, "{state}: {} misses q{i}", m.short_name());
            }
        }
    }
}

/// The plotted value of `method` just before and just after interior key `i`.
fn plotted_at_key(s: &Squad, m: Method, accel: bool, i: usize) -> (f64, f64) {
    let c = s.rate_curve(m, accel);
    let per = SEG_SAMPLES + 1;
    (c[per * i - 1].1, c[per * i].1)
}

#[test]
fn the_3d_views_draw_the_widest_curve_first() {
    let s = Squad::default();
    let order: Vec<Method> = s.drawn().collect();
    assert_eq!(order.len(), Method::ALL.len());
    assert!(order.windows(2).all(|w| w[0].width() >= w[1].width()), "{order:?}");
}

#[test]
fn the_plots_show_slerps_speed_jumps_and_squads_acceleration_jumps() {
    let s = Squad::default();
    for i in 1..s.keys.len() - 1 {
        let (slerp, squad) = s.speeds_at_key(i);
        assert!((slerp[0] - slerp[1]).abs() > 20.0, "q{i}: slerp {slerp:?} should jump");
        let rel = (squad[0] - squad[1]).abs() / squad[0].max(squad[1]);
        assert!(rel < 1e-3, "q{i}: squad {squad:?} should be continuous");
        // Speed plot: slerp jumps, the others are continuous.
        let (a, b) = plotted_at_key(&s, Method::Slerp, false, i);
        assert!((a - b).abs() > 20.0, "q{i}: plotted slerp speed {a} → {b}");
        for m in [Method::Squad, Method::Spline, Method::MinAccel] {
            let (a, b) = plotted_at_key(&s, m, false, i);
            assert!((a - b).abs() < 1e-3 * a.max(1.0), "q{i}: {} speed {a} → {b}", m.short_name());
        }
        // Acceleration plot: squad jumps, spline and min-accel do not.
        let (a, b) = plotted_at_key(&s, Method::Squad, true, i);
        assert!((a - b).abs() > 50.0, "q{i}: squad accel {a} → {b}");
        for m in [Method::Spline, Method::MinAccel] {
            let (a, b) = plotted_at_key(&s, m, true, i);
            assert!((a - b).abs() < 2e-3 * a.max(1.0), "q{i}: {} accel {a} → {b}", m.short_name());
        }
    }
    // Slerp's speed on a segment is the math core's constant 2Ω per unit parameter.
    let slerp = s.rate_curve(Method::Slerp, false);
    for (i, w) in s.keys.windows(2).enumerate() {
        let path = math::RotationPath::from_two(InterpMethod::Slerp, w[0], w[1], false).expect("path");
        let expect = path.angular_speed(0.5) * (s.keys.len() - 1) as f64;
        assert!((slerp[(SEG_SAMPLES + 1) * i + 3].1 - expect.to_degrees()).abs() < 1e-9);
    }
}

#[test]
fn min_accel_has_the_least_acceleration_and_slerp_an_infinite_amount() {
    for state in ["", "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0;euler:xyz:0,90,90;euler:xyz:30,0,120"] {
        let s = if state.is_empty() { Squad::default() } else { scene(state) };
        let (_, Energies([slerp, squad, spline, min])) = s.curves().expect("curves");
        assert!(slerp.is_infinite(), "{state}");
        assert!(min.is_finite() && min < spline && min < squad, "{state}: {min} {spline} {squad}");
    }
    // Uneven times: squad's speed jumps too (its shape is kept, its pace is not).
    let s = scene("times=0,0.1,0.5,1");
    let (_, Energies(e)) = s.curves().expect("curves");
    assert!(e[1].is_infinite() && e[3] < e[2], "{e:?}");
}

#[test]
fn squad_speed_is_continuous_for_many_key_sets() {
    for state in [
        "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0",
        "keys=axis-angle:0,0,1,10;axis-angle:0,1,0,170;axis-angle:1,0,0,-150;axis-angle:1,1,0,60;wxyz:1,0,0,0",
    ] {
        let s = scene(state);
        for i in 1..s.keys.len() - 1 {
            let (_, squad) = s.speeds_at_key(i);
            assert!((squad[0] - squad[1]).abs() < 1e-3 * squad[0].max(1.0), "{state}: q{i} {squad:?}");
        }
    }
}

#[test]
fn state_round_trips_and_bad_values_fall_back() {
    let s = scene(
        "keys=euler:xyz:10,0,0;euler:xyz:0,80,0;euler:xyz:0,0,60&times=2,3,6&t=0.7&method=min-accel&show=squad,min-accel&proj=ortho&play=1",
    );
    assert_eq!(s.keys.len(), 3);
    assert_eq!(s.times, vec![0.0, 0.25, 1.0]);
    assert_eq!(s.show, Shown::NONE.with(Method::Squad).with(Method::MinAccel));
    assert!(s.playing && s.is_animating());
    let mut h = HashState::new();
    s.write_state(&mut h);
    let s2 = scene(&h.to_hash_string());
    for (a, b) in s.keys.iter().zip(&s2.keys) {
        assert!(a.dot(*b) > 1.0 - 1e-9);
    }
    assert_eq!(s2.times, s.times);
    assert_eq!(s2.show, s.show);
    assert_eq!((s2.t, s2.method, s2.proj, s2.playing), (0.7, Method::MinAccel, Projection::Ortho, true));
    // Defaults leave times and show out of the link.
    let mut h = HashState::new();
    Squad::default().write_state(&mut h);
    assert!(h.get("times").is_none() && h.get("show").is_none());

    let mut bad = Squad::default();
    for (state, count) in [
        ("keys=wxyz:1,0,0,0", 1),
        (
            "keys=euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3",
            1,
        ),
        ("keys=wxyz:0,0,0,0;euler:xyz:0,0,0", 1),
        ("keys=wxyz:2,0,0,0;euler:xyz:nan,0,0", 1),
        ("t=1.5&method=nlerp&proj=fisheye&play=yes", 4),
        ("method=warp", 1),
        ("times=0,1", 1),
        ("times=0,0.5,0.5,1", 1),
        ("times=0,a,0.6,1", 1),
        ("show=slerp,cubic", 1),
    ] {
        let mut notes = Vec::new();
        bad.read_state(&HashState::parse(state), &mut notes);
        assert_eq!(notes.len(), count, "{state}: {notes:?}");
        assert_eq!(bad.keys, default_keys(), "{state}");
        assert_eq!(bad.times, math::uniform_times(4), "{state}");
        assert!(!bad.playing && bad.t == 0.55 && bad.method == Method::Squad && bad.show == Shown::ALL);
    }
    // A non-unit key is normalized with a note, the rest is used.
    let mut notes = Vec::new();
    bad.read_state(&HashState::parse("keys=wxyz:2,0,0,0;euler:xyz:0,90,0"), &mut notes);
    assert_eq!((notes.len(), bad.keys.len()), (1, 2), "{notes:?}");
}

#[test]
fn panel_edits_keep_the_key_count_in_range() {
    let mut s = Squad::default();
    s.move_key_time(1, 0.1);
    for _ in 0..10 {
        s.add_key();
    }
    assert_eq!(s.keys.len(), MAX_KEYS);
    assert_eq!(s.times, math::uniform_times(MAX_KEYS), "adding a key spaces the times evenly again");
    for _ in 0..10 {
        s.remove_key(0);
    }
    assert_eq!(s.keys.len(), PANEL_MIN_KEYS);
    assert_eq!((s.texts.len(), s.times.len()), (s.keys.len(), s.keys.len()));
    s.texts[1] = "euler:xyz:0,0,45".into();
    s.apply_texts();
    assert!(s.text_error.is_none());
    assert!(math::quat_angle_between(s.keys[1], DQuat::from_rotation_z(45f64.to_radians())) < 1e-12);
    s.texts[2] = "euler:xyz:0,0".into();
    s.apply_texts();
    assert!(s.text_error.as_deref().is_some_and(|e| e.starts_with("q2")), "{:?}", s.text_error);
}

#[test]
fn key_times_move_between_their_neighbours() {
    let mut s = Squad::default();
    s.move_key_time(1, 0.9);
    assert!((s.times[1] - (s.times[2] - MIN_GAP)).abs() < 1e-12);
    s.move_key_time(2, -1.0);
    assert!((s.times[2] - (s.times[1] + MIN_GAP)).abs() < 1e-12);
    s.move_key_time(0, 0.5);
    s.move_key_time(3, 0.5);
    assert_eq!((s.times[0], s.times[3]), (0.0, 1.0), "the ends stay at 0 and 1");
    assert!(s.times.windows(2).all(|w| w[1] > w[0]));
}

#[test]
fn dragging_a_key_tick_on_the_plot_moves_that_keys_time() {
    let mut s = Squad::default();
    let ctx = egui::Context::default();
    let mut camera = Camera::default();
    let (speed, _) = plot_rects(Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0)));
    // The plot's mapping needs the fonts: one frame first.
    crate::scenes::testing::frame(&ctx, &mut s, &mut camera, Vec::new(), 0.0);
    let frame = s.rate_plot(speed, &Theme { dark: false }, false, true).frame(&ctx, speed).expect("room");
    let grab = frame.mark_handle(s.times[1]).expect("finite").center();
    crate::scenes::testing::drag(&ctx, &mut s, &mut camera, grab, Vec2::new(5.0, 0.0), 6);
    assert!(s.times[1] > 1.0 / 3.0 + 0.05, "{:?}", s.times);
    assert_eq!((s.times[0], s.times[2], s.times[3]), (0.0, 2.0 / 3.0, 1.0));
    assert_eq!(camera, Camera::default(), "a tick drag must not orbit the camera");
}

#[test]
fn dragging_in_the_right_view_turns_only_the_selected_key() {
    let mut s = Squad { drag_key: true, selected: 2, ..Squad::default() };
    let before = s.keys.clone();
    let ctx = egui::Context::default();
    let mut camera = Camera::default();
    crate::scenes::testing::drag(&ctx, &mut s, &mut camera, Pos2::new(560.0, 200.0), Vec2::new(8.0, 4.0), 6);
    assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
    for (i, (now, was)) in s.keys.iter().zip(&before).enumerate() {
        let moved = math::quat_angle_between(*now, *was) > 1e-6;
        assert_eq!(moved, i == 2, "q{i}");
    }
    assert_eq!(s.t, s.key_t(2), "the object shows the key being turned");
    assert_eq!(s.texts[2], format_quat_spec(s.keys[2]));
}

#[test]
fn dragging_on_s3_moves_the_selected_keys_point_with_the_pointer() {
    let mut s = Squad { drag_key: true, selected: 1, ..Squad::default() };
    let before = s.keys.clone();
    let ctx = egui::Context::default();
    let mut camera = Camera::default();
    let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
    let s3_rect = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, plot_rects(rect).0.top())), 2)[0];
    let cam = Camera { distance: 4.0, ..camera };
    let size = glam::DVec2::new(f64::from(s3_rect.width()), f64::from(s3_rect.height()));
    let screen = |q: DQuat| cam.project(project_s3(Projection::Stereo, q).expect("finite"), size).expect("visible");
    let aligned = |s: &Squad| s.spline().expect("spline").keys[1];
    let start = screen(aligned(&s));
    let from = s3_rect.min + Vec2::new(start.x as f32, start.y as f32);
    crate::scenes::testing::drag(&ctx, &mut s, &mut camera, from, Vec2::new(4.0, -3.0), 5);
    assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
    let end = screen(aligned(&s));
    // The first frame's movement only starts the drag; the point follows the rest.
    let moved = end - start;
    assert!(moved.x > 10.0 && moved.y < -7.0 && moved.x < 21.0 && moved.y > -16.0, "moved {moved:?}");
    for (i, (now, was)) in s.keys.iter().zip(&before).enumerate() {
        assert_eq!(math::quat_angle_between(*now, *was) > 1e-6, i == 1, "q{i}");
    }
}

#[test]
fn nothing_plays_unless_asked() {
    let s = scene("");
    assert!(!s.is_animating());
}

#[test]
fn panel_and_view_run_for_a_few_frames() {
    crate::scenes::testing::panel_and_view_run::<Squad>(&[
        "",
        "keys=wxyz:1,0,0,0;wxyz:0,1,0,0&method=slerp&proj=ortho",
        "method=spline&show=spline&times=0,0.6,0.7,1",
    ]);
}
