//! Small shared widgets: aligned monospace number readouts.

use egui::{RichText, Ui};

/// Formats `x` with `decimals` places, never printing `-0`.
pub fn fmt_num(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') { s[1..].to_owned() } else { s }
}

/// A row of right-aligned monospace numbers, e.g. a quaternion or a matrix row.
pub fn number_row(ui: &mut Ui, values: &[f64], decimals: usize, unit: &str) {
    let text: Vec<String> = values.iter().map(|v| format!("{:>9}", fmt_num(*v, decimals) + unit)).collect();
    ui.label(RichText::new(text.join(" ")).monospace());
}

/// Every representation of `q`, read-only: quaternion (wxyz), matrix (column-vector form,
/// row by row), axis-angle, rotation vector, and Euler angles in `seq` with the lock flag.
pub fn representation_readout(ui: &mut Ui, q: glam::DQuat, seq: crate::math::EulerSeq, warning: egui::Color32) {
    use crate::math;
    egui::Grid::new(ui.next_auto_id()).num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
        ui.label("quaternion wxyz");
        number_row(ui, &math::to_wxyz(q), 4, "");
        ui.end_row();
        let m = math::to_rows(math::matrix_from_quat(q));
        for (i, row) in m.iter().enumerate() {
            ui.label(if i == 0 { "matrix R" } else { "" });
            number_row(ui, row, 4, "");
            ui.end_row();
        }
        let aa = math::axis_angle_from_quat(q);
        ui.label("axis, angle");
        ui.label(
            RichText::new(format!(
                "({}, {}, {}), {}°",
                fmt_num(aa.axis.x, 3),
                fmt_num(aa.axis.y, 3),
                fmt_num(aa.axis.z, 3),
                fmt_num(aa.angle.to_degrees(), 2)
            ))
            .monospace(),
        );
        ui.end_row();
        ui.label("rotation vector");
        number_row(ui, &math::rotvec_from_quat(q).to_array(), 4, "");
        ui.end_row();
        let e = math::euler_from_quat_deg(seq, q);
        ui.label(format!("Euler {}", seq.name()));
        ui.horizontal(|ui| {
            number_row(ui, &e.angles, 2, "°");
            if e.lock_distance < math::DISPLAY_LOCK_TOL {
                ui.label(RichText::new("gimbal lock").color(warning).strong());
            }
        });
        ui.end_row();
    });
}

/// The four forms of `q` in three short monospace rows, for small embeds: the quaternion, the
/// axis and angle and the Euler angles in `seq` (with the lock flag) on the left, the matrix rows
/// (column-vector form) on the right.
pub fn compact_representation_readout(ui: &mut Ui, q: glam::DQuat, seq: crate::math::EulerSeq, warning: egui::Color32) {
    use crate::math;
    let mono = |s: String| RichText::new(s).monospace().size(12.0);
    let join = |v: &[f64], d: usize| v.iter().map(|x| fmt_num(*x, d)).collect::<Vec<_>>().join(" ");
    let aa = math::axis_angle_from_quat(q);
    let e = math::euler_from_quat_deg(seq, q);
    let m = math::to_rows(math::matrix_from_quat(q));
    ui.columns(2, |c| {
        c[0].spacing_mut().item_spacing.y = 1.0;
        c[1].spacing_mut().item_spacing.y = 1.0;
        c[0].label(mono(format!("q {}", join(&math::to_wxyz(q), 3))));
        c[0].label(mono(format!("{}° ({})", fmt_num(aa.angle.to_degrees(), 1), join(&aa.axis.to_array(), 2))));
        c[0].horizontal(|ui| {
            ui.label(mono(format!("{} {}°", seq.name(), join(&e.angles, 1))));
            if e.lock_distance < math::DISPLAY_LOCK_TOL {
                ui.label(RichText::new("lock").color(warning).strong().size(12.0));
            }
        });
        for row in &m {
            c[1].label(mono(format!("R {}", join(row, 3))));
        }
    });
}

/// The `t` slider (0..1) and Play/Pause button of an animated scene (slerp, squad), with `extra`
/// (the method choice) on the button's row. Play restarts the animation clock (`last_time`).
pub fn t_and_play(
    ui: &mut Ui,
    t: &mut f64,
    playing: &mut bool,
    last_time: &mut Option<f64>,
    extra: impl FnOnce(&mut Ui),
) {
    ui.add(egui::Slider::new(t, 0.0..=1.0).text("t").fixed_decimals(3));
    ui.horizontal_wrapped(|ui| {
        if ui.button(if *playing { "Pause" } else { "Play" }).clicked() {
            *playing = !*playing;
            *last_time = None;
        }
        extra(ui);
    });
}
