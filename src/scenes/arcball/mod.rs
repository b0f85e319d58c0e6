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
//!
//! Here: the info, URL keys, the loop and the drag's state; `panel.rs` the side panel,
//! `view.rs` what the two views show (drawn by `ui::trackball`), `tests.rs`.

mod panel;
#[cfg(test)]
mod tests;
mod view;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math;
use crate::render::Camera;
use crate::spec::rotation::format_quat_spec;
use crate::ui::Theme;
use crate::ui::widgets::fmt_num;
use egui::{Rect, Ui};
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
    keys: state::names_of::<Arcball>,
    route: Stop {
        intro: "Turning an object with the mouse: Shoemake's arcball maps a drag to twice the arc on a ball, \
                so a closed loop of the pointer brings the object back; the gltb.c trackball does not.",
        tasks: &["Run the closed loop: which trackball comes back to where it started?"],
    },
    label_states: &[""],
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

    /// The drag's first and last points on trackball `i`'s sphere (view frame): p0 and p1.
    fn arc_ends(&self, i: usize) -> Option<(DVec3, DVec3)> {
        let (first, last) = (*self.trace.first()?, *self.trace.last()?);
        let axis = self.axis_view();
        Some(if i == ARCBALL {
            (math::arcball_sphere_point(first, axis), math::arcball_sphere_point(last, axis))
        } else {
            let on_sphere = |p| math::gltb_sphere_point(p, axis).normalize_or(DVec3::Z);
            (on_sphere(first), on_sphere(last))
        })
    }

    /// The drag's arc (between its first and last sphere points) and the rotation since the
    /// drag began, for trackball `i` (radians).
    fn arc_and_rotation(&self, i: usize) -> Option<(f64, f64)> {
        let (a, b) = self.arc_ends(i)?;
        let rot = if i == ARCBALL {
            math::quat_signed_angle_between(self.trace_start[i], self.rot[i])
        } else {
            math::quat_angle_between(self.trace_start[i], self.rot[i])
        };
        Some((math::vec_angle_between(a, b), rot))
    }

    /// Both objects back to the default orientation, no drag or loop shown.
    fn reset(&mut self) {
        let q = default_rot();
        self.rot = [q, q];
        self.trace_start = self.rot;
        self.trace.clear();
        self.run = LoopRun::Off;
    }

    /// After a new constraint: a loop shown was run under the old one, so it runs again.
    fn constraint_changed(&mut self) {
        if self.loop_shown() {
            self.rot = self.loop_start;
            self.run = LoopRun::Pending;
        }
    }

    /// Runs a loop the URL asked for, with this frame's camera: played, or at once.
    fn run_pending(&mut self) {
        if self.run == LoopRun::Pending {
            if self.play_requested {
                self.rot = self.loop_start;
                self.start_loop();
            } else {
                self.finish_loop_now();
            }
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

impl Lesson for Arcball {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }
}

impl Scene for Arcball {
    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        panel::panel(self, ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        view::view(self, ui, rect, cx);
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
