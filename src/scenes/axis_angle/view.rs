//! The axis-angle scene's Rodrigues view: the construction up to the current step as marks,
//! the step's title and formula at the foot, and its numbers top right where there is room.

use super::{AxisAngle, Drawn, Role, fmt_vec};
use crate::math::RodriguesPieces;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::figure::{self, AxesLook, Mark, Place, Tag};
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Pos2, Rect, Ui, Vec2};
use glam::DVec3;

/// The construction, framed on its middle, with its captions over it.
pub(super) fn view(s: &AxisAngle, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
    let theme = cx.theme;
    let extent = s.r.length().max(1.0);
    // Look at the middle of the construction (the circle sits up the axis).
    let target = s.pieces().map_or(DVec3::ZERO, |p| 0.5 * p.r_par);
    let framing = Framing::at(4.2 * extent).looking_at(target);
    let mut view = cx.view(ui, egui::Id::unique("axis-angle view"), rect, framing);
    figure::draw(&mut view, marks(s, &theme), &theme);
    view.finish(ui);
    captions(s, ui, rect, &theme);
    // Only where there is room beside the construction (the panel lists them always).
    if let Some(p) = s.pieces().filter(|_| rect.width() >= 900.0) {
        numbers(s, &p, ui, rect, &theme);
    }
}

/// Faint world axes (the axis colours are taken by the roles here), then the construction.
fn marks(s: &AxisAngle, theme: &Theme) -> Vec<Mark> {
    let mut marks = vec![Mark::Axes { length: 1.1, letters: 1.2, look: AxesLook::Faint { width: 1.5 } }];
    let Some(p) = s.pieces() else { return marks };
    let fg = theme.foreground();
    marks.push(Mark::Line {
        from: -p.n * 1.9,
        to: p.n * 1.9,
        stroke: Stroke::new(fg.with_alpha(0.6), 1.5).dashed(0.1),
    });
    if s.step >= 1 {
        // r's projection onto the axis.
        marks.push(Mark::Line { from: p.r, to: p.r_par, stroke: Stroke::new(theme.faint(), 1.5).dashed(0.05) });
    }
    if s.step >= 4 && p.r_perp.length() > 1e-6 {
        marks.extend(sweep(s, &p, theme));
    }
    if s.step >= 3 && p.r_perp.length() > 1e-6 {
        // Right-angle mark between r_perp and v.
        let (a, b) = (p.r_perp.normalize() * 0.12, p.v.normalize() * 0.12);
        let points = vec![p.r_par + a, p.r_par + a + b, p.r_par + b];
        marks.push(Mark::Path { points, stroke: Stroke::new(fg, 1.5), tag: None });
    }
    for item in s.drawn() {
        marks.extend(vector(item, theme));
    }
    marks
}

/// The circle r_perp sweeps about n, and the arc from 0 to θ along it.
fn sweep(s: &AxisAngle, p: &RodriguesPieces, theme: &Theme) -> Vec<Mark> {
    let radius = p.r_perp.length();
    let (centre, normal) = (p.r_par, p.n);
    let n_arc = 64;
    let arc: Vec<DVec3> = (0..=n_arc)
        .map(|k| {
            let a = p.theta * k as f64 / n_arc as f64;
            p.r_par + a.cos() * p.r_perp + a.sin() * p.v
        })
        .collect();
    let mid = s.theta_deg.to_radians() * 0.5;
    let at = p.r_par + (mid.cos() * p.r_perp + mid.sin() * p.v) * 1.12;
    let theta = Tag::new(format!("θ = {}°", fmt_num(s.theta_deg, 1)), theme.foreground(), Place::Centre);
    vec![
        Mark::Disc { centre, normal, radius, color: theme.faint().with_alpha(0.12) },
        Mark::Circle { centre, normal, radius, segments: 96, stroke: Stroke::new(theme.faint(), 1.5) },
        Mark::Path { points: arc, stroke: Stroke::new(theme.foreground(), 3.0), tag: None },
        Mark::Label { at, tag: theta },
    ]
}

/// One vector of the construction: the two terms of the sum dashed, the others arrows; its
/// name where it does not crowd the others.
fn vector(item: Drawn, theme: &Theme) -> Vec<Mark> {
    let (from, to, color) = (item.from, item.to, item.role.color(theme));
    let mut marks = vec![match item.role {
        Role::CosTerm | Role::SinTerm => Mark::Line { from, to, stroke: Stroke::new(color, 2.5).dashed(0.06).on_top() },
        Role::Result => Mark::Arrow { from, to, radius: 0.016, color, tag: None },
        _ => Mark::Arrow { from, to, radius: 0.012, color, tag: None },
    }];
    if (to - from).length() > 1e-6 {
        let mid = 0.5 * (from + to);
        let (at, place) = match item.role {
            Role::CosTerm => (mid, Place::Offset(Vec2::new(0.0, 14.0), Align2::CENTER_TOP)),
            Role::SinTerm => (mid, Place::Offset(Vec2::new(8.0, 0.0), Align2::LEFT_CENTER)),
            Role::RPar => (mid, Place::Offset(Vec2::new(-8.0, 0.0), Align2::RIGHT_CENTER)),
            Role::R => (to, Place::BelowRight),
            Role::Axis | Role::RPerp | Role::V | Role::Result => (to, Place::AboveRight),
        };
        marks.push(Mark::Label { at, tag: Tag::new(item.role.label(), color, place) });
    }
    marks
}

/// The step's formula at the foot, its title above, and on step 3 the note on the slide.
fn captions(s: &AxisAngle, ui: &Ui, rect: Rect, theme: &Theme) {
    let painter = ui.painter_at(rect);
    let narrow = rect.width() < 560.0;
    let (title, formula) = s.step_text();
    let big = if narrow { 13.0 } else { 17.0 };
    let text = theme.text();
    let halo_text = |y: f32, s: String, font: FontId| {
        let g = painter.layout_no_wrap(s, font, text);
        let r = Align2::CENTER_BOTTOM.anchor_size(Pos2::new(rect.center().x, y), g.size());
        painter.rect_filled(r.expand(2.0), 3.0, theme.halo());
        painter.galley(r.min, g, text);
    };
    let mut y = rect.bottom() - 8.0;
    halo_text(y, formula.to_owned(), FontId::monospace(big));
    y -= big + 6.0;
    halo_text(y, format!("{title}  ({}/4)", s.step), FontId::proportional(big - 2.0));
    if s.step == 3 {
        y -= big + 4.0;
        let note = "(the slide's \"v = r_k × r_?\" means n × r_perp)".to_owned();
        halo_text(y, note, FontId::proportional(if narrow { 11.0 } else { 13.0 }));
    }
}

/// n, θ, r and the pieces shown so far, top right (the title sits top left in embed mode).
fn numbers(s: &AxisAngle, p: &RodriguesPieces, ui: &Ui, rect: Rect, theme: &Theme) {
    let n_deg = format!("n = {}, θ = {}°", fmt_vec(p.n, 3), fmt_num(s.theta_deg, 1));
    let mut lines = vec![(n_deg, theme.foreground()), (format!("r = {}", fmt_vec(p.r, 3)), Role::R.color(theme))];
    let shown = [(1, Role::RPar, p.r_par), (2, Role::RPerp, p.r_perp), (3, Role::V, p.v), (4, Role::Result, p.result)];
    for (step, role, v) in shown {
        // While a question is open only what it gives: n, θ and r.
        if s.step >= step && !s.answers_hidden {
            let name = if role == Role::Result { "R r" } else { role.label().split(' ').next().unwrap_or("") };
            lines.push((format!("{name} = {}", fmt_vec(v, 3)), role.color(theme)));
        }
    }
    let painter = ui.painter_at(rect);
    let size = if rect.width() < 560.0 { 10.0 } else { 13.0 };
    let mut y = rect.top() + 30.0;
    for (l, c) in lines {
        let g = painter.layout_no_wrap(l, FontId::monospace(size), theme.ink(c));
        let r = Align2::RIGHT_TOP.anchor_size(Pos2::new(rect.right() - 8.0, y), g.size());
        painter.rect_filled(r.expand(1.0), 2.0, theme.halo());
        painter.galley(r.min, g, theme.ink(c));
        y += size + 4.0;
    }
}
