//! One line-plot widget for the scenes' plots (matrix drift, slerp's speed, squad's rates): a
//! plot area inside a rect, axes with "nice" ticks, a title with units and a legend above it (or
//! beside it, where a low plot has no room), curves told apart by colour *and* line style, a
//! cursor, and marks on the x axis that a scene can grab (through [`Frame`], the data ↔ screen
//! mapping).
//!
//! Units: positions and sizes on screen are egui points; curve data, ranges, ticks, the cursor
//! and marks are in the plotted quantity's own units (data units).

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Shape, Stroke, Vec2};

use crate::render::Color;
use crate::spec::rotation::format_number_sci;
use crate::ui::Theme;
use crate::ui::theme::to_egui;
use crate::ui::widgets::fmt_num;

/// Gap between a plot's rect and its text, points.
const PAD: f32 = 6.0;
/// Length of a legend entry's line sample, points.
const SWATCH: f32 = 18.0;
/// Gap between header items (title, legend entries), points.
const ITEM_GAP: f32 = 12.0;
/// Room right of the plot area, points (the last x label may stick out half its width).
const RIGHT: f32 = 10.0;
/// Least gap (points) between two texts under the x axis.
const GAP: f32 = 5.0;
/// The smallest plot area worth drawing, points.
const MIN_AREA: Vec2 = Vec2::new(30.0, 16.0);
/// The least area height (points) a legend may wrap onto more header rows for; lower, it goes
/// into a column right of the area where that fits.
const MIN_WRAPPED_HEIGHT: f32 = 40.0;
/// The grab zone around a mark's tick under the x axis, points.
const HANDLE: Vec2 = Vec2::new(22.0, 20.0);
/// Below this rect width (points) the text is 11 points, else 13.
const NARROW: f32 = 420.0;

/// How a curve's line is drawn: the second cue beside its colour (the project's rule: colour is
/// never the only one). The legend shows the same pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineStyle {
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

impl LineStyle {
    /// Dash and gap lengths (points) for a line `width` points wide; `None` for solid. The
    /// pattern grows with the width so a thick dotted line still reads as dots.
    fn pattern(self, width: f32) -> Option<(Vec<f32>, Vec<f32>)> {
        let w = width.max(1.0);
        match self {
            LineStyle::Solid => None,
            LineStyle::Dashed => Some((vec![6.0 + w], vec![2.0 + 1.5 * w])),
            LineStyle::Dotted => Some((vec![w], vec![1.5 + 1.5 * w])),
            LineStyle::DashDot => Some((vec![6.0 + w, w], vec![1.5 + w, 1.5 + w])),
        }
    }
}

/// How the y axis maps values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    Linear,
    /// log10; values below `floor` (zero and negatives included: they have no logarithm) are
    /// drawn at `floor`.
    Log {
        floor: f64,
    },
}

impl Scale {
    /// `v` in the axis's own coordinate (the value, or its log10); `None` for NaN and ±∞.
    fn apply(self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        Some(match self {
            Scale::Linear => v,
            Scale::Log { floor } => v.max(floor).log10(),
        })
    }

    /// The inverse of [`Self::apply`].
    fn invert(self, s: f64) -> f64 {
        match self {
            Scale::Linear => s,
            Scale::Log { .. } => 10f64.powf(s),
        }
    }
}

/// One curve: `(x, y)` samples in data units, joined in order. Non-finite samples are never
/// drawn: the line breaks there.
#[derive(Clone, Debug)]
pub struct Curve {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// The line's colour (the legend's text uses the theme's legible shade of it).
    pub color: Color,
    pub style: LineStyle,
    /// Line width, points.
    pub width: f32,
    /// x (data units) where the curve is infinite, an impulse (e.g. the acceleration of a speed
    /// that jumps): a vertical line up to the plot's top, labelled ∞.
    pub impulses: Vec<f64>,
}

impl Curve {
    /// A 2-point-wide curve; an empty `name` leaves it out of the legend.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, color: Color, style: LineStyle) -> Self {
        Self { name: name.into(), points, color, style, width: 2.0, impulses: Vec::new() }
    }

    /// Line width, points.
    pub fn width(self, width: f32) -> Self {
        Self { width, ..self }
    }

    /// See [`Curve::impulses`].
    pub fn impulses(self, impulses: Vec<f64>) -> Self {
        Self { impulses, ..self }
    }
}

/// A labelled mark on the x axis (e.g. a key's time): a tick, its label under the axis in the
/// theme's legible shade of `color`, and with `guide` a faint dashed line up through the plot.
#[derive(Clone, Debug)]
pub struct Mark {
    /// Data units.
    pub x: f64,
    pub label: String,
    pub color: Color,
    pub guide: bool,
}

/// A line plot, built per frame: [`Plot::paint`] draws it, [`Plot::frame`] gives its mapping
/// without drawing (for hit tests made before the paint, as egui wants).
#[derive(Clone, Debug)]
pub struct Plot {
    title: String,
    x_title: String,
    curves: Vec<Curve>,
    y_scale: Scale,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    y_include: Vec<f64>,
    x_ticks: bool,
    legend: bool,
    cursor: Option<(f64, Option<String>)>,
    marks: Vec<Mark>,
}

/// The mapping between data and screen of a laid-out plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The plot area (inside the axes), points.
    pub area: Rect,
    pub x: Axis,
    pub y: Axis,
}

/// One axis: its ends in the axis's own coordinate (data units, or their log10 on a log axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub scale: Scale,
}

impl Axis {
    /// Where `v` (data units) sits from `lo` (0) to `hi` (1); `None` for NaN and ±∞.
    pub fn fraction(&self, v: f64) -> Option<f64> {
        self.scale.apply(v).map(|s| (s - self.lo) / (self.hi - self.lo))
    }

    /// The value (data units) at fraction `f` (the inverse of [`Self::fraction`]).
    pub fn value(&self, f: f64) -> f64 {
        self.scale.invert(self.lo + f * (self.hi - self.lo))
    }
}

impl Frame {
    /// Screen x (points) of `x` (data units); `None` for NaN and ±∞.
    pub fn x_to_screen(&self, x: f64) -> Option<f32> {
        self.x.fraction(x).map(|f| self.area.left() + self.area.width() * f as f32)
    }

    /// Data x at screen x `sx` (points).
    pub fn x_from_screen(&self, sx: f32) -> f64 {
        self.x.value(f64::from((sx - self.area.left()) / self.area.width()))
    }

    /// Screen position (points) of the sample `(x, y)` (data units); `None` if either is NaN or
    /// ±∞ (such samples are never drawn). Outside the ranges it lies outside the area.
    pub fn to_screen(&self, x: f64, y: f64) -> Option<Pos2> {
        let fy = self.y.fraction(y)?;
        Some(Pos2::new(self.x_to_screen(x)?, self.area.bottom() - self.area.height() * fy as f32))
    }

    /// The data `(x, y)` at screen position `p` (points): the inverse of [`Self::to_screen`].
    pub fn from_screen(&self, p: Pos2) -> (f64, f64) {
        let fy = (self.area.bottom() - p.y) / self.area.height();
        (self.x_from_screen(p.x), self.y.value(f64::from(fy)))
    }

    /// The zone (points) round a mark's tick at `x` (data units) that a pointer may grab, on
    /// the axis and the label under it; `None` for NaN and ±∞.
    pub fn mark_handle(&self, x: f64) -> Option<Rect> {
        let sx = self.x_to_screen(x)?;
        Some(Rect::from_center_size(Pos2::new(sx, self.area.bottom() + 8.0), HANDLE))
    }
}

/// A text of the plot laid out: where its left-top corner goes (points), its colour role.
#[derive(Clone, Debug, PartialEq)]
struct Text {
    text: String,
    at: Pos2,
    /// The ink shade of this colour, or the theme's text colour (`None`).
    ink: Option<Color>,
}

/// Where everything goes, from the rect and the text widths alone (no painter: testable).
#[derive(Clone, Debug)]
struct Layout {
    frame: Frame,
    /// Text size, points.
    font: f32,
    /// Y tick labels, right-aligned at their y (screen y, label).
    y_ticks: Vec<(f32, String)>,
    /// Everything under the x axis: tick labels, mark labels, the x title.
    bottom: Vec<Text>,
    /// Screen x of the x ticks (labelled or not).
    x_ticks: Vec<f32>,
    /// The title, and the legend entries as (curve index, left-top of the line sample).
    title: Option<Pos2>,
    legend: Vec<(usize, Pos2)>,
}

impl Plot {
    /// An empty plot; `title` names the y quantity with its unit (e.g. "speed (°/t)").
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_title: String::new(),
            curves: Vec::new(),
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            y_include: Vec::new(),
            x_ticks: true,
            legend: true,
            cursor: None,
            marks: Vec::new(),
        }
    }

    /// The x quantity's name with its unit, at the right end under the x axis.
    pub fn x_title(self, x_title: impl Into<String>) -> Self {
        Self { x_title: x_title.into(), ..self }
    }

    pub fn curve(mut self, curve: Curve) -> Self {
        self.curves.push(curve);
        self
    }

    /// log10 y axis; values below `floor` are drawn at it (see [`Scale::Log`]).
    pub fn log_y(self, floor: f64) -> Self {
        Self { y_scale: Scale::Log { floor: floor.max(f64::MIN_POSITIVE) }, ..self }
    }

    /// Fixed x range (data units); without it the x range is the data's.
    pub fn x_range(self, lo: f64, hi: f64) -> Self {
        Self { x_range: Some((lo, hi)), ..self }
    }

    /// Fixed y range (data units); without it the data's, with a margin.
    pub fn y_range(self, lo: f64, hi: f64) -> Self {
        Self { y_range: Some((lo, hi)), ..self }
    }

    /// The automatic y range reaches `y` (data units; e.g. 0 for a plot of speeds), with no
    /// margin beyond it.
    pub fn y_include(mut self, y: f64) -> Self {
        self.y_include.push(y);
        self
    }

    /// No numbered x ticks (the marks label the axis instead).
    pub fn without_x_ticks(self) -> Self {
        Self { x_ticks: false, ..self }
    }

    /// No legend (another plot beside it shows the same curves').
    pub fn without_legend(self) -> Self {
        Self { legend: false, ..self }
    }

    /// A vertical line at `x` (data units, clamped into the range), labelled at its top.
    pub fn cursor(self, x: f64, label: Option<String>) -> Self {
        Self { cursor: Some((x, label)), ..self }
    }

    pub fn mark(mut self, mark: Mark) -> Self {
        self.marks.push(mark);
        self
    }

    /// The mapping this plot gets in `rect` (points), as [`Self::paint`] will draw it; `None`
    /// where the rect is too small for a plot. Needs the context's fonts (after its first run).
    pub fn frame(&self, ctx: &egui::Context, rect: Rect) -> Option<Frame> {
        self.layout(rect, &mut |s, size| text_width(ctx, s, size)).map(|l| l.frame)
    }

    /// Paints, in place of a plot held back while a question is open, the plot's background
    /// and `note` (what brings it back): the place stays a plot's, never an empty hole.
    pub fn paint_withheld(painter: &Painter, rect: Rect, theme: &Theme, note: &str) {
        let painter = painter.with_clip_rect(painter.clip_rect().intersect(rect));
        painter.rect_filled(rect, 0.0, to_egui(theme.background()));
        let size = crate::ui::widgets::fit_size(rect.width() - 16.0, note.chars().count(), 0.5, 14.0);
        painter.text(rect.center(), egui::Align2::CENTER_CENTER, note, FontId::proportional(size), theme.text());
    }

    /// Paints the plot into `rect` (points; its background included) and returns its mapping.
    pub fn paint(&self, painter: &Painter, rect: Rect, theme: &Theme) -> Option<Frame> {
        let painter = painter.with_clip_rect(painter.clip_rect().intersect(rect));
        painter.rect_filled(rect, 0.0, to_egui(theme.background()));
        let l = self.layout(rect, &mut |s, size| text_width(painter.ctx(), s, size))?;
        let font = FontId::proportional(l.font);
        // Back to front: axes under the curves, the cursor over them, the title and legend on top.
        self.paint_axes(&painter, &l, theme, &font);
        self.paint_curves(&painter, &l, theme, &font);
        self.paint_cursor(&painter, &l, theme, &font);
        self.paint_title_and_legend(&painter, &l, theme, &font);
        Some(l.frame)
    }

    /// The marks' dashed guides, the two axes with their ticks, and everything under the x axis
    /// (tick labels, mark labels, the x title).
    fn paint_axes(&self, painter: &Painter, l: &Layout, theme: &Theme, font: &FontId) {
        let (f, area) = (l.frame, l.frame.area);
        let faint = Stroke::new(1.0, to_egui(theme.faint()));
        let ink = |c: Option<Color>| c.map_or(theme.text(), |c| theme.ink(c));
        for m in self.marks.iter().filter(|m| m.guide) {
            if let Some(x) = f.x_to_screen(m.x) {
                painter.extend(Shape::dashed_line(
                    &[Pos2::new(x, area.top()), Pos2::new(x, area.bottom())],
                    faint,
                    4.0,
                    4.0,
                ));
            }
        }
        painter.line_segment([area.left_bottom(), area.right_bottom()], faint);
        painter.line_segment([area.left_bottom(), area.left_top()], faint);
        for (y, label) in &l.y_ticks {
            painter.line_segment([Pos2::new(area.left() - 3.0, *y), Pos2::new(area.left(), *y)], faint);
            let at = Pos2::new(area.left() - 5.0, *y);
            painter.text(at, Align2::RIGHT_CENTER, label, font.clone(), theme.text());
        }
        let marks = self.marks.iter().filter_map(|m| f.x_to_screen(m.x));
        for x in l.x_ticks.iter().copied().chain(marks) {
            painter.line_segment([Pos2::new(x, area.bottom()), Pos2::new(x, area.bottom() + 3.0)], faint);
        }
        for t in &l.bottom {
            painter.text(t.at, Align2::LEFT_TOP, &t.text, font.clone(), ink(t.ink));
        }
    }

    /// The curves, each in its runs inside the range, with an "∞" impulse line at each of its
    /// impulses.
    fn paint_curves(&self, painter: &Painter, l: &Layout, theme: &Theme, font: &FontId) {
        let (f, area) = (l.frame, l.frame.area);
        // Curves stay inside the area (a fixed range may cut them), but a line on an edge shows whole.
        let curves = painter.with_clip_rect(painter.clip_rect().intersect(area.expand(3.0)));
        for c in &self.curves {
            let stroke = Stroke::new(c.width, to_egui(c.color));
            for run in screen_runs(&f, &c.points) {
                stroke_run(&curves, &run, stroke, c.style);
            }
            for x in c.impulses.iter().filter_map(|x| f.x_to_screen(*x)) {
                let tip = Pos2::new(x, area.top() + 2.0);
                stroke_run(&curves, &[Pos2::new(x, area.bottom()), tip], stroke, c.style);
                halo_text(painter, tip + Vec2::new(3.0, 0.0), Align2::LEFT_TOP, "∞", font, theme.ink(c.color), theme);
            }
        }
    }

    /// The cursor's vertical line (clamped into the range) and its label, which flips to the
    /// line's left where it would run past the area's right edge.
    fn paint_cursor(&self, painter: &Painter, l: &Layout, theme: &Theme, font: &FontId) {
        let (f, area) = (l.frame, l.frame.area);
        if let Some((x, label)) = &self.cursor
            && let Some(fx) = f.x.fraction(*x)
        {
            let sx = area.left() + area.width() * fx.clamp(0.0, 1.0) as f32;
            painter.line_segment(
                [Pos2::new(sx, area.top()), Pos2::new(sx, area.bottom())],
                Stroke::new(1.0, theme.text()),
            );
            if let Some(label) = label {
                let right = sx + 4.0 + text_width(painter.ctx(), label, l.font) > area.right();
                let (at, align) = if right {
                    (Pos2::new(sx - 4.0, area.top()), Align2::RIGHT_TOP)
                } else {
                    (Pos2::new(sx + 4.0, area.top()), Align2::LEFT_TOP)
                };
                halo_text(painter, at, align, label, font, theme.text(), theme);
            }
        }
    }

    /// The title and the legend (a line sample and the name of each curve), where the layout
    /// found room for them.
    fn paint_title_and_legend(&self, painter: &Painter, l: &Layout, theme: &Theme, font: &FontId) {
        if let Some(at) = l.title {
            painter.text(at, Align2::LEFT_TOP, &self.title, font.clone(), theme.text());
        }
        for (i, at) in &l.legend {
            let c = &self.curves[*i];
            let y = at.y + l.font * 0.6;
            let w = c.width.min(3.5);
            stroke_run(
                painter,
                &[Pos2::new(at.x, y), Pos2::new(at.x + SWATCH, y)],
                Stroke::new(w, to_egui(c.color)),
                c.style,
            );
            painter.text(
                Pos2::new(at.x + SWATCH + 4.0, at.y),
                Align2::LEFT_TOP,
                &c.name,
                font.clone(),
                theme.ink(c.color),
            );
        }
    }

    /// Lays the plot out in `rect` (points), with `measure(text, size)` the width (points) of a
    /// text at a size (points). `None` where the rect is too small for a plot area.
    fn layout(&self, rect: Rect, measure: &mut dyn FnMut(&str, f32) -> f32) -> Option<Layout> {
        let font = if rect.width() < NARROW { 11.0 } else { 13.0 };
        let has_bottom = self.x_ticks || !self.marks.is_empty() || !self.x_title.is_empty();
        // Under the axis: 3 points, a line of text (about 1.3 em tall), 1 point.
        let bottom_y = rect.bottom() - if has_bottom { 4.0 + font * 1.3 } else { PAD };
        let Header { top, title, legend, right_end } = self.header(rect, font, bottom_y, measure);
        let height = bottom_y - top;
        if height < MIN_AREA.y {
            return None;
        }
        // Y axis: its range and ticks set the labels' width, and so where the area begins.
        let y = self.y_axis();
        let y_labels = y_tick_labels(&y, height, font);
        let label_w = y_labels.iter().map(|(_, s)| measure(s, font)).fold(0.0, f32::max);
        let area =
            Rect::from_min_max(Pos2::new(rect.left() + 3.0 + label_w + 5.0, top), Pos2::new(right_end, bottom_y));
        if area.width() < MIN_AREA.x {
            return None;
        }
        let frame = Frame { area, x: self.x_axis(), y };
        let y_ticks = y_labels
            .into_iter()
            .map(|(v, s)| (area.bottom() - area.height() * ((v - y.lo) / (y.hi - y.lo)) as f32, s))
            .collect();
        let (x_ticks, tick_labels) =
            if self.x_ticks { x_tick_labels(&frame, rect, font, measure) } else { (Vec::new(), Vec::new()) };
        let bottom = self.bottom_texts(&frame, rect, font, tick_labels, measure);
        Some(Layout { frame, font, y_ticks, bottom, x_ticks, title, legend })
    }

    /// The header: the title, then the legend entries, wrapped into rows while the area keeps
    /// room; else the legend goes into a column right of the area (never over the curves), and
    /// where even that leaves no area, no legend.
    fn header(&self, rect: Rect, font: f32, bottom_y: f32, measure: &mut dyn FnMut(&str, f32) -> f32) -> Header {
        let row_h = font + 4.0;
        let named: Vec<usize> = if self.legend {
            (0..self.curves.len()).filter(|&i| !self.curves[i].name.is_empty()).collect()
        } else {
            Vec::new()
        };
        let has_title = !self.title.is_empty();
        let title_w: Vec<f32> = if has_title { vec![measure(&self.title, font)] } else { Vec::new() };
        let entry_w: Vec<f32> = named.iter().map(|&i| SWATCH + 4.0 + measure(&self.curves[i].name, font)).collect();
        let (left, right) = (rect.left() + PAD, rect.right() - PAD);
        let all: Vec<f32> = title_w.iter().chain(&entry_w).copied().collect();
        let mut header = flow(&all, left, right, ITEM_GAP);
        // (The top y label, centred on the area's top edge, needs half a line above it.)
        let top_at = |rows: usize| rect.top() + 2.0 + rows as f32 * row_h + font * 0.5 + 1.0;
        // The column runs from the rect's top, beside the title.
        let column_w = entry_w.iter().copied().fold(0.0, f32::max);
        let column_x = rect.right() - PAD / 2.0 - column_w;
        let column = rows(&header) > 1
            && bottom_y - top_at(rows(&header)) < MIN_WRAPPED_HEIGHT
            && named.len() as f32 * (font + 2.0) <= rect.height() - 4.0
            && rect.width() - column_w > 3.0 * MIN_AREA.x + 40.0;
        let dropped = !column && bottom_y - top_at(rows(&header)) < MIN_AREA.y;
        if column || dropped {
            header = flow(&title_w, left, if column { column_x - ITEM_GAP } else { right }, ITEM_GAP);
        }
        let place = |(row, x): (usize, f32)| Pos2::new(x, rect.top() + 2.0 + row as f32 * row_h);
        let title = has_title.then(|| place(header[0]));
        let (legend, right_end): (Vec<(usize, Pos2)>, f32) = if dropped {
            (Vec::new(), rect.right() - RIGHT)
        } else if column {
            let at = |k: usize| Pos2::new(column_x, rect.top() + 2.0 + k as f32 * (font + 2.0));
            (named.iter().enumerate().map(|(k, &i)| (i, at(k))).collect(), column_x - 8.0)
        } else {
            (named.iter().zip(&header[title_w.len()..]).map(|(&i, &p)| (i, place(p))).collect(), rect.right() - RIGHT)
        };
        Header { top: top_at(rows(&header)), title, legend, right_end }
    }

    /// The texts under the x axis: mark labels first, then the x title, then the tick labels
    /// that leave both room.
    fn bottom_texts(
        &self,
        frame: &Frame,
        rect: Rect,
        font: f32,
        tick_labels: Vec<(f32, f32, String)>,
        measure: &mut dyn FnMut(&str, f32) -> f32,
    ) -> Vec<Text> {
        let area = frame.area;
        let label_top = area.bottom() + 3.0;
        let mut bottom: Vec<Text> = Vec::new();
        let mut boxes: Vec<(f32, f32)> = Vec::new();
        let fits = |boxes: &[(f32, f32)], a: f32, b: f32| boxes.iter().all(|&(l, r)| b + GAP <= l || a >= r + GAP);
        for m in &self.marks {
            let Some(x) = frame.x_to_screen(m.x) else { continue };
            let w = measure(&m.label, font);
            let a = anchored(x, w, area, rect);
            if fits(&boxes, a, a + w) {
                boxes.push((a, a + w));
                bottom.push(Text { text: m.label.clone(), at: Pos2::new(a, label_top), ink: Some(m.color) });
            }
        }
        if !self.x_title.is_empty() {
            let w = measure(&self.x_title, font);
            // Right-aligned at the area's end, or just left of the last label there ("steps 80").
            let mut r = area.right();
            let last = tick_labels.iter().map(|(a, w, _)| (*a, *a + *w)).chain(boxes.iter().copied());
            if let Some((a, _)) =
                last.filter(|&(a, b)| !(r + GAP <= a || r - w >= b + GAP)).reduce(|p, q| if q.0 > p.0 { q } else { p })
            {
                r = a - GAP;
            }
            if fits(&boxes, r - w, r) && r - w >= rect.left() {
                boxes.push((r - w, r));
                bottom.push(Text { text: self.x_title.clone(), at: Pos2::new(r - w, label_top), ink: None });
            }
        }
        for (a, w, s) in tick_labels {
            if fits(&boxes, a, a + w) {
                boxes.push((a, a + w));
                bottom.push(Text { text: s, at: Pos2::new(a, label_top), ink: None });
            }
        }
        bottom
    }

    /// The x axis: the fixed range, else the data's (a zero span widened to 1).
    fn x_axis(&self) -> Axis {
        let fixed = self.x_range.filter(|(lo, hi)| lo.is_finite() && hi.is_finite() && hi > lo);
        let (lo, hi) = fixed.unwrap_or_else(|| {
            let drawn = self.curves.iter().flat_map(|c| &c.points).filter(|p| p.0.is_finite() && p.1.is_finite());
            extent(drawn.map(|p| p.0)).unwrap_or((0.0, 1.0))
        });
        let hi = if hi - lo > 1e-12 { hi } else { lo + 1.0 };
        Axis { lo, hi, scale: Scale::Linear }
    }

    /// The y axis: the fixed range, else the data's and [`Self::y_include`]'s, with a 5 %
    /// margin on the sides the data sets (linear), or out to whole decades (log).
    fn y_axis(&self) -> Axis {
        let s = self.y_scale;
        let (lo, hi) = match self.y_range {
            Some((lo, hi)) => (s.apply(lo).unwrap_or(0.0), s.apply(hi).unwrap_or(1.0)),
            None => {
                let data = extent(
                    self.curves.iter().flat_map(|c| &c.points).filter(|p| p.0.is_finite()).filter_map(|p| s.apply(p.1)),
                );
                let include = extent(self.y_include.iter().filter_map(|v| s.apply(*v)));
                let (lo, hi) = match (data, include) {
                    (Some(d), Some(i)) => (d.0.min(i.0), d.1.max(i.1)),
                    (Some(r), None) | (None, Some(r)) => r,
                    (None, None) => (0.0, 1.0),
                };
                match s {
                    Scale::Log { .. } => (lo.floor(), hi.ceil()),
                    Scale::Linear => {
                        let pinned = |v: f64| include.is_some_and(|(a, b)| v == a || v == b);
                        let m = 0.05 * (hi - lo);
                        (if pinned(lo) { lo } else { lo - m }, if pinned(hi) { hi } else { hi + m })
                    }
                }
            }
        };
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        // A flat curve still gets a range to sit in; a tiny real change (det R near 1) keeps its own.
        let min_span = match s {
            Scale::Log { .. } => 1.0,
            Scale::Linear if hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1.0) => {
                if lo == 0.0 && hi == 0.0 {
                    2.0
                } else {
                    0.2 * lo.abs().max(hi.abs())
                }
            }
            Scale::Linear => 0.0,
        };
        let grow = (min_span - (hi - lo)).max(0.0) / 2.0;
        Axis { lo: lo - grow, hi: hi + grow, scale: s }
    }
}

/// The width (points) of `text` at `size` points in the proportional font.
fn text_width(ctx: &egui::Context, text: &str, size: f32) -> f32 {
    ctx.fonts_mut(|f| f.layout_no_wrap(text.to_owned(), FontId::proportional(size), Color32::WHITE).size().x)
}

/// Smallest and largest of `values`, if any.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |r, v| Some(r.map_or((v, v), |(a, b): (f64, f64)| (a.min(v), b.max(v)))))
}

/// Lays items `widths` wide (points) out left to right from `left`, wrapping at `right`:
/// each one's (row, x). An item wider than a row gets a row of its own.
fn flow(widths: &[f32], left: f32, right: f32, gap: f32) -> Vec<(usize, f32)> {
    let (mut row, mut x) = (0, left);
    let mut out = Vec::with_capacity(widths.len());
    for &w in widths {
        if x > left && x + w > right {
            row += 1;
            x = left;
        }
        out.push((row, x));
        x += w + gap;
    }
    out
}

/// How many rows [`flow`] filled.
fn rows(placed: &[(usize, f32)]) -> usize {
    placed.last().map_or(0, |p| p.0 + 1)
}

/// The y ticks for an area `height` points tall. In a low area even two steps may crowd: then
/// every k-th tick is kept, the one nearest 0 among them.
fn y_tick_labels(y: &Axis, height: f32, font: f32) -> Vec<(f64, String)> {
    let target = ((height / (font * 2.2)) as usize).clamp(2, 8);
    let y_labels = axis_ticks(y, target);
    let [a, b, ..] = &y_labels[..] else { return y_labels };
    let spacing = height * ((b.0 - a.0) / (y.hi - y.lo)) as f32;
    let k = (font * 1.1 / spacing.max(1e-3)).ceil().max(1.0) as usize;
    let zero = (0..y_labels.len()).min_by(|i, j| y_labels[*i].0.abs().total_cmp(&y_labels[*j].0.abs())).unwrap_or(0);
    y_labels.into_iter().enumerate().filter(|(i, _)| i.abs_diff(zero) % k == 0).map(|(_, t)| t).collect()
}

/// The x ticks (screen x) and their labels (left, width, text): as many as leave a gap between
/// the widest labels, down to two.
fn x_tick_labels(
    frame: &Frame,
    rect: Rect,
    font: f32,
    measure: &mut dyn FnMut(&str, f32) -> f32,
) -> (Vec<f32>, Vec<(f32, f32, String)>) {
    let area = frame.area;
    let mut target = ((area.width() / (font * 4.0)) as usize).clamp(2, 10);
    loop {
        let ticks = axis_ticks(&frame.x, target);
        let xs: Vec<f32> = ticks.iter().filter_map(|(v, _)| frame.x_to_screen(frame.x.scale.invert(*v))).collect();
        let widths: Vec<f32> = ticks.iter().map(|(_, s)| measure(s, font)).collect();
        let spacing = xs.windows(2).map(|w| w[1] - w[0]).fold(f32::INFINITY, f32::min);
        if spacing >= widths.iter().copied().fold(0.0, f32::max) + 2.0 * GAP || target <= 2 {
            let labels = ticks
                .into_iter()
                .zip(xs.iter().zip(&widths))
                .map(|((_, s), (&x, &w))| (anchored(x, w, area, rect), w, s))
                .collect();
            return (xs, labels);
        }
        target -= 1;
    }
}

/// Where the header leaves the plot area: its top, the title's and legend entries' places, and
/// the area's right end (left of a legend column).
struct Header {
    top: f32,
    title: Option<Pos2>,
    legend: Vec<(usize, Pos2)>,
    right_end: f32,
}

/// The left edge (points) of a label `w` wide centred under `x`, kept inside `rect`; the labels
/// at the area's ends align with them (so "q0" starts where the axis does).
fn anchored(x: f32, w: f32, area: Rect, rect: Rect) -> f32 {
    let a = if (x - area.left()).abs() < 0.5 {
        x
    } else if (x - area.right()).abs() < 0.5 {
        x - w
    } else {
        x - w / 2.0
    };
    a.clamp(rect.left() + 2.0, (rect.right() - 2.0 - w).max(rect.left() + 2.0))
}

/// The ticks of `axis` (about `target` of them) in its own coordinate, with their labels.
fn axis_ticks(axis: &Axis, target: usize) -> Vec<(f64, String)> {
    match axis.scale {
        Scale::Linear => {
            let (ticks, decimals) = nice_ticks(axis.lo, axis.hi, target);
            ticks.into_iter().map(|v| (v, fmt_num(v, decimals))).collect()
        }
        Scale::Log { .. } => log_ticks(axis.lo, axis.hi, target)
            .into_iter()
            .map(|e| (f64::from(e), format_number_sci(10f64.powi(e))))
            .collect(),
    }
}

/// "Nice" ticks in `[lo, hi]`: multiples of 1, 2 or 5 × 10^n, about `target` of them, and the
/// decimals that label that step exactly. Nothing for an empty or non-finite range.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, usize) {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return (Vec::new(), 0);
    }
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let range = |step: f64| ((lo / step - 1e-9).ceil() as i64, (hi / step + 1e-9).floor() as i64);
    let count = |step: f64| range(step).1 - range(step).0 + 1;
    let steps: Vec<f64> = [0.1, 1.0, 10.0].into_iter().flat_map(|m| [1.0, 2.0, 5.0].map(|k| k * m * mag)).collect();
    // The finest step with at most target + 1 ticks; but two ticks at least, where a coarser
    // step would leave one.
    let fit = steps.iter().copied().find(|s| count(*s) <= target as i64 + 1).unwrap_or(10.0 * mag);
    let step = if count(fit) >= 2 { fit } else { steps.iter().rev().copied().find(|s| count(*s) >= 2).unwrap_or(fit) };
    let decimals = (-step.log10().floor()).clamp(0.0, 15.0) as usize;
    // k · step, not a running sum, so 0.1 + 0.2 never shows up as 0.30000000000000004.
    let (k0, k1) = range(step);
    ((k0..=k1).map(|k| k as f64 * step).collect(), decimals)
}

/// Decade ticks (exponents of 10) in `[lo, hi]` (log10 units), every 1, 2, 4, 5, 8, 10, 20… decades
/// so that at most about `target` + 1 show.
pub fn log_ticks(lo: f64, hi: f64, target: usize) -> Vec<i32> {
    if !(lo.is_finite() && hi.is_finite() && hi >= lo) {
        return Vec::new();
    }
    let (a, b) = (lo.ceil() as i32, hi.floor() as i32);
    if b < a {
        return Vec::new();
    }
    let steps = [1, 2, 4, 5, 8].into_iter().chain((1..=30).flat_map(|k| [10 * k, 20 * k, 50 * k]));
    let step = steps
        .into_iter()
        .find(|s| (b.div_euclid(*s) - (a + s - 1).div_euclid(*s)) as usize <= target)
        .unwrap_or(b - a + 1);
    (a..=b).filter(|e| e.rem_euclid(step.max(1)) == 0).collect()
}

/// The drawable pieces of a curve on screen (points): the line breaks at every sample that is
/// NaN or ±∞, which is never drawn.
fn screen_runs(frame: &Frame, points: &[(f64, f64)]) -> Vec<Vec<Pos2>> {
    let mut runs: Vec<Vec<Pos2>> = Vec::new();
    let mut run = Vec::new();
    for p in points {
        match frame.to_screen(p.0, p.1) {
            Some(s) => run.push(s),
            None if !run.is_empty() => runs.push(std::mem::take(&mut run)),
            None => {}
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Strokes the polyline `run` in `style`; a single point is a dot.
fn stroke_run(painter: &Painter, run: &[Pos2], stroke: Stroke, style: LineStyle) {
    match (run, style.pattern(stroke.width)) {
        ([p], _) => {
            painter.circle_filled(*p, stroke.width.max(2.0), stroke.color);
        }
        (_, None) => {
            painter.add(Shape::line(run.to_vec(), stroke));
        }
        (_, Some((dashes, gaps))) => {
            painter.extend(Shape::dashed_line_with_offset(run, stroke, &dashes, &gaps, 0.0));
        }
    }
}

/// `text` over the theme's halo, so it reads over the curves.
fn halo_text(painter: &Painter, at: Pos2, align: Align2, text: &str, font: &FontId, color: Color32, theme: &Theme) {
    let g = painter.layout_no_wrap(text.to_owned(), font.clone(), color);
    let r = align.anchor_size(at, g.size());
    painter.rect_filled(r.expand(1.5), 2.0, theme.halo());
    painter.galley(r.min, g, color);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Text widths as the fonts give them, about: 0.6 em a character.
    fn measure(s: &str, size: f32) -> f32 {
        s.chars().count() as f32 * size * 0.6
    }

    fn rect(w: f32, h: f32) -> Rect {
        Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(w, h))
    }

    fn blue() -> Color {
        Color::from_srgb_hex(0x0072B2)
    }

    fn line(points: Vec<(f64, f64)>) -> Curve {
        Curve::new("a", points, blue(), LineStyle::Solid)
    }

    #[test]
    fn ticks_are_nice_round_numbers_inside_the_range() {
        assert_eq!(nice_ticks(0.0, 80.0, 4), (vec![0.0, 20.0, 40.0, 60.0, 80.0], 0));
        let (t, d) = nice_ticks(0.98, 1.64, 4);
        assert_eq!(d, 1);
        let labels: Vec<String> = t.iter().map(|v| fmt_num(*v, d)).collect();
        assert_eq!(labels, ["1.0", "1.2", "1.4", "1.6"]);
        let (t, d) = nice_ticks(0.0, 1.0, 8);
        assert_eq!((t.len(), d), (6, 1));
        assert_eq!(fmt_num(t[3], d), "0.6");
        // Around zero the label is "0.0", never "-0.0".
        let (t, d) = nice_ticks(-1e-17, 1.0, 5);
        assert_eq!(fmt_num(t[0], d), "0.0");
        let (t, d) = nice_ticks(-0.3, 0.3, 6);
        assert!(t.iter().all(|v| fmt_num(*v, d) != "-0.0"), "{t:?}");
        // Huge and tiny spans.
        assert_eq!(nice_ticks(0.0, 4295.0, 3).0, vec![0.0, 2000.0, 4000.0]);
        let (t, d) = nice_ticks(1.0, 1.0 + 3e-7, 3);
        assert!(t.len() >= 2 && d == 7, "{t:?} {d}");
        // Empty, reversed, non-finite ranges: no ticks, no panic.
        for (lo, hi) in [(1.0, 1.0), (2.0, 1.0), (f64::NAN, 1.0), (0.0, f64::INFINITY)] {
            assert!(nice_ticks(lo, hi, 4).0.is_empty());
        }
    }

    #[test]
    fn log_ticks_are_whole_decades_spaced_to_fit() {
        assert_eq!(log_ticks(-16.0, 0.0, 4), vec![-16, -12, -8, -4, 0]);
        assert_eq!(log_ticks(-16.0, 0.0, 2), vec![-16, -8, 0]);
        assert_eq!(log_ticks(-16.0, 0.0, 1), vec![-10, 0]);
        assert_eq!(log_ticks(-3.0, 0.0, 8), vec![-3, -2, -1, 0]);
        assert!(log_ticks(f64::NAN, 0.0, 3).is_empty());
        let labels: Vec<String> = axis_ticks(&Axis { lo: -16.0, hi: 0.0, scale: Scale::Log { floor: 1e-16 } }, 2)
            .into_iter()
            .map(|t| t.1)
            .collect();
        assert_eq!(labels, ["1e-16", "1e-8", "1e0"]);
    }

    #[test]
    fn data_to_screen_and_back() {
        let plot = Plot::new("speed (°/t)").x_title("t").curve(line(vec![(0.0, 0.0), (0.5, 10.0), (1.0, 4.0)]));
        let f = plot.layout(rect(600.0, 200.0), &mut measure).expect("room").frame;
        assert_eq!((f.x.lo, f.x.hi), (0.0, 1.0));
        // 5 % margin on the data's sides.
        assert!((f.y.lo + 0.5).abs() < 1e-12 && (f.y.hi - 10.5).abs() < 1e-12, "{:?}", f.y);
        for (x, y) in [(0.0, 0.0), (0.25, 3.0), (1.0, 10.0), (2.0, -7.0)] {
            let p = f.to_screen(x, y).expect("finite");
            let (bx, by) = f.from_screen(p);
            assert!((bx - x).abs() < 1e-5 && (by - y).abs() < 1e-4, "({x}, {y}) -> {p:?} -> ({bx}, {by})");
        }
        let fixed = plot.clone().y_range(0.0, 20.0).layout(rect(600.0, 200.0), &mut measure).expect("room").frame;
        assert_eq!((fixed.y.lo, fixed.y.hi), (0.0, 20.0));
        let p = f.to_screen(0.0, -0.5).expect("finite");
        assert_eq!(p, f.area.left_bottom());
        assert!((f.x_from_screen(f.x_to_screen(0.7).expect("finite")) - 0.7).abs() < 1e-6);
        let h = f.mark_handle(0.5).expect("finite");
        assert!(h.contains(Pos2::new(f.area.center().x, f.area.bottom() + 5.0)));
        assert!(f.mark_handle(f64::NAN).is_none());
        // Log: decades are evenly spaced; zero sits on the floor.
        let log = Plot::new("err").log_y(1e-16).curve(line(vec![(0.0, 0.0), (1.0, 1e-3), (2.0, 0.5)]));
        let f = log.layout(rect(600.0, 200.0), &mut measure).expect("room").frame;
        assert_eq!((f.y.lo, f.y.hi), (-16.0, 0.0));
        let y = |v| f.to_screen(0.0, v).expect("finite").y;
        assert!(((y(1e-8) - y(1e-12)) - (y(1e-4) - y(1e-8))).abs() < 1e-3);
        assert_eq!(y(0.0), f.area.bottom());
        let (_, back) = f.from_screen(Pos2::new(0.0, y(1e-6)));
        assert!((back.log10() + 6.0).abs() < 1e-5, "{back}");
    }

    #[test]
    fn non_finite_samples_break_the_line_and_are_never_drawn() {
        let pts =
            vec![(0.0, 1.0), (1.0, f64::NAN), (2.0, 2.0), (3.0, 3.0), (f64::INFINITY, 1.0), (5.0, f64::NEG_INFINITY)];
        let plot = Plot::new("y").curve(line(pts.clone()));
        let f = plot.layout(rect(400.0, 200.0), &mut measure).expect("room").frame;
        // The ranges come from the finite samples only.
        assert_eq!((f.x.lo, f.x.hi), (0.0, 3.0));
        let runs = screen_runs(&f, &pts);
        assert_eq!(runs.iter().map(Vec::len).collect::<Vec<_>>(), [1, 2]);
        assert!(runs.iter().flatten().all(|p| p.x.is_finite() && p.y.is_finite()));
        assert!(screen_runs(&f, &[(f64::NAN, f64::NAN)]).is_empty());
    }

    #[test]
    fn empty_plots_lay_out_and_tiny_rects_give_none() {
        let empty = Plot::new("").x_title("t");
        let l = empty.layout(rect(300.0, 120.0), &mut measure).expect("room");
        assert_eq!((l.frame.x.lo, l.frame.x.hi), (0.0, 1.0));
        assert!(l.frame.y.hi > l.frame.y.lo);
        let flat = Plot::new("").curve(line(vec![(0.0, 0.0), (1.0, 0.0)]));
        let l = flat.layout(rect(300.0, 120.0), &mut measure).expect("room");
        assert!(l.frame.y.hi > l.frame.y.lo, "{:?}", l.frame.y);
        let nan = Plot::new("").log_y(1e-16).curve(line(vec![(f64::NAN, f64::NAN)]));
        assert!(nan.layout(rect(300.0, 120.0), &mut measure).is_some());
        assert!(empty.layout(rect(20.0, 120.0), &mut measure).is_none());
        assert!(empty.layout(rect(300.0, 10.0), &mut measure).is_none());
        assert!(empty.layout(Rect::NOTHING, &mut measure).is_none());
    }

    #[test]
    fn bottom_labels_never_overlap_and_the_legend_finds_room() {
        let marks = (0..4).map(|i| Mark { x: f64::from(i) / 3.0, label: format!("q{i}"), color: blue(), guide: true });
        let mut plot = Plot::new("angular speed (°/t)").x_title("steps").curve(line(vec![(0.0, 1.0), (1.0, 2.0)]));
        for m in marks {
            plot = plot.mark(m);
        }
        for w in [120.0, 200.0, 400.0, 640.0, 1280.0] {
            let l = plot.layout(rect(w, 150.0), &mut measure).expect("room");
            let mut spans: Vec<(f32, f32)> =
                l.bottom.iter().map(|t| (t.at.x, t.at.x + measure(&t.text, l.font))).collect();
            spans.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert!(spans.windows(2).all(|p| p[0].1 <= p[1].0), "{w}: {:?}", l.bottom);
            assert!(l.bottom.iter().any(|t| t.text == "q3"), "{w}: marks come first");
        }
        // Four entries in a low, narrow plot: a column right of the area; in a taller one, two
        // header rows. Never over the area.
        let mut crowded = Plot::new("speed (°/t)");
        for name in ["slerp", "squad", "spline", "min-acc"] {
            crowded = crowded.curve(Curve::new(name, vec![(0.0, 0.0), (1.0, 1.0)], blue(), LineStyle::Dotted));
        }
        let low = crowded.layout(rect(200.0, 90.0), &mut measure).expect("room");
        assert!(low.legend.iter().all(|(_, p)| p.x > low.frame.area.right()), "{:?}", low.legend);
        assert_eq!(low.legend.len(), 4);
        let tall = crowded.layout(rect(200.0, 200.0), &mut measure).expect("room");
        assert!(tall.legend.iter().all(|(_, p)| p.y < tall.frame.area.top()), "{:?}", tall.legend);
        assert_eq!(tall.frame.area.right(), 200.0 + 10.0 - RIGHT);
    }

    #[test]
    fn low_plots_keep_an_area_and_their_y_labels_apart() {
        // Squad's speed plot in a 400×300 embed: 199 × 66 points, four curves, five keys.
        let mut plot = Plot::new("speed (°/t)").x_range(0.0, 1.0).y_include(0.0).without_x_ticks();
        for name in ["slerp", "squad", "spline", "min-acc"] {
            plot = plot.curve(Curve::new(name, vec![(0.0, 0.0), (1.0, 630.0)], blue(), LineStyle::Dashed));
        }
        for i in 0..5 {
            plot = plot.mark(Mark { x: f64::from(i) / 4.0, label: format!("q{i}"), color: blue(), guide: i % 4 != 0 });
        }
        let l = plot.layout(rect(199.0, 66.0), &mut measure).expect("room");
        assert_eq!(l.legend.len(), 4, "the legend stays");
        assert!(l.legend.iter().all(|(_, p)| p.x > l.frame.area.right()));
        assert!(l.frame.area.height() >= 20.0, "{:?}", l.frame.area);
        for h in [40.0, 50.0, 66.0, 90.0, 150.0, 300.0] {
            let Some(l) = plot.layout(rect(300.0, h), &mut measure) else { continue };
            let ys: Vec<f32> = l.y_ticks.iter().map(|t| t.0).collect();
            assert!(ys.windows(2).all(|w| (w[0] - w[1]).abs() >= l.font), "{h}: {ys:?}");
            assert!(!ys.is_empty(), "{h}: no y label");
        }
        // With more entries than the column holds, the legend gives way before the plot does;
        // lower still, no plot.
        let more = plot.clone().curve(line(vec![(0.0, 1.0)])).curve(line(vec![(1.0, 0.0)]));
        let l = more.layout(rect(199.0, 62.0), &mut measure).expect("room");
        assert!(l.legend.is_empty() && l.title.is_some());
        assert!(more.layout(rect(199.0, 30.0), &mut measure).is_none());
    }

    #[test]
    fn painting_odd_data_does_not_panic() {
        let ctx = egui::Context::default();
        for dark in [false, true] {
            let theme = Theme { dark };
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                let r = Rect::from_min_size(Pos2::ZERO, Vec2::new(300.0, 150.0));
                let plots = [
                    Plot::new("empty"),
                    Plot::new("nan").log_y(1e-16).curve(line(vec![(f64::NAN, 1.0), (1.0, f64::INFINITY)])),
                    Plot::new("one").curve(line(vec![(1.0, 1.0)]).impulses(vec![1.0, f64::NAN])).cursor(f64::NAN, None),
                    Plot::new("styles")
                        .curve(Curve::new("dash", vec![(0.0, 0.0), (1.0, 1.0)], blue(), LineStyle::DashDot))
                        .cursor(5.0, Some("t = 5".to_owned())),
                ];
                for p in &plots {
                    let f = p.paint(ui.painter(), r, &theme);
                    assert_eq!(f, p.frame(ui.ctx(), r));
                }
                assert!(
                    Plot::new("tiny")
                        .paint(ui.painter(), Rect::from_min_size(Pos2::ZERO, Vec2::splat(8.0)), &theme)
                        .is_none()
                );
            });
            out.textures_delta.clear();
        }
    }
}
