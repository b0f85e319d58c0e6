//! `gimbal`: a 3-D gimbal realising any of the 24 Euler conventions, and gimbal lock (slides
//! "Euler Angles", "Gimbal Lock", "A Gimbal"). Drag a ring to turn it; as the middle angle
//! nears its singular value the outer and inner axes align and one way of turning is lost.

use super::state::{self, Key};
use super::{Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq};
use crate::render::{Color, DrawData, draw::Stroke};
use crate::spec::hash::HashState;
use crate::spec::rotation::format_euler_spec;
use crate::ui::theme::to_egui;
use crate::ui::widgets::slider;
use crate::ui::widgets::{fmt_num, representation_readout};
use crate::ui::{Theme, View, viewport::Orbit};
use egui::{Align2, Pos2, RichText, Ui, Vec2};
use glam::{DQuat, DVec2, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "gimbal",
    title: "A gimbal, and gimbal lock",
    slides: "Euler Angles · Gimbal Lock · A Gimbal",
    caption: "A gimbal is Euler angles in hardware: each ring turns about one axis inside the \
              ring around it, and the object rides in the innermost ring. When the middle angle \
              reaches its singular value (90° for Tait–Bryan orders, 0° or 180° for proper Euler \
              orders) the outer and inner axes line up, and turning either ring does the same \
              thing: one degree of freedom is lost. Drag a ring to turn it.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Gimbal>] = &[
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "rot",
        read: |s, v, w| {
            let r = state::parsed_rotation(v, w)?;
            // Angles typed in this very sequence are kept as given (30, 90, 10 stays so, at
            // lock); any other form is converted.
            match state::typed_euler_deg(&r, s.seq) {
                Some(angles) => {
                    for (i, a) in angles.into_iter().enumerate() {
                        s.set_angle(i, a);
                    }
                }
                None => s.angles_deg = math::euler_from_quat_deg(s.seq, r.quat).angles,
            }
            Ok(())
        },
        write: |s| Some(format_euler_spec(s.seq, s.angles_deg)),
    },
    Key {
        name: "demo",
        read: |s, v, _| state::set(&mut s.demo, state::flag(v)?),
        write: |s| state::write_flag(s.demo),
    },
    // Only the lock demonstration plays.
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)? && s.demo),
        write: |s| state::write_flag(s.playing),
    },
];

/// Ring centre-line radii, outer to inner (world units).
const RADII: [f64; 3] = [1.6, 1.33, 1.06];
/// Below this freedom (smallest singular value) the rings start to highlight.
const NEAR_LOCK: f64 = 0.25;
/// Below this the gimbal is called locked.
const LOCKED: f64 = 0.02;
const DEFAULT_SEQ: &str = "xyz";
const DEFAULT_ANGLES: [f64; 3] = [30.0, 40.0, 20.0];

fn unit(i: usize) -> DVec3 {
    DVec3::AXES[i.min(2)]
}

pub struct Gimbal {
    seq: EulerSeq,
    /// Angles in degrees, in the order the sequence is written.
    angles_deg: [f64; 3],
    /// Lock demonstration: ghosts for "third + δ" and "first ∓ δ".
    demo: bool,
    demo_delta_deg: f64,
    playing: bool,
    play_started: Option<f64>,
    /// Ring being dragged (0 = outer).
    dragging: Option<usize>,
}

impl Default for Gimbal {
    fn default() -> Self {
        Self {
            seq: EulerSeq::from_name(DEFAULT_SEQ).unwrap_or(EulerSeq::ALL[0]),
            angles_deg: DEFAULT_ANGLES,
            demo: false,
            demo_delta_deg: 30.0,
            playing: false,
            play_started: None,
            dragging: None,
        }
    }
}

/// One ring's geometry this frame.
struct Ring {
    /// Index into the written angle order.
    angle_index: usize,
    /// Axis letter index it turns about (0 = x).
    axis: usize,
    /// World axis it turns about (in its parent's current frame).
    world_axis: DVec3,
    /// World orientation of the ring.
    frame: DQuat,
    /// Ring plane normal, world.
    normal: DVec3,
    radius: f64,
}

impl Gimbal {
    /// The three angle sliders, each labelled with its axis in that axis' colour.
    fn angle_sliders(&mut self, ui: &mut Ui, theme: &Theme) {
        let axes = self.seq.axes();
        for i in 0..3 {
            let mut a = self.angles_deg[i];
            let color = theme.ink(theme.axis(axes[i]));
            ui.horizontal(|ui| {
                ui.label(RichText::new(format!("θ{} about {}", i + 1, ["x", "y", "z"][axes[i]])).color(color).strong());
                if slider(ui, &mut a, self.range(i), false, |s| s.suffix("°").fixed_decimals(1)).changed() {
                    self.set_angle(i, a);
                }
            });
        }
    }

    /// The lock meter: σmin of the angle-rate map, 1 free, 0 locked.
    fn freedom_bar(&self, ui: &mut Ui) {
        let freedom = self.freedom();
        ui.add(egui::ProgressBar::new(freedom as f32).text(format!("freedom {} (σmin)", fmt_num(freedom, 3))));
    }

    /// A gimbal in `seq` holding the rotation `q` (for scenes that show it beside another view).
    pub(crate) fn posed(seq: EulerSeq, q: DQuat) -> Self {
        Self { seq, angles_deg: math::euler_from_quat_deg(seq, q).angles, ..Self::default() }
    }

    fn angles_rad(&self) -> [f64; 3] {
        math::to_radians3(self.angles_deg)
    }

    fn rotation(&self) -> DQuat {
        math::quat_from_euler(self.seq, self.angles_rad())
    }

    /// Written angle index that gimbal ring `ring` (0 = outer) turns.
    fn angle_index(&self, ring: usize) -> usize {
        if self.seq.is_intrinsic() { ring } else { 2 - ring }
    }

    fn rings(&self) -> [Ring; 3] {
        let (axes, _) = math::gimbal_axes_angles(self.seq, self.angles_rad());
        let frames = math::gimbal_frames(self.seq, self.angles_rad());
        let proper = self.seq.is_proper();
        [0, 1, 2].map(|i| {
            let parent = if i == 0 { DQuat::IDENTITY } else { frames[i - 1] };
            // Each ring's plane holds its own pivot axis and its child's, so the pins meet;
            // the inner ring is set across its parent so the three read as a gimbal at rest.
            let local_normal = match i {
                0 | 1 => unit(axes[i]).cross(unit(axes[i + 1])),
                _ if proper => unit(axes[1]),
                _ => unit(axes[2]).cross(unit(axes[0])),
            };
            Ring {
                angle_index: self.angle_index(i),
                axis: axes[i],
                world_axis: parent * unit(axes[i]),
                frame: frames[i],
                normal: frames[i] * local_normal,
                radius: RADII[i],
            }
        })
    }

    /// How many independent ways of turning remain: 1 = all three, 0 = locked.
    fn freedom(&self) -> f64 {
        math::gimbal_freedom(self.seq, self.angles_rad())
    }

    fn set_angle(&mut self, index: usize, deg: f64) {
        if !deg.is_finite() {
            return;
        }
        let range = self.range(index);
        let wrapped = if index == 1 { deg } else { math::wrap_angle(deg.to_radians()).to_degrees() };
        self.angles_deg[index] = wrapped.clamp(*range.start(), *range.end());
    }

    fn range(&self, index: usize) -> std::ops::RangeInclusive<f64> {
        if index == 1 { if self.seq.is_tait_bryan() { -90.0..=90.0 } else { 0.0..=180.0 } } else { -180.0..=180.0 }
    }

    /// The singular middle angle the demonstration uses (degrees).
    fn lock_angle(&self) -> f64 {
        if self.seq.is_tait_bryan() { 90.0 } else { 0.0 }
    }

    /// At lock, turning the third ring by +δ equals turning the first by `sign`·δ.
    fn lock_sign(&self) -> f64 {
        let a = self.angles_rad();
        let d = 0.3;
        let third = math::quat_from_euler(self.seq, [a[0], a[1], a[2] + d]);
        let plus = math::quat_from_euler(self.seq, [a[0] + d, a[1], a[2]]);
        if third.dot(plus).abs() > 1.0 - 1e-9 { 1.0 } else { -1.0 }
    }

    fn ring_samples(ring: &Ring, n: usize) -> impl Iterator<Item = DVec3> + '_ {
        let u = ring.normal.any_orthonormal_vector();
        let v = ring.normal.cross(u);
        (0..n).map(move |k| {
            let t = k as f64 / n as f64 * std::f64::consts::TAU;
            (u * t.cos() + v * t.sin()) * ring.radius
        })
    }

    /// The ring whose projected circle passes within 14 points of `p` (relative to the view).
    fn hit_ring(&self, p: DVec2, camera: &crate::render::Camera, size: DVec2) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for (i, ring) in self.rings().iter().enumerate() {
            for w in Self::ring_samples(ring, 96) {
                if let Some(s) = camera.project(w, size) {
                    let d = s.distance(p);
                    if d < 14.0 && best.is_none_or(|(_, bd)| d < bd) {
                        best = Some((i, d));
                    }
                }
            }
        }
        best.map(|(i, _)| i)
    }

    /// Turns ring `i` by the pointer motion `delta` (points) along the ring's screen tangent
    /// at the sample nearest the pointer `p`.
    fn drag_ring(&mut self, i: usize, p: DVec2, delta: DVec2, camera: &crate::render::Camera, size: DVec2) {
        let rings = self.rings();
        let ring = &rings[i];
        let nearest = Self::ring_samples(ring, 96)
            .filter_map(|w| camera.project(w, size).map(|s| (w, s.distance(p))))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((w, _)) = nearest else { return };
        let eps = 0.01;
        let (Some(s0), Some(s1)) = (camera.project(w, size), camera.project(w + ring.world_axis.cross(w) * eps, size))
        else {
            return;
        };
        let tangent = (s1 - s0) / eps; // points per radian
        let len2 = tangent.length_squared().max(400.0);
        let d_theta = delta.dot(tangent) / len2;
        let idx = ring.angle_index;
        self.set_angle(idx, self.angles_deg[idx] + d_theta.to_degrees());
    }

    pub(crate) fn draw_gimbal(&self, d: &mut DrawData, view_labels: &mut Vec<(DVec3, String, Color)>, theme: &Theme) {
        let rings = self.rings();
        let freedom = self.freedom();
        let lock_mix = ((NEAR_LOCK - freedom) / NEAR_LOCK).clamp(0.0, 1.0) as f32;
        let names = ["x", "y", "z"];
        // Fixed posts holding the outer ring's pivot.
        let post = theme.faint();
        for s in [-1.0, 1.0] {
            let a = rings[0].world_axis * s;
            d.arrow(a * RADII[0], a * (RADII[0] + 0.32), 0.035, post);
            d.sphere(a * (RADII[0] + 0.32), 0.07, post);
        }
        for (i, ring) in rings.iter().enumerate() {
            let base = theme.axis(ring.axis);
            // Outer and inner rings turn warning-coloured as their axes align.
            let color = if i != 1 { base.lerp(theme.warning(), lock_mix) } else { base };
            d.ring(DVec3::ZERO, ring.normal, ring.radius, color);
            if i != 1 && lock_mix > 0.0 {
                // Colour is not the only cue: as they align, the two rings keep a dashed band of
                // their own axis colour, so the warning-pink pair can still be told apart.
                let dash = if i == 0 { 0.16 } else { 0.07 };
                d.circle(DVec3::ZERO, ring.normal, ring.radius, 128, Stroke::new(base, 2.5).dashed(dash).on_top());
            }
            // Pivot pins to the parent (or the posts).
            let parent_r = if i == 0 { RADII[0] + 0.02 } else { RADII[i - 1] };
            for s in [-1.0, 1.0] {
                let a = ring.world_axis * s;
                d.arrow(a * (ring.radius - 0.03), a * (parent_r + 0.001), 0.022, theme.accent());
            }
            let label_dir = ring.normal.cross(ring.world_axis).normalize_or(DVec3::Y);
            let idx = ring.angle_index;
            view_labels.push((
                label_dir * ring.radius * 1.02,
                format!("θ{} {} = {}°", idx + 1, names[ring.axis], fmt_num(self.angles_deg[idx], 1)),
                base,
            ));
        }
        // The outer and inner turning axes, which coincide at lock.
        for (ring, s) in [(&rings[0], 2.05), (&rings[2], 1.25)] {
            let c = theme.axis(ring.axis).lerp(theme.warning(), lock_mix);
            d.line(-ring.world_axis * s, ring.world_axis * s, Stroke::new(c.with_alpha(0.85), 2.0).dashed(0.12));
        }
        d.airplane(rings[2].frame, 0.42, theme.foreground(), theme.accent());
    }
}

impl Scene for Gimbal {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    /// Presenter steps: free → middle 60° → 85° → lock → the lock demonstration.
    fn step(&mut self, delta: i32) -> bool {
        let lock = self.lock_angle();
        // Presets as distances of the middle angle from its singular value.
        let presets: [(f64, bool); 5] = [(50.0, false), (30.0, false), (5.0, false), (0.0, false), (0.0, true)];
        let dist = (self.angles_deg[1] - lock).abs();
        let current =
            presets.iter().rposition(|(d, demo)| dist <= d + 1e-9 && (*demo == self.demo || !demo)).unwrap_or(0);
        let next = current as i64 + i64::from(delta);
        if next < 0 || next >= presets.len() as i64 {
            return false;
        }
        let (d, demo) = presets[next as usize];
        let sign = if self.seq.is_tait_bryan() { -1.0 } else { 1.0 };
        self.angles_deg[1] = lock + sign * d;
        self.demo = demo;
        true
    }

    fn describe(&self) -> String {
        let a = self.angles_deg;
        let f = self.freedom();
        format!(
            "Gimbal in sequence {}: angles {}°, {}°, {}°. Freedom {}{}. Rotation {}.",
            self.seq.name(),
            fmt_num(a[0], 1),
            fmt_num(a[1], 1),
            fmt_num(a[2], 1),
            fmt_num(f, 2),
            if f < LOCKED { ": gimbal lock, one degree of freedom lost" } else { "" },
            super::describe_rotation(self.rotation())
        )
    }

    fn essentials(&mut self, ui: &mut Ui, theme: &Theme) {
        // The lock meter is already in the view; the embed adds the three angles (and, in the
        // lock demonstration, its δ, without which the two ghosts cannot move).
        self.angle_sliders(ui, theme);
        if self.demo {
            slider(ui, &mut self.demo_delta_deg, -90.0..=90.0, false, |s| s.text("δ").suffix("°"));
        }
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        ui.heading("Euler sequence");
        egui::ComboBox::from_id_salt("gimbal seq")
            .selected_text(format!(
                "{} ({})",
                self.seq.name(),
                if self.seq.is_intrinsic() { "intrinsic" } else { "extrinsic" }
            ))
            .show_ui(ui, |ui| {
                for seq in EulerSeq::ALL {
                    let kind = if seq.is_intrinsic() { "intrinsic, moving axes" } else { "extrinsic, fixed axes" };
                    if ui.selectable_label(self.seq == seq, format!("{}  {kind}", seq.name())).clicked()
                        && seq != self.seq
                    {
                        let q = self.rotation();
                        self.seq = seq;
                        self.angles_deg = math::euler_from_quat_deg(seq, q).angles;
                    }
                }
            });
        if self.seq.is_extrinsic() {
            ui.label(
                RichText::new(format!(
                    "A gimbal realises the intrinsic form: extrinsic {} (a, b, c) is built as intrinsic {} (c, b, a), so the outer ring turns the last angle.",
                    self.seq.name(),
                    self.seq.to_dual().name()
                ))
                .small(),
            );
        }
        ui.add_space(6.0);
        self.angle_sliders(ui, theme);

        ui.separator();
        let freedom = self.freedom();
        ui.label(RichText::new("Freedom left").strong());
        self.freedom_bar(ui);
        ui.label(
            RichText::new(
                "How freely the three rings can still turn the object: 1 when their axes are perpendicular \
                 (a small turn any way is a small change of angles), 0 when two rings line up and one way \
                 of turning is lost. (σmin: the smallest singular value of the map from angle rates to \
                 angular velocity.)",
            )
            .small(),
        );
        if freedom < LOCKED {
            ui.label(RichText::new("GIMBAL LOCK: one degree of freedom is lost").color(warn).strong());
        } else if freedom < NEAR_LOCK {
            ui.label(RichText::new("Near gimbal lock").color(warn));
        }

        ui.separator();
        if ui
            .button("Demonstrate gimbal lock")
            .on_hover_text(
                "Set the middle angle to its singular value and compare turning the first and the third ring",
            )
            .clicked()
        {
            self.demo = true;
            self.angles_deg[1] = self.lock_angle();
            // The demonstration moves at once: the two ghosts turn together.
            self.playing = true;
            self.play_started = None;
        }
        if self.demo {
            let sign = self.lock_sign();
            let s = if sign > 0.0 { "+" } else { "−" };
            slider(ui, &mut self.demo_delta_deg, -90.0..=90.0, false, |s| s.text("δ").suffix("°"));
            ui.label(format!("Ghosts, labelled in the view: orange \"θ3 + δ\", sky blue \"θ1 {s} δ\"."));
            let a = self.angles_rad();
            let dl = self.demo_delta_deg.to_radians();
            let q3 = math::quat_from_euler(self.seq, [a[0], a[1], a[2] + dl]);
            let q1 = math::quat_from_euler(self.seq, [a[0] + sign * dl, a[1], a[2]]);
            let apart = math::quat_angle_between(q3, q1).to_degrees();
            ui.label(RichText::new(format!("angle between them: {}°", fmt_num(apart, 4))).monospace());
            if freedom < LOCKED {
                ui.label(format!("At lock, turning the third ring by δ is the same as turning the first by {s}δ (the slide: \"if Rot y = 90°, Rot z == −Rot x\" for x, y, z)."));
            } else {
                ui.label(RichText::new("Not at lock now: the two differ.").color(warn));
            }
            ui.horizontal(|ui| {
                if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                    self.playing = !self.playing;
                    self.play_started = None;
                }
                if ui.button("End demonstration").clicked() {
                    self.demo = false;
                    self.playing = false;
                }
            });
        }

        ui.separator();
        ui.heading("The same rotation, every way");
        representation_readout(ui, self.rotation(), self.seq, warn);
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        let (pressed, down, pos, delta) = ui.input(|i| {
            (i.pointer.primary_pressed(), i.pointer.primary_down(), i.pointer.interact_pos(), i.pointer.delta())
        });
        let rel = |p: Pos2| DVec2::new(f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y));
        if cx.orbit == Orbit::Interactive
            && pressed
            && let Some(p) = pos.filter(|p| rect.contains(*p))
        {
            self.dragging = self.hit_ring(rel(p), cx.camera, size);
        }
        if !down {
            self.dragging = None;
        }
        if let (Some(i), Some(p)) = (self.dragging, pos) {
            self.drag_ring(i, rel(p), DVec2::new(f64::from(delta.x), f64::from(delta.y)), cx.camera, size);
        }
        if self.playing {
            let start = *self.play_started.get_or_insert(cx.time);
            self.demo_delta_deg = 60.0 * ((cx.time - start) * 0.8).sin();
        }
        let orbit = if self.dragging.is_some() { Orbit::Fixed } else { cx.orbit };
        let mut view = View::begin(ui, egui::Id::unique("gimbal view"), rect, cx.camera, orbit, &theme);
        let mut labels = Vec::new();
        self.draw_gimbal(&mut view.draw, &mut labels, &theme);
        if self.demo {
            let a = self.angles_rad();
            let dl = self.demo_delta_deg.to_radians();
            let sign = self.lock_sign();
            let q3 = math::quat_from_euler(self.seq, [a[0], a[1], a[2] + dl]);
            let q1 = math::quat_from_euler(self.seq, [a[0] + sign * dl, a[1], a[2]]);
            view.draw.airplane(q3, 0.42, theme.key_start().with_alpha(0.45), theme.key_start().with_alpha(0.45));
            view.draw.airplane(q1, 0.4, theme.key_end().with_alpha(0.45), theme.key_end().with_alpha(0.45));
            // Each ghost named at its nose, so colour is not the only cue.
            let s = if sign > 0.0 { "+" } else { "−" };
            let nose = DVec3::new(0.5, 0.0, 0.0);
            labels.push((math::quat_rotate_vector(q3, nose), "θ3 + δ".to_owned(), theme.key_start()));
            labels.push((math::quat_rotate_vector(q1, nose), format!("θ1 {s} δ"), theme.key_end()));
        }
        for (at, text, color) in labels {
            view.label_offset(at, text, color, Vec2::new(6.0, -6.0), Align2::LEFT_BOTTOM);
        }
        let freedom = self.freedom();
        view.finish(ui);
        // Freedom meter and lock label over the view: on screen in embed mode and renders.
        let painter = ui.painter_at(rect);
        let origin = rect.left_bottom() + Vec2::new(12.0, -16.0);
        let bar = egui::Rect::from_min_size(origin - Vec2::new(0.0, 10.0), Vec2::new(140.0, 10.0));
        painter.rect_filled(bar, 3.0, theme.halo());
        let fill = to_egui(if freedom < NEAR_LOCK { theme.warning() } else { theme.foreground() });
        painter.rect_filled(
            egui::Rect::from_min_size(bar.min, Vec2::new(140.0 * freedom.clamp(0.0, 1.0) as f32, 10.0)),
            3.0,
            fill,
        );
        painter.rect_stroke(bar, 3.0, egui::Stroke::new(1.0, theme.text()), egui::StrokeKind::Outside);
        let text = if freedom < LOCKED {
            // In words too: which two turns have become the same.
            let rings = self.rings();
            let names = ["x", "y", "z"];
            let sign = if self.lock_sign() > 0.0 { "" } else { "−" };
            format!("GIMBAL LOCK: {} ≡ {sign}{}", names[rings[2].axis], names[rings[0].axis])
        } else {
            format!("freedom to turn {} (1 any way, 0 locked)", fmt_num(freedom, 2))
        };
        let color = if freedom < NEAR_LOCK { theme.ink(theme.warning()) } else { theme.text() };
        painter.text(
            bar.left_top() - Vec2::new(0.0, 4.0),
            Align2::LEFT_BOTTOM,
            text,
            egui::FontId::proportional(15.0),
            color,
        );
        painter.text(
            rect.right_top() + Vec2::new(-10.0, 8.0),
            Align2::RIGHT_TOP,
            {
                let a = self.angles_deg.map(|x| fmt_num(x, 1));
                format!("Euler {} ({}°, {}°, {}°)", self.seq.name(), a[0], a[1], a[2])
            },
            egui::FontId::monospace(14.0),
            theme.text(),
        );
    }

    fn is_animating(&self) -> bool {
        self.playing || self.dragging.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Camera;
    use crate::scenes::testing;

    fn scene(state: &str) -> Gimbal {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn dragging_a_ring_changes_exactly_its_angle() {
        for ring in 0..3 {
            let mut g = scene("seq=XYZ&rot=euler:XYZ:20,30,40");
            let before = g.angles_deg;
            let ctx = egui::Context::default();
            let mut camera = Camera::default();
            let size = DVec2::new(800.0, 600.0);
            // A point on this ring's circle, on screen, where no other ring is closer.
            let rings = g.rings();
            let target = Gimbal::ring_samples(&rings[ring], 96)
                .filter_map(|w| camera.project(w, size))
                .find(|s| g.hit_ring(*s, &camera, size) == Some(ring))
                .expect("a grabbable point on the ring");
            let p0 = Pos2::new(target.x as f32, target.y as f32);
            testing::drag(&ctx, &mut g, &mut camera, p0, Vec2::new(6.0, 5.0), 6);
            let idx = g.angle_index(ring);
            for (i, (now, was)) in g.angles_deg.iter().zip(before).enumerate() {
                let changed = (now - was).abs() > 1e-9;
                assert_eq!(changed, i == idx, "ring {ring}: angle {i} {was} → {now}");
            }
            assert_eq!(camera, Camera::default(), "a ring drag must not orbit the camera");
        }
    }

    #[test]
    fn state_round_trips() {
        let g = scene("seq=zxz&rot=euler:zxz:10,20,30&demo=1");
        let mut s = HashState::new();
        g.write_state(&mut s);
        let g2 = scene(&s.to_hash_string());
        assert_eq!(g.seq, g2.seq);
        assert_eq!(g.demo, g2.demo);
        for i in 0..3 {
            assert!((g.angles_deg[i] - g2.angles_deg[i]).abs() < 1e-9);
        }
    }

    #[test]
    fn locked_state_keeps_typed_angles_and_reports_lock() {
        let g = scene("seq=XYZ&rot=euler:XYZ:30,90,10");
        for (a, b) in g.angles_deg.iter().zip([30.0, 90.0, 10.0]) {
            assert!((a - b).abs() < 1e-9, "{:?}", g.angles_deg);
        }
        assert!(g.freedom() < LOCKED);
        // At lock, third + δ equals first ± δ, with the sign the panel reports.
        let a = g.angles_rad();
        let s = g.lock_sign();
        let q3 = math::quat_from_euler(g.seq, [a[0], a[1], a[2] + 0.4]);
        let q1 = math::quat_from_euler(g.seq, [a[0] + s * 0.4, a[1], a[2]]);
        assert!(math::quat_angle_between(q3, q1) < 1e-9);
    }

    #[test]
    fn lecture_slide_sign_for_extrinsic_xyz() {
        // "If Rot y = 90°, Rot z == −Rot x" for the lecture's Rz Ry Rx (extrinsic xyz).
        let g = scene("seq=xyz&rot=euler:xyz:30,90,10");
        assert_eq!(g.lock_sign(), -1.0);
    }

    #[test]
    fn bad_values_fall_back_with_notes() {
        let mut g = Gimbal::default();
        let notes = testing::read(&mut g, "seq=xxy&rot=euler:xyz:nan,0,0&demo=2");
        assert_eq!(notes.len(), 3, "{notes:?}");
        assert_eq!(g.angles_deg, DEFAULT_ANGLES);
    }
}
