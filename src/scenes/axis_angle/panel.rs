//! The axis-angle scene's side panel, a list of its controls: the part, then for Rodrigues the
//! step, θ, the axis and r and the pieces so far; for the concatenation the two keys and the
//! readout.

use super::concat::concat;
use super::{AxisAngle, Part, Role, axis_angle_of, fmt_vec, parse_vector};
use crate::math;
use crate::ui::Theme;
use crate::ui::widgets::{KeyField, key_editor, slider};
use egui::{RichText, Ui};

impl AxisAngle {
    /// Rodrigues' four steps as buttons, with Back and Next.
    fn step_row(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label("Step");
            for s in 1..=4u8 {
                if ui.selectable_label(self.step == s, s.to_string()).clicked() {
                    self.step = s;
                }
            }
            if ui.button("Back").on_hover_text("previous step").clicked() {
                self.step = self.step.saturating_sub(1).max(1);
            }
            if ui.button("Next").on_hover_text("next step").clicked() {
                self.step = (self.step + 1).min(4);
            }
        });
    }

    /// The θ slider and Play; true when θ was moved.
    fn theta_row(&mut self, ui: &mut Ui) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            changed |= slider(ui, &mut self.theta_deg, -360.0..=360.0, false, |s| s.text("θ").suffix("°")).changed();
            if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                self.playing = !self.playing;
                self.last_time = None;
            }
        });
        changed
    }

    /// The embed strip. Rodrigues: the step and θ (the step's formula is in the view); the concatenation's
    /// readout is in the view already.
    pub(super) fn essentials_strip(&mut self, ui: &mut Ui) {
        if self.part == Part::Rodrigues {
            self.step_row(ui);
            if self.theta_row(ui) {
                self.refresh_texts();
            }
        }
    }

    pub(super) fn side_panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.part_tabs(ui);
        ui.separator();
        match self.part {
            Part::Rodrigues => {
                self.step_row(ui);
                let (title, formula) = self.step_text();
                ui.label(RichText::new(title).strong());
                ui.label(RichText::new(formula).monospace());
                self.rodrigues_inputs(ui, theme);
                ui.separator();
                self.rodrigues_pieces(ui, theme);
                ui.separator();
                about_step_3(ui);
            }
            Part::Concat => {
                self.concat_keys(ui, theme);
                self.concat_readout(ui);
            }
        }
    }

    fn part_tabs(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            if ui.selectable_label(self.part == Part::Rodrigues, "Rodrigues, step by step").clicked() {
                self.part = Part::Rodrigues;
            }
            if ui.selectable_label(self.part == Part::Concat, "Concatenation").clicked() {
                self.part = Part::Concat;
                self.playing = false;
            }
        });
    }

    /// θ, the axis and angle as a spec, and r: the inputs of Rodrigues' formula.
    fn rodrigues_inputs(&mut self, ui: &mut Ui, theme: &Theme) {
        let mut changed = self.theta_row(ui);
        changed |= self.rotation_field(ui);
        changed |= self.r_field(ui, theme);
        if changed && self.text_error.is_none() {
            self.refresh_texts();
        }
        if let Some(e) = &self.text_error {
            ui.label(RichText::new(e).color(theme.ink(theme.warning())));
        }
    }

    /// The axis and angle as any rotation spec; true when Enter applied it.
    fn rotation_field(&mut self, ui: &mut Ui) -> bool {
        ui.label(RichText::new("Axis and angle (any spec, Enter to apply)").strong());
        let r1 = ui.add(
            egui::TextEdit::singleline(&mut self.rot_text)
                .font(egui::TextStyle::Monospace)
                .desired_width(f32::INFINITY),
        );
        if !(r1.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))) {
            return false;
        }
        match axis_angle_of(&self.rot_text) {
            Ok((a, d)) => {
                self.axis = a;
                self.theta_deg = d;
                self.text_error = None;
            }
            Err(e) => self.text_error = Some(format!("rot: {e}")),
        }
        true
    }

    /// The vector r as X,Y,Z; true when Enter applied it.
    fn r_field(&mut self, ui: &mut Ui, theme: &Theme) -> bool {
        ui.label(RichText::new("The vector r (X,Y,Z, Enter to apply)").color(theme.ink(Role::R.color(theme))).strong());
        let r2 = ui.add(
            egui::TextEdit::singleline(&mut self.r_text).font(egui::TextStyle::Monospace).desired_width(f32::INFINITY),
        );
        if !(r2.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))) {
            return false;
        }
        match parse_vector(&self.r_text) {
            Ok(r) => {
                self.r = r;
                self.text_error = None;
            }
            Err(e) => self.text_error = Some(e),
        }
        true
    }

    /// The pieces of the formula shown so far (up to the current step), and the matrix check.
    fn rodrigues_pieces(&self, ui: &mut Ui, theme: &Theme) {
        let Some(p) = self.pieces() else { return };
        egui::Grid::new("rodrigues pieces").num_columns(2).spacing([8.0, 3.0]).show(ui, |ui| {
            let rows = [
                (Role::Axis, p.n, 0),
                (Role::R, p.r, 0),
                (Role::RPar, p.r_par, 1),
                (Role::RPerp, p.r_perp, 2),
                (Role::V, p.v, 3),
                (Role::CosTerm, p.cos_term, 4),
                (Role::SinTerm, p.sin_term, 4),
                (Role::Result, p.result, 4),
            ];
            for (role, v, s) in rows {
                if self.step >= s {
                    ui.label(RichText::new(role.label()).color(theme.ink(role.color(theme))).strong());
                    crate::ui::widgets::number_row(ui, &v.to_array(), 4, "");
                    ui.end_row();
                }
            }
        });
        if let Some(m) = math::matrix_from_axis_angle(self.axis, self.theta_deg.to_radians()) {
            let check = m * self.r;
            ui.label(
                RichText::new(format!(
                    "Check: the Rodrigues matrix cosθ I + (1 − cosθ) n n^T + sinθ [n]× gives {} (differs by {}).",
                    fmt_vec(check, 4),
                    crate::spec::rotation::format_number_sci((check - p.result).length())
                ))
                .small(),
            );
        }
    }

    /// The two rotations: their specs and their angles.
    fn concat_keys(&mut self, ui: &mut Ui, theme: &Theme) {
        let [t1, t2] = &mut self.keys_text;
        let fields = [
            KeyField { name: "1", color: Some(theme.key_start()), text: t1 },
            KeyField { name: "2", color: Some(theme.key_end()), text: t2 },
        ];
        let title = "Two rotations, applied 1 then 2 (any spec, Enter to apply)";
        if let Some(keys) = key_editor(ui, theme, title, fields, axis_angle_of, &mut self.text_error) {
            self.keys = keys;
            self.refresh_texts();
        }
        for (i, k) in self.keys.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("θ{}", i + 1));
                slider(ui, &mut k.1, -360.0..=360.0, false, |s| s.suffix("°"));
            });
        }
    }

    /// The composition against the naive sum, and why.
    fn concat_readout(&self, ui: &mut Ui) {
        let Some((truth, naive)) = concat(&self.keys) else { return };
        for l in self.concat_lines(truth, naive, false) {
            let t = RichText::new(l.text).monospace();
            ui.label(match l.color {
                Some(c) => t.color(c),
                None => t,
            });
        }
        ui.label(
            "The composition's axis and angle come from the quaternion product q2 q1 (or the matrix \
             product R2 R1); nothing simpler works in general. Adding θ n vectors is right only when the \
             two axes are the same (try it), or to first order for tiny angles.",
        );
    }
}

/// The note on the slide's garbled step 3.
fn about_step_3(ui: &mut Ui) {
    ui.label(RichText::new("About the slide's step 3").strong());
    ui.label(
        "The slide writes \"v = r_k × r_?\", which is garbled. v must be perpendicular to both n and r_perp \
         and as long as r_perp, so v = n × r_perp; and since n × r_par = 0, that is n × r. \
         (r_par × r_perp would point the same way but be (n·r) times too long.)",
    );
}
