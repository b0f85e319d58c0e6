// Shared by every 3-D shader: prepended at compile time (see src/render/shaders.rs).
// Keep in sync with `GpuGlobals` in src/render/gpu.rs.

struct Globals {
    clip_from_world: mat4x4<f32>,
    view_from_world: mat4x4<f32>,
    // Target size in physical pixels.
    viewport_px: vec2<f32>,
    pixels_per_point: f32,
    _pad0: f32,
    // Unit direction towards the key light, in view space.
    light_dir_view: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
