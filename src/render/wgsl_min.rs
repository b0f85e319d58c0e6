//! WGSL without its comments and indentation: what the page's wasm carries (src/build.rs writes
//! it at build time; ~1 KB gzip of every bundle). WGSL has no string literals, so `//` always
//! starts a comment; the shaders use no block comments (tests/render/shaders.rs checks both, and
//! validates the result with naga). Self-contained: src/build.rs includes this file.

/// `source` with line comments, leading and trailing blanks and empty lines removed.
pub fn minify(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    for line in source.lines() {
        let code = line.split("//").next().unwrap_or_default().trim();
        if !code.is_empty() {
            out.push_str(code);
            out.push('\n');
        }
    }
    out
}
