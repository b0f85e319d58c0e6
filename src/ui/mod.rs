//! egui side: theme, the 3-D viewport widget (paint callback + labels + camera control), the
//! line plot and shared widgets. Scenes build on these.

pub mod figure;
pub mod gimbal;
pub mod offscreen;
pub mod panel;
pub mod plot;
pub mod s3;
pub mod theme;
pub mod trackball;
pub mod viewport;
pub mod widgets;

pub use theme::Theme;
pub use viewport::{GpuViews, View};
