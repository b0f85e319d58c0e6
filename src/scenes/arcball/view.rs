//! What the arcball scene's two views show: each trackball's object (with where the drag
//! began), its ball with the pointer's path and the drag's arc, and a report under it; drawn
//! by `ui::trackball`.

use super::{ARCBALL, Arcball, BALL_FRACTION, CAMERA_DISTANCE, LoopRun};
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::trackball::{self, Ball, BallPicture, Constraint};
use crate::ui::viewport::{paint_split_lines, split_rect};
use crate::ui::widgets::fmt_num;
use egui::{Color32, Pos2, Rect, RichText, Ui, Vec2};

pub(super) fn view(s: &mut Arcball, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
    let theme = cx.theme;
    s.cam = cx.cameras.orbit;
    s.run_pending();
    s.advance_loop(cx.time);
    let rects = split_rect(rect, 2);
    let report_h = (rect.height() * 0.16).clamp(34.0, 56.0);
    let interactive = cx.is_interactive();
    let mut views = Vec::new();
    for (i, r) in rects.iter().enumerate() {
        let view_rect = Rect::from_min_max(r.min, Pos2::new(r.max.x, r.max.y - report_h));
        // Drags turn the object, not the camera; the user's zoom scales the ball.
        let id = egui::Id::unique(("arcball view", i));
        let view = cx.view_held(ui, id, view_rect, Framing::at(CAMERA_DISTANCE), true);
        let ball = Ball::in_rect(view_rect, BALL_FRACTION, CAMERA_DISTANCE / view.draw.camera.distance);
        if interactive {
            s.follow_pointer(&view.response, ball);
        }
        views.push((view, ball, *r));
    }
    for (i, (mut view, ball, r)) in views.into_iter().enumerate() {
        let radius = ball.world_radius(&view.draw.camera, view.rect);
        let start = (s.trace.len() > 1 || s.loop_shown()).then_some(s.trace_start[i]);
        let ghosts = trackball::Ghosts { start, target: s.ghost };
        trackball::draw_object(&mut view.draw, s.rot[i], ghosts, radius, &theme);
        let view_rect = view.rect;
        view.finish(ui);
        trackball::paint(ui, view_rect, ball, &picture(s, i, &theme), &theme);
        let band = Rect::from_min_max(Pos2::new(r.min.x, view_rect.max.y), r.max);
        trackball::paint_report(ui, band, report(s, i, &theme), &theme);
    }
    paint_split_lines(ui, &rects, &theme);
    loop_button(s, ui, rect);
}

impl Arcball {
    /// A primary drag in a view turns both objects, step by step.
    fn follow_pointer(&mut self, resp: &egui::Response, ball: Ball) {
        // egui starts a drag only once the pointer has moved a few points from the press: the
        // drag begins where the button went down, so those first points turn the object too
        // (else a short drag is lost, and every drag comes out a little short).
        let mut from = None;
        if resp.drag_started_by(egui::PointerButton::Primary)
            && let Some(p) = resp.interact_pointer_pos()
        {
            let origin = resp.ctx.input(|i| i.pointer.press_origin()).unwrap_or(p - resp.drag_delta());
            self.begin_drag(ball.to_ball(origin));
            from = Some(origin);
        }
        if self.dragging
            && resp.dragged_by(egui::PointerButton::Primary)
            && let Some(p1) = resp.interact_pointer_pos()
        {
            let p0 = from.unwrap_or(p1 - resp.drag_delta());
            self.drag_step(ball.to_ball(p0), ball.to_ball(p1));
        }
        if resp.drag_stopped() {
            self.dragging = false;
        }
    }
}

/// What is painted over trackball `i`'s view.
fn picture<'a>(s: &'a Arcball, i: usize, theme: &Theme) -> BallPicture<'a> {
    let constraint =
        s.axis_view().zip(s.axis).map(|(axis, a)| Constraint { axis, color: theme.axis(a), name: ["x", "y", "z"][a] });
    BallPicture { constraint, trace: &s.trace, ends: s.arc_ends(i) }
}

/// Trackball `i`'s name, then how its loop ended, or its drag's arc and turn.
fn report(s: &Arcball, i: usize, theme: &Theme) -> Vec<(String, Color32)> {
    let text = theme.text();
    let name = if i == ARCBALL { "Shoemake's arcball" } else { "gltb.c trackball" };
    let deg = |r: f64| format!("{}°", fmt_num(r.to_degrees(), 1));
    let second = if let Some(res) = s.loop_result() {
        let d = res[i].to_degrees();
        if i == ARCBALL {
            (format!("loop: back home, {}° off", fmt_num(d, 6)), text)
        } else {
            (format!("loop: NOT home, {}° off", fmt_num(d, 1)), theme.ink(theme.warning()))
        }
    } else if matches!(s.run, LoopRun::Playing { .. }) {
        ("running the closed loop…".to_owned(), text)
    } else if let Some((arc, rot)) = s.arc_and_rotation(i).filter(|_| s.trace.len() > 1) {
        let how = if i == ARCBALL { "= 2 × arc" } else { "(summed)" };
        (format!("arc p0→p1 {}, turn {} {how}", deg(arc), deg(rot)), text)
    } else {
        ("drag in either view".to_owned(), text)
    };
    vec![(name.to_owned(), text), second]
}

/// The loop button, in the view too (embedded pages have no side panel).
fn loop_button(s: &mut Arcball, ui: &mut Ui, rect: Rect) {
    let button_rect = Rect::from_min_size(Pos2::new(rect.right() - 132.0, rect.top() + 30.0), Vec2::new(122.0, 22.0));
    if rect.width() > 260.0
        && ui.put(button_rect, egui::Button::new(RichText::new("Run closed loop").size(13.0))).clicked()
    {
        s.start_loop();
    }
}
