//! The quaternion scene's views: left, the object after q1 (a ghost) and then q2, with the
//! paths of a body point along each turn; right, the product as one rotation and −q the other
//! way round; the card under both.

use super::{Quaternion, degrees, half_angle};
use crate::math::HalfAngle;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::figure::{self, AxesLook, Mark, Place, Tag};
use crate::ui::viewport::{keep_clear, paint_split_lines, split_rect};
use crate::ui::widgets::fit_size;
use egui::{Align2, FontId, Pos2, Rect, Ui, Vec2};
use glam::{DQuat, DVec3};

/// A body point (on the right of the nose, above the left wing) whose path the views trace.
pub(super) const TRACER: DVec3 = DVec3::new(0.62, 0.5, 0.72);
const PLANE_SCALE: f64 = 0.6;
const TITLES: [&str; 2] = ["q1 (orange), then q2 (blue)", "as one rotation q = q2 * q1"];
/// The product view's title while a question is open: that view is the answer, so it waits.
const PRODUCT_WAITS: &str = "as one rotation: once you answer";

/// The two views side by side over the card.
pub(super) fn view(s: &Quaternion, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
    let theme = cx.theme;
    let compact = rect.width() < 760.0;
    let card = s.card(compact, &theme);
    // A phone's card may take half the height: its lines wrap there, and they are the lesson.
    let share = if rect.width() < 400.0 {
        0.5
    } else if compact {
        0.42
    } else {
        0.46
    };
    let card_h = card.wanted_height(ui, rect.width()).min(rect.height() * share);
    let split_y = rect.max.y - card_h;
    let rects = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, split_y)), 2);
    for (i, r) in rects.iter().enumerate() {
        let mut view = cx.view(ui, egui::Id::unique(("quaternion view", i)), *r, Framing::at(5.0));
        let mut marks = vec![Mark::Axes { length: 1.25, letters: 1.4, look: AxesLook::Coloured { radius: 0.01 } }];
        marks.extend(if i == 0 { steps(s, &theme) } else { product(s, &theme) });
        figure::draw(&mut view, marks, &theme);
        let text = if i == 1 && s.answers_hidden { PRODUCT_WAITS } else { TITLES[i] };
        let title = title(ui, *r, text, &theme);
        view.finish(ui);
        title.paint(ui);
    }
    paint_split_lines(ui, &rects, &theme);
    card.paint(ui, Rect::from_min_max(Pos2::new(rect.min.x, split_y), rect.max), &theme);
}

/// A view's title at its foot, fitted to the width and kept clear of the labels.
struct Title {
    view: Rect,
    rect: Rect,
    galley: std::sync::Arc<egui::Galley>,
    color: egui::Color32,
}

fn title(ui: &Ui, r: Rect, text: &str, theme: &Theme) -> Title {
    let size = fit_size(r.width(), text.chars().count(), 0.55, 15.0);
    let galley = ui.painter().layout_no_wrap(text.to_owned(), FontId::proportional(size), theme.text());
    let rect = Align2::CENTER_BOTTOM.anchor_size(r.center_bottom() - Vec2::new(0.0, 6.0), galley.size());
    keep_clear(ui.ctx(), rect);
    Title { view: r, rect, galley, color: theme.text() }
}

impl Title {
    /// Paints it within its view (after the view is finished).
    fn paint(self, ui: &Ui) {
        ui.painter_at(self.view).galley(self.rect.min, self.galley, self.color);
    }
}

/// The faint start, as every view shows it.
fn start(theme: &Theme) -> Mark {
    Mark::ghost(DQuat::IDENTITY, PLANE_SCALE * 0.98, theme.faint(), 0.35)
}

/// The left view: the object after q1 (a ghost), then after q2; each turn's axis and the path
/// of the tracer along it.
fn steps(s: &Quaternion, theme: &Theme) -> Vec<Mark> {
    let (q1, q2, q) = (s.q1, s.q2, s.applied());
    let (h1, h2) = (half_angle(q1), half_angle(q2));
    let mut marks = vec![
        start(theme),
        Mark::ghost(q1, PLANE_SCALE * 0.99, theme.key_start(), 0.45),
        Mark::object(q, PLANE_SCALE, theme),
    ];
    for (h, c) in [(h1, theme.key_start()), (h2, theme.key_end())] {
        if h.theta > 1e-9 {
            marks.push(axis_line(h, Stroke::new(c.with_alpha(0.9), 2.0)));
        }
    }
    let p0 = TRACER;
    for (h, from, name, c) in [(h1, p0, "q1", theme.key_start()), (h2, q1 * p0, "q2", theme.key_end())] {
        let tag = Tag::new(name, c, Place::AboveRight);
        marks.push(Mark::Path { points: arc(h, from), stroke: Stroke::new(c, 3.0).on_top(), tag: Some(tag) });
    }
    marks.extend([
        Mark::Point { at: p0, color: theme.faint(), size: 10.0 },
        Mark::Point { at: q1 * p0, color: theme.key_start(), size: 11.0 },
        Mark::Point { at: q * p0, color: theme.foreground(), size: 12.0 },
    ]);
    marks
}

/// The right view: the product as one rotation about its axis, and −q the other way round.
fn product(s: &Quaternion, theme: &Theme) -> Vec<Mark> {
    let q = s.applied();
    let fg = theme.foreground();
    let (h, hn) = (half_angle(q), half_angle(-q));
    if s.answers_hidden {
        // Its axis and "q: 172.6°" answer quat-product and quat-order: only the start shows.
        return vec![start(theme)];
    }
    let mut marks = vec![start(theme), Mark::object(q, PLANE_SCALE, theme)];
    if h.theta > 1e-9 && h.theta < std::f64::consts::TAU - 1e-9 {
        marks.push(axis_line(h, Stroke::new(fg.with_alpha(0.8), 2.0)));
        marks.push(Mark::Arrow { from: DVec3::ZERO, to: h.axis * 1.35, radius: 0.018, color: fg, tag: None });
    }
    let (solid, dashed) = (arc(h, TRACER), arc(hn, TRACER));
    let minus_q = Tag::new(format!("−q: {}", degrees(hn.theta)), fg, Place::BelowRight);
    // Its label after q's, so q's is seated first.
    let minus_q = (dashed.len() > 2).then(|| Mark::Label { at: dashed[dashed.len() / 2], tag: minus_q });
    let q_tag = Tag::new(format!("q: {}", degrees(h.theta)), fg, Place::AboveRight);
    marks.extend([
        Mark::Path { points: dashed, stroke: Stroke::new(fg.with_alpha(0.6), 2.5).dashed(0.09).on_top(), tag: None },
        Mark::Path { points: solid, stroke: Stroke::new(fg, 3.0).on_top(), tag: Some(q_tag) },
        Mark::Point { at: TRACER, color: theme.faint(), size: 10.0 },
        Mark::Point { at: q * TRACER, color: fg, size: 12.0 },
    ]);
    marks.extend(minus_q);
    marks
}

/// A turn's axis, dashed through the origin.
fn axis_line(h: HalfAngle, stroke: Stroke) -> Mark {
    Mark::Line { from: -h.axis * 1.45, to: h.axis * 1.45, stroke: stroke.dashed(0.1) }
}

/// The path of `p` along the turn `h`.
pub(super) fn arc(h: HalfAngle, p: DVec3) -> Vec<DVec3> {
    figure::swept_arc(h.axis, h.theta, p)
}
