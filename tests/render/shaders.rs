//! Every WGSL module the renderer builds parses and validates with naga, and every file in
//! `shaders/` is part of one of them (so a new shader cannot escape validation).

use rotlab::render::shaders;
use std::collections::BTreeSet;

#[test]
fn every_shader_module_validates() {
    let modules = shaders::all();
    assert!(!modules.is_empty(), "no shader modules listed");
    for m in &modules {
        let module = naga::front::wgsl::parse_str(&m.source)
            .unwrap_or_else(|e| panic!("{:?} does not parse:\n{}", m.files, e.emit_to_string(&m.source)));
        let mut validator =
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default());
        if let Err(e) = validator.validate(&module) {
            panic!("{:?} does not validate:\n{}", m.files, e.emit_to_string(&m.source));
        }
        assert!(
            module.entry_points.iter().any(|e| e.stage == naga::ShaderStage::Vertex)
                && module.entry_points.iter().any(|e| e.stage == naga::ShaderStage::Fragment),
            "{:?} lacks a vertex or fragment entry point",
            m.files
        );
    }
}

/// What the page's wasm carries (src/build.rs): the same modules without comments, which must
/// validate alike and keep every entry point; the sources give minify nothing it cannot cut
/// (no block comments).
#[test]
fn the_pages_shaders_without_comments_validate_and_keep_their_entry_points() {
    use rotlab::render::wgsl_min::minify;
    for m in &shaders::all() {
        assert!(!m.source.contains("/*"), "{:?}: a block comment (minify cuts line comments only)", m.files);
        let small = minify(&m.source);
        assert!(
            small.len() * 10 < m.source.len() * 9,
            "{:?}: only {} of {} bytes",
            m.files,
            small.len(),
            m.source.len()
        );
        let parse = |s: &str| {
            naga::front::wgsl::parse_str(s).unwrap_or_else(|e| panic!("{:?}: {}", m.files, e.emit_to_string(s)))
        };
        let (module, full) = (parse(&small), parse(&m.source));
        let mut validator =
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default());
        if let Err(e) = validator.validate(&module) {
            panic!("{:?} without comments does not validate:\n{}", m.files, e.emit_to_string(&small));
        }
        let names = |m: &naga::Module| m.entry_points.iter().map(|e| (e.name.clone(), e.stage)).collect::<Vec<_>>();
        assert_eq!(names(&module), names(&full), "{:?}", m.files);
    }
}

#[test]
fn every_file_in_shaders_dir_is_validated() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let on_disk: BTreeSet<String> = std::fs::read_dir(&dir)
        .expect("shaders/ exists")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wgsl"))
        .collect();
    assert!(!on_disk.is_empty(), "no .wgsl files found in {}", dir.display());
    let covered: BTreeSet<String> = shaders::all().iter().flat_map(|m| m.files.iter().map(|f| f.to_string())).collect();
    let missing: Vec<_> = on_disk.difference(&covered).collect();
    assert!(missing.is_empty(), "shaders not built into any validated module: {missing:?}");
}
