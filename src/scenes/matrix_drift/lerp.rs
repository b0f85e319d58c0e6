//! The lerp part: two rotation matrices R0, R1 and their entry-by-entry lerp M(t), which is
//! no rotation (it shrinks and shears; slerp's rotation at the same t is dashed), with its
//! numbers and a plot of ‖MᵀM − I‖ and det M over t.

use super::{MatrixDrift, OBJECT_SCALE, column_angles, draw_affine_object, draw_columns, paint_side_backdrop, split};
use crate::math;
use crate::scenes::{Framing, SceneCx};
use crate::ui::Theme;
use crate::ui::plot::{Curve, LineStyle, Plot};
use crate::ui::widgets::{KeyField, fit_size, fmt_num, key_editor};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DMat3, DVec3};

impl MatrixDrift {
    /// The 3-D view beside (or over) the numbers and the plot.
    pub(super) fn view_lerp(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let wide = rect.width() > rect.height() * 1.2;
        let (view_rect, plot_rect) = split(rect, wide, 0.55, 0.55);
        let m = self.lerp_matrix(self.t);
        self.lerp_view(ui, view_rect, cx, m);
        let painter = ui.painter_at(plot_rect);
        paint_side_backdrop(&painter, plot_rect, wide, &theme);
        // Numbers at t, then the plot over t.
        let narrow = plot_rect.width() < 300.0;
        let lines = self.lerp_lines(m, narrow);
        let inner = plot_rect.shrink2(Vec2::new(10.0, 6.0));
        let longest = lines.iter().map(|l| l.chars().count()).max().unwrap_or(1);
        let size = fit_size(inner.width(), longest, 0.62, 14.0);
        let mut y = inner.top() + if wide && plot_rect.top() < 40.0 { 24.0 } else { 0.0 };
        for l in &lines {
            painter.text(Pos2::new(inner.left(), y), Align2::LEFT_TOP, l, FontId::monospace(size), theme.text());
            y += size + 4.0;
        }
        let graph = Rect::from_min_max(Pos2::new(plot_rect.left(), y + 2.0), plot_rect.max);
        if self.answers_hidden {
            Plot::paint_withheld(&painter, graph, &theme, "The plot over t comes back once you answer.");
        } else if graph.height() > 50.0 {
            self.lerp_plot(narrow, &theme).paint(&painter, graph, &theme);
        }
    }

    /// R0 and R1 as ghosts, M(t) solid with its columns (slerp's dashed).
    fn lerp_view(&self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>, m: DMat3) {
        let theme = cx.theme;
        let mut view = cx.view(ui, egui::Id::unique("matrix-drift lerp"), rect, Framing::at(5.5));
        let (a, b) = (math::matrix_from_quat(self.from), math::matrix_from_quat(self.to));
        draw_affine_object(&mut view.draw, a, theme.key_start().with_alpha(0.3), theme.key_start().with_alpha(0.3));
        draw_affine_object(&mut view.draw, b, theme.key_end().with_alpha(0.3), theme.key_end().with_alpha(0.3));
        draw_affine_object(&mut view.draw, m, theme.foreground(), theme.accent());
        let slerp = math::matrix_from_quat(math::slerp(self.from, self.to, self.t));
        draw_columns(&mut view, m, Some(slerp), &theme, ["Mx", "My", "Mz"]);
        let nose = DVec3::X * OBJECT_SCALE * 1.3;
        for (r, name, c) in [(a, "R0", theme.key_start()), (b, "R1", theme.key_end())] {
            let tip = r * nose;
            view.draw.point(tip, c, 9.0);
            view.label_offset(tip, name, c, Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
        }
        view.finish(ui);
    }

    /// M(t)'s numbers: how far from a rotation it is, its columns' lengths and angles.
    fn lerp_lines(&self, m: DMat3, narrow: bool) -> Vec<String> {
        let ca = column_angles(m);
        if narrow {
            return vec![
                format!("t = {}", fmt_num(self.t, 3)),
                format!("||M^T M−I|| {}", fmt_num(math::orthonormality_error(m), 3)),
                format!("det M {}", fmt_num(math::determinant(m), 3)),
                format!("∠ {}° {}° {}°", fmt_num(ca[0], 1), fmt_num(ca[1], 1), fmt_num(ca[2], 1)),
            ];
        }
        vec![
            format!("M(t) = (1 − t) R0 + t R1,  t = {}", fmt_num(self.t, 3)),
            format!(
                "||M^T M − I|| = {}   det M = {}",
                fmt_num(math::orthonormality_error(m), 4),
                fmt_num(math::determinant(m), 4)
            ),
            format!(
                "columns |Mx| {} |My| {} |Mz| {}",
                fmt_num(m.col(0).length(), 3),
                fmt_num(m.col(1).length(), 3),
                fmt_num(m.col(2).length(), 3)
            ),
            format!("angles Mx∠My {}°  My∠Mz {}°  Mx∠Mz {}°", fmt_num(ca[0], 1), fmt_num(ca[1], 1), fmt_num(ca[2], 1)),
            "dashed: slerp's rotation at the same t".to_owned(),
        ]
    }

    /// ‖MᵀM − I‖ and det M over t, the cursor at t.
    fn lerp_plot(&self, narrow: bool, theme: &Theme) -> Plot {
        let over_t = |f: fn(DMat3) -> f64| -> Vec<(f64, f64)> {
            (0..=64).map(|k| k as f64 / 64.0).map(|t| (t, f(self.lerp_matrix(t)))).collect()
        };
        Plot::new("")
            .x_title("t")
            .x_range(0.0, 1.0)
            .y_include(0.0)
            .curve(Curve::new(
                if narrow { "||M^T M−I||" } else { "||M^T M − I||" },
                over_t(math::orthonormality_error),
                theme.warning(),
                LineStyle::Solid,
            ))
            .curve(Curve::new(
                if narrow { "det" } else { "det M" },
                over_t(math::determinant),
                theme.foreground(),
                LineStyle::Dashed,
            ))
            .cursor(self.t, None)
    }
}

/// The lerp part's panel (under the t slider): the two keys, M(t) and what it shows.
pub(super) fn panel(s: &mut MatrixDrift, ui: &mut Ui, theme: &Theme) {
    let fields = [
        KeyField { name: "R0", color: Some(theme.key_start()), text: &mut s.from_text },
        KeyField { name: "R1", color: Some(theme.key_end()), text: &mut s.to_text },
    ];
    let title = "Keys R0, R1 (any spec, Enter to apply)";
    if let Some([a, b]) = key_editor(ui, theme, title, fields, crate::spec::rotation::parse_rotation, &mut s.text_error)
    {
        s.from = math::to_canonical(a.quat);
        s.to = math::to_canonical(b.quat);
    }
    let m = s.lerp_matrix(s.t);
    ui.label(RichText::new("M(t) = (1 − t) R0 + t R1").strong());
    for row in math::to_rows(m) {
        crate::ui::widgets::number_row(ui, &row, 4, "");
    }
    ui.label(
        RichText::new(format!(
            "||M^T M − I|| = {}, det M = {}",
            fmt_num(math::orthonormality_error(m), 4),
            fmt_num(math::determinant(m), 4)
        ))
        .monospace(),
    );
    ui.label(
        "Entry-by-entry lerp cuts the chord between the two matrices: the object shrinks and shears \
         (the dashed axes are slerp's rotation at the same t). Between R and a half-turn from it, \
         M(½) is singular.",
    );
}
