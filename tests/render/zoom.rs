//! The view owns the camera: in every scene, a pinch (or Ctrl+wheel), the wheel and `+`/`−`
//! over a 3-D or S³ view zoom that view, the picture changes and stays changed on the next
//! frame (no scene overwrites the user's zoom), and the zoom is in the URL state. A finger
//! that rests on a view before it moves still orbits it (no long press takes the drag).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use egui::{Event, Rect};
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::render::offscreen::HeadlessGpu;
use rotlab::ui::offscreen::{OffscreenRenderer, OffscreenTarget, RenderOptions};
use rotlab::ui::viewport::{Orbit, placed_labels};

const W: u32 = 1280;
const H: u32 = 800;

struct Rig {
    gpu: HeadlessGpu,
    off: OffscreenRenderer,
    target: OffscreenTarget,
    ctx: egui::Context,
    app: RotlabApp,
    time: f64,
}

impl Rig {
    fn new(state: &str) -> Option<Self> {
        let gpu = crate::common::or_skip(HeadlessGpu::new())?;
        let off = OffscreenRenderer::new(&gpu.device);
        let opts = RenderOptions { width: W, height: H, pixels_per_point: 1.0, dark: false };
        let target = OffscreenTarget::new(&gpu.device, &opts).expect("a valid size");
        let ctx = egui::Context::default();
        ctx.set_theme(egui::Theme::Light);
        let app = RotlabApp::with_host(
            &ctx,
            Box::new(StaticHost(state.to_owned())),
            Some("vulkan".into()),
            Orbit::Interactive,
        );
        Some(Self { gpu, off, target, ctx, app, time: 0.0 })
    }

    /// One frame with `events`; returns the picture (RGBA8).
    fn frame(&mut self, events: Vec<Event>) -> Vec<u8> {
        self.time += 1.0 / 60.0;
        let Self { gpu, off, target, ctx, app, time } = self;
        off.frame_with_events(&gpu.device, &gpu.queue, ctx, target, *time, 1, events, |ui| app.ui_root(ui));
        gpu.read_rgba8(target.texture()).expect("read back")
    }

    /// The 3-D views of the last frame, in the order the scene drew them.
    fn views(&self) -> Vec<Rect> {
        placed_labels(&self.ctx).views.iter().map(|v| v.rect).collect()
    }
}

/// Fraction of the pixels inside `r` (points = pixels here) that differ between `a` and `b`.
fn changed(a: &[u8], b: &[u8], r: Rect) -> f64 {
    let (x0, y0) = (r.min.x.max(0.0) as usize, r.min.y.max(0.0) as usize);
    let (x1, y1) = ((r.max.x as usize).min(W as usize), (r.max.y as usize).min(H as usize));
    let mut n = 0usize;
    let mut diff = 0usize;
    for y in y0..y1 {
        for x in x0..x1 {
            let i = (y * W as usize + x) * 4;
            n += 1;
            if (0..3).any(|c| a[i + c].abs_diff(b[i + c]) > 8) {
                diff += 1;
            }
        }
    }
    diff as f64 / n.max(1) as f64
}

/// Settles a scene (layout, first frames), returning the picture and its views.
fn settled(rig: &mut Rig) -> (Vec<u8>, Vec<Rect>) {
    for _ in 0..3 {
        rig.frame(Vec::new());
    }
    let a = rig.frame(Vec::new());
    let b = rig.frame(Vec::new());
    let views = rig.views();
    for r in &views {
        assert!(changed(&a, &b, *r) < 0.001, "the picture is not still before any input ({r:?})");
    }
    (b, views)
}

/// Zooms view `r` with `events` (the pointer moved over it a frame before) and checks that the
/// view changed, stays changed a frame later, and that the zoom is in the state.
fn zoom_and_check(rig: &mut Rig, name: &str, before: &[u8], r: Rect, i: usize, events: Vec<Event>, how: &str) {
    rig.frame(vec![Event::PointerMoved(r.center())]);
    rig.frame(events);
    let after = rig.frame(Vec::new());
    let later = rig.frame(Vec::new());
    let moved = changed(before, &after, r);
    assert!(moved > 0.01, "{name}: {how} over view {i} changed only {:.3} % of it", moved * 100.0);
    assert!(changed(&after, &later, r) < 0.001, "{name}: view {i} did not stay zoomed a frame later ({how})");
    let state = rig.app.state_string();
    assert!(state.contains("zoom="), "{name}: {how} is not in the state: {state}");
}

#[test]
fn a_pinch_zooms_every_view_of_every_scene_and_stays() {
    let names: Vec<&str> = rotlab::scenes::names().collect();
    let mut report = Vec::new();
    for name in &names {
        let Some(mut rig) = Rig::new(&format!("scene={name}")) else { return };
        let (before, views) = settled(&mut rig);
        assert!(!views.is_empty(), "{name}: no 3-D view drawn");
        for (i, r) in views.iter().enumerate() {
            zoom_and_check(&mut rig, name, &before, *r, i, vec![Event::Zoom(1.6)], "a pinch");
            let state = rig.app.state_string();
            let zoom = state.split('&').find_map(|kv| kv.strip_prefix("zoom=")).unwrap_or_default().to_owned();
            assert_eq!(zoom.split(',').nth(i), Some("1.6"), "{name}: view {i}'s zoom in the state: {state}");
            report.push(format!(
                "{name} view {i}: {:.1} % changed",
                changed(&before, &rig.frame(Vec::new()), *r) * 100.0
            ));
            // Back to the scene's own framing for the next view.
            rig.app.apply_state(&format!("scene={name}"), rig.time);
            settled(&mut rig);
        }
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn the_wheel_and_plus_minus_zoom_the_view_under_the_pointer() {
    for name in ["slerp", "gimbal"] {
        let Some(mut rig) = Rig::new(&format!("scene={name}")) else { return };
        let (before, views) = settled(&mut rig);
        let r = views[0];
        // The wheel scrolls smoothly over a few frames.
        rig.frame(vec![Event::PointerMoved(r.center())]);
        rig.frame(vec![Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, 120.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers: Default::default(),
        }]);
        for _ in 0..30 {
            rig.frame(Vec::new());
        }
        let after = rig.frame(Vec::new());
        assert!(changed(&before, &after, r) > 0.01, "{name}: the wheel did not zoom view 0");
        for other in &views[1..] {
            assert!(changed(&before, &after, *other) < 0.001, "{name}: the wheel over view 0 changed another view");
        }
        // + and − by keyboard, over the view: − undoes +.
        let key =
            |k| Event::Key { key: k, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() };
        let z0 = rig.app.state_string();
        rig.frame(vec![key(egui::Key::Plus)]);
        let z1 = rig.app.state_string();
        assert_ne!(z0, z1, "{name}: + did not zoom");
        rig.frame(vec![key(egui::Key::Minus)]);
        assert_eq!(rig.app.state_string(), z0, "{name}: − did not undo +");
    }
}

#[test]
fn a_zoomed_link_opens_zoomed_and_bad_zoom_values_fall_back() {
    let Some(mut rig) = Rig::new("scene=gimbal") else { return };
    let (plain, views) = settled(&mut rig);
    rig.app.apply_state("scene=gimbal&zoom=2", rig.time);
    let (zoomed, _) = settled(&mut rig);
    assert!(changed(&plain, &zoomed, views[0]) > 0.01, "zoom=2 in the link did not zoom");
    assert!(rig.app.state_string().ends_with("&zoom=2"), "{}", rig.app.state_string());
    // Double-click in the view (away from the rings) goes back to the scene's framing.
    let corner = views[0].min + egui::vec2(30.0, 30.0);
    let click = |pressed| Event::PointerButton {
        pos: corner,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    rig.frame(vec![Event::PointerMoved(corner)]);
    rig.frame(vec![click(true), click(false)]);
    rig.frame(vec![click(true), click(false)]);
    let (reset, _) = settled(&mut rig);
    assert!(!rig.app.state_string().contains("zoom"), "double-click kept the zoom: {}", rig.app.state_string());
    assert!(changed(&plain, &reset, views[0]) < 0.001, "double-click did not restore the framing");
    for bad in ["zoom=0", "zoom=nan", "zoom=9", "zoom=1,,2", "zoom=a"] {
        rig.app.apply_state(&format!("scene=gimbal&{bad}"), rig.time);
        // The bad value is said in a note over the view, gone after ten seconds.
        let noted = rig.frame(Vec::new());
        rig.frame(Vec::new());
        assert!(changed(&plain, &noted, views[0]) > 0.0005, "{bad}: no note");
        rig.time += 11.0;
        let (pic, _) = settled(&mut rig);
        let moved = changed(&plain, &pic, views[0]);
        assert!(moved < 0.001, "{bad}: the view is not at the scene's framing ({moved}): {}", rig.app.state_string());
        assert!(!rig.app.state_string().contains("zoom"), "{bad} was kept");
    }
}

#[test]
fn a_finger_that_rests_on_a_view_before_it_moves_still_orbits_it() {
    let Some(mut rig) = Rig::new("scene=representations") else { return };
    let (_, views) = settled(&mut rig);
    let start = rig.app.state_string();
    let at = views[0].center();
    let touch =
        |phase, pos| Event::Touch { device_id: egui::TouchDeviceId(1), id: egui::TouchId(7), phase, pos, force: None };
    let button = |pos, pressed| Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    rig.frame(vec![touch(egui::TouchPhase::Start, at), Event::PointerMoved(at), button(at, true)]);
    // Resting 1.5 s, past egui's 0.8 s long press, frame after frame.
    for _ in 0..6 {
        rig.time += 0.25;
        rig.frame(vec![touch(egui::TouchPhase::Move, at)]);
    }
    let mut p = at;
    for _ in 0..8 {
        p += egui::vec2(12.0, 0.0);
        rig.frame(vec![touch(egui::TouchPhase::Move, p), Event::PointerMoved(p)]);
    }
    rig.frame(vec![touch(egui::TouchPhase::End, p), button(p, false)]);
    let end = rig.app.state_string();
    assert!(end.contains("cam="), "a resting finger's drag did not orbit: {start} → {end}");
    assert_ne!(start, end, "a resting finger's drag did not orbit");
}

#[test]
fn an_arcball_drag_turns_from_where_the_button_went_down() {
    // egui decides on a drag only after a few points of movement; the arcball must still turn
    // by the whole arc from the press (twice the arc: 2·asin(d/R) for a drag of d from the centre).
    let Some(mut rig) = Rig::new("scene=arcball&rot=wxyz:1,0,0,0") else { return };
    let (_, views) = settled(&mut rig);
    let v = views[0];
    let r = 0.5 * 0.86 * v.width().min(v.height());
    let at = v.center();
    let button = |pos, pressed| Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    rig.frame(vec![Event::PointerMoved(at), button(at, true)]);
    let d = 0.3 * r;
    let mut p = at;
    // Steps of about 2 points, as a slow hand moves: the first few are under egui's drag distance.
    let n = (d / 2.0).ceil() as usize;
    for _ in 0..n {
        p += egui::vec2(d / n as f32, 0.0);
        rig.frame(vec![Event::PointerMoved(p)]);
    }
    rig.frame(vec![button(p, false)]);
    let state = rig.app.state_string();
    let rot = state.split('&').find_map(|kv| kv.strip_prefix("rot=")).expect("rot in the state");
    let first = rot.split(';').next().unwrap().trim_start_matches("wxyz:");
    let w: f64 = first.split(',').next().unwrap().parse().unwrap();
    let turned = (2.0 * w.abs().min(1.0).acos()).to_degrees();
    let want = (2.0 * f64::from(0.3f32).asin()).to_degrees();
    assert!((turned - want).abs() < 0.5, "the drag turned {turned:.2}°, the whole arc is {want:.2}° ({state})");
}
