//! `representations`: one rotation and its four representations (slides "Parameterizing
//! Rotations" and "Representing 3 Rotational DOFs"). Edit the quaternion or the Euler angles;
//! the matrix and axis-angle follow, and the object turns.

use super::{Scene, SceneCx, SceneInfo, read_rotation};
use crate::math::{self, EulerSeq};
use crate::render::draw::Stroke;
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_quat_spec, parse_rotation};
use crate::ui::widgets::{fmt_num, number_row};
use crate::ui::{Theme, View};
use egui::{Align2, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

static INFO: SceneInfo = SceneInfo {
    name: "representations",
    title: "Four ways to write one rotation",
    slides: "Parameterizing Rotations · Representing 3 Rotational DOFs",
    caption: "A 3-D orientation has three degrees of freedom. The same rotation is shown as a \
              3×3 matrix (9 numbers, 6 constraints), Euler angles (3 numbers), axis-angle \
              (4 numbers, unit axis) and a unit quaternion (4 numbers, unit length). Drag to \
              orbit the camera; edit any representation on the left.",
    keys: &["rot", "seq"],
};

const DEFAULT_SEQ: &str = "xyz";

pub struct Representations {
    /// The rotation, unit and canonical.
    q: DQuat,
    seq: EulerSeq,
    /// Euler angles in degrees as the user last set them (kept so sliders do not jump
    /// between equivalent solutions); re-derived when `q` changes elsewhere.
    euler_deg: [f64; 3],
    spec_text: String,
    spec_error: Option<String>,
}

impl Default for Representations {
    fn default() -> Self {
        let seq = EulerSeq::from_name(DEFAULT_SEQ).unwrap_or(EulerSeq::ALL[0]);
        let mut s = Self { q: DQuat::IDENTITY, seq, euler_deg: [0.0; 3], spec_text: String::new(), spec_error: None };
        s.set_quat(Self::default_rotation());
        s
    }
}

impl Representations {
    /// A rotation that shows every axis at work: extrinsic xyz (20°, 30°, 40°).
    fn default_rotation() -> DQuat {
        EulerSeq::from_name("xyz").map_or(DQuat::IDENTITY, |s| math::quat_from_euler_deg(s, [20.0, 30.0, 40.0]))
    }

    fn set_quat(&mut self, q: DQuat) {
        self.q = math::to_canonical(q.normalize());
        self.euler_deg = math::euler_from_quat_deg(self.seq, self.q).angles;
        self.spec_text = format_quat_spec(self.q);
    }

    fn set_euler(&mut self, angles_deg: [f64; 3]) {
        self.euler_deg = angles_deg;
        self.q = math::to_canonical(math::quat_from_euler_deg(self.seq, angles_deg));
        self.spec_text = format_quat_spec(self.q);
    }
}

impl Scene for Representations {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, state: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        match state.get_euler_seq("seq") {
            None => {}
            Some(Ok(seq)) => self.seq = seq,
            Some(Err(e)) => notes.push(format!("{e} (using {DEFAULT_SEQ})")),
        }
        let q = read_rotation(state, "rot", Self::default_rotation(), notes);
        self.set_quat(q);
        // Keep Euler angles exactly as typed when the spec was given in this sequence.
        if let Some(Ok(r)) = state.get_rotation("rot")
            && let Some((seq, angles)) = r.euler()
            && seq == self.seq
        {
            self.euler_deg = math::to_degrees3(angles);
        }
    }

    fn write_state(&self, state: &mut HashState) {
        state.set("rot", &format_quat_spec(self.q));
        state.set("seq", self.seq.name());
    }

    fn describe(&self) -> String {
        let e = math::euler_from_quat_deg(self.seq, self.q);
        format!(
            "Rotation {}. Euler {} angles {}°, {}°, {}°{}.",
            super::describe_rotation(self.q),
            self.seq.name(),
            fmt_num(e.angles[0], 1),
            fmt_num(e.angles[1], 1),
            fmt_num(e.angles[2], 1),
            if e.gimbal_lock { ", at gimbal lock" } else { "" }
        )
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        ui.heading("Quaternion (4 numbers, unit length)");
        let mut wxyz = math::to_wxyz(self.q);
        let mut changed = false;
        for (i, name) in ["w", "x", "y", "z"].iter().enumerate() {
            changed |= ui.add(egui::Slider::new(&mut wxyz[i], -1.0..=1.0).text(*name).fixed_decimals(4)).changed();
        }
        if changed {
            let q = DQuat::from_xyzw(wxyz[1], wxyz[2], wxyz[3], wxyz[0]);
            if q.length() > 1e-9 {
                self.set_quat(q);
            }
        }
        ui.label(RichText::new("Sliders move freely; the quaternion is re-normalized.").small());

        ui.separator();
        ui.heading("Euler angles (3 numbers)");
        egui::ComboBox::from_label("sequence").selected_text(self.seq.name()).show_ui(ui, |ui| {
            for seq in EulerSeq::ALL {
                let label = format!("{}  ({})", seq.name(), if seq.is_intrinsic() { "intrinsic" } else { "extrinsic" });
                if ui.selectable_label(self.seq == seq, label).clicked() {
                    self.seq = seq;
                    self.euler_deg = math::euler_from_quat_deg(seq, self.q).angles;
                }
            }
        });
        let axes = self.seq.axes();
        let mut angles = self.euler_deg;
        let mut changed = false;
        for (i, a) in angles.iter_mut().enumerate() {
            let color = crate::ui::theme::to_egui(theme.axis(axes[i]));
            let name = ["x", "y", "z"][axes[i]];
            let range = if i == 1 && self.seq.is_tait_bryan() { -90.0..=90.0 } else { -180.0..=180.0 };
            ui.horizontal(|ui| {
                ui.label(RichText::new(format!("θ{} ({name})", i + 1)).color(color).strong());
                changed |= ui.add(egui::Slider::new(a, range).suffix("°").fixed_decimals(1)).changed();
            });
        }
        if changed {
            self.set_euler(angles);
        }
        let e = math::euler_from_quat_deg(self.seq, self.q);
        if e.gimbal_lock {
            ui.label(
                RichText::new("GIMBAL LOCK: the first and third axes are aligned")
                    .color(crate::ui::theme::to_egui(theme.warning())),
            );
        }

        ui.separator();
        ui.heading("Axis-angle (4 numbers, unit axis)");
        let aa = math::axis_angle_from_quat(self.q);
        number_row(ui, &aa.axis.to_array(), 4, "");
        ui.label(RichText::new(format!("θ = {}°", fmt_num(aa.angle.to_degrees(), 2))).monospace());

        ui.separator();
        ui.heading("Matrix (9 numbers, column vectors)");
        let m = math::matrix_from_quat(self.q);
        for row in math::to_rows(m) {
            number_row(ui, &row, 4, "");
        }

        ui.separator();
        ui.label("Rotation as text (any spec form):");
        let resp = ui.add(
            egui::TextEdit::singleline(&mut self.spec_text)
                .font(egui::TextStyle::Monospace)
                .desired_width(f32::INFINITY),
        );
        if resp.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))
            || resp.changed() && self.spec_text.ends_with('\n')
        {
            match parse_rotation(self.spec_text.trim()) {
                Ok(r) => {
                    self.spec_error = None;
                    self.set_quat(r.quat);
                }
                Err(e) => self.spec_error = Some(e.to_string()),
            }
        }
        if let Some(err) = &self.spec_error {
            ui.label(RichText::new(err).color(crate::ui::theme::to_egui(theme.warning())));
        }
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let mut view = View::begin(ui, egui::Id::unique("representations"), rect, cx.camera, cx.orbit, &theme);
        let d = &mut view.draw;
        // World axes: long thin arrows; the object's own axes: short, thicker lines.
        d.world_axes(1.9, 0.012);
        d.airplane(self.q, 1.0, theme.foreground(), theme.accent());
        for i in 0..3 {
            let dir = self.q * DVec3::AXES[i];
            d.line(DVec3::ZERO, dir * 1.35, Stroke::new(theme.axis(i), 3.0));
            d.point(dir * 1.35, theme.axis(i), 9.0);
        }
        d.circle(DVec3::ZERO, DVec3::Y, 1.9, 96, Stroke::new(theme.faint().with_alpha(0.6), 1.5));
        for (i, name) in ["x", "y", "z"].iter().enumerate() {
            view.label_offset(DVec3::AXES[i] * 2.05, *name, theme.axis(i), Vec2::ZERO, Align2::CENTER_CENTER);
            view.label_offset(
                self.q * DVec3::AXES[i] * 1.35,
                format!("{name}'"),
                theme.axis(i),
                Vec2::new(8.0, -8.0),
                Align2::LEFT_BOTTOM,
            );
        }
        view.finish(ui);
    }
}
