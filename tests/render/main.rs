//! The render layer (`rotlab::render`, `rotlab::headless`, `ui::offscreen`): pixel checks of its
//! own (each scene's golden images are in `tests/scenes/`), WGSL validation and CPU/GPU layouts
//! (naga), labels in every scene, the view-target pool, zoom in every view, the app's PNG export
//! and the (ignored) soak. `cargo test --test render`.
//!
//! Without a GPU adapter the tests that need one pass after saying "no GPU adapter: golden
//! images skipped", unless `ROTLAB_REQUIRE_GPU=1` (see `common`).

#[path = "../common/mod.rs"]
mod common;

mod export;
mod golden;
mod gpu_layout;
mod labels;
mod shaders;
mod soak;
mod view_pool;
mod zoom;
