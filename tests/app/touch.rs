//! The app as a finger and a mouse drive it: the step bar walks the lecture as PageDown does
//! (on a phone, a laptop, in an embed and in the route window), a swipe that starts on a
//! slider scrolls the panel while a slide along it moves it, and one wheel notch zooms a view
//! by about 12 %.

use crate::host::{Log, Recorder, glyph_box};
use egui::{Event, Pos2, Rect, Vec2};
use rotlab::app::RotlabApp;
use rotlab::app::harness;
use rotlab::ui::viewport::Orbit;

/// One text the last frame drew: what it says, its glyphs' box and the part its clip shows.
#[derive(Clone, Debug)]
pub struct Text {
    pub text: String,
    pub rect: Rect,
    pub visible: Rect,
    /// Its clip: a scroll area's, or a text field's own.
    pub clip: Rect,
}

impl Text {
    /// Drawn whole: nothing of it clipped.
    pub fn whole(&self) -> bool {
        self.visible.is_positive()
            && self.visible.width() + 0.5 >= self.rect.width()
            && self.visible.height() + 0.5 >= self.rect.height()
    }
}

/// The full app (or an embed) at a size, frame by frame.
pub struct Rig {
    pub ctx: egui::Context,
    pub app: RotlabApp,
    pub log: Log,
    size: Vec2,
    time: f64,
    shapes: Vec<egui::epaint::ClippedShape>,
}

impl Rig {
    /// `state` at `w`×`h` points, settled over a few frames.
    pub fn new(state: &str, w: f32, h: f32, orbit: Orbit) -> Self {
        let ctx = egui::Context::default();
        let log = Log::default();
        let host = Recorder(state.to_owned(), log.clone());
        let app = RotlabApp::with_host(&ctx, Box::new(host), Some("test".into()), orbit);
        let mut rig = Self { ctx, app, log, size: Vec2::new(w, h), time: 0.0, shapes: Vec::new() };
        rig.idle(4);
        rig
    }

    pub fn frame(&mut self, events: Vec<Event>) {
        self.time += 1.0 / 30.0;
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, self.size / self.ctx.zoom_factor())),
            time: Some(self.time),
            events,
            ..Default::default()
        };
        let out = harness::run(&self.ctx, &mut self.app, input);
        self.shapes = out.shapes;
    }

    /// Frames until a transition the last input started (a step's) has ended.
    pub fn settle(&mut self) {
        for _ in 0..100 {
            if !self.app.is_moving() {
                break;
            }
            self.frame(Vec::new());
        }
    }

    pub fn idle(&mut self, frames: usize) {
        for _ in 0..frames {
            self.frame(Vec::new());
        }
    }

    /// The texts of the last frame.
    pub fn texts(&self) -> Vec<Text> {
        let mut out = Vec::new();
        for s in &self.shapes {
            let egui::Shape::Text(t) = &s.shape else { continue };
            if t.galley.text().trim().is_empty() {
                continue;
            }
            let rect = glyph_box(t);
            if rect.is_positive() {
                out.push(Text {
                    text: t.galley.text().to_owned(),
                    rect,
                    visible: rect.intersect(s.clip_rect),
                    clip: s.clip_rect,
                });
            }
        }
        out
    }

    /// The filled rectangles of the last frame (buttons' frames among them), clipped.
    pub fn frames(&self) -> Vec<Rect> {
        self.shapes
            .iter()
            .filter_map(|s| match &s.shape {
                egui::Shape::Rect(r) if r.fill.a() > 0 => Some(r.rect.intersect(s.clip_rect)),
                _ => None,
            })
            .collect()
    }

    /// The visible texts that read exactly `text`, top first.
    pub fn find(&self, text: &str) -> Vec<Text> {
        let mut found: Vec<Text> =
            self.texts().into_iter().filter(|t| t.text == text && t.visible.is_positive()).collect();
        found.sort_by(|a, b| a.rect.top().total_cmp(&b.rect.top()));
        found
    }

    /// The filled frame around `t` (a button's), the smallest one.
    pub fn frame_of(&self, t: &Text) -> Option<Rect> {
        self.frames()
            .into_iter()
            .filter(|f| f.expand(0.5).contains_rect(t.rect))
            .min_by(|a, b| a.area().total_cmp(&b.area()))
    }

    /// A mouse click at `at`.
    pub fn click(&mut self, at: Pos2) {
        let button = |pressed| Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        self.frame(vec![Event::PointerMoved(at)]);
        self.frame(vec![button(true)]);
        self.frame(vec![button(false)]);
        self.idle(2);
        self.settle();
    }

    /// A finger from `from` to `to` in `steps` moves (as a phone's browser reports it: the
    /// touch and the pointer events egui makes of it).
    pub fn swipe(&mut self, from: Pos2, to: Pos2, steps: usize) {
        let touch = |phase, pos| Event::Touch {
            device_id: egui::TouchDeviceId(1),
            id: egui::TouchId(0),
            phase,
            pos,
            force: None,
        };
        let button = |pressed, pos| Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        self.frame(vec![touch(egui::TouchPhase::Start, from), Event::PointerMoved(from), button(true, from)]);
        for k in 1..=steps {
            let at = from + (to - from) * (k as f32 / steps as f32);
            self.frame(vec![touch(egui::TouchPhase::Move, at), Event::PointerMoved(at)]);
        }
        self.frame(vec![touch(egui::TouchPhase::End, to), button(false, to), Event::PointerGone]);
        self.idle(3);
    }

    pub fn key(&mut self, key: egui::Key) {
        self.frame(vec![Event::Key {
            key,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Default::default(),
        }]);
        self.idle(2);
        self.settle();
    }

    /// The text that starts with `prefix`, if one is in sight.
    pub fn label_starting(&self, prefix: &str) -> Option<Text> {
        self.texts().into_iter().find(|t| t.text.starts_with(prefix) && t.visible.is_positive())
    }
}

fn steps_of(name: &str) -> usize {
    rotlab::scenes::REGISTRY.iter().find(|e| e.info.name == name).map_or(0, |e| (e.make)().steps().len())
}

/// Every scene with steps, at a phone's and a laptop's size: Previous, Next and "Step k of n"
/// in sight without scrolling (whole, on screen; 44-point buttons on the phone), and Next and
/// Previous walk exactly as PageDown and PageUp do, each a new history entry.
#[test]
fn the_step_bar_is_in_sight_and_walks_as_page_down_does() {
    let mut all = Vec::new();
    for name in rotlab::scenes::names() {
        let n = steps_of(name);
        for (w, h) in [(360.0, 640.0), (1280.0, 720.0)] {
            let state = format!("scene={name}");
            let mut rig = Rig::new(&state, w, h, Orbit::Fixed);
            let screen = Rect::from_min_size(Pos2::ZERO, Vec2::new(w, h));
            let label = if n > 0 { "Step " } else { "No steps in this scene" };
            let mut bar = Vec::new();
            for want in ["Previous", "Next"] {
                match rig.find(want).last() {
                    Some(t) => bar.push(t.clone()),
                    None => all.push(format!("{name} {w}x{h}: no {want:?} in sight")),
                }
            }
            match rig.label_starting(label) {
                Some(t) => bar.push(t),
                None => all.push(format!("{name} {w}x{h}: no {label:?} label in sight")),
            }
            for t in &bar {
                if !t.whole() || !screen.contains_rect(t.rect) {
                    all.push(format!("{name} {w}x{h}: {:?} is not whole on screen ({:?})", t.text, t.visible));
                }
            }
            if w < 700.0 {
                for t in bar.iter().filter(|t| t.text == "Next") {
                    match rig.frame_of(t) {
                        Some(f) if f.width() + 0.5 >= 44.0 && f.height() + 0.5 >= 44.0 => {}
                        f => all.push(format!("{name} {w}x{h}: Next's frame {f:?} is under 44 points")),
                    }
                }
            }
            let Some(next) = bar.iter().find(|t| t.text == "Next").cloned() else { continue };
            // Next from the scene's own state, then the same state stepped by PageDown.
            let state_before = rig.app.state_string();
            rig.click(next.rect.center());
            let by_button = rig.app.state_string();
            let mut keyed = Rig::new(&state, w, h, Orbit::Fixed);
            keyed.key(egui::Key::PageDown);
            let by_key = keyed.app.state_string();
            if by_button != by_key {
                all.push(format!("{name} {w}x{h}: Next went to {by_button}, PageDown to {by_key}"));
            }
            // At the end of the lecture Next leads nowhere (and says so): no entry then.
            if by_button != state_before && rig.log.borrow().last() != Some(&(by_button.clone(), true)) {
                all.push(format!("{name} {w}x{h}: Next was not a new history entry: {:?}", rig.log.borrow().last()));
            }
            // Previous goes back as PageUp does.
            if let Some(prev) = rig.find("Previous").last().cloned() {
                rig.click(prev.rect.center());
                keyed.key(egui::Key::PageUp);
                if rig.app.state_string() != keyed.app.state_string() {
                    all.push(format!(
                        "{name} {w}x{h}: Previous went to {}, PageUp to {}",
                        rig.app.state_string(),
                        keyed.app.state_string()
                    ));
                }
            }
        }
    }
    assert!(all.is_empty(), "{} step bar problems:\n{}", all.len(), all.join("\n"));
}

/// An embed with steps walks its own scene: the bar is there where it has room, and Next at
/// the scene's last step leads nowhere (the embed stays the scene a course page put there).
#[test]
fn an_embed_walks_its_own_steps_and_stays_its_scene() {
    let name = "gimbal";
    let n = steps_of(name);
    assert!(n > 1, "the gimbal has steps");
    let mut rig = Rig::new(&format!("scene={name}&embed=1"), 640.0, 400.0, Orbit::Fixed);
    for k in 0..n + 2 {
        let Some(next) = rig.find("Next").last().cloned() else { panic!("no Next in a 640×400 embed") };
        rig.click(next.rect.center());
        let state = rig.app.state_string();
        assert!(state.starts_with(&format!("scene={name}")) && state.contains("embed=1"), "after {k} Nexts: {state}");
    }
    let label = rig.label_starting("Step ").map(|t| t.text).unwrap_or_default();
    assert!(label.starts_with(&format!("Step {n} of {n}")), "the embed's walk ends at its last step: {label:?}");
}

/// The route window ("Start here") has the bar too, and each step of a scene is a button
/// that shows it.
#[test]
fn the_route_walks_and_shows_any_step() {
    let mut rig = Rig::new("scene=gimbal", 1280.0, 720.0, Orbit::Fixed);
    let Some(start) = rig.find("Start here").first().cloned() else { panic!("no Start here in the top bar") };
    rig.click(start.rect.center());
    let nexts = rig.find("Next");
    assert_eq!(nexts.len(), 2, "the route window has its own Next (and the caption's): {nexts:?}");
    let before = rig.app.state_string();
    rig.click(nexts[0].rect.center());
    assert_ne!(rig.app.state_string(), before, "the route's Next walked nowhere");
    assert_eq!(rig.find("Next").len(), 2, "walking closed the route");
    // "Step 2" of the first scene with steps shows that step.
    let Some(step) = rig.find("Step 2").first().cloned() else { panic!("no Step 2 button in the route") };
    rig.click(step.rect.center());
    let label = rig.label_starting("Step ").map(|t| t.text).unwrap_or_default();
    assert!(label.starts_with("Step 2 of "), "the route's Step 2 shows {label:?}");
}

/// On a phone the gimbal's panel is mostly sliders: a swipe up that starts on a slider's handle
/// scrolls the panel and leaves the rotation; a slide along the rail moves it.
#[test]
fn a_swipe_on_a_slider_scrolls_the_panel_and_a_slide_moves_it() {
    let mut rig = Rig::new("scene=gimbal", 360.0, 640.0, Orbit::Fixed);
    let panel_top = rig.app.layout().scene.bottom();
    // A slider's handle: a small filled rectangle on a rail (a long thin one), in the panel
    // and well in sight.
    let rects: Vec<Rect> = rig.frames();
    let rails: Vec<&Rect> = rects.iter().filter(|r| r.width() >= 100.0 && r.height() <= 12.0).collect();
    let handles: Vec<Pos2> = rects
        .iter()
        .filter(|h| (12.0..=48.0).contains(&h.width()) && (12.0..=48.0).contains(&h.height()))
        .filter(|h| {
            rails.iter().any(|r| r.x_range().contains(h.center().x) && (h.center().y - r.center().y).abs() < 4.0)
        })
        .map(|h| h.center())
        .filter(|c| c.y > panel_top + 20.0 && c.y < 560.0)
        .collect();
    let Some(&handle) = handles.first() else { panic!("no slider handle in the gimbal's panel at 360×640") };
    let state = rig.app.state_string();
    let marker = |rig: &Rig| {
        rig.texts().into_iter().filter(|t| t.rect.top() > panel_top).map(|t| (t.text, t.rect.top())).collect::<Vec<_>>()
    };
    let before = marker(&rig);
    rig.swipe(handle, handle + Vec2::new(6.0, -120.0), 10);
    assert_eq!(rig.app.state_string(), state, "a swipe up from a slider's handle changed the scene");
    let after = marker(&rig);
    // The panel's rows moved up (the step bar under them stays).
    let moved =
        before.iter().filter_map(|(t, y)| after.iter().find(|(u, _)| u == t).map(|(_, y2)| y - y2)).fold(0.0, f32::max);
    assert!(moved > 60.0, "a swipe up from a slider's handle scrolled the panel by {moved} points");
    // Back to the top, then a slide along the rail.
    let mut rig = Rig::new("scene=gimbal", 360.0, 640.0, Orbit::Fixed);
    rig.swipe(handle, handle + Vec2::new(60.0, 3.0), 10);
    assert_ne!(rig.app.state_string(), state, "a slide along a slider from its handle did not move it");
}

/// One wheel notch over a view zooms it by 10–15 %, whatever unit the platform sends it in.
#[test]
fn one_wheel_notch_zooms_a_view_by_about_twelve_percent() {
    use egui::MouseWheelUnit::{Line, Point};
    for (unit, dy) in [(Point, 100.0), (Point, 200.0), (Line, 1.0), (Line, 3.0)] {
        let mut rig = Rig::new("scene=gimbal", 1280.0, 720.0, Orbit::Interactive);
        let at = rig.app.layout().scene.center();
        rig.frame(vec![Event::PointerMoved(at)]);
        rig.frame(vec![Event::MouseWheel {
            unit,
            delta: Vec2::new(0.0, dy),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: Default::default(),
        }]);
        rig.idle(10);
        let state = rig.app.state_string();
        let zoom: f64 = state
            .split('&')
            .find_map(|kv| kv.strip_prefix("zoom="))
            .and_then(|z| z.split(',').next())
            .and_then(|z| z.parse().ok())
            .unwrap_or(1.0);
        assert!((1.10..=1.15).contains(&zoom), "{unit:?} {dy}: one notch zoomed to {zoom} ({state})");
    }
}
