//! `hypersphere`: S³ itself (slides "Quaternion": "4-D complex numbers", "q and −q"), in six
//! presenter steps: the same projection one dimension down twice (circle → line, sphere →
//! plane, S³ → space); S³ in space with its shells; Hopf fibres; the double cover (a 720° turn
//! is a whole great circle through −q); multiplication as a rotation of S³ (left and right
//! slide along the two fibre families); and your own rotation dragged in 4-D.
//!
//! URL keys: `step` (1–6), `rot` (the rotation: its axis turns the object in step 4, and
//! `act` multiplies by it in step 5), `t` and `play` (the animation), `proj`, `pole`, `fibres`
//! (0–24), `shells`, `act` (`none|left|right`).

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, S3Projection, S3Side};
use crate::render::draw::Stroke;
use crate::render::{Camera, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_number, format_quat_spec, parse_rotation};
use crate::ui::s3::{FibreCache, Labels, S3Picture};
use crate::ui::viewport::{Overlay, ViewLabel, split_rect};
use crate::ui::widgets::slider;
use crate::ui::widgets::{KeyField, fmt_num, key_editor};
use crate::ui::{Theme, View};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};
use std::f64::consts::{PI, TAU};

pub static INFO: SceneInfo = SceneInfo {
    name: "hypersphere",
    title: "S³: the sphere of unit quaternions",
    tab: "S³",
    slides: "Quaternion (4-D complex numbers) · q and −q",
    caption: "A unit quaternion is a point on S³, the 3-D sphere in 4-D. We see it as we see the \
              Earth on a flat map: project from the point opposite the centre (stereographic). The \
              identity sits in the middle, rotations by θ on a shell of radius tan(θ/4), the 180° \
              turns on the unit sphere and −1 at infinity. Step through: the projection one \
              dimension down, the shells, Hopf fibres (every circle a great circle of S³), the \
              double cover (a 720° turn goes once round a great circle, through −q at 360°), and \
              multiplication by a unit quaternion as a rotation of S³ itself.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Hypersphere>] = &[
    Key {
        name: "step",
        read: |s, v, _| state::set(&mut s.step, state::usize_in(v, 1..=usize::from(STEPS))? as u8),
        write: |s| Some(s.step.to_string()),
    },
    Key {
        name: "rot",
        read: |s, v, w| {
            s.set_rot(state::rotation(v, w)?);
            Ok(())
        },
        write: |s| Some(format_quat_spec(s.rot)),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "proj",
        read: |s, v, _| state::set(&mut s.proj, state::projection(v)?),
        write: |s| state::projection_name(s.proj),
    },
    Key {
        name: "pole",
        read: |s, v, w| state::set(&mut s.pole, state::rotation(v, w)?),
        write: |s| (s.pole.dot(DQuat::IDENTITY).abs() < 1.0 - 1e-12).then(|| format_quat_spec(s.pole)),
    },
    Key {
        name: "fibres",
        read: |s, v, _| state::set(&mut s.fibres, state::usize_in(v, 0..=MAX_FIBRES)?),
        write: |s| Some(s.fibres.to_string()),
    },
    Key {
        name: "shells",
        read: |s, v, _| state::set(&mut s.shells, state::flag(v)?),
        write: |s| Some(if s.shells { "1" } else { "0" }.to_owned()),
    },
    Key {
        name: "act",
        read: |s, v, _| {
            let a = state::choice(v, &["none", "left", "right"])?;
            state::set(&mut s.act, Act::ALL.into_iter().find(|x| x.name() == a).unwrap_or(Act::None))
        },
        write: |s| (s.act != Act::None).then(|| s.act.name().to_owned()),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
];

const STEPS: u8 = 6;
const DEFAULT_STEP: u8 = 2;
const DEFAULT_FIBRES: usize = 8;
const MAX_FIBRES: usize = 24;
const DEFAULT_T: f64 = 0.35;
/// Seconds for a full run of `t` when playing (a 720° turn in step 4).
const PLAY_SECONDS: f64 = 8.0;
/// Seconds the stereographic ↔ orthographic blend takes.
const BLEND_SECONDS: f64 = 0.6;
/// Where the object starts in step 4, so that its great circle misses −1 (stays finite).
/// (150° about x: q and −q both in view, at radii tan(37.5°) and 1/tan(37.5°).)
const TURN_START: DQuat = DQuat::from_xyzw(0.965_925_826_289_068_3, 0.0, 0.0, 0.258_819_045_102_520_8);
/// Drag the point on S³ when the press lands this close to it (points).
const GRAB_RADIUS: f32 = 22.0;
/// The object's nose (body x): the fibres of step 3 are the rotations that point it one way.
const NOSE: DVec3 = DVec3::X;
/// The object's size in its view (world units).
const OBJECT_SCALE: f64 = 0.85;

/// The default rotation: 120° about a tilted axis (its point sits well inside the 180° shell).
fn default_rot() -> DQuat {
    math::quat_from_axis_angle(DVec3::new(0.3, 1.0, 0.2), 120f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

/// `act`: what multiplies every drawn point in step 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Act {
    None,
    Left,
    Right,
}

impl Act {
    const ALL: [Act; 3] = [Act::None, Act::Left, Act::Right];

    fn name(self) -> &'static str {
        match self {
            Act::None => "none",
            Act::Left => "left",
            Act::Right => "right",
        }
    }

    /// The side that step 5 shows (left when none is chosen).
    fn side(self) -> S3Side {
        if self == Act::Right { S3Side::Right } else { S3Side::Left }
    }

    /// That side in words.
    fn side_name(self) -> &'static str {
        if self == Act::Right { "right" } else { "left" }
    }
}

/// Which marked point a drag in the S³ view moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Grab {
    Q,
    MinusQ,
    /// Shift + drag: the picture turns in 4-D (the pole moves).
    Turn,
}

pub struct Hypersphere {
    step: u8,
    rot: DQuat,
    t: f64,
    playing: bool,
    last_time: Option<f64>,
    proj: S3Projection,
    /// The drawn blend, 0 (stereographic) → 1 (orthographic), easing towards `proj`.
    ortho: f64,
    pole: DQuat,
    fibres: usize,
    shells: bool,
    act: Act,
    rot_text: String,
    pole_text: String,
    text_error: Option<String>,
    grab: Option<Grab>,
    /// The view is a small embed (fewer labels, the companion as an inset).
    compact: bool,
    fibre_cache: FibreCache,
    /// Recent points of a drag on S³ (a fading trail; not state).
    trail: Vec<DQuat>,
}

impl Default for Hypersphere {
    fn default() -> Self {
        let rot = default_rot();
        Self {
            step: DEFAULT_STEP,
            rot,
            t: DEFAULT_T,
            playing: false,
            last_time: None,
            proj: S3Projection::Stereo,
            ortho: 0.0,
            pole: DQuat::IDENTITY,
            fibres: DEFAULT_FIBRES,
            shells: true,
            act: Act::None,
            rot_text: format_quat_spec(rot),
            pole_text: format_quat_spec(DQuat::IDENTITY),
            text_error: None,
            grab: None,
            compact: false,
            fibre_cache: FibreCache::default(),
            trail: Vec::new(),
        }
    }
}

/// Each step's title and what it shows, in one or two sentences.
fn step_text(step: u8, act: Act) -> (&'static str, &'static str) {
    let title = STEP_TITLES[usize::from(step.clamp(1, STEPS)) - 1];
    let body = match step {
        1 => {
            "Project each sphere from its bottom point −1: the circle of 2-D rotations onto a line, the \
             sphere onto a plane, and S³ (unit quaternions) into space. The same rule each time: 1 at \
             the centre, −1 at infinity."
        }
        2 => {
            "Each point is a unit quaternion (a rotation). The identity is at the centre, 180° turns on \
             the unit sphere, −1 at infinity. q and −q are the same rotation: they sit on opposite \
             sides."
        }
        3 => {
            "Shells hold rotations by one angle. Each coloured circle is a great circle of S³: all the \
             rotations that point the nose at the dot of its colour on the right. Any two circles \
             are linked."
        }
        4 => {
            "Turn the object 720°: its quaternion goes once round a great circle. At 360° it reaches −q: \
             the same orientation with the other sign; at 720° it is back at q."
        }
        5 if act == Act::Right => {
            "q(t) multiplies every point from the right: each slides along its own circle of the other \
             fibre family. q v q* combines a left and a right turn; together they keep w and turn the \
             3-D part."
        }
        5 => {
            "q(t) multiplies every point from the left: each slides along its own circle of one Hopf \
             family, all at the same speed, as a 4-D rotation of S³ with no fixed point."
        }
        _ => {
            "Drag the object on the right, or drag its point on S³: q and −q move together, always \
             on opposite sides. Shift + drag turns the whole picture in 4-D."
        }
    };
    (title, body)
}

/// The presenter's steps, by title.
const STEP_TITLES: [&str; STEPS as usize] = [
    "One dimension down, twice",
    "S³ in space",
    "Shells and Hopf fibres",
    "The double cover",
    "Multiplying is rotating S³",
    "Your rotation in 4-D",
];

impl Hypersphere {
    fn picture(&self) -> S3Picture {
        S3Picture { ortho: self.ortho, pole: self.pole }
    }

    fn set_rot(&mut self, q: DQuat) {
        if let Some(q) = math::quat_normalize(q) {
            self.rot = q;
            self.rot_text = format_quat_spec(q);
        }
    }

    /// The angle from the pole in step 1 (radians): `t` runs it from 0 to just short of −1.
    fn psi(&self) -> f64 {
        self.t * PI * 0.94
    }

    /// Step 4: the turn so far (radians, 0..4π) and the quaternion it gives.
    fn turn(&self) -> (f64, DQuat) {
        let angle = self.t * 2.0 * TAU;
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let e = math::quat_exp_axis(axis, angle * 0.5).unwrap_or(DQuat::IDENTITY);
        (angle, e * TURN_START)
    }

    /// Step 5: `q(t)`, from 1 to `rot` along slerp (`exp(u α t)`).
    fn acting(&self) -> DQuat {
        math::slerp(DQuat::IDENTITY, math::align_sign(DQuat::IDENTITY, self.rot), self.t)
    }

    /// Step 5: the rotation axis of `rot` (fibres of the acting family go along it).
    fn act_axis(&self) -> DVec3 {
        math::axis_angle_from_quat(self.rot).axis
    }

    fn step_row(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Step");
            for s in 1..=STEPS {
                let r = ui.selectable_label(self.step == s, s.to_string()).on_hover_text(step_text(s, self.act).0);
                if r.clicked() {
                    self.go_to(s);
                }
            }
            if ui.button("Back").on_hover_text("previous step").clicked() {
                self.go_to(self.step.saturating_sub(1).max(1));
            }
            if ui.button("Next").on_hover_text("next step").clicked() {
                self.go_to((self.step + 1).min(STEPS));
            }
        });
    }

    fn go_to(&mut self, step: u8) {
        self.step = step.clamp(1, STEPS);
        if self.step == 5 && self.act == Act::None {
            self.act = Act::Left;
        }
    }

    fn animate(&mut self, time: f64) {
        let last = self.last_time.replace(time).unwrap_or(time);
        let dt = (time - last).clamp(0.0, 0.1);
        if self.playing {
            self.t = (self.t + dt / PLAY_SECONDS) % 1.0;
        }
        let target = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
        let step = dt / BLEND_SECONDS;
        self.ortho =
            if (target - self.ortho).abs() <= step { target } else { self.ortho + step.copysign(target - self.ortho) };
    }

    fn blending(&self) -> bool {
        let target = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
        (self.ortho - target).abs() > 1e-9
    }

    /// The S³ view's picture for steps 2–6.
    fn draw_s3(&mut self, d: &mut DrawData, labels: &mut Labels, theme: &Theme) {
        let pic = self.picture();
        let fg = theme.foreground();
        if self.shells {
            let angles: &[f64] =
                if self.step == 3 && !self.compact { &[45.0, 90.0, 135.0, 180.0] } else { &[90.0, 180.0] };
            pic.shells(d, labels, theme, angles);
        } else {
            d.sphere(DVec3::ZERO, pic.shell_radius(PI), theme.faint().with_alpha(0.06)).rim = 0.3;
        }
        if let Some(c) = pic.project(self.pole) {
            d.point(c, fg, 8.0);
            let name = if self.pole.dot(DQuat::IDENTITY).abs() > 1.0 - 1e-12 { "1 (identity)" } else { "pole" };
            labels.push(ViewLabel::new(c, name, fg));
        }
        match self.step {
            3 => {
                self.fibre_cache.draw(&pic, d, theme, self.fibres, S3Side::Right, NOSE);
                // q's own fibre: every rotation that points the nose where q does.
                let own = (0..=crate::ui::s3::CIRCLE_SAMPLES).filter_map(|k| {
                    let phi = k as f64 / crate::ui::s3::CIRCLE_SAMPLES as f64 * TAU;
                    math::s3_fibre_point(S3Side::Right, NOSE, self.rot, phi)
                });
                pic.curve(d, own, Stroke::new(fg, 2.5).dashed(0.07));
                self.draw_pair(d, labels, theme, &pic, self.rot, "q", "−q");
            }
            4 => self.draw_turn(d, labels, theme, &pic),
            5 => self.draw_act(d, labels, theme, &pic),
            _ => {
                let pts: Vec<DVec3> = self.trail.iter().filter_map(|q| pic.project(*q)).collect();
                if pts.len() > 1 {
                    d.trail(&pts, Stroke::new(theme.key_end(), 2.5), 0.1);
                }
                self.draw_pair(d, labels, theme, &pic, self.rot, "q", "−q");
            }
        }
    }

    /// `q` and `−q`, with names (`a`, `b`); one line through the centre joins them.
    #[allow(clippy::too_many_arguments)] // (the drawing targets, the picture, the pair and its names)
    fn draw_pair(
        &self,
        d: &mut DrawData,
        labels: &mut Labels,
        theme: &Theme,
        pic: &S3Picture,
        q: DQuat,
        a: &str,
        b: &str,
    ) {
        let c = theme.key_end();
        // q and −q project on one line through the centre, on opposite sides.
        if let (Some(p), Some(m)) = (pic.project(q), pic.project(-q)) {
            let m = if m.length() > 4.0 { m * (4.0 / m.length()) } else { m };
            d.line(p, m, Stroke::new(c.with_alpha(0.5), 1.5).dashed(0.05));
        }
        if let Some(p) = pic.project(q) {
            d.point(p, c, 15.0);
            labels.push(ViewLabel::new(p, a, c));
        }
        if let Some(p) = pic.project(-q).filter(|p| p.length() < 4.0) {
            d.point(p, c.with_alpha(0.6), 11.0);
            d.point(p, theme.background(), 5.0);
            labels.push(ViewLabel::new(p, b, c));
        }
    }

    fn draw_turn(&self, d: &mut DrawData, labels: &mut Labels, theme: &Theme, pic: &S3Picture) {
        let (angle, q) = self.turn();
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let point = |a: f64| math::quat_exp_axis(axis, a * 0.5).map(|e| e * TURN_START);
        let n = 240;
        pic.curve(
            d,
            (0..=n).filter_map(|k| point(k as f64 / n as f64 * 2.0 * TAU)),
            Stroke::new(theme.faint(), 1.5).dashed(0.06),
        );
        let done = ((angle / (2.0 * TAU)) * n as f64).round() as usize;
        pic.curve(
            d,
            (0..=done).filter_map(|k| point(k as f64 / n as f64 * 2.0 * TAU)),
            Stroke::new(theme.foreground(), 3.0),
        );
        let (start, anti) = (theme.key_start(), theme.key_end());
        if let Some(p) = pic.project(TURN_START) {
            d.point(p, start, 14.0);
            labels.push(ViewLabel::new(p, "q at 0° and 720°", start));
        }
        if let Some(p) = pic.project(-TURN_START) {
            d.point(p, anti, 14.0);
            labels.push(ViewLabel::new(p, "−q at 360°", anti));
        }
        if let Some(p) = pic.project(q) {
            d.point(p, theme.foreground(), 16.0);
            d.point(p, theme.background(), 7.0);
            labels.push(ViewLabel::new(p, format!("turned {}°", fmt_num(angle.to_degrees(), 0)), theme.foreground()));
        }
    }

    fn draw_act(&mut self, d: &mut DrawData, labels: &mut Labels, theme: &Theme, pic: &S3Picture) {
        let side = self.act.side();
        let axis = self.act_axis();
        let by = self.acting();
        let fibres = self.fibre_cache.draw(pic, d, theme, self.fibres.max(1), side, axis).to_vec();
        // Dots on every fibre, multiplied by q(t): they slide along their own circles, each
        // with a trail of where it has been since t = 0 (q(t) = exp(u θt/2): the arc θt/2 long).
        const DOTS: usize = 6;
        const TRAIL: usize = 12;
        let turn = math::axis_angle_from_quat(math::align_sign(DQuat::IDENTITY, self.rot));
        let travelled = turn.angle * 0.5 * self.t;
        for (base, color) in &fibres {
            let Some(seed) = math::s3_fibre_seed(side, axis, *base) else { continue };
            for j in 0..DOTS {
                let Some(x) = math::s3_fibre_point(side, axis, seed, j as f64 / DOTS as f64 * TAU) else { continue };
                let trail = (0..=TRAIL)
                    .filter_map(|k| math::s3_fibre_point(side, turn.axis, x, travelled * k as f64 / TRAIL as f64));
                pic.curve(d, trail, Stroke::new(color.with_alpha(0.55), 5.0));
                let moved = if side == S3Side::Left { by * x } else { x * by };
                if let Some(p) = pic.project(moved).filter(|p| p.length() < 4.0) {
                    d.point(p, *color, 9.0);
                }
            }
        }
        // The identity goes to q(t) either way.
        if let Some(p) = pic.project(by) {
            d.point(p, theme.foreground(), 15.0);
            d.point(p, theme.background(), 6.0);
            let name = if side == S3Side::Left { "q(t)·1" } else { "1·q(t)" };
            labels.push(ViewLabel::new(p, name, theme.foreground()));
        }
    }

    /// Step 1: circle → line, sphere → plane, S³ → space, each with the same projected point.
    fn view_down(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let rects = split_rect(rect, 3);
        let psi = self.psi();
        let fg = theme.foreground();
        let (c_start, c_end) = (theme.key_start(), theme.key_end());
        let fixed = |q: DQuat| Framing::at(5.6).oriented(q);

        // The circle of unit complex numbers cos θ + i sin θ (2-D rotations), w up.
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S1"), rects[0], fixed(DQuat::IDENTITY));
        v.draw.circle(DVec3::ZERO, DVec3::Z, 1.0, 96, Stroke::new(theme.faint(), 2.0));
        v.draw.line(DVec3::new(-2.2, 0.0, 0.0), DVec3::new(2.2, 0.0, 0.0), Stroke::new(theme.accent(), 2.0));
        let p = DVec3::new(psi.sin(), psi.cos(), 0.0);
        let hit = DVec3::new((psi * 0.5).tan(), 0.0, 0.0);
        self.ray(&mut v, -DVec3::Y, p, hit, &theme);
        v.label_offset(DVec3::Y, "1", fg, Vec2::new(0.0, -8.0), Align2::CENTER_BOTTOM);
        v.label_offset(-DVec3::Y, "−1 → ∞", fg, Vec2::new(0.0, 8.0), Align2::CENTER_TOP);
        v.label_offset(
            p,
            format!("θ = {}°", fmt_num(psi.to_degrees(), 0)),
            c_start,
            Vec2::new(8.0, -4.0),
            Align2::LEFT_BOTTOM,
        );
        v.label_offset(
            hit,
            format!("tan(θ/2) = {}", fmt_num(hit.x, 2)),
            c_end,
            Vec2::new(0.0, 10.0),
            Align2::CENTER_TOP,
        );
        v.finish(ui);
        caption_in(ui, rects[0], "circle → line", &theme, true);

        // The sphere onto its equatorial plane.
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S2"), rects[1], fixed(Camera::default_orientation()));
        v.draw.sphere(DVec3::ZERO, 1.0, theme.faint().with_alpha(0.12)).rim = 0.35;
        v.draw.disc(DVec3::ZERO, DVec3::Y, 2.0, theme.accent().with_alpha(0.12)).unlit = true;
        v.draw.circle(DVec3::ZERO, DVec3::Y, 1.0, 96, Stroke::new(theme.faint(), 1.5));
        let dir = DVec3::new(0.8, 0.0, 0.6);
        let p = DVec3::Y * psi.cos() + dir * psi.sin();
        let hit = dir * (psi * 0.5).tan();
        self.ray(&mut v, -DVec3::Y, p, hit, &theme);
        v.label_offset(DVec3::Y, "1", fg, Vec2::new(0.0, -8.0), Align2::CENTER_BOTTOM);
        v.label_offset(-DVec3::Y, "−1 → ∞", fg, Vec2::new(0.0, 8.0), Align2::CENTER_TOP);
        v.finish(ui);
        caption_in(ui, rects[1], "sphere → plane", &theme, false);

        // S³ into space: the same rule, one dimension up.
        let mut v = cx.view(ui, egui::Id::unique("hypersphere S3 down"), rects[2], Framing::at(5.2));
        let pic = S3Picture::default();
        let mut labels = Vec::new();
        pic.shells(&mut v.draw, &mut labels, &theme, &[90.0, 180.0]);
        let axis = math::axis_angle_from_quat(self.rot).axis;
        let q = math::quat_exp_axis(axis, psi).unwrap_or(DQuat::IDENTITY);
        if let Some(p) = pic.project(q) {
            v.draw.line(DVec3::ZERO, p, Stroke::new(c_end, 2.0).dashed(0.05));
            v.draw.point(p, c_end, 14.0);
            labels.push(ViewLabel::new(p, format!("{}° turn", fmt_num((2.0 * psi).to_degrees(), 0)), c_end));
        }
        v.draw.point(DVec3::ZERO, fg, 9.0);
        labels.push(ViewLabel::new(DVec3::ZERO, "1", fg));
        for l in labels {
            v.place(l, Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
        }
        v.finish(ui);
        caption_in(ui, rects[2], "S³ → space: v / (1 + w)", &theme, false);
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
    }

    /// The projecting ray from `from` (−1) through the sphere's point `p` to where it lands.
    fn ray(&self, v: &mut View, from: DVec3, p: DVec3, hit: DVec3, theme: &Theme) {
        let far = if (p - from).length() > (hit - from).length() { p } else { hit };
        v.draw.line(from, far, Stroke::new(theme.foreground().with_alpha(0.7), 1.5).dashed(0.06));
        v.draw.point(from, theme.foreground(), 8.0);
        v.draw.point(p, theme.key_start(), 13.0);
        v.draw.point(hit, theme.key_end(), 13.0);
    }

    /// Steps 2–6: S³ on the left, and on the right the object (2, 4, 6), the base sphere of
    /// the fibres (3) or the object turned by q(t) (5).
    fn view_s3(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        // Small and not tall (a 400×300 iframe): S³ fills the view and the companion is an
        // inset at the top right; otherwise they share the view side by side (stacked on phones).
        let inset = rect.width() < 560.0 && rect.height() < rect.width() * 1.1;
        let rects = if inset {
            let side = (rect.width().min(rect.height()) * 0.42).round();
            let corner = Rect::from_min_size(Pos2::new(rect.right() - side - 4.0, rect.top() + 4.0), Vec2::splat(side));
            vec![rect, corner]
        } else {
            split_rect(rect, 2)
        };
        self.compact = inset;
        let pic = self.picture();
        let draggable = matches!(self.step, 2 | 3 | 6);

        // Fibres reach out to radius ~2: step back to keep them in view.
        let s3_framing = Framing::at(if matches!(self.step, 3 | 5) { 7.0 } else { 5.2 });
        if cx.is_interactive() {
            // A press on q or −q grabs it (and the view does not orbit while it is held);
            // Shift + drag anywhere turns the picture in 4-D.
            if let Some(at) = crate::ui::s3::pressed_in(ui, rects[0]) {
                let cam = cx.next_camera(s3_framing);
                self.grab = if crate::ui::s3::turns_in_4d(ui) {
                    Some(Grab::Turn)
                } else if draggable {
                    match pic.pick(&cam, rects[0], at, &[self.rot, -self.rot], GRAB_RADIUS) {
                        Some(0) => Some(Grab::Q),
                        Some(_) => Some(Grab::MinusQ),
                        None => None,
                    }
                } else {
                    None
                };
            } else if !crate::ui::s3::primary_down(ui) {
                self.grab = None;
            }
        } else {
            self.grab = None;
        }
        let mut s3 = cx.view_held(ui, egui::Id::unique("hypersphere s3"), rects[0], s3_framing, self.grab.is_some());
        if self.grab.is_some() {
            self.drag_on_s3(&s3, &pic);
        }
        let mut labels = Vec::new();
        self.draw_s3(&mut s3.draw, &mut labels, &theme);
        for l in labels {
            s3.place(l, Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
        }
        s3.finish(ui);

        let obj_framing = if inset { Framing::at(4.6) } else { Framing::default() };
        let mut obj = cx.view_held(ui, egui::Id::unique("hypersphere object"), rects[1], obj_framing, draggable);
        if draggable
            && cx.is_interactive()
            && obj.response.dragged()
            && let Some(p1) = obj.response.interact_pointer_pos()
        {
            let p0 = p1 - obj.response.drag_delta();
            let turn = crate::ui::viewport::world_drag_rotation(rects[1], &obj.draw.camera, p0, p1);
            self.set_rot(turn * self.rot);
            self.push_trail();
        }
        match self.step {
            3 => self.draw_base(&mut obj, &theme),
            4 => {
                let (angle, q) = self.turn();
                obj.draw.airplane(
                    TURN_START,
                    OBJECT_SCALE,
                    theme.key_start().with_alpha(0.3),
                    theme.key_start().with_alpha(0.3),
                );
                draw_object(&mut obj, q, &theme);
                let axis = math::axis_angle_from_quat(self.rot).axis;
                obj.draw.line(
                    -axis * 1.6,
                    axis * 1.6,
                    Stroke::new(theme.foreground().with_alpha(0.6), 1.5).dashed(0.08),
                );
                if !self.compact {
                    let text = format!(
                        "object {}°, q {}°",
                        fmt_num(angle.to_degrees(), 0),
                        fmt_num(angle.to_degrees() * 0.5, 0)
                    );
                    obj.label_offset(
                        DVec3::new(0.0, -1.3, 0.0),
                        text,
                        theme.foreground(),
                        Vec2::ZERO,
                        Align2::CENTER_TOP,
                    );
                }
            }
            5 => {
                let by = self.acting();
                draw_object(&mut obj, by, &theme);
                if !self.compact {
                    obj.label_offset(
                        DVec3::new(0.0, -1.2, 0.0),
                        "the object at q(t)",
                        theme.foreground(),
                        Vec2::ZERO,
                        Align2::CENTER_TOP,
                    );
                }
            }
            _ => {
                draw_object(&mut obj, self.rot, &theme);
                if draggable && cx.is_interactive() && !self.compact {
                    obj.reference_label_offset(
                        DVec3::new(0.0, -1.25, 0.0),
                        "drag to turn",
                        theme.faint(),
                        Vec2::ZERO,
                        Align2::CENTER_TOP,
                    );
                }
            }
        }
        obj.finish(ui);
        if inset {
            ui.painter().rect_stroke(
                rects[1],
                4.0,
                egui::Stroke::new(1.0, crate::ui::theme::to_egui(theme.faint())),
                egui::StrokeKind::Outside,
            );
        } else {
            crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        }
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

    /// Moves the grabbed point with the pointer, in the screen plane through it.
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

    fn push_trail(&mut self) {
        const TRAIL: usize = 48;
        if self.trail.last().is_none_or(|l| l.dot(self.rot).abs() < 1.0 - 1e-7) {
            self.trail.push(self.rot);
        }
        if self.trail.len() > TRAIL {
            self.trail.remove(0);
        }
    }

    /// The step's title and explanation at the foot of the view (the title bar holds the
    /// scene's name in embeds).
    fn step_text_overlay(&self, ui: &Ui, rect: Rect, theme: &Theme) -> Overlay {
        let painter = ui.painter_at(rect);
        let narrow = rect.width() < 560.0;
        let (title, body) = step_text(self.step, self.act);
        let size = if narrow { 12.0 } else { 15.0 };
        let wrap = (rect.width() - 24.0).min(760.0);
        let text = theme.text();
        let mut job = egui::text::LayoutJob::default();
        job.append(
            &format!("{}/{STEPS} · {title}. ", self.step),
            0.0,
            egui::TextFormat { font_id: FontId::proportional(size + 1.0), color: text, ..Default::default() },
        );
        if !narrow && rect.height() >= 420.0 {
            job.append(
                body,
                0.0,
                egui::TextFormat { font_id: FontId::proportional(size), color: text, ..Default::default() },
            );
        }
        job.wrap.max_width = wrap;
        let g = painter.layout_job(job);
        let r = Align2::CENTER_BOTTOM.anchor_size(Pos2::new(rect.center().x, rect.bottom() - 6.0), g.size());
        Overlay::at(ui, r, g, theme)
    }
}

/// The object at `q`, with the world axes named.
fn draw_object(v: &mut View, q: DQuat, theme: &Theme) {
    v.draw.world_axes(1.3, 0.012);
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        v.label(DVec3::AXES[i] * 1.45, name, theme.axis(i));
    }
    v.draw.airplane(q, OBJECT_SCALE, theme.foreground(), theme.accent());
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

impl Scene for Hypersphere {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
        self.pole_text = format_quat_spec(self.pole);
        self.ortho = if self.proj == S3Projection::Ortho { 1.0 } else { 0.0 };
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn steps(&self) -> &'static [&'static str] {
        &STEP_TITLES
    }

    fn current_step(&self) -> Option<usize> {
        Some(usize::from(self.step.clamp(1, STEPS)) - 1)
    }

    fn show_step(&mut self, i: usize) {
        if i < usize::from(STEPS) {
            self.go_to(i as u8 + 1);
        }
    }

    fn describe(&self) -> String {
        let (title, _) = step_text(self.step, self.act);
        let what = match self.step {
            1 => format!(
                "a point {}° from 1 lands at tan(θ/2) = {}",
                fmt_num(self.psi().to_degrees(), 0),
                fmt_num((self.psi() * 0.5).tan(), 3)
            ),
            4 => {
                let (a, q) = self.turn();
                format!(
                    "turned {}° so far, quaternion {}",
                    fmt_num(a.to_degrees(), 0),
                    if q.dot(TURN_START) < 0.0 { "−q" } else { "q" }
                )
            }
            5 => {
                format!("every point multiplied on the {} by q(t) at t = {}", self.act.side_name(), fmt_num(self.t, 2))
            }
            _ => format!("the rotation is {}", super::describe_rotation(self.rot)),
        };
        format!("Step {} of {STEPS}, {title}: {what}.", self.step)
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        self.step_row(ui);
        if matches!(self.step, 1 | 4 | 5) {
            let act = &mut self.act;
            let step = self.step;
            crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
                if step == 5 {
                    ui.label("Multiply from the");
                    ui.selectable_value(act, Act::Left, "left");
                    ui.selectable_value(act, Act::Right, "right");
                }
            });
        }
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        self.essentials(ui, theme);
        let (title, body) = step_text(self.step, self.act);
        ui.label(RichText::new(title).strong());
        ui.label(body);
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            ui.label("Projection:");
            ui.selectable_value(&mut self.proj, S3Projection::Stereo, "stereographic");
            ui.selectable_value(&mut self.proj, S3Projection::Ortho, "orthographic (drop w)");
        });
        ui.checkbox(&mut self.shells, "Shells of equal rotation angle");
        slider(ui, &mut self.fibres, 0..=MAX_FIBRES, false, |s| s.text("Hopf fibres (steps 3, 5)"));
        if self.step > 1 {
            crate::ui::s3::turn_in_4d_toggle(ui);
        }
        ui.separator();
        let fields = [
            KeyField { name: "rot", color: None, text: &mut self.rot_text },
            KeyField { name: "pole", color: None, text: &mut self.pole_text },
        ];
        let title = "Rotation and pole (any spec, Enter to apply)";
        if let Some([r, p]) = key_editor(ui, theme, title, fields, parse_rotation, &mut self.text_error) {
            self.set_rot(r.quat);
            self.pole = p.quat;
        }
        if ui.button("Pole at the identity").clicked() {
            self.pole = DQuat::IDENTITY;
            self.pole_text = format_quat_spec(self.pole);
        }
        ui.separator();
        let w = math::to_wxyz(self.rot);
        ui.label(
            RichText::new(format!(
                "q = ({}, {}, {}, {})",
                fmt_num(w[0], 4),
                fmt_num(w[1], 4),
                fmt_num(w[2], 4),
                fmt_num(w[3], 4)
            ))
            .monospace(),
        );
        ui.label(
            RichText::new(format!(
                "−q = ({}, {}, {}, {}), the same rotation",
                fmt_num(-w[0], 4),
                fmt_num(-w[1], 4),
                fmt_num(-w[2], 4),
                fmt_num(-w[3], 4)
            ))
            .monospace(),
        );
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        self.animate(cx.time);
        // Reserved before the views, so their labels keep out of it; painted over them.
        let text = self.step_text_overlay(ui, rect, &cx.theme);
        if self.step == 1 {
            self.view_down(ui, rect, cx);
        } else {
            self.view_s3(ui, rect, cx);
        }
        text.paint(ui);
    }

    fn is_animating(&self) -> bool {
        self.playing || self.blending()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::testing::{drag, panel_and_view_run, read, scene};

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let s: Hypersphere = scene(
            "step=5&rot=axis-angle:0,0,1,90&t=0.25&proj=ortho&pole=euler:xyz:10,0,0&fibres=13&shells=0&act=right&play=1",
        );
        let mut h = HashState::new();
        s.write_state(&mut h);
        let s2: Hypersphere = scene(&h.to_hash_string());
        assert_eq!(
            (s2.step, s2.t, s2.proj, s2.fibres, s2.shells, s2.act, s2.playing),
            (5, 0.25, S3Projection::Ortho, 13, false, Act::Right, true)
        );
        // The hash keeps 6 significant digits.
        assert!(math::is_same_rotation(s2.rot, s.rot, 1e-6), "{:?} vs {:?}", s2.rot, s.rot);
        assert!(math::is_same_rotation(s2.pole, s.pole, 1e-6), "{:?} vs {:?}", s2.pole, s.pole);
        assert_eq!(s2.ortho, 1.0, "a deep link shows its projection at once, not a transition");

        let mut bad = Hypersphere::default();
        let notes =
            read(&mut bad, "step=0&fibres=25&act=up&shells=2&t=-1&rot=wxyz:0,0,0,0&pole=xyzw:nan,0,0,1&proj=fish");
        assert_eq!(notes.len(), 8, "{notes:?}");
        let d = Hypersphere::default();
        assert_eq!((bad.step, bad.fibres, bad.act, bad.shells, bad.t), (d.step, d.fibres, d.act, d.shells, d.t));
        assert!(math::is_same_rotation(bad.rot, default_rot(), 1e-12) && bad.pole == DQuat::IDENTITY);
    }

    #[test]
    fn presenter_steps_run_one_to_six_and_step_five_multiplies() {
        let mut s: Hypersphere = scene("step=1");
        assert_eq!(s.steps().len(), 6);
        for want in 2..=6 {
            s.show_step(usize::from(want) - 1);
            assert_eq!(s.step, want);
            if want == 5 {
                assert_eq!(s.act, Act::Left, "step 5 shows a multiplication even without act");
            }
        }
        s.show_step(6);
        assert_eq!(s.step, 6, "no step after 6: the presenter moves to the next scene");
    }

    #[test]
    fn the_720_degree_turn_reaches_minus_q_at_360_and_q_again() {
        let mut s: Hypersphere = scene("step=4");
        for (t, sign) in [(0.0, 1.0), (0.5, -1.0), (1.0, 1.0)] {
            s.t = t;
            let (angle, q) = s.turn();
            assert!((angle.to_degrees() - 720.0 * t).abs() < 1e-9);
            assert!((q - TURN_START * sign).length() < 1e-12, "t = {t}: {q:?}");
        }
        // In between, the same orientation is never met: half-way round is the 180° point away.
        s.t = 0.25;
        assert!(s.turn().1.dot(TURN_START).abs() < 1e-12);
    }

    #[test]
    fn step_five_moves_the_identity_to_q_t_and_ends_at_rot() {
        let mut s: Hypersphere = scene("step=5&act=left&rot=axis-angle:1,1,0,120");
        s.t = 1.0;
        assert!(math::is_same_rotation(s.acting(), s.rot, 1e-12));
        s.t = 0.0;
        assert!((s.acting() - DQuat::IDENTITY).length() < 1e-12);
    }

    #[test]
    fn dragging_the_point_on_s3_moves_the_rotation_and_not_the_camera() {
        let mut s: Hypersphere = scene("step=6");
        let before = s.rot;
        let ctx = egui::Context::default();
        let mut camera = Camera::default();
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
        let s3_rect = split_rect(rect, 2)[0];
        let cam = Camera { distance: 5.2, ..camera };
        let size = glam::DVec2::new(f64::from(s3_rect.width()), f64::from(s3_rect.height()));
        let screen = |q: DQuat| cam.project(math::stereographic_from_s3(q).expect("finite"), size).expect("visible");
        let start = screen(s.rot);
        let from = s3_rect.min + Vec2::new(start.x as f32, start.y as f32);
        drag(&ctx, &mut s, &mut camera, from, Vec2::new(4.0, 3.0), 5);
        assert_eq!(camera, Camera::default(), "a point drag must not orbit the camera");
        let moved = screen(s.rot) - start;
        // The first frame's movement only starts the drag; the point follows the rest.
        assert!(moved.x > 10.0 && moved.x < 21.0 && moved.y > 7.0 && moved.y < 16.0, "moved {moved:?}");
        assert!(math::quat_angle_between(s.rot, before) > 1e-3);
        // A drag away from the points orbits the camera instead.
        let mut s: Hypersphere = scene("step=6");
        let ctx = egui::Context::default();
        drag(&ctx, &mut s, &mut camera, s3_rect.min + Vec2::new(20.0, 20.0), Vec2::new(4.0, 3.0), 5);
        assert!(math::is_same_rotation(s.rot, before, 1e-12));
        assert_ne!(camera, Camera::default());
    }

    #[test]
    fn idle_unless_playing_or_changing_projection() {
        let mut s: Hypersphere = scene("step=2");
        assert!(!s.is_animating());
        s.proj = S3Projection::Ortho;
        assert!(s.is_animating(), "the stereographic → orthographic blend animates");
        s.animate(0.0);
        for k in 1..=20 {
            s.animate(f64::from(k) * 0.05);
        }
        assert_eq!(s.ortho, 1.0);
        assert!(!s.is_animating(), "and stops when there");
    }

    #[test]
    fn panel_and_view_run_for_a_few_frames() {
        panel_and_view_run::<Hypersphere>(&[
            "",
            "step=1",
            "step=3&fibres=24",
            "step=4&t=0.5",
            "step=5&act=right&fibres=0",
            "step=6&proj=ortho&pole=axis-angle:0,1,0,90",
        ]);
    }
}
