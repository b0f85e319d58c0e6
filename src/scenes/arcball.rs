//! `arcball`: turning an object with the mouse (slide "Quaternion Code": camera control,
//! `gltb.c`). Shoemake's arcball and the gltb.c-style trackball side by side, fed the same drag.
//! The arcball turns by *twice* the arc the pointer sweeps on the ball and is path independent,
//! so a closed drag loop brings the object home; the gltb trackball does not.
//!
//! URL keys: `rot` is the objects' orientation: one spec for both views, or two joined by `;`
//! (`arcball;gltb`). With `loop=1` it is the orientation *before* the scripted closed loop, and
//! the views show the loop's result (`play=1` plays it). `axis=x|y|z` constrains drags to turn
//! about that world axis (Shoemake's constraint: sphere points projected onto the plane ⟂ the
//! axis); `axis=none` is free. `cam` is the app's camera: the views look through it but never
//! orbit here (drags turn the objects). `ghost` is a target orientation drawn translucent in
//! both views (the `arcball-ghost` exercise's): the object matches it when the two coincide.

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math;
use crate::render::Camera;
use crate::spec::hash::HashState;
use crate::spec::rotation::format_quat_spec;
use crate::ui::theme::to_egui;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fit_size;
use crate::ui::widgets::fmt_num;
use crate::ui::{Theme, View};
use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec2, DVec3};
use std::f64::consts::TAU;

pub static INFO: SceneInfo = SceneInfo {
    name: "arcball",
    title: "Virtual trackballs: arcball and gltb.c",
    tab: "Arcball",
    slides: "Quaternion Code (camera control, gltb.c)",
    caption: "Drag in either view: both objects get the same drag. Left, Shoemake's arcball: the \
              pointer's screen point is lifted onto the ball, and a drag from p0 to p1 turns the \
              object by twice the arc p0 → p1 (q = p1 p0*), so only the end points matter and a \
              closed loop brings the object home. Right, the gltb.c trackball (Nate Robins, after \
              SGI's trackball.c): axis p0 × p1, 90° per ball radius of motion, summed step by \
              step: a closed loop leaves it turned. Run the closed loop to compare; constrain to \
              x, y or z to turn about one world axis only.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Arcball>] = &[
    Key {
        name: "rot",
        read: |s, v, w| {
            let list = state::rotation_list(v, w)?;
            if !(1..=2).contains(&list.len()) {
                return Err(format!("one spec (both views) or two joined by ';' (arcball;gltb), got {}", list.len()));
            }
            let (a, b) = (math::to_canonical(list[0].quat), math::to_canonical(list[list.len() - 1].quat));
            s.rot = [a, b];
            s.trace_start = s.rot;
            s.loop_start = s.rot;
            Ok(())
        },
        write: |s| Some(Arcball::set_rot_spec(if s.loop_shown() { s.loop_start } else { s.rot })),
    },
    Key {
        name: "axis",
        read: |s, v, _| {
            let a = state::choice(v, &["none", "x", "y", "z"])?;
            state::set(&mut s.axis, ["x", "y", "z"].iter().position(|n| *n == a))
        },
        write: |s| Some(s.axis.map_or("none", |i| ["x", "y", "z"][i]).to_owned()),
    },
    Key {
        name: "loop",
        read: |s, v, _| {
            if state::flag(v)? {
                s.run = LoopRun::Pending;
            }
            Ok(())
        },
        write: |s| state::write_flag(s.loop_shown()),
    },
    // The target to drag onto: without it, "match the ghost" would have nothing to look at.
    Key {
        name: "ghost",
        read: |s, v, w| state::set(&mut s.ghost, Some(math::to_canonical(state::rotation(v, w)?))),
        write: |s| s.ghost.map(format_quat_spec),
    },
    // Plays the loop (with `loop=1`).
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.play_requested, state::flag(v)? && s.run == LoopRun::Pending),
        write: |s| {
            state::write_flag(
                matches!(s.run, LoopRun::Playing { .. }) || (s.run == LoopRun::Pending && s.play_requested),
            )
        },
    },
];

/// The scripted closed loop, in ball coordinates (unit = ball radius, y up).
const LOOP_CENTRE: DVec2 = DVec2::new(0.25, 0.1);
const LOOP_RADIUS: f64 = 0.55;
const LOOP_STEPS: usize = 180;
/// Seconds the loop takes when played.
const LOOP_SECONDS: f64 = 4.0;
/// Ball radius as a fraction of half the view's smaller side.
const BALL_FRACTION: f32 = 0.86;
const CAMERA_DISTANCE: f64 = 7.0;
/// Longest drag trace kept for drawing.
const MAX_TRACE: usize = 4000;

/// The two trackballs (index into the per-view arrays).
const ARCBALL: usize = 0;
const GLTB: usize = 1;

/// The scripted closed loop: a circle, its last point exactly its first.
pub(crate) fn loop_path() -> Vec<DVec2> {
    let mut pts: Vec<DVec2> = (0..LOOP_STEPS)
        .map(|k| {
            let a = k as f64 / LOOP_STEPS as f64 * TAU;
            LOOP_CENTRE + LOOP_RADIUS * DVec2::new(a.cos(), a.sin())
        })
        .collect();
    pts.push(pts[0]);
    pts
}

/// Composes one view-frame increment `d` into the world orientation `q`: `q = (C d C⁻¹) q`,
/// `C` = the camera's `world_from_camera` (as the viewport's `world_drag_rotation`).
fn compose(q: DQuat, d: DQuat, cam: DQuat) -> DQuat {
    let n = (math::quat_in_frame(cam, d) * q).normalize();
    if n.is_finite() { n } else { q }
}

/// Feeds the screen path `path` (ball coordinates) through both trackballs from `start`,
/// composing each step's increment as `q = drag * q`. Returns `[arcball, gltb]`.
pub(crate) fn run_path(path: &[DVec2], start: [DQuat; 2], axis: Option<DVec3>, cam: DQuat) -> [DQuat; 2] {
    let mut q = start;
    for w in path.windows(2) {
        q[ARCBALL] = compose(q[ARCBALL], math::quat_from_arcball_drag_about(w[0], w[1], axis), cam);
        q[GLTB] = compose(q[GLTB], math::quat_from_gltb_drag_about(w[0], w[1], axis), cam);
    }
    q
}

/// The on-screen ball of one view: centre and radius in points.
#[derive(Clone, Copy, Debug)]
struct Ball {
    centre: Pos2,
    radius: f32,
}

impl Ball {
    /// The ball of a view over `rect` that the user zoomed by `zoom` (1: the scene's size).
    fn of(rect: Rect, zoom: f64) -> Self {
        let radius = 0.5 * BALL_FRACTION * rect.width().min(rect.height()) * zoom as f32;
        Self { centre: rect.center(), radius: radius.max(8.0) }
    }

    /// Screen point → ball coordinates (y up, unit = radius).
    fn to_ball(self, p: Pos2) -> DVec2 {
        let d = (p - self.centre) / self.radius;
        DVec2::new(f64::from(d.x), -f64::from(d.y))
    }

    /// Ball coordinates (or a view-frame sphere point's x, y) → screen.
    fn to_screen(self, x: f64, y: f64) -> Pos2 {
        self.centre + Vec2::new(x as f32, -y as f32) * self.radius
    }

    /// World radius of a sphere at the origin whose silhouette is this ball, seen by `cam`.
    fn world_radius(self, cam: &Camera, rect: Rect) -> f64 {
        let (w, h) = (f64::from(rect.width()), f64::from(rect.height().max(1.0)));
        let aspect = w / h;
        let fov = if aspect < 1.0 { 2.0 * ((cam.fov_y * 0.5).tan() / aspect).atan() } else { cam.fov_y };
        let focal = 0.5 * h / (0.5 * fov.min(3.0)).tan();
        let r = f64::from(self.radius);
        let out = cam.distance * r / (focal * focal + r * r).sqrt();
        if out.is_finite() && out > 0.0 { out } else { 1.0 }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum LoopRun {
    Off,
    /// Asked for (URL `loop=1`): run at the next frame, with that frame's camera.
    Pending,
    Playing {
        started: Option<f64>,
        applied: usize,
    },
    Done,
}

pub struct Arcball {
    /// Current orientations `[arcball, gltb]`.
    rot: [DQuat; 2],
    /// Orientations at the start of the current drag or loop (the orange ghosts).
    trace_start: [DQuat; 2],
    /// Pointer path of the current/last drag or the loop, ball coordinates.
    trace: Vec<DVec2>,
    dragging: bool,
    /// World axis the drags are constrained to (0 = x).
    axis: Option<usize>,
    run: LoopRun,
    /// The orientations the loop started from (the `rot` key while a loop shows).
    loop_start: [DQuat; 2],
    /// Set when `loop=1&play=1` asked to play rather than jump to the end.
    play_requested: bool,
    /// The camera orientation of the last frame (the view frame of drags).
    cam: DQuat,
    /// A target orientation shown translucent (`ghost`).
    ghost: Option<DQuat>,
}

impl Default for Arcball {
    fn default() -> Self {
        let q = default_rot();
        Self {
            rot: [q, q],
            trace_start: [q, q],
            trace: Vec::new(),
            dragging: false,
            axis: None,
            run: LoopRun::Off,
            loop_start: [q, q],
            play_requested: false,
            cam: Camera::default_orientation(),
            ghost: None,
        }
    }
}

/// The identity: through the default camera the airplane reads in three-quarter view.
fn default_rot() -> DQuat {
    DQuat::IDENTITY
}

impl Arcball {
    fn axis_view(&self) -> Option<DVec3> {
        self.axis.map(|i| (self.cam.inverse() * DVec3::AXES[i]).normalize_or(DVec3::Z))
    }

    /// Starts the scripted loop from the current orientations (played).
    fn start_loop(&mut self) {
        self.loop_start = self.rot;
        self.trace_start = self.rot;
        self.trace = vec![loop_path()[0]];
        self.run = LoopRun::Playing { started: None, applied: 0 };
        self.dragging = false;
    }

    /// Runs the whole loop at once from `loop_start`.
    fn finish_loop_now(&mut self) {
        let path = loop_path();
        self.rot = run_path(&path, self.loop_start, self.axis_view(), self.cam);
        self.trace_start = self.loop_start;
        self.trace = path;
        self.run = LoopRun::Done;
    }

    /// Advances a playing loop to `time`.
    fn advance_loop(&mut self, time: f64) {
        let LoopRun::Playing { started, applied } = self.run else { return };
        let start = started.unwrap_or(time);
        let path = loop_path();
        let target = (((time - start) / LOOP_SECONDS).clamp(0.0, 1.0) * LOOP_STEPS as f64).floor() as usize;
        let target = target.min(path.len() - 1);
        if target > applied {
            self.rot = run_path(&path[applied..=target], self.rot, self.axis_view(), self.cam);
            self.trace.extend_from_slice(&path[applied + 1..=target]);
        }
        self.run = if target >= path.len() - 1 {
            LoopRun::Done
        } else {
            LoopRun::Playing { started: Some(start), applied: target.max(applied) }
        };
    }

    /// Applies one pointer step `p0 → p1` (ball coordinates) to both objects.
    fn drag_step(&mut self, p0: DVec2, p1: DVec2) {
        if !(p0.is_finite() && p1.is_finite()) || p0 == p1 {
            return;
        }
        let axis = self.axis_view();
        self.rot[ARCBALL] = compose(self.rot[ARCBALL], math::quat_from_arcball_drag_about(p0, p1, axis), self.cam);
        self.rot[GLTB] = compose(self.rot[GLTB], math::quat_from_gltb_drag_about(p0, p1, axis), self.cam);
        if self.trace.len() >= MAX_TRACE {
            self.trace.remove(1);
        }
        self.trace.push(p1);
    }

    fn begin_drag(&mut self, p0: DVec2) {
        self.run = LoopRun::Off;
        self.trace_start = self.rot;
        self.trace = vec![p0];
        self.dragging = true;
    }

    fn loop_shown(&self) -> bool {
        !matches!(self.run, LoopRun::Off)
    }

    /// Each trackball's angle from where the loop started (radians, `[0, π]`), once done.
    fn loop_result(&self) -> Option<[f64; 2]> {
        (self.run == LoopRun::Done)
            .then(|| [ARCBALL, GLTB].map(|i| math::quat_angle_between(self.loop_start[i], self.rot[i])))
    }

    /// The drag's arc (between its first and last sphere points) and the rotation since the
    /// drag began, for trackball `i` (radians).
    fn arc_and_rotation(&self, i: usize) -> Option<(f64, f64)> {
        let (first, last) = (self.trace.first()?, self.trace.last()?);
        let axis = self.axis_view();
        let (a, b) = if i == ARCBALL {
            (math::arcball_sphere_point(*first, axis), math::arcball_sphere_point(*last, axis))
        } else {
            (
                math::gltb_sphere_point(*first, axis).normalize_or(DVec3::Z),
                math::gltb_sphere_point(*last, axis).normalize_or(DVec3::Z),
            )
        };
        let rot = if i == ARCBALL {
            math::quat_signed_angle_between(self.trace_start[i], self.rot[i])
        } else {
            math::quat_angle_between(self.trace_start[i], self.rot[i])
        };
        Some((math::vec_angle_between(a, b), rot))
    }

    fn report(&self, i: usize, theme: &Theme) -> Vec<(String, Color32)> {
        let text = theme.text();
        let name = if i == ARCBALL { "Shoemake's arcball" } else { "gltb.c trackball" };
        let mut out = Vec::new();
        let deg = |r: f64| format!("{}°", fmt_num(r.to_degrees(), 1));
        if let Some(res) = self.loop_result() {
            let d = res[i].to_degrees();
            out.push((name.to_owned(), text));
            if i == ARCBALL {
                out.push((format!("loop: back home, {}° off", fmt_num(d, 6)), text));
            } else {
                out.push((format!("loop: NOT home, {}° off", fmt_num(d, 1)), theme.ink(theme.warning())));
            }
            return out;
        }
        out.push((name.to_owned(), text));
        if matches!(self.run, LoopRun::Playing { .. }) {
            out.push(("running the closed loop…".to_owned(), text));
        } else if let Some((arc, rot)) = self.arc_and_rotation(i).filter(|_| self.trace.len() > 1) {
            if i == ARCBALL {
                out.push((format!("arc p0→p1 {}, turn {} = 2 × arc", deg(arc), deg(rot)), text));
            } else {
                out.push((format!("arc p0→p1 {}, turn {} (summed)", deg(arc), deg(rot)), text));
            }
        } else {
            out.push(("drag in either view".to_owned(), text));
        }
        out
    }

    fn draw_view(&self, view: &mut View, i: usize, ball: Ball, theme: &Theme) {
        let rect = view.rect;
        let radius = ball.world_radius(&view.draw.camera, rect);
        let d = &mut view.draw;
        let show_ghost = self.trace.len() > 1 || self.loop_shown();
        if show_ghost {
            let c = theme.key_start().with_alpha(0.4);
            d.airplane(self.trace_start[i], 0.6 * radius * 0.99, c, c);
        }
        if let Some(g) = self.ghost {
            // Not the drag's orange: the target is another thing than where the drag began.
            let c = theme.key_end().with_alpha(0.35);
            d.airplane(g, 0.6 * radius * 0.98, c, c);
        }
        d.airplane(self.rot[i], 0.6 * radius, theme.foreground(), theme.accent());
        // The object's own axes, short, so its turn reads at a glance.
        for a in 0..3 {
            let tip = self.rot[i] * DVec3::AXES[a] * radius * 0.72;
            d.line(DVec3::ZERO, tip, crate::render::draw::Stroke::new(theme.axis(a), 2.0));
        }
        d.sphere(DVec3::ZERO, radius, theme.faint().with_alpha(0.07)).rim = 0.3;
    }

    /// The ball's outline, constraint circle, pointer trace and drag arc, painted over view `i`.
    fn paint_ball(&self, ui: &Ui, rect: Rect, ball: Ball, i: usize, theme: &Theme) {
        let painter = ui.painter_at(rect);
        let faint = to_egui(theme.faint());
        painter.circle_stroke(ball.centre, ball.radius, egui::Stroke::new(1.5, faint));
        let axis = self.axis_view();
        if let (Some(a), Some(ai)) = (axis, self.axis) {
            let u = a.any_orthonormal_vector();
            let v = a.cross(u);
            let color = to_egui(theme.axis(ai));
            let pts: Vec<DVec3> =
                (0..=128).map(|k| (k as f64 / 128.0 * TAU).sin_cos()).map(|(s, c)| u * c + v * s).collect();
            for w in pts.windows(2) {
                let front = w[0].z >= 0.0 && w[1].z >= 0.0;
                let c = if front { color } else { color.gamma_multiply(0.35) };
                painter.line_segment(
                    [ball.to_screen(w[0].x, w[0].y), ball.to_screen(w[1].x, w[1].y)],
                    egui::Stroke::new(if front { 2.5 } else { 1.5 }, c),
                );
            }
            let low = pts.iter().copied().min_by(|p, q| p.y.total_cmp(&q.y)).unwrap_or(u);
            painter.text(
                ball.to_screen(low.x, low.y) + Vec2::new(0.0, 4.0),
                Align2::CENTER_TOP,
                format!("about {}", ["x", "y", "z"][ai]),
                FontId::proportional(14.0),
                color,
            );
        }
        if self.trace.len() < 2 {
            return;
        }
        // The pointer's path on the screen.
        let path: Vec<Pos2> = self.trace.iter().map(|p| ball.to_screen(p.x, p.y)).collect();
        painter.add(egui::Shape::line(path, egui::Stroke::new(2.0, to_egui(theme.accent()))));
        // Each ball's points for the path's ends, and the great arc between them, on top.
        let (first, last) = (self.trace[0], self.trace[self.trace.len() - 1]);
        let (a, b) = if i == ARCBALL {
            (math::arcball_sphere_point(first, axis), math::arcball_sphere_point(last, axis))
        } else {
            (
                math::gltb_sphere_point(first, axis).normalize_or(DVec3::Z),
                math::gltb_sphere_point(last, axis).normalize_or(DVec3::Z),
            )
        };
        let arc: Vec<Pos2> = math::great_arc_points(a, b, 48).iter().map(|p| ball.to_screen(p.x, p.y)).collect();
        if arc.len() > 1 {
            painter.add(egui::Shape::line(arc, egui::Stroke::new(3.0, to_egui(theme.foreground()))));
        }
        painter.circle_filled(ball.to_screen(a.x, a.y), 5.5, to_egui(theme.key_start()));
        painter.circle_filled(ball.to_screen(b.x, b.y), 5.0, to_egui(theme.key_end()));
        // Labels sit on the side of the point away from the ball's rim, so they stay inside.
        let label = |p: DVec3, text: &str| {
            let (off, align) = if p.x > 0.0 {
                (Vec2::new(-7.0, -4.0), Align2::RIGHT_BOTTOM)
            } else {
                (Vec2::new(7.0, -4.0), Align2::LEFT_BOTTOM)
            };
            painter.text(ball.to_screen(p.x, p.y) + off, align, text, FontId::proportional(14.0), theme.text());
        };
        if (a - b).length() > 0.05 {
            label(a, "p0");
            label(b, "p1");
        } else {
            label(a, "p0 = p1");
        }
    }

    fn set_rot_spec(rot: [DQuat; 2]) -> String {
        if math::quat_angle_between(rot[0], rot[1]) < 1e-9 {
            format_quat_spec(rot[0])
        } else {
            format!("{};{}", format_quat_spec(rot[0]), format_quat_spec(rot[1]))
        }
    }
}

impl Scene for Arcball {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        ui.label(
            "Drag in either view: the same pointer motion goes to both trackballs. Orange ghosts: \
             where the drag (or loop) began; the dark arc joins its first and last points on the ball.",
        );
        ui.separator();
        ui.horizontal(|ui| {
            if ui
                .button("Run closed loop")
                .on_hover_text("Feed a scripted circular drag through both trackballs")
                .clicked()
            {
                self.start_loop();
            }
            if ui.button("Reset").on_hover_text("Both objects back to the same start orientation").clicked() {
                let q = default_rot();
                self.rot = [q, q];
                self.trace_start = self.rot;
                self.trace.clear();
                self.run = LoopRun::Off;
            }
        });
        if let Some(res) = self.loop_result() {
            ui.label(
                RichText::new(format!("arcball: {}° from the start", fmt_num(res[ARCBALL].to_degrees(), 9)))
                    .monospace(),
            );
            ui.label(
                RichText::new(format!("gltb:    {}° from the start", fmt_num(res[GLTB].to_degrees(), 3)))
                    .monospace()
                    .color(warn),
            );
            ui.label(
                RichText::new(
                    "The arcball's steps telescope: (p1 p0*)(p2 p1*)… = pn p0*, the identity when pn = p0. \
                     gltb's do not.",
                )
                .small(),
            );
        }
        ui.separator();
        ui.label(RichText::new("Constrain drags to turn about").strong());
        ui.horizontal(|ui| {
            let mut changed = false;
            changed |= ui.selectable_value(&mut self.axis, None, "free").changed();
            for (i, name) in ["x", "y", "z"].iter().enumerate() {
                let text = RichText::new(*name).color(theme.ink(theme.axis(i))).strong();
                changed |= ui.selectable_value(&mut self.axis, Some(i), text).changed();
            }
            if changed && self.loop_shown() {
                // The loop shown was run under the old constraint: run it again.
                self.rot = self.loop_start;
                self.run = LoopRun::Pending;
            }
        });
        ui.label(
            RichText::new(
                "Shoemake's constraint: each sphere point is projected onto the plane ⟂ the axis (the \
                 coloured circle), so the turn is about that axis only.",
            )
            .small(),
        );
        ui.separator();
        if let Some((arc, rot)) = self.arc_and_rotation(ARCBALL).filter(|_| self.trace.len() > 1) {
            ui.label(
                RichText::new(format!(
                    "arcball: arc {}°, turn {}° (ratio {})",
                    fmt_num(arc.to_degrees(), 2),
                    fmt_num(rot.to_degrees(), 2),
                    if arc > 1e-6 { fmt_num(rot / arc, 4) } else { "–".to_owned() }
                ))
                .monospace(),
            );
        }
        egui::Grid::new("arcball readout").num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
            for (i, name) in [(ARCBALL, "arcball"), (GLTB, "gltb")] {
                ui.label(name);
                crate::ui::widgets::number_row(ui, &math::to_wxyz(math::to_canonical(self.rot[i])), 4, "");
                ui.end_row();
            }
        });
        ui.label(format!(
            "The two objects are {}° apart.",
            fmt_num(math::quat_angle_between(self.rot[0], self.rot[1]).to_degrees(), 2)
        ));
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        self.cam = cx.cameras.orbit;
        if self.run == LoopRun::Pending {
            if self.play_requested {
                self.rot = self.loop_start;
                self.start_loop();
            } else {
                self.finish_loop_now();
            }
        }
        self.advance_loop(cx.time);
        let rects = split_rect(rect, 2);
        let report_h = (rect.height() * 0.16).clamp(34.0, 56.0);
        let interactive = cx.is_interactive();
        let mut views = Vec::new();
        for (i, r) in rects.iter().enumerate() {
            let view_rect = Rect::from_min_max(r.min, Pos2::new(r.max.x, r.max.y - report_h));
            // Drags turn the object, not the camera; the user's zoom scales the ball.
            let id = egui::Id::unique(("arcball view", i));
            let view = cx.view_held(ui, id, view_rect, Framing::at(CAMERA_DISTANCE), true);
            let ball = Ball::of(view_rect, CAMERA_DISTANCE / view.draw.camera.distance);
            if interactive {
                let resp = &view.response;
                if resp.drag_started_by(egui::PointerButton::Primary)
                    && let Some(p) = resp.interact_pointer_pos()
                {
                    self.begin_drag(ball.to_ball(p - resp.drag_delta()));
                }
                if self.dragging
                    && resp.dragged_by(egui::PointerButton::Primary)
                    && let Some(p1) = resp.interact_pointer_pos()
                {
                    let p0 = p1 - resp.drag_delta();
                    self.drag_step(ball.to_ball(p0), ball.to_ball(p1));
                }
                if resp.drag_stopped() {
                    self.dragging = false;
                }
            }
            views.push((view, ball, *r));
        }
        for (i, (mut view, ball, r)) in views.into_iter().enumerate() {
            self.draw_view(&mut view, i, ball, &theme);
            let view_rect = view.rect;
            view.finish(ui);
            self.paint_ball(ui, view_rect, ball, i, &theme);
            // The report under the view.
            let band = Rect::from_min_max(Pos2::new(r.min.x, view_rect.max.y), r.max);
            let painter = ui.painter_at(band);
            painter.rect_filled(band, 0.0, to_egui(theme.background()));
            let lines = self.report(i, &theme);
            let longest = lines.iter().map(|(t, _)| t.chars().count()).max().unwrap_or(1);
            let size = fit_size(band.width(), longest, 0.55, 15.0);
            let mut y = band.top() + 2.0;
            for (text, color) in lines {
                painter.text(
                    Pos2::new(band.center().x, y),
                    Align2::CENTER_TOP,
                    text,
                    FontId::proportional(size),
                    color,
                );
                y += size * 1.25;
            }
        }
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        // The loop button, in the view too (embedded pages have no side panel).
        let button_rect =
            Rect::from_min_size(Pos2::new(rect.right() - 132.0, rect.top() + 30.0), Vec2::new(122.0, 22.0));
        if rect.width() > 260.0
            && ui.put(button_rect, egui::Button::new(RichText::new("Run closed loop").size(13.0))).clicked()
        {
            self.start_loop();
        }
    }

    fn is_animating(&self) -> bool {
        self.dragging || matches!(self.run, LoopRun::Playing { .. } | LoopRun::Pending)
    }

    fn describe(&self) -> String {
        let mut s = format!(
            "Arcball object: {}. gltb object: {}.",
            super::describe_rotation(self.rot[ARCBALL]),
            super::describe_rotation(self.rot[GLTB])
        );
        if let Some(res) = self.loop_result() {
            s.push_str(&format!(
                " After the closed loop the arcball is {} degrees from its start, gltb {} degrees.",
                fmt_num(res[ARCBALL].to_degrees(), 6),
                fmt_num(res[GLTB].to_degrees(), 1)
            ));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> Arcball {
        crate::scenes::testing::scene(state)
    }

    /// Deterministic numbers in [−1, 1].
    fn rng(seed: u64) -> impl FnMut() -> f64 {
        crate::math::testing::signed_rng(seed | 1)
    }

    /// A random closed loop inside the ball: a wobbly closed curve, last point = first.
    fn random_loop(next: &mut impl FnMut() -> f64) -> Vec<DVec2> {
        let c = DVec2::new(next(), next()) * 0.3;
        let (r, wob, k) = (0.15 + 0.3 * next().abs(), 0.08 * next(), 1 + (3.0 * next().abs()) as usize);
        let n = 60 + (100.0 * next().abs()) as usize;
        let mut pts: Vec<DVec2> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * TAU;
                let rr = r + wob * (k as f64 * a).sin();
                c + rr * DVec2::new(a.cos(), (a * 1.0).sin())
            })
            .collect();
        pts.push(pts[0]);
        assert!(pts.iter().all(|p| p.length() < 1.0));
        pts
    }

    #[test]
    fn closed_loops_bring_the_arcball_home_but_not_gltb() {
        let cam = Camera::default_orientation();
        let start = [default_rot(), default_rot()];
        // The scripted loop.
        let end = run_path(&loop_path(), start, None, cam);
        assert!(math::quat_angle_between(start[ARCBALL], end[ARCBALL]) < 1e-9);
        let gltb = math::quat_angle_between(start[GLTB], end[GLTB]);
        assert!(gltb.to_degrees() > 5.0, "gltb should not return: {}°", gltb.to_degrees());
        // Any closed loop inside the ball, free or constrained, from any start.
        let mut next = rng(7);
        for k in 0..200 {
            let path = random_loop(&mut next);
            let q0 = math::quat_normalize(DQuat::from_xyzw(next(), next(), next(), next())).unwrap_or_default();
            let axis = match k % 4 {
                3 => None,
                a => Some(cam.inverse() * DVec3::AXES[a]),
            };
            let end = run_path(&path, [q0, q0], axis, cam);
            let back = math::quat_angle_between(q0, end[ARCBALL]);
            assert!(back < 1e-9, "loop {k}: arcball {back} rad from home");
        }
    }

    #[test]
    fn loop_key_runs_the_loop_at_the_first_frame() {
        let mut s = scene("loop=1&rot=axis-angle:0,1,0,40&axis=none");
        assert_eq!(s.run, LoopRun::Pending);
        s.finish_loop_now();
        let res = s.loop_result().expect("done");
        assert!(res[ARCBALL] < 1e-9 && res[GLTB].to_degrees() > 5.0, "{res:?}");
        // The state names the start and the loop, so it round-trips.
        let mut h = HashState::new();
        s.write_state(&mut h);
        assert_eq!(h.get("loop"), Some("1"));
        let s2 = scene(&h.to_hash_string());
        assert!(math::quat_angle_between(s2.loop_start[0], s.loop_start[0]) < 1e-6);
        // Played, it ends at the same place.
        let mut p = scene("loop=1&play=1&rot=axis-angle:0,1,0,40");
        assert!(p.is_animating(), "play=1 plays");
        p.rot = p.loop_start;
        p.start_loop();
        p.advance_loop(0.0);
        p.advance_loop(1.3);
        assert!(matches!(p.run, LoopRun::Playing { .. }));
        p.advance_loop(LOOP_SECONDS + 0.1);
        assert_eq!(p.run, LoopRun::Done);
        for i in 0..2 {
            assert!(math::quat_angle_between(p.rot[i], s.rot[i]) < 1e-9);
        }
        // Nothing plays on load without it.
        assert!(!scene("rot=axis-angle:0,1,0,40").is_animating());
    }

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let s = scene("rot=euler:xyz:10,20,30;axis-angle:1,0,0,50&axis=y");
        assert_eq!(s.axis, Some(1));
        assert!(math::quat_angle_between(s.rot[0], s.rot[1]) > 0.1);
        let mut h = HashState::new();
        s.write_state(&mut h);
        let s2 = scene(&h.to_hash_string());
        for i in 0..2 {
            assert!(math::quat_angle_between(s.rot[i], s2.rot[i]) < 1e-6);
        }
        assert_eq!(s2.axis, Some(1));
        let mut b = Arcball::default();
        let mut notes = Vec::new();
        b.read_state(&HashState::parse("rot=wxyz:0,0,0,0&axis=w&loop=2&play=yes"), &mut notes);
        assert_eq!(notes.len(), 4, "{notes:?}");
        assert_eq!(b.rot, Arcball::default().rot);
        assert_eq!(b.run, LoopRun::Off);
        notes.clear();
        b.read_state(&HashState::parse("rot=wxyz:1,0,0,0;wxyz:1,0,0,0;wxyz:1,0,0,0"), &mut notes);
        assert_eq!(notes.len(), 1, "{notes:?}");
    }

    #[test]
    fn a_drag_in_either_view_turns_both_objects_and_not_the_camera() {
        for start_x in [200.0f32, 600.0] {
            let mut s = Arcball::default();
            let ctx = egui::Context::default();
            let mut camera = Camera::default();
            let p0 = Pos2::new(start_x, 250.0);
            crate::scenes::testing::drag(&ctx, &mut s, &mut camera, p0, Vec2::new(7.0, 4.0), 8);
            assert_eq!(camera, Camera::default(), "a drag must not orbit the camera");
            assert!(!s.dragging);
            let start = default_rot();
            for i in 0..2 {
                assert!(math::quat_angle_between(start, s.rot[i]) > 0.05, "view {i} did not turn");
            }
            // The arcball's total is the one drag from the trace's first point to its last.
            let (first, last) = (s.trace[0], s.trace[s.trace.len() - 1]);
            let expect = compose(start, math::quat_from_arcball_drag(first, last), camera.world_from_camera);
            assert!(math::is_same_rotation(expect, s.rot[ARCBALL], 1e-9));
            let (arc, rot) = s.arc_and_rotation(ARCBALL).expect("a drag");
            assert!((rot - 2.0 * arc).abs() < 1e-9);
        }
    }

    #[test]
    fn ball_radius_matches_the_sphere_silhouette() {
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(640.0, 480.0));
        let ball = Ball::of(rect, 1.0);
        let cam = Camera { distance: CAMERA_DISTANCE, ..Camera::default() };
        let r = ball.world_radius(&cam, rect);
        // A point on the silhouette circle: perpendicular to the eye ray, at the tangent point.
        let eye = cam.eye();
        let d = eye.length();
        let right = cam.world_from_camera * DVec3::X;
        let tangent = eye * (r * r / (d * d)) + right * (r * (1.0 - r * r / (d * d)).sqrt());
        let s = cam.project(tangent, DVec2::new(640.0, 480.0)).expect("in front");
        let px = (s - DVec2::new(320.0, 240.0)).length();
        assert!((px - f64::from(ball.radius)).abs() < 0.5, "{px} vs {}", ball.radius);
    }

    #[test]
    fn panel_runs_before_and_after_the_loop() {
        let ctx = egui::Context::default();
        let mut s = scene("loop=1&axis=z");
        for _ in 0..2 {
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| s.panel(ui, &Theme { dark: true }));
            out.textures_delta.clear();
            s.finish_loop_now();
        }
        assert!(s.describe().contains("closed loop"));
    }
}
