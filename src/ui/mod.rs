//! egui side: theme, the 3-D viewport widget (paint callback + labels + camera control) and
//! shared widgets. Scenes build on these.

pub mod offscreen;
pub mod s3;
pub mod theme;
pub mod viewport;
pub mod widgets;

pub use theme::Theme;
pub use viewport::{GpuViews, View};
