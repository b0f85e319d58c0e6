//! A gimbal of three rings realising an Euler sequence: its mechanics (which ring turns which
//! angle, how free it still is, how a pointer drag turns a ring) and its drawing. The gimbal
//! scene is about it; other scenes show one beside their own views.

use crate::math::{self, EulerSeq};
use crate::render::{Camera, Color, DrawData, draw::Stroke};
use crate::ui::Theme;
use crate::ui::widgets::fmt_num;
use glam::{DQuat, DVec2, DVec3};

/// Ring centre-line radii, outer to inner (world units).
const RADII: [f64; 3] = [1.6, 1.33, 1.06];
/// Below this freedom (smallest singular value) the rings start to highlight.
pub const NEAR_LOCK: f64 = 0.25;
/// Below this the gimbal is called locked.
pub const LOCKED: f64 = 0.02;
fn unit(i: usize) -> DVec3 {
    DVec3::AXES[i.min(2)]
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

/// Three rings set to `angles_deg` (degrees, in the order `seq` is written): ring 0 is the
/// outer one, the object rides in ring 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalRig {
    pub seq: EulerSeq,
    /// Angles in degrees, in the order the sequence is written.
    pub angles_deg: [f64; 3],
}

impl GimbalRig {
    /// A gimbal in `seq` holding the rotation `q` (for scenes that show it beside another view).
    pub fn posed(seq: EulerSeq, q: DQuat) -> Self {
        Self { seq, angles_deg: math::euler_from_quat_deg(seq, q).angles }
    }

    pub fn angles_rad(&self) -> [f64; 3] {
        math::to_radians3(self.angles_deg)
    }

    pub fn rotation(&self) -> DQuat {
        math::quat_from_euler(self.seq, self.angles_rad())
    }

    /// Written angle index that gimbal ring `ring` (0 = outer) turns.
    pub fn angle_index(&self, ring: usize) -> usize {
        if self.seq.is_intrinsic() { ring } else { 2 - ring }
    }

    /// The axis (0 = x) each ring turns about, outer to inner.
    pub fn ring_axes(&self) -> [usize; 3] {
        self.rings().map(|r| r.axis)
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
    pub fn freedom(&self) -> f64 {
        math::gimbal_freedom(self.seq, self.angles_rad())
    }

    pub fn set_angle(&mut self, index: usize, deg: f64) {
        if !deg.is_finite() {
            return;
        }
        let range = self.range(index);
        let wrapped = if index == 1 { deg } else { math::wrap_angle(deg.to_radians()).to_degrees() };
        self.angles_deg[index] = wrapped.clamp(*range.start(), *range.end());
    }

    pub fn range(&self, index: usize) -> std::ops::RangeInclusive<f64> {
        if index == 1 { if self.seq.is_tait_bryan() { -90.0..=90.0 } else { 0.0..=180.0 } } else { -180.0..=180.0 }
    }

    /// The singular middle angle the demonstration uses (degrees).
    pub fn lock_angle(&self) -> f64 {
        if self.seq.is_tait_bryan() { 90.0 } else { 0.0 }
    }

    /// At lock, turning the third ring by +δ equals turning the first by `sign`·δ.
    pub fn lock_sign(&self) -> f64 {
        let a = self.angles_rad();
        let d = 0.3;
        let third = math::quat_from_euler(self.seq, [a[0], a[1], a[2] + d]);
        let plus = math::quat_from_euler(self.seq, [a[0] + d, a[1], a[2]]);
        if third.dot(plus).abs() > 1.0 - 1e-9 { 1.0 } else { -1.0 }
    }

    /// `n` world points around ring `ring` (0 = outer), evenly spaced.
    pub fn ring_points(&self, ring: usize, n: usize) -> impl Iterator<Item = DVec3> + use<> {
        Self::ring_samples(&self.rings()[ring.min(2)], n)
    }

    fn ring_samples(ring: &Ring, n: usize) -> impl Iterator<Item = DVec3> + use<> {
        let (u, radius) = (ring.normal.any_orthonormal_vector(), ring.radius);
        let v = ring.normal.cross(u);
        (0..n).map(move |k| {
            let t = k as f64 / n as f64 * std::f64::consts::TAU;
            (u * t.cos() + v * t.sin()) * radius
        })
    }

    /// The ring whose projected circle passes within 14 points of `p` (relative to the view).
    pub fn hit_ring(&self, p: DVec2, camera: &Camera, size: DVec2) -> Option<usize> {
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
    pub fn drag_ring(&mut self, i: usize, p: DVec2, delta: DVec2, camera: &Camera, size: DVec2) {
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

    pub fn draw(&self, d: &mut DrawData, view_labels: &mut Vec<(DVec3, String, Color)>, theme: &Theme) {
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
