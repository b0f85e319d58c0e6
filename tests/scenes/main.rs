//! The scenes (`rotlab::scenes`): golden renders and pixel checks of each scene, its presets,
//! steps and keys, and its hostile states. `cargo test --test scenes` (GPU as in `common`).

#[path = "../common/mod.rs"]
mod common;

mod arcball;
mod axis_angle;
mod euler;
mod gimbal;
mod hypersphere;
mod matrix_drift;
mod paths;
mod quaternion;
mod representations;
mod slerp;
mod squad;
