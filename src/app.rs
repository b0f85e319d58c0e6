//! The app shell shared by the desktop, the browser and headless rendering: scene picker,
//! side panel, viewport, caption, notes; the URL-hash state in and out.

use crate::render::readback::Readback;
use crate::render::{Camera, RenderError};
use crate::scenes::{self, Scene, SceneCx, SceneInfo};
use crate::spec::hash::HashState;
use crate::spec::rotation::format_quat_spec;
use crate::ui::offscreen::{OffscreenRenderer, OffscreenTarget, RenderOptions};
use crate::ui::viewport::{KeyZoom, Orbit, ViewCameras, ZOOM_RANGE};
use crate::ui::{GpuViews, Theme};
use eframe::egui_wgpu;
use egui::{Align2, Color32, RichText, Ui};

pub mod exercises;
pub mod guide;
pub mod steps;

/// Where the app lives: the page, the desktop or a headless render.
pub trait Host {
    /// The state to start from (URL-hash grammar, without `#`).
    fn initial_state(&mut self) -> String;
    /// Called once with the egui context (so listeners can request repaints).
    fn attach(&mut self, _ctx: &egui::Context) {}
    /// A new state from outside (hash edit, parent message), if any arrived.
    fn take_incoming(&mut self) -> Option<String> {
        None
    }
    /// The current state, after every frame (the host skips unchanged values). `new_entry`: the
    /// change is a navigation (a scene, a preset or step) that Back should return from; otherwise
    /// (drags, slider runs) it replaces the current entry.
    fn publish(&mut self, _state: &str, _new_entry: bool) {}
    /// The layout of the frame just drawn (`Layout::to_json`), on every frame: the host writes it
    /// where tests and course pages read it (the page's `data-rotlab-layout`) when it changed.
    fn publish_layout(&mut self, _json: &str) {}
    /// The student's exercise progress saved by this host (JSON), if any.
    fn load_progress(&mut self) -> Option<String> {
        None
    }
    /// Saves the exercise progress (the web: the browser's localStorage).
    fn save_progress(&mut self, _json: &str) {}
    /// An answer a course page sent for the open exercise (`rotlab:answer`), if one arrived.
    fn take_answer(&mut self) -> Option<String> {
        None
    }
    /// Tells a course page about an attempt (`rotlab:exercise`, the JSON object).
    fn report_exercise(&mut self, _json: &str) {}
    /// The first frame has been drawn with `backend` (`webgpu`, `webgl2`, `vulkan`, …).
    fn first_frame(&mut self, _backend: &str) {}
    /// Frame `n` (counting from 1) has been laid out; lets benchmarks count repaints.
    fn frame_done(&mut self, _n: u64) {}
    /// The address of the page without its hash (for Share and Embed), where there is one.
    fn page_url(&self) -> Option<String> {
        None
    }
    /// Mirrors the scene's key values as text for screen readers (a DOM live region on the web).
    fn announce(&mut self, _text: &str) {}
    /// True while the view is scrolled out of sight (an embed below the fold): animation pauses,
    /// and the host must request a repaint when this turns false again.
    fn is_offscreen(&self) -> bool {
        false
    }
    /// Enters or leaves full screen (the page's element on the web, the window on the desktop).
    fn toggle_fullscreen(&mut self, ctx: &egui::Context) {
        let on = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
        ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
    }
    /// Watches the GPU device for loss (driver reset, tab in the background too long) so the
    /// user is told instead of left with a dead canvas.
    fn watch_device(&mut self, _device: &wgpu::Device) {}
    /// Saves an exported file (the web downloads it; the desktop writes it to the working
    /// directory). Returns where it went, in words.
    fn save_file(&mut self, name: &str, _bytes: &[u8]) -> Result<String, RenderError> {
        Err(RenderError::io(format_args!("save {name}"), std::io::ErrorKind::Unsupported.into()))
    }
    /// Saves an exported image (`rgba`: `width`×`height` sRGB RGBA8, tightly packed) as PNG:
    /// by default encoded here and given to [`Host::save_file`]. The web host has the browser
    /// encode it, so the wasm carries no PNG encoder (about 25 KB gzip).
    fn save_png(&mut self, name: &str, width: u32, height: u32, rgba: &[u8]) -> Result<String, RenderError> {
        #[cfg(not(target_arch = "wasm32"))]
        return self.save_file(name, &crate::render::readback::encode_png(width, height, rgba)?);
        #[cfg(target_arch = "wasm32")]
        {
            let _ = (width, height, rgba);
            Err(RenderError::io(format_args!("save {name}"), std::io::ErrorKind::Unsupported.into()))
        }
    }
}

/// A host with a fixed start state and no outside world (headless renders, tests).
pub struct StaticHost(pub String);

impl Host for StaticHost {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
}

/// A visible, non-blocking message (bad URL values and the like).
struct Note {
    text: String,
    /// App time (s) after which it is gone.
    until: f64,
}

pub struct RotlabApp {
    /// One slot per registry entry, built when first shown and kept for the session, so leaving
    /// a scene and coming back finds it as it was.
    scenes: Vec<Option<Box<dyn Scene>>>,
    /// Each scene's own orbit and per-view zoom, kept like the scene.
    cameras: Vec<ViewCameras>,
    /// The step the presenter's walk last showed in each scene (where it goes on from when the
    /// scene's state has since left its steps).
    walked: Vec<Option<usize>>,
    /// The last change was a navigation: the next publish makes a new history entry.
    new_entry: bool,
    /// Presenter mode: the arrow keys (with no widget focused) step like PageUp/PageDown.
    presenter: bool,
    /// The help overlay ("?" / F1) is open.
    help_open: bool,
    /// The widget that had keyboard focus when the help opened (it gets it back on Esc).
    focus_before_help: Option<egui::Id>,
    /// What an embed shows of the controls (`controls` in the URL).
    controls: Controls,
    /// Embed mode draws the "open in rotlab" link and the step bar (not in exported images,
    /// where they are dead).
    open_link: bool,
    /// The side panel is hidden (H), leaving the view the whole width for a projector.
    panel_hidden: bool,
    current: usize,
    embed: bool,
    notes: Vec<Note>,
    host: Box<dyn Host>,
    /// Backend name once known (`None` without wgpu: then no 3-D view is possible).
    backend: Option<String>,
    /// Frames drawn so far: egui may lay one frame out twice (a discarded first pass, e.g. for a
    /// new grid), and that is still one frame, so only first passes count.
    frames: u64,
    /// Orbit control (off for headless renders).
    orbit: Orbit,
    start_time: Option<f64>,
    /// The `<iframe>` snippet window, when open.
    embed_snippet: Option<String>,
    /// Last text given to [`Host::announce`], and when (app time, s).
    announced: (String, f64),
    /// The app's own GPU (for Export PNG), when running in eframe on wgpu.
    render_state: Option<egui_wgpu::RenderState>,
    /// Frames still to draw after a scene switch, so the view pool frees the old scene's
    /// targets now rather than at the next input (see `viewport::KEEP_FRAMES`).
    settle_frames: u64,
    /// The scene changed since the last frame (its first frame frees the old scene's targets).
    new_scene: bool,
    export: Export,
    /// Where the last frame put things.
    layout: Layout,
    /// The exercise being worked on (`ex`, `seed` in the URL), if any.
    exercise: Option<exercises::Session>,
    /// The student's progress in this browser.
    progress: exercises::Progress,
    /// "Start here" and the glossary.
    guide: guide::Guide,
    /// `backend=webgpu|webgl2` from the link: the loader's choice, kept in the state so a
    /// reload or a shared link forces the same backend.
    forced_backend: Option<&'static str>,
    /// A widget had keyboard focus as this frame began (see `typing`).
    focus_at_start: bool,
}

/// Where the last frame put the scene, its views and the side panel (points): for layout tests
/// and the page's `data-rotlab-layout`.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The scene's area: its views, plots and readouts.
    pub scene: egui::Rect,
    /// The 3-D views, in view order.
    pub views: Vec<egui::Rect>,
    /// The side panel beside it (an embed's strip of controls under it), where there is one.
    pub side_panel: Option<egui::Rect>,
}

impl Default for Layout {
    fn default() -> Self {
        Self { scene: egui::Rect::NOTHING, views: Vec::new(), side_panel: None }
    }
}

impl Layout {
    /// The spec's `data-rotlab-layout`: `{"views": [[x, y, w, h], …], "panel": [x, y, w, h] |
    /// null}`, in CSS pixels (points times the page's zoom factor), rounded to tenths.
    pub fn to_json(&self, zoom: f32) -> String {
        let r = |r: &egui::Rect| {
            let v = [r.min.x, r.min.y, r.width(), r.height()].map(|x| (f64::from(x * zoom) * 10.0).round() / 10.0);
            format!("[{},{},{},{}]", v[0], v[1], v[2], v[3])
        };
        let views: Vec<String> = self.views.iter().map(r).collect();
        let panel = self.side_panel.as_ref().map_or_else(|| "null".to_owned(), r);
        format!("{{\"views\":[{}],\"panel\":{panel}}}", views.join(","))
    }
}

/// What an embed shows under its view (`controls=none|min|full`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Controls {
    /// The view alone.
    None,
    /// The scene's essential controls and readout (the default).
    Min,
    /// The scene's whole panel.
    Full,
}

impl Controls {
    const NAMES: [&'static str; 3] = ["none", "min", "full"];

    fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    fn from_name(s: &str) -> Self {
        match s {
            "none" => Self::None,
            "full" => Self::Full,
            _ => Self::Min,
        }
    }
}

/// Export PNG: the chosen size, the window, and a read-back in flight.
struct Export {
    window_open: bool,
    size: [u32; 2],
    offscreen: Option<OffscreenRenderer>,
    pending: Option<(Readback, String)>,
}

/// Export sizes offered (physical pixels): projector, full HD, a course-page iframe, 4K.
const EXPORT_SIZES: [[u32; 2]; 4] = [[1280, 720], [1920, 1080], [400, 300], [3840, 2160]];

/// The least height (points) of an embed with the step bar (a 400×300 one keeps its view),
/// and the least its view must have left over its controls to take the bar as well.
const EMBED_HEIGHT_WITH_STEP_BAR: f32 = 360.0;
const EMBED_VIEW_WITH_STEP_BAR: f32 = 220.0;

/// The help window's egui id (tests look for it).
pub const HELP_WINDOW_ID: &str = "rotlab help";

/// The caption while a predict or compute question is open (see `RotlabApp::caption`).
const QUESTION_CAPTION: &str = "What the views show is explained here once you answer the question or show \
    its solution.";

/// The help overlay's key table: key, what it does.
pub const HELP_KEYS: &[(&str, &str)] = &[
    (
        "PageDown / PageUp",
        "next / previous step of the lecture (as the Next / Previous buttons): every step of this scene, then \
         the next scene from its first step",
    ),
    ("P", "presenter mode on/off: then → / ← step too (when no control has focus)"),
    ("F2", "large type, for the back of a lecture hall"),
    ("H", "hide / show the side panel"),
    ("F", "full screen on/off"),
    ("? or F1", "this help (Esc closes it)"),
    ("Tab, Enter, Space", "move between controls and press them; arrows move a focused slider"),
    ("drag / wheel, pinch", "turn the camera / zoom the view under the pointer; double-click resets it"),
    ("+ / −", "zoom the view under the pointer (every view when it is over none)"),
];

/// Below this width (points) the side panel moves under the view (phones, narrow iframes).
const NARROW: f32 = 700.0;

fn backend_name(info: &wgpu::AdapterInfo) -> String {
    match info.backend {
        wgpu::Backend::BrowserWebGpu => "webgpu".to_owned(),
        wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "webgl2".to_owned(),
        b => format!("{b:?}").to_lowercase(),
    }
}

impl RotlabApp {
    /// The app inside eframe: installs the GPU resources when wgpu is available.
    pub fn new(cc: &eframe::CreationContext<'_>, host: Box<dyn Host>) -> Self {
        let backend = cc.wgpu_render_state.as_ref().map(|rs| {
            GpuViews::install(&rs.device, &mut rs.renderer.write(), rs.target_format);
            backend_name(&rs.adapter.get_info())
        });
        let mut app = Self::with_host(&cc.egui_ctx, host, backend, Orbit::Interactive);
        if let Some(rs) = &cc.wgpu_render_state {
            app.host.watch_device(&rs.device);
        }
        app.render_state = cc.wgpu_render_state.clone();
        app
    }

    /// The app with an explicit backend name (headless renders install `GpuViews` themselves).
    pub fn with_host(ctx: &egui::Context, mut host: Box<dyn Host>, backend: Option<String>, orbit: Orbit) -> Self {
        crate::fonts::install(ctx);
        legible_style(ctx);
        resting_finger_drags(ctx);
        host.attach(ctx);
        let initial = host.initial_state();
        let mut app = Self {
            scenes: scenes::REGISTRY.iter().map(|_| None).collect(),
            cameras: vec![ViewCameras::default(); scenes::REGISTRY.len()],
            walked: vec![None; scenes::REGISTRY.len()],
            new_entry: false,
            presenter: false,
            help_open: false,
            focus_before_help: None,
            controls: Controls::Min,
            open_link: true,
            panel_hidden: false,
            current: 0,
            embed: false,
            notes: Vec::new(),
            host,
            backend,
            frames: 0,
            orbit,
            start_time: None,
            embed_snippet: None,
            announced: (String::new(), f64::NEG_INFINITY),
            render_state: None,
            settle_frames: 0,
            new_scene: false,
            export: Export { window_open: false, size: EXPORT_SIZES[0], offscreen: None, pending: None },
            layout: Layout::default(),
            exercise: None,
            progress: exercises::Progress::default(),
            guide: guide::Guide::default(),
            forced_backend: None,
            focus_at_start: false,
        };
        app.progress = app.host.load_progress().map(|j| exercises::Progress::from_json(&j)).unwrap_or_default();
        app.apply_state(&initial, 0.0);
        app
    }

    /// Applies a URL-hash state: unknown keys warn on the console, bad values show a note
    /// and fall back to their defaults.
    pub fn apply_state(&mut self, text: &str, now: f64) {
        let state = with_exercise_setup(HashState::parse(text));
        let mut notes: Vec<String> = state.issues.clone();
        // One rule for the scene, checked against the registry (the spec's default, `slerp`,
        // for a missing or unknown name).
        let (scene, issue) = scenes::from_state(&state);
        if let Some(e) = issue {
            notes.push(format!("{e} (showing {})", scenes::REGISTRY[scene].info.name));
        }
        if scene != self.current {
            self.leaving_scene();
        }
        self.current = scene;
        let known: Vec<&str> = (self.info().keys)();
        for key in state.unknown_keys(&known) {
            log::warn!("rotlab: ignoring unknown URL key {key:?}");
        }
        self.embed = match state.get_bool("embed") {
            Some(Ok(b)) => b,
            Some(Err(e)) => {
                notes.push(e.to_string());
                false
            }
            None => false,
        };
        self.forced_backend = match state.get_choice("backend", &["webgpu", "webgl2"]) {
            Some(Ok(b)) => Some(b),
            Some(Err(e)) => {
                notes.push(format!("{e} (the page chose the backend itself)"));
                None
            }
            None => None,
        };
        self.controls = match state.get_choice("controls", &Controls::NAMES) {
            Some(Ok(c)) => Controls::from_name(c),
            Some(Err(e)) => {
                notes.push(e.to_string());
                Controls::Min
            }
            None => Controls::Min,
        };
        let mut cameras = ViewCameras::default();
        if state.get("cam").is_some() {
            cameras.orbit = scenes::read_rotation(&state, "cam", Camera::default_orientation(), &mut notes);
            cameras.orbit_moved = true;
        }
        match state.get_f64_list_in("zoom", ZOOM_RANGE) {
            Some(Ok(zoom)) => zoom.iter().enumerate().for_each(|(i, &z)| cameras.set_zoom(i, z)),
            Some(Err(e)) => notes.push(format!("{e} (using the scene's framing)")),
            None => {}
        }
        self.cameras[self.current] = cameras;
        self.scene().read_state(&state, &mut notes);
        self.open_exercise(&state, now, &mut notes);
        for n in notes {
            log::warn!("rotlab: {n}");
            self.notes.push(Note { text: n, until: now + 10.0 });
        }
    }

    /// `ex=ID&seed=N` in `state`: opens that exercise (the one open already keeps its attempts),
    /// or says why not; without `ex` none is open.
    fn open_exercise(&mut self, state: &HashState, now: f64, notes: &mut Vec<String>) {
        match crate::exercise::from_hash(state) {
            None => self.exercise = None,
            Some(Err(e)) => {
                notes.push(e);
                self.exercise = None;
            }
            Some(Ok(p)) if p.scene != self.info().name => {
                notes.push(format!("ex={}: an exercise of the {} scene, not this one", p.id, p.scene));
                self.exercise = None;
            }
            Some(Ok(p)) => {
                let graded = crate::exercise::graded_seed(state).unwrap_or_else(|e| {
                    notes.push(e);
                    None
                });
                let same = self.exercise.as_ref().is_some_and(|s| s.problem.id == p.id && s.problem.seed == p.seed);
                if same {
                    if let Some(s) = self.exercise.as_mut() {
                        s.graded = graded;
                    }
                } else {
                    self.exercise = Some(exercises::Session::open(p, now, &self.progress, graded));
                }
            }
        }
    }

    /// Opens an exercise's own link (a new seed, the reveal, the graded one) as the page is set
    /// up now: an embed stays an embed with its controls and backend, a lock stays on.
    fn open_exercise_link(&mut self, link: &str, graded: Option<u64>, now: f64) {
        let mut state = HashState::parse(link);
        self.write_app_keys(&mut state);
        if let Some(g) = graded {
            state.set("lock", "1");
            if state.get("seed").and_then(|s| crate::exercise::parse_seed(s).ok()) != Some(g) {
                state.set("graded", &g.to_string());
            }
        }
        self.apply_state(&state.to_hash_string(), now);
        self.new_entry = true;
    }

    /// Does what the exercise card asked.
    fn exercise_action(&mut self, action: exercises::Action, now: f64) {
        use exercises::Action;
        let Some(s) = self.exercise.as_mut() else { return };
        match action {
            Action::Check(answer) => self.submit_answer(&answer, now),
            Action::CheckView => {
                let state = self.state_string();
                self.submit_answer(&state, now);
            }
            Action::Hint => {
                s.hint(&mut self.progress);
                self.host.save_progress(&self.progress.to_json());
            }
            Action::Reveal => {
                s.reveal(&mut self.progress);
                let (reveal, graded) = (s.problem.reveal.clone(), s.graded);
                self.host.save_progress(&self.progress.to_json());
                self.open_exercise_link(&reveal, graded, now);
            }
            Action::Another => {
                let mut next = crate::exercise::next_seed(s.problem.seed);
                if Some(next) == s.graded {
                    next = crate::exercise::next_seed(next);
                }
                let graded = s.graded;
                if let Ok(p) = crate::exercise::problem(s.problem.id, next) {
                    self.open_exercise_link(&p.link, graded, now);
                }
            }
            Action::Graded => {
                let graded = s.graded;
                if let Some(p) = graded.and_then(|g| crate::exercise::problem(s.problem.id, g).ok()) {
                    self.open_exercise_link(&p.link, graded, now);
                }
            }
            Action::Close => self.exercise = None,
        }
    }

    /// Whether an open question (see [`exercises::Session::is_open_question`]) hides the
    /// scene's readouts.
    fn question_open(&self) -> bool {
        self.exercise.as_ref().is_some_and(exercises::Session::is_open_question)
    }

    /// The caption under the views: the scene's (its step's), or while a question is open a
    /// line saying where it went — a scene's caption is its lesson, which is what the question
    /// asks about (quat-product's trap, nlerp's fast middle, the slide's worked example).
    fn caption(&mut self) -> &'static str {
        if self.question_open() { QUESTION_CAPTION } else { self.scene().caption() }
    }

    /// The scene's side panel, or while a question is open a line saying where it went.
    fn scene_panel(&mut self, ui: &mut Ui, theme: &Theme) {
        if self.question_open() {
            ui.label(
                RichText::new("The scene's controls and readouts come back once you answer or show the solution.")
                    .small(),
            );
        } else {
            self.scene().panel(ui, theme);
        }
    }

    /// "Start here" and the glossary, when open; the scene is marked visited for the route.
    fn guide_windows(&mut self, ui: &Ui, now: f64) {
        let name = self.info().name;
        if !self.progress.visited.contains(name) && self.backend.is_some() {
            self.progress.visited.insert(name.to_owned());
            self.host.save_progress(&self.progress.to_json());
        }
        if self.guide.route_open {
            // Over the whole lecture's list the bar says which scene its steps are of.
            let tab = self.info().tab;
            let bar = self.step_bar(false).map(|b| steps::StepBar { label: format!("{tab}: {}", b.label), ..b });
            let touch = ui.ctx().content_rect().width() < NARROW;
            match guide::route_window(ui.ctx(), &mut self.guide, &self.progress, self.current, bar.as_ref(), touch) {
                Some(guide::RouteAction::Scene(i)) => {
                    self.switch_scene(i);
                    if !self.scene().steps().is_empty() {
                        self.scene().show_step(0);
                    }
                }
                Some(guide::RouteAction::Step(i, k)) => {
                    self.switch_scene(i);
                    if k < self.scene().steps().len() {
                        self.scene().show_step(k);
                        self.walked[i] = Some(k);
                        self.new_entry = true;
                    }
                }
                Some(guide::RouteAction::Walk(delta)) => self.walk(delta, now),
                Some(guide::RouteAction::Exercise(id)) => {
                    if let Some(i) = crate::exercise::find(id).and_then(|e| self.scene_index(e.scene)) {
                        self.switch_scene(i);
                    }
                    self.start_exercise(id, now);
                }
                None => {}
            }
        }
        if self.guide.glossary_open {
            guide::glossary_window(ui.ctx(), &mut self.guide);
        }
    }

    /// The open exercise's card, or this scene's exercises to open one.
    fn exercise_ui(&mut self, ui: &mut Ui, theme: &Theme, now: f64) {
        let action = if let Some(s) = self.exercise.as_mut() {
            let a = exercises::card(ui, s, theme);
            ui.separator();
            a
        } else {
            if let Some(id) = exercises::list(ui, self.info().name, &self.progress) {
                self.start_exercise(id, now);
            }
            None
        };
        if let Some(a) = action {
            self.exercise_action(a, now);
        }
    }

    /// Checks an answer to the open exercise, saves the progress and tells a course page.
    fn submit_answer(&mut self, answer: &str, now: f64) {
        let Some(s) = self.exercise.as_mut() else {
            let none = r#"{"type":"rotlab:exercise","error":"no exercise is open (open one with ex=ID&seed=N)"}"#;
            self.host.report_exercise(none);
            return;
        };
        let was_open = s.is_open_question();
        let report = s.submit(answer, now, &mut self.progress);
        // Predict, then see: a question just answered right shows its solution in the scene
        // (the reveal's keys: slerp-way's long way, the t asked about), with the question's
        // own numbers; only the scene's keys move (an embed stays an embed).
        let reveal = (was_open && s.solved).then(|| s.problem.reveal.clone());
        self.host.save_progress(&self.progress.to_json());
        self.host.report_exercise(&report);
        if let Some(reveal) = reveal {
            self.scene().read_state(&HashState::parse(&reveal), &mut Vec::new());
            self.new_entry = true;
        }
    }

    /// Opens exercise `id` of this scene with a fresh seed (from the list in the panel).
    fn start_exercise(&mut self, id: &str, now: f64) {
        let seed = crate::exercise::next_seed((now * 1000.0) as u64 ^ self.frames);
        if let Ok(p) = crate::exercise::problem(id, seed) {
            self.open_exercise_link(&p.link, None, now);
        }
    }

    fn scene_index(&self, name: &str) -> Option<usize> {
        scenes::names().position(|n| n == name)
    }

    /// The current scene's description.
    fn info(&self) -> &'static SceneInfo {
        scenes::REGISTRY[self.current].info
    }

    /// The current scene, built on first use.
    fn scene(&mut self) -> &mut dyn Scene {
        let make = scenes::REGISTRY[self.current].make;
        self.scenes[self.current].get_or_insert_with(make).as_mut()
    }

    /// The current state in URL-hash grammar (without `#`).
    pub fn state_string(&self) -> String {
        let mut state = HashState::new();
        state.set("scene", self.info().name);
        // `apply_state` always builds the current scene; an unbuilt one would write defaults.
        if let Some(scene) = &self.scenes[self.current] {
            scene.write_state(&mut state);
        }
        if let Some(s) = self.exercise.as_ref().filter(|s| s.is_open_question()) {
            s.problem.mask_answer(&mut state);
        }
        let cameras = &self.cameras[self.current];
        if cameras.orbit_moved {
            state.set("cam", &format_quat_spec(cameras.orbit));
        }
        let mut zoom: Vec<String> = cameras.zoom.iter().map(|&z| format_zoom(z)).collect();
        while zoom.last().is_some_and(|z| z == "1") {
            zoom.pop();
        }
        if !zoom.is_empty() {
            state.set("zoom", &zoom.join(","));
        }
        self.write_app_keys(&mut state);
        if let Some(s) = &self.exercise {
            state.set("ex", s.problem.id);
            state.set("seed", &s.problem.seed.to_string());
            if let Some(g) = s.graded {
                state.set("lock", "1");
                if s.is_practice() {
                    state.set("graded", &g.to_string());
                }
            }
        }
        state.to_hash_string()
    }

    /// How the page is set up, whatever the scene: `embed`, `controls` and a forced `backend`.
    fn write_app_keys(&self, state: &mut HashState) {
        if self.embed {
            state.set("embed", "1");
        }
        if self.controls != Controls::Min {
            state.set("controls", self.controls.name());
        }
        if let Some(b) = self.forced_backend {
            state.set("backend", b);
        }
    }

    /// Where the last frame put the scene, its views and the side panel.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Forces embed mode (headless renders show what an iframe shows).
    pub fn set_embed(&mut self, embed: bool) {
        self.embed = embed;
    }

    /// An app that shows `state` as an iframe does (embed mode, fixed camera; without the
    /// "open in rotlab" link, which is dead in an image), on a fresh context in the light or dark
    /// theme: what `rotlab render` and Export PNG draw.
    pub fn offscreen(state: &str, backend: &str, dark: bool) -> (egui::Context, Self) {
        let ctx = egui::Context::default();
        ctx.set_theme(if dark { egui::Theme::Dark } else { egui::Theme::Light });
        let mut app =
            Self::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some(backend.to_owned()), Orbit::Fixed);
        app.set_embed(true);
        app.open_link = false;
        (ctx, app)
    }

    /// The whole UI for one frame.
    pub fn ui_root(&mut self, ui: &mut Ui) {
        let now = ui.input(|i| i.time);
        let start = *self.start_time.get_or_insert(now);
        if let Some(incoming) = self.host.take_incoming() {
            self.apply_state(&incoming, now);
        }
        if let Some(answer) = self.host.take_answer() {
            // A course page's own answer box: checked and reported as if typed here.
            self.submit_answer(&answer, now);
        }
        let hidden = self.question_open();
        self.scene().hide_answers(hidden);
        let theme = Theme::from_ctx(ui.ctx());
        self.layout = Layout::default();
        self.notes.retain(|n| n.until > now);
        self.focus_at_start = ui.ctx().memory(|m| m.focused().is_some());

        if self.embed {
            self.embed_controls(ui, &theme, now);
        } else {
            self.chrome(ui, &theme, now);
        }
        self.poll_export(ui, now);

        if self.backend.is_some() {
            crate::ui::viewport::mark_frame(ui, self.new_scene);
        }
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let rect = ui.max_rect();
            self.layout.scene = rect;
            let embed_title = self.embed.then(|| self.embed_title(ui, rect, &theme));
            self.scene_views(ui, rect, theme, now - start);
            if let Some(title) = embed_title {
                self.paint_embed_title(ui, title, &theme);
            }
            self.show_notes(ui, rect, &theme);
        });
        self.layout.views = crate::ui::viewport::views_drawn(ui.ctx());
        self.host.publish_layout(&self.layout.to_json(ui.ctx().zoom_factor()));
        self.count_frame(ui);
        // Shortcuts after every widget has had this frame's keys: a field clicked and typed
        // into within one frame has focus by now (see `typing`).
        self.presenter_keys(ui);
        let state = self.state_string();
        if let Some(s) = self.exercise.as_mut() {
            s.measure(&state);
        }
        self.host.publish(&state, std::mem::take(&mut self.new_entry));
        self.announce(ui.ctx(), now);
        self.host.frame_done(self.frames);
    }

    /// The scene's views over `rect` (through the view's cameras), or a line saying why there
    /// are none.
    fn scene_views(&mut self, ui: &mut Ui, rect: egui::Rect, theme: Theme, time: f64) {
        if self.backend.is_some() {
            let typing = self.typing(ui.ctx());
            let cameras = &mut self.cameras[self.current];
            cameras.begin_frame(self.orbit, key_zoom(ui, rect, typing));
            let mut cx = SceneCx { theme, cameras, time };
            let scene = self.scenes[self.current].get_or_insert_with(scenes::REGISTRY[self.current].make);
            scene.view(ui, rect, &mut cx);
        } else {
            ui.painter().text(
                rect.center(),
                Align2::CENTER_CENTER,
                "No GPU renderer is available, so the 3-D view cannot be shown.",
                egui::FontId::proportional(16.0),
                theme.text(),
            );
        }
    }

    /// The title of what is shown: the scene's, as its state has it ([`Scene::title`]).
    pub fn scene_title(&self) -> String {
        self.scenes[self.current].as_ref().map_or_else(|| self.info().title.to_owned(), |s| s.title())
    }

    /// Where an embed's title and "open in rotlab" go, top left over the view; laid out before
    /// the scene so its labels keep out of them.
    fn embed_title(&self, ui: &Ui, rect: egui::Rect, theme: &Theme) -> EmbedTitle {
        let galley = ui.painter().layout_no_wrap(self.scene_title(), egui::FontId::proportional(15.0), theme.text());
        let title = egui::Rect::from_min_size(rect.left_top() + egui::vec2(10.0, 8.0), galley.size());
        let link_size = ui
            .painter()
            .layout_no_wrap("open in rotlab".to_owned(), egui::FontId::proportional(13.0), theme.text())
            .size();
        let link = egui::Rect::from_min_size(title.left_bottom() + egui::vec2(0.0, 4.0), link_size);
        crate::ui::viewport::keep_clear(ui.ctx(), title);
        if self.open_link {
            crate::ui::viewport::keep_clear(ui.ctx(), link);
        }
        EmbedTitle { galley, title, link }
    }

    /// The embed's title and link, each on its own backplate: in a narrow embed they may run
    /// over a split line or a curve. Scenes keep the other corners for their own readouts.
    fn paint_embed_title(&self, ui: &mut Ui, t: EmbedTitle, theme: &Theme) {
        ui.painter().rect_filled(t.title.expand(3.0), 3.0, theme.halo());
        ui.painter().galley(t.title.min, t.galley, theme.text());
        if !self.open_link {
            return;
        }
        ui.painter().rect_filled(t.link.expand(3.0), 3.0, theme.halo());
        // The link in the accent's legible shade (egui's own blue is too light on the views'
        // backdrops).
        let link_text = RichText::new("open in rotlab").size(13.0).color(theme.ink(theme.accent()));
        let link = egui::Hyperlink::from_label_and_url(link_text, self.full_view_url()).open_in_new_tab(true);
        // A little room to spare, so the link never wraps.
        let room = egui::Rect::from_min_size(t.link.min, t.link.size() + egui::vec2(24.0, 4.0));
        ui.scope_builder(egui::UiBuilder::new().max_rect(room), |ui| ui.add(link));
    }

    /// Counts the frame, reports the first real paint to the host, and asks for the repaints an
    /// animation or a settling scene needs.
    fn count_frame(&mut self, ui: &Ui) {
        let first_pass = ui.ctx().current_pass_index() == 0;
        if first_pass {
            self.frames += 1;
        }
        if self.frames == 1 {
            // Make sure a second frame comes, so "first frame" is reported after a real paint
            // (counting passes, it was reported before the first paint when egui re-ran a pass).
            ui.ctx().request_repaint();
        } else if self.frames == 2
            && first_pass
            && let Some(backend) = &self.backend
        {
            self.host.first_frame(backend);
        }
        // Animation repaints only while visible: an embed scrolled out of sight draws no frames
        // at all (the host repaints it when it comes back into view).
        let settling = self.settle_frames > 0;
        self.settle_frames = self.settle_frames.saturating_sub(1);
        if (self.scene().is_animating() || settling) && !self.host.is_offscreen() {
            ui.ctx().request_repaint();
        }
        // Only a pass that is painted delivers the frame clock's news (see `new_scene`).
        if !ui.ctx().will_discard() {
            self.new_scene = false;
        }
    }

    /// The full app's chrome around the scene: the top bar, the side panel (below the view on a
    /// phone) with the exercise and the scene's controls, the caption, and the windows.
    fn chrome(&mut self, ui: &mut Ui, theme: &Theme, now: f64) {
        let theme = *theme;
        let narrow = ui.available_width() < NARROW;
        if narrow {
            // Phones: every control a 44-point target, as spec/visual.md asks for touch.
            touch_style(ui.style_mut());
        }
        self.top_bar(ui, narrow);
        let caption = self.caption();
        let bar = self.step_bar(false);
        let mut walk_by = None;
        // Beside the views the caption is read from across a room: its type grows with the
        // screen (on a phone it scrolls with the panel, at the body's size).
        let size = caption_size(ui);
        let caption_panel = |ui: &mut Ui, guide: &mut guide::Guide, walk_by: &mut Option<i32>| {
            egui::Panel::bottom("caption").show(ui, |ui| {
                ui.add_space(4.0);
                ui.label(RichText::new(caption).size(size));
                guide::terms_row(ui, caption, guide);
                // The step bar last, at the foot of the screen: however long a step's caption,
                // Next stays where the finger or the pointer left it.
                if let Some(b) = &bar {
                    ui.add_space(2.0);
                    *walk_by = steps::step_bar(ui, b, Some(size));
                }
                ui.add_space(4.0);
            });
        };
        if self.panel_hidden {
            caption_panel(ui, &mut self.guide, &mut walk_by);
        } else if narrow {
            // Phones: the step bar at the foot, always in reach of a thumb; above it the
            // controls and then the caption, scrolling; the view on top.
            if let Some(b) = &bar {
                egui::Panel::bottom("step bar").show(ui, |ui| walk_by = steps::step_bar(ui, b, None));
            }
            egui::Panel::bottom("scene panel").resizable(true).default_size(ui.available_height() * 0.45).show(
                ui,
                |ui| {
                    // Each scene has its own scroll position: a scene opens at its top.
                    egui::ScrollArea::vertical().id_salt(("scene panel", self.current)).show(ui, |ui| {
                        self.exercise_ui(ui, &theme, now);
                        self.scene_panel(ui, &theme);
                        ui.separator();
                        ui.label(caption);
                        guide::terms_row(ui, caption, &mut self.guide);
                    });
                },
            );
        } else {
            // At most a third of the width: the scene stays the largest thing on screen, also
            // with large type on a projector.
            let most = (ui.available_width() * 0.34).max(240.0);
            let side = egui::Panel::left("scene panel")
                .resizable(true)
                .default_size(320.0f32.min(most))
                .min_size(240.0)
                .max_size(most)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().id_salt(("scene panel", self.current)).show(ui, |ui| {
                        self.exercise_ui(ui, &theme, now);
                        self.scene_panel(ui, &theme);
                    });
                });
            self.layout.side_panel = Some(side.response.rect);
            caption_panel(ui, &mut self.guide, &mut walk_by);
        }
        if let Some(delta) = walk_by {
            self.walk(delta, now);
        }
        self.snippet_window(ui);
        self.help_window(ui);
        self.guide_windows(ui, now);
        self.export_window(ui, &theme, now);
    }

    /// Presenter mode: PageDown / PageUp step through each scene's preset steps, then on to the
    /// next scene in lecture order (a new history entry each); in presenter mode (P or the
    /// top-bar toggle) → / ← do the same while no widget has keyboard focus, so arrows on a
    /// focused slider stay the slider's. F2 toggles large type for the back of a lecture hall.
    fn presenter_keys(&mut self, ui: &Ui) {
        let free = !self.typing(ui.ctx());
        let arrows = free && self.presenter;
        let escape = ui.input(|i| i.key_pressed(egui::Key::Escape));
        if escape {
            self.close_overlays(ui.ctx());
        }
        let (next, prev, big, [toggle, help, hide, full]) = ui.input(|i| {
            // Letter keys only while no widget has focus (a text field takes them) and bare.
            let bare = |k| free && i.key_pressed(k) && !i.modifiers.ctrl && !i.modifiers.alt && !i.modifiers.command;
            (
                i.key_pressed(egui::Key::PageDown) || (arrows && i.key_pressed(egui::Key::ArrowRight)),
                i.key_pressed(egui::Key::PageUp) || (arrows && i.key_pressed(egui::Key::ArrowLeft)),
                i.key_pressed(egui::Key::F2),
                [
                    bare(egui::Key::P),
                    i.key_pressed(egui::Key::F1) || bare(egui::Key::Questionmark),
                    bare(egui::Key::H),
                    bare(egui::Key::F),
                ],
            )
        });
        if toggle {
            self.presenter = !self.presenter;
        }
        if help {
            self.toggle_help(ui.ctx());
        }
        if hide && !self.embed {
            self.panel_hidden = !self.panel_hidden;
        }
        if full {
            self.host.toggle_fullscreen(ui.ctx());
        }
        if big {
            let zoom = ui.ctx().zoom_factor();
            ui.ctx().set_zoom_factor(if zoom > 1.2 { 1.0 } else { LARGE_TYPE });
        }
        if [toggle, help, hide, full, big, escape].contains(&true) {
            ui.ctx().request_repaint(); // this frame was drawn before the keys were read
        }
        let delta = if next {
            1
        } else if prev {
            -1
        } else {
            return;
        };
        self.walk(delta, ui.input(|i| i.time));
        ui.ctx().request_repaint();
    }

    /// The one rule for keys: while a text or number field (or any focused control) takes the
    /// keys, none is a shortcut. A field may gain focus and be typed into within one frame, or
    /// lose it to Enter in the frame that also brought the keys, so both ends of the frame count.
    fn typing(&self, ctx: &egui::Context) -> bool {
        self.focus_at_start || ctx.memory(|m| m.focused().is_some())
    }

    /// The presenter's walk (PageDown / PageUp, presenter arrows): one step of the lecture
    /// forward or back. A scene entered forward starts at its first step, backward at its last;
    /// the ends of the lecture say so instead of wrapping.
    fn walk(&mut self, delta: i32, now: f64) {
        let at = self.scene().current_step().or(self.walked[self.current]);
        // Only the scene walked into is built (it is shown next anyway).
        let current = self.current;
        let mut count = |i: usize| self.step_count(i);
        match walk(&mut count, scenes::REGISTRY.len(), current, at, delta) {
            Walk::To { scene, step } => {
                self.new_entry = true;
                self.switch_scene(scene);
                if let Some(i) = step {
                    self.scene().show_step(i);
                }
                self.walked[scene] = step;
            }
            Walk::End => self.say("The end of the lecture: this is the last step of the last scene.", now),
            Walk::Start => self.say("The start of the lecture: this is the first step of the first scene.", now),
        }
    }

    /// The step bar for the current scene: its words, and which buttons lead anywhere.
    /// `within`: only through this scene's own steps (an embed is one scene; it gets no bar
    /// where the scene has no steps).
    fn step_bar(&mut self, within: bool) -> Option<steps::StepBar> {
        let current = self.current;
        let walked = self.walked[current];
        let scene = self.scene();
        let (list, at) = (scene.steps(), scene.current_step());
        let n = list.len();
        if within && n == 0 {
            return None;
        }
        // Whether a step leads anywhere does not depend on the other scenes' steps: a count
        // of 1 for them builds none.
        let mut count = |i: usize| if i == current { n } else { 1 };
        let goes = |w: Walk| match w {
            Walk::To { scene, .. } => !within || scene == current,
            Walk::End | Walk::Start => false,
        };
        let from = at.or(walked);
        let back = goes(walk(&mut count, scenes::REGISTRY.len(), current, from, -1));
        let next = goes(walk(&mut count, scenes::REGISTRY.len(), current, from, 1));
        let title = at.and_then(|i| list.get(i)).copied().unwrap_or_default();
        let next_scene = scenes::REGISTRY.get(current + 1).map(|e| e.info.title);
        let label = steps::label(n, at, title, from.map_or(0, |i| i + 1), next_scene);
        Some(steps::StepBar { label, back, next })
    }

    /// How many steps scene `i` has (building it if it was never shown).
    fn step_count(&mut self, i: usize) -> usize {
        let make = scenes::REGISTRY[i].make;
        self.scenes[i].get_or_insert_with(make).steps().len()
    }

    /// A short note over the view (as a bad value's).
    fn say(&mut self, text: &str, now: f64) {
        if !self.notes.iter().any(|n| n.text == text) {
            self.notes.push(Note { text: text.to_owned(), until: now + 4.0 });
        }
    }

    /// Shows scene `target` as the user left it (or fresh, the first time), with its own camera;
    /// the change is a new history entry.
    fn switch_scene(&mut self, target: usize) {
        if target == self.current || target >= self.scenes.len() {
            return;
        }
        self.current = target;
        if self.scenes[target].is_none() {
            let mut notes = Vec::new();
            self.scene().read_state(&HashState::new(), &mut notes);
        }
        self.leaving_scene();
        self.new_entry = true;
    }

    /// The view pool's side of a scene change: the next frame frees the old scene's targets
    /// (`new_scene`), and a few more frames come so that nothing it kept lingers.
    fn leaving_scene(&mut self) {
        self.settle_frames = crate::ui::viewport::KEEP_FRAMES + 1;
        self.new_scene = true;
        // The help, the embed snippet and an exercise are about the scene being left.
        self.help_open = false;
        self.embed_snippet = None;
        self.exercise = None;
    }

    /// Opens or closes the help, remembering where keyboard focus was.
    fn toggle_help(&mut self, ctx: &egui::Context) {
        if self.help_open {
            self.help_open = false;
        } else {
            self.focus_before_help = ctx.memory(|m| m.focused());
            self.help_open = true;
        }
    }

    /// Esc: closes the help, the embed snippet and the export window; focus goes back to the
    /// widget that had it when the help opened.
    fn close_overlays(&mut self, ctx: &egui::Context) {
        if self.help_open
            && let Some(id) = self.focus_before_help.take()
        {
            ctx.memory_mut(|m| m.request_focus(id));
        }
        self.help_open = false;
        self.embed_snippet = None;
        self.export.window_open = false;
        self.guide.route_open = false;
        self.guide.glossary_open = false;
    }

    /// The address of this state without embed mode (relative when the host has no URL).
    fn full_view_url(&self) -> String {
        let mut state = HashState::parse(&self.state_string());
        state.remove("embed");
        format!("{}#{}", self.host.page_url().unwrap_or_default(), state.to_hash_string())
    }

    /// The link to this exact view (Share).
    pub fn share_url(&self) -> String {
        format!("{}#{}", self.host.page_url().unwrap_or_default(), self.state_string())
    }

    /// An `<iframe>` that shows this state in embed mode.
    pub fn embed_snippet(&self) -> String {
        let mut state = HashState::parse(&self.state_string());
        state.set("embed", "1");
        let title = self.scene_title().replace('"', "&quot;");
        format!(
            "<iframe src=\"{}#{}\" width=\"640\" height=\"400\" title=\"rotlab: {title}\" \
             style=\"border:0\" loading=\"lazy\" allow=\"fullscreen; clipboard-write\"></iframe>",
            self.host.page_url().unwrap_or_else(|| "index.html".to_owned()),
            state.to_hash_string().replace('&', "&amp;")
        )
    }

    /// Keeps the screen-reader mirror current, at most twice a second; a change held back by
    /// that limit is announced on a repaint scheduled for when the limit ends.
    fn announce(&mut self, ctx: &egui::Context, now: f64) {
        let mut text = format!("{}. ", self.info().title);
        // While a question is open the views' values in words would answer it (the exercise's
        // own description, with the question, follows).
        let described = if self.question_open() { String::new() } else { self.scene().describe() };
        text.push_str(&described);
        if let Some(s) = &self.exercise {
            text.push(' ');
            text.push_str(&s.describe());
        }
        if text == self.announced.0 {
            return;
        }
        let wait = 0.5 - (now - self.announced.1);
        if wait <= 0.0 {
            self.host.announce(&text);
            self.announced = (text, now);
        } else if !self.host.is_offscreen() {
            // Out of sight it waits for the next frame (when the embed is back in view): a
            // scheduled repaint would wake an embed that should draw nothing.
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait.min(0.5) + 0.01));
        }
    }

    fn export_window(&mut self, ui: &mut Ui, theme: &Theme, now: f64) {
        if !self.export.window_open {
            return;
        }
        let mut open = true;
        let mut go = false;
        egui::Window::new("Export PNG").open(&mut open).collapsible(false).show(ui.ctx(), |ui| {
            ui.label("The view as an embed shows it, as a picture of this size:");
            for size in EXPORT_SIZES {
                ui.radio_value(&mut self.export.size, size, format!("{} × {}", size[0], size[1]));
            }
            ui.add_enabled_ui(self.export.pending.is_none(), |ui| go = ui.button("Export").clicked());
        });
        if !open {
            self.export.window_open = false;
        }
        if go && let Err(e) = self.request_export(self.export.size, theme.dark) {
            self.notes.push(Note { text: format!("Export failed: {e}"), until: now + 8.0 });
        }
    }

    /// Uses this GPU for Export PNG (eframe provides it; tests and other hosts may set one).
    pub fn set_render_state(&mut self, rs: egui_wgpu::RenderState) {
        self.render_state = Some(rs);
    }

    /// Renders the current state offscreen at `size` (embed view, the given theme) and starts
    /// reading it back; a later frame hands the pixels to [`Host::save_png`].
    pub fn request_export(&mut self, size: [u32; 2], dark: bool) -> Result<(), RenderError> {
        let rs = self.render_state.as_ref().ok_or_else(|| RenderError::NoAdapter("the app has no GPU".into()))?;
        let mut state = HashState::parse(&self.state_string());
        state.set("embed", "1");
        let [w, h] = size;
        let target =
            OffscreenTarget::new(&rs.device, &RenderOptions { width: w, height: h, pixels_per_point: 1.0, dark })?;
        let (ctx, mut app) =
            Self::offscreen(&state.to_hash_string(), self.backend.as_deref().unwrap_or_default(), dark);
        let off = self.export.offscreen.get_or_insert_with(|| OffscreenRenderer::new(&rs.device));
        off.frame(&rs.device, &rs.queue, &ctx, &target, 0.0, 2, |ui| app.ui_root(ui));
        // An export is a one-off: its view targets (300 MB at 4K) go with it.
        off.free_view_targets();
        let readback = Readback::start(&rs.device, &rs.queue, target.texture());
        let name = format!("rotlab-{}-{w}x{h}.png", self.info().name);
        self.export.pending = Some((readback, name));
        Ok(())
    }

    /// Finishes an export once its pixels are back: encode, then save through the host.
    fn poll_export(&mut self, ui: &Ui, now: f64) {
        let Some((readback, name)) = &self.export.pending else { return };
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(rs) = &self.render_state {
            let _ = rs.device.poll(wgpu::PollType::Poll);
        }
        let Some(result) = readback.try_take() else {
            ui.ctx().request_repaint();
            return;
        };
        let [w, h] = readback.size();
        let name = name.clone();
        self.export.pending = None;
        let text = match result.and_then(|px| self.host.save_png(&name, w, h, &px)) {
            Ok(place) => format!("Exported {place}."),
            Err(e) => format!("Export failed: {e}"),
        };
        self.notes.push(Note { text, until: now + 6.0 });
    }

    fn snippet_window(&mut self, ui: &mut Ui) {
        let Some(snippet) = self.embed_snippet.as_mut() else { return };
        let mut open = true;
        let mut copy = false;
        egui::Window::new("Embed this view").open(&mut open).collapsible(false).default_width(420.0).show(
            ui.ctx(),
            |ui| {
                ui.label("Paste this into a course page (plain HTML, Moodle, Canvas, a slide deck):");
                ui.add(egui::TextEdit::multiline(snippet).font(egui::TextStyle::Monospace).desired_rows(4));
                copy = ui.button("Copy snippet").clicked();
            },
        );
        if copy {
            ui.ctx().copy_text(snippet.clone());
        }
        if !open {
            self.embed_snippet = None;
        }
    }

    /// An embed's strip under the view: the scene's essentials (`controls=min`) or its whole
    /// panel, scrolling (`controls=full`).
    fn embed_controls(&mut self, ui: &mut Ui, theme: &Theme, now: f64) {
        if self.exercise.is_some() {
            // An exercise in an embed: its card above the scene's essentials (or panel).
            // A fixed share of the embed: the card's height is known before its first frame.
            let height = (ui.available_height() * 0.45).max(120.0);
            let card = egui::Panel::bottom("embed exercise").resizable(false).exact_size(height).show(ui, |ui| {
                egui::ScrollArea::vertical().auto_shrink(false).show(ui, |ui| {
                    self.exercise_ui(ui, theme, now);
                    if self.controls != Controls::None && self.scene().has_essentials() && !self.question_open() {
                        ui.separator();
                        self.scene().essentials(ui, theme);
                    }
                });
            });
            self.layout.side_panel = Some(card.response.rect);
            return;
        }
        let show = match self.controls {
            Controls::None => false,
            Controls::Min => self.scene().has_essentials(),
            Controls::Full => true,
        };
        if !show {
            self.embed_step_bar(ui, ui.available_height(), now);
            return;
        }
        let full = self.controls == Controls::Full;
        let before = ui.available_height();
        let max = before * 0.5;
        let strip = egui::Panel::bottom("embed controls").resizable(false).show(ui, |ui| {
            ui.add_space(2.0);
            if full {
                // The bar always shows, so a row cut at the strip's foot reads as "scroll for more".
                egui::ScrollArea::vertical()
                    .max_height(max)
                    .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
                    .show(ui, |ui| self.scene().panel(ui, theme));
            } else {
                // A few rows: the strip takes their height (a scroll area would start too small).
                self.scene().essentials(ui, theme);
            }
        });
        self.layout.side_panel = Some(strip.response.rect);
        // A whole panel's strip may grow to its most over the next frames (its scroll area
        // settles): the view's room is counted without it.
        let left = if full { ui.available_height().min(before - max) } else { ui.available_height() };
        self.embed_step_bar(ui, left, now);
    }

    /// An embed walks its own scene's steps: the step bar over its controls, where the view
    /// (`view_height` points tall without it) keeps room for its picture and labels (not in a
    /// 400×300 embed, nor over a whole panel in a 640×400 one).
    fn embed_step_bar(&mut self, ui: &mut Ui, view_height: f32, now: f64) {
        // Buttons are dead in a picture (`rotlab render`, Export PNG), as the link is.
        let room =
            ui.ctx().content_rect().height() >= EMBED_HEIGHT_WITH_STEP_BAR && view_height >= EMBED_VIEW_WITH_STEP_BAR;
        if !self.open_link || !room {
            return;
        }
        let Some(bar) = self.step_bar(true) else { return };
        let walk_by = egui::Panel::bottom("embed steps").show(ui, |ui| steps::step_bar(ui, &bar, None)).inner;
        if let Some(delta) = walk_by {
            self.walk(delta, now);
        }
    }

    /// The help overlay: what the scene shows, the keys, presenter mode, sharing and embedding.
    fn help_window(&mut self, ui: &mut Ui) {
        if !self.help_open {
            return;
        }
        let info = self.info();
        let mut open = true;
        let (mut chosen, mut reset) = (None, false);
        // Read from as far off as the caption: its type size, and about 45 of its ems wide, so
        // every key row shows at once on a 1080p screen (on a phone: the screen's width).
        let size = caption_size(ui);
        let screen = ui.ctx().content_rect();
        let width = (size * 45.0).min(screen.width() * 0.92);
        egui::Window::new(RichText::new(format!("Help: {}", info.title)).size(size))
            .id(egui::Id::unique(HELP_WINDOW_ID))
            .open(&mut open)
            .collapsible(false)
            .default_width(width)
            .default_height(screen.height() * 0.85)
            .max_width(screen.width() * 0.96)
            .max_height(screen.height() * 0.9)
            .show(ui.ctx(), |ui| {
                help_type(ui.style_mut(), size);
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.label(RichText::new(format!("Slides: {}", info.slides)).strong());
                    ui.label(self.caption());
                    ui.add_space(6.0);
                    ui.label(RichText::new("Keys").strong());
                    // The keys' column as wide as its widest key; each row's words wrap beside it.
                    let font = egui::TextStyle::Monospace.resolve(ui.style());
                    let key_width = HELP_KEYS
                        .iter()
                        .map(|(k, _)| {
                            ui.painter().layout_no_wrap((*k).to_owned(), font.clone(), Color32::WHITE).size().x
                        })
                        .fold(0.0, f32::max);
                    for (key, what) in HELP_KEYS {
                        ui.horizontal(|ui| {
                            let key = ui.add(egui::Label::new(RichText::new(*key).monospace()).extend());
                            ui.add_space((key_width - key.rect.width()).max(0.0));
                            ui.add(egui::Label::new(*what).wrap());
                        });
                    }
                    ui.add_space(6.0);
                    ui.horizontal(|ui| {
                        if ui.button("Start here").on_hover_text("The lecture as a route").clicked() {
                            self.guide.route_open = true;
                        }
                        if ui.button("Glossary").on_hover_text("Every term the scenes use").clicked() {
                            self.guide.glossary_open = true;
                        }
                    });
                    ui.add_space(6.0);
                    chosen = exercise_index(ui, &self.progress, &mut reset);
                    ui.add_space(6.0);
                    ui.label(RichText::new("Share and embed").strong());
                    ui.label(
                        "The address bar always links to exactly this view; Share copies it. Back and Forward \
                         move between scenes and steps. Embed gives an <iframe> snippet for a course page \
                         (plain HTML, Moodle, Canvas, Jupyter Book, Quarto, reveal.js); Export PNG saves \
                         the view as an image.",
                    );
                });
            });
        if !open {
            self.help_open = false;
        }
        if reset {
            self.progress = exercises::Progress::default();
            self.host.save_progress(&self.progress.to_json());
        }
        if let Some(e) = chosen {
            let now = ui.input(|i| i.time);
            if let Some(i) = self.scene_index(e.scene) {
                self.switch_scene(i);
            }
            self.help_open = false;
            self.start_exercise(e.id, now);
        }
    }

    /// The scene picker and the actions, always one row: the scene tabs and the actions where
    /// they fit; else the tabs and one "Menu" holding the actions; else (phones, large type) a
    /// scene drop-down and the "Menu", so the view keeps the screen.
    fn top_bar(&mut self, ui: &mut Ui, narrow: bool) {
        egui::Panel::top("top bar").show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("rotlab").strong().size(18.0));
                ui.separator();
                let rest = ui.max_rect().right() - ui.cursor().left();
                let tabs: Vec<&str> = scenes::REGISTRY.iter().map(|e| e.info.tab).collect();
                let actions = self.actions_width(ui);
                let spacing = 2.0 * ui.spacing().item_spacing.x + 8.0;
                let menu_button = row_width(ui, &["Menu"]);
                let tabs_width = row_width(ui, &tabs) + spacing;
                let guide = row_width(ui, &["Start here", " ? "]);
                let fold = if !narrow && tabs_width + actions <= rest {
                    TopBar::Tabs
                } else if !narrow && tabs_width + guide + menu_button <= rest {
                    TopBar::TabsAndMenu { guide: true }
                } else if !narrow && tabs_width + menu_button <= rest {
                    TopBar::TabsAndMenu { guide: false }
                } else {
                    TopBar::MenuOnly
                };
                let chosen = match fold {
                    TopBar::Tabs | TopBar::TabsAndMenu { .. } => {
                        let mut chosen = None;
                        for (i, e) in scenes::REGISTRY.iter().enumerate() {
                            let tab = ui.selectable_label(i == self.current, e.info.tab);
                            if tab.on_hover_text(format!("{}: {}", e.info.title, e.info.slides)).clicked() {
                                chosen = Some(i);
                            }
                        }
                        ui.separator();
                        match fold {
                            TopBar::TabsAndMenu { guide: true } => {
                                self.guide_actions(ui);
                                ui.menu_button("Menu", |ui| self.more_actions(ui));
                            }
                            TopBar::TabsAndMenu { guide: false } => {
                                ui.menu_button("Menu", |ui| self.actions(ui));
                            }
                            _ => self.actions(ui),
                        }
                        chosen
                    }
                    TopBar::MenuOnly => {
                        // Room for "Menu" and the combo box's own arrow and padding beside the text.
                        let menu = 2.0 * ui.spacing().button_padding.x + 48.0;
                        let arrow = ui.spacing().icon_width + 3.0 * ui.spacing().button_padding.x;
                        let width = (rest - menu - arrow - 3.0 * ui.spacing().item_spacing.x).clamp(90.0, 320.0);
                        let chosen = self.scene_menu(ui, width);
                        ui.menu_button("Menu", |ui| self.actions(ui));
                        chosen
                    }
                };
                if let Some(i) = chosen {
                    self.switch_scene(i);
                }
            });
        });
    }

    /// The scene picker as a drop-down of `width` points showing the current scene's title.
    fn scene_menu(&self, ui: &mut Ui, width: f32) -> Option<usize> {
        let mut chosen = None;
        let shown = fit_text(ui, self.info().title, width);
        egui::ComboBox::from_id_salt("scene menu").selected_text(shown).width(width).show_ui(ui, |ui| {
            for (i, e) in scenes::REGISTRY.iter().enumerate() {
                if ui.selectable_label(i == self.current, e.info.title).clicked() {
                    chosen = Some(i);
                }
            }
        });
        chosen
    }

    /// The width the actions take in a row (their buttons, as [`Self::actions`] lays them out).
    fn actions_width(&self, ui: &Ui) -> f32 {
        let mut labels = vec!["Start here", " ? ", "Presenter"];
        if self.presenter {
            labels.extend(["Hide panel", "Full screen"]);
        }
        labels.extend(["Share", "Embed"]);
        if self.render_state.is_some() {
            labels.push("Export PNG");
        }
        // The theme picker: its widest choice, the arrow and the padding.
        let theme = row_width(ui, &["System"]) + ui.spacing().icon_width + 2.0 * ui.spacing().button_padding.x;
        row_width(ui, &labels) + ui.spacing().item_spacing.x + theme
    }

    /// Help, presenter mode, sharing, embedding, export and the theme: the top bar's actions
    /// (in a row on wide screens, in the menu on phones).
    fn actions(&mut self, ui: &mut Ui) {
        self.guide_actions(ui);
        self.more_actions(ui);
    }

    /// "Start here" and help: where a student begins, kept in the bar beside the tabs.
    fn guide_actions(&mut self, ui: &mut Ui) {
        if ui
            .selectable_label(self.guide.route_open, "Start here")
            .on_hover_text("The lecture as a route: every scene, its tasks and exercises")
            .clicked()
        {
            self.guide.route_open = !self.guide.route_open;
        }
        if ui
            .selectable_label(self.help_open, " ? ")
            .on_hover_text("Help: this scene, its keys, sharing (? or F1; Esc closes)")
            .clicked()
        {
            self.toggle_help(ui.ctx());
        }
    }

    /// Presenter mode, sharing, embedding, export and the theme.
    fn more_actions(&mut self, ui: &mut Ui) {
        ui.toggle_value(&mut self.presenter, "Presenter").on_hover_text(
            "Presenter mode (P): → / ← step through the presets and scenes like PageDown / PageUp; \
             F2: large type",
        );
        if self.presenter {
            ui.toggle_value(&mut self.panel_hidden, "Hide panel").on_hover_text("The view the whole width (H)");
            if ui.button("Full screen").on_hover_text("Full screen on and off (F)").clicked() {
                self.host.toggle_fullscreen(ui.ctx());
            }
        }
        if ui.button("Share").on_hover_text("Copy a link to exactly this view").clicked() {
            ui.ctx().copy_text(self.share_url());
            let now = ui.input(|i| i.time);
            self.notes.push(Note { text: "Link to this view copied.".into(), until: now + 3.0 });
        }
        if ui.button("Embed").on_hover_text("An <iframe> snippet for this view").clicked() {
            self.embed_snippet = Some(self.embed_snippet());
        }
        if self.render_state.is_some()
            && ui.button("Export PNG").on_hover_text("This view as an image, at a size you choose").clicked()
        {
            self.export.window_open = true;
        }
        theme_picker(ui);
    }

    fn show_notes(&self, ui: &Ui, rect: egui::Rect, theme: &Theme) {
        let mut y = rect.top() + 34.0;
        for n in &self.notes {
            let galley = ui.painter().layout(
                n.text.clone(),
                egui::FontId::proportional(14.0),
                Color32::WHITE,
                (rect.width() - 40.0).max(100.0),
            );
            let r = egui::Rect::from_min_size(egui::pos2(rect.left() + 10.0, y), galley.size()).expand(6.0);
            ui.painter().rect_filled(r, 4.0, crate::ui::theme::to_egui(theme.warning()).gamma_multiply(0.95));
            ui.painter().galley(r.min + egui::vec2(6.0, 6.0), galley, Color32::WHITE);
            y = r.bottom() + 6.0;
        }
    }
}

/// F2's zoom: body text (12.5 points) and readouts (12-point monospace) come out at 30 and
/// 29 pixels on a 1080p projector, legible from the back of a lecture hall.
const LARGE_TYPE: f32 = 2.4;

/// `state` with the keys its exercise (`ex=ID&seed=N`) sets the scene up with, where it does
/// not give them itself: a hand-written `#scene=gimbal&ex=gimbal-lock&seed=5` opens the scene
/// as the exercise's own link does, while a state the student has since moved keeps its values.
fn with_exercise_setup(mut state: HashState) -> HashState {
    if let Some(Ok(p)) = crate::exercise::from_hash(&state) {
        let setup = HashState::parse(&p.link);
        for (k, v) in setup.iter() {
            if state.get(k).is_none() {
                state.set(k, v);
            }
        }
    }
    state
}

/// Every exercise with a ✓ where solved in this browser, grouped by scene; "Reset progress".
/// Returns the exercise to open.
fn exercise_index(
    ui: &mut Ui,
    progress: &exercises::Progress,
    reset: &mut bool,
) -> Option<&'static crate::exercise::Exercise> {
    let mut chosen = None;
    ui.label(RichText::new(format!("Exercises ({})", progress.summary())).strong());
    for e in scenes::REGISTRY {
        let mut of_scene = crate::exercise::for_scene(e.info.name).peekable();
        if of_scene.peek().is_none() {
            continue;
        }
        ui.label(RichText::new(e.info.title).small());
        for x in of_scene {
            let mark = if progress.is_solved(x.id) { "✓" } else { "○" };
            if ui.selectable_label(false, format!("{mark} {} ({})", x.title, x.kind.name())).clicked() {
                chosen = Some(x);
            }
        }
    }
    if ui.button("Reset progress").on_hover_text("Forget what was solved in this browser").clicked() {
        *reset = true;
    }
    chosen
}

/// How the top bar fits its one row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum TopBar {
    /// A tab per scene, then the actions.
    Tabs,
    /// A tab per scene, then one "Menu" holding the actions (but "Start here" and help beside
    /// it where they fit: `guide`).
    TabsAndMenu { guide: bool },
    /// A scene drop-down and one "Menu" holding the actions.
    MenuOnly,
}

/// Points a row of buttons labelled `labels` takes (text, padding, spacing).
fn row_width(ui: &Ui, labels: &[&str]) -> f32 {
    let font = egui::TextStyle::Button.resolve(ui.style());
    let pad = 2.0 * ui.spacing().button_padding.x + ui.spacing().item_spacing.x;
    labels
        .iter()
        .map(|l| ui.painter().layout_no_wrap((*l).to_owned(), font.clone(), Color32::WHITE).size().x + pad)
        .sum()
}

/// Where one step of the presenter's walk goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Walk {
    /// Scene `scene`, at step `step` (`None`: a scene without steps, as it was left).
    To { scene: usize, step: Option<usize> },
    /// Past the last step of the last scene.
    End,
    /// Before the first step of the first scene.
    Start,
}

/// One step (`delta` > 0 forward) from scene `scene` at step `at` (`None`: at none of its
/// steps), of `scenes` scenes where scene `i` has `count(i)` steps: on through the scene's
/// steps, then into the next scene at its first step (backward: the previous scene at its last).
fn walk(count: &mut dyn FnMut(usize) -> usize, scenes: usize, scene: usize, at: Option<usize>, delta: i32) -> Walk {
    let n = count(scene);
    if delta > 0 {
        let next = at.map_or(0, |i| i + 1);
        if next < n {
            Walk::To { scene, step: Some(next) }
        } else if scene + 1 < scenes {
            Walk::To { scene: scene + 1, step: (count(scene + 1) > 0).then_some(0) }
        } else {
            Walk::End
        }
    } else {
        match at {
            Some(i) if i > 0 && i <= n => Walk::To { scene, step: Some(i - 1) },
            _ if scene > 0 => Walk::To { scene: scene - 1, step: count(scene - 1).checked_sub(1) },
            _ => Walk::Start,
        }
    }
}

/// Zoom factor a `+` or `−` press gives.
const KEY_ZOOM_STEP: f64 = 1.25;

/// A bare `+` (or `=`, its unshifted key) / `−` press this frame, while no widget has focus (a
/// text field takes the keys): for the view under the pointer, or every view when the pointer
/// is not over the scene's `views` area.
fn key_zoom(ui: &Ui, views: egui::Rect, typing: bool) -> Option<KeyZoom> {
    if typing {
        return None;
    }
    ui.input(|i| {
        if i.modifiers.ctrl || i.modifiers.command || i.modifiers.alt {
            return None; // Ctrl +/− is the page's (egui's) own zoom
        }
        let zoom_in = i.key_pressed(egui::Key::Plus) || i.key_pressed(egui::Key::Equals);
        let zoom_out = i.key_pressed(egui::Key::Minus);
        let factor = match (zoom_in, zoom_out) {
            (true, false) => KEY_ZOOM_STEP,
            (false, true) => 1.0 / KEY_ZOOM_STEP,
            _ => return None,
        };
        let every_view = !i.pointer.hover_pos().is_some_and(|p| views.contains(p));
        Some(KeyZoom { factor, every_view })
    })
}

/// A zoom factor for the URL: three decimals are plenty for a view's scale.
fn format_zoom(z: f64) -> String {
    crate::spec::rotation::format_number((z * 1000.0).round() / 1000.0)
}

/// egui's defaults, tuned to `spec/visual.md`: controls at least 24 points tall, small print
/// no smaller than 12 points (it is read off a projector too), and control outlines that show
/// (≥ 3:1 against the panel) in both themes.
fn legible_style(ctx: &egui::Context) {
    ctx.all_styles_mut(|style| {
        style.spacing.interact_size.y = style.spacing.interact_size.y.max(24.0);
        if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
            small.size = small.size.max(12.0);
        }
    });
    for (theme, outline) in
        [(egui::Theme::Light, Color32::from_gray(118)), (egui::Theme::Dark, Color32::from_gray(150))]
    {
        ctx.style_mut_of(theme, |style| {
            let w = &mut style.visuals.widgets;
            w.inactive.bg_stroke = egui::Stroke::new(1.0, outline);
            w.hovered.bg_stroke.color = outline;
        });
    }
}

/// A finger that rests before it moves still drags. egui turns a still touch held past
/// `max_click_duration` (0.8 s) into a long press: a secondary click that cancels the drag on
/// any widget that also senses clicks (every view, for its double-tap reset, and every slider).
/// rotlab has no context menus, so that press could only lose a student's orbit or slider
/// drag on a tablet; with no limit, a press becomes a drag once it moves, however long it rested.
fn resting_finger_drags(ctx: &egui::Context) {
    ctx.options_mut(|o| o.input_options.max_click_duration = f64::INFINITY);
}

/// The caption's type size beside the views (points): about a 52nd of the screen's height,
/// so 20 px on a 1080p screen (read from the back of a room) and 14 at 1280×720; never under
/// the body text (with large type, F2, it is the body's, zoomed), never over 26.
fn caption_size(ui: &Ui) -> f32 {
    let screen = ui.ctx().content_rect().size();
    let body = egui::TextStyle::Body.resolve(ui.style()).size;
    (screen.y / 52.0).min(screen.x / 90.0).clamp(body, body.max(26.0))
}

/// The help window's type: body, buttons and monospace at `size` points (the caption's),
/// small print in proportion.
fn help_type(style: &mut egui::Style, size: f32) {
    let body = egui::TextStyle::Body;
    let scale = style.text_styles.get(&body).map_or(1.0, |f| size / f.size.max(1.0));
    if scale <= 1.0 {
        return;
    }
    for font in style.text_styles.values_mut() {
        font.size *= scale;
    }
}

/// `text` cut with "…" to fit `width` points in the body font.
fn fit_text(ui: &Ui, text: &str, width: f32) -> String {
    let font = egui::TextStyle::Button.resolve(ui.style());
    let fits = |t: &str| ui.painter().layout_no_wrap(t.to_owned(), font.clone(), Color32::WHITE).size().x <= width;
    if fits(text) {
        return text.to_owned();
    }
    let chars: Vec<char> = text.chars().collect();
    (1..chars.len())
        .rev()
        .map(|n| format!("{}…", chars[..n].iter().collect::<String>().trim_end()))
        .find(|t| fits(t))
        .unwrap_or_else(|| "…".to_owned())
}

/// Style for touch: every button, slider and checkbox at least 44 points tall, and small
/// print no smaller than 12 points (a phone is held further off than its size suggests).
fn touch_style(style: &mut egui::Style) {
    let spacing = &mut style.spacing;
    spacing.interact_size.y = spacing.interact_size.y.max(44.0);
    spacing.button_padding.y = spacing.button_padding.y.max(12.0);
    spacing.icon_width = spacing.icon_width.max(24.0);
    spacing.slider_width = spacing.slider_width.max(150.0);
    if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
        small.size = small.size.max(12.0);
    }
}

/// Theme: follow the system (the default), or force light or dark. Plain words, no icon glyphs.
fn theme_picker(ui: &mut Ui) {
    use egui::ThemePreference as P;
    let mut pref = ui.options(|o| o.theme_preference);
    let name = |p: P| match p {
        P::System => "System theme",
        P::Light => "Light",
        P::Dark => "Dark",
    };
    let before = pref;
    egui::ComboBox::from_id_salt("theme").selected_text(name(pref)).show_ui(ui, |ui| {
        for p in [P::System, P::Light, P::Dark] {
            ui.selectable_value(&mut pref, p, name(p));
        }
    });
    if pref != before {
        ui.ctx().set_theme(pref);
    }
}

impl eframe::App for RotlabApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.ui_root(ui);
    }
}

/// An embed's title galley and where it and its link go (points).
struct EmbedTitle {
    galley: std::sync::Arc<egui::Galley>,
    title: egui::Rect,
    link: egui::Rect,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_walk_goes_through_every_step_in_order_and_stops_at_the_ends() {
        // Three scenes: two steps, none, three.
        let counts = [2, 0, 3];
        let mut at = (0, Some(0));
        let mut seen = vec![at];
        loop {
            match walk(&mut |i| counts[i], counts.len(), at.0, at.1, 1) {
                Walk::To { scene, step } => at = (scene, step),
                Walk::End => break,
                Walk::Start => panic!("forward reached the start"),
            }
            seen.push(at);
        }
        assert_eq!(seen, [(0, Some(0)), (0, Some(1)), (1, None), (2, Some(0)), (2, Some(1)), (2, Some(2))]);
        // And back the same way, entering each scene at its last step.
        let mut back = vec![at];
        loop {
            match walk(&mut |i| counts[i], counts.len(), at.0, at.1, -1) {
                Walk::To { scene, step } => at = (scene, step),
                Walk::Start => break,
                Walk::End => panic!("backward reached the end"),
            }
            back.push(at);
        }
        back.reverse();
        assert_eq!(back, seen);
        // A scene whose state left its steps (and was never walked) starts at its first step.
        assert_eq!(walk(&mut |i| counts[i], counts.len(), 2, None, 1), Walk::To { scene: 2, step: Some(0) });
    }

    #[test]
    fn every_scene_shows_each_of_its_steps() {
        for e in scenes::REGISTRY {
            let mut s = (e.make)();
            let n = s.steps().len();
            for i in (0..n).chain((0..n).rev()) {
                s.show_step(i);
                assert_eq!(s.current_step(), Some(i), "{}: step {i} ({})", e.info.name, s.steps()[i]);
            }
            // The loop ends at step 0; a step past the end leaves it there.
            s.show_step(n);
            assert!(n == 0 || s.current_step() == Some(0), "{}: a step past the end changed it", e.info.name);
        }
    }

    /// Presses `key` in `app` once (a frame at `time`) and returns the state.
    fn press(ctx: &egui::Context, app: &mut RotlabApp, key: egui::Key, time: f64) -> String {
        let ev =
            egui::Event::Key { key, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() };
        let mut out = ctx
            .run_ui(egui::RawInput { events: vec![ev], time: Some(time), ..Default::default() }, |ui| app.ui_root(ui));
        out.textures_delta.clear();
        app.state_string()
    }

    #[test]
    fn page_down_walks_the_whole_lecture_from_the_first_step_and_says_where_it_ends() {
        let ctx = egui::Context::default();
        let first = scenes::REGISTRY[0].info.name;
        let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(format!("scene={first}"))), None, Orbit::Fixed);
        let mut time = 0.0;
        let mut walked: Vec<(usize, Option<usize>)> = Vec::new();
        for _ in 0..200 {
            time += 0.5;
            press(&ctx, &mut app, egui::Key::PageDown, time);
            let here = (app.current, app.scenes[app.current].as_ref().and_then(|s| s.current_step()));
            if walked.last() == Some(&here) {
                break;
            }
            walked.push(here);
        }
        let mut want = Vec::new();
        for (i, e) in scenes::REGISTRY.iter().enumerate() {
            let n = (e.make)().steps().len();
            if n == 0 {
                want.push((i, None));
            }
            want.extend((0..n).map(|k| (i, Some(k))));
        }
        // The first press leaves the first scene's default state (its step 1 where it has steps).
        let start = want.iter().position(|w| Some(w) == walked.first()).expect("the walk starts in the lecture");
        assert_eq!(walked, want[start..], "PageDown skipped or repeated a step");
        assert!(
            app.notes.iter().any(|n| n.text.starts_with("The end of the lecture")),
            "no word at the end of the lecture"
        );
        assert_eq!(app.current, scenes::REGISTRY.len() - 1, "the walk wrapped around");
    }
}

#[cfg(test)]
mod exercise_tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    /// A host that hands the app queued answers and records what it reports and saves.
    #[derive(Default, Clone)]
    struct CourseHost {
        start: String,
        answers: Rc<RefCell<Vec<String>>>,
        reports: Rc<RefCell<Vec<String>>>,
        saved: Rc<RefCell<Option<String>>>,
    }

    impl Host for CourseHost {
        fn initial_state(&mut self) -> String {
            self.start.clone()
        }
        fn take_answer(&mut self) -> Option<String> {
            self.answers.borrow_mut().pop()
        }
        fn report_exercise(&mut self, json: &str) {
            self.reports.borrow_mut().push(json.to_owned());
        }
        fn load_progress(&mut self) -> Option<String> {
            self.saved.borrow().clone()
        }
        fn save_progress(&mut self, json: &str) {
            *self.saved.borrow_mut() = Some(json.to_owned());
        }
    }

    fn frame(ctx: &egui::Context, app: &mut RotlabApp, t: f64) {
        let mut out = ctx.run_ui(egui::RawInput { time: Some(t), ..Default::default() }, |ui| app.ui_root(ui));
        out.textures_delta.clear();
    }

    #[test]
    fn a_course_page_answers_an_exercise_and_hears_every_attempt() {
        let p = crate::exercise::problem("quat-product", 11).expect("known");
        let host = CourseHost { start: p.link.clone(), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(app.state_string().contains("ex=quat-product&seed=11"), "{}", app.state_string());
        // Not parsing, wrong, right: one report each, only two attempts.
        for a in [p.solution.clone(), p.near_miss(), "wxyz:1,".to_owned()] {
            host.answers.borrow_mut().push(a);
        }
        for t in 0..3 {
            frame(&ctx, &mut app, f64::from(t));
        }
        let reports: Vec<serde_json::Value> =
            host.reports.borrow().iter().map(|r| serde_json::from_str(r).expect("JSON")).collect();
        assert_eq!(reports.len(), 3);
        assert!(reports[0]["error"].is_string() && reports[0]["attempts"] == 0, "{:?}", reports[0]);
        assert_eq!((reports[1]["solved"].as_bool(), reports[1]["attempts"].as_u64()), (Some(false), Some(1)));
        assert_eq!((reports[2]["solved"].as_bool(), reports[2]["attempts"].as_u64()), (Some(true), Some(2)));
        assert_eq!(reports[2]["score"], 1.0);
        // Progress was saved, and a new app (a reload) reads it back.
        let again = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(again.progress.is_solved("quat-product"));
    }

    /// While a predict or compute question is open, the caption under the views and the views'
    /// values in words hold back the lesson (quat-product's caption names its very trap); once
    /// the solution is shown they come back, and the state carries the reveal's keys.
    #[test]
    fn an_open_question_holds_back_the_caption_until_answered_or_shown() {
        for (id, seed) in [("quat-product", 3), ("quat-order", 0), ("slerp-nlerp-fastest", 2), ("euler-where", 0)] {
            let p = crate::exercise::problem(id, seed).expect("known");
            let host = CourseHost { start: p.link.clone(), ..Default::default() };
            let ctx = egui::Context::default();
            let mut app = RotlabApp::with_host(&ctx, Box::new(host), None, Orbit::Fixed);
            assert_eq!(app.caption(), QUESTION_CAPTION, "{id}");
            app.exercise_action(exercises::Action::Reveal, 1.0);
            assert!(app.exercise.as_ref().is_some_and(|s| s.revealed), "{id}");
            assert_ne!(app.caption(), QUESTION_CAPTION, "{id}");
            let state = HashState::parse(&app.state_string());
            for (k, v) in HashState::parse(&p.reveal).iter() {
                assert_eq!(state.get(k), Some(v), "{id}: {k} in {}", app.state_string());
            }
        }
        let p = crate::exercise::problem("quat-product", 3).expect("known");
        let app = RotlabApp::with_host(
            &egui::Context::default(),
            Box::new(StaticHost(p.link.split("&ex=").next().unwrap_or_default().to_owned())),
            None,
            Orbit::Fixed,
        );
        assert!(app.info().caption.contains("q2 * q1"), "the scene's own caption names the order");
    }

    /// A predict question answered right shows what was predicted: slerp-way's long way round,
    /// with q1's sign as the question wrote it; the embed stays an embed.
    #[test]
    fn a_right_prediction_then_shows_it_in_the_scene() {
        let p = (0..200u64)
            .map(|seed| crate::exercise::problem("slerp-way", seed).expect("known"))
            .find(|p| p.solution == "long")
            .expect("a long-way seed");
        let host = CourseHost { start: format!("{}&embed=1", p.link), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(!app.state_string().contains("long=1"), "{}", app.state_string());
        host.answers.borrow_mut().push("short".to_owned());
        frame(&ctx, &mut app, 0.0);
        assert!(!app.state_string().contains("long=1"), "a wrong answer moves nothing: {}", app.state_string());
        host.answers.borrow_mut().push("long".to_owned());
        frame(&ctx, &mut app, 1.0);
        let state = HashState::parse(&app.state_string());
        for (k, v) in HashState::parse(&p.reveal).iter() {
            assert_eq!(state.get(k), Some(v), "{k} in {}", app.state_string());
        }
        assert_eq!(state.get("embed"), Some("1"));
        assert!(app.exercise.as_ref().is_some_and(|s| s.solved && !s.revealed));
    }

    #[test]
    fn bad_exercise_links_open_the_scene_with_a_note() {
        for (state, says) in [
            ("scene=gimbal&ex=nope&seed=1", "unknown exercise"),
            ("scene=gimbal&ex=gimbal-lock&seed=-3", "seed"),
            ("scene=slerp&ex=gimbal-lock&seed=1", "gimbal scene"),
        ] {
            let ctx = egui::Context::default();
            let app = RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), None, Orbit::Fixed);
            assert!(app.exercise.is_none(), "{state}");
            assert!(
                app.notes.iter().any(|n| n.text.contains(says)),
                "{state}: {:?}",
                app.notes.iter().map(|n| &n.text).collect::<Vec<_>>()
            );
            assert!(!app.state_string().contains("ex="), "{state}");
        }
    }

    #[test]
    fn a_make_exercise_is_measured_live_and_checked_from_the_view() {
        let p = crate::exercise::problem("gimbal-lock", 5).expect("known");
        let host = CourseHost { start: p.link.clone(), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        frame(&ctx, &mut app, 0.0);
        let live = app.exercise.as_ref().and_then(|s| s.live.as_ref()).map(|(_, v)| v.correct);
        assert_eq!(live, Some(false), "the start is not at lock");
        // The solution applied as the scene's state (what a drag there would reach).
        app.apply_state(&p.reveal, 1.0);
        frame(&ctx, &mut app, 1.0);
        let live = app.exercise.as_ref().and_then(|s| s.live.as_ref()).map(|(_, v)| v.correct);
        assert_eq!(live, Some(true), "the revealed state is at lock: {}", app.state_string());
        app.exercise_action(exercises::Action::CheckView, 2.0);
        let last = host.reports.borrow().last().cloned().unwrap_or_default();
        assert!(last.contains("\"solved\":true"), "{last}");
    }
}

#[cfg(test)]
mod grading_tests {
    //! The issue's course page, step by step: a student shows a solution, practises another,
    //! then solves the graded one; an embed stays an embed through every button.
    use super::*;
    use crate::app::exercises::Action;

    fn app(start: &str) -> (egui::Context, RotlabApp) {
        let ctx = egui::Context::default();
        let app = RotlabApp::with_host(&ctx, Box::new(StaticHost(start.to_owned())), None, Orbit::Fixed);
        (ctx, app)
    }

    fn keys(app: &RotlabApp) -> HashState {
        HashState::parse(&app.state_string())
    }

    #[test]
    fn every_card_button_keeps_an_embed_an_embed() {
        for ex in ["gimbal-lock", "slerp-way", "quat-product"] {
            let p = crate::exercise::problem(ex, 5).expect("known");
            let (_ctx, mut app) = app(&format!("{}&embed=1&controls=full&backend=webgl2", p.link));
            for action in [Action::Hint, Action::Reveal, Action::Another, Action::Close] {
                app.exercise_action(action.clone(), 1.0);
                let st = keys(&app);
                for (k, v) in [("embed", "1"), ("controls", "full"), ("backend", "webgl2")] {
                    assert_eq!(st.get(k), Some(v), "{ex} after {action:?}: {}", app.state_string());
                }
            }
        }
    }

    #[test]
    fn a_locked_seed_is_never_replaced_and_practice_is_said() {
        let p = crate::exercise::problem("quat-product", 3).expect("known");
        let (_ctx, mut app) = app(&format!("{}&embed=1&lock=1", p.link));
        app.exercise_action(Action::Reveal, 1.0);
        assert!(app.exercise.as_ref().is_some_and(|s| s.revealed && !s.is_practice()));
        app.exercise_action(Action::Another, 2.0);
        let st = keys(&app);
        assert_eq!((st.get("lock"), st.get("graded"), st.get("embed")), (Some("1"), Some("3"), Some("1")));
        let practice_seed = app.exercise.as_ref().map(|s| s.problem.seed);
        assert!(practice_seed.is_some_and(|s| s != 3), "{}", app.state_string());
        let practice = app.exercise.as_ref().map(|s| s.problem.clone()).expect("open");
        app.submit_answer(&practice.solution, 3.0);
        assert!(app.exercise.as_ref().is_some_and(|s| s.is_practice() && s.solved));
        // A reload of the practice link opens the practice numbers, the graded seed still known.
        let (_ctx2, reloaded) = app_with_progress(&app.state_string(), &app.progress);
        assert_eq!(reloaded.exercise.as_ref().map(|s| (s.problem.seed, s.graded)), Some((practice.seed, Some(3))));
        app.exercise_action(Action::Graded, 4.0);
        assert_eq!(keys(&app).get("seed"), Some("3"));
        assert_eq!(keys(&app).get("graded"), None);
        let s = app.exercise.as_ref().expect("open");
        assert!(s.revealed && !s.is_practice(), "the graded seed's reveal is remembered");
        app.submit_answer(&p.solution, 5.0);
        let graded = app.progress.record("quat-product", 3).expect("graded record");
        assert!(graded.correct && !graded.solved && graded.revealed && !graded.practice, "{graded:?}");
        let other = app.progress.record("quat-product", practice.seed).expect("practice record");
        assert!(other.solved && other.practice, "{other:?}");
    }

    fn app_with_progress(start: &str, progress: &exercises::Progress) -> (egui::Context, RotlabApp) {
        let (ctx, mut app) = app(start);
        app.progress = progress.clone();
        app.apply_state(start, 0.0);
        app.exercise = None;
        app.apply_state(start, 0.0);
        (ctx, app)
    }
}

#[cfg(test)]
mod overlay_tests {
    use super::*;

    fn press(ctx: &egui::Context, app: &mut RotlabApp, key: egui::Key, t: f64) {
        let ev =
            egui::Event::Key { key, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() };
        let mut out =
            ctx.run_ui(egui::RawInput { events: vec![ev], time: Some(t), ..Default::default() }, |ui| app.ui_root(ui));
        out.textures_delta.clear();
    }

    #[test]
    fn esc_closes_the_help_and_a_scene_change_closes_it_too() {
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost("scene=gimbal".into())), None, Orbit::Fixed);
        press(&ctx, &mut app, egui::Key::F1, 0.0);
        assert!(app.help_open, "F1 opens the help");
        app.guide.glossary_open = true;
        press(&ctx, &mut app, egui::Key::Escape, 0.5);
        assert!(!app.help_open && !app.guide.glossary_open, "Esc closes the help and the glossary");
        press(&ctx, &mut app, egui::Key::F1, 1.0);
        assert!(app.help_open);
        press(&ctx, &mut app, egui::Key::PageDown, 1.5);
        press(&ctx, &mut app, egui::Key::PageDown, 2.0);
        for t in 0..8 {
            press(&ctx, &mut app, egui::Key::PageDown, 2.5 + f64::from(t));
        }
        assert_ne!(app.info().name, "gimbal", "the walk left the gimbal");
        assert!(!app.help_open, "a scene change closes the help");
    }

    #[test]
    fn the_4d_toggle_turns_drags_in_s3_views_into_4d_turns() {
        let ctx = egui::Context::default();
        let mut seen = Vec::new();
        for on in [false, true] {
            ctx.data_mut(|d| d.remove::<bool>(egui::Id::unique("rotlab turn S3 in 4-D")));
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                if on {
                    // What a click on the toggle does.
                    ui.ctx().data_mut(|d| d.insert_temp(egui::Id::unique("rotlab turn S3 in 4-D"), true));
                }
                seen.push(crate::ui::s3::turns_in_4d(ui));
            });
            out.textures_delta.clear();
        }
        assert_eq!(seen, [false, true]);
    }
}

#[cfg(test)]
mod key_rule_tests {
    //! One rule for keys: typing into any text or number field is never a shortcut.
    use super::*;
    use egui::{Event, Key, Pos2, Rect, Vec2};

    fn key(k: Key) -> Event {
        Event::Key { key: k, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() }
    }

    fn frame(ctx: &egui::Context, app: &mut RotlabApp, size: Vec2, t: &mut f64, events: Vec<Event>) {
        *t += 0.05;
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, size)),
            time: Some(*t),
            events,
            ..Default::default()
        };
        let mut out = ctx.run_ui(input, |ui| app.ui_root(ui));
        out.textures_delta.clear();
    }

    /// Everything a shortcut changes: the scene, its step, every view's zoom, the help, presenter
    /// mode, the hidden panel and large type.
    fn shortcuts(ctx: &egui::Context, app: &mut RotlabApp) -> String {
        let step = app.scene().current_step();
        format!(
            "scene {} step {step:?} zoom {:?} help {} presenter {} hidden {} type {}",
            app.current,
            app.cameras[app.current].zoom,
            app.help_open,
            app.presenter,
            app.panel_hidden,
            ctx.zoom_factor()
        )
    }

    /// Every key egui has that types one visible character, with that character.
    fn printable() -> Vec<(Key, String)> {
        Key::ALL
            .iter()
            .filter_map(|&k| {
                // The minus key's symbol is "−"; it types "-". (Arrows' symbols type nothing.)
                let s = k.symbol_or_name().replace('−', "-");
                (s.len() == 1 && s.chars().all(|c| c.is_ascii_graphic())).then_some((k, s))
            })
            .collect()
    }

    /// Tabs through the page at `size`; in every text or number field reached, types every
    /// printable key (one frame each) and then clicks it and types `−` within one frame. Returns
    /// how many fields it typed into.
    fn type_everywhere(state: &str, size: Vec2) -> usize {
        let ctx = egui::Context::default();
        let mut app =
            RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some("test".into()), Orbit::Interactive);
        let mut t = 0.0;
        for _ in 0..3 {
            frame(&ctx, &mut app, size, &mut t, vec![]);
        }
        let keys = printable();
        let mut seen = Vec::new();
        for _ in 0..80 {
            frame(&ctx, &mut app, size, &mut t, vec![key(Key::Tab)]);
            frame(&ctx, &mut app, size, &mut t, vec![]);
            let Some(id) = ctx.memory(|m| m.focused()) else { continue };
            if !ctx.text_edit_focused() || seen.contains(&id) {
                continue;
            }
            seen.push(id);
            let before = shortcuts(&ctx, &mut app);
            for (k, text) in &keys {
                let focus = ctx.memory(|m| m.focused());
                assert_eq!(focus, Some(id), "{state} at {size:?}: the key before {text:?} took the field's focus");
                frame(&ctx, &mut app, size, &mut t, vec![key(*k), Event::Text(text.clone())]);
                let after = shortcuts(&ctx, &mut app);
                assert_eq!(after, before, "{state} at {size:?}: typing {text:?} into a field was a shortcut");
            }
            // A click on the field and a key typed within one frame (a quick student, or a slow
            // frame): the key is still the field's.
            frame(&ctx, &mut app, size, &mut t, vec![key(Key::Escape)]);
            frame(&ctx, &mut app, size, &mut t, vec![]);
            // (A number box is a narrow button again once it lets go of the keys.)
            // A field scrolled out of sight cannot be clicked.
            let screen = Rect::from_min_size(Pos2::ZERO, size);
            if let Some(r) = ctx
                .read_response(id)
                .filter(|r| r.interact_rect.is_positive() && screen.contains(r.interact_rect.center()))
            {
                let at = r.interact_rect.center();
                let press = |pressed| Event::PointerButton {
                    pos: at,
                    button: egui::PointerButton::Primary,
                    pressed,
                    modifiers: Default::default(),
                };
                frame(&ctx, &mut app, size, &mut t, vec![Event::PointerMoved(at)]);
                frame(
                    &ctx,
                    &mut app,
                    size,
                    &mut t,
                    vec![press(true), press(false), key(Key::Minus), Event::Text("-".into())],
                );
                let after = shortcuts(&ctx, &mut app);
                assert_eq!(after, before, "{state} at {size:?}: click then `-` in a field was a shortcut");
                // Back to where the Tab walk was.
                ctx.memory_mut(|m| m.request_focus(id));
                frame(&ctx, &mut app, size, &mut t, vec![]);
            }
        }
        seen.len()
    }

    #[test]
    fn typing_into_any_field_is_never_a_shortcut() {
        let mut states: Vec<String> = scenes::names().map(|n| format!("scene={n}")).collect();
        // The answer box of a compute exercise, and a make exercise's panel of sliders.
        states.push(crate::exercise::problem("quat-product", 3).expect("known").link);
        states.push(crate::exercise::problem("gimbal-lock", 5).expect("known").link);
        let mut total = 0;
        for state in &states {
            for size in [Vec2::new(1280.0, 720.0), Vec2::new(360.0, 640.0)] {
                total += type_everywhere(state, size);
            }
        }
        // Number boxes beside every slider, key editors, the answer box: dozens in all.
        assert!(total >= 20, "only {total} fields reached by Tab");
    }

    #[test]
    fn keys_are_still_shortcuts_when_no_field_has_them() {
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(
            &ctx,
            Box::new(StaticHost("scene=gimbal".to_owned())),
            Some("test".into()),
            Orbit::Interactive,
        );
        let size = Vec2::new(1280.0, 720.0);
        let mut t = 0.0;
        frame(&ctx, &mut app, size, &mut t, vec![]);
        frame(&ctx, &mut app, size, &mut t, vec![key(Key::Minus), Event::Text("-".into())]);
        let zoom = &app.cameras[app.current].zoom;
        assert!(!zoom.is_empty() && zoom.iter().all(|&z| z < 1.0), "{zoom:?}");
        frame(&ctx, &mut app, size, &mut t, vec![key(Key::P), Event::Text("p".into())]);
        assert!(app.presenter);
    }
}
