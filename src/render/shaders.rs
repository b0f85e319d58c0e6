//! WGSL sources, included at compile time. 3-D shaders get `shaders/common.wgsl` (the
//! globals) prepended; [`all`] lists every module so one test validates each of them.

const COMMON: &str = include_str!("../../shaders/common.wgsl");
const MESH: &str = include_str!("../../shaders/mesh.wgsl");
const LINE: &str = include_str!("../../shaders/line.wgsl");
const BLIT: &str = include_str!("../../shaders/blit.wgsl");

/// A shader module as the GPU sees it.
pub struct ShaderSource {
    /// File names under `shaders/` that make up the module, in order.
    pub files: &'static [&'static str],
    pub source: String,
}

pub fn mesh() -> String {
    format!("{COMMON}\n{MESH}")
}

pub fn line() -> String {
    format!("{COMMON}\n{LINE}")
}

pub fn blit() -> String {
    BLIT.to_owned()
}

/// Every module the renderer builds.
pub fn all() -> Vec<ShaderSource> {
    vec![
        ShaderSource { files: &["common.wgsl", "mesh.wgsl"], source: mesh() },
        ShaderSource { files: &["common.wgsl", "line.wgsl"], source: line() },
        ShaderSource { files: &["blit.wgsl"], source: blit() },
    ]
}
