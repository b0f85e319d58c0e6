//! An egui pass drawn offscreen, on any wgpu device: run a UI closure on a context and paint
//! it (3-D views included) into a texture. `rotlab render`, the golden tests and the app's
//! Export PNG all go through it, so an export has the same pixels as `rotlab render`.
//! It knows nothing of the app: callers bring the context and the UI.

use super::GpuViews;
use crate::render::RenderError;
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
    /// A 1× render in the theme `ROTLAB_THEME` names (light unless `dark`).
    pub fn new(width: u32, height: u32) -> Self {
        let dark = std::env::var("ROTLAB_THEME").is_ok_and(|t| t.eq_ignore_ascii_case("dark"));
        Self { width, height, pixels_per_point: 1.0, dark }
    }
}

/// The texture an offscreen pass paints into, with its size and scale.
pub struct OffscreenTarget {
    texture: wgpu::Texture,
    size: [u32; 2],
    ppp: f32,
}

impl OffscreenTarget {
    /// A target for `opts` (size checked against [`crate::render::error::OUTPUT_SIDE`] and the
    /// device's limit; the scale clamped to 0.5..=4).
    pub fn new(device: &wgpu::Device, opts: &RenderOptions) -> Result<Self, RenderError> {
        let (w, h) = (opts.width, opts.height);
        RenderError::check_size(w, h, device.limits().max_texture_dimension_2d)?;
        let ppp = if opts.pixels_per_point.is_finite() { opts.pixels_per_point.clamp(0.5, 4.0) } else { 1.0 };
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("rotlab render"),
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: TARGET_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        Ok(Self { texture, size: [w, h], ppp })
    }

    /// The colour target (`TARGET_FORMAT`), valid after a frame.
    pub fn texture(&self) -> &wgpu::Texture {
        &self.texture
    }

    /// Size in physical pixels.
    pub fn size(&self) -> [u32; 2] {
        self.size
    }
}

/// An egui renderer with the 3-D resources installed, for offscreen frames. One renderer
/// serves any number of contexts and targets, one after another.
pub struct OffscreenRenderer {
    egui: egui_wgpu::Renderer,
}

impl OffscreenRenderer {
    pub fn new(device: &wgpu::Device) -> Self {
        let mut egui = egui_wgpu::Renderer::new(device, TARGET_FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
        GpuViews::install(device, &mut egui, TARGET_FORMAT);
        Self { egui }
    }

    /// The 3-D view resources (their pool is shared by every frame of this renderer).
    pub fn views(&self) -> Option<&GpuViews> {
        self.egui.callback_resources.get::<GpuViews>()
    }

    /// Frees every 3-D view target now (after a one-off frame; wgpu keeps them alive until
    /// the GPU has finished with them).
    pub fn free_view_targets(&mut self) {
        if let Some(views) = self.egui.callback_resources.get_mut::<GpuViews>() {
            views.free_targets();
        }
    }

    /// Runs `ui` on `ctx` `passes` times at app time `time` over `target`, then paints the last
    /// pass into it and submits. Returns how many 3-D views that pass drew.
    #[allow(clippy::too_many_arguments)] // device, queue and the frame's inputs, as egui-wgpu takes them
    pub fn frame(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        ctx: &egui::Context,
        target: &OffscreenTarget,
        time: f64,
        passes: usize,
        ui: impl FnMut(&mut egui::Ui),
    ) -> usize {
        self.frame_with_events(device, queue, ctx, target, time, passes, Vec::new(), ui)
    }

    /// [`Self::frame`] with input `events` (pointer, wheel, keys), given to the first pass.
    #[allow(clippy::too_many_arguments)] // as `frame`, plus the events
    pub fn frame_with_events(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        ctx: &egui::Context,
        target: &OffscreenTarget,
        time: f64,
        passes: usize,
        events: Vec<egui::Event>,
        mut ui: impl FnMut(&mut egui::Ui),
    ) -> usize {
        let [w, h] = target.size;
        let max_side = device.limits().max_texture_dimension_2d as usize;
        let (output, mut textures) = run_passes(ctx, target, time, passes, events, max_side, &mut ui);
        let jobs = ctx.tessellate(output.shapes, output.pixels_per_point);
        let views_drawn = count_views(&jobs);
        let screen_desc =
            egui_wgpu::ScreenDescriptor { size_in_pixels: [w, h], pixels_per_point: output.pixels_per_point };
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.egui.update_texture(device, queue, *id, delta);
            }
        }
        let bg = ctx.style_of(ctx.theme()).visuals.panel_fill;
        self.paint_jobs(device, queue, target, &jobs, &screen_desc, bg);
        for id in &textures.free {
            self.egui.free_texture(id);
        }
        textures.clear(); // applied above
        views_drawn
    }

    /// Paints the tessellated `jobs` over a `bg` clear into `target` and submits (with the
    /// command buffers the callbacks' buffer updates asked for first).
    fn paint_jobs(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &OffscreenTarget,
        jobs: &[egui::ClippedPrimitive],
        screen_desc: &egui_wgpu::ScreenDescriptor,
        bg: egui::Color32,
    ) {
        let view = target.texture.create_view(&Default::default());
        let mut encoder = device.create_command_encoder(&Default::default());
        let extra = self.egui.update_buffers(device, queue, &mut encoder, jobs, screen_desc);
        {
            let mut pass = begin_clear_pass(&mut encoder, &view, bg);
            self.egui.render(&mut pass, jobs, screen_desc);
        }
        queue.submit(extra.into_iter().chain([encoder.finish()]));
    }
}

/// Runs `ui` on `ctx` `passes` times (at least once) at app time `time` over `target`'s screen,
/// `events` given to the first pass; returns the last pass's output and every pass's texture
/// changes in order (each pass's must be applied, not only the last's).
fn run_passes(
    ctx: &egui::Context,
    target: &OffscreenTarget,
    time: f64,
    passes: usize,
    events: Vec<egui::Event>,
    max_texture_side: usize,
    ui: &mut dyn FnMut(&mut egui::Ui),
) -> (egui::FullOutput, egui::TexturesDelta) {
    let mut events = Some(events);
    let [w, h] = target.size;
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32 / target.ppp, h as f32 / target.ppp));
    let mut textures = egui::TexturesDelta::default();
    let mut run = |textures: &mut egui::TexturesDelta, ui: &mut dyn FnMut(&mut egui::Ui)| {
        let mut input = egui::RawInput {
            screen_rect: Some(screen),
            time: Some(time),
            events: events.take().unwrap_or_default(),
            max_texture_side: Some(max_texture_side),
            ..Default::default()
        };
        input.viewports.entry(egui::ViewportId::ROOT).or_default().native_pixels_per_point = Some(target.ppp);
        let mut out = ctx.run_ui(input, ui);
        textures.append(std::mem::take(&mut out.textures_delta));
        out
    };
    let mut output = run(&mut textures, ui);
    for _ in 1..passes {
        output = run(&mut textures, ui);
    }
    (output, textures)
}

/// How many 3-D views `jobs` draw: callbacks with an area (the frame clock,
/// `viewport::mark_frame`, has none).
fn count_views(jobs: &[egui::ClippedPrimitive]) -> usize {
    jobs.iter().filter(|j| matches!(&j.primitive, egui::epaint::Primitive::Callback(c) if c.rect.is_positive())).count()
}

/// The egui render pass into `view`, cleared to `bg` (egui's panel colour, gamma-space bytes).
fn begin_clear_pass(
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    bg: egui::Color32,
) -> wgpu::RenderPass<'static> {
    encoder
        .begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("egui"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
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
        .forget_lifetime()
}
