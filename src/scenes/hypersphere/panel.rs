//! The hypersphere scene's side panel: the step row and animation, the picture's settings, the
//! rotation and pole, and q and −q written out.

use super::captions::step_text;
use super::{Act, Hypersphere, MAX_FIBRES, STEPS};
use crate::math::{self, S3Projection};
use crate::spec::rotation::{format_quat_spec, parse_rotation};
use crate::ui::Theme;
use crate::ui::widgets::{KeyField, fmt_num, key_editor, slider};
use egui::{RichText, Ui};
use glam::DQuat;

impl Hypersphere {
    /// The whole panel, top to bottom.
    pub(super) fn panel_rows(&mut self, ui: &mut Ui, theme: &Theme) {
        self.essentials_row(ui);
        self.step_caption(ui);
        ui.separator();
        self.picture_controls(ui);
        ui.separator();
        self.rotation_fields(ui, theme);
        ui.separator();
        self.quaternion_readout(ui);
    }

    /// The step row (a button per step; Previous / Next are the app's step bar, shared by
    /// every scene), and `t` with play where the step animates (step 5: which side multiplies).
    pub(super) fn essentials_row(&mut self, ui: &mut Ui) {
        self.step_row(ui);
        if matches!(self.step, 1 | 4 | 5) {
            let act = &mut self.act;
            let step = self.step;
            crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
                if step == 5 {
                    ui.label("Multiply from the");
                    ui.selectable_value(act, Act::Left, "left");
                    ui.selectable_value(act, Act::Right, "right");
                }
            });
        }
    }

    fn step_row(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Step");
            for s in 1..=STEPS {
                let r = ui.selectable_label(self.step == s, s.to_string()).on_hover_text(step_text(s, self.act).0);
                if r.clicked() {
                    self.go_to(s);
                }
            }
        });
    }

    fn step_caption(&self, ui: &mut Ui) {
        let (title, body) = step_text(self.step, self.act);
        ui.label(RichText::new(title).strong());
        ui.label(body);
    }

    /// Projection, shells, fibres, and whether a drag turns S³ in 4-D.
    fn picture_controls(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Projection:");
            ui.selectable_value(&mut self.proj, S3Projection::Stereo, "stereographic");
            ui.selectable_value(&mut self.proj, S3Projection::Ortho, "orthographic (drop w)");
        });
        ui.checkbox(&mut self.shells, "Shells of equal rotation angle");
        slider(ui, &mut self.fibres, 0..=MAX_FIBRES, false, |s| s.text("Hopf fibres (steps 3, 5)"));
        if self.step > 1 {
            crate::ui::s3::turn_in_4d_toggle(ui);
        }
    }

    /// The rotation and the pole as specs, and a button that puts the pole back at 1.
    fn rotation_fields(&mut self, ui: &mut Ui, theme: &Theme) {
        let fields = [
            KeyField { name: "rot", color: None, text: &mut self.rot_text },
            KeyField { name: "pole", color: None, text: &mut self.pole_text },
        ];
        let title = "Rotation and pole (any spec, Enter to apply)";
        if let Some([r, p]) = key_editor(ui, theme, title, fields, parse_rotation, &mut self.text_error) {
            self.set_rot(r.quat);
            self.pole = p.quat;
        }
        if ui.button("Pole at the identity").clicked() {
            self.pole = DQuat::IDENTITY;
            self.pole_text = format_quat_spec(self.pole);
        }
    }

    /// q and −q as (w, x, y, z): two points, one rotation.
    fn quaternion_readout(&self, ui: &mut Ui) {
        let w = math::to_wxyz(self.rot);
        let tuple = |s: f64| w.map(|c| fmt_num(s * c, 4)).join(", ");
        ui.label(RichText::new(format!("q = ({})", tuple(1.0))).monospace());
        ui.label(RichText::new(format!("−q = ({}), the same rotation", tuple(-1.0))).monospace());
    }
}
