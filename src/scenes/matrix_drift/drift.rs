//! The drift part: the same spin integrated by `R += dt [ω]× R` in f32 (left) and f64
//! (right), each object with its columns against the exact rotation's and its readout, over
//! live plots of `‖RᵀR − I‖` and `det R` against the step.

use super::{MatrixDrift, Part, column_angles, draw_affine_object, draw_columns, fmt_small};
use crate::math::{self, DriftSample};
use crate::render::Color;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::spec::rotation::format_number;
use crate::ui::Theme;
use crate::ui::plot::{Curve, LineStyle, Plot};
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DMat3, DVec3};

/// One of the two drifting matrices: its precision's name and colour.
struct Drifted {
    m: DMat3,
    name: &'static str,
    color: Color,
}

impl MatrixDrift {
    /// The two drifting objects side by side over the plots, the step counter top right.
    pub(super) fn view_drift(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let plot_h = (rect.height() * 0.32).clamp(70.0, 210.0);
        let views_rect = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h));
        let plot_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - plot_h), rect.max);
        let rects = split_rect(views_rect, 2);
        let narrow = views_rect.width() < 560.0;
        for (i, r) in rects.iter().enumerate() {
            let d = self.drifted(i, &theme);
            self.drift_view(ui, *r, cx, i, &d);
            paint_readout(&ui.painter_at(*r), *r, &d, narrow, &theme);
        }
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        // Step counter over the views (top right; the title sits top left in embed mode).
        if views_rect.width() >= 900.0 {
            ui.painter_at(views_rect).text(
                views_rect.right_top() + Vec2::new(-8.0, 28.0),
                Align2::RIGHT_TOP,
                self.status(),
                FontId::monospace(13.0),
                theme.text(),
            );
        }
        self.drift_plots(ui, plot_rect, &theme);
    }

    /// View `i`'s matrix: f32 on the left, f64 on the right.
    fn drifted(&self, i: usize, theme: &Theme) -> Drifted {
        if i == 0 {
            Drifted { m: self.sim.r32.as_dmat3(), name: "f32", color: theme.key_start() }
        } else {
            Drifted { m: self.sim.r64, name: "f64", color: theme.key_end() }
        }
    }

    /// The drifted object, its columns against the exact rotation's, and ω's axis.
    fn drift_view(&self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>, i: usize, d: &Drifted) {
        let theme = cx.theme;
        let exact = self.sim.exact(self.time());
        // Frame the larger of the two drifted objects.
        let grown = self.sim.growth().max(1.0);
        let framing = Framing::at(5.5 + 2.5 * grown);
        let mut view = cx.view(ui, egui::Id::unique(("matrix-drift view", i)), rect, framing);
        draw_affine_object(&mut view.draw, d.m, theme.foreground(), d.color);
        draw_columns(&mut view, d.m, Some(exact), &theme, ["Rx", "Ry", "Rz"]);
        let w = self.omega().normalize_or(DVec3::Y);
        view.draw.line(-w * 1.9, w * 1.9, Stroke::new(theme.accent(), 1.5).dashed(0.12));
        view.label_offset(w * 1.9, "ω", theme.foreground(), Vec2::new(4.0, 0.0), Align2::LEFT_CENTER);
        view.finish(ui);
    }

    /// Step, time and dt, and whether the integration stopped.
    fn status(&self) -> String {
        format!(
            "step {}  t = {}  dt = {}{}",
            self.steps,
            fmt_num(self.time(), 3),
            format_number(self.dt),
            if self.sim.diverged { "  (stopped: R grew 2.5×)" } else { "" }
        )
    }

    /// ‖RᵀR − I‖ (log) and det R against the step, f32 and f64, det with its prediction.
    fn drift_plots(&self, ui: &Ui, rect: Rect, theme: &Theme) {
        let halves = [
            Rect::from_min_max(rect.min, Pos2::new(rect.center().x, rect.max.y)),
            Rect::from_min_max(Pos2::new(rect.center().x, rect.min.y), rect.max),
        ];
        let s32 = self.sim.series(false);
        let s64 = self.sim.series(true);
        let xs = |s: &[DriftSample], f: &dyn Fn(&DriftSample) -> f64| -> Vec<(f64, f64)> {
            s.iter().map(|p| (p.step as f64, f(p))).collect()
        };
        let narrow = rect.width() < 560.0;
        let (c32, c64) = (theme.key_start(), theme.key_end());
        // f32 wide and solid under f64 dashed: where they agree (big steps) both still show.
        let pair = |f: &dyn Fn(&DriftSample) -> f64| {
            [
                Curve::new("f32", xs(&s32, f), c32, LineStyle::Solid).width(4.5),
                Curve::new("f64", xs(&s64, f), c64, LineStyle::Dashed),
            ]
        };
        let [e32, e64] = pair(&|p| p.orthonormality_error);
        let err = Plot::new(if narrow { "||R^T R−I|| (log)" } else { "||R^T R − I|| (log scale)" })
            .x_title("steps")
            .log_y(1e-16)
            .curve(e32)
            .curve(e64);
        let k = 1.0 + self.dt * self.dt * self.omega().length_squared();
        let predicted: Vec<(f64, f64)> = s64.iter().map(|p| (p.step as f64, k.powf(p.step as f64))).collect();
        let name = if narrow { "predicted" } else { "(1 + dt²|ω|²)^n" };
        let predicted = Curve::new(name, predicted, theme.foreground(), LineStyle::Dotted);
        let [d32, d64] = pair(&|p| p.det);
        let det_x = format!("dt {} · steps", format_number(self.dt));
        let det = Plot::new("det R").x_title(det_x).curve(d32).curve(d64).curve(predicted);
        let painter = ui.painter_at(rect);
        err.paint(&painter, halves[0], theme);
        det.paint(&painter, halves[1], theme);
        let faint = egui::Stroke::new(1.0, to_egui(theme.faint()));
        painter.line_segment([rect.left_top(), rect.right_top()], faint);
        painter.line_segment(
            [halves[1].left_top() + Vec2::new(0.0, 4.0), halves[1].left_bottom() - Vec2::new(0.0, 4.0)],
            faint,
        );
    }
}

/// A drifted matrix's det, ‖RᵀR − I‖ and (with room) how far its axes are off 90°.
fn readout_lines(d: &Drifted, narrow: bool) -> Vec<String> {
    let m = d.m;
    if narrow {
        return vec![
            format!("{}  det {}", d.name, fmt_num(math::determinant(m), 3)),
            format!("||R^T R−I|| {}", fmt_small(math::orthonormality_error(m))),
        ];
    }
    let worst = column_angles(m).iter().map(|a| (a - 90.0).abs()).fold(0.0, f64::max);
    vec![
        format!("{}: det R = {}", d.name, fmt_num(math::determinant(m), 4)),
        format!("||R^T R − I|| = {}", fmt_small(math::orthonormality_error(m))),
        format!("axes off 90° by {}°", fmt_num(worst, 2)),
    ]
}

/// [`readout_lines`] at the bottom left of a view, the precision's line in its colour.
fn paint_readout(painter: &egui::Painter, r: Rect, d: &Drifted, narrow: bool, theme: &Theme) {
    let size = if narrow { 12.0 } else { 14.0 };
    let mut y = r.bottom() - 6.0;
    for line in readout_lines(d, narrow).iter().rev() {
        painter.text(
            Pos2::new(r.left() + 8.0, y),
            Align2::LEFT_BOTTOM,
            line,
            FontId::monospace(size),
            if line.starts_with(d.name) { theme.ink(d.color) } else { theme.text() },
        );
        y -= size + 3.0;
    }
}

/// The drift part's panel (under the integration's controls): f64 R, and the way on.
pub(super) fn panel(s: &mut MatrixDrift, ui: &mut Ui) {
    if ui.button("Show the repairs").clicked() {
        s.part = Part::Repair;
    }
    ui.label(RichText::new("f64 R (column-vector form)").strong());
    for row in math::to_rows(s.sim.r64) {
        crate::ui::widgets::number_row(ui, &row, 5, "");
    }
}
