//! The bytes the CPU writes are the bytes the shaders read: the WGSL structs and vertex inputs
//! (read with naga) against the `#[repr(C)]` Rust structs and the pipelines' vertex buffers
//! (`render::gpu::layout`): sizes, offsets, locations and formats.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use naga::{Binding, Module, ScalarKind, TypeInner};
use rotlab::render::gpu::layout::{self, RustStruct, VertexBuffer};
use rotlab::render::shaders;
use std::collections::BTreeMap;

fn parse(m: &shaders::ShaderSource) -> Module {
    naga::front::wgsl::parse_str(&m.source)
        .unwrap_or_else(|e| panic!("{:?} does not parse:\n{}", m.files, e.emit_to_string(&m.source)))
}

fn last_file(m: &shaders::ShaderSource) -> &'static str {
    m.files.last().copied().unwrap_or_default()
}

/// A WGSL struct's members (name → (offset, size)) and its span.
type WgslStruct = (BTreeMap<String, (u32, u32)>, u32);

/// The WGSL struct `name`, if the module has it.
fn wgsl_struct(module: &Module, name: &str) -> Option<WgslStruct> {
    module.types.iter().find_map(|(_, t)| match &t.inner {
        TypeInner::Struct { members, span } if t.name.as_deref() == Some(name) => {
            let m = members
                .iter()
                .map(|m| {
                    let size = module.types[m.ty].inner.size(module.to_ctx());
                    (m.name.clone().unwrap_or_default(), (m.offset, size))
                })
                .collect();
            Some((m, *span))
        }
        _ => None,
    })
}

#[test]
fn uniform_structs_match_their_wgsl() {
    let modules: Vec<_> = shaders::all().iter().map(parse).collect();
    for (wgsl, rust) in layout::uniforms() {
        let found: Vec<_> = modules.iter().filter_map(|m| wgsl_struct(m, wgsl)).collect();
        assert!(!found.is_empty(), "no WGSL struct {wgsl}");
        for (members, span) in found {
            assert_eq!(span as usize, rust.size, "{wgsl} is {span} bytes, {} is {}", rust.name, rust.size);
            // Padding may be spelt differently (`_pad: [f32; 3]` vs `_pad0.._pad2`); the span
            // above covers it. Every real member has a Rust field of the same name, place and size.
            let real = |n: &str| !n.starts_with('_');
            for (name, (offset, size)) in members.iter().filter(|(n, _)| real(n)) {
                let field = rust.fields.iter().find(|f| f.0 == name);
                assert_eq!(
                    field.map(|f| (f.1, f.2)),
                    Some((*offset as usize, *size as usize)),
                    "{wgsl}.{name} at {offset} ({size} bytes) vs {}",
                    rust.name
                );
            }
            for f in rust.fields.iter().filter(|f| real(f.0)) {
                assert!(members.contains_key(f.0), "{}.{} has no member in {wgsl}", rust.name, f.0);
            }
        }
    }
}

/// Components of a 32-bit float vertex format (the only kind these pipelines use).
fn float_components(format: wgpu::VertexFormat) -> Option<u32> {
    use wgpu::VertexFormat as F;
    match format {
        F::Float32 => Some(1),
        F::Float32x2 => Some(2),
        F::Float32x3 => Some(3),
        F::Float32x4 => Some(4),
        _ => None,
    }
}

/// Locations of the vertex stage's inputs and their f32 component counts.
fn vertex_inputs(module: &Module) -> BTreeMap<u32, u32> {
    let ep = module.entry_points.iter().find(|e| e.stage == naga::ShaderStage::Vertex).expect("a vertex stage");
    let mut out = BTreeMap::new();
    let mut add = |binding: &Option<Binding>, ty: naga::Handle<naga::Type>| {
        if let Some(Binding::Location { location, .. }) = binding {
            let n = match module.types[ty].inner {
                TypeInner::Scalar(s) if s.kind == ScalarKind::Float && s.width == 4 => 1,
                TypeInner::Vector { size, scalar } if scalar.kind == ScalarKind::Float && scalar.width == 4 => {
                    size as u32
                }
                ref other => panic!("location {location}: {other:?} is not an f32 scalar or vector"),
            };
            assert!(out.insert(*location, n).is_none(), "location {location} twice");
        }
    };
    for arg in &ep.function.arguments {
        match &module.types[arg.ty].inner {
            TypeInner::Struct { members, .. } => members.iter().for_each(|m| add(&m.binding, m.ty)),
            _ => add(&arg.binding, arg.ty),
        }
    }
    out
}

/// Each attribute reads inside one Rust field, and together they read every field whole.
fn check_buffer(module: &str, slot: usize, b: &VertexBuffer) {
    let rust: RustStruct = (b.rust)();
    assert_eq!(b.stride as usize, rust.size, "{module} slot {slot}: stride vs size of {}", rust.name);
    let mut covered = vec![false; rust.size];
    for a in b.attributes {
        let (start, end) = (a.offset as usize, (a.offset + a.format.size()) as usize);
        assert!(end <= rust.size, "{module} slot {slot}: location {} reads past {}", a.shader_location, rust.name);
        let inside = rust.fields.iter().any(|f| f.1 <= start && end <= f.1 + f.2);
        assert!(inside, "{module} location {} ({start}..{end}) straddles fields of {}", a.shader_location, rust.name);
        for c in &mut covered[start..end] {
            assert!(!*c, "{module} location {} overlaps another attribute", a.shader_location);
            *c = true;
        }
    }
    for (name, offset, size) in &rust.fields {
        assert!(
            covered[*offset..offset + size].iter().all(|c| *c),
            "{}.{name} is uploaded but not read by {module} slot {slot}",
            rust.name
        );
    }
}

#[test]
fn vertex_buffers_match_the_vertex_stage_inputs() {
    let mut checked = 0;
    for m in shaders::all() {
        let module = parse(&m);
        let name = last_file(&m);
        let inputs = vertex_inputs(&module);
        let buffers = layout::vertex_buffers(name);
        let mut declared = BTreeMap::new();
        for (slot, b) in buffers.iter().enumerate() {
            check_buffer(name, slot, b);
            for a in b.attributes {
                let n = float_components(a.format).unwrap_or_else(|| panic!("{name}: {:?}", a.format));
                assert!(
                    declared.insert(a.shader_location, n).is_none(),
                    "{name}: location {} twice",
                    a.shader_location
                );
            }
        }
        assert_eq!(declared, inputs, "{name}: pipeline attributes (location → components) vs WGSL inputs");
        checked += buffers.len();
    }
    assert_eq!(checked, 3, "mesh vertices, mesh instances and line segments");
}
