// Shaded meshes: soft key light + fill + ambient, no harsh specular; an optional rim term
// makes translucent shells (the S³ reference sphere) read as surfaces.

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // 0 = main colour, 1 = accent colour.
    @location(2) accent_weight: f32,
    // Per-instance: world_from_object (columns), normal matrix (columns), colours, params.
    @location(3) m0: vec4<f32>,
    @location(4) m1: vec4<f32>,
    @location(5) m2: vec4<f32>,
    @location(6) m3: vec4<f32>,
    @location(7) n0: vec4<f32>,
    @location(8) n1: vec4<f32>,
    @location(9) n2: vec4<f32>,
    @location(10) color: vec4<f32>,
    @location(11) accent: vec4<f32>,
    // x: rim strength, y: 1 = unlit, z, w: unused.
    @location(12) params: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal_view: vec3<f32>,
    @location(1) pos_view: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) params: vec4<f32>,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let world_from_object = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let normal_from_object = mat3x3<f32>(v.n0.xyz, v.n1.xyz, v.n2.xyz);
    let world = world_from_object * vec4<f32>(v.position, 1.0);
    let view = globals.view_from_world * world;
    let n_world = normal_from_object * v.normal;
    var out: VertexOut;
    out.clip = globals.clip_from_world * world;
    out.normal_view = (globals.view_from_world * vec4<f32>(n_world, 0.0)).xyz;
    out.pos_view = view.xyz;
    out.color = mix(v.color, v.accent, v.accent_weight);
    out.params = v.params;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal_view);
    if !front {
        n = -n;
    }
    let to_eye = normalize(-in.pos_view);
    if in.params.y > 0.5 {
        return in.color;
    }
    let key = max(dot(n, globals.light_dir_view.xyz), 0.0);
    let fill = max(dot(n, normalize(vec3<f32>(-0.6, -0.2, 0.5))), 0.0);
    let shade = 0.46 + 0.46 * key + 0.14 * fill;
    // Fresnel-like rim: more opaque where the surface turns away from the viewer.
    let rim = pow(1.0 - abs(dot(n, to_eye)), 3.0) * in.params.x;
    let alpha = clamp(in.color.a + rim, 0.0, 1.0);
    return vec4<f32>(in.color.rgb * shade + vec3<f32>(rim * 0.25), alpha);
}
