//! The app shell shared by the desktop, the browser and headless rendering: scene picker,
//! side panel, viewport, caption, notes; the URL-hash state in and out.

use crate::render::Camera;
use crate::scenes::{self, Scene, SceneCx};
use crate::spec::hash::HashState;
use crate::spec::rotation::format_quat_spec;
use crate::ui::{GpuViews, Theme, viewport::Orbit};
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
    /// The current state, after every frame (the host skips unchanged values).
    fn publish(&mut self, _state: &str) {}
    /// The first frame has been drawn with `backend` (`webgpu`, `webgl2`, `vulkan`, …).
    fn first_frame(&mut self, _backend: &str) {}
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
    scenes: Vec<Box<dyn Scene>>,
    current: usize,
    camera: Camera,
    embed: bool,
    notes: Vec<Note>,
    host: Box<dyn Host>,
    /// Backend name once known (`None` without wgpu: then no 3-D view is possible).
    backend: Option<String>,
    frames: u64,
    /// Whether the camera was moved from its default (only then is `cam` written).
    camera_moved: bool,
    /// Orbit control (off for headless renders).
    orbit: Orbit,
    start_time: Option<f64>,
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
        Self::with_host(&cc.egui_ctx, host, backend, Orbit::Interactive)
    }

    /// The app with an explicit backend name (headless renders install `GpuViews` themselves).
    pub fn with_host(ctx: &egui::Context, mut host: Box<dyn Host>, backend: Option<String>, orbit: Orbit) -> Self {
        host.attach(ctx);
        let initial = host.initial_state();
        let mut app = Self {
            scenes: scenes::registry(),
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
        };
        app.apply_state(&initial, 0.0);
        app
    }

    /// Applies a URL-hash state: unknown keys warn on the console, bad values show a note
    /// and fall back to their defaults.
    pub fn apply_state(&mut self, text: &str, now: f64) {
        let state = HashState::parse(text);
        let mut notes: Vec<String> = state.issues.clone();
        self.current = match state.get("scene") {
            None => self.scene_index(crate::spec::hash::DEFAULT_SCENE).unwrap_or(0),
            Some(name) => self.scene_index(name).unwrap_or_else(|| {
                notes.push(format!("scene={name}: no such scene here (showing {})", self.scenes[0].info().name));
                0
            }),
        };
        let known: Vec<&str> = self.scenes[self.current].info().keys.to_vec();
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
        self.camera = Camera::default();
        self.camera_moved = false;
        if state.get("cam").is_some() {
            let q = scenes::read_rotation(&state, "cam", Camera::default_orientation(), &mut notes);
            self.camera.world_from_camera = q;
            self.camera_moved = true;
        }
        self.scenes[self.current].read_state(&state, &mut notes);
        for n in notes {
            log::warn!("rotlab: {n}");
            self.notes.push(Note { text: n, until: now + 10.0 });
        }
    }

    fn scene_index(&self, name: &str) -> Option<usize> {
        self.scenes.iter().position(|s| s.info().name == name)
    }

    /// The current state in URL-hash grammar (without `#`).
    pub fn state_string(&self) -> String {
        let mut state = HashState::new();
        state.set("scene", self.scenes[self.current].info().name);
        self.scenes[self.current].write_state(&mut state);
        if self.camera_moved {
            state.set("cam", &format_quat_spec(self.camera.world_from_camera));
        }
        if self.embed {
            state.set("embed", "1");
        }
        state.to_hash_string()
    }

    /// Forces embed mode (headless renders show what an iframe shows).
    pub fn set_embed(&mut self, embed: bool) {
        self.embed = embed;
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

        if !self.embed {
            self.top_bar(ui);
            egui::Panel::left("scene panel").resizable(true).default_size(320.0).min_size(240.0).show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    self.scenes[self.current].panel(ui, &theme);
                });
            });
            let caption = self.scenes[self.current].info().caption;
            egui::Panel::bottom("caption").show(ui, |ui| {
                ui.add_space(4.0);
                ui.label(caption);
                ui.add_space(4.0);
            });
        }

        egui::CentralPanel::no_frame().show(ui, |ui| {
            let rect = ui.max_rect();
            if self.backend.is_some() {
                let before = self.camera;
                let mut cx = SceneCx { theme, camera: &mut self.camera, orbit: self.orbit, time: now - start };
                self.scenes[self.current].view(ui, rect, &mut cx);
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
            if self.embed {
                let info = self.scenes[self.current].info();
                ui.painter().text(
                    rect.left_top() + egui::vec2(10.0, 8.0),
                    Align2::LEFT_TOP,
                    info.title,
                    egui::FontId::proportional(15.0),
                    theme.text(),
                );
            }
            self.show_notes(ui, rect, &theme);
        });

        self.frames += 1;
        if self.frames == 1 {
            // Make sure a second frame comes, so "first frame" is reported after a real paint.
            ui.ctx().request_repaint();
        } else if self.frames == 2
            && let Some(backend) = &self.backend
        {
            self.host.first_frame(backend);
        }
        if self.scenes[self.current].is_animating() {
            ui.ctx().request_repaint();
        }
        let state = self.state_string();
        self.host.publish(&state);
    }

    fn top_bar(&mut self, ui: &mut Ui) {
        egui::Panel::top("top bar").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("rotlab").strong().size(18.0));
                ui.separator();
                let mut chosen = None;
                for (i, s) in self.scenes.iter().enumerate() {
                    if ui.selectable_label(i == self.current, s.info().name).on_hover_text(s.info().slides).clicked() {
                        chosen = Some(i);
                    }
                }
                if let Some(i) = chosen
                    && i != self.current
                {
                    let now = ui.input(|i| i.time);
                    let name = self.scenes[i].info().name;
                    self.apply_state(&format!("scene={name}"), now);
                }
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), theme_picker);
            });
        });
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
