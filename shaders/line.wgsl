// Thick anti-aliased lines and points in screen space. WebGPU rasterises lines 1 px wide, so
// each segment is a quad expanded here; the fragment shader measures the distance to the
// segment (a capsule), which gives round caps and joins and a 1 px coverage ramp.

struct SegmentIn {
    @builtin(vertex_index) vertex: u32,
    // xyz: start (world), w: width in points.
    @location(0) p0: vec4<f32>,
    // xyz: end (world), w: dash period in world units (0 = solid).
    @location(1) p1: vec4<f32>,
    @location(2) color: vec4<f32>,
    // x, y: arc length (world) at start and end, for dashes; z: depth bias (NDC); w: unused.
    @location(3) extra: vec4<f32>,
};

struct SegmentOut {
    @builtin(position) clip: vec4<f32>,
    // Segment end points in framebuffer pixels (y down).
    @location(0) @interpolate(flat) ends: vec4<f32>,
    // x: half width in px, y: dash period, z, w: arc length at the ends.
    @location(1) @interpolate(flat) shape: vec4<f32>,
    @location(2) color: vec4<f32>,
};

fn to_framebuffer(clip: vec4<f32>) -> vec2<f32> {
    let ndc = clip.xy / clip.w;
    return vec2<f32>((ndc.x * 0.5 + 0.5) * globals.viewport_px.x, (0.5 - ndc.y * 0.5) * globals.viewport_px.y);
}

@vertex
fn vs_main(s: SegmentIn) -> SegmentOut {
    var c0 = globals.clip_from_world * vec4<f32>(s.p0.xyz, 1.0);
    var c1 = globals.clip_from_world * vec4<f32>(s.p1.xyz, 1.0);
    // Keep both ends in front of the eye; scenes keep content there, this only avoids a flip.
    c0.w = max(c0.w, 1e-4);
    c1.w = max(c1.w, 1e-4);
    let a = to_framebuffer(c0);
    let b = to_framebuffer(c1);
    let half_width = max(0.5 * s.p0.w * globals.pixels_per_point, 0.5);
    let reach = half_width + 1.0;

    var dir = b - a;
    let len = length(dir);
    if len > 1e-4 {
        dir = dir / len;
    } else {
        dir = vec2<f32>(1.0, 0.0);
    }
    let side_dir = vec2<f32>(-dir.y, dir.x);

    // Two triangles: corners (along, side) with along in {0, 1}, side in {-1, 1}.
    var along = array<f32, 6>(0.0, 1.0, 0.0, 0.0, 1.0, 1.0);
    var side = array<f32, 6>(-1.0, -1.0, 1.0, 1.0, -1.0, 1.0);
    let t = along[s.vertex];
    let base = select(a - dir * reach, b + dir * reach, t > 0.5);
    let corner = base + side_dir * side[s.vertex] * reach;
    let c = select(c0, c1, t > 0.5);
    let ndc = vec2<f32>(corner.x / globals.viewport_px.x * 2.0 - 1.0, 1.0 - corner.y / globals.viewport_px.y * 2.0);

    var out: SegmentOut;
    // The bias pulls towards the eye but never past the near plane (that would clip it away).
    out.clip = vec4<f32>(ndc * c.w, max(c.z / c.w - s.extra.z, 0.0) * c.w, c.w);
    out.ends = vec4<f32>(a, b);
    out.shape = vec4<f32>(half_width, s.p1.w, s.extra.x, s.extra.y);
    out.color = s.color;
    return out;
}

@fragment
fn fs_main(in: SegmentOut) -> @location(0) vec4<f32> {
    let p = in.clip.xy;
    let a = in.ends.xy;
    let b = in.ends.zw;
    let ab = b - a;
    let len2 = dot(ab, ab);
    var h = 0.0;
    if len2 > 1e-8 {
        h = clamp(dot(p - a, ab) / len2, 0.0, 1.0);
    }
    let d = length(p - a - ab * h);
    var coverage = clamp(in.shape.x + 0.5 - d, 0.0, 1.0);
    if in.shape.y > 0.0 {
        let u = mix(in.shape.z, in.shape.w, h) / in.shape.y;
        if fract(u) > 0.55 {
            coverage = 0.0;
        }
    }
    let alpha = in.color.a * coverage;
    if alpha <= 0.002 {
        discard;
    }
    return vec4<f32>(in.color.rgb, alpha);
}
