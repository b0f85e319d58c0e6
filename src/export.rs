//! The app rendered offscreen, on any wgpu device: `rotlab render` and the golden tests use it
//! on a headless GPU, and the app's "Export PNG" uses it on its own device, so an export has
//! the same pixels as `rotlab render` for the same state and size.

use crate::app::{RotlabApp, StaticHost};
use crate::ui::{GpuViews, viewport::Orbit};
use eframe::egui_wgpu;

/// egui's preferred gamma-space target (the page's canvas is the same kind).
pub const TARGET_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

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

/// An egui renderer with the 3-D resources installed, for offscreen frames.
pub struct OffscreenRenderer {
    egui: egui_wgpu::Renderer,
}

impl OffscreenRenderer {
    pub fn new(device: &wgpu::Device) -> Self {
        let mut egui = egui_wgpu::Renderer::new(device, TARGET_FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
        GpuViews::install(device, &mut egui, TARGET_FORMAT);
        Self { egui }
    }

    /// A fresh app showing `state` in embed mode, with its own target texture.
    pub fn session(
        &mut self,
        device: &wgpu::Device,
        state: &str,
        opts: RenderOptions,
        backend: &str,
    ) -> Result<Session, String> {
        let (w, h) = (opts.width, opts.height);
        if !(16..=8192).contains(&w) || !(16..=8192).contains(&h) {
            return Err(format!("size {w}x{h} is out of range (16..8192 per side)"));
        }
        let ppp = if opts.pixels_per_point.is_finite() { opts.pixels_per_point.clamp(0.5, 4.0) } else { 1.0 };
        let ctx = egui::Context::default();
        ctx.set_theme(if opts.dark { egui::Theme::Dark } else { egui::Theme::Light });
        let mut app =
            RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some(backend.to_owned()), Orbit::Fixed);
        app.set_embed(true);
        let target = device.create_texture(&wgpu::TextureDescriptor {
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
    pub fn frame(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        s: &mut Session,
        time: f64,
        passes: usize,
    ) -> Result<(), String> {
        let [w, h] = s.size;
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32 / s.ppp, h as f32 / s.ppp));
        let mut textures = egui::TexturesDelta::default();
        let mut output = None;
        for _ in 0..passes.max(1) {
            let mut input = egui::RawInput {
                screen_rect: Some(screen),
                time: Some(time),
                max_texture_side: Some(device.limits().max_texture_dimension_2d as usize),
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
pub struct Session {
    ctx: egui::Context,
    app: RotlabApp,
    target: wgpu::Texture,
    size: [u32; 2],
    ppp: f32,
}

impl Session {
    /// The colour target (`TARGET_FORMAT`), valid after a frame.
    pub fn texture(&self) -> &wgpu::Texture {
        &self.target
    }
}
