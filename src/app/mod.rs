//! The app shell shared by the desktop, the browser and headless rendering, in rooms: each part
//! owns its state and its `ui`, and a change that reaches beyond its room is a [`Command`],
//! applied here in one place ([`RotlabApp::apply`]).
//!
//! | room | what |
//! |---|---|
//! | `host` | what the app knows of the page, window or render it lives in ([`Host`]) |
//! | `keys` | the page's URL keys (`embed`, `controls`, `backend`) |
//! | `lecture` | the scenes (built once, kept) with their cameras, and the walk through their steps (the built-in deck) |
//! | `deck` | the deck player: a lecturer's own steps, their transitions, captions and keys |
//! | `deck_editor` | the deck editor: steps made from views, their words and order, the link and file |
//! | `steps` | the step bar |
//! | `top_bar` | the scene picker and the actions |
//! | `presenter` | presenter mode and the app's keys |
//! | `help` | the help overlay |
//! | `share` | Share, Embed and an embed's title |
//! | `export` | Export PNG |
//! | `figure` | a course page's many embeds: the poster asked for, the work kept for a restart |
//! | `study`, `exercises` | the open exercise, the progress, the card |
//! | `guide` | "Start here" and the glossary |
//! | `notes` | notes over the view and the screen reader's mirror |
//! | `panels` | how the frame is laid out: the side panel and caption, or an embed's strip |
//! | `layout` | where the last frame put things, and controls marked by name (`data-rotlab-layout`) |
//! | `style` | egui's look for rotlab |

use eframe::egui_wgpu;
use egui::Ui;

use crate::render::RenderError;
use crate::scenes;
use crate::spec::hash::HashState;
use crate::ui::viewport::{Orbit, ViewCameras};
use crate::ui::{GpuViews, Theme};

mod deck;
mod deck_editor;
pub mod exercises;
mod export;
mod figure;
pub mod guide;
#[cfg(not(target_arch = "wasm32"))]
pub mod harness;
mod help;
mod host;
mod keys;
mod layout;
mod lecture;
mod notes;
mod panels;
mod presenter;
mod share;
pub mod steps;
mod study;
mod style;
mod top_bar;

pub use help::{HELP_KEYS, HELP_WINDOW_ID};
pub use host::{DeckFetch, Host, Published, StaticHost};
pub use layout::Layout;
pub(crate) use layout::{Controls, mark};

/// A change that reaches beyond the room that asked for it. Rooms send them while they draw;
/// the app applies them after the frame's widgets have run ([`RotlabApp::apply`]), before the
/// state is published, and draws the next frame at once.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Command {
    /// Show scene `i` (registry index) as the user left it: a new history entry.
    SwitchScene(usize),
    /// Scene `i` at its step `k` (where it has one): the route's jumps.
    ShowStep(usize, usize),
    /// One step forward (+1) or back (−1): PageDown, the step bar. Through the deck while one
    /// plays, else through the lecture.
    Walk(i32),
    /// One step of the lecture itself (the route's bar), deck or not.
    WalkLecture(i32),
    /// Home / End (and PageDown's kin) in a deck.
    Deck(deck::Go),
    /// Open exercise `id` in its scene with a fresh seed.
    StartExercise(&'static str),
    /// What the open exercise's card asked.
    Exercise(exercises::Action),
    /// Forget the progress kept in this browser.
    ResetProgress,
    /// Open or close the help.
    ToggleHelp,
    /// Esc: close the help, the snippet, the export window, the route and the glossary.
    CloseOverlays,
    /// Copy the link to this view (Share).
    CopyShareLink,
    /// Open the `<iframe>` snippet of this view (Embed).
    OpenSnippet,
    /// Open the Export PNG window.
    OpenExport,
    /// Full screen on or off.
    ToggleFullscreen,
    /// Show this state as a link would (a deck editor's step, or its deck played): a new
    /// history entry.
    Open(String),
    /// Save a file (name, text) through the host: the deck editor's "Download deck".
    SaveFile(String, String),
    /// Show the host's file picker for a deck file.
    PickFile,
    /// The deck editor's "Add this view as a step": the view shown now.
    AddDeckView,
    /// The deck editor's "Use this view": step `i` becomes the view shown now.
    RetakeDeckStep(usize),
}

pub struct RotlabApp {
    host: Box<dyn Host>,
    lecture: lecture::Lecture,
    page: keys::PageKeys,
    presenter: presenter::Presenter,
    help: help::Help,
    share: share::Share,
    export: export::Export,
    study: study::Study,
    /// "Start here" and the glossary.
    guide: guide::Guide,
    notes: notes::Notes,
    figure: figure::Figure,
    deck: deck::DeckPlayer,
    deck_editor: deck_editor::DeckEditor,
    /// What the rooms asked for this frame.
    commands: Vec<Command>,
    /// The last change was a navigation: the next publish makes a new history entry.
    new_entry: bool,
    /// Backend name once known (`None` without wgpu: then no 3-D view is possible).
    backend: Option<String>,
    /// Frames drawn so far: egui may lay one frame out twice (a discarded first pass, e.g. for a
    /// new grid), and that is still one frame, so only first passes count.
    frames: u64,
    /// Orbit control (off for headless renders).
    orbit: Orbit,
    start_time: Option<f64>,
    /// Where the last frame put things.
    layout: Layout,
}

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
        app.export.render_state = cc.wgpu_render_state.clone();
        app
    }

    /// The app with an explicit backend name (headless renders install `GpuViews` themselves).
    pub fn with_host(ctx: &egui::Context, mut host: Box<dyn Host>, backend: Option<String>, orbit: Orbit) -> Self {
        crate::fonts::install(ctx);
        style::legible_style(ctx);
        style::resting_finger_drags(ctx);
        host.attach(ctx);
        let initial = host.initial_state();
        let study = study::Study::load(host.as_mut());
        let deck_editor = deck_editor::DeckEditor::load(host.as_mut());
        let mut app = Self {
            host,
            lecture: lecture::Lecture::new(),
            page: keys::PageKeys::default(),
            presenter: presenter::Presenter::default(),
            help: help::Help::default(),
            share: share::Share::default(),
            export: export::Export::default(),
            study,
            guide: guide::Guide::default(),
            notes: notes::Notes::default(),
            figure: figure::Figure::default(),
            deck: deck::DeckPlayer::default(),
            deck_editor,
            commands: Vec::new(),
            new_entry: false,
            backend,
            frames: 0,
            orbit,
            start_time: None,
            layout: Layout::default(),
        };
        app.apply_state(&initial, 0.0);
        app.figure.restore(app.host.as_mut(), &mut app.study);
        app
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
        app.share.open_link = false;
        (ctx, app)
    }

    /// An embed's live chrome in an offscreen picture: its step bar and "open in rotlab". A
    /// poster shows them (the live view then takes its place without a jump); an exported image
    /// does not (they are dead there).
    pub fn set_live_chrome(&mut self, on: bool) {
        self.share.open_link = on;
    }

    /// Applies a URL-hash state: unknown keys warn on the console, bad values show a note
    /// and fall back to their defaults. A state with `deck=` plays that deck from its `step=`
    /// (the step's view, with the link's `embed`, `controls` and `backend`); one without stops
    /// the deck playing.
    pub fn apply_state(&mut self, text: &str, now: f64) {
        let mut state = HashState::parse(text);
        let mut notes = Vec::new();
        // The view a deck's move starts from (only a deck link needs it).
        let current = if state.get("deck").is_some() { self.state_string() } else { String::new() };
        let host = &mut self.host;
        match self.deck.open((&state, text), &current, now, &mut |link| host.read_deck(link), &mut notes) {
            deck::Opened::Cut(view) => {
                let mut view = HashState::parse(&view);
                for k in ["embed", "controls", "backend"] {
                    if let Some(v) = state.get(k) {
                        view.set(k, v);
                    }
                }
                self.apply_view(view, now, notes);
            }
            deck::Opened::Moving => self.say(&notes, now),
            // Opened again by `deck_frame` once read.
            deck::Opened::Waiting => {}
            deck::Opened::NoDeck => {
                // A deck that did not read leaves its keys behind: its `step=` is no scene's.
                if state.remove("deck").is_some() {
                    state.remove("step");
                }
                self.apply_view(state, now, notes);
            }
        }
    }

    /// Applies a view's state (see [`Self::apply_state`]), saying `notes` from before with its own.
    // Not inlined: its callers would each get a copy in the wasm.
    #[inline(never)]
    fn apply_view(&mut self, state: HashState, now: f64, mut notes: Vec<String>) {
        let state = study::with_exercise_setup(state);
        notes.extend(state.issues.iter().cloned());
        // One rule for the scene, checked against the registry (the spec's default, `slerp`,
        // for a missing or unknown name).
        let (scene, issue) = scenes::from_state(&state);
        if let Some(e) = issue {
            notes.push(format!("{e} (showing {})", scenes::REGISTRY[scene].info.name));
        }
        let known: Vec<&str> = (scenes::REGISTRY[scene].info.keys)();
        for key in state.unknown_keys(&known) {
            self.host.warn(&format!("rotlab: ignoring unknown URL key {key:?}"));
        }
        self.page = keys::PageKeys::read(&state, &mut notes);
        let cameras = ViewCameras::from_keys(&state, &mut notes);
        if self.lecture.open(scene, cameras, &state, &mut notes) {
            self.left_scene();
        }
        self.study.open(&state, self.lecture.info().name, now, &mut notes);
        self.say(&notes, now);
    }

    /// Says each of `notes` over the view and on the console.
    fn say(&mut self, notes: &[String], now: f64) {
        for n in notes {
            self.host.warn(&format!("rotlab: {n}"));
            self.notes.say(n, now, 10.0);
        }
    }

    /// The address bar's hash: the view's state, or while a deck plays its link and step with
    /// the page's own keys.
    fn address(&self, state: &str) -> String {
        if let Some(waiting) = self.deck.waiting() {
            return waiting.to_owned();
        }
        if !self.deck.is_playing() {
            // While the walk moves to a step, the address is the step's (written once, not at
            // every frame of the move: browsers limit how often a page may replace it).
            return self.deck.heading().unwrap_or(state).to_owned();
        }
        let mut address = HashState::new();
        self.deck.write_keys(&mut address);
        self.page.write(&mut address);
        address.to_hash_string()
    }

    /// The current state in URL-hash grammar (without `#`).
    pub fn state_string(&self) -> String {
        let mut state = HashState::new();
        state.set("scene", self.lecture.info().name);
        // `apply_state` always builds the current scene; an unbuilt one would write defaults.
        if let Some(scene) = self.lecture.built() {
            scene.write_state(&mut state);
        }
        self.study.mask_answer(&mut state);
        self.lecture.cameras().write_keys(&mut state);
        self.page.write(&mut state);
        self.study.write_keys(&mut state);
        state.to_hash_string()
    }

    /// Whether a transition to a step is under way (a deck's, or the walk's within a scene):
    /// the coming frames move the view, so its state is not yet the step's.
    pub fn is_moving(&self) -> bool {
        self.deck.is_moving()
    }

    /// Where the last frame put the scene, its views and the side panel.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Forces embed mode (headless renders show what an iframe shows).
    pub fn set_embed(&mut self, embed: bool) {
        self.page.embed = embed;
    }

    /// The title of what is shown: the scene's, as its state has it ([`scenes::Scene::title`]).
    pub fn scene_title(&self) -> String {
        self.lecture.built().map_or_else(|| self.lecture.info().title.to_owned(), |s| s.title())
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
        self.deck_frame(ui, now);
        let hidden = self.study.question_open();
        self.lecture.scene().hide_answers(hidden);
        let theme = Theme::from_ctx(ui.ctx());
        self.layout = Layout::default();
        self.notes.expire(now);
        self.presenter.begin_frame(ui.ctx());
        if self.page.embed {
            self.embed_strip(ui, &theme);
        } else {
            self.chrome(ui, &theme);
        }
        if let Some(text) = self.export.poll(ui, self.host.as_mut()) {
            self.notes.say(&text, now, 6.0);
        }
        if self.backend.is_some() {
            crate::ui::viewport::mark_frame(ui, self.lecture.new_scene);
        }
        self.central(ui, theme, now - start);
        self.layout.views = crate::ui::viewport::views_drawn(ui.ctx());
        self.host.publish_layout(&self.layout.to_json(ui.ctx().zoom_factor()));
        self.count_frame(ui);
        // Shortcuts after every widget has had this frame's keys: a field clicked and typed
        // into within one frame has focus by now (see `Presenter::typing`).
        self.presenter.keys(ui, self.page.embed, &mut self.commands);
        self.apply_commands(ui.ctx(), now);
        self.deck_files(ui.ctx());
        self.deck_link(ui.ctx());
        self.deck_editor.keep(self.host.as_mut());
        let state = self.state_string();
        if let Some(s) = self.study.exercise.as_mut() {
            s.measure(&state);
        }
        let address = self.address(&state);
        let step = self.deck.step().map(|s| s.id.as_str());
        let new_entry = std::mem::take(&mut self.new_entry);
        self.host.publish(&Published { address: &address, state: &state, step, new_entry });
        if self.figure.frame(self.host.as_mut(), &self.study) {
            self.request_poster(ui.ctx());
        }
        self.announce(ui.ctx(), now);
        self.host.frame_done(self.frames);
    }

    /// The scene's area: its views, an embed's title over them, and the notes.
    fn central(&mut self, ui: &mut Ui, theme: Theme, time: f64) {
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let rect = ui.max_rect();
            self.layout.scene = rect;
            let embed_title = self.page.embed.then(|| self.share.embed_title(ui, rect, self.scene_title(), &theme));
            let cx = lecture::ViewsCx {
                theme,
                time,
                orbit: self.orbit,
                typing: self.presenter.typing(ui.ctx()),
                gpu: self.backend.is_some(),
            };
            self.lecture.views(ui, rect, cx);
            if let Some(title) = embed_title {
                let url = share::full_view_url(self.host.page_url(), &self.state_string());
                self.share.paint_embed_title(ui, title, url, &theme);
            }
            self.notes.show(ui, rect, &theme);
        });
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
        if self.lecture.needs_repaint() && !self.host.is_offscreen() {
            ui.ctx().request_repaint();
        }
        // Only a pass that is painted delivers the frame clock's news (see `Lecture::new_scene`).
        if !ui.ctx().will_discard() {
            self.lecture.new_scene = false;
        }
    }

    /// Applies what the rooms asked for this frame, in order; the next frame shows it.
    fn apply_commands(&mut self, ctx: &egui::Context, now: f64) {
        if self.commands.is_empty() {
            return;
        }
        for c in std::mem::take(&mut self.commands) {
            self.apply(c, ctx, now);
        }
        ctx.request_repaint();
    }

    /// The one place a [`Command`] takes effect.
    fn apply(&mut self, command: Command, ctx: &egui::Context, now: f64) {
        match command {
            Command::SwitchScene(i) => self.switch_scene(i),
            Command::ShowStep(i, k) => {
                self.deck.stop_moving();
                if self.lecture.show_step(i, k) {
                    self.left_scene();
                }
                self.new_entry = true;
            }
            Command::Walk(delta) if self.deck.is_playing() => self.deck_go(deck::Go::By(delta), now),
            Command::Walk(delta) | Command::WalkLecture(delta) => self.walk(delta, now),
            Command::Deck(go) => self.deck_go(go, now),
            Command::StartExercise(id) => {
                if let Some(i) = crate::exercise::find(id).and_then(|e| scenes::names().position(|n| n == e.scene)) {
                    self.switch_scene(i);
                }
                self.start_exercise(id, now);
            }
            Command::Exercise(action) => self.exercise_action(action, now),
            Command::ResetProgress => {
                self.study.progress = exercises::Progress::default();
                self.study.save(self.host.as_mut());
            }
            Command::ToggleHelp => self.help.toggle(ctx),
            Command::CloseOverlays => {
                self.help.close(ctx, true);
                self.share.snippet = None;
                self.export.window_open = false;
                self.guide.route_open = false;
                self.guide.glossary_open = false;
            }
            Command::CopyShareLink => {
                ctx.copy_text(share::share_url(self.host.page_url(), &self.state_string()));
                self.notes.say("Link to this view copied.", now, 3.0);
            }
            Command::OpenSnippet => {
                let snippet = share::embed_snippet(self.host.page_url(), &self.state_string(), &self.scene_title());
                self.share.snippet = Some(snippet);
            }
            Command::OpenExport => self.export.window_open = true,
            Command::ToggleFullscreen => self.host.toggle_fullscreen(ctx),
            Command::Open(state) => {
                self.apply_state(&state, now);
                self.new_entry = true;
            }
            Command::SaveFile(name, text) => {
                let said = match self.host.save_file(&name, text.as_bytes()) {
                    Ok(to) => format!("Saved {to}."),
                    Err(e) => format!("Could not save {name}: {e}"),
                };
                self.deck_editor.note = Some(said);
            }
            Command::PickFile => {
                self.host.pick_file();
            }
            Command::AddDeckView => {
                let state = self.state_string();
                self.deck_editor.add_view(&state);
            }
            Command::RetakeDeckStep(i) => {
                let state = self.state_string();
                self.deck_editor.retake(i, &state);
            }
        }
    }

    /// Shows scene `target` as the user left it: a new history entry.
    fn switch_scene(&mut self, target: usize) {
        if self.lecture.switch(target) {
            self.left_scene();
            self.new_entry = true;
        }
    }

    /// What a scene change closes: the help, the embed snippet and an exercise are about the
    /// scene being left.
    fn left_scene(&mut self) {
        // A walk's move between the last scene's steps ends with it.
        self.deck.stop_moving();
        self.help.open = false;
        self.share.snippet = None;
        self.study.exercise = None;
    }

    /// One step of the lecture (PageDown / PageUp, presenter arrows, the step bar); the ends of
    /// the lecture say so.
    fn walk(&mut self, delta: i32, now: f64) {
        let before = self.state_string();
        // On the way to a step, the walk goes on from that step (the views between are at none).
        match self.lecture.walk(delta, self.deck.is_walking()) {
            lecture::Walked::Moved { left } => {
                if left {
                    self.left_scene();
                } else {
                    // Within a scene the step is reached as a deck's is: by a transition from
                    // the view as it was (the coming frames draw it). Into another scene, a cut.
                    let step = self.state_string();
                    self.deck.glide(&before, step, crate::spec::deck::DEFAULT_TRANSITION_MS, now);
                }
                self.new_entry = true;
            }
            lecture::Walked::End => {
                self.notes.say("The end of the lecture: this is the last step of the last scene.", now, 4.0);
            }
            lecture::Walked::Start => {
                self.notes.say("The start of the lecture: this is the first step of the first scene.", now, 4.0);
            }
        }
    }

    /// Keeps the screen-reader mirror current: the scene's title and values in words, and the
    /// open exercise. While a question is open the views' values in words would answer it.
    fn announce(&mut self, ctx: &egui::Context, now: f64) {
        let mut text = format!("{}. ", self.lecture.info().title);
        if !self.study.question_open() {
            text.push_str(&self.lecture.scene().describe());
        }
        if let Some(d) = self.study.describe() {
            text.push(' ');
            text.push_str(&d);
        }
        self.notes.announce(self.host.as_mut(), ctx, text, now);
    }

    /// Uses this GPU for Export PNG (eframe provides it; tests and other hosts may set one).
    pub fn set_render_state(&mut self, rs: egui_wgpu::RenderState) {
        self.export.render_state = Some(rs);
    }

    /// Renders the current state offscreen at `size` physical pixels and `pixels_per_point`
    /// (embed view, the given theme) and starts reading it back; a later frame hands the pixels
    /// to [`Host::save_png`].
    pub fn request_export(&mut self, size: [u32; 2], pixels_per_point: f32, dark: bool) -> Result<(), RenderError> {
        let [width, height] = size;
        self.render_view(&crate::ui::offscreen::RenderOptions { width, height, pixels_per_point, dark }, false)
    }

    /// Renders this view as the page's poster: the canvas's size and scale (at most 2×, which
    /// is sharp and keeps the page's record small), in the current theme.
    fn request_poster(&mut self, ctx: &egui::Context) {
        let ppp = ctx.pixels_per_point().clamp(1.0, 2.0);
        let size = ctx.content_rect().size() * ppp;
        let dark = ctx.theme() == egui::Theme::Dark;
        let (width, height) = (size.x.round().max(1.0) as u32, size.y.round().max(1.0) as u32);
        let opts = crate::ui::offscreen::RenderOptions { width, height, pixels_per_point: ppp, dark };
        if let Err(e) = self.render_view(&opts, true) {
            self.host.warn(&format!("rotlab: no poster: {e}"));
        }
    }

    /// The current state as an embed shows it, rendered offscreen (`Export::start`).
    fn render_view(&mut self, opts: &crate::ui::offscreen::RenderOptions, poster: bool) -> Result<(), RenderError> {
        let mut state = HashState::parse(&self.state_string());
        state.set("embed", "1");
        let state = state.to_hash_string();
        let backend = self.backend.clone().unwrap_or_default();
        let job = export::ExportJob { state: &state, backend: &backend, scene: self.lecture.info().name };
        self.export.start(&job, opts, poster)
    }
}

impl eframe::App for RotlabApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        self.ui_root(ui);
    }
}

#[cfg(test)]
mod tests;
