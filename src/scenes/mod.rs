//! Scenes, one file each, listed in lecture order by [`registry`]. A scene owns its state
//! (read from and written to the URL hash), its side panel and its 3-D view.

use crate::render::Camera;
use crate::spec::hash::HashState;
use crate::ui::{Theme, viewport::Orbit};

pub mod euler;
pub mod gimbal;
pub mod representations;
pub mod slerp;

/// What a scene's view gets from the app each frame.
pub struct SceneCx<'a> {
    pub theme: Theme,
    /// The shared orbit camera (`cam` in the URL).
    pub camera: &'a mut Camera,
    /// Whether the pointer may orbit the camera (fixed in headless renders).
    pub orbit: Orbit,
    /// Seconds since the app started (for animation).
    pub time: f64,
}

/// Static description of a scene.
pub struct SceneInfo {
    /// URL name (`scene=` value in `spec/rotations.md`).
    pub name: &'static str,
    pub title: &'static str,
    /// The lecture slides it serves.
    pub slides: &'static str,
    /// One short paragraph shown under the view.
    pub caption: &'static str,
    /// The URL keys it reads besides the common ones.
    pub keys: &'static [&'static str],
}

pub trait Scene {
    fn info(&self) -> &'static SceneInfo;

    /// Resets to defaults and applies `state`'s keys; each bad value is reported in `notes`
    /// (shown to the user) and its key keeps the default.
    fn read_state(&mut self, state: &HashState, notes: &mut Vec<String>);

    /// Writes this scene's keys (not `scene`, `cam`, `embed`).
    fn write_state(&self, state: &mut HashState);

    /// The side panel's controls.
    fn panel(&mut self, ui: &mut egui::Ui, theme: &Theme);

    /// The 3-D view(s) inside `rect`.
    fn view(&mut self, ui: &mut egui::Ui, rect: egui::Rect, cx: &mut SceneCx<'_>);

    /// True while an animation plays (the app then asks for repaints; otherwise it idles).
    fn is_animating(&self) -> bool {
        false
    }
}

/// Every scene, in lecture order.
pub fn registry() -> Vec<Box<dyn Scene>> {
    vec![
        Box::new(representations::Representations::default()),
        Box::new(euler::Euler::default()),
        Box::new(gimbal::Gimbal::default()),
        Box::new(slerp::Slerp::default()),
    ]
}

/// Reads a rotation key, reporting a bad value and keeping `default`.
pub fn read_rotation(state: &HashState, key: &str, default: glam::DQuat, notes: &mut Vec<String>) -> glam::DQuat {
    match state.get_rotation(key) {
        None => default,
        Some(Ok(r)) => {
            notes.extend(r.warnings.iter().map(|w| format!("{key}: {w}")));
            r.quat
        }
        Some(Err(e)) => {
            notes.push(format!("{key}: {e} (using the default)"));
            default
        }
    }
}
