//! The slerp scene's side panel: `t` and the method, the picture's settings, which way the arc
//! goes, the keys, and q(t) read out.

use super::{DragTarget, Projection, Slerp, way_note};
use crate::math::{self, InterpMethod};
use crate::spec::rotation::{format_quat_spec, parse_rotation};
use crate::ui::Theme;
use crate::ui::widgets::{KeyField, fmt_num, key_editor};
use egui::{RichText, Ui};
use glam::DQuat;

impl Slerp {
    /// The whole panel, top to bottom.
    pub(super) fn panel_rows(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        self.essentials_row(ui);
        self.picture_controls(ui);
        self.way_readout(ui);
        ui.separator();
        self.key_controls(ui, theme);
        ui.separator();
        self.current_readout(ui, warn);
        self.key_sliders(ui);
    }

    /// `t` with play, and which interpolation the object follows.
    pub(super) fn essentials_row(&mut self, ui: &mut Ui) {
        let method = &mut self.method;
        crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
            ui.label("The object follows:");
            for m in [InterpMethod::Slerp, InterpMethod::Nlerp, InterpMethod::Lerp] {
                ui.selectable_value(method, m, m.name());
            }
        });
    }

    /// Projection, the long way, shells and fibres, the picture's centre, and the 4-D toggle.
    fn picture_controls(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label("Projection:");
            ui.selectable_value(&mut self.proj, Projection::Stereo, "stereographic");
            ui.selectable_value(&mut self.proj, Projection::Ortho, "orthographic (drop w)");
        });
        ui.checkbox(&mut self.long_way, "Long way (through −q1)");
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut self.shells, "Shells");
            crate::ui::widgets::slider(ui, &mut self.fibres, 0..=24, false, |s| s.text("Hopf fibres"));
        });
        self.centre_row(ui);
        ui.label(
            RichText::new("In the S³ view: drag q0, q1 or the q(t) marker; Shift+drag turns the picture in 4-D.")
                .small(),
        );
        crate::ui::s3::turn_in_4d_toggle(ui);
    }

    /// The pole: at 1, or at q0 (where slerp's great circle is a straight line).
    fn centre_row(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Centre of the picture:");
            if ui.selectable_label(!self.has_pole(), "1").clicked() {
                self.pole = DQuat::IDENTITY;
            }
            let at_q0 = self.pole.dot(self.from).abs() > 1.0 - 1e-12;
            if ui
                .selectable_label(at_q0, "q0")
                .on_hover_text("every great circle through q0, slerp's included, is then a straight line")
                .clicked()
            {
                self.pole = self.from;
            }
        });
    }

    /// q0·q1, the short and long turns, and which one the arc takes.
    fn way_readout(&self, ui: &mut Ui) {
        let dot = self.from.dot(self.to);
        let short = math::quat_angle_between(self.from, self.to).to_degrees();
        ui.label(format!(
            "q0·q1 = {}. The short way turns {}°, the long way {}°. {}",
            fmt_num(dot, 3),
            fmt_num(short, 1),
            fmt_num(360.0 - short, 1),
            way_note(dot, self.long_way)
        ));
    }

    /// The keys as specs, and what a drag in the gimbal view turns.
    fn key_controls(&mut self, ui: &mut Ui, theme: &Theme) {
        let fields = [
            KeyField { name: "q0", color: Some(theme.key_start()), text: &mut self.from_text },
            KeyField { name: "q1", color: Some(theme.key_end()), text: &mut self.to_text },
        ];
        let title = "Keys (any spec, Enter to apply)";
        if let Some([a, b]) = key_editor(ui, theme, title, fields, parse_rotation, &mut self.text_error) {
            self.from = crate::scenes::state::signed_quat(&a);
            self.to = crate::scenes::state::signed_quat(&b);
        }
        ui.horizontal(|ui| {
            ui.label("Drag in the gimbal view turns:");
            ui.selectable_value(&mut self.drag, DragTarget::Camera, "camera");
            ui.selectable_value(&mut self.drag, DragTarget::From, "q0");
            ui.selectable_value(&mut self.drag, DragTarget::To, "q1");
        });
    }

    /// q(t), how far along and how fast, the raw chord's length, and q(t) in other forms.
    fn current_readout(&self, ui: &mut Ui, warn: egui::Color32) {
        let cur = self.current();
        let w = math::to_wxyz(cur);
        let tuple = w.map(|c| fmt_num(c, 4)).join(", ");
        ui.label(RichText::new(format!("q(t) = ({tuple})")).monospace());
        if let Some(p) = self.path(self.method) {
            let s = p.sample(self.t);
            let along = format!(
                "{}° from q0, {}°/t",
                fmt_num(s.angle_from_start.to_degrees(), 2),
                fmt_num(s.angular_speed.to_degrees(), 1)
            );
            ui.label(RichText::new(along).monospace());
            if let Some(n) = s.norm {
                ui.label(
                    RichText::new(format!("raw chord |q| = {} (not a rotation until normalized)", fmt_num(n, 4)))
                        .color(warn),
                );
            }
        }
        crate::ui::widgets::representation_readout(ui, cur, self.seq, warn);
    }

    /// q0 and q1 as four sliders each, kept unit.
    fn key_sliders(&mut self, ui: &mut Ui) {
        egui::CollapsingHeader::new("q0 and q1 as w, x, y, z (kept unit as you slide)").show(ui, |ui| {
            let mut changed = false;
            for (name, key) in [("q0", &mut self.from), ("q1", &mut self.to)] {
                ui.label(RichText::new(name).strong());
                changed |= crate::ui::widgets::unit_quat_sliders(ui, key);
            }
            if changed {
                self.from_text = format_quat_spec(self.from);
                self.to_text = format_quat_spec(self.to);
            }
        });
    }
}
