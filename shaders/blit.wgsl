// Copies a resolved 3-D view (linear colour in an sRGB texture) into egui's render pass, whose
// target is gamma-space (egui blends in gamma space) or sRGB; `encode` says which.

struct BlitParams {
    // 1.0 when the target is not an sRGB format and the shader must encode.
    encode: f32,
    _pad0: f32,
    _pad1: f32,
    _pad2: f32,
};

@group(0) @binding(0) var view_tex: texture_2d<f32>;
@group(0) @binding(1) var view_sampler: sampler;
@group(0) @binding(2) var<uniform> params: BlitParams;

struct BlitOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> BlitOut {
    // One triangle covering the viewport egui set for the callback.
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    var out: BlitOut;
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(in: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSample(view_tex, view_sampler, in.uv);
    if params.encode > 0.5 {
        return vec4<f32>(linear_to_srgb(c.rgb), c.a);
    }
    return c;
}
