//! The repair part: four ways back from the drifted f64 matrix to a rotation (Gram–Schmidt on
//! the columns or the rows, polar decomposition, a trip through a quaternion), which disagree:
//! their ghosts in 3-D and the table of the angles between them.

use super::{MatrixDrift, draw_affine_object, fmt_small, paint_side_backdrop, split};
use crate::math::{self, OrthoMethod};
use crate::render::Color;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::widgets::{fit_size, fmt_num};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DMat3, DVec3};

/// The repairs, in table order.
pub(crate) const METHODS: [OrthoMethod; 4] =
    [OrthoMethod::GramSchmidtColumns, OrthoMethod::GramSchmidtRows, OrthoMethod::Polar, OrthoMethod::ViaQuat];

/// Which repairs are shown as ghosts: a set of [`OrthoMethod`]s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Ghosts(u8);

impl Ghosts {
    pub(super) const ALL: Ghosts = Ghosts(0b1111);
    pub(super) const NONE: Ghosts = Ghosts(0);

    fn bit(m: OrthoMethod) -> u8 {
        match m {
            OrthoMethod::GramSchmidtColumns => 1,
            OrthoMethod::GramSchmidtRows => 2,
            OrthoMethod::Polar => 4,
            OrthoMethod::ViaQuat => 8,
        }
    }

    pub(super) fn contains(self, m: OrthoMethod) -> bool {
        self.0 & Self::bit(m) != 0
    }

    pub(super) fn with(self, m: OrthoMethod) -> Ghosts {
        Ghosts(self.0 | Self::bit(m))
    }

    fn toggle(&mut self, m: OrthoMethod) {
        self.0 ^= Self::bit(m);
    }
}

/// Short names for the table and labels.
pub(super) const SHORT: [&str; 4] = ["GS col", "GS row", "polar", "quat"];

pub(super) const LONG: [&str; 4] =
    ["Gram–Schmidt, columns", "Gram–Schmidt, rows", "Polar decomposition", "Via a quaternion"];

/// Each repair of `m`, in [`METHODS`] order (`None` where a method fails).
pub(crate) fn repairs(m: DMat3) -> [Option<DMat3>; 4] {
    METHODS.map(|method| math::orthonormalize(m, method))
}

/// Rotation angle (radians) between two rotation matrices.
pub(crate) fn matrix_angle(a: DMat3, b: DMat3) -> f64 {
    math::quat_angle_between(math::quat_from_matrix(a), math::quat_from_matrix(b))
}

/// The table the scene prints: `[i][j]` = degrees between repair `i` and repair `j`
/// (`j = 4`: the exact rotation). `None` where a repair failed.
pub(crate) fn angle_table(fixed: &[Option<DMat3>; 4], exact: DMat3) -> [[Option<f64>; 5]; 4] {
    let mut t = [[None; 5]; 4];
    for i in 0..4 {
        for j in 0..5 {
            let other = if j < 4 { fixed[j] } else { Some(exact) };
            t[i][j] = fixed[i].zip(other).map(|(a, b)| matrix_angle(a, b).to_degrees());
        }
    }
    t
}

/// The table as printed (view and panel): `·` on the diagonal.
pub(crate) fn table_cells(table: &[[Option<f64>; 5]; 4]) -> [[String; 5]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { "·".to_owned() } else { fmt_deg(table[i][j]) }))
}

/// One table cell as printed.
pub(crate) fn fmt_deg(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{}°", fmt_num(v, 2)),
        _ => "—".to_owned(),
    }
}

pub(super) fn repair_colors(theme: &Theme) -> [Color; 4] {
    [theme.key_start(), theme.key_end(), theme.axis(1), theme.axis(2)]
}

impl MatrixDrift {
    /// The drifted matrix and its repairs in 3-D beside (or over) the table of their angles.
    pub(super) fn view_repair(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let wide = rect.width() >= 560.0 && rect.width() > rect.height();
        let (view_rect, table_rect) = split(rect, wide, 0.46, 0.4);
        let m = self.sim.r64;
        let exact = self.sim.exact(self.time());
        let fixed = repairs(m);
        self.repair_view(ui, view_rect, cx, &fixed, wide);
        let painter = ui.painter_at(table_rect);
        paint_side_backdrop(&painter, table_rect, wide, &theme);
        self.repair_table(&painter, table_rect, &fixed, exact, &theme);
    }

    /// The drifted object faint, each repair shown as a ghost in its colour with its columns, and
    /// the drifted columns dashed.
    fn repair_view(&self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>, fixed: &[Option<DMat3>; 4], wide: bool) {
        let theme = cx.theme;
        let m = self.sim.r64;
        let colors = repair_colors(&theme);
        let framing = Framing::at(if wide { 5.2 } else { 6.0 });
        let mut view = cx.view(ui, egui::Id::unique("matrix-drift repair"), rect, framing);
        draw_affine_object(&mut view.draw, m, theme.foreground().with_alpha(0.18), theme.foreground().with_alpha(0.18));
        let len = 1.5;
        for (i, f) in fixed.iter().enumerate() {
            if let (true, Some(r)) = (self.fix.contains(METHODS[i]), f) {
                draw_affine_object(&mut view.draw, *r, colors[i].with_alpha(0.35), colors[i].with_alpha(0.35));
                for k in 0..3 {
                    let tip = r.col(k) * len;
                    view.draw.line(DVec3::ZERO, tip, Stroke::new(colors[i], 2.0).on_top());
                    view.draw.point(tip, colors[i], 8.0);
                }
            }
        }
        if m.is_finite() {
            for (k, name) in ["Rx", "Ry", "Rz"].iter().enumerate() {
                let tip = m.col(k) * len;
                view.draw.line(DVec3::ZERO, tip, Stroke::new(theme.foreground(), 1.5).dashed(0.06).on_top());
                view.draw.point(tip, theme.foreground(), 6.0);
                view.label_offset(
                    tip,
                    format!("drifted {name}"),
                    theme.foreground(),
                    Vec2::new(7.0, -4.0),
                    Align2::LEFT_BOTTOM,
                );
            }
        }
        view.finish(ui);
    }

    /// The table of angles between the repairs (and the exact rotation), with notes.
    fn repair_table(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        fixed: &[Option<DMat3>; 4],
        exact: DMat3,
        theme: &Theme,
    ) {
        let cells = table_cells(&angle_table(fixed, exact));
        let colors = repair_colors(theme);
        let heads = ["", "GS col", "GS row", "polar", "quat", "exact"];
        // Seven characters a column ("19.56°" and a space): the table fits beside the view at 12 points.
        let col_w = 7usize;
        let chars = 7 + col_w * 5;
        let inner = rect.shrink2(Vec2::new(10.0, 8.0));
        let size = fit_size(inner.width(), chars, 0.62, 15.0);
        let line_h = size + if rect.height() < 220.0 { 3.0 } else { 5.0 };
        let font = FontId::monospace(size);
        let text = theme.text();
        let m = self.sim.r64;
        let mut y = inner.top() + if rect.top() < 40.0 { 24.0 } else { 0.0 };
        let title =
            format!("Repairs of the drifted f64 R (step {}, det {})", self.steps, fmt_num(math::determinant(m), 3));
        let tsize = fit_size(inner.width(), title.chars().count(), 0.55, 15.0);
        painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, title, FontId::proportional(tsize), text);
        y += tsize + 4.0;
        // On its own line: beside the column heads it runs into the first one.
        painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, "angle apart:", FontId::proportional(size), text);
        y += line_h;
        let cw = size * 0.6;
        let x0 = inner.left();
        let col_x = |j: usize| x0 + cw * (7 + col_w * j) as f32;
        for (j, h) in heads.iter().enumerate().skip(1) {
            let c = if j <= 4 { theme.ink(colors[j - 1]) } else { text };
            painter.text(Pos2::new(col_x(j), y), Align2::RIGHT_TOP, *h, font.clone(), c);
        }
        y += line_h;
        for i in 0..4 {
            painter.text(Pos2::new(x0, y), Align2::LEFT_TOP, SHORT[i], font.clone(), theme.ink(colors[i]));
            for (j, cell) in cells[i].iter().enumerate() {
                painter.text(Pos2::new(col_x(j + 1), y), Align2::RIGHT_TOP, cell, font.clone(), text);
            }
            y += line_h;
        }
        y += 4.0;
        let worst = fixed.iter().flatten().map(|r| math::orthonormality_error(*r)).fold(0.0, f64::max);
        let detdev = fixed.iter().flatten().map(|r| (math::determinant(*r) - 1.0).abs()).fold(0.0, f64::max);
        let notes = [
            format!("all four: ||R^T R − I|| ≤ {}, |det − 1| ≤ {}", fmt_small(worst), fmt_small(detdev)),
            "exact = exp(t[ω]×), the rotation without drift".to_owned(),
        ];
        for n in notes {
            let s = fit_size(inner.width(), n.chars().count(), 0.55, size);
            painter.text(Pos2::new(x0, y), Align2::LEFT_TOP, n, FontId::proportional(s), text);
            y += s + 5.0;
        }
        let why = "Ghosts in the table's colours; dashed: the drifted matrix's columns. Gram–Schmidt keeps \
                   column (or row) 0's direction and bends the others to fit; polar decomposition finds the \
                   nearest rotation; the quaternion route reads mostly the skew part. Same input, four answers, \
                   and none is the exact rotation: repairing removes the shear, not the error already made.";
        if inner.bottom() - y > 3.0 * size {
            let g = painter.layout(why.to_owned(), FontId::proportional(size.min(14.0)), text, inner.width());
            if g.size().y <= inner.bottom() - y {
                painter.galley(Pos2::new(x0, y + 4.0), g, text);
            }
        }
    }
}

/// The repair part's panel: a toggle per repair's ghost, and the table of their angles.
pub(super) fn panel(s: &mut MatrixDrift, ui: &mut Ui, theme: &Theme) {
    ui.label(RichText::new("Repairs of the drifted f64 matrix (toggle the ghosts)").strong());
    let colors = repair_colors(theme);
    for i in 0..4 {
        let label = RichText::new(LONG[i]).color(theme.ink(colors[i])).strong();
        if ui.selectable_label(s.fix.contains(METHODS[i]), label).clicked() {
            s.fix.toggle(METHODS[i]);
        }
    }
    let fixed = repairs(s.sim.r64);
    let cells = table_cells(&angle_table(&fixed, s.sim.exact(s.time())));
    egui::Grid::new("repair table").striped(true).show(ui, |ui| {
        ui.label("°");
        for h in SHORT.iter().chain(["exact"].iter()) {
            ui.label(RichText::new(*h).monospace());
        }
        ui.end_row();
        for i in 0..4 {
            ui.label(RichText::new(SHORT[i]).color(theme.ink(colors[i])).monospace());
            for cell in &cells[i] {
                ui.label(RichText::new(cell).monospace());
            }
            ui.end_row();
        }
    });
    ui.label(
        RichText::new(
            "Gram–Schmidt keeps column (or row) 0's direction and bends the others; polar gives the \
             nearest rotation (Frobenius); the quaternion route depends on which diagonal Shepperd picks. \
             For a matrix with no drift all four agree.",
        )
        .small(),
    );
}
