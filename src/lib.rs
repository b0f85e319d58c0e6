//! rotlab: the lecture "Representing Rotations" as live, verified software.
//!
//! Layers point one way: [`math`] (glam, f64) ← [`spec`] (text forms) ← [`render`] (wgpu)
//! ← [`ui`] / [`scenes`] (egui) ← entry points ([`cli`], `web`). [`exercise`] sits on [`math`]
//! and [`spec`] only.

pub mod math;
pub mod render;

pub mod spec;
pub mod ui;

/// Exercises (math and spec only, for the CLI and the page).
pub mod exercise;

pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod fonts;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
#[cfg(not(target_arch = "wasm32"))]
pub mod native;
pub mod scenes;

#[cfg(target_arch = "wasm32")]
pub mod web;

/// The fuzz targets' first step: panics unless this rotlab carries libFuzzer's coverage
/// instrumentation (`--cfg fuzzing`, which tests/fuzz-rustc.sh and cargo-fuzz pass). Cargo
/// cannot tell an instrumented build of the `fuzzing` feature from a plain one, and fuzzing a
/// plain one would look fine while finding nothing.
#[cfg(feature = "fuzzing")]
pub fn check_fuzzing_build() {
    assert!(
        cfg!(fuzzing),
        "rotlab was built without libFuzzer's coverage instrumentation (fuzz/ built without \
         tests/fuzz-rustc.sh?): cargo clean -p rotlab --manifest-path fuzz/Cargo.toml, then bash tests/fuzz.sh"
    );
}
