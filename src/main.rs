//! Thin entry point: the CLI (and, with no arguments, the desktop app) lives in the lib.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(rotlab::cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {}
