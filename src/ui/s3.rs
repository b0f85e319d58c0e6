//! The picture of S³ (unit quaternions) in a 3-D view, shared by the scenes that show it: a
//! projection with a pole and a stereographic↔orthographic blend, curves split where they leave
//! for infinity, shells of equal rotation angle and Hopf fibres. Pure drawing on `DrawData`; the
//! math is `math::s3`.

use crate::math::{self, S3Projection, S3Side};
use crate::render::draw::Stroke;
use crate::render::{Camera, Color, DrawData};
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
        let omega = a.dot(b).clamp(-1.0, 1.0).acos();
        let n = CIRCLE_SAMPLES;
        let at = |phi: f64| math::great_circle_point(a, b, phi);
        let short = self.runs((0..=n / 4).filter_map(|k| at(omega * k as f64 / (n / 4) as f64)));
        let rest = std::f64::consts::TAU - omega;
        let long = self.runs((0..=n).filter_map(|k| at(omega + rest * k as f64 / n as f64)));
        (short, long)
    }
}

/// The labels of the `n` fibres drawn for `axis`, with their colours: on one to three circles
/// of latitude in the half of the base sphere opposite `axis`, so the fibres form nested tori
/// (the fibres over one latitude circle fill a torus). The fibre over `axis` itself runs through
/// 1 and −1, a line to infinity; those near `−axis` stay near the 180° shell, so this half keeps
/// the picture in view. Hue from the longitude, lighter on the outer rings.
pub fn fibre_labels(n: usize, axis: DVec3, theme: &Theme) -> Vec<(DVec3, Color)> {
    let to_axis = math::quat_from_arc(DVec3::Z, axis).unwrap_or(DQuat::IDENTITY);
    let rings = n.div_ceil(8).max(1);
    let mut out = Vec::with_capacity(n);
    for ring in 0..rings {
        let count = n / rings + usize::from(ring < n % rings);
        let z = -0.3 - 0.55 * ring as f64 / (rings as f64 - 1.0).max(1.0);
        let r = (1.0 - z * z).sqrt();
        for k in 0..count {
            let lon = (k as f64 + 0.5 * ring as f64) / count as f64 * std::f64::consts::TAU;
            let b = DVec3::new(r * lon.cos(), r * lon.sin(), z);
            let light = if theme.dark { 0.66 - 0.06 * ring as f64 } else { 0.44 - 0.05 * ring as f64 };
            let color = Color::from_srgb(hsl_to_srgb(lon.to_degrees().rem_euclid(360.0), 0.72, light));
            out.push((math::quat_rotate_vector(to_axis, b), color));
        }
    }
    out
}

/// HSL (hue in degrees, saturation and lightness in `[0, 1]`) to sRGB bytes.
fn hsl_to_srgb(hue: f64, s: f64, l: f64) -> [u8; 3] {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let h = hue / 60.0;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    [r, g, b].map(|v| ((v + m).clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// What a set of drawn fibres depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FibreKey {
    picture: S3Picture,
    n: usize,
    side: S3Side,
    axis: DVec3,
    dark: bool,
}

/// Hopf fibres projected once and redrawn from the cache until what they depend on changes
/// (the projection, the pole, their number, family, axis or the theme): 24 fibres are ~4000
/// projected points, and an animation that moves points along them leaves them as they are.
#[derive(Default)]
pub struct FibreCache {
    key: Option<FibreKey>,
    labels: Vec<(DVec3, Color)>,
    runs: Vec<(Vec<Vec<DVec3>>, Color)>,
    /// How many times the fibres were projected (for tests).
    builds: usize,
}

impl FibreCache {
    /// Draws `n` Hopf fibres of `side`'s family for `axis`, one over each of [`fibre_labels`],
    /// each a coloured great circle (its colour as its label's dot on the base sphere). Returns
    /// the labels and colours.
    pub fn draw(
        &mut self,
        pic: &S3Picture,
        d: &mut DrawData,
        theme: &Theme,
        n: usize,
        side: S3Side,
        axis: DVec3,
    ) -> &[(DVec3, Color)] {
        let key = FibreKey { picture: *pic, n, side, axis, dark: theme.dark };
        if self.key != Some(key) {
            self.labels = fibre_labels(n, axis, theme);
            self.runs = self
                .labels
                .iter()
                .filter_map(|(base, color)| {
                    let seed = math::s3_fibre_seed(side, axis, *base)?;
                    let pts = (0..=CIRCLE_SAMPLES).filter_map(|k| {
                        math::s3_fibre_point(side, axis, seed, k as f64 / CIRCLE_SAMPLES as f64 * std::f64::consts::TAU)
                    });
                    Some((pic.runs(pts), *color))
                })
                .collect();
            self.key = Some(key);
            self.builds += 1;
        }
        for (runs, color) in &self.runs {
            for run in runs {
                d.polyline(run, Stroke::new(*color, 2.0));
            }
        }
        &self.labels
    }

    /// The labels and colours of the fibres last drawn.
    pub fn labels(&self) -> &[(DVec3, Color)] {
        &self.labels
    }

    /// How many times the fibres were projected since this cache was made.
    pub fn builds(&self) -> usize {
        self.builds
    }
}

/// The S³ reference picture under `proj` (the slerp and squad scenes): the shell (180°
/// rotations, stereographic; or |v| = 1 where w = 0, orthographic) with the 90° shell, the
/// rotations about x, y, z through the identity as axis lines, and the identity itself,
/// labelled `identity` (short where keys crowd round it). The shells' labels are reference
/// labels; the identity's is not.
pub fn draw_reference(d: &mut DrawData, labels: &mut Labels, theme: &Theme, proj: S3Projection, identity: &str) {
    let fg = theme.foreground();
    d.sphere(DVec3::ZERO, 1.0, theme.faint().with_alpha(0.08)).rim = 0.35;
    d.circle(DVec3::ZERO, DVec3::Y, 1.0, 96, Stroke::new(theme.faint(), 1.5));
    if proj == S3Projection::Stereo {
        // 90° rotations lie on the sphere of radius tan(22.5°).
        let r = math::stereographic_shell_radius(std::f64::consts::FRAC_PI_2);
        d.circle(DVec3::ZERO, DVec3::Y, r, 64, Stroke::new(theme.faint().with_alpha(0.8), 1.0).dashed(0.05));
        labels.push(ViewLabel::reference(DVec3::new(r * 0.72, 0.0, r * 0.72), "90°", theme.faint()));
        labels.push(ViewLabel::reference(DVec3::new(0.72, 0.0, 0.72), "180°", theme.faint()));
    }
    // Rotations about x, y, z through the identity: great circles, drawn as axis lines.
    for i in 0..3 {
        let c = theme.axis(i).with_alpha(0.55);
        let pts: Vec<DVec3> = (0..=64)
            .filter_map(|k| {
                let a = -std::f64::consts::PI + k as f64 / 64.0 * std::f64::consts::TAU;
                math::project_s3(proj, math::quat_from_elementary(i, a * 2.0 * 0.999))
            })
            .filter(|p| p.length() < 1.001)
            .collect();
        d.polyline(&pts, Stroke::new(c, 1.5));
    }
    d.point(DVec3::ZERO, fg, 9.0);
    labels.push(ViewLabel::new(DVec3::ZERO, identity, fg));
}

/// Whether a drag in an S³ view turns the picture in 4-D: Shift is held, or the "Drag turns
/// S³ in 4-D" toggle is on (a touch screen has no Shift). One setting for every S³ view.
pub fn turns_in_4d(ui: &egui::Ui) -> bool {
    ui.input(|i| i.modifiers.shift) || ui.ctx().data(|d| d.get_temp::<bool>(turn_4d_id())).unwrap_or(false)
}

/// The toggle behind [`turns_in_4d`], for a scene's panel.
pub fn turn_in_4d_toggle(ui: &mut egui::Ui) {
    let mut on = ui.ctx().data(|d| d.get_temp::<bool>(turn_4d_id())).unwrap_or(false);
    let hint = "On: a drag in the S³ view turns the whole picture in 4-D (as Shift + drag does). Off: a drag moves the points.";
    if ui.toggle_value(&mut on, "Drag turns S³ in 4-D").on_hover_text(hint).changed() {
        ui.ctx().data_mut(|d| d.insert_temp(turn_4d_id(), on));
    }
}

fn turn_4d_id() -> egui::Id {
    egui::Id::unique("rotlab turn S3 in 4-D")
}

/// Where the primary button went down this frame inside `rect`, if it did.
pub fn pressed_in(ui: &egui::Ui, rect: egui::Rect) -> Option<egui::Pos2> {
    ui.input(|i| if i.pointer.primary_pressed() { i.pointer.press_origin() } else { None })
        .filter(|p| rect.contains(*p))
}

/// Whether the primary button is held.
pub fn primary_down(ui: &egui::Ui) -> bool {
    ui.input(|i| i.pointer.primary_down())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hsl_known_values() {
        assert_eq!(hsl_to_srgb(0.0, 1.0, 0.5), [255, 0, 0]);
        assert_eq!(hsl_to_srgb(120.0, 1.0, 0.5), [0, 255, 0]);
        assert_eq!(hsl_to_srgb(240.0, 1.0, 0.5), [0, 0, 255]);
        assert_eq!(hsl_to_srgb(55.0, 0.0, 0.5), [128, 128, 128]);
    }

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

    #[test]
    fn fibres_are_projected_again_only_when_their_inputs_change() {
        let mut cache = FibreCache::default();
        let theme = Theme { dark: false };
        let mut pic = S3Picture::default();
        let frame = |cache: &mut FibreCache, pic: &S3Picture, n: usize| {
            let mut d = DrawData::new(Camera::default(), theme.background());
            let drawn = cache.draw(pic, &mut d, &theme, n, S3Side::Left, DVec3::Y).len();
            (drawn, d.segments.len())
        };
        let (n, segments) = frame(&mut cache, &pic, 24);
        assert_eq!(n, 24);
        assert!(segments > 24 * 100, "{segments} segments");
        for _ in 0..10 {
            assert_eq!(frame(&mut cache, &pic, 24), (24, segments), "the same lines every frame");
        }
        assert_eq!(cache.builds(), 1);
        pic.ortho = 0.5;
        frame(&mut cache, &pic, 24);
        frame(&mut cache, &pic, 12);
        assert_eq!(cache.builds(), 3);
    }
}
