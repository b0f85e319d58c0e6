//! Offscreen rendering of a URL-hash state to PNG (`rotlab render`): the same app UI the page
//! shows in embed mode (labels included), run through egui and egui-wgpu into a texture.

use crate::app::{RotlabApp, StaticHost};
use crate::render::offscreen::{HeadlessGpu, write_png};
use crate::ui::{GpuViews, viewport::Orbit};
use eframe::egui_wgpu;
use std::path::Path;

/// egui's preferred gamma-space target (the page's canvas is the same kind).
const TARGET_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Options for one offscreen render.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Output size in physical pixels.
    pub width: u32,
    pub height: u32,
    /// Physical pixels per egui point (1 = a plain 1× display).
    pub pixels_per_point: f32,
    pub dark: bool,
}

impl RenderOptions {
    pub fn new(width: u32, height: u32) -> Self {
        let dark = std::env::var("ROTLAB_THEME").is_ok_and(|t| t.eq_ignore_ascii_case("dark"));
        Self { width, height, pixels_per_point: 1.0, dark }
    }
}

/// A headless GPU plus an egui renderer, reusable across renders (tests render many states).
pub struct HeadlessRenderer {
    pub gpu: HeadlessGpu,
    egui: egui_wgpu::Renderer,
}

impl HeadlessRenderer {
    pub fn new() -> Result<Self, String> {
        let gpu = HeadlessGpu::new()?;
        let mut egui = egui_wgpu::Renderer::new(&gpu.device, TARGET_FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
        GpuViews::install(&gpu.device, &mut egui, TARGET_FORMAT);
        Ok(Self { gpu, egui })
    }

    /// Renders `state` as the embed view and returns sRGB RGBA8 pixels, row-major.
    pub fn render(&mut self, state: &str, opts: RenderOptions) -> Result<Vec<u8>, String> {
        let mut session = self.session(state, opts)?;
        // Two passes: egui lays out text on the first and settles sizes on the second.
        self.frame(&mut session, 0.0, 2)?;
        self.gpu.read_rgba8(&session.target)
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

    fn session(&mut self, state: &str, opts: RenderOptions) -> Result<Session, String> {
        let (w, h) = (opts.width, opts.height);
        if !(16..=8192).contains(&w) || !(16..=8192).contains(&h) {
            return Err(format!("size {w}x{h} is out of range (16..8192 per side)"));
        }
        let ppp = if opts.pixels_per_point.is_finite() { opts.pixels_per_point.clamp(0.5, 4.0) } else { 1.0 };
        let ctx = egui::Context::default();
        ctx.set_theme(if opts.dark { egui::Theme::Dark } else { egui::Theme::Light });
        let info = self.gpu.adapter.get_info();
        let mut app = RotlabApp::with_host(
            &ctx,
            Box::new(StaticHost(state.to_owned())),
            Some(format!("{:?}", info.backend).to_lowercase()),
            Orbit::Fixed,
        );
        app.set_embed(true);
        let target = self.gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("rotlab render"),
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: TARGET_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        Ok(Session { ctx, app, target, size: [w, h], ppp })
    }

    /// Runs the UI `passes` times at app time `time` and draws the last pass into the target.
    fn frame(&mut self, s: &mut Session, time: f64, passes: usize) -> Result<(), String> {
        let [w, h] = s.size;
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32 / s.ppp, h as f32 / s.ppp));
        let mut textures = egui::TexturesDelta::default();
        let mut output = None;
        for _ in 0..passes.max(1) {
            let mut input = egui::RawInput {
                screen_rect: Some(screen),
                time: Some(time),
                max_texture_side: Some(self.gpu.device.limits().max_texture_dimension_2d as usize),
                ..Default::default()
            };
            input.viewports.entry(egui::ViewportId::ROOT).or_default().native_pixels_per_point = Some(s.ppp);
            let app = &mut s.app;
            let mut out = s.ctx.run_ui(input, |ui| app.ui_root(ui));
            textures.append(std::mem::take(&mut out.textures_delta));
            output = Some(out);
        }
        let output = output.ok_or("egui produced no frame")?;
        let jobs = s.ctx.tessellate(output.shapes, output.pixels_per_point);

        let device = &self.gpu.device;
        let queue = &self.gpu.queue;
        let view = s.target.create_view(&Default::default());
        let screen_desc =
            egui_wgpu::ScreenDescriptor { size_in_pixels: [w, h], pixels_per_point: output.pixels_per_point };
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.egui.update_texture(device, queue, *id, delta);
            }
        }
        let mut encoder = device.create_command_encoder(&Default::default());
        let extra = self.egui.update_buffers(device, queue, &mut encoder, &jobs, &screen_desc);
        {
            let bg = s.ctx.style_of(s.ctx.theme()).visuals.panel_fill;
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color {
                                r: f64::from(bg.r()) / 255.0,
                                g: f64::from(bg.g()) / 255.0,
                                b: f64::from(bg.b()) / 255.0,
                                a: 1.0,
                            }),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.egui.render(&mut pass, &jobs, &screen_desc);
        }
        queue.submit(extra.into_iter().chain([encoder.finish()]));
        for id in &textures.free {
            self.egui.free_texture(id);
        }
        textures.clear();
        Ok(())
    }
}

/// One app being rendered offscreen.
struct Session {
    ctx: egui::Context,
    app: RotlabApp,
    target: wgpu::Texture,
    size: [u32; 2],
    ppp: f32,
}

/// Renders the scene that `state` (URL-hash grammar) describes to a PNG of `width`×`height`
/// physical pixels. Errors are human-readable (no adapter, bad size, I/O).
pub fn render_state_to_png(state: &str, out: &Path, width: u32, height: u32) -> Result<(), String> {
    let mut r = HeadlessRenderer::new()?;
    let pixels = r.render(state, RenderOptions::new(width, height))?;
    write_png(out, width, height, &pixels)
}
