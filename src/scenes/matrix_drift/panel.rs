//! The matrix-drift scene's side panel, a list of its controls: the part, then for drift and
//! repair the integration (ω, step size, play, jump, presets, what the steps did) and the
//! part's own panel; for lerp, t and the lerp's panel.

use super::{DT_RANGE, GROWTH_LIMIT, MatrixDrift, Part, RATE_RANGE, SPF_MAX, STEPS_MAX, drift, lerp, repair};
use crate::math;
use crate::spec::rotation::format_number;
use crate::ui::Theme;
use crate::ui::widgets::slider;
use egui::{RichText, Ui};
use glam::DVec3;

/// The embed strip: det R and ‖RᵀR − I‖ are in the view; this adds what makes them move.
pub(super) fn essentials(s: &mut MatrixDrift, ui: &mut Ui) {
    match s.part {
        Part::Drift | Part::Repair => {
            play_row(s, ui);
            s.sync();
        }
        Part::Lerp => t_row(s, ui),
    }
}

pub(super) fn panel(s: &mut MatrixDrift, ui: &mut Ui, theme: &Theme) {
    part_tabs(s, ui);
    ui.separator();
    match s.part {
        Part::Drift | Part::Repair => {
            integration(s, ui, theme);
            ui.separator();
            if s.part == Part::Repair {
                repair::panel(s, ui, theme);
            } else {
                drift::panel(s, ui);
            }
        }
        Part::Lerp => {
            t_row(s, ui);
            lerp::panel(s, ui, theme);
        }
    }
}

fn part_tabs(s: &mut MatrixDrift, ui: &mut Ui) {
    ui.horizontal(|ui| {
        for (p, label) in [(Part::Drift, "Drift"), (Part::Repair, "Repair"), (Part::Lerp, "Lerp")] {
            if ui.selectable_label(s.part == p, label).clicked() {
                s.part = p;
                if p == Part::Lerp {
                    s.playing = false;
                }
            }
        }
    });
}

/// The integration's controls and what the steps did to R.
fn integration(s: &mut MatrixDrift, ui: &mut Ui, theme: &Theme) {
    omega_axis(s, ui, theme);
    slider(ui, &mut s.rate_deg, RATE_RANGE, false, |s| s.text("rate").suffix("°/s"));
    slider(ui, &mut s.dt, DT_RANGE, true, |s| s.text("dt (s)").custom_formatter(|v, _| format_number(v)));
    slider(ui, &mut s.spf, 1..=SPF_MAX, true, |s| s.text("steps per frame"));
    play_row(s, ui);
    jump_to_step(s, ui);
    presets(s, ui);
    s.sync();
    let warn = theme.ink(theme.warning());
    if s.sim.diverged {
        let text = format!("Stopped at step {}: a column of R grew past {GROWTH_LIMIT}×.", s.steps);
        ui.label(RichText::new(text).color(warn));
    }
    if let Some(e) = &s.text_error {
        ui.label(RichText::new(e).color(warn));
    }
    det_growth(s, ui);
}

/// ω's axis (any non-zero vector; its length does not matter).
fn omega_axis(s: &mut MatrixDrift, ui: &mut Ui, theme: &Theme) {
    ui.label(RichText::new("Angular velocity ω (world frame)").strong());
    let mut axis = s.axis.to_array();
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label("axis");
        for (i, a) in axis.iter_mut().enumerate() {
            ui.label(RichText::new(["x", "y", "z"][i]).color(theme.ink(theme.axis(i))).strong());
            changed |=
                crate::ui::widgets::value_box(ui, a, |d| d.speed(0.02).range(-10.0..=10.0).max_decimals(3)).changed();
        }
    });
    let new_axis = DVec3::from_array(axis);
    if changed && new_axis.is_finite() && new_axis.length() > 1e-6 {
        s.axis = new_axis;
    }
}

/// Play / Pause, one Step and Reset of the integration.
fn play_row(s: &mut MatrixDrift, ui: &mut Ui) {
    ui.horizontal(|ui| {
        if ui.button(if s.playing { "Pause" } else { "Play" }).clicked() {
            s.playing = !s.playing && !s.sim.diverged;
        }
        if ui.button("Step").clicked() {
            s.steps = (s.steps + s.spf).min(STEPS_MAX);
        }
        if ui.button("Reset").clicked() {
            s.reset();
        }
    });
}

/// The lerp parameter and its midpoint.
fn t_row(s: &mut MatrixDrift, ui: &mut Ui) {
    ui.horizontal(|ui| {
        slider(ui, &mut s.t, 0.0..=1.0, false, |s| s.text("t").fixed_decimals(3));
        if ui.button("t = ½").clicked() {
            s.t = 0.5;
        }
    });
}

fn jump_to_step(s: &mut MatrixDrift, ui: &mut Ui) {
    ui.horizontal(|ui| {
        ui.label("Jump to step");
        let r = ui.add(egui::TextEdit::singleline(&mut s.jump_text).desired_width(90.0));
        let go = ui.button("Go").clicked() || (r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
        if go {
            match s.jump_text.trim().parse::<usize>() {
                Ok(n) if n <= STEPS_MAX => {
                    s.steps = n;
                    s.playing = false;
                    s.text_error = None;
                }
                _ => s.text_error = Some(format!("a whole number of steps, 0..={STEPS_MAX}")),
            }
        }
    });
}

/// Step sizes that show the method's error (big steps) and f32's rounding (tiny steps).
fn presets(s: &mut MatrixDrift, ui: &mut Ui) {
    ui.label("Presets:");
    ui.horizontal_wrapped(|ui| {
        if ui.button("Big steps (dt = 0.05)").on_hover_text("f32 and f64 drift alike: the method's error").clicked() {
            s.set_preset(0.05, 80, 1);
        }
        if ui.button("Huge steps (dt = 0.1)").clicked() {
            s.set_preset(0.1, 60, 1);
        }
        if ui
            .button("Tiny steps (dt = 1e-6)")
            .on_hover_text("The method's error is tiny; f32 rounding now dominates")
            .clicked()
        {
            s.set_preset(1e-6, 100_000, 2000);
        }
    });
}

/// Why det R grows: the factor per step, and the f64 det it predicts.
fn det_growth(s: &MatrixDrift, ui: &mut Ui) {
    let k = 1.0 + s.dt * s.dt * s.omega().length_squared();
    ui.label(format!(
        "Each step multiplies R by I + dt[ω]×: det grows by (1 + dt²|ω|²) = {} per step, so after {} steps det R = {} (f64 shows {}).",
        format_number(k),
        s.steps,
        format_number(k.powf(s.steps as f64)),
        format_number(math::determinant(s.sim.r64))
    ));
}
