//! `representations`: one rotation and its four representations (slides "Parameterizing
//! Rotations" and "Representing 3 Rotational DOFs"). Edit any of the matrix (9 numbers), Euler
//! angles (3), axis-angle (4) or quaternion (4); the others and the object follow. Each editor
//! shows its DOF count and constraint, and what breaking the constraint does.

use super::route::Stop;
use super::state::{self, Key};
use super::{Framing, Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq, OrthoMethod};
use crate::render::draw::Stroke;
use crate::spec::code::{CodeTarget, rotation_code};
use crate::spec::rotation::{format_quat_spec, parse_rotation};
use crate::ui::Theme;
use crate::ui::widgets::fmt_num;
use crate::ui::widgets::slider;
use egui::{Align2, RichText, Ui, Vec2};
use glam::{DMat3, DMat4, DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "representations",
    title: "Four ways to write one rotation",
    tab: "Four forms",
    slides: "Parameterizing Rotations · Representing 3 Rotational DOFs",
    caption: "A 3-D orientation has three degrees of freedom. The same rotation is shown as a \
              3×3 matrix (9 numbers, 6 constraints: unit, orthogonal rows), Euler angles (3 \
              numbers, no constraint), axis-angle (4 numbers, unit axis) and a unit quaternion (4 \
              numbers, unit length). Edit any of them; type a matrix that breaks its constraints \
              and the object shears. Drag to orbit the camera.",
    keys: state::names_of::<Representations>,
    route: Stop {
        intro: "A rotation in 3-D has three degrees of freedom, yet we write it in several ways: a 3×3 \
                matrix (nine numbers tied by six rules), three Euler angles, an axis and an angle, or a \
                unit quaternion (four numbers). This scene shows one rotation in every form at once.",
        tasks: &["Type axis-angle:0,0,1,90 into the rotation field. Which entries of the matrix tell you \
                  that it turns about z?"],
    },
    label_states: &[""],
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Representations>] = &[
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "rot",
        read: |s, v, w| {
            let r = state::parsed_rotation(v, w)?;
            s.set_quat(r.quat);
            // Keep Euler angles exactly as typed when the spec was given in this sequence.
            if let Some(angles) = state::typed_euler_deg(&r, s.seq) {
                s.euler_deg = angles;
            }
            Ok(())
        },
        write: |s| Some(format_quat_spec(s.q)),
    },
];

const DEFAULT_SEQ: &str = "xyz";
/// A typed matrix within this of orthonormal (and det +1) counts as a rotation.
const MATRIX_TOL: f64 = 1e-6;

pub struct Representations {
    /// The rotation, unit and canonical.
    q: DQuat,
    seq: EulerSeq,
    /// Editor values. Each may break its constraint while being edited; the object then shows
    /// what the broken numbers do (a sheared matrix) or their repaired reading.
    euler_deg: [f64; 3],
    matrix: [[f64; 3]; 3],
    quat_wxyz: [f64; 4],
    axis: [f64; 3],
    angle_deg: f64,
    /// The matrix editor holds a non-rotation (drawn as typed until fixed).
    matrix_broken: bool,
    spec_text: String,
    spec_error: Option<String>,
    copied: Option<String>,
}

impl Default for Representations {
    fn default() -> Self {
        let seq = EulerSeq::from_name(DEFAULT_SEQ).unwrap_or(EulerSeq::ALL[0]);
        let mut s = Self {
            q: DQuat::IDENTITY,
            seq,
            euler_deg: [0.0; 3],
            matrix: [[0.0; 3]; 3],
            quat_wxyz: [1.0, 0.0, 0.0, 0.0],
            axis: [1.0, 0.0, 0.0],
            angle_deg: 0.0,
            matrix_broken: false,
            spec_text: String::new(),
            spec_error: None,
            copied: None,
        };
        s.set_quat(Self::default_rotation());
        s
    }
}

fn header(ui: &mut Ui, title: &str, dof: &str) {
    ui.horizontal(|ui| {
        ui.heading(title);
        ui.label(RichText::new(dof).small());
    });
}

fn num(ui: &mut Ui, v: &mut f64, speed: f64) -> bool {
    crate::ui::widgets::value_box(ui, v, |d| d.speed(speed).fixed_decimals(4)).changed()
}

impl Representations {
    /// A rotation that shows every axis at work: extrinsic xyz (20°, 30°, 40°).
    fn default_rotation() -> DQuat {
        EulerSeq::from_name("xyz").map_or(DQuat::IDENTITY, |s| math::quat_from_euler_deg(s, [20.0, 30.0, 40.0]))
    }

    /// Sets the rotation and refreshes every editor from it.
    fn set_quat(&mut self, q: DQuat) {
        let Some(q) = math::quat_normalize(q) else { return };
        self.q = math::to_canonical(q);
        self.euler_deg = math::euler_from_quat_deg(self.seq, self.q).angles;
        self.matrix = math::to_rows(math::matrix_from_quat(self.q));
        self.quat_wxyz = math::to_wxyz(self.q);
        let aa = math::axis_angle_from_quat(self.q);
        self.axis = aa.axis.to_array();
        self.angle_deg = aa.angle.to_degrees();
        self.matrix_broken = false;
        self.spec_text = format_quat_spec(self.q);
    }

    /// Sets the rotation but keeps `keep`'s editor exactly as typed.
    fn set_quat_keeping(&mut self, q: DQuat, keep: Editor) {
        let (e, m, w, a, g) = (self.euler_deg, self.matrix, self.quat_wxyz, self.axis, self.angle_deg);
        self.set_quat(q);
        match keep {
            Editor::Euler => self.euler_deg = e,
            Editor::Matrix => self.matrix = m,
            Editor::Quat => self.quat_wxyz = w,
            Editor::AxisAngle => (self.axis, self.angle_deg) = (a, g),
        }
    }

    fn typed_matrix(&self) -> DMat3 {
        math::matrix_from_rows(self.matrix)
    }

    fn matrix_editor(&mut self, ui: &mut Ui, theme: &Theme) {
        header(ui, "Matrix", "9 numbers − 6 constraints = 3 DOF");
        ui.label(
            RichText::new("Rows are unit length and mutually orthogonal; det = +1. Column-vector form: v' = R v.")
                .small(),
        );
        let mut changed = false;
        egui::Grid::new("matrix editor").num_columns(3).show(ui, |ui| {
            for r in 0..3 {
                for c in 0..3 {
                    changed |= num(ui, &mut self.matrix[r][c], 0.005);
                }
                ui.end_row();
            }
        });
        let m = self.typed_matrix();
        let err = math::orthonormality_error(m);
        let det = math::determinant(m);
        if changed {
            if m.is_finite() && err < MATRIX_TOL && (det - 1.0).abs() < MATRIX_TOL {
                self.set_quat_keeping(math::quat_from_matrix(m), Editor::Matrix);
            } else {
                self.matrix_broken = true;
            }
        }
        if self.matrix_broken {
            let warn = theme.ink(theme.warning());
            ui.label(
                RichText::new(format!(
                    "Not a rotation: ‖RᵀR − I‖ = {}, det = {}. The object shows what these numbers do (scale and shear).",
                    fmt_num(err, 4),
                    fmt_num(det, 4)
                ))
                .color(warn),
            );
            ui.horizontal(|ui| {
                for (label, method) in [
                    ("Fix: polar", OrthoMethod::Polar),
                    ("Gram-Schmidt (columns)", OrthoMethod::GramSchmidtColumns),
                    ("(rows)", OrthoMethod::GramSchmidtRows),
                ] {
                    if ui.button(label).clicked() {
                        match math::orthonormalize(m, method).filter(|r| math::determinant(*r) > 0.0) {
                            Some(r) => self.set_quat(math::quat_from_matrix(r)),
                            None => {
                                self.spec_error =
                                    Some("this matrix is singular or a reflection: no rotation is near it".into())
                            }
                        }
                    }
                }
            });
        }
    }

    fn euler_editor(&mut self, ui: &mut Ui, theme: &Theme) {
        header(ui, "Euler angles", "3 numbers, no constraint = 3 DOF");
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
            let color = theme.ink(theme.axis(axes[i]));
            let name = ["x", "y", "z"][axes[i]];
            let range = if i == 1 && self.seq.is_tait_bryan() { -90.0..=90.0 } else { -180.0..=180.0 };
            ui.horizontal(|ui| {
                ui.label(RichText::new(format!("θ{} ({name})", i + 1)).color(color).strong());
                changed |= slider(ui, a, range, false, |s| s.suffix("°").fixed_decimals(1)).changed();
            });
        }
        if changed {
            self.euler_deg = angles;
            self.set_quat_keeping(math::quat_from_euler_deg(self.seq, angles), Editor::Euler);
        }
        if math::euler_from_quat_deg(self.seq, self.q).lock_distance < math::DISPLAY_LOCK_TOL {
            ui.label(
                RichText::new("GIMBAL LOCK: the first and third axes are aligned").color(theme.ink(theme.warning())),
            );
        }
    }

    fn axis_angle_editor(&mut self, ui: &mut Ui, theme: &Theme) {
        header(ui, "Axis-angle", "4 numbers − 1 constraint (unit axis) = 3 DOF");
        let mut changed = false;
        ui.horizontal(|ui| {
            ui.label("axis");
            for a in &mut self.axis {
                changed |= num(ui, a, 0.01);
            }
        });
        ui.horizontal(|ui| {
            ui.label("angle");
            changed |=
                crate::ui::widgets::value_box(ui, &mut self.angle_deg, |d| d.speed(0.5).suffix("°").max_decimals(2))
                    .changed();
        });
        let n = DVec3::from_array(self.axis);
        let len = n.length();
        if changed && let Some(q) = math::quat_from_axis_angle(n, self.angle_deg.to_radians()) {
            self.set_quat_keeping(q, Editor::AxisAngle);
        }
        if len.is_nan() || len <= 1e-12 {
            ui.label(RichText::new("A zero axis has no direction: no rotation.").color(theme.ink(theme.warning())));
        } else if (len - 1.0).abs() > 1e-9 {
            ui.label(
                RichText::new(format!("|n| = {}: the axis is used normalized.", fmt_num(len, 4)))
                    .color(theme.ink(theme.warning())),
            );
        }
    }

    fn quat_editor(&mut self, ui: &mut Ui, theme: &Theme) {
        header(ui, "Quaternion", "4 numbers − 1 constraint (|q| = 1) = 3 DOF");
        let mut changed = false;
        ui.horizontal(|ui| {
            for (i, name) in ["w", "x", "y", "z"].iter().enumerate() {
                ui.label(*name);
                changed |= num(ui, &mut self.quat_wxyz[i], 0.005);
            }
        });
        let [w, x, y, z] = self.quat_wxyz;
        let q = DQuat::from_xyzw(x, y, z, w);
        let len = q.length();
        if changed && let Some(unit) = math::quat_normalize(q) {
            self.set_quat_keeping(unit, Editor::Quat);
        }
        let xyzw = math::to_xyzw(self.q);
        ui.label(
            RichText::new(format!(
                "[x y z w] = [{} {} {} {}]",
                fmt_num(xyzw[0], 4),
                fmt_num(xyzw[1], 4),
                fmt_num(xyzw[2], 4),
                fmt_num(xyzw[3], 4)
            ))
            .monospace(),
        );
        if len.is_nan() || len <= 1e-12 {
            ui.label(RichText::new("The zero quaternion is no rotation.").color(theme.ink(theme.warning())));
        } else if (len - 1.0).abs() > 1e-9 {
            ui.horizontal(|ui| {
                ui.label(
                    RichText::new(format!("|q| = {}: only a unit quaternion is a rotation.", fmt_num(len, 4)))
                        .color(theme.ink(theme.warning())),
                );
                if ui.button("Normalize").clicked() {
                    self.set_quat(q);
                }
            });
        }
    }
}

#[derive(Clone, Copy)]
enum Editor {
    Euler,
    Matrix,
    Quat,
    AxisAngle,
}

impl Lesson for Representations {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }
}

impl Scene for Representations {
    fn describe(&self) -> String {
        let e = math::euler_from_quat_deg(self.seq, self.q);
        format!(
            "Rotation {}. Euler {} angles {}°, {}°, {}°{}.{}",
            super::describe_rotation(self.q),
            self.seq.name(),
            fmt_num(e.angles[0], 1),
            fmt_num(e.angles[1], 1),
            fmt_num(e.angles[2], 1),
            if e.lock_distance < math::DISPLAY_LOCK_TOL { ", at gimbal lock" } else { "" },
            if self.matrix_broken { " The typed matrix is not a rotation." } else { "" }
        )
    }

    fn essentials(&mut self, ui: &mut Ui, theme: &Theme) {
        crate::ui::widgets::compact_representation_readout(ui, self.q, self.seq, theme.ink(theme.warning()));
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.matrix_editor(ui, theme);
        ui.separator();
        self.euler_editor(ui, theme);
        ui.separator();
        self.axis_angle_editor(ui, theme);
        ui.separator();
        self.quat_editor(ui, theme);

        ui.separator();
        ui.label("Paste a rotation (any spec form), then Enter:");
        let resp = ui.add(
            egui::TextEdit::singleline(&mut self.spec_text)
                .font(egui::TextStyle::Monospace)
                .desired_width(f32::INFINITY),
        );
        if resp.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            match parse_rotation(self.spec_text.trim()) {
                Ok(r) => {
                    self.spec_error = None;
                    self.set_quat(r.quat);
                }
                Err(e) => self.spec_error = Some(e.to_string()),
            }
        }
        if let Some(err) = &self.spec_error {
            ui.label(RichText::new(err).color(theme.ink(theme.warning())));
        }
        ui.horizontal_wrapped(|ui| {
            ui.label("Copy as:");
            if ui.button("spec").clicked() {
                let text = format_quat_spec(self.q);
                ui.ctx().copy_text(text.clone());
                self.copied = Some(text);
            }
            for target in CodeTarget::ALL {
                if ui.button(target.name()).clicked() {
                    let text = rotation_code(target, self.q);
                    ui.ctx().copy_text(text.clone());
                    self.copied = Some(text);
                }
            }
        });
        if let Some(c) = &self.copied {
            ui.label(RichText::new(format!("copied: {c}")).monospace().small());
        }
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let mut view = cx.view(ui, egui::Id::unique("representations"), rect, Framing::default());
        let d = &mut view.draw;
        d.world_axes(1.9, 0.012);
        // A typed non-rotation is drawn as typed: the object scales and shears.
        let linear = if self.matrix_broken && self.typed_matrix().is_finite() {
            self.typed_matrix()
        } else {
            math::matrix_from_quat(self.q)
        };
        let body = if self.matrix_broken { theme.warning() } else { theme.foreground() };
        d.mesh(crate::render::MeshId::AIRPLANE, DMat4::from_mat3(linear), body).accent = theme.accent();
        for i in 0..3 {
            let dir = linear * DVec3::AXES[i] * 1.35;
            d.line(DVec3::ZERO, dir, Stroke::new(theme.axis(i), 3.0));
            d.point(dir, theme.axis(i), 9.0);
        }
        d.circle(DVec3::ZERO, DVec3::Y, 1.9, 96, Stroke::new(theme.faint().with_alpha(0.6), 1.5));
        for (i, name) in ["x", "y", "z"].iter().enumerate() {
            view.label(DVec3::AXES[i] * 2.05, *name, theme.axis(i));
            view.label_offset(
                linear * DVec3::AXES[i] * 1.35,
                format!("{name}'"),
                theme.axis(i),
                Vec2::new(8.0, -8.0),
                Align2::LEFT_BOTTOM,
            );
        }
        if self.matrix_broken {
            let m = self.typed_matrix();
            view.label_offset(
                DVec3::new(0.0, -1.6, 0.0),
                format!(
                    "not a rotation: ‖RᵀR − I‖ = {}, det = {}",
                    fmt_num(math::orthonormality_error(m), 3),
                    fmt_num(math::determinant(m), 3)
                ),
                theme.warning(),
                Vec2::ZERO,
                Align2::CENTER_CENTER,
            );
        }
        view.finish(ui);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn editing_one_representation_updates_the_others() {
        let mut s = Representations { euler_deg: [0.0, 0.0, 90.0], ..Default::default() };
        s.set_quat_keeping(math::quat_from_euler_deg(s.seq, s.euler_deg), Editor::Euler);
        // 90° about z: axis-angle, quaternion and matrix agree.
        assert!((DVec3::from_array(s.axis) - DVec3::Z).length() < 1e-12);
        assert!((s.angle_deg - 90.0).abs() < 1e-9);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for (a, b) in s.quat_wxyz.iter().zip([h, 0.0, 0.0, h]) {
            assert!((a - b).abs() < 1e-12);
        }
        assert!((s.matrix[0][1] + 1.0).abs() < 1e-12 && (s.matrix[1][0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_sheared_matrix_is_flagged_and_fixed_by_polar() {
        let mut s =
            Representations { matrix: [[1.0, 0.3, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], ..Default::default() };
        let m = s.typed_matrix();
        assert!(math::orthonormality_error(m) > 0.1);
        s.matrix_broken = true;
        let fixed = math::orthonormalize(m, OrthoMethod::Polar).expect("polar");
        s.set_quat(math::quat_from_matrix(fixed));
        assert!(!s.matrix_broken);
        assert!(math::orthonormality_error(s.typed_matrix()) < 1e-12);
    }

    #[test]
    fn zero_and_non_unit_inputs_never_break_the_rotation() {
        let mut s = Representations::default();
        let before = s.q;
        s.set_quat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0));
        assert_eq!(s.q, before, "the zero quaternion is ignored");
        s.set_quat(DQuat::from_xyzw(0.0, 0.0, 2.0, 2.0));
        assert!((s.q.length() - 1.0).abs() < 1e-12);
        assert!(math::quat_from_axis_angle(DVec3::ZERO, 1.0).is_none());
    }
}
