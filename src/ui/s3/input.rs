//! The presses and drags every S³ view shares: grabbing a drawn point, and the one setting that
//! makes a drag turn the whole picture in 4-D.

use super::S3Picture;
use crate::render::Camera;
use glam::DQuat;

/// Presses this close to a drawn point grab it (points).
pub const GRAB_RADIUS: f32 = 22.0;

/// Whether a drag in an S³ view turns the picture in 4-D: Shift is held, or the "Drag turns
/// S³ in 4-D" toggle is on (a touch screen has no Shift). One setting for every S³ view.
pub fn turns_in_4d(ui: &egui::Ui) -> bool {
    ui.input(|i| i.modifiers.shift) || ui.ctx().data(|d| d.get_temp::<bool>(turn_4d_id())).unwrap_or(false)
}

/// The toggle behind [`turns_in_4d`], for a scene's panel.
pub fn turn_in_4d_toggle(ui: &mut egui::Ui) {
    let mut on = ui.ctx().data(|d| d.get_temp::<bool>(turn_4d_id())).unwrap_or(false);
    let hint = "On: a drag in the S³ view turns the whole picture in 4-D (as Shift + drag does). Off: a drag moves the points.";
    if ui.toggle_value(&mut on, "Drag turns S³ in 4-D").on_hover_text(hint).changed() {
        ui.ctx().data_mut(|d| d.insert_temp(turn_4d_id(), on));
    }
}

fn turn_4d_id() -> egui::Id {
    egui::Id::unique("rotlab turn S3 in 4-D")
}

/// Where the primary button went down this frame inside `rect`, if it did.
pub fn pressed_in(ui: &egui::Ui, rect: egui::Rect) -> Option<egui::Pos2> {
    ui.input(|i| if i.pointer.primary_pressed() { i.pointer.press_origin() } else { None })
        .filter(|p| rect.contains(*p))
}

/// Whether the primary button is held.
pub fn primary_down(ui: &egui::Ui) -> bool {
    ui.input(|i| i.pointer.primary_down())
}

impl S3Picture {
    /// What the pointer holds in an S³ view over `rect` seen by `camera`, this frame: on a press,
    /// `turn` when the drag turns the picture in 4-D ([`turns_in_4d`]), else the grab of the
    /// nearest of `handles` within [`GRAB_RADIUS`] (none: the view orbits); `held` while the
    /// button stays down; nothing once it is up.
    pub fn grab<G: Copy>(
        &self,
        ui: &egui::Ui,
        rect: egui::Rect,
        camera: &Camera,
        handles: &[(DQuat, G)],
        turn: G,
        held: Option<G>,
    ) -> Option<G> {
        let Some(at) = pressed_in(ui, rect) else {
            return if primary_down(ui) { held } else { None };
        };
        if turns_in_4d(ui) {
            return Some(turn);
        }
        let points: Vec<DQuat> = handles.iter().map(|(q, _)| *q).collect();
        let i = self.pick(camera, rect, at, &points, GRAB_RADIUS)?;
        handles.get(i).map(|(_, g)| *g)
    }
}
