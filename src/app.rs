//! The app shell shared by the desktop, the browser and headless rendering: scene picker,
//! side panel, viewport, caption, notes; the URL-hash state in and out.

use crate::render::readback::Readback;
use crate::render::{Camera, RenderError};
use crate::scenes::{self, Scene, SceneCx, SceneInfo};
use crate::spec::hash::HashState;
use crate::spec::rotation::format_quat_spec;
use crate::ui::offscreen::{OffscreenRenderer, OffscreenTarget, RenderOptions};
use crate::ui::{GpuViews, Theme, viewport::Orbit};
use eframe::egui_wgpu;
use egui::{Align2, Color32, RichText, Ui};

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
    /// Each scene's own camera (and whether it was moved), kept like the scene.
    cameras: Vec<(Camera, bool)>,
    /// The last change was a navigation: the next publish makes a new history entry.
    new_entry: bool,
    /// Presenter mode: the arrow keys (with no widget focused) step like PageUp/PageDown.
    presenter: bool,
    /// The help overlay ("?" / F1) is open.
    help_open: bool,
    /// What an embed shows of the controls (`controls` in the URL).
    controls: Controls,
    /// Embed mode draws the "open in rotlab" link (not in exported images, where it is dead).
    open_link: bool,
    /// The side panel is hidden (H), leaving the view the whole width for a projector.
    panel_hidden: bool,
    current: usize,
    camera: Camera,
    embed: bool,
    notes: Vec<Note>,
    host: Box<dyn Host>,
    /// Backend name once known (`None` without wgpu: then no 3-D view is possible).
    backend: Option<String>,
    /// Frames drawn so far: egui may lay one frame out twice (a discarded first pass, e.g. for a
    /// new grid), and that is still one frame, so only first passes count.
    frames: u64,
    /// Whether the camera was moved from its default (only then is `cam` written).
    camera_moved: bool,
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

/// The help window's egui id (tests look for it).
pub const HELP_WINDOW_ID: &str = "rotlab help";

/// The help overlay's key table: key, what it does.
const HELP_KEYS: &[(&str, &str)] = &[
    ("PageDown / PageUp", "next / previous step of this scene, then the next / previous scene"),
    ("P", "presenter mode on/off: then → / ← step too (when no control has focus)"),
    ("F2", "large type, for the back of a lecture hall"),
    ("H", "hide / show the side panel"),
    ("F", "full screen on/off"),
    ("? or F1", "this help"),
    ("Tab, Enter, Space", "move between controls and press them; arrows move a focused slider"),
    ("drag / wheel", "turn the camera / zoom; double-click resets it"),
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
        host.attach(ctx);
        let initial = host.initial_state();
        let mut app = Self {
            scenes: scenes::REGISTRY.iter().map(|_| None).collect(),
            cameras: vec![(Camera::default(), false); scenes::REGISTRY.len()],
            new_entry: false,
            presenter: false,
            help_open: false,
            controls: Controls::Min,
            open_link: true,
            panel_hidden: false,
            current: 0,
            camera: Camera::default(),
            embed: false,
            notes: Vec::new(),
            host,
            backend,
            frames: 0,
            camera_moved: false,
            orbit,
            start_time: None,
            embed_snippet: None,
            announced: (String::new(), f64::NEG_INFINITY),
            render_state: None,
            settle_frames: 0,
            new_scene: false,
            export: Export { window_open: false, size: EXPORT_SIZES[0], offscreen: None, pending: None },
        };
        app.apply_state(&initial, 0.0);
        app
    }

    /// Applies a URL-hash state: unknown keys warn on the console, bad values show a note
    /// and fall back to their defaults.
    pub fn apply_state(&mut self, text: &str, now: f64) {
        let state = HashState::parse(text);
        let mut notes: Vec<String> = state.issues.clone();
        // One rule for the scene, checked against the registry (the spec's default, `slerp`,
        // for a missing or unknown name).
        let (scene, issue) = scenes::from_state(&state);
        if let Some(e) = issue {
            notes.push(format!("{e} (showing {})", scenes::REGISTRY[scene].info.name));
        }
        if scene != self.current {
            self.leaving_scene();
            self.cameras[self.current] = (self.camera, self.camera_moved);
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
        self.controls = match state.get_choice("controls", &Controls::NAMES) {
            Some(Ok(c)) => Controls::from_name(c),
            Some(Err(e)) => {
                notes.push(e.to_string());
                Controls::Min
            }
            None => Controls::Min,
        };
        self.camera = Camera::default();
        self.camera_moved = false;
        if state.get("cam").is_some() {
            let q = scenes::read_rotation(&state, "cam", Camera::default_orientation(), &mut notes);
            self.camera.world_from_camera = q;
            self.camera_moved = true;
        }
        self.scene().read_state(&state, &mut notes);
        for n in notes {
            log::warn!("rotlab: {n}");
            self.notes.push(Note { text: n, until: now + 10.0 });
        }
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
        if self.camera_moved {
            state.set("cam", &format_quat_spec(self.camera.world_from_camera));
        }
        if self.embed {
            state.set("embed", "1");
        }
        if self.controls != Controls::Min {
            state.set("controls", self.controls.name());
        }
        state.to_hash_string()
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
        let theme = Theme::from_ctx(ui.ctx());
        self.notes.retain(|n| n.until > now);
        self.presenter_keys(ui);

        if !self.embed {
            let narrow = ui.available_width() < NARROW;
            if narrow {
                // Phones: every control a 44-point target, as spec/visual.md asks for touch.
                touch_style(ui.style_mut());
            }
            self.top_bar(ui, narrow);
            let caption = self.scene().caption();
            if self.panel_hidden {
                egui::Panel::bottom("caption").show(ui, |ui| {
                    ui.add_space(4.0);
                    ui.label(caption);
                    ui.add_space(4.0);
                });
            } else if narrow {
                // Phones: the view on top, controls and then the caption below, scrolling.
                egui::Panel::bottom("scene panel").resizable(true).default_size(ui.available_height() * 0.45).show(
                    ui,
                    |ui| {
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            self.scene().panel(ui, &theme);
                            ui.separator();
                            ui.label(caption);
                        });
                    },
                );
            } else {
                egui::Panel::left("scene panel").resizable(true).default_size(320.0).min_size(240.0).show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        self.scene().panel(ui, &theme);
                    });
                });
                egui::Panel::bottom("caption").show(ui, |ui| {
                    ui.add_space(4.0);
                    ui.label(caption);
                    ui.add_space(4.0);
                });
            }
            self.snippet_window(ui);
            self.help_window(ui);
            self.export_window(ui, &theme, now);
        }
        if self.embed {
            self.embed_controls(ui, &theme);
        }
        self.poll_export(ui, now);

        if self.backend.is_some() {
            crate::ui::viewport::mark_frame(ui, self.new_scene);
        }
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let rect = ui.max_rect();
            // An embed's title and link sit over the view: the scene's labels keep out of them.
            let embed_title = self.embed.then(|| {
                let galley = ui.painter().layout_no_wrap(
                    self.info().title.to_owned(),
                    egui::FontId::proportional(15.0),
                    theme.text(),
                );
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
                (galley, title, link)
            });
            if self.backend.is_some() {
                let before = self.camera;
                let mut cx = SceneCx { theme, camera: &mut self.camera, orbit: self.orbit, time: now - start };
                let scene = self.scenes[self.current].get_or_insert_with(scenes::REGISTRY[self.current].make);
                scene.view(ui, rect, &mut cx);
                if self.camera != before {
                    self.camera_moved = true;
                }
            } else {
                ui.painter().text(
                    rect.center(),
                    Align2::CENTER_CENTER,
                    "No GPU renderer is available, so the 3-D view cannot be shown.",
                    egui::FontId::proportional(16.0),
                    theme.text(),
                );
            }
            if let Some((galley, title, link_rect)) = embed_title {
                // Title and "open in rotlab" share the top-left corner; scenes keep the other
                // corners for their own readouts.
                // On its own backplate: in a narrow embed it may run over a split line or a curve.
                ui.painter().rect_filled(title.expand(3.0), 3.0, theme.halo());
                ui.painter().galley(title.min, galley, theme.text());
                if self.open_link {
                    ui.painter().rect_filled(link_rect.expand(3.0), 3.0, theme.halo());
                    let full = self.full_view_url();
                    // The link in the accent's legible shade (egui's own blue is too light on
                    // the views' backdrops).
                    let link_text = RichText::new("open in rotlab").size(13.0).color(theme.ink(theme.accent()));
                    let link = egui::Hyperlink::from_label_and_url(link_text, full).open_in_new_tab(true);
                    // A little room to spare, so the link never wraps.
                    let room = egui::Rect::from_min_size(link_rect.min, link_rect.size() + egui::vec2(24.0, 4.0));
                    ui.scope_builder(egui::UiBuilder::new().max_rect(room), |ui| ui.add(link));
                }
            }
            self.show_notes(ui, rect, &theme);
        });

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
        let state = self.state_string();
        self.host.publish(&state, std::mem::take(&mut self.new_entry));
        self.announce(ui.ctx(), now);
        self.host.frame_done(self.frames);
    }

    /// Presenter mode: PageDown / PageUp step through each scene's preset steps, then on to the
    /// next scene in lecture order (a new history entry each); in presenter mode (P or the
    /// top-bar toggle) → / ← do the same while no widget has keyboard focus, so arrows on a
    /// focused slider stay the slider's. F2 toggles large type for the back of a lecture hall.
    fn presenter_keys(&mut self, ui: &Ui) {
        let free = ui.ctx().memory(|m| m.focused().is_none());
        let arrows = free && self.presenter;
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
            self.help_open = !self.help_open;
        }
        if hide && !self.embed {
            self.panel_hidden = !self.panel_hidden;
        }
        if full {
            self.host.toggle_fullscreen(ui.ctx());
        }
        if big {
            let zoom = ui.ctx().zoom_factor();
            ui.ctx().set_zoom_factor(if zoom > 1.2 { 1.0 } else { 1.5 });
        }
        let delta = if next {
            1
        } else if prev {
            -1
        } else {
            return;
        };
        self.new_entry = true;
        if self.scene().step(delta) {
            return;
        }
        let n = scenes::REGISTRY.len() as i64;
        let target = (self.current as i64 + i64::from(delta)).rem_euclid(n) as usize;
        self.switch_scene(target);
    }

    /// Shows scene `target` as the user left it (or fresh, the first time), with its own camera;
    /// the change is a new history entry.
    fn switch_scene(&mut self, target: usize) {
        if target == self.current || target >= self.scenes.len() {
            return;
        }
        self.cameras[self.current] = (self.camera, self.camera_moved);
        self.current = target;
        (self.camera, self.camera_moved) = self.cameras[target];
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
        let title = self.info().title.replace('"', "&quot;");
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
        let described = self.scene().describe();
        text.push_str(&described);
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
    fn embed_controls(&mut self, ui: &mut Ui, theme: &Theme) {
        let show = match self.controls {
            Controls::None => false,
            Controls::Min => self.scene().has_essentials(),
            Controls::Full => true,
        };
        if !show {
            return;
        }
        let full = self.controls == Controls::Full;
        let max = ui.available_height() * 0.5;
        egui::Panel::bottom("embed controls").resizable(false).show(ui, |ui| {
            ui.add_space(2.0);
            if full {
                egui::ScrollArea::vertical().max_height(max).show(ui, |ui| self.scene().panel(ui, theme));
            } else {
                // A few rows: the strip takes their height (a scroll area would start too small).
                self.scene().essentials(ui, theme);
            }
        });
    }

    /// The help overlay: what the scene shows, the keys, presenter mode, sharing and embedding.
    fn help_window(&mut self, ui: &mut Ui) {
        if !self.help_open {
            return;
        }
        let info = self.info();
        let mut open = true;
        egui::Window::new(format!("Help: {}", info.title))
            .id(egui::Id::unique(HELP_WINDOW_ID))
            .open(&mut open)
            .collapsible(false)
            .default_width(440.0)
            .max_height(ui.available_height() * 0.9)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.label(RichText::new(format!("Slides: {}", info.slides)).strong());
                    ui.label(self.scene().caption());
                    ui.add_space(6.0);
                    ui.label(RichText::new("Keys").strong());
                    egui::Grid::new("help keys").num_columns(2).spacing([12.0, 4.0]).striped(true).show(ui, |ui| {
                        for (key, what) in HELP_KEYS {
                            ui.label(RichText::new(*key).monospace());
                            ui.label(*what);
                            ui.end_row();
                        }
                    });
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
    }

    /// The scene picker and the actions; on a phone (`narrow`) a scene menu and one "Menu"
    /// button, so the bar stays one row and the view keeps the screen.
    fn top_bar(&mut self, ui: &mut Ui, narrow: bool) {
        egui::Panel::top("top bar").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("rotlab").strong().size(18.0));
                ui.separator();
                let mut chosen = None;
                if narrow {
                    let current = scenes::REGISTRY[self.current].info;
                    // The scene's title, cut to what leaves room for "Menu" on the same row.
                    // Room for "Menu" and the combo box's own arrow and padding beside the text.
                    let menu = 2.0 * ui.spacing().button_padding.x + 48.0;
                    let arrow = ui.spacing().icon_width + 3.0 * ui.spacing().button_padding.x;
                    let rest = ui.max_rect().right() - ui.cursor().left();
                    let width = (rest - menu - arrow - 3.0 * ui.spacing().item_spacing.x).clamp(90.0, 320.0);
                    let shown = fit_text(ui, current.title, width);
                    egui::ComboBox::from_id_salt("scene menu").selected_text(shown).width(width).show_ui(ui, |ui| {
                        for (i, e) in scenes::REGISTRY.iter().enumerate() {
                            if ui.selectable_label(i == self.current, e.info.title).clicked() {
                                chosen = Some(i);
                            }
                        }
                    });
                    ui.menu_button("Menu", |ui| self.actions(ui));
                } else {
                    for (i, e) in scenes::REGISTRY.iter().enumerate() {
                        if ui.selectable_label(i == self.current, e.info.name).on_hover_text(e.info.slides).clicked() {
                            chosen = Some(i);
                        }
                    }
                    // Actions flow after the scenes (and wrap with them), so nothing is ever drawn
                    // over a scene button, however narrow the window.
                    ui.separator();
                    self.actions(ui);
                }
                if let Some(i) = chosen {
                    self.switch_scene(i);
                }
            });
        });
    }

    /// Help, presenter mode, sharing, embedding, export and the theme: the top bar's actions
    /// (in a row on wide screens, in the menu on phones).
    fn actions(&mut self, ui: &mut Ui) {
        ui.toggle_value(&mut self.help_open, " ? ").on_hover_text("Help: this scene, its keys, sharing (? or F1)");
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
