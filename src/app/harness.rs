//! Drives the app frame by frame, without a window or a GPU: the one harness of the app's unit
//! and integration tests (and of tools that script the app). A frame is laid out exactly as
//! the page lays it out; textures egui asks for are dropped (nothing draws them), time moves on
//! by `step` seconds a frame.

use egui::{Event, FullOutput, Key, Pos2, Rect, Vec2};

use super::{Host, RotlabApp, StaticHost};
use crate::ui::viewport::Orbit;

pub struct Harness {
    pub ctx: egui::Context,
    pub app: RotlabApp,
    /// The screen, in points.
    pub size: Vec2,
    /// Physical pixels per point (2: a phone's or a laptop's high-density screen).
    pub pixels_per_point: f32,
    /// The time of the last frame (s).
    pub time: f64,
    /// Seconds from one frame to the next.
    pub step: f64,
}

impl Harness {
    /// The app showing `state` at 1280×720 points, as on a GPU (views laid out), camera fixed.
    pub fn new(state: &str) -> Self {
        Self::with_host(Box::new(StaticHost(state.to_owned())), Some("test"), Orbit::Fixed)
    }

    /// The app on `host`, with `backend` (`None`: no GPU, so no views) and pointer `orbit`.
    pub fn with_host(host: Box<dyn Host>, backend: Option<&str>, orbit: Orbit) -> Self {
        let ctx = egui::Context::default();
        let app = RotlabApp::with_host(&ctx, host, backend.map(str::to_owned), orbit);
        Self { ctx, app, size: Vec2::new(1280.0, 720.0), pixels_per_point: 1.0, time: 0.0, step: 0.1 }
    }

    /// The same app on a `w`×`h` point screen.
    pub fn sized(mut self, w: f32, h: f32) -> Self {
        self.size = Vec2::new(w, h);
        self
    }

    /// One frame with `events` (keys, pointer, text), `step` seconds after the last.
    pub fn run(&mut self, events: Vec<Event>) -> FullOutput {
        self.time += self.step;
        let mut input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, self.size)),
            time: Some(self.time),
            events,
            ..Default::default()
        };
        input.viewports.entry(egui::ViewportId::ROOT).or_default().native_pixels_per_point =
            Some(self.pixels_per_point);
        run(&self.ctx, &mut self.app, input)
    }

    /// A mouse click at `at` (move there, press, release); returns the frame of the release,
    /// where a button acts (what it copied, for one).
    pub fn click(&mut self, at: Pos2) -> FullOutput {
        let button = |pressed| Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        self.run(vec![Event::PointerMoved(at)]);
        self.run(vec![button(true)]);
        let out = self.run(vec![button(false)]);
        self.settle();
        out
    }

    /// Frames until a transition the last input started (a step's) has ended.
    pub fn settle(&mut self) {
        for _ in 0..200 {
            if !self.app.is_moving() {
                break;
            }
            self.frame();
        }
    }

    /// One frame without input.
    pub fn frame(&mut self) -> FullOutput {
        self.run(Vec::new())
    }

    /// `n` frames without input (the page settling); returns the last one's output.
    pub fn frames(&mut self, n: usize) -> FullOutput {
        for _ in 1..n {
            self.frame();
        }
        self.frame()
    }

    /// Presses `key` (no modifiers) in one frame; returns the state after it (a transition it
    /// started has only begun: [`Self::settle`]).
    pub fn press(&mut self, key: Key) -> String {
        self.run(vec![key_event(key, true)]);
        self.app.state_string()
    }

    /// The app's state now (URL-hash grammar).
    pub fn state(&self) -> String {
        self.app.state_string()
    }
}

/// Lays out one frame of `app` on `ctx` from `input`, dropping the textures egui asks for
/// (nothing draws them here).
pub fn run(ctx: &egui::Context, app: &mut RotlabApp, input: egui::RawInput) -> FullOutput {
    let mut out = ctx.run_ui(input, |ui| app.ui_root(ui));
    out.textures_delta.clear();
    out
}

/// A key going down (`pressed`) or up, without modifiers.
pub fn key_event(key: Key, pressed: bool) -> Event {
    Event::Key { key, physical_key: None, pressed, repeat: false, modifiers: Default::default() }
}
