//! Offscreen rendering of a URL-hash state to PNG (`rotlab render`): the same app UI the page
//! shows in embed mode (labels included), run through egui and egui-wgpu into a texture.

pub use crate::export::RenderOptions;
use crate::export::{OffscreenRenderer, Session};
use crate::render::offscreen::{HeadlessGpu, write_png};
use std::path::Path;

/// A headless GPU plus an offscreen renderer, reusable across renders (tests render many).
pub struct HeadlessRenderer {
    pub gpu: HeadlessGpu,
    offscreen: OffscreenRenderer,
}

impl HeadlessRenderer {
    pub fn new() -> Result<Self, String> {
        let gpu = HeadlessGpu::new()?;
        let offscreen = OffscreenRenderer::new(&gpu.device);
        Ok(Self { gpu, offscreen })
    }

    fn session(&mut self, state: &str, opts: RenderOptions) -> Result<Session, String> {
        let backend = format!("{:?}", self.gpu.adapter.get_info().backend).to_lowercase();
        self.offscreen.session(&self.gpu.device, state, opts, &backend)
    }

    fn frame(&mut self, s: &mut Session, time: f64, passes: usize) -> Result<(), String> {
        self.offscreen.frame(&self.gpu.device, &self.gpu.queue, s, time, passes)
    }

    /// Renders `state` as the embed view and returns sRGB RGBA8 pixels, row-major.
    pub fn render(&mut self, state: &str, opts: RenderOptions) -> Result<Vec<u8>, String> {
        let mut session = self.session(state, opts)?;
        // Two passes: egui lays out text on the first and settles sizes on the second.
        self.frame(&mut session, 0.0, 2)?;
        self.gpu.read_rgba8(session.texture())
    }

    /// Renders `frames` frames of `state` (time advancing 1/60 s a frame, so playing scenes
    /// animate) and returns per-frame CPU time (UI, tessellation, recording, submit) and GPU
    /// wait, in that order.
    pub fn bench(&mut self, state: &str, opts: RenderOptions, frames: usize) -> Result<Vec<(f64, f64)>, String> {
        let mut session = self.session(state, opts)?;
        self.frame(&mut session, 0.0, 2)?;
        let mut out = Vec::with_capacity(frames);
        for i in 0..frames {
            let t0 = std::time::Instant::now();
            self.frame(&mut session, (i + 1) as f64 / 60.0, 1)?;
            let t1 = std::time::Instant::now();
            self.gpu.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| format!("GPU wait failed: {e}"))?;
            let t2 = std::time::Instant::now();
            out.push(((t1 - t0).as_secs_f64() * 1e3, (t2 - t1).as_secs_f64() * 1e3));
        }
        Ok(out)
    }
}

/// Renders the scene that `state` (URL-hash grammar) describes to a PNG of `width`×`height`
/// physical pixels. Errors are human-readable (no adapter, bad size, I/O).
pub fn render_state_to_png(state: &str, out: &Path, width: u32, height: u32) -> Result<(), String> {
    let mut r = HeadlessRenderer::new()?;
    let pixels = r.render(state, RenderOptions::new(width, height))?;
    write_png(out, width, height, &pixels)
}
