//! Offscreen rendering of a URL-hash state to PNG (`rotlab render`): the same app UI the page
//! shows in embed mode (labels included), run through egui and egui-wgpu into a texture.

use crate::app::RotlabApp;
use crate::render::RenderError;
use crate::render::offscreen::{HeadlessGpu, write_png};
pub use crate::ui::offscreen::RenderOptions;
use crate::ui::offscreen::{OffscreenRenderer, OffscreenTarget};
use std::path::Path;

/// A headless GPU plus an offscreen renderer, reusable across renders (tests render many).
pub struct HeadlessRenderer {
    pub gpu: HeadlessGpu,
    offscreen: OffscreenRenderer,
    backend: String,
}

/// One app being rendered offscreen: its context, the app and the texture it paints into.
struct Session {
    ctx: egui::Context,
    app: RotlabApp,
    target: OffscreenTarget,
}

impl HeadlessRenderer {
    pub fn new() -> Result<Self, RenderError> {
        let gpu = HeadlessGpu::new()?;
        let offscreen = OffscreenRenderer::new(&gpu.device);
        let backend = format!("{:?}", gpu.adapter.get_info().backend).to_lowercase();
        Ok(Self { gpu, offscreen, backend })
    }

    fn session(&self, state: &str, opts: RenderOptions) -> Result<Session, RenderError> {
        let target = OffscreenTarget::new(&self.gpu.device, &opts)?;
        let (ctx, app) = RotlabApp::offscreen(state, &self.backend, opts.dark);
        Ok(Session { ctx, app, target })
    }

    fn frame(&mut self, s: &mut Session, time: f64, passes: usize) {
        let Session { ctx, app, target } = s;
        self.offscreen.frame(&self.gpu.device, &self.gpu.queue, ctx, target, time, passes, |ui| app.ui_root(ui));
    }

    /// Renders `state` as the embed view and returns sRGB RGBA8 pixels, row-major.
    pub fn render(&mut self, state: &str, opts: RenderOptions) -> Result<Vec<u8>, RenderError> {
        let mut session = self.session(state, opts)?;
        // Two passes: egui lays out text on the first and settles sizes on the second.
        self.frame(&mut session, 0.0, 2);
        self.gpu.read_rgba8(session.target.texture())
    }

    /// The poster a course page shows for `state` until the embed's first frame: [`Self::render`]
    /// with the embed's live chrome (step bar, "open in rotlab"), so that the live view replaces
    /// it in place (`rotlab posters`).
    pub fn render_poster(&mut self, state: &str, opts: RenderOptions) -> Result<Vec<u8>, RenderError> {
        let mut session = self.session(state, opts)?;
        session.app.set_live_chrome(true);
        self.frame(&mut session, 0.0, 2);
        self.gpu.read_rgba8(session.target.texture())
    }

    /// [`Self::render`], and where each view put its labels (points) in the picture.
    pub fn render_with_labels(
        &mut self,
        state: &str,
        opts: RenderOptions,
    ) -> Result<(Vec<u8>, crate::ui::viewport::LabelReport), RenderError> {
        let mut session = self.session(state, opts)?;
        self.frame(&mut session, 0.0, 2);
        let report = crate::ui::viewport::placed_labels(&session.ctx);
        Ok((self.gpu.read_rgba8(session.target.texture())?, report))
    }

    /// Renders `frames` frames of `state` (time advancing 1/60 s a frame, so playing scenes
    /// animate) and returns per-frame CPU time (UI, tessellation, recording, submit) and GPU
    /// wait, in that order.
    pub fn bench(&mut self, state: &str, opts: RenderOptions, frames: usize) -> Result<Vec<(f64, f64)>, RenderError> {
        let mut session = self.session(state, opts)?;
        self.frame(&mut session, 0.0, 2);
        let mut out = Vec::with_capacity(frames);
        for i in 0..frames {
            let t0 = std::time::Instant::now();
            self.frame(&mut session, (i + 1) as f64 / 60.0, 1);
            let t1 = std::time::Instant::now();
            self.gpu.wait()?;
            let t2 = std::time::Instant::now();
            out.push(((t1 - t0).as_secs_f64() * 1e3, (t2 - t1).as_secs_f64() * 1e3));
        }
        Ok(out)
    }
}

/// Renders the scene that `state` (URL-hash grammar) describes to a PNG of `width`×`height`
/// physical pixels.
pub fn render_state_to_png(state: &str, out: &Path, width: u32, height: u32) -> Result<(), RenderError> {
    // A bad size is the caller's mistake: say so before looking for a GPU.
    RenderError::check_size(width, height, u32::MAX)?;
    let mut r = HeadlessRenderer::new()?;
    let pixels = r.render(state, RenderOptions::new(width, height))?;
    write_png(out, width, height, &pixels)
}
