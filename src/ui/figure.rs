//! A slide's picture as data: the scene lists *what* to show — world axes, the object and its
//! ghosts, arrows, arcs, points and labels ([`Mark`]s) for a 3-D [`View`], the lines of a text
//! [`Card`] under the views — and these drawers do the drawing, the same way in every scene.

use crate::render::Color;
use crate::render::draw::Stroke;
use crate::ui::theme::to_egui;
use crate::ui::viewport::Priority;
use crate::ui::widgets::{MIN_VIEW_TEXT, fit_size};
use crate::ui::{Theme, View};
use egui::{Align2, Color32, FontId, Pos2, Rect, Ui, Vec2};
use glam::{DQuat, DVec3};

/// Where a label sits from its point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// Centred on it.
    Centre,
    /// Above right (the usual place of a tip's or an arc's name).
    AboveRight,
    /// Below right (clear of a name above right of the same point).
    BelowRight,
    /// Moved by `offset` points, anchored by `align`.
    Offset(Vec2, Align2),
}

impl Place {
    fn offset_align(self) -> (Vec2, Align2) {
        match self {
            Place::Centre => (Vec2::ZERO, Align2::CENTER_CENTER),
            Place::AboveRight => (Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM),
            Place::BelowRight => (Vec2::new(6.0, 4.0), Align2::LEFT_TOP),
            Place::Offset(offset, align) => (offset, align),
        }
    }
}

/// A label's text, role colour, place and whether it gives way ([`Priority`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Tag {
    pub text: String,
    pub color: Color,
    pub place: Place,
    pub priority: Priority,
}

impl Tag {
    /// One of the scene's own labels at `place`.
    pub fn new(text: impl Into<String>, color: Color, place: Place) -> Self {
        Self { text: text.into(), color, place, priority: Priority::Primary }
    }

    fn put(self, view: &mut View, at: DVec3) {
        let (offset, align) = self.place.offset_align();
        match self.priority {
            Priority::Primary => view.label_offset(at, self.text, self.color, offset, align),
            Priority::Reference => view.reference_label_offset(at, self.text, self.color, offset, align),
        }
    }
}

/// How the world axes look.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxesLook {
    /// Arrows in the axis colours, lettered in them (the frame the object turns in).
    Coloured { radius: f64 },
    /// Thin faint lines with reference letters (where the axis colours mean something else).
    Faint { width: f32 },
}

/// One mark of a view's picture, drawn in the order given.
#[derive(Clone, Debug, PartialEq)]
pub enum Mark {
    /// The world axes `length` long, lettered x, y, z at `letters` from the origin.
    Axes {
        length: f64,
        letters: f64,
        look: AxesLook,
    },
    /// The object (the airplane) turned by `rotation`.
    Object {
        rotation: DQuat,
        scale: f64,
        body: Color,
        accent: Color,
    },
    /// An arrow `from` → `to`, its tag at the tip.
    Arrow {
        from: DVec3,
        to: DVec3,
        radius: f64,
        color: Color,
        tag: Option<Tag>,
    },
    Line {
        from: DVec3,
        to: DVec3,
        stroke: Stroke,
    },
    /// A polyline, its tag at the middle point (where it has more than two).
    Path {
        points: Vec<DVec3>,
        stroke: Stroke,
        tag: Option<Tag>,
    },
    Point {
        at: DVec3,
        color: Color,
        size: f32,
    },
    /// A flat unlit disc (a plane's patch).
    Disc {
        centre: DVec3,
        normal: DVec3,
        radius: f64,
        color: Color,
    },
    Circle {
        centre: DVec3,
        normal: DVec3,
        radius: f64,
        segments: usize,
        stroke: Stroke,
    },
    Label {
        at: DVec3,
        tag: Tag,
    },
    /// No label covers the ball of `radius` about `centre` (the object the picture is about):
    /// labels move off it along a leader line, or are left out ([`View::keep_labels_off`]).
    KeepClear {
        centre: DVec3,
        radius: f64,
    },
}

impl Mark {
    /// The object as a see-through ghost in one colour (a key, the start).
    pub fn ghost(rotation: DQuat, scale: f64, color: Color, alpha: f32) -> Self {
        let c = color.with_alpha(alpha);
        Mark::Object { rotation, scale, body: c, accent: c }
    }

    /// The object itself, in the theme's body and accent colours.
    pub fn object(rotation: DQuat, scale: f64, theme: &Theme) -> Self {
        Mark::Object { rotation, scale, body: theme.foreground(), accent: theme.accent() }
    }
}

/// Draws `marks` into `view`, in order.
pub fn draw(view: &mut View, marks: Vec<Mark>, theme: &Theme) {
    for m in marks {
        draw_mark(view, m, theme);
    }
}

fn draw_mark(view: &mut View, mark: Mark, theme: &Theme) {
    let d = &mut view.draw;
    match mark {
        Mark::Axes { length, letters, look } => axes(view, length, letters, look, theme),
        Mark::Object { rotation, scale, body, accent } => d.airplane(rotation, scale, body, accent),
        Mark::Arrow { from, to, radius, color, tag } => {
            d.arrow(from, to, radius, color);
            if let Some(t) = tag {
                t.put(view, to);
            }
        }
        Mark::Line { from, to, stroke } => d.line(from, to, stroke),
        Mark::Path { points, stroke, tag } => {
            d.polyline(&points, stroke);
            if let Some(t) = tag.filter(|_| points.len() > 2) {
                t.put(view, points[points.len() / 2]);
            }
        }
        Mark::Point { at, color, size } => d.point(at, color, size),
        Mark::Disc { centre, normal, radius, color } => d.disc(centre, normal, radius, color).unlit = true,
        Mark::Circle { centre, normal, radius, segments, stroke } => d.circle(centre, normal, radius, segments, stroke),
        Mark::Label { at, tag } => tag.put(view, at),
        Mark::KeepClear { centre, radius } => view.keep_labels_off(centre, radius),
    }
}

fn axes(view: &mut View, length: f64, letters: f64, look: AxesLook, theme: &Theme) {
    if let AxesLook::Coloured { radius } = look {
        view.draw.world_axes(length, radius);
    }
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        let e = DVec3::AXES[i];
        match look {
            AxesLook::Coloured { .. } => view.label(e * letters, name, theme.axis(i)),
            AxesLook::Faint { width } => {
                view.draw.line(DVec3::ZERO, e * length, Stroke::new(theme.faint(), width));
                view.reference_label(e * letters, name, theme.faint());
            }
        }
    }
}

/// The path of `p` turned by `t·angle` about the unit `axis`, `t ∈ [0, 1]` (a full turn draws
/// the whole circle). Empty when the point is on the axis or there is no turn.
pub fn swept_arc(axis: DVec3, angle: f64, p: DVec3) -> Vec<DVec3> {
    let off_axis = (p - axis * p.dot(axis)).length();
    if angle.abs() < 1e-9 || off_axis < 1e-6 {
        return Vec::new();
    }
    let n = ((angle.abs() / std::f64::consts::TAU) * 96.0).ceil().max(2.0) as usize;
    (0..=n).map(|i| DQuat::from_axis_angle(axis, angle * i as f64 / n as f64) * p).filter(|v| v.is_finite()).collect()
}

/// One line of a [`Card`]: its text, its colour (`None`: the text colour) and an optional
/// colour swatch in front.
#[derive(Clone, Debug, PartialEq)]
pub struct CardLine {
    pub text: String,
    pub color: Option<Color32>,
    pub swatch: Option<Color32>,
}

impl CardLine {
    pub fn new(text: impl Into<String>) -> Self {
        Self { text: text.into(), color: None, swatch: None }
    }

    /// The line behind a swatch of `c` (the key it is about).
    pub fn swatched(text: impl Into<String>, c: Color) -> Self {
        Self { swatch: Some(to_egui(c)), ..Self::new(text) }
    }

    /// The line in `c`.
    pub fn coloured(text: impl Into<String>, c: Color32) -> Self {
        Self { color: Some(c), ..Self::new(text) }
    }
}

/// How a card sets its lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CardLook {
    /// A swatch column before the text; the size fits the widest line as laid out and the
    /// height, at most `max` points.
    Swatched { max: f32 },
    /// No swatches; the size fits the longest line by its characters, at most `max` points.
    Plain { max: f32 },
}

/// Monospace lines on the background under the views, behind a thin rule, shrunk to fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Card {
    pub lines: Vec<CardLine>,
    pub look: CardLook,
}

/// A [`CardLook::Swatched`] card's line pitch, in ems, its inset and its swatch column (points).
const PITCH: f32 = 1.22;
const PAD: f32 = 8.0;
const SWATCH: f32 = 14.0;

/// `text` as rows that each `fits`: whole where it fits; else broken before an ` = ` (the
/// rest reads on as "= …" under it), else at a space outside brackets (a tuple stays whole),
/// else at any space; continuation rows indented. A piece that fits nowhere stays whole.
pub fn break_line(text: &str, fits: impl Fn(&str) -> bool) -> Vec<String> {
    const INDENT: &str = "    ";
    let mut rows = Vec::new();
    let mut rest = text.to_owned();
    loop {
        let lead = if rows.is_empty() { "" } else { INDENT };
        if fits(&format!("{lead}{rest}")) {
            rows.push(format!("{lead}{rest}"));
            return rows;
        }
        // Candidate breaks (byte index where the next row starts), best kind first.
        let mut depth = 0i32;
        let (mut equals, mut outside, mut spaces) = (Vec::new(), Vec::new(), Vec::new());
        for (i, c) in rest.char_indices() {
            match c {
                '(' | '[' => depth += 1,
                ')' | ']' => depth -= 1,
                ' ' if i > 0 => {
                    spaces.push(i + 1);
                    if depth <= 0 {
                        outside.push(i + 1);
                    }
                    if rest[i + 1..].starts_with("= ") {
                        equals.push(i + 1);
                    }
                }
                _ => {}
            }
        }
        let cut = [equals, outside, spaces].into_iter().find_map(|points| {
            points.into_iter().rev().find(|&b| b < rest.len() && fits(&format!("{lead}{}", rest[..b].trim_end())))
        });
        let Some(b) = cut else {
            rows.push(format!("{lead}{rest}"));
            return rows;
        };
        rows.push(format!("{lead}{}", rest[..b].trim_end()));
        rest = rest[b..].trim_start().to_owned();
    }
}

impl Card {
    /// The height (points) a card `width` points wide wants for its lines: at full size, or
    /// for a swatched card, at the size its widest line fits, with the rows that lines too
    /// long even at the smallest size break into.
    pub fn wanted_height(&self, ui: &Ui, width: f32) -> f32 {
        match self.look {
            CardLook::Swatched { max } => {
                let (size, rows) = self.swatched_rows(ui.painter(), width, None, max);
                rows.len() as f32 * size * PITCH + 2.0 * PAD
            }
            CardLook::Plain { max } => self.lines.len() as f32 * max * PITCH + 2.0 * PAD,
        }
    }

    /// Paints the card into `rect`.
    pub fn paint(&self, ui: &Ui, rect: Rect, theme: &Theme) {
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, to_egui(theme.background()));
        painter.line_segment([rect.left_top(), rect.right_top()], egui::Stroke::new(1.0, to_egui(theme.faint())));
        match self.look {
            CardLook::Swatched { max } => self.paint_swatched(&painter, rect, theme, max),
            CardLook::Plain { max } => self.paint_plain(&painter, rect, theme, max),
        }
    }

    /// A swatched card's type size and rows in `width` (and `height`, where bounded): the
    /// size that fits the widest line and the height, at most `max` and at least
    /// [`MIN_VIEW_TEXT`]; a line still too wide at that size breaks (see [`break_line`]), its
    /// swatch on its first row.
    fn swatched_rows(
        &self,
        painter: &egui::Painter,
        width: f32,
        height: Option<f32>,
        max: f32,
    ) -> (f32, Vec<CardLine>) {
        let room = width - 2.0 * PAD - SWATCH;
        let measure =
            |t: &str, size: f32| painter.layout_no_wrap(t.to_owned(), FontId::monospace(size), Color32::WHITE).size().x;
        let widest = self.lines.iter().map(|l| measure(&l.text, max)).fold(1.0f32, f32::max);
        let by_width = max * (0.96 * room / widest).min(1.0);
        let by_height = |rows: usize| height.map_or(f32::INFINITY, |h| (h - 2.0 * PAD) / (rows.max(1) as f32 * PITCH));
        let rows_at = |size: f32| -> Vec<CardLine> {
            self.lines
                .iter()
                .flat_map(|l| {
                    break_line(&l.text, |t| measure(t, size) <= room).into_iter().enumerate().map(|(i, text)| {
                        CardLine { text, color: l.color, swatch: if i == 0 { l.swatch } else { None } }
                    })
                })
                .collect()
        };
        let mut size = by_width.min(by_height(self.lines.len())).clamp(MIN_VIEW_TEXT, max.max(MIN_VIEW_TEXT));
        let mut rows = rows_at(size);
        if rows.len() > self.lines.len() && by_height(rows.len()) < size {
            size = by_height(rows.len()).clamp(MIN_VIEW_TEXT, size);
            rows = rows_at(size);
        }
        (size, rows)
    }

    fn paint_swatched(&self, painter: &egui::Painter, rect: Rect, theme: &Theme, max: f32) {
        if self.lines.is_empty() || rect.width() < 40.0 || rect.height() < 12.0 {
            return;
        }
        let (size, rows) = self.swatched_rows(painter, rect.width(), Some(rect.height()), max);
        let mut y = rect.top() + PAD;
        for l in &rows {
            if let Some(c) = l.swatch {
                let r = Rect::from_min_size(Pos2::new(rect.left() + PAD, y + size * 0.2), Vec2::new(9.0, size * 0.75));
                painter.rect_filled(r, 2.0, c);
            }
            let at = Pos2::new(rect.left() + PAD + SWATCH, y);
            painter.text(at, Align2::LEFT_TOP, &l.text, FontId::monospace(size), l.color.unwrap_or(theme.text()));
            y += size * PITCH;
        }
    }

    fn paint_plain(&self, painter: &egui::Painter, rect: Rect, theme: &Theme, max: f32) {
        let longest = self.lines.iter().map(|l| l.text.chars().count()).max().unwrap_or(1);
        let size = fit_size(rect.width() - 20.0, longest, 0.62, max);
        let mut y = rect.top() + 6.0;
        for l in &self.lines {
            let at = Pos2::new(rect.left() + 10.0, y);
            painter.text(at, Align2::LEFT_TOP, &l.text, FontId::monospace(size), l.color.unwrap_or(theme.text()));
            y += size + 5.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::break_line;

    #[test]
    fn a_long_card_line_breaks_before_an_equals_then_outside_brackets() {
        let fits = |n: usize| move |t: &str| t.chars().count() <= n;
        let line = "q2 = [v2, w2] = [(0.211, 0.316, −0.632), 0.676]";
        assert_eq!(break_line(line, fits(60)), [line]);
        assert_eq!(break_line(line, fits(40)), ["q2 = [v2, w2]", "    = [(0.211, 0.316, −0.632), 0.676]"]);
        // No equals that helps: a space outside the brackets, the tuple whole.
        assert_eq!(break_line("angle 30° (0.1, 0.2, 0.3) of", fits(26)), ["angle 30° (0.1, 0.2, 0.3)", "    of"]);
        // Nothing fits: the words stay whole, however long.
        assert_eq!(break_line("abcdefgh", fits(3)), ["abcdefgh"]);
        // Every row fits where it can.
        for row in break_line("w1w2 − v1·v2 = 0.5 − 0.25 = 0.25 and so on and so on", fits(20)) {
            assert!(row.chars().count() <= 20, "{row:?}");
        }
    }
}
