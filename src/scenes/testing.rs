//! Test support for scenes: run a scene's view for one egui frame with synthetic input.

use super::{Scene, SceneCx};
use crate::render::Camera;
use crate::spec::hash::HashState;
use crate::ui::Theme;
use crate::ui::viewport::{Orbit, ViewCameras};
use egui::{Pos2, Vec2};

/// Runs `f` with interactive view cameras whose shared orbit is `camera`'s orientation, and
/// writes the orbit back (so a test can tell whether a drag orbited).
fn with_cameras(camera: &mut Camera, f: impl FnOnce(&mut ViewCameras)) {
    let mut cameras = ViewCameras::default();
    cameras.orbit = camera.world_from_camera;
    cameras.begin_frame(Orbit::Interactive, None);
    f(&mut cameras);
    camera.world_from_camera = cameras.orbit;
}

/// Runs `scene.view` over an 800×600 screen for one frame with `events` at app time `time`.
pub fn frame(ctx: &egui::Context, scene: &mut dyn Scene, camera: &mut Camera, events: Vec<egui::Event>, time: f64) {
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0))),
        time: Some(time),
        events,
        ..Default::default()
    };
    let mut out = ctx.run_ui(input, |ui| {
        let rect = ui.max_rect();
        with_cameras(camera, |cameras| {
            let mut cx = SceneCx { theme: Theme { dark: false }, cameras, time };
            scene.view(ui, rect, &mut cx);
        });
    });
    out.textures_delta.clear();
}

/// A primary-button press or release at `pos`.
pub fn button(pos: Pos2, pressed: bool) -> egui::Event {
    egui::Event::PointerButton { pos, button: egui::PointerButton::Primary, pressed, modifiers: Default::default() }
}

/// A primary-button drag from `from` by `step` per frame for `frames` frames, then release.
pub fn drag(ctx: &egui::Context, scene: &mut dyn Scene, camera: &mut Camera, from: Pos2, step: Vec2, frames: usize) {
    frame(ctx, scene, camera, vec![egui::Event::PointerMoved(from)], 0.0);
    frame(ctx, scene, camera, vec![button(from, true)], 0.1);
    let mut p = from;
    for k in 0..frames {
        p += step;
        frame(ctx, scene, camera, vec![egui::Event::PointerMoved(p)], 0.2 + 0.05 * k as f64);
    }
    frame(ctx, scene, camera, vec![button(p, false)], 0.2 + 0.05 * frames as f64 + 0.05);
}

/// Reads `state` into `scene` and returns the notes (bad values) it reported.
pub fn read(scene: &mut dyn Scene, state: &str) -> Vec<String> {
    let mut notes = Vec::new();
    scene.read_state(&HashState::parse(state), &mut notes);
    notes
}

/// A scene of type `T` read from `state`, asserting the state had no bad values.
pub fn scene<T: Scene + Default>(state: &str) -> T {
    let mut s = T::default();
    let notes = read(&mut s, state);
    assert!(notes.is_empty(), "{state}: {notes:?}");
    s
}

/// Runs the panel (in a side panel) and the view of a scene read from each of `states` for a
/// few frames: nothing panics, the states are valid, and nothing plays on load.
pub fn panel_and_view_run<T: Scene + Default>(states: &[&str]) {
    let ctx = egui::Context::default();
    for state in states {
        let mut s: T = scene(state);
        let mut camera = Camera::default();
        for i in 0..3 {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(Pos2::ZERO, Vec2::new(900.0, 600.0))),
                time: Some(f64::from(i)),
                ..Default::default()
            };
            let mut out = ctx.run_ui(input, |ui| {
                egui::Panel::left("panel").show(ui, |ui| s.panel(ui, &Theme { dark: false }));
                let rect = ui.max_rect();
                with_cameras(&mut camera, |cameras| {
                    let mut cx = SceneCx { theme: Theme { dark: true }, cameras, time: f64::from(i) };
                    s.view(ui, rect, &mut cx);
                });
            });
            out.textures_delta.clear();
        }
        assert!(!s.is_animating(), "{state}: plays on load");
    }
}
