//! The squad scene's side panel, a list of its controls: what the object follows and which
//! curves are drawn, the keys and their times, then the readouts (each curve's `∫‖dω/dt‖²`,
//! the speeds at the interior keys, q(t)).

use super::{Energies, MAX_KEYS, Method, PANEL_MIN_KEYS, Projection, Shown, Squad};
use crate::math::{self, MinAccelSpline};
use crate::ui::Theme;
use crate::ui::widgets::fmt_num;
use egui::{RichText, Ui};

/// The embed strip: t, play, and the curve the object follows.
pub(super) fn essentials(s: &mut Squad, ui: &mut Ui, theme: &Theme) {
    let method = &mut s.method;
    crate::ui::widgets::t_and_play(ui, &mut s.t, &mut s.playing, &mut s.last_time, |ui| {
        ui.label("The object follows:");
        for m in Method::ALL {
            ui.selectable_value(method, m, name(m, theme));
        }
    });
}

pub(super) fn panel(s: &mut Squad, ui: &mut Ui, theme: &Theme) {
    essentials(s, ui, theme);
    curves_drawn(ui, &mut s.show, theme);
    projection(ui, &mut s.proj);
    ui.separator();
    keys(s, ui, theme);
    add_and_defaults(s, ui);
    if let Some(e) = &s.text_error {
        ui.label(RichText::new(e).color(theme.ink(theme.warning())));
    }
    drags(ui, &mut s.drag_key, s.selected);
    key_times(s, ui);
    ui.separator();
    let Some((curves, energies)) = s.curves() else { return };
    energy_table(ui, theme, energies);
    if let Some(min) = &curves.min {
        min_accel_report(ui, min);
    }
    speeds_at_keys(s, ui, theme);
    current_rotation(s, ui);
}

/// A curve's name in its colour.
fn name(m: Method, theme: &Theme) -> RichText {
    RichText::new(m.short_name()).color(theme.ink(m.color(theme)))
}

fn curves_drawn(ui: &mut Ui, show: &mut Shown, theme: &Theme) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Draw:");
        for m in Method::ALL {
            let mut on = show.contains(m);
            if ui.checkbox(&mut on, name(m, theme)).changed() {
                show.set(m, on);
            }
        }
    });
}

fn projection(ui: &mut Ui, proj: &mut Projection) {
    ui.horizontal(|ui| {
        ui.label("Projection:");
        ui.selectable_value(proj, Projection::Stereo, "stereographic");
        ui.selectable_value(proj, Projection::Ortho, "orthographic (drop w)");
    });
}

/// One row per key: select it, remove it, edit its spec (Enter applies them all).
fn keys(s: &mut Squad, ui: &mut Ui, theme: &Theme) {
    ui.label(RichText::new(format!("Keys ({PANEL_MIN_KEYS} to {MAX_KEYS}; any spec, Enter to apply)")).strong());
    let key_c = theme.ink(theme.key_end());
    let mut apply = false;
    let mut remove = None;
    let can_remove = s.keys.len() > PANEL_MIN_KEYS;
    for i in 0..s.texts.len() {
        ui.horizontal(|ui| {
            ui.radio_value(&mut s.selected, i, RichText::new(format!("q{i}")).color(key_c).strong())
                .on_hover_text("select: a drag in the right view turns this key");
            if ui.add_enabled(can_remove, egui::Button::new("Remove")).clicked() {
                remove = Some(i);
            }
            let r = ui.add(
                egui::TextEdit::singleline(&mut s.texts[i])
                    .font(egui::TextStyle::Monospace)
                    .desired_width(f32::INFINITY),
            );
            apply |= r.lost_focus() && ui.input(|inp| inp.key_pressed(egui::Key::Enter));
        });
    }
    if apply {
        s.apply_texts();
    }
    if let Some(i) = remove {
        s.remove_key(i);
    }
}

fn add_and_defaults(s: &mut Squad, ui: &mut Ui) {
    ui.horizontal(|ui| {
        if ui.add_enabled(s.keys.len() < MAX_KEYS, egui::Button::new("Add key")).clicked() {
            s.add_key();
        }
        if ui.button("Defaults").clicked() {
            s.restore_default_keys();
        }
    });
}

/// Whether drags in the views orbit the camera or turn the selected key.
fn drags(ui: &mut Ui, drag_key: &mut bool, selected: usize) {
    ui.horizontal(|ui| {
        ui.label("Drags in the views move:");
        ui.selectable_value(drag_key, false, "camera");
        ui.selectable_value(drag_key, true, format!("key q{selected}"));
    });
}

fn key_times(s: &mut Squad, ui: &mut Ui) {
    ui.horizontal_wrapped(|ui| {
        let t: Vec<String> = s.times.iter().map(|t| fmt_num(*t, 2)).collect();
        ui.label(format!("Key times {} (drag the q ticks under the plots)", t.join(", ")));
        if ui.add_enabled(s.times != math::uniform_times(s.keys.len()), egui::Button::new("Even")).clicked() {
            s.reset_times();
        }
    });
}

/// Each curve's `∫‖dω/dt‖² dt`.
fn energy_table(ui: &mut Ui, theme: &Theme, energies: Energies) {
    ui.label(RichText::new("∫|dω/dt|² dt over t ∈ [0, 1] (rad²/t³)").strong());
    egui::Grid::new("squad energies").num_columns(2).spacing([12.0, 2.0]).show(ui, |ui| {
        for (m, e) in Method::ALL.into_iter().zip(energies.0) {
            ui.label(name(m, theme));
            let v = if e.is_finite() { fmt_num(e, 1) } else { "∞ (ω jumps at keys)".to_owned() };
            ui.label(RichText::new(v).monospace());
            ui.end_row();
        }
    });
}

/// How the min-accel solve went.
fn min_accel_report(ui: &mut Ui, min: &MinAccelSpline) {
    let r = min.report();
    ui.label(format!(
        "min-accel: {} Gauss–Newton steps{}, last step {:.1e} rad.",
        r.iterations,
        if r.converged { "" } else { " (not converged)" },
        r.last_step
    ));
}

/// Slerp's and squad's angular speed just before and after each interior key.
fn speeds_at_keys(s: &Squad, ui: &mut Ui, theme: &Theme) {
    ui.label(RichText::new("Angular speed at the interior keys (°/t, before → after)").strong());
    let key_c = theme.ink(theme.key_end());
    egui::Grid::new("squad speeds").num_columns(3).spacing([12.0, 2.0]).show(ui, |ui| {
        ui.label("");
        ui.label(name(Method::Slerp, theme));
        ui.label(name(Method::Squad, theme));
        ui.end_row();
        for i in 1..s.keys.len() - 1 {
            let (a, b) = s.speeds_at_key(i);
            let f = |s: [f64; 2]| format!("{:>6} → {:>6}", fmt_num(s[0], 1), fmt_num(s[1], 1));
            ui.label(RichText::new(format!("q{i}")).color(key_c));
            ui.label(RichText::new(f(a)).monospace());
            ui.label(RichText::new(f(b)).monospace());
            ui.end_row();
        }
    });
}

fn current_rotation(s: &Squad, ui: &mut Ui) {
    let w = math::to_wxyz(s.current());
    let text =
        format!("q(t) = ({}, {}, {}, {})", fmt_num(w[0], 4), fmt_num(w[1], 4), fmt_num(w[2], 4), fmt_num(w[3], 4));
    ui.label(RichText::new(text).monospace());
}
