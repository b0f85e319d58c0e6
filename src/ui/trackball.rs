//! A virtual trackball over a 3-D view: the on-screen ball a pointer drag is lifted onto, and
//! what is drawn of it. A scene says what to show (the object and where the drag began, the
//! constraint axis, the pointer's path, the drag's ends on the ball, a few lines of report);
//! this draws it, the same way for every trackball.

use super::Theme;
use super::theme::to_egui;
use super::widgets::fit_size;
use crate::math;
use crate::render::draw::{DrawData, Stroke};
use crate::render::{Camera, Color};
use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Ui, Vec2};
use glam::{DQuat, DVec2, DVec3};
use std::f64::consts::TAU;

/// The on-screen ball of one view: centre and radius in points.
#[derive(Clone, Copy, Debug)]
pub struct Ball {
    pub centre: Pos2,
    pub radius: f32,
}

impl Ball {
    /// The ball filling `fraction` of half the smaller side of `rect`, scaled by the user's
    /// `zoom` (1: the scene's size); never smaller than a fingertip's reach.
    pub fn in_rect(rect: Rect, fraction: f32, zoom: f64) -> Self {
        let radius = 0.5 * fraction * rect.width().min(rect.height()) * zoom as f32;
        Self { centre: rect.center(), radius: radius.max(8.0) }
    }

    /// Screen point → ball coordinates (y up, unit = radius).
    pub fn to_ball(self, p: Pos2) -> DVec2 {
        let d = (p - self.centre) / self.radius;
        DVec2::new(f64::from(d.x), -f64::from(d.y))
    }

    /// Ball coordinates (or a view-frame sphere point's x, y) → screen.
    pub fn to_screen(self, x: f64, y: f64) -> Pos2 {
        self.centre + Vec2::new(x as f32, -y as f32) * self.radius
    }

    /// World radius of a sphere at the origin whose silhouette is this ball, seen by `cam`.
    pub fn world_radius(self, cam: &Camera, rect: Rect) -> f64 {
        let (w, h) = (f64::from(rect.width()), f64::from(rect.height().max(1.0)));
        let aspect = w / h;
        let fov = if aspect < 1.0 { 2.0 * ((cam.fov_y * 0.5).tan() / aspect).atan() } else { cam.fov_y };
        let focal = 0.5 * h / (0.5 * fov.min(3.0)).tan();
        let r = f64::from(self.radius);
        let out = cam.distance * r / (focal * focal + r * r).sqrt();
        if out.is_finite() && out > 0.0 { out } else { 1.0 }
    }
}

/// The object a trackball turns, drawn inside a ball of world radius `radius`: an airplane
/// with its own short axes (so its turn reads at a glance), the translucent ball, where the
/// drag began as an orange `ghost`, and a `target` to drag onto as a blue one.
pub fn draw_object(d: &mut DrawData, rot: DQuat, ghosts: Ghosts, radius: f64, theme: &Theme) {
    if let Some(g) = ghosts.start {
        let c = theme.key_start().with_alpha(0.4);
        d.airplane(g, 0.6 * radius * 0.99, c, c);
    }
    if let Some(g) = ghosts.target {
        // Not the drag's orange: the target is another thing than where the drag began.
        let c = theme.key_end().with_alpha(0.35);
        d.airplane(g, 0.6 * radius * 0.98, c, c);
    }
    d.airplane(rot, 0.6 * radius, theme.foreground(), theme.accent());
    for a in 0..3 {
        let tip = rot * DVec3::AXES[a] * radius * 0.72;
        d.line(DVec3::ZERO, tip, Stroke::new(theme.axis(a), 2.0));
    }
    d.sphere(DVec3::ZERO, radius, theme.faint().with_alpha(0.07)).rim = 0.3;
}

/// The translucent copies of a trackball's object: where the drag began, and a target.
#[derive(Clone, Copy, Debug, Default)]
pub struct Ghosts {
    pub start: Option<DQuat>,
    pub target: Option<DQuat>,
}

/// A constraint axis, in the view frame, with its ink and name ("x").
#[derive(Clone, Copy, Debug)]
pub struct Constraint {
    pub axis: DVec3,
    pub color: Color,
    pub name: &'static str,
}

/// What is painted over a trackball's view.
pub struct BallPicture<'a> {
    pub constraint: Option<Constraint>,
    /// The pointer's path, ball coordinates.
    pub trace: &'a [DVec2],
    /// The drag's first and last points on this trackball's sphere (view frame), p0 and p1.
    pub ends: Option<(DVec3, DVec3)>,
}

/// The ball's outline, its constraint circle, the pointer's path and the drag's great arc,
/// painted over the view in `rect`.
pub fn paint(ui: &Ui, rect: Rect, ball: Ball, picture: &BallPicture<'_>, theme: &Theme) {
    let painter = ui.painter_at(rect);
    painter.circle_stroke(ball.centre, ball.radius, egui::Stroke::new(1.5, to_egui(theme.faint())));
    if let Some(c) = picture.constraint {
        paint_constraint(&painter, ball, c);
    }
    if picture.trace.len() < 2 {
        return;
    }
    let path: Vec<Pos2> = picture.trace.iter().map(|p| ball.to_screen(p.x, p.y)).collect();
    painter.add(egui::Shape::line(path, egui::Stroke::new(2.0, to_egui(theme.accent()))));
    if let Some((a, b)) = picture.ends {
        paint_arc(&painter, ball, a, b, theme);
    }
}

/// The great circle ⟂ the constraint axis (its back half faint), named under its lowest point.
fn paint_constraint(painter: &Painter, ball: Ball, constraint: Constraint) {
    let u = constraint.axis.any_orthonormal_vector();
    let v = constraint.axis.cross(u);
    let color = to_egui(constraint.color);
    let pts: Vec<DVec3> = (0..=128).map(|k| (k as f64 / 128.0 * TAU).sin_cos()).map(|(s, c)| u * c + v * s).collect();
    for w in pts.windows(2) {
        let front = w[0].z >= 0.0 && w[1].z >= 0.0;
        let c = if front { color } else { color.gamma_multiply(0.35) };
        painter.line_segment(
            [ball.to_screen(w[0].x, w[0].y), ball.to_screen(w[1].x, w[1].y)],
            egui::Stroke::new(if front { 2.5 } else { 1.5 }, c),
        );
    }
    let low = pts.iter().copied().min_by(|p, q| p.y.total_cmp(&q.y)).unwrap_or(u);
    painter.text(
        ball.to_screen(low.x, low.y) + Vec2::new(0.0, 4.0),
        Align2::CENTER_TOP,
        format!("about {}", constraint.name),
        FontId::proportional(14.0),
        color,
    );
}

/// The great arc from `a` (p0) to `b` (p1) on top of the path, its ends dotted and named.
fn paint_arc(painter: &Painter, ball: Ball, a: DVec3, b: DVec3, theme: &Theme) {
    let arc: Vec<Pos2> = math::great_arc_points(a, b, 48).iter().map(|p| ball.to_screen(p.x, p.y)).collect();
    if arc.len() > 1 {
        painter.add(egui::Shape::line(arc, egui::Stroke::new(3.0, to_egui(theme.foreground()))));
    }
    painter.circle_filled(ball.to_screen(a.x, a.y), 5.5, to_egui(theme.key_start()));
    painter.circle_filled(ball.to_screen(b.x, b.y), 5.0, to_egui(theme.key_end()));
    // Labels sit on the side of the point away from the ball's rim, so they stay inside.
    let label = |p: DVec3, text: &str| {
        let (off, align) = if p.x > 0.0 {
            (Vec2::new(-7.0, -4.0), Align2::RIGHT_BOTTOM)
        } else {
            (Vec2::new(7.0, -4.0), Align2::LEFT_BOTTOM)
        };
        painter.text(ball.to_screen(p.x, p.y) + off, align, text, FontId::proportional(14.0), theme.text());
    };
    if (a - b).length() > 0.05 {
        label(a, "p0");
        label(b, "p1");
    } else {
        label(a, "p0 = p1");
    }
}

/// A few centred lines of report in the band under a view, on the background, shrunk so the
/// longest fits.
pub fn paint_report(ui: &Ui, band: Rect, lines: Vec<(String, Color32)>, theme: &Theme) {
    let painter = ui.painter_at(band);
    painter.rect_filled(band, 0.0, to_egui(theme.background()));
    let longest = lines.iter().map(|(t, _)| t.chars().count()).max().unwrap_or(1);
    let size = fit_size(band.width(), longest, 0.55, 15.0);
    let mut y = band.top() + 2.0;
    for (text, color) in lines {
        painter.text(Pos2::new(band.center().x, y), Align2::CENTER_TOP, text, FontId::proportional(size), color);
        y += size * 1.25;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ball_radius_matches_the_sphere_silhouette() {
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(640.0, 480.0));
        let ball = Ball::in_rect(rect, 0.86, 1.0);
        let cam = Camera { distance: 7.0, ..Camera::default() };
        let r = ball.world_radius(&cam, rect);
        // A point on the silhouette circle: perpendicular to the eye ray, at the tangent point.
        let eye = cam.eye();
        let d = eye.length();
        let right = cam.world_from_camera * DVec3::X;
        let tangent = eye * (r * r / (d * d)) + right * (r * (1.0 - r * r / (d * d)).sqrt());
        let s = cam.project(tangent, DVec2::new(640.0, 480.0)).expect("in front");
        let px = (s - DVec2::new(320.0, 240.0)).length();
        assert!((px - f64::from(ball.radius)).abs() < 0.5, "{px} vs {}", ball.radius);
    }
}
