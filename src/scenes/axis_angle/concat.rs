//! The axis-angle scene's second part: two axis-angle rotations composed (through quaternions)
//! against the naive sum of their rotation vectors `θ1 n1 + θ2 n2`, side by side, with the
//! numbers on a card under the views.

use super::{AxisAngle, fmt_vec};
use crate::math;
use crate::render::Color;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::figure::{self, AxesLook, Card, CardLine, CardLook, Mark, Place, Tag};
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Pos2, Rect, Ui, Vec2};
use glam::{DQuat, DVec3};

/// Rotation vectors are drawn at 1 unit per 90° (π/2 rad).
const UNITS_PER_RADIAN: f64 = 1.0 / std::f64::consts::FRAC_PI_2;

/// The composition "apply `first`, then `second`" and the naive guess `θ1 n1 + θ2 n2` (as a
/// rotation vector), both as quaternions.
pub(super) fn concat(keys: &[(DVec3, f64); 2]) -> Option<(DQuat, DQuat)> {
    let q1 = math::quat_from_axis_angle(keys[0].0, keys[0].1.to_radians())?;
    let q2 = math::quat_from_axis_angle(keys[1].0, keys[1].1.to_radians())?;
    let truth = math::to_canonical(math::quat_compose(q1, q2));
    let naive_vec = rotvec(keys[0]) + rotvec(keys[1]);
    let naive = math::to_canonical(math::quat_from_rotvec(naive_vec)?);
    Some((truth, naive))
}

fn rotvec(k: (DVec3, f64)) -> DVec3 {
    k.0.normalize_or(DVec3::X) * k.1.to_radians()
}

/// The two views (truth, naive) over the card of numbers.
pub(super) fn view(s: &AxisAngle, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
    let theme = cx.theme;
    let narrow = rect.width() < 560.0;
    let text_h = if narrow { 78.0 } else { 104.0 };
    let split_y = rect.max.y - text_h;
    let Some((truth, naive)) = concat(&s.keys) else { return };
    let rects = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, split_y)), 2);
    for (i, r) in rects.iter().enumerate() {
        let framing = Framing::at(if narrow { 6.8 } else { 5.6 });
        let mut view = cx.view(ui, egui::Id::unique(("axis-angle concat", i)), *r, framing);
        let mut marks = keys_marks(s, &theme);
        match (i, s.answers_hidden) {
            // The composition is the open question: the keys only, the object unturned.
            (0, true) => marks.push(Mark::object(DQuat::IDENTITY, 0.5, &theme)),
            (0, false) => marks.extend(truth_marks(truth, &theme)),
            (_, hidden) => marks.extend(naive_marks(s, (!hidden).then_some(truth), naive, &theme)),
        }
        figure::draw(&mut view, marks, &theme);
        view.finish(ui);
        let (title, color) = if i == 0 && s.answers_hidden {
            ("true: apply 1, then 2 — once you answer", theme.text())
        } else if i == 0 {
            ("true: apply 1, then 2 (q2 q1)", theme.text())
        } else {
            ("naive: add the rotation vectors", to_egui(theme.warning()))
        };
        let font = FontId::proportional(if narrow { 11.0 } else { 14.0 });
        ui.painter_at(*r).text(r.center_bottom() - Vec2::new(0.0, 6.0), Align2::CENTER_BOTTOM, title, font, color);
    }
    if let [_, r] = rects[..] {
        // A line down the left of the second view (where they stack too).
        let stroke = egui::Stroke::new(1.0, to_egui(theme.faint()));
        ui.painter().line_segment([r.left_top() - Vec2::new(1.0, 0.0), r.left_bottom() - Vec2::new(1.0, 0.0)], stroke);
    }
    let card = Card {
        lines: s.concat_lines(truth, naive, narrow),
        look: CardLook::Plain { max: if narrow { 12.0 } else { 14.0 } },
    };
    card.paint(ui, Rect::from_min_max(Pos2::new(rect.min.x, split_y), rect.max), &theme);
}

/// A rotation vector from the origin, named at its tip.
fn vector(v: DVec3, radius: f64, color: Color, name: &str) -> Mark {
    let tag = Some(Tag::new(name, color, Place::AboveRight));
    Mark::Arrow { from: DVec3::ZERO, to: v * UNITS_PER_RADIAN, radius, color, tag }
}

/// What both views show: faint axes and the two keys' rotation vectors.
fn keys_marks(s: &AxisAngle, theme: &Theme) -> Vec<Mark> {
    vec![
        Mark::Axes { length: 1.5, letters: 1.62, look: AxesLook::Faint { width: 1.5 } },
        vector(rotvec(s.keys[0]), 0.02, theme.key_start(), "θ1 n1"),
        vector(rotvec(s.keys[1]), 0.02, theme.key_end(), "θ2 n2"),
    ]
}

/// The truth: the object turned by q2 q1, and its rotation vector.
fn truth_marks(truth: DQuat, theme: &Theme) -> Vec<Mark> {
    vec![
        Mark::object(truth, 0.5, theme),
        vector(math::rotvec_from_quat(truth), 0.026, theme.foreground(), "θ n of q2 q1"),
    ]
}

/// The naive sum: its object over a ghost of the truth, the parallelogram of the sum, and the
/// truth's rotation vector dashed (no truth while it is the open question's answer).
fn naive_marks(s: &AxisAngle, truth: Option<DQuat>, naive: DQuat, theme: &Theme) -> Vec<Mark> {
    let k = UNITS_PER_RADIAN;
    let (r1, r2) = (rotvec(s.keys[0]), rotvec(s.keys[1]));
    let (a1, a2, sum) = (r1 * k, r2 * k, (r1 + r2) * k);
    let fg = theme.foreground();
    let dashed = |c: Color, w: f32| Stroke::new(c, w).dashed(0.06);
    let mut marks = vec![
        Mark::Object { rotation: naive, scale: 0.5, body: theme.accent(), accent: theme.faint() },
        Mark::Line { from: a1, to: sum, stroke: dashed(theme.key_end(), 1.5) },
        Mark::Line { from: a2, to: sum, stroke: dashed(theme.key_start(), 1.5) },
        vector(r1 + r2, 0.026, theme.warning(), "θ1 n1 + θ2 n2"),
    ];
    if let Some(truth) = truth {
        let at = math::rotvec_from_quat(truth) * k;
        marks.insert(1, Mark::ghost(truth, 0.49, fg, 0.25));
        marks.push(Mark::Line { from: DVec3::ZERO, to: at, stroke: dashed(fg, 2.0) });
        marks.push(Mark::Label { at, tag: Tag::new("truth", fg, Place::BelowRight) });
    }
    marks
}

impl AxisAngle {
    /// The concatenation readout (also checked by the tests).
    pub(super) fn concat_lines(&self, truth: DQuat, naive: DQuat, narrow: bool) -> Vec<CardLine> {
        let about = |q: DQuat| {
            let aa = math::axis_angle_from_quat(q);
            format!("{}° about {}", fmt_num(aa.angle.to_degrees(), 1), fmt_vec(aa.axis, 3))
        };
        let key = |k: (DVec3, f64)| format!("{}° about {}", fmt_num(k.1, 1), fmt_vec(k.0.normalize_or(DVec3::X), 3));
        let off = math::quat_angle_between(truth, naive).to_degrees();
        let dark = egui::Color32::from_rgb(0xE6, 0x9F, 0x00);
        let sky = egui::Color32::from_rgb(0x56, 0xB4, 0xE9);
        let warn = egui::Color32::from_rgb(0xCC, 0x79, 0xA7);
        let texts = if narrow {
            [
                format!("1: {}", key(self.keys[0])),
                format!("2: {}", key(self.keys[1])),
                format!("q2 q1: {}", about(truth)),
                format!("naive sum is {}° off", fmt_num(off, 1)),
            ]
        } else {
            [
                format!("first:   {}", key(self.keys[0])),
                format!("then:    {}", key(self.keys[1])),
                format!("q2 q1:   {}", about(truth)),
                format!("naive θ1 n1 + θ2 n2: {}   {}° from the truth", about(naive), fmt_num(off, 1)),
            ]
        };
        let [first, then, composed, naive] = texts;
        if self.answers_hidden {
            return vec![
                CardLine::coloured(first, dark),
                CardLine::coloured(then, sky),
                CardLine::new("q2 q1: once you answer".to_owned()),
            ];
        }
        vec![
            CardLine::coloured(first, dark),
            CardLine::coloured(then, sky),
            CardLine::new(composed),
            CardLine::coloured(naive, warn),
        ]
    }
}
