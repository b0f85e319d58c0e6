//! The picture of S³ (unit quaternions) in a 3-D view, shared by the scenes that show it: a
//! projection with a pole and a stereographic↔orthographic blend, curves split where they leave
//! for infinity, shells of equal rotation angle and Hopf fibres. Pure drawing on `DrawData`; the
//! math is `math::s3`. A scene describes its slide's picture as data (`S3Scene`: points, arcs,
//! shells, fibres, labels) and [`S3Scene::draw`] draws it; `input` holds the presses and drags
//! every S³ view shares.

mod fibres;
mod input;
mod scene;

pub use fibres::{FibreCache, fibre_labels};
pub use input::{GRAB_RADIUS, pressed_in, primary_down, turn_in_4d_toggle, turns_in_4d};
pub use scene::{S3Dot, S3Scene, Spot, draw_reference};

use crate::math::{self, S3Projection};
use crate::render::draw::Stroke;
use crate::render::{Camera, DrawData};
use crate::ui::Theme;
use crate::ui::viewport::ViewLabel;
use glam::{DQuat, DVec2, DVec3};

/// Projected points farther out than this are cut from curves (they head for infinity).
const FAR: f64 = 6.0;

/// Samples per drawn great circle.
pub const CIRCLE_SAMPLES: usize = 160;

/// How S³ is put into 3-D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct S3Picture {
    /// 0: stereographic from `−pole`; 1: orthographic (drop `w` after re-centring); in between
    /// while animating from one to the other.
    pub ortho: f64,
    /// The rotation drawn at the centre.
    pub pole: DQuat,
}

impl Default for S3Picture {
    fn default() -> Self {
        Self { ortho: 0.0, pole: DQuat::IDENTITY }
    }
}

/// Labels to place after drawing (the view places them, [`crate::ui::View::place`]).
pub type Labels = Vec<ViewLabel>;

impl S3Picture {
    /// Where unit `q` is drawn; `None` at infinity.
    pub fn project(&self, q: DQuat) -> Option<DVec3> {
        math::blended_from_s3(math::s3_from_pole(self.pole, q), self.ortho)
    }

    /// The projected polyline runs of a curve on S³, split where it leaves the drawn region
    /// (to infinity or far out).
    pub fn runs(&self, points: impl IntoIterator<Item = DQuat>) -> Vec<Vec<DVec3>> {
        let mut runs = vec![Vec::new()];
        for q in points {
            match self.project(q).filter(|p| p.length() < FAR) {
                Some(p) => {
                    if let Some(r) = runs.last_mut() {
                        r.push(p);
                    }
                }
                None => runs.push(Vec::new()),
            }
        }
        runs.retain(|r| r.len() > 1);
        runs
    }

    /// Draws a curve on S³ (see [`Self::runs`]).
    pub fn curve(&self, d: &mut DrawData, points: impl IntoIterator<Item = DQuat>, stroke: Stroke) {
        for run in self.runs(points) {
            d.polyline(&run, stroke);
        }
    }

    /// The radius at which rotations by `angle` (radians, from the pole) are drawn: the shells
    /// are spheres about the centre in every blend (`sin(θ/2) / (1 + (1 − ortho) cos(θ/2))`).
    pub fn shell_radius(&self, angle: f64) -> f64 {
        let h = angle * 0.5;
        h.sin() / (1.0 + (1.0 - self.ortho.clamp(0.0, 1.0)) * h.cos())
    }

    /// Faint spheres of equal rotation angle from the pole (degrees in `angles`), labelled along
    /// one diagonal so the labels stay apart.
    pub fn shells(&self, d: &mut DrawData, labels: &mut Labels, theme: &Theme, angles: &[f64]) {
        let dir = DVec3::new(1.0, -0.55, 1.0).normalize();
        for &deg in angles {
            let r = self.shell_radius(deg.to_radians());
            let strong = (deg - 180.0).abs() < 1e-9;
            d.sphere(DVec3::ZERO, r, theme.faint().with_alpha(if strong { 0.08 } else { 0.05 })).rim =
                if strong { 0.35 } else { 0.22 };
            d.circle(
                DVec3::ZERO,
                DVec3::Y,
                r,
                96,
                Stroke::new(theme.faint(), if strong { 1.5 } else { 1.0 }).dashed(0.05),
            );
            labels.push(ViewLabel::reference(dir * r, format!("{deg:.0}°"), theme.faint()));
        }
    }

    /// The picture of one projection, fully stereographic or orthographic, pole at 1.
    pub fn of(proj: S3Projection) -> Self {
        Self { ortho: if proj == S3Projection::Ortho { 1.0 } else { 0.0 }, pole: DQuat::IDENTITY }
    }

    /// The unit quaternion whose point is `q`'s moved by the screen drag `delta` (points) in the
    /// view plane through it, seen by `camera` over a view of `size` (points); orthographically
    /// on `q`'s own sheet, and mid-blend by the nearer end's rule. `None` where it cannot move.
    pub fn dragged(&self, camera: &Camera, size: DVec2, q: DQuat, delta: egui::Vec2) -> Option<DQuat> {
        let p = self.project(q)?;
        let right = camera.world_from_camera * DVec3::X;
        let up = camera.world_from_camera * DVec3::Y;
        // Points per world unit at the point's depth, measured through the camera itself.
        let (a, b) = (camera.project(p, size)?, camera.project(p + right * 1e-3, size)?);
        let per_unit = (b - a).length() / 1e-3;
        if !(per_unit.is_finite() && per_unit > 1e-9) {
            return None;
        }
        let moved = p + (right * f64::from(delta.x) - up * f64::from(delta.y)) / per_unit;
        let proj = if self.ortho < 0.5 { S3Projection::Stereo } else { S3Projection::Ortho };
        let seen = math::unproject_s3(proj, moved, math::s3_from_pole(self.pole, q))?;
        math::quat_normalize(self.pole * seen)
    }

    /// Where `q` is on screen in a view over `rect` seen by `camera`.
    pub fn screen(&self, camera: &Camera, rect: egui::Rect, q: DQuat) -> Option<egui::Pos2> {
        let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        let s = camera.project(self.project(q)?, size)?;
        Some(rect.min + egui::vec2(s.x as f32, s.y as f32))
    }

    /// The index of the point of `points` drawn nearest to `at`, if within `radius` (points).
    pub fn pick(
        &self,
        camera: &Camera,
        rect: egui::Rect,
        at: egui::Pos2,
        points: &[DQuat],
        radius: f32,
    ) -> Option<usize> {
        points
            .iter()
            .enumerate()
            .filter_map(|(i, q)| Some((i, self.screen(camera, rect, *q)?.distance(at))))
            .filter(|(_, d)| *d <= radius)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }

    /// The picture turned in 4-D by a screen drag `delta` (points): the pole moves so that what
    /// was at the centre follows the pointer (right multiplication of the pole, a rotation of
    /// S³ that moves every point), 0.6° per point.
    pub fn turned_by_drag(&self, camera: &Camera, delta: egui::Vec2) -> DQuat {
        let right = camera.world_from_camera * DVec3::X;
        let up = camera.world_from_camera * DVec3::Y;
        let d = right * f64::from(delta.x) - up * f64::from(delta.y);
        let angle = d.length() * 0.6f64.to_radians() * 0.5;
        match math::quat_exp_axis(-d, angle) {
            Some(r) => math::quat_normalize(self.pole * r).unwrap_or(self.pole),
            None => self.pole,
        }
    }

    /// The great circle through `a` and `b` (the short arc is slerp's), as `(short, long)` runs:
    /// the short arc from `a` to `b` and the rest of the circle through `−a` and `−b`.
    pub fn great_circle(&self, a: DQuat, b: DQuat) -> (Vec<Vec<DVec3>>, Vec<Vec<DVec3>>) {
        let (short, long) = great_circle_points(a, b);
        (self.runs(short), self.runs(long))
    }
}

/// The points of the great circle through `a` and `b`, as `(short, long)`: the short arc from
/// `a` to `b` ([`CIRCLE_SAMPLES`] / 4 steps) and the rest of the circle ([`CIRCLE_SAMPLES`]).
pub fn great_circle_points(a: DQuat, b: DQuat) -> (Vec<DQuat>, Vec<DQuat>) {
    let omega = a.dot(b).clamp(-1.0, 1.0).acos();
    let n = CIRCLE_SAMPLES;
    let at = |phi: f64| math::great_circle_point(a, b, phi);
    let short = (0..=n / 4).filter_map(|k| at(omega * k as f64 / (n / 4) as f64)).collect();
    let rest = std::f64::consts::TAU - omega;
    let long = (0..=n).filter_map(|k| at(omega + rest * k as f64 / n as f64)).collect();
    (short, long)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shells_are_drawn_where_their_rotations_project() {
        for ortho in [0.0, 0.4, 1.0] {
            let pic = S3Picture { ortho, pole: DQuat::from_rotation_x(0.7) };
            for deg in [45.0f64, 90.0, 135.0, 180.0] {
                let q = pic.pole * DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 2.0) / 3.0, deg.to_radians());
                let p = pic.project(q).expect("finite");
                assert!((p.length() - pic.shell_radius(deg.to_radians())).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn curves_split_at_infinity() {
        let pic = S3Picture::default();
        // The circle through 1 and i passes −1: stereographically, a line out to infinity and back.
        let pts = (0..=100).filter_map(|k| {
            math::great_circle_point(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), k as f64 * 0.0628)
        });
        let runs = pic.runs(pts);
        assert_eq!(runs.len(), 2, "one run out, one back");
        assert!(runs.iter().flatten().all(|p| p.length() < FAR && p.y == 0.0 && p.z == 0.0));
        let (short, long) = pic.great_circle(DQuat::IDENTITY, DQuat::from_rotation_z(1.0));
        assert_eq!(short.len(), 1);
        assert!(!long.is_empty());
    }
}
