//! The squad scene's views: the curves on S³ (left), the object at q(t) with the paths of a
//! point fixed on it (right), and the angular speed and acceleration plots below; the drags
//! that turn a key in either view or move a key's time on the plots.

use super::{Method, Squad};
use crate::math::{self, project_s3};
use crate::render::draw::Stroke;
use crate::render::{Camera, DrawData};
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::plot::{Curve, Frame, Mark, Plot};
use crate::ui::s3::{Labels, S3Picture, draw_reference as draw_s3_reference};
use crate::ui::theme::to_egui;
use crate::ui::viewport::{ViewLabel, split_rect};
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Pos2, Rect, Ui, Vec2};
use glam::DVec3;

/// The body-fixed point whose paths the right view draws (object space: ahead of the left wing,
/// outside the object).
const TRACER: DVec3 = DVec3::new(0.3, 1.0, 0.6);

const OBJECT_SCALE: f64 = 0.6;

/// Stereographic points farther out than this are treated as "at infinity" and not drawn (as
/// [`S3Picture::runs`] cuts the curves).
const FAR: f64 = 6.0;

/// Where the keys' labels go from their points (above right), and the control points' (below
/// left, clear of the keys').
const ABOVE_RIGHT: (Vec2, Align2) = (Vec2::new(7.0, -5.0), Align2::LEFT_BOTTOM);
const BELOW_LEFT: (Vec2, Align2) = (Vec2::new(-6.0, 5.0), Align2::RIGHT_TOP);

/// The scene's view: S³ and the object side by side over the two rate plots.
pub(super) fn view(s: &mut Squad, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
    s.advance(cx.time);
    let split_y = plot_rects(rect).0.top();
    let rects = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, split_y)), 2);
    let turning = s.drag_key && cx.is_interactive();
    s3_view(s, ui, rects[0], cx, turning);
    object_view(s, ui, rects[1], cx, turning);
    crate::ui::viewport::paint_split_lines(ui, &rects, &cx.theme);
    if s.answers_hidden {
        let plots = Rect::from_min_max(Pos2::new(rect.min.x, split_y), rect.max);
        let note = "The speed and acceleration plots come back once you answer.";
        let font = egui::FontId::proportional(14.0);
        ui.painter().text(plots.center(), egui::Align2::CENTER_CENTER, note, font, cx.theme.ink(cx.theme.faint()));
    } else {
        rate_plots(s, ui, rect, cx);
    }
}

/// The curves on S³; while `turning`, a drag moves the selected key's point.
fn s3_view(s: &mut Squad, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>, turning: bool) {
    let theme = cx.theme;
    let mut v = cx.view_held(ui, egui::Id::unique("squad s3"), rect, Framing::at(4.0), turning);
    if turning && v.response.dragged() {
        if v.response.drag_started() {
            s.show_selected_key();
        }
        let camera = v.draw.camera;
        let delta = v.response.drag_delta();
        s.drag_selected_on_s3(rect, &camera, delta);
    }
    let (mut labels, mut below) = (Vec::new(), Vec::new());
    s.draw_s3(&mut v.draw, &mut labels, &mut below, &theme);
    for l in labels {
        v.place(l, ABOVE_RIGHT.0, ABOVE_RIGHT.1);
    }
    for l in below {
        v.place(l, BELOW_LEFT.0, BELOW_LEFT.1);
    }
    v.finish(ui);
}

/// The object at q(t) and the keys' ghosts, captioned; while `turning`, a drag turns the
/// selected key.
fn object_view(s: &mut Squad, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>, turning: bool) {
    let theme = cx.theme;
    let mut v = cx.view_held(ui, egui::Id::unique("squad object"), rect, Framing::at(6.0), turning);
    if turning
        && v.response.dragged()
        && let Some(p1) = v.response.interact_pointer_pos()
    {
        if v.response.drag_started() {
            s.show_selected_key();
        }
        let camera = v.draw.camera;
        s.turn_selected(rect, &camera, p1 - v.response.drag_delta(), p1);
    }
    let mut labels = Vec::new();
    s.draw_object(&mut v.draw, &mut labels, &theme);
    for l in labels {
        v.place(l, ABOVE_RIGHT.0, ABOVE_RIGHT.1);
    }
    v.finish(ui);
    ui.painter_at(rect).text(
        rect.center_bottom() - Vec2::new(0.0, 8.0),
        Align2::CENTER_BOTTOM,
        format!("object follows {}, t = {}", s.method.short_name(), fmt_num(s.t, 2)),
        FontId::proportional(if rect.width() < 300.0 { 12.0 } else { 14.0 }),
        theme.text(),
    );
}

/// The speed and acceleration plots under the views; their interior key ticks drag the keys'
/// times.
fn rate_plots(s: &mut Squad, ui: &mut Ui, rect: Rect, cx: &SceneCx<'_>) {
    let theme = cx.theme;
    let (speed, accel) = plot_rects(rect);
    let (plots, mid) = (speed.union(accel), speed.max.x + 1.0);
    let parts = [(speed, false, "speed"), (accel, true, "accel")];
    let build = |s: &Squad| parts.map(|(r, is_accel, _)| s.rate_plot(r, &theme, is_accel, !is_accel));
    let mut built = build(s);
    if cx.is_interactive() {
        let mut moved = false;
        for ((r, _, salt), plot) in parts.iter().zip(&built) {
            if let Some(f) = plot.frame(ui.ctx(), *r) {
                moved |= s.drag_key_times(ui, &f, salt);
            }
        }
        if moved {
            // Built again, so the plots show the keys where the drag put them.
            built = build(s);
        }
    }
    for ((r, _, _), plot) in parts.iter().zip(&built) {
        plot.paint(&ui.painter_at(*r), *r, &theme);
    }
    ui.painter().line_segment(
        [Pos2::new(mid, plots.top()), Pos2::new(mid, plots.bottom())],
        egui::Stroke::new(1.0, to_egui(theme.faint())),
    );
}

impl Squad {
    /// `samples` projected to 3-D, split where the curve leaves for infinity.
    pub(super) fn s3_runs(&self, method: Method) -> Vec<Vec<DVec3>> {
        S3Picture::of(self.proj).runs(self.samples(method).into_iter().map(|(_, q)| q))
    }

    /// The shown curves in drawing order for the 3-D views: widest first (Method::ALL backwards),
    /// so the thinner dashed ones stay visible on it.
    pub(super) fn drawn(&self) -> impl Iterator<Item = Method> + '_ {
        self.show.iter().rev()
    }

    /// `labels` go above right of their point, `below` below left (the control points', so
    /// they stay clear of the keys' labels).
    fn draw_s3(&self, d: &mut DrawData, labels: &mut Labels, below: &mut Labels, theme: &Theme) {
        // The keys crowd round the identity here: a short label keeps them readable.
        draw_s3_reference(d, labels, theme, self.proj, "1");
        let Some(spline) = self.spline() else { return };
        for m in self.drawn() {
            for run in self.s3_runs(m) {
                d.polyline(&run, m.stroke(theme));
            }
        }
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            if let Some(p) = project_s3(self.proj, *q).filter(|p| p.length() < FAR) {
                d.point(p, key_c, if i == self.selected && self.drag_key { 16.0 } else { 12.0 });
                labels.push(ViewLabel::new(p, format!("q{i}"), key_c));
            }
        }
        // Squad's control points are an open question's answer (squad-control).
        if self.show.contains(Method::Squad) && !self.answers_hidden {
            let n = spline.controls.len();
            for (i, s) in spline.controls.iter().enumerate().take(n.saturating_sub(1)).skip(1) {
                if let Some(p) = project_s3(self.proj, *s).filter(|p| p.length() < FAR) {
                    d.point(p, theme.accent(), 9.0);
                    below.push(ViewLabel::new(p, format!("s{i}"), theme.foreground().with_alpha(0.7)));
                }
            }
        }
        if let Some(p) = project_s3(self.proj, self.current()) {
            d.point(p, theme.foreground(), 16.0);
            d.point(p, theme.background(), 7.0);
        }
    }

    fn draw_object(&self, d: &mut DrawData, labels: &mut Labels, theme: &Theme) {
        let Some(spline) = self.spline() else { return };
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            let a = if i == self.selected && self.drag_key { 0.4 } else { 0.14 };
            d.airplane(*q, OBJECT_SCALE - 0.01, key_c.with_alpha(a), key_c.with_alpha(a));
            let p = *q * TRACER;
            d.point(p, key_c, 11.0);
            labels.push(ViewLabel::new(p, format!("q{i}"), key_c));
        }
        for m in self.drawn() {
            let pts: Vec<DVec3> = self.samples(m).iter().map(|(_, q)| *q * TRACER).collect();
            d.polyline(&pts, m.stroke(theme));
        }
        let cur = self.current();
        d.airplane(cur, OBJECT_SCALE, theme.foreground(), theme.accent());
        let follow = self.method.color(theme);
        d.line(DVec3::ZERO, cur * TRACER, Stroke::new(follow.with_alpha(0.7), 1.5));
        d.point(cur * TRACER, follow, 14.0);
        d.point(cur * TRACER, theme.background(), 6.0);
    }

    /// A rate plot for `rect`: speed (°/t) or, with `accel`, acceleration (°/t²) of every shown
    /// curve, the keys marked on the t axis. With `legend`, the curves' names go across the top.
    pub(super) fn rate_plot(&self, rect: Rect, theme: &Theme, accel: bool, legend: bool) -> Plot {
        let narrow = rect.width() < 420.0;
        let title = match (accel, narrow) {
            (false, true) => "speed (°/t)",
            (false, false) => "angular speed (°/t)",
            (true, true) => "accel (°/t²)",
            (true, false) => "angular acceleration (°/t²)",
        };
        // A floor on the top, so nearly flat curves are not blown up to fill the plot.
        let floor = if accel { 100.0 } else { 10.0 };
        let mut plot = Plot::new(title).x_range(0.0, 1.0).y_include(0.0).y_include(floor).without_x_ticks();
        if !legend {
            plot = plot.without_legend();
        }
        let interior: Vec<f64> = (1..self.keys.len().saturating_sub(1)).map(|i| self.key_t(i)).collect();
        for m in self.shown() {
            let name = if narrow && m == Method::MinAccel { "min-acc" } else { m.short_name() };
            let mut c = Curve::new(name, self.rate_curve(m, accel), m.color(theme), m.style()).width(m.width());
            if accel && m == Method::Slerp {
                // Slerp's speed jumps at each interior key: an impulse of acceleration there.
                c = c.impulses(interior.clone());
            }
            plot = plot.curve(c);
        }
        for i in 0..self.keys.len() {
            let guide = i > 0 && i + 1 < self.keys.len();
            plot = plot.mark(Mark { x: self.key_t(i), label: format!("q{i}"), color: theme.key_end(), guide });
        }
        plot.cursor(self.t, None)
    }

    /// Moves the selected key's point in the S³ picture by the screen drag `delta` (points), in
    /// the view plane through the point, and takes the rotation it projects from
    /// ([`math::unproject_s3`]; orthographically on the key's own sheet).
    fn drag_selected_on_s3(&mut self, rect: Rect, camera: &Camera, delta: Vec2) {
        let Some(spline) = self.spline() else { return };
        let Some(&key) = spline.keys.get(self.selected) else { return };
        let size = glam::DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        let moved = S3Picture::of(self.proj).dragged(camera, size, key, delta);
        if let (Some(q), Some(k)) = (moved, self.keys.get_mut(self.selected)) {
            *k = math::to_canonical(q);
            self.sync_texts();
        }
    }

    /// Drags of the interior key ticks on a plot's t axis (mapped by `frame`) move those keys'
    /// times; true when one moved.
    fn drag_key_times(&mut self, ui: &Ui, frame: &Frame, salt: &str) -> bool {
        let mut moved = false;
        for i in 1..self.keys.len().saturating_sub(1) {
            let Some(handle) = frame.mark_handle(self.times[i]) else { continue };
            let r = ui.interact(handle, egui::Id::unique(("squad key time", salt, i)), egui::Sense::drag());
            if r.hovered() || r.dragged() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::ResizeHorizontal);
            }
            if r.dragged() {
                let old = self.times[i];
                self.move_key_time(i, frame.x_from_screen(handle.center().x + r.drag_delta().x));
                moved |= self.times[i] != old;
            }
        }
        moved
    }

    /// Turns the selected key by the arcball drag `p0 → p1` over `rect` seen by `camera`.
    fn turn_selected(&mut self, rect: Rect, camera: &Camera, p0: Pos2, p1: Pos2) {
        let world = crate::ui::viewport::world_drag_rotation(rect, camera, p0, p1);
        if let Some(k) = self.keys.get_mut(self.selected)
            && world.is_finite()
        {
            *k = math::to_canonical((world * *k).normalize());
            self.sync_texts();
        }
    }
}

/// The speed and acceleration plots' rects at the bottom of the view `rect`, side by side.
pub(super) fn plot_rects(rect: Rect) -> (Rect, Rect) {
    let plot_h = (rect.height() * 0.3).clamp(64.0, 220.0);
    let top = rect.max.y - plot_h;
    let mid = rect.center().x;
    (
        Rect::from_min_max(Pos2::new(rect.min.x, top), Pos2::new(mid - 1.0, rect.max.y)),
        Rect::from_min_max(Pos2::new(mid + 1.0, top), rect.max),
    )
}
