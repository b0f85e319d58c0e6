//! The slerp scene's views: S³ (left) and the gimbal holding the object at q(t) (right) over
//! the angular-speed plot; the drags that move a key or the marker on S³, turn the picture in
//! 4-D, or turn a key in the gimbal view.

use super::{DragTarget, S3Grab, SAMPLES, Slerp};
use crate::math::{self, InterpMethod};
use crate::render::Color;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::spec::rotation::format_quat_spec;
use crate::ui::gimbal::GimbalRig;
use crate::ui::plot::{Curve, LineStyle, Plot};
use crate::ui::viewport::split_rect;
use crate::ui::{Theme, View};
use egui::{Align2, Pos2, Rect, Ui, Vec2};
use glam::DVec3;

impl Slerp {
    /// The two views side by side over the speed plot; `t` runs on while playing.
    pub(super) fn views(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        self.advance(cx.time);
        let plot_h = (rect.height() * 0.24).clamp(64.0, 170.0);
        let views_rect = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h));
        let plot_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - plot_h), rect.max);
        let rects = split_rect(views_rect, 2);
        self.s3_view(ui, rects[0], cx);
        self.gimbal_view(ui, rects[1], cx);
        crate::ui::viewport::paint_split_lines(ui, &rects, &cx.theme);
        if self.answers_hidden {
            Plot::paint_withheld(ui.painter(), plot_rect, &cx.theme, "The speed plot comes back once you answer.");
        } else {
            self.speed_plot(plot_rect, &cx.theme).paint(&ui.painter_at(plot_rect), plot_rect, &cx.theme);
        }
    }

    /// While playing, `t` runs once round in five seconds.
    fn advance(&mut self, time: f64) {
        if self.playing {
            let last = self.last_time.replace(time).unwrap_or(time);
            self.t = (self.t + (time - last).clamp(0.0, 0.1) * 0.2) % 1.0;
        }
    }

    /// S³: a press on q0, q1 or the marker grabs it; a 4-D drag turns the picture.
    fn s3_view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let framing = Framing::at(5.2);
        let camera = cx.next_camera(framing);
        // While a question is open the arc is not drawn, so there is nothing to slide along.
        self.s3_grab = if cx.is_interactive() && !self.answers_hidden {
            let handles = [(self.current(), S3Grab::Marker), (self.from, S3Grab::From), (self.to_drawn(), S3Grab::To)];
            self.picture().grab(ui, rect, &camera, &handles, S3Grab::Turn, self.s3_grab)
        } else {
            None
        };
        let mut v = cx.view_held(ui, egui::Id::unique("slerp s3"), rect, framing, self.s3_grab.is_some());
        if let Some(grab) = self.s3_grab
            && v.response.dragged()
        {
            self.drag_on_s3(grab, &v);
        }
        self.s3_scene(&theme).draw(&mut v, &theme, &mut self.fibre_cache);
        v.finish(ui);
    }

    /// The gimbal at q(t), with ghosts of the keys and the trail of a point on the object; a
    /// drag turns the chosen key.
    fn gimbal_view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let drag_key = self.drag != DragTarget::Camera;
        let mut v = cx.view_held(ui, egui::Id::unique("slerp gimbal"), rect, Framing::default(), drag_key);
        if drag_key
            && cx.is_interactive()
            && v.response.dragged()
            && let Some(p1) = v.response.interact_pointer_pos()
        {
            let p0 = p1 - v.response.drag_delta();
            self.turn_key(crate::ui::viewport::world_drag_rotation(rect, &v.draw.camera, p0, p1));
        }
        let mut labels = Vec::new();
        GimbalRig::posed(self.seq, self.current()).draw(&mut v.draw, &mut labels, &theme);
        for (q, c) in [(self.from, theme.key_start()), (self.to, theme.key_end())] {
            v.draw.airplane(q, 0.41, c.with_alpha(0.4), c.with_alpha(0.4));
        }
        if !self.answers_hidden {
            self.draw_tracer(&mut v, &theme);
        }
        for (at, text, color) in labels {
            v.label_offset(at, text, color, Vec2::new(6.0, -6.0), Align2::LEFT_BOTTOM);
        }
        v.finish(ui);
    }

    /// Turns the key the gimbal drag is set to by `world_drag`.
    fn turn_key(&mut self, world_drag: glam::DQuat) {
        let key = if self.drag == DragTarget::From { &mut self.from } else { &mut self.to };
        *key = math::to_canonical((world_drag * *key).normalize());
        self.from_text = format_quat_spec(self.from);
        self.to_text = format_quat_spec(self.to);
    }

    /// The path of a point on the object's nose, dashed, and the part up to t solid.
    fn draw_tracer(&self, v: &mut View, theme: &Theme) {
        let Some(path) = self.path(self.method) else { return };
        let tracer = DVec3::new(0.9, 0.0, 0.0) * 0.42 * 1.15;
        let pts: Vec<DVec3> = (0..=64).map(|i| path.eval(i as f64 / 64.0).normalize() * tracer).collect();
        v.draw.polyline(&pts, Stroke::new(theme.faint(), 1.5).dashed(0.05));
        let done = ((self.t * 64.0).round() as usize).min(64);
        v.draw.trail(&pts[..=done], Stroke::new(theme.foreground(), 3.0).on_top(), 0.2);
    }

    /// A drag in the S³ view: moves the grabbed key or the marker, or turns the picture.
    fn drag_on_s3(&mut self, grab: S3Grab, v: &View) {
        let pic = self.picture();
        let delta = v.response.drag_delta();
        match grab {
            S3Grab::Turn => self.pole = pic.turned_by_drag(&v.draw.camera, delta),
            S3Grab::From | S3Grab::To => {
                let held = if grab == S3Grab::From { self.from } else { self.to_drawn() };
                if let Some(q) = pic.dragged(&v.draw.camera, v.size(), held, delta) {
                    *(if grab == S3Grab::From { &mut self.from } else { &mut self.to }) = math::to_canonical(q);
                    self.from_text = format_quat_spec(self.from);
                    self.to_text = format_quat_spec(self.to);
                }
            }
            S3Grab::Marker => {
                // t of the arc sample drawn nearest the pointer.
                let (Some(at), Some(path)) = (v.response.interact_pointer_pos(), self.path(self.method)) else {
                    return;
                };
                let near = (0..=SAMPLES)
                    .filter_map(|i| {
                        let t = i as f64 / SAMPLES as f64;
                        Some((t, pic.screen(&v.draw.camera, v.rect, path.eval(t).normalize())?.distance(at)))
                    })
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                if let Some((t, _)) = near {
                    self.t = t;
                }
            }
        }
    }

    /// Angular speed (° per unit t) of slerp and nlerp against t: flat for slerp, a bump in the
    /// middle for nlerp.
    fn speed_plot(&self, rect: Rect, theme: &Theme) -> Plot {
        let wide = rect.width() >= 600.0;
        let speed = |m: InterpMethod, name: &str, color: Color, style: LineStyle| {
            let path = self.path(m);
            let pts = (0..=64)
                .map(|i| i as f64 / 64.0)
                .map(|t| (t, path.as_ref().map_or(0.0, |p| p.angular_speed(t).to_degrees())))
                .collect();
            Curve::new(name, pts, color, style).width(2.5)
        };
        Plot::new(if wide { "angular speed (° per unit t)" } else { "speed (°/t)" })
            .x_title("t")
            .x_range(0.0, 1.0)
            .y_include(0.0)
            .curve(speed(InterpMethod::Slerp, "slerp", theme.foreground(), LineStyle::Solid))
            .curve(speed(
                InterpMethod::Nlerp,
                if wide { "nlerp (= lerp, normalized)" } else { "nlerp" },
                theme.warning(),
                LineStyle::Dashed,
            ))
            .cursor(self.t, None)
    }
}
