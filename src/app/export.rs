//! Export PNG: the view as an embed shows it, rendered offscreen at a size the user picks,
//! read back over later frames and saved through the host.

use eframe::egui_wgpu;
use egui::Ui;

use super::host::Host;
use crate::render::RenderError;
use crate::render::readback::Readback;
use crate::ui::offscreen::{OffscreenRenderer, OffscreenTarget, RenderOptions};

/// Export sizes offered (physical pixels): projector, full HD, a course-page iframe, 4K.
const EXPORT_SIZES: [[u32; 2]; 4] = [[1280, 720], [1920, 1080], [400, 300], [3840, 2160]];

/// Where a finished render goes.
enum Purpose {
    /// A PNG file of this name, saved through the host.
    File(String),
    /// The page's poster of this figure ([`Host::poster`]; web/figure.js keeps it).
    Poster,
}

/// The chosen size, the window, and a read-back in flight.
pub(super) struct Export {
    pub window_open: bool,
    size: [u32; 2],
    /// The app's own GPU, when running in eframe on wgpu.
    pub render_state: Option<egui_wgpu::RenderState>,
    offscreen: Option<OffscreenRenderer>,
    pending: Option<(Readback, Purpose)>,
}

impl Default for Export {
    fn default() -> Self {
        Self { window_open: false, size: EXPORT_SIZES[0], render_state: None, offscreen: None, pending: None }
    }
}

/// What to export: the state (embed mode), its backend's name and the file's scene name.
pub(super) struct ExportJob<'a> {
    pub state: &'a str,
    pub backend: &'a str,
    pub scene: &'a str,
}

impl Export {
    /// Whether this app can export (it has a GPU of its own).
    pub(super) fn is_available(&self) -> bool {
        self.render_state.is_some()
    }

    /// The window, while open; returns the size asked for when Export was pressed.
    pub(super) fn window(&mut self, ui: &mut Ui) -> Option<[u32; 2]> {
        if !self.window_open {
            return None;
        }
        let mut open = true;
        let mut go = false;
        egui::Window::new("Export PNG").open(&mut open).collapsible(false).show(ui.ctx(), |ui| {
            ui.label("The view as an embed shows it, as a picture of this size:");
            for size in EXPORT_SIZES {
                ui.radio_value(&mut self.size, size, format!("{} × {}", size[0], size[1]));
            }
            ui.add_enabled_ui(self.pending.is_none(), |ui| go = ui.button("Export").clicked());
        });
        if !open {
            self.window_open = false;
        }
        go.then_some(self.size)
    }

    /// Renders `job` offscreen (embed view, `opts`' size, scale and theme) and starts reading it
    /// back; [`Export::poll`] hands the pixels to [`Host::save_png`], or for a `poster` (what
    /// an embed shows while it holds no GPU context) to [`Host::poster`]. A poster is skipped
    /// while another render is in flight.
    pub(super) fn start(&mut self, job: &ExportJob, opts: &RenderOptions, poster: bool) -> Result<(), RenderError> {
        if poster && self.pending.is_some() {
            return Ok(());
        }
        let purpose = if poster {
            Purpose::Poster
        } else {
            Purpose::File(format!("rotlab-{}-{}x{}.png", job.scene, opts.width, opts.height))
        };
        let rs = self.render_state.as_ref().ok_or_else(|| RenderError::NoAdapter("the app has no GPU".into()))?;
        let target = OffscreenTarget::new(&rs.device, opts)?;
        let (ctx, mut app) = super::RotlabApp::offscreen(job.state, job.backend, opts.dark);
        app.set_live_chrome(poster);
        let off = self.offscreen.get_or_insert_with(|| OffscreenRenderer::new(&rs.device));
        off.frame(&rs.device, &rs.queue, &ctx, &target, 0.0, 2, |ui| app.ui_root(ui));
        // An export is a one-off: its view targets (300 MB at 4K) go with it.
        off.free_view_targets();
        let readback = Readback::start(&rs.device, &rs.queue, target.texture());
        self.pending = Some((readback, purpose));
        Ok(())
    }

    /// Finishes an export once its pixels are back: encode, then save through the host.
    /// Returns what to tell the user, once it is done.
    pub(super) fn poll(&mut self, ui: &Ui, host: &mut dyn Host) -> Option<String> {
        let (readback, _) = self.pending.as_ref()?;
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(rs) = &self.render_state {
            let _ = rs.device.poll(wgpu::PollType::Poll);
        }
        let Some(result) = readback.try_take() else {
            ui.ctx().request_repaint();
            return None;
        };
        let [w, h] = readback.size();
        let (_, purpose) = self.pending.take()?;
        match purpose {
            Purpose::File(name) => Some(match result.and_then(|px| host.save_png(&name, w, h, &px)) {
                Ok(place) => format!("Exported {place}."),
                Err(e) => format!("Export failed: {e}"),
            }),
            // A poster that failed is only a missing picture: the page keeps its last one.
            Purpose::Poster => {
                if let Ok(px) = result {
                    host.poster(w, h, &px);
                }
                None
            }
        }
    }
}
