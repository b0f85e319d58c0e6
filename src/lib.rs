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
