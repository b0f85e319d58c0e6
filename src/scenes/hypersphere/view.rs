//! The hypersphere scene's views: step 1's three projections one dimension apart, and for
//! steps 2–6 S³ beside its companion (the object, or the base sphere of the fibres), with the
//! drags that move q on S³, turn the picture in 4-D or turn the object.

use super::picture::down_scene;
use super::{Grab, Hypersphere, NOSE, OBJECT_SCALE, TURN_START};
use crate::math;
use crate::render::Camera;
use crate::render::draw::Stroke;
use crate::scenes::{Framing, SceneCx};
use crate::spec::rotation::format_quat_spec;
use crate::ui::s3::S3Picture;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use crate::ui::{Theme, View};
use egui::{Align2, FontId, Pos2, Rect, Ui, Vec2};
use glam::{DQuat, DVec3};

/// Where step 1's projected labels go from their points.
const ABOVE: (Vec2, Align2) = (Vec2::new(0.0, -8.0), Align2::CENTER_BOTTOM);
const BELOW: (Vec2, Align2) = (Vec2::new(0.0, 8.0), Align2::CENTER_TOP);

impl Hypersphere {
    /// Step 1: circle → line, sphere → plane, S³ → space, each with the same projected point.
    pub(super) fn view_down(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let rects = split_rect(rect, 3);
        self.circle_view(ui, rects[0], cx);
        self.sphere_view(ui, rects[1], cx);
        self.s3_down_view(ui, rects[2], cx);
        crate::ui::viewport::paint_split_lines(ui, &rects, &cx.theme);
    }

    /// The circle of unit complex numbers cos θ + i sin θ (2-D rotations), w up, onto a line.
    fn circle_view(&self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let (theme, psi) = (cx.theme, self.psi());
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S1"), rect, Framing::at(5.6).oriented(DQuat::IDENTITY));
        v.draw.circle(DVec3::ZERO, DVec3::Z, 1.0, 96, Stroke::new(theme.faint(), 2.0));
        v.draw.line(DVec3::new(-2.2, 0.0, 0.0), DVec3::new(2.2, 0.0, 0.0), Stroke::new(theme.accent(), 2.0));
        let p = DVec3::new(psi.sin(), psi.cos(), 0.0);
        let hit = DVec3::new((psi * 0.5).tan(), 0.0, 0.0);
        ray(&mut v, -DVec3::Y, p, hit, &theme);
        poles(&mut v, &theme);
        let angle = format!("θ = {}°", fmt_num(psi.to_degrees(), 0));
        v.label_offset(p, angle, theme.key_start(), Vec2::new(8.0, -4.0), Align2::LEFT_BOTTOM);
        let landed = format!("tan(θ/2) = {}", fmt_num(hit.x, 2));
        v.label_offset(hit, landed, theme.key_end(), Vec2::new(0.0, 10.0), Align2::CENTER_TOP);
        v.finish(ui);
        caption_in(ui, rect, "circle → line", &theme, true);
    }

    /// The sphere onto its equatorial plane.
    fn sphere_view(&self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let (theme, psi) = (cx.theme, self.psi());
        let framing = Framing::at(5.6).oriented(Camera::default_orientation());
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S2"), rect, framing);
        v.draw.sphere(DVec3::ZERO, 1.0, theme.faint().with_alpha(0.12)).rim = 0.35;
        v.draw.disc(DVec3::ZERO, DVec3::Y, 2.0, theme.accent().with_alpha(0.12)).unlit = true;
        v.draw.circle(DVec3::ZERO, DVec3::Y, 1.0, 96, Stroke::new(theme.faint(), 1.5));
        let dir = DVec3::new(0.8, 0.0, 0.6);
        let p = DVec3::Y * psi.cos() + dir * psi.sin();
        ray(&mut v, -DVec3::Y, p, dir * (psi * 0.5).tan(), &theme);
        poles(&mut v, &theme);
        v.finish(ui);
        caption_in(ui, rect, "sphere → plane", &theme, false);
    }

    /// S³ into space: the same rule, one dimension up.
    fn s3_down_view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let (theme, psi) = (cx.theme, self.psi());
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S3 down"), rect, Framing::at(5.2));
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let q = math::quat_exp_axis(axis, psi).unwrap_or(DQuat::IDENTITY);
        down_scene(q, psi, &theme).draw(&mut v, &theme, &mut self.fibre_cache);
        v.finish(ui);
        caption_in(ui, rect, "S³ → space: v / (1 + w)", &theme, false);
    }

    /// Steps 2–6: S³ on the left, and on the right the object (2, 4, 6), the base sphere of
    /// the fibres (3) or the object turned by q(t) (5).
    pub(super) fn view_s3(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let (rects, inset) = companion_layout(rect);
        self.compact = inset;
        self.s3_view(ui, rects[0], cx);
        self.companion_view(ui, rects[1], cx);
        if inset {
            ui.painter().rect_stroke(
                rects[1],
                4.0,
                egui::Stroke::new(1.0, crate::ui::theme::to_egui(cx.theme.faint())),
                egui::StrokeKind::Outside,
            );
        } else {
            crate::ui::viewport::paint_split_lines(ui, &rects, &cx.theme);
        }
    }

    /// Whether the step lets q be dragged (on S³ or by turning the object).
    fn draggable(&self) -> bool {
        matches!(self.step, 2 | 3 | 6)
    }

    /// S³ with the step's marks; a press on q or −q grabs it (and the view does not orbit while
    /// it is held); a 4-D drag anywhere turns the picture.
    fn s3_view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let pic = self.picture();
        // Fibres reach out to radius ~2: step back to keep them in view.
        let framing = Framing::at(if matches!(self.step, 3 | 5) { 7.0 } else { 5.2 });
        self.grab = if cx.is_interactive() {
            let handles = if self.draggable() { vec![(self.rot, Grab::Q), (-self.rot, Grab::MinusQ)] } else { vec![] };
            pic.grab(ui, rect, &cx.next_camera(framing), &handles, Grab::Turn, self.grab)
        } else {
            None
        };
        let mut v = cx.view_held(ui, egui::Id::unique("hypersphere s3"), rect, framing, self.grab.is_some());
        self.drag_on_s3(&v, &pic);
        self.s3_scene(&theme).draw(&mut v, &theme, &mut self.fibre_cache);
        v.finish(ui);
    }

    /// The right view (or inset): the step's companion to the S³ picture; a drag turns the
    /// object where q can be dragged.
    fn companion_view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let draggable = self.draggable();
        let framing = if self.compact { Framing::at(4.6) } else { Framing::default() };
        let mut v = cx.view_held(ui, egui::Id::unique("hypersphere object"), rect, framing, draggable);
        if draggable
            && cx.is_interactive()
            && v.response.dragged()
            && let Some(p1) = v.response.interact_pointer_pos()
        {
            let p0 = p1 - v.response.drag_delta();
            let turn = crate::ui::viewport::world_drag_rotation(rect, &v.draw.camera, p0, p1);
            self.set_rot(turn * self.rot);
            self.push_trail();
        }
        match self.step {
            3 => self.draw_base(&mut v, &theme),
            4 => self.draw_turning_object(&mut v, &theme),
            5 => self.draw_acted_object(&mut v, &theme),
            _ => self.draw_own_object(&mut v, &theme, draggable && cx.is_interactive()),
        }
        v.finish(ui);
    }

    /// Step 3's right view: the sphere the fibres are labelled by (where the nose points), with
    /// a dot of each colour, and where q points the nose (its own fibre's label).
    fn draw_base(&self, v: &mut View, theme: &Theme) {
        v.draw.sphere(DVec3::ZERO, 1.0, theme.faint().with_alpha(0.12)).rim = 0.35;
        // The S³ view drew these fibres just before (the same cache, no new labels per frame).
        for (base, color) in self.fibre_cache.labels() {
            v.draw.point(*base, *color, 13.0);
        }
        let nose = math::quat_rotate_vector(self.rot, NOSE);
        v.draw.arrow(DVec3::ZERO, nose, 0.015, theme.foreground());
        v.draw.point(nose, theme.foreground(), 13.0);
        if self.compact {
            return;
        }
        v.label_offset(nose, "q's nose", theme.foreground(), Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
        // Under the sphere's outline as seen (screen down, not world −y: the view looks down
        // on the sphere, and a label under its world bottom would cover its near side).
        let below = v.draw.camera.world_from_camera * DVec3::NEG_Y * 1.08;
        v.reference_label_offset(below, "S²: where the nose points", theme.faint(), Vec2::ZERO, Align2::CENTER_TOP);
    }

    /// Step 4: the object turned so far about the rotation's axis, its start as a ghost.
    fn draw_turning_object(&self, v: &mut View, theme: &Theme) {
        let (angle, q) = self.turn();
        let ghost = theme.key_start().with_alpha(0.3);
        v.draw.airplane(TURN_START, OBJECT_SCALE, ghost, ghost);
        draw_object(v, q, theme);
        let axis = math::axis_angle_from_quat(self.rot).axis;
        v.draw.line(-axis * 1.6, axis * 1.6, Stroke::new(theme.foreground().with_alpha(0.6), 1.5).dashed(0.08));
        if !self.compact {
            let degrees = angle.to_degrees();
            let text = format!("object {}°, q {}°", fmt_num(degrees, 0), fmt_num(degrees * 0.5, 0));
            v.label_offset(DVec3::new(0.0, -1.3, 0.0), text, theme.foreground(), Vec2::ZERO, Align2::CENTER_TOP);
        }
    }

    /// Step 5: the object at q(t).
    fn draw_acted_object(&self, v: &mut View, theme: &Theme) {
        draw_object(v, self.acting(), theme);
        if !self.compact {
            let at = DVec3::new(0.0, -1.2, 0.0);
            v.label_offset(at, "the object at q(t)", theme.foreground(), Vec2::ZERO, Align2::CENTER_TOP);
        }
    }

    /// Steps 2 and 6: the object at the rotation, with a hint where it can be dragged.
    fn draw_own_object(&self, v: &mut View, theme: &Theme, hint: bool) {
        draw_object(v, self.rot, theme);
        if hint && !self.compact {
            let at = DVec3::new(0.0, -1.25, 0.0);
            v.reference_label_offset(at, "drag to turn", theme.faint(), Vec2::ZERO, Align2::CENTER_TOP);
        }
    }

    /// Moves the grabbed point with the pointer, in the screen plane through it, or turns the
    /// picture in 4-D.
    fn drag_on_s3(&mut self, v: &View, pic: &S3Picture) {
        let Some(grab) = self.grab else { return };
        if !v.response.dragged() {
            return;
        }
        if grab == Grab::Turn {
            self.pole = pic.turned_by_drag(&v.draw.camera, v.response.drag_delta());
            self.pole_text = format_quat_spec(self.pole);
            return;
        }
        let held = if grab == Grab::Q { self.rot } else { -self.rot };
        let Some(q) = pic.dragged(&v.draw.camera, v.size(), held, v.response.drag_delta()) else { return };
        self.set_rot(if grab == Grab::Q { q } else { -q });
        self.push_trail();
    }
}

/// The S³ view's and its companion's rects, and whether the companion is an inset: small and
/// not tall (a 400×300 iframe), S³ fills the view and the companion sits at the top right;
/// otherwise they share the view side by side (stacked on phones).
fn companion_layout(rect: Rect) -> (Vec<Rect>, bool) {
    let inset = rect.width() < 560.0 && rect.height() < rect.width() * 1.1;
    if !inset {
        return (split_rect(rect, 2), false);
    }
    let side = (rect.width().min(rect.height()) * 0.42).round();
    let corner = Rect::from_min_size(Pos2::new(rect.right() - side - 4.0, rect.top() + 4.0), Vec2::splat(side));
    (vec![rect, corner], true)
}

/// The object at `q`, with the world axes named.
fn draw_object(v: &mut View, q: DQuat, theme: &Theme) {
    v.draw.world_axes(1.3, 0.012);
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        v.label(DVec3::AXES[i] * 1.45, name, theme.axis(i));
    }
    v.draw.airplane(q, OBJECT_SCALE, theme.foreground(), theme.accent());
}

/// The projecting ray from `from` (−1) through the sphere's point `p` to where it lands.
fn ray(v: &mut View, from: DVec3, p: DVec3, hit: DVec3, theme: &Theme) {
    let far = if (p - from).length() > (hit - from).length() { p } else { hit };
    v.draw.line(from, far, Stroke::new(theme.foreground().with_alpha(0.7), 1.5).dashed(0.06));
    v.draw.point(from, theme.foreground(), 8.0);
    v.draw.point(p, theme.key_start(), 13.0);
    v.draw.point(hit, theme.key_end(), 13.0);
}

/// The projection's two poles named: 1 at the top, −1 (sent to infinity) at the bottom.
fn poles(v: &mut View, theme: &Theme) {
    let fg = theme.foreground();
    v.label_offset(DVec3::Y, "1", fg, ABOVE.0, ABOVE.1);
    v.label_offset(-DVec3::Y, "−1 → ∞", fg, BELOW.0, BELOW.1);
}

/// The name of one of step 1's views, in its top right corner; in a narrow first view, under
/// the embed's title (top left) instead.
fn caption_in(ui: &Ui, rect: Rect, text: &str, theme: &Theme, first: bool) {
    let painter = ui.painter_at(rect);
    let g = painter.layout_no_wrap(text.to_owned(), FontId::proportional(15.0), theme.text());
    let under_title = first && rect.width() < 440.0;
    let r = if under_title {
        Align2::LEFT_TOP.anchor_size(rect.left_top() + Vec2::new(10.0, 32.0), g.size())
    } else {
        Align2::RIGHT_TOP.anchor_size(rect.right_top() + Vec2::new(-8.0, 6.0), g.size())
    };
    painter.rect_filled(r.expand(2.0), 3.0, theme.halo());
    painter.galley(r.min, g, theme.text());
}
