//! GPU side: pipelines and meshes built once ([`Renderer`]), per-view targets and buffers
//! ([`ViewTarget`]), and the [`Blitter`] that shows a resolved view inside egui's pass.

use super::draw::{DrawData, MeshInstance, Segment};
use super::mesh::{MeshData, Vertex};
use super::shaders;
use glam::{DMat3, DVec3, Mat4};
use wgpu::util::DeviceExt as _;

/// Colour format of the 3-D views: sRGB storage, so lighting and blending happen in linear light.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Depth format (available on WebGPU, WebGL2 and every native backend).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// MSAA sample count: 4 is guaranteed for these formats by WebGPU and WebGL2.
pub const SAMPLES: u32 = 4;

/// Mesh vertices (`Vertex`): `VertexIn` locations 0–2 in shaders/mesh.wgsl.
const MESH_VERTEX_ATTRS: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32];
/// Mesh instances (`GpuInstance`): `VertexIn` locations 3–12 in shaders/mesh.wgsl.
const MESH_INSTANCE_ATTRS: [wgpu::VertexAttribute; 10] = wgpu::vertex_attr_array![
    3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4,
    7 => Float32x4, 8 => Float32x4, 9 => Float32x4,
    10 => Float32x4, 11 => Float32x4, 12 => Float32x4
];
/// Line segments (`GpuSegment`): `SegmentIn` in shaders/line.wgsl.
const SEGMENT_ATTRS: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4, 3 => Float32x4];

/// Keep in sync with `Globals` in shaders/common.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuGlobals {
    clip_from_world: [[f32; 4]; 4],
    view_from_world: [[f32; 4]; 4],
    viewport_px: [f32; 2],
    pixels_per_point: f32,
    _pad0: f32,
    light_dir_view: [f32; 4],
}

/// Keep in sync with the instance attributes of `VertexIn` in shaders/mesh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuInstance {
    world_from_object: [[f32; 4]; 4],
    normal_from_object: [[f32; 4]; 3],
    color: [f32; 4],
    accent: [f32; 4],
    /// x: rim, y: unlit, z: the mesh id (not read by the shader), w: unused.
    params: [f32; 4],
}

/// Keep in sync with `SegmentIn` in shaders/line.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuSegment {
    p0: [f32; 4],
    p1: [f32; 4],
    color: [f32; 4],
    extra: [f32; 4],
}

/// Keep in sync with `BlitParams` in shaders/blit.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuBlitParams {
    encode: f32,
    _pad: [f32; 3],
}

fn finite(v: &[f32]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl GpuInstance {
    /// `None` when the transform or colour is not finite: NaN never reaches the GPU.
    fn from_instance(m: &MeshInstance) -> Option<Self> {
        let affine = m.world_from_object;
        let linear = DMat3::from_mat4(affine);
        // Normals transform by the inverse transpose (the drift scene's matrices shear).
        let normal = if linear.determinant().abs() > 1e-12 { linear.inverse().transpose() } else { DMat3::IDENTITY };
        let g = Self {
            world_from_object: affine.as_mat4().to_cols_array_2d(),
            normal_from_object: [0, 1, 2].map(|i| normal.col(i).as_vec3().extend(0.0).to_array()),
            color: m.color.to_array(),
            accent: m.accent.to_array(),
            params: [m.rim, if m.unlit { 1.0 } else { 0.0 }, 0.0, 0.0],
        };
        let ok = finite(bytemuck::cast_slice(std::slice::from_ref(&g)));
        debug_assert!(ok, "non-finite mesh instance {m:?}");
        ok.then_some(g)
    }
}

impl GpuSegment {
    fn from_segment(s: &Segment) -> Option<Self> {
        let g = Self {
            p0: s.a.as_vec3().extend(s.width).to_array(),
            p1: s.b.as_vec3().extend(s.dash).to_array(),
            color: s.color.to_array(),
            extra: [s.arc[0], s.arc[1], s.depth_bias, 0.0],
        };
        let ok = finite(bytemuck::cast_slice(std::slice::from_ref(&g)));
        debug_assert!(ok, "non-finite segment {s:?}");
        ok.then_some(g)
    }
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A vertex/instance buffer that grows (doubling) and is otherwise reused every frame.
struct GrowBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    label: &'static str,
}

impl GrowBuffer {
    fn new(device: &wgpu::Device, label: &'static str) -> Self {
        let capacity = 16 * 1024;
        Self { buffer: Self::alloc(device, label, capacity), capacity, label }
    }

    fn alloc(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            // The old buffer is used by submitted frames only; destroy frees it after them.
            std::mem::replace(&mut self.buffer, Self::alloc(device, self.label, self.capacity)).destroy();
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// The layout of the per-view globals bind group: one uniform buffer of [`GpuGlobals`], read by
/// both stages of every 3-D pipeline.
fn globals_bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("rotlab globals"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<GpuGlobals>() as u64),
            },
            count: None,
        }],
    })
}

/// A shader module from WGSL `source`, labelled with its file name.
fn wgsl_module(device: &wgpu::Device, label: &str, source: String) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

/// What tells the 3-D pipelines apart (see [`pipeline_3d`]).
struct Pipeline3d<'a> {
    label: &'a str,
    /// Holds both `vs_main` and `fs_main`.
    module: &'a wgpu::ShaderModule,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    cull_mode: Option<wgpu::Face>,
    depth_write: bool,
}

/// One 3-D pipeline. Every one has the globals `layout`, MSAA, depth-tested, alpha-blended into
/// `COLOR_FORMAT`; they differ in shader, vertex buffers, culling and depth writes (`spec`).
fn pipeline_3d(device: &wgpu::Device, layout: &wgpu::PipelineLayout, spec: Pipeline3d<'_>) -> wgpu::RenderPipeline {
    let Pipeline3d { label, module, buffers, cull_mode, depth_write } = spec;
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers,
        },
        primitive: wgpu::PrimitiveState { cull_mode, ..Default::default() },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(depth_write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState { count: SAMPLES, ..Default::default() },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: COLOR_FORMAT,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The built-in meshes ([`MeshData::builtin`]) in GPU vertex and index buffers, in the same
/// order (a [`MeshInstance`]'s mesh index picks one).
fn upload_builtin_meshes(device: &wgpu::Device) -> Vec<GpuMesh> {
    MeshData::builtin()
        .into_iter()
        .map(|m| GpuMesh {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh vertices"),
                contents: bytemuck::cast_slice(&m.vertices),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh indices"),
                contents: bytemuck::cast_slice(&m.indices),
                usage: wgpu::BufferUsages::INDEX,
            }),
            index_count: m.indices.len() as u32,
        })
        .collect()
}

/// Pipelines and the mesh library, built once per device.
pub struct Renderer {
    globals_layout: wgpu::BindGroupLayout,
    mesh_opaque: wgpu::RenderPipeline,
    mesh_translucent: wgpu::RenderPipeline,
    lines: wgpu::RenderPipeline,
    meshes: Vec<GpuMesh>,
}

/// Where one view is drawn: MSAA colour + depth, resolved into a sampleable texture, with the
/// per-view uniform and instance buffers (each view has its own, so two views can be
/// prepared in one frame without overwriting each other's data).
pub struct ViewTarget {
    size: [u32; 2],
    // The textures are kept to destroy them on drop (see `Drop`); passes use the views.
    msaa_texture: wgpu::Texture,
    depth_texture: wgpu::Texture,
    msaa: wgpu::TextureView,
    depth: wgpu::TextureView,
    resolved: wgpu::Texture,
    resolved_view: wgpu::TextureView,
    globals: wgpu::Buffer,
    globals_bind: wgpu::BindGroup,
    instances: GrowBuffer,
    segments: GrowBuffer,
    // Scratch kept between frames to avoid per-frame allocation.
    instance_scratch: Vec<SortedInstance>,
    upload_scratch: Vec<GpuInstance>,
    segment_scratch: Vec<GpuSegment>,
    /// What the resolved texture shows, as the bytes its pass was drawn from (empty: nothing
    /// yet), and the buffer the next frame's bytes are gathered in.
    drawn: Vec<u8>,
    next: Vec<u8>,
}

impl Renderer {
    pub fn new(device: &wgpu::Device) -> Self {
        let globals_layout = globals_bind_group_layout(device);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rotlab 3d"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        let mesh_module = wgsl_module(device, "mesh.wgsl", shaders::mesh());
        let line_module = wgsl_module(device, "line.wgsl", shaders::line());

        let [vertex_layout, instance_layout] = layout::MESH_BUFFERS.map(|b| b.wgpu());
        let pipeline = |label: &str,
                        module: &wgpu::ShaderModule,
                        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
                        cull_mode: Option<wgpu::Face>,
                        depth_write: bool| {
            pipeline_3d(device, &layout, Pipeline3d { label, module, buffers, cull_mode, depth_write })
        };
        let mesh_buffers = [Some(vertex_layout), Some(instance_layout)];
        let back = Some(wgpu::Face::Back);
        let mesh_opaque = pipeline("mesh opaque", &mesh_module, &mesh_buffers, back, true);
        // Translucent meshes are sorted far to near and do not write depth.
        let mesh_translucent = pipeline("mesh translucent", &mesh_module, &mesh_buffers, back, false);
        let segment_buffers = layout::LINE_BUFFERS.map(|b| Some(b.wgpu()));
        // Lines blend at their soft edges, so they test depth but do not write it.
        let lines = pipeline("lines", &line_module, &segment_buffers, None, false);

        let meshes = upload_builtin_meshes(device);
        Self { globals_layout, mesh_opaque, mesh_translucent, lines, meshes }
    }

    /// Draws `draw` into `target`: opaque meshes, then lines, then translucent meshes back to
    /// front; the MSAA result is resolved into `target`'s texture. Returns `false`, drawing no
    /// pass, when the target already shows this very picture (the same globals, instances,
    /// segments and clear colour as its last pass): a frame that repaints only the panel (a
    /// hover, a key typed into a field) then leaves out each view's 4×MSAA pass, which on a
    /// software GPU is most of the frame.
    pub fn render(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &mut ViewTarget,
        draw: &DrawData,
        pixels_per_point: f32,
    ) -> bool {
        let globals = globals_of(target, draw, pixels_per_point);
        self.sort_instances(target, draw);
        target.segment_scratch.clear();
        target.segment_scratch.extend(draw.segments.iter().filter_map(GpuSegment::from_segment));
        if !target.remember(&globals, draw.clear) {
            return false; // its buffers already hold these very bytes: nothing to upload either
        }
        queue.write_buffer(&target.globals, 0, bytemuck::bytes_of(&globals));
        target.instances.write(device, queue, bytemuck::cast_slice(&target.upload_scratch));
        target.segments.write(device, queue, bytemuck::cast_slice(&target.segment_scratch));

        let mut pass = begin_view_pass(encoder, target, draw.clear);
        pass.set_bind_group(0, &target.globals_bind, &[]);
        pass.set_vertex_buffer(1, target.instances.buffer.slice(..));
        pass.set_pipeline(&self.mesh_opaque);
        self.draw_mesh_runs(&mut pass, &target.instance_scratch, false);
        if !target.segment_scratch.is_empty() {
            pass.set_pipeline(&self.lines);
            pass.set_vertex_buffer(0, target.segments.buffer.slice(..));
            pass.draw(0..6, 0..target.segment_scratch.len() as u32);
        }
        // Slot 1 still holds the instances (the lines only rebound slot 0).
        pass.set_pipeline(&self.mesh_translucent);
        self.draw_mesh_runs(&mut pass, &target.instance_scratch, true);
        true
    }

    /// Sorts the frame's mesh instances (opaque first grouped by mesh, then translucent far to
    /// near) into `target`'s scratch (what `render` uploads); unknown meshes and non-finite
    /// transforms are left out.
    fn sort_instances(&self, target: &mut ViewTarget, draw: &DrawData) {
        let eye = draw.camera.eye();
        target.instance_scratch.clear();
        for m in &draw.meshes {
            if (m.mesh.0 as usize) >= self.meshes.len() {
                continue;
            }
            if let Some(mut g) = GpuInstance::from_instance(m) {
                // Unused by the shader: makes the mesh part of what `remember` compares.
                g.params[2] = m.mesh.0 as f32;
                let translucent = m.color.a < 0.999;
                let centre = m.world_from_object.w_axis.truncate();
                let key = if translucent { -(centre - eye).length() } else { 0.0 };
                target.instance_scratch.push((translucent, m.mesh.0, key, g));
            }
        }
        target.instance_scratch.sort_by(|a, b| {
            (a.0, if a.0 { 0 } else { a.1 }).cmp(&(b.0, if b.0 { 0 } else { b.1 })).then(a.2.total_cmp(&b.2))
        });
        target.upload_scratch.clear();
        target.upload_scratch.extend(target.instance_scratch.iter().map(|x| x.3));
    }

    /// One instanced draw per run of equal (translucent, mesh) in the sorted `items`, for the
    /// runs whose translucency is `translucent`.
    fn draw_mesh_runs(&self, pass: &mut wgpu::RenderPass<'_>, items: &[SortedInstance], translucent: bool) {
        let mut i = 0;
        while i < items.len() {
            let (t, mesh, _, _) = items[i];
            let mut j = i + 1;
            while j < items.len() && items[j].0 == t && items[j].1 == mesh {
                j += 1;
            }
            if t == translucent {
                let gm = &self.meshes[mesh as usize];
                pass.set_vertex_buffer(0, gm.vertices.slice(..));
                pass.set_index_buffer(gm.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..gm.index_count, 0, i as u32..j as u32);
            }
            i = j;
        }
    }
}

/// A mesh instance as sorted for drawing: (translucent, mesh id, depth key, GPU data).
type SortedInstance = (bool, u32, f64, GpuInstance);

/// The frame's camera and light as `target`'s globals; a non-finite camera (a bug upstream)
/// becomes the identity projection rather than NaN on the GPU.
fn globals_of(target: &ViewTarget, draw: &DrawData, pixels_per_point: f32) -> GpuGlobals {
    let [w, h] = target.size;
    let aspect = f64::from(w) / f64::from(h);
    let view = draw.camera.view_from_world();
    let clip = draw.camera.clip_from_world(aspect);
    let light = (DVec3::new(0.45, 0.75, 0.6)).normalize();
    let globals = GpuGlobals {
        clip_from_world: clip.as_mat4().to_cols_array_2d(),
        view_from_world: view.as_mat4().to_cols_array_2d(),
        viewport_px: [w as f32, h as f32],
        pixels_per_point: if pixels_per_point.is_finite() { pixels_per_point.clamp(0.25, 8.0) } else { 1.0 },
        _pad0: 0.0,
        light_dir_view: light.as_vec3().extend(0.0).to_array(),
    };
    if finite(bytemuck::cast_slice(std::slice::from_ref(&globals))) {
        globals
    } else {
        debug_assert!(false, "non-finite camera {:?}", draw.camera);
        GpuGlobals { clip_from_world: Mat4::IDENTITY.to_cols_array_2d(), ..globals }
    }
}

/// The view's render pass: MSAA colour cleared to `clear` (black without one) and resolved
/// into the target's texture, depth cleared; neither multisampled attachment is kept.
fn begin_view_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    target: &ViewTarget,
    clear: Option<super::Color>,
) -> wgpu::RenderPass<'e> {
    let clear = clear.map_or(wgpu::Color::BLACK, |c| wgpu::Color {
        r: f64::from(c.r),
        g: f64::from(c.g),
        b: f64::from(c.b),
        a: 1.0,
    });
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("rotlab view"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &target.msaa,
            depth_slice: None,
            resolve_target: Some(&target.resolved_view),
            ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Discard },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: &target.depth,
            depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

impl ViewTarget {
    /// A target of `size` physical pixels (each side clamped to 1..=8192).
    pub fn new(device: &wgpu::Device, renderer: &Renderer, size: [u32; 2]) -> Self {
        let size = size.map(|s| s.clamp(1, 8192));
        let extent = wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 };
        let tex = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let msaa = tex("view msaa", COLOR_FORMAT, SAMPLES, wgpu::TextureUsages::RENDER_ATTACHMENT);
        let depth = tex("view depth", DEPTH_FORMAT, SAMPLES, wgpu::TextureUsages::RENDER_ATTACHMENT);
        let resolved = tex(
            "view resolved",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("view globals"),
            size: std::mem::size_of::<GpuGlobals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("view globals"),
            layout: &renderer.globals_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: globals.as_entire_binding() }],
        });
        Self {
            size,
            msaa: msaa.create_view(&Default::default()),
            depth: depth.create_view(&Default::default()),
            msaa_texture: msaa,
            depth_texture: depth,
            resolved_view: resolved.create_view(&Default::default()),
            resolved,
            globals,
            globals_bind,
            instances: GrowBuffer::new(device, "view instances"),
            segments: GrowBuffer::new(device, "view segments"),
            instance_scratch: Vec::new(),
            upload_scratch: Vec::new(),
            segment_scratch: Vec::new(),
            drawn: Vec::new(),
            next: Vec::new(),
        }
    }

    /// Takes the frame's uploads (globals, sorted instances with their meshes, segments) and
    /// `clear` as what this target shows; `false` when it shows exactly that already.
    fn remember(&mut self, globals: &GpuGlobals, clear: Option<super::Color>) -> bool {
        let c = clear.map_or([-1.0; 4], |c| [c.r, c.g, c.b, c.a]);
        // The counts, so that the same bytes split differently never match.
        let head = [c[0], c[1], c[2], c[3], self.upload_scratch.len() as f32, self.segment_scratch.len() as f32];
        self.next.clear();
        for part in [
            bytemuck::bytes_of(globals),
            bytemuck::cast_slice(&head),
            bytemuck::cast_slice(&self.upload_scratch),
            bytemuck::cast_slice(&self.segment_scratch),
        ] {
            self.next.extend_from_slice(part);
        }
        if self.next == self.drawn {
            return false;
        }
        std::mem::swap(&mut self.next, &mut self.drawn);
        true
    }

    /// Size in physical pixels.
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// The resolved colour texture (`COLOR_FORMAT`, sRGB-encoded bytes).
    pub fn texture(&self) -> &wgpu::Texture {
        &self.resolved
    }

    pub fn texture_view(&self) -> &wgpu::TextureView {
        &self.resolved_view
    }
}

/// Frees the GPU memory now. On WebGPU a dropped texture is only a JS object waiting for the
/// garbage collector (hundreds of MB at DPR 2); `destroy` releases it once the work already
/// submitted is done, and a target is dropped only when no unsubmitted work uses it.
impl Drop for ViewTarget {
    fn drop(&mut self) {
        self.msaa_texture.destroy();
        self.depth_texture.destroy();
        self.resolved.destroy();
        self.globals.destroy();
        self.instances.buffer.destroy();
        self.segments.buffer.destroy();
    }
}

/// The blit's bind group layout: the resolved view's texture (0), its sampler (1) and the
/// [`GpuBlitParams`] uniform (2), all read by the fragment stage.
fn blit_bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("blit"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 2,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            },
        ],
    })
}

/// The blit pipeline: a viewport-filling triangle from `module`, no vertex buffers, no depth, one
/// sample, written unblended into `target_format`.
fn blit_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    module: &wgpu::ShaderModule,
    target_format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("blit"),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("blit"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// Draws a resolved view into another render pass (egui's) as a viewport-filling triangle.
pub struct Blitter {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    params: wgpu::Buffer,
}

impl Blitter {
    /// For a pass whose colour target has `target_format` and one sample (egui's default).
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let module = wgsl_module(device, "blit.wgsl", shaders::blit());
        let layout = blit_bind_group_layout(device);
        let pipeline = blit_pipeline(device, &layout, &module, target_format);
        // The view is drawn at its own pixel size, so nearest filtering is an exact copy.
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("blit"),
            mag_filter: wgpu::FilterMode::Nearest,
            min_filter: wgpu::FilterMode::Nearest,
            ..Default::default()
        });
        let params = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("blit params"),
            contents: bytemuck::bytes_of(&GpuBlitParams {
                encode: if target_format.is_srgb() { 0.0 } else { 1.0 },
                _pad: [0.0; 3],
            }),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        Self { pipeline, layout, sampler, params }
    }

    /// The bind group that shows `target`; make it again when the target is re-created.
    pub fn bind(&self, device: &wgpu::Device, target: &ViewTarget) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("blit view"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(target.texture_view()),
                },
                wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&self.sampler) },
                wgpu::BindGroupEntry { binding: 2, resource: self.params.as_entire_binding() },
            ],
        })
    }

    /// Draws the view bound by `bind` over the pass's current viewport.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, bind: &wgpu::BindGroup) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.draw(0..3, 0..1);
    }
}

// GPU structs match WGSL's 16-byte layout rules.
const _: () = assert!(std::mem::size_of::<GpuGlobals>().is_multiple_of(16));
const _: () = assert!(std::mem::size_of::<GpuInstance>() == 16 * 10);
const _: () = assert!(std::mem::size_of::<GpuSegment>() == 64);

/// The Rust side of every CPU→GPU layout, one place the pipelines read and the layout test
/// (tests/render/gpu_layout.rs) compares with the WGSL through naga: uniform structs by WGSL name,
/// and the vertex buffers each vertex stage reads, with the `#[repr(C)]` structs behind them.
pub mod layout {
    use super::*;

    /// A `#[repr(C)]` struct: its name, size, and each field's name, offset and size.
    #[derive(Clone, Debug)]
    pub struct RustStruct {
        pub name: &'static str,
        pub size: usize,
        pub fields: Vec<(&'static str, usize, usize)>,
    }

    /// One vertex buffer slot: what the pipeline declares and the struct whose bytes it reads.
    #[derive(Clone, Copy, Debug)]
    pub struct VertexBuffer {
        pub stride: u64,
        pub step: wgpu::VertexStepMode,
        pub attributes: &'static [wgpu::VertexAttribute],
        pub rust: fn() -> RustStruct,
    }

    impl VertexBuffer {
        pub fn wgpu(&self) -> wgpu::VertexBufferLayout<'static> {
            wgpu::VertexBufferLayout { array_stride: self.stride, step_mode: self.step, attributes: self.attributes }
        }
    }

    fn size_of_field<T, F>(_: fn(&T) -> &F) -> usize {
        std::mem::size_of::<F>()
    }

    macro_rules! rust_struct {
        ($t:ty { $($f:ident),* $(,)? }) => {
            RustStruct {
                name: stringify!($t),
                size: std::mem::size_of::<$t>(),
                fields: vec![$((stringify!($f), std::mem::offset_of!($t, $f), size_of_field(|s: &$t| &s.$f))),*],
            }
        };
    }

    fn vertex() -> RustStruct {
        rust_struct!(Vertex { position, normal, accent })
    }
    fn instance() -> RustStruct {
        rust_struct!(GpuInstance { world_from_object, normal_from_object, color, accent, params })
    }
    fn segment() -> RustStruct {
        rust_struct!(GpuSegment { p0, p1, color, extra })
    }

    /// Slots 0 and 1 of the mesh pipelines (shaders/mesh.wgsl): vertices, then instances.
    pub const MESH_BUFFERS: [VertexBuffer; 2] = [
        VertexBuffer {
            stride: std::mem::size_of::<Vertex>() as u64,
            step: wgpu::VertexStepMode::Vertex,
            attributes: &MESH_VERTEX_ATTRS,
            rust: vertex,
        },
        VertexBuffer {
            stride: std::mem::size_of::<GpuInstance>() as u64,
            step: wgpu::VertexStepMode::Instance,
            attributes: &MESH_INSTANCE_ATTRS,
            rust: instance,
        },
    ];

    /// Slot 0 of the line pipeline (shaders/line.wgsl): one instance per segment.
    pub const LINE_BUFFERS: [VertexBuffer; 1] = [VertexBuffer {
        stride: std::mem::size_of::<GpuSegment>() as u64,
        step: wgpu::VertexStepMode::Instance,
        attributes: &SEGMENT_ATTRS,
        rust: segment,
    }];

    /// The vertex buffers of each module in [`super::shaders::all`], by its last file name.
    pub fn vertex_buffers(module: &str) -> &'static [VertexBuffer] {
        match module {
            "mesh.wgsl" => &MESH_BUFFERS,
            "line.wgsl" => &LINE_BUFFERS,
            _ => &[],
        }
    }

    /// Uniform structs: (WGSL struct name, Rust layout).
    pub fn uniforms() -> Vec<(&'static str, RustStruct)> {
        vec![
            (
                "Globals",
                rust_struct!(GpuGlobals {
                    clip_from_world,
                    view_from_world,
                    viewport_px,
                    pixels_per_point,
                    _pad0,
                    light_dir_view
                }),
            ),
            ("BlitParams", rust_struct!(GpuBlitParams { encode, _pad })),
        ]
    }
}
