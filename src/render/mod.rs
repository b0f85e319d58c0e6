//! The 3-D renderer (wgpu; no egui). A long-lived [`Renderer`] holds pipelines and meshes;
//! each frame a scene fills a [`DrawData`] that is drawn into a [`ViewTarget`], an MSAA colour
//! and depth target resolved into a texture. That texture is shown in egui by
//! `ui::viewport` or read back for PNG output by [`offscreen`].

pub mod camera;
pub mod color;
pub mod draw;
pub mod error;
pub mod gpu;
pub mod mesh;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
pub mod readback;
pub mod shaders;
pub mod wgsl_min;

pub use camera::Camera;
pub use color::Color;
pub use draw::{DrawData, MeshInstance};
pub use error::RenderError;
pub use gpu::{Blitter, Renderer, ViewTarget};
pub use mesh::MeshId;
