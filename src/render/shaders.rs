//! WGSL sources, included at compile time. 3-D shaders get `shaders/common.wgsl` (the
//! globals) prepended; [`all`] lists every module so one test validates each of them.

/// `shaders/NAME.wgsl`: as written natively; on the page without its comments (src/build.rs).
#[cfg(not(target_arch = "wasm32"))]
macro_rules! wgsl {
    ($name:literal) => {
        include_str!(concat!("../../shaders/", $name, ".wgsl"))
    };
}
#[cfg(target_arch = "wasm32")]
macro_rules! wgsl {
    ($name:literal) => {
        include_str!(concat!(env!("OUT_DIR"), "/", $name, ".wgsl"))
    };
}

const COMMON: &str = wgsl!("common");
const MESH: &str = wgsl!("mesh");
const LINE: &str = wgsl!("line");
const BLIT: &str = wgsl!("blit");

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
