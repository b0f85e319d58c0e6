//! What the euler scene's two views show: the two triples' objects with the image of +x and
//! their own y axes, or the two interpolation paths with the trail of a body-fixed point.

use super::{Euler, Part, TRACER};
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::ui::panel::degrees3;
use crate::ui::viewport::{paint_split_lines, split_rect};
use crate::ui::widgets::{MIN_VIEW_TEXT, fit_size, fmt_num};
use crate::ui::{Theme, View};
use egui::{Align2, Ui, Vec2};
use glam::DVec3;

/// Samples along each interpolation path's drawn curve.
const PATH_SAMPLES: usize = 96;

pub(super) fn view(s: &mut Euler, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
    let theme = cx.theme;
    if s.playing {
        let last = s.last_time.replace(cx.time).unwrap_or(cx.time);
        s.t = (s.t + (cx.time - last).clamp(0.0, 0.1) * 0.25) % 1.0;
    }
    let rects = split_rect(rect, 2);
    for (i, r) in rects.iter().enumerate() {
        let mut view = cx.view(ui, egui::Id::unique(("euler view", i)), *r, Framing::default());
        view.draw.world_axes(1.7, 0.012);
        for (a, name) in ["x", "y", "z"].iter().enumerate() {
            view.label(DVec3::AXES[a] * 1.85, *name, theme.axis(a));
        }
        let title = match s.part {
            Part::Same => same_image(s, &mut view, i, &theme),
            Part::Paths => path(s, &mut view, i, &theme),
        };
        view.finish(ui);
        // Shrink the caption to fit narrow views (a 400×300 iframe holds two 200-wide views).
        let size = fit_size(r.width(), title.chars().count(), 0.62, 15.0);
        ui.painter_at(*r).text(
            r.center_bottom() - Vec2::new(0.0, 10.0),
            Align2::CENTER_BOTTOM,
            title,
            egui::FontId::monospace(size),
            theme.text(),
        );
    }
    paint_split_lines(ui, &rects, &theme);
}

/// Triple `i`'s object, where it sends +x and its own y axis; its title.
fn same_image(s: &Euler, view: &mut View, i: usize, theme: &Theme) -> String {
    // A phone's halves are 180 points wide: whole degrees where a decimal would not fit at
    // the smallest view type.
    let title = |decimals| format!("{} {}", s.seq.name(), degrees3(s.keys[i], decimals));
    let fits = |t: &String| t.chars().count() as f32 * 0.62 * MIN_VIEW_TEXT <= view.rect.width() - 8.0;
    let title = Some(title(1)).filter(fits).unwrap_or_else(|| title(0));
    if s.answers_hidden {
        // Predict, then see: the object waits unturned until the question is answered.
        view.draw.airplane(glam::DQuat::IDENTITY, 0.8, theme.foreground(), theme.accent());
        return title;
    }
    let q = s.quat(s.keys[i]);
    view.draw.airplane(q, 0.8, theme.foreground(), theme.accent());
    let img = q * DVec3::X;
    view.draw.line(DVec3::ZERO, img * 1.5, Stroke::new(theme.warning(), 3.0).on_top());
    view.draw.point(img * 1.5, theme.warning(), 12.0);
    // Narrow views (an iframe's halves) get the short form.
    let goes = if view.rect.width() < 320.0 { "+x →" } else { "+x goes to" };
    view.label_offset(
        img * 1.5,
        format!("{goes} ({}, {}, {})", fmt_num(img.x, 2), fmt_num(img.y, 2), fmt_num(img.z, 2)),
        theme.warning(),
        Vec2::new(10.0, -6.0),
        Align2::LEFT_BOTTOM,
    );
    // The object's own y axis shows that the rotations differ.
    let y = q * DVec3::Y;
    view.draw.line(DVec3::ZERO, y * 1.2, Stroke::new(theme.axis(1), 2.5).on_top());
    view.label_offset(y * 1.2, "y'", theme.axis(1), Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
    title
}

/// Path `i` at t: the tracer's curve (done part solid), the ghosts at its ends; its title.
fn path(s: &Euler, view: &mut View, i: usize, theme: &Theme) -> String {
    let q = s.path(i, s.t);
    let full: Vec<DVec3> =
        (0..=PATH_SAMPLES).map(|k| s.path(i, k as f64 / PATH_SAMPLES as f64) * TRACER * 1.1).collect();
    let done = ((s.t * PATH_SAMPLES as f64).round() as usize).min(PATH_SAMPLES);
    view.draw.polyline(&full, Stroke::new(theme.faint(), 1.5).dashed(0.08));
    view.draw.trail(&full[..=done], Stroke::new(theme.foreground(), 3.0), 0.25);
    // Ghosts a touch smaller, so where they coincide with the object they hide inside it
    // instead of z-fighting.
    for (t, c) in [(0.0, theme.key_start()), (1.0, theme.key_end())] {
        view.draw.airplane(s.path(i, t), 0.79, c.with_alpha(0.3), c.with_alpha(0.3));
    }
    view.draw.airplane(q, 0.8, theme.foreground(), theme.accent());
    view.draw.point(q * TRACER * 1.1, theme.warning(), 10.0);
    let (a, b) = (s.keys[0], s.keys[1 + i]);
    let f = |k: [f64; 3]| format!("({},{},{})", fmt_num(k[0], 0), fmt_num(k[1], 0), fmt_num(k[2], 0));
    format!("{}→{}  t={}", f(a), f(b), fmt_num(s.t, 2))
}
