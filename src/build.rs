//! The page's shaders without comments (src/render/wgsl_min.rs): written to OUT_DIR, where
//! src/render/shaders.rs takes them from on wasm32. Native builds keep the sources as they are
//! (naga's and wgpu's messages then point at the lines in shaders/).

#[path = "render/wgsl_min.rs"]
mod wgsl_min;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed=shaders");
    println!("cargo:rerun-if-changed=src/render/wgsl_min.rs");
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").ok_or("cargo sets OUT_DIR")?);
    for name in ["common", "mesh", "line", "blit"] {
        let source = std::fs::read_to_string(format!("shaders/{name}.wgsl"))?;
        std::fs::write(out.join(format!("{name}.wgsl")), wgsl_min::minify(&source))?;
    }
    Ok(())
}
