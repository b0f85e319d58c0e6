//! `slerp` (the default scene): unit quaternions live on the 4-D unit sphere S³; slerp moves
//! along the great arc between two of them at constant speed (slides "Quaternion
//! Interpolation", "SLERP"). Left: S³ projected to 3-D; right: the gimbal holding the object at
//! the same interpolated rotation; below: angular speed against t.

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq, InterpMethod, RotationPath};
use crate::render::draw::Stroke;
use crate::render::{Color, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_number, format_quat_spec, parse_rotation};
use crate::ui::gimbal::GimbalRig;
use crate::ui::plot::{Curve, LineStyle, Plot};
use crate::ui::s3::{FibreCache, S3Picture, pressed_in, primary_down};
use crate::ui::viewport::split_rect;
use crate::ui::widgets::{KeyField, fmt_num, key_editor};
use crate::ui::{Theme, View};
use egui::{Align2, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "slerp",
    title: "Slerp on the 4-D sphere of unit quaternions",
    tab: "Slerp",
    slides: "Quaternion Interpolation · SLERP",
    caption: "Every rotation is a unit quaternion, a point on the 4-D sphere S³, and q and −q are \
              the same rotation. Left: S³ squashed into 3-D (stereographic: the identity at the \
              centre, 180° rotations on the shell, −1 at infinity; or orthographic: drop w). \
              Slerp follows the great arc from q0 to q1 at constant speed (equal ticks); nlerp \
              normalizes the straight chord and speeds up in the middle (uneven ticks). Right: the \
              gimbal holds the object at the same rotation. Below: angular speed against t.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once.
static KEYS: &[Key<Slerp>] = &[
    Key {
        name: "from",
        read: |s, v, w| state::set(&mut s.from, math::to_canonical(state::rotation(v, w)?)),
        write: |s| Some(format_quat_spec(s.from)),
    },
    Key {
        name: "to",
        read: |s, v, w| state::set(&mut s.to, math::to_canonical(state::rotation(v, w)?)),
        write: |s| Some(format_quat_spec(s.to)),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "method",
        read: |s, v, _| match state::method(v)? {
            m @ (InterpMethod::Slerp | InterpMethod::Nlerp | InterpMethod::Lerp) => state::set(&mut s.method, m),
            m => Err(format!("this scene shows slerp, nlerp or lerp, not {}", m.name())),
        },
        write: |s| Some(s.method.name().to_owned()),
    },
    Key {
        name: "proj",
        read: |s, v, _| state::set(&mut s.proj, state::projection(v)?),
        write: |s| state::projection_name(s.proj),
    },
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "long",
        read: |s, v, _| state::set(&mut s.long_way, state::flag(v)?),
        write: |s| state::write_flag(s.long_way),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
    Key {
        name: "pole",
        read: |s, v, w| state::set(&mut s.pole, state::rotation(v, w)?),
        write: |s| s.has_pole().then(|| format_quat_spec(s.pole)),
    },
    Key {
        name: "shells",
        read: |s, v, _| state::set(&mut s.shells, state::flag(v)?),
        write: |s| state::write_flag(s.shells),
    },
    Key {
        name: "fibres",
        read: |s, v, _| state::set(&mut s.fibres, state::usize_in(v, 0..=24)?),
        write: |s| (s.fibres > 0).then(|| s.fibres.to_string()),
    },
];

/// The presenter's steps: (projection, long way).
const SLERP_STEPS: [(Projection, bool); 3] =
    [(Projection::Stereo, false), (Projection::Ortho, false), (Projection::Ortho, true)];

const SAMPLES: usize = 128;
const TICKS: usize = 10;

/// How S³ is squashed into 3-D (`proj` in the URL).
use crate::math::S3Projection as Projection;
use crate::ui::s3::{Labels, draw_reference as draw_s3_reference};
use crate::ui::viewport::ViewLabel;

/// What a press in the S³ view grabbed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S3Grab {
    /// The q(t) marker: moves `t` along the arc.
    Marker,
    From,
    To,
    /// Shift + drag: the picture turns in 4-D (the pole moves).
    Turn,
}

/// Presses this close to a point grab it (points).
const GRAB_RADIUS: f32 = 22.0;

/// What a drag in the gimbal view turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum DragTarget {
    Camera,
    From,
    To,
}

pub struct Slerp {
    from: DQuat,
    to: DQuat,
    t: f64,
    method: InterpMethod,
    proj: Projection,
    seq: EulerSeq,
    long_way: bool,
    playing: bool,
    last_time: Option<f64>,
    drag: DragTarget,
    from_text: String,
    to_text: String,
    text_error: Option<String>,
    /// The rotation at the centre of the S³ picture (`pole`).
    pole: DQuat,
    shells: bool,
    fibres: usize,
    s3_grab: Option<S3Grab>,
    fibre_cache: FibreCache,
}

/// Default keys: 120° about y and 140° about a tilted x, far enough apart that the arc curves
/// visibly and both antipodes stay in view.
fn default_from() -> DQuat {
    math::quat_from_axis_angle(DVec3::Y, 120f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

fn default_to() -> DQuat {
    math::quat_from_axis_angle(DVec3::new(1.0, 0.0, 0.35), 140f64.to_radians()).unwrap_or(DQuat::IDENTITY)
}

impl Default for Slerp {
    fn default() -> Self {
        let (from, to) = (default_from(), default_to());
        Self {
            from,
            to,
            t: 0.35,
            method: InterpMethod::Slerp,
            proj: Projection::Stereo,
            seq: EulerSeq::from_name("xyz").unwrap_or(EulerSeq::ALL[0]),
            long_way: false,
            playing: false,
            last_time: None,
            drag: DragTarget::Camera,
            from_text: format_quat_spec(from),
            to_text: format_quat_spec(to),
            text_error: None,
            pole: DQuat::IDENTITY,
            shells: false,
            fibres: 0,
            s3_grab: None,
            fibre_cache: FibreCache::default(),
        }
    }
}

/// Which way the drawn arc goes and why, for `q0·q1 = dot` (the readout follows "Long way").
fn way_note(dot: f64, long_way: bool) -> &'static str {
    match (dot < 0.0, long_way) {
        (true, false) => "q0·q1 < 0, so slerp flips q1 to −q1 (the same rotation) to take the short way.",
        (false, false) => "q0·q1 ≥ 0: q1 is already on q0's side, so slerp's arc is the short way.",
        (true, true) => "Long way: q1 is kept on the far side of S³ (q0·q1 < 0), so the arc turns the long way round.",
        (false, true) => "Long way: slerp goes to −q1 (the same rotation), so the arc turns the long way round.",
    }
}

impl Slerp {
    fn path(&self, method: InterpMethod) -> Option<RotationPath> {
        RotationPath::from_two(method, self.from, self.to, self.long_way)
    }

    /// The rotation the object shows at `t` (the raw chord is normalized: it is nlerp's).
    fn current(&self) -> DQuat {
        self.path(self.method).map_or(self.from, |p| p.eval(self.t).normalize())
    }

    fn picture(&self) -> S3Picture {
        S3Picture { pole: self.pole, ..S3Picture::of(self.proj) }
    }

    fn project(&self, q: DQuat) -> Option<DVec3> {
        self.picture().project(q)
    }

    fn has_pole(&self) -> bool {
        self.pole.dot(DQuat::IDENTITY).abs() < 1.0 - 1e-12
    }

    /// q1 as drawn: on q0's side of S³ (the short way), or opposite for the long way.
    fn to_drawn(&self) -> DQuat {
        let aligned = math::align_sign(self.from, self.to);
        if self.long_way { -aligned } else { aligned }
    }

    /// Projected polyline of a path, split where it leaves for infinity.
    fn projected_path(&self, path: &RotationPath) -> Vec<Vec<DVec3>> {
        let mut runs = vec![Vec::new()];
        for i in 0..=SAMPLES {
            let q = path.eval(i as f64 / SAMPLES as f64);
            let q = if matches!(path, RotationPath::Lerp { .. }) && self.proj == Projection::Ortho {
                q
            } else {
                q.normalize()
            };
            match self.project(q).filter(|p| p.length() < 6.0) {
                Some(p) => runs.last_mut().map_or((), |r| r.push(p)),
                None => runs.push(Vec::new()),
            }
        }
        runs.retain(|r| r.len() > 1);
        runs
    }

    fn draw_s3(&mut self, d: &mut DrawData, labels: &mut Labels, theme: &Theme) {
        let fg = theme.foreground();
        let pic = self.picture();
        if self.has_pole() {
            // Seen from another pole: the shells are about the pole; the identity is a point.
            pic.shells(d, labels, theme, if self.shells { &[45.0, 90.0, 135.0, 180.0] } else { &[180.0] });
            d.point(DVec3::ZERO, fg, 7.0);
            if self.pole.dot(self.from).abs() < 1.0 - 1e-9 {
                labels.push(ViewLabel::new(DVec3::ZERO, "pole", fg));
            }
            if let Some(p) = pic.project(DQuat::IDENTITY).filter(|p| p.length() < 4.0) {
                d.point(p, fg, 9.0);
                labels.push(ViewLabel::new(p, "1 (identity)", fg));
            }
        } else {
            draw_s3_reference(d, labels, theme, self.proj, "1 (identity)");
            if self.shells && self.proj == Projection::Stereo {
                pic.shells(d, labels, theme, &[45.0, 135.0]);
            }
        }
        if self.fibres > 0 {
            self.fibre_cache.draw(&pic, d, theme, self.fibres, math::S3Side::Right, DVec3::Z);
        }

        // Keys and their antipodes (the double cover).
        let to_drawn = self.to_drawn();
        // The whole great circle: the rest of it (through −q0 and −q1) dashed.
        let (_, rest) = pic.great_circle(self.from, to_drawn);
        for run in rest {
            d.polyline(&run, Stroke::new(fg.with_alpha(0.45), 1.5).dashed(0.06));
        }
        for (q, name, color) in [(self.from, "q0", theme.key_start()), (to_drawn, "q1", theme.key_end())] {
            if let Some(p) = self.project(q) {
                d.point(p, color, 14.0);
                labels.push(ViewLabel::new(p, name, color));
            }
            if let Some(p) = self.project(-q).filter(|p| p.length() < 4.0) {
                d.point(p, color.with_alpha(0.55), 10.0);
                labels.push(ViewLabel::new(p, format!("−{name}"), color));
            }
        }

        // Slerp arc with equal-t ticks; nlerp's ticks on the same arc, uneven.
        if let Some(slerp) = self.path(InterpMethod::Slerp) {
            for run in self.projected_path(&slerp) {
                d.polyline(&run, Stroke::new(fg, 3.0));
            }
            for k in 0..=TICKS {
                if let Some(p) = self.project(slerp.eval(k as f64 / TICKS as f64)) {
                    d.point(p, fg, 7.0);
                }
            }
        }
        if let Some(nlerp) = self.path(InterpMethod::Nlerp) {
            for k in 1..TICKS {
                if let Some(p) = self.project(nlerp.eval(k as f64 / TICKS as f64).normalize()) {
                    d.point(p, theme.warning(), 6.0);
                }
            }
        }
        if self.proj == Projection::Ortho
            && let Some(lerp) = self.path(InterpMethod::Lerp)
        {
            // The raw 4-D chord projects to a straight segment here.
            // (Orthographic keeps straight lines straight, from any pole.)
            let ends = (self.project(lerp.eval(0.0)), self.project(lerp.eval(1.0)), self.project(lerp.eval(0.5)));
            if let (Some(a), Some(b), Some(mid)) = ends {
                d.line(a, b, Stroke::new(fg.with_alpha(0.6), 2.0).dashed(0.06));
                labels.push(ViewLabel::new(mid, format!("chord |q| = {}", fmt_num(lerp.eval(0.5).length(), 3)), fg));
            }
        }
        let cur = self.current();
        if let Some(p) = self.project(cur) {
            d.point(p, fg, 16.0);
            d.point(p, theme.background(), 7.0);
        }
    }

    /// A drag in the S³ view: moves the grabbed key or the marker, or turns the picture.
    fn drag_on_s3(&mut self, grab: S3Grab, v: &View) {
        let pic = self.picture();
        let delta = v.response.drag_delta();
        match grab {
            S3Grab::Turn => self.pole = pic.turned_by_drag(&v.draw.camera, delta),
            S3Grab::From | S3Grab::To => {
                let held = if grab == S3Grab::From { self.from } else { self.to_drawn() };
                if let Some(q) = pic.dragged(&v.draw.camera, v.size(), held, delta) {
                    *(if grab == S3Grab::From { &mut self.from } else { &mut self.to }) = math::to_canonical(q);
                    self.from_text = format_quat_spec(self.from);
                    self.to_text = format_quat_spec(self.to);
                }
            }
            S3Grab::Marker => {
                // t of the arc sample drawn nearest the pointer.
                let (Some(at), Some(path)) = (v.response.interact_pointer_pos(), self.path(self.method)) else {
                    return;
                };
                let near = (0..=SAMPLES)
                    .filter_map(|i| {
                        let t = i as f64 / SAMPLES as f64;
                        Some((t, pic.screen(&v.draw.camera, v.rect, path.eval(t).normalize())?.distance(at)))
                    })
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                if let Some((t, _)) = near {
                    self.t = t;
                }
            }
        }
    }

    /// Angular speed (° per unit t) of slerp and nlerp against t: flat for slerp, a bump in the
    /// middle for nlerp.
    fn speed_plot(&self, rect: Rect, theme: &Theme) -> Plot {
        let wide = rect.width() >= 600.0;
        let speed = |m: InterpMethod, name: &str, color: Color, style: LineStyle| {
            let path = self.path(m);
            let pts = (0..=64)
                .map(|i| i as f64 / 64.0)
                .map(|t| (t, path.as_ref().map_or(0.0, |p| p.angular_speed(t).to_degrees())))
                .collect();
            Curve::new(name, pts, color, style).width(2.5)
        };
        Plot::new(if wide { "angular speed (° per unit t)" } else { "speed (°/t)" })
            .x_title("t")
            .x_range(0.0, 1.0)
            .y_include(0.0)
            .curve(speed(InterpMethod::Slerp, "slerp", theme.foreground(), LineStyle::Solid))
            .curve(speed(
                InterpMethod::Nlerp,
                if wide { "nlerp (= lerp, normalized)" } else { "nlerp" },
                theme.warning(),
                LineStyle::Dashed,
            ))
            .cursor(self.t, None)
    }
}

impl Scene for Slerp {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        state::read(KEYS, self, hash, notes);
        self.from_text = format_quat_spec(self.from);
        self.to_text = format_quat_spec(self.to);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn steps(&self) -> &'static [&'static str] {
        &["Slerp on S³, stereographic", "The same arc, orthographic (drop w)", "The long way round"]
    }

    fn current_step(&self) -> Option<usize> {
        SLERP_STEPS.iter().position(|s| *s == (self.proj, self.long_way))
    }

    fn show_step(&mut self, i: usize) {
        if let Some(&(proj, long)) = SLERP_STEPS.get(i) {
            self.proj = proj;
            self.long_way = long;
        }
    }

    fn describe(&self) -> String {
        format!(
            "{} from q0 to q1{}, t = {}: rotation {}.",
            self.method.name(),
            if self.long_way { " the long way" } else { "" },
            fmt_num(self.t, 2),
            super::describe_rotation(self.current())
        )
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        let method = &mut self.method;
        crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
            ui.label("The object follows:");
            for m in [InterpMethod::Slerp, InterpMethod::Nlerp, InterpMethod::Lerp] {
                ui.selectable_value(method, m, m.name());
            }
        });
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        self.essentials(ui, theme);
        ui.horizontal(|ui| {
            ui.label("Projection:");
            ui.selectable_value(&mut self.proj, Projection::Stereo, "stereographic");
            ui.selectable_value(&mut self.proj, Projection::Ortho, "orthographic (drop w)");
        });
        ui.checkbox(&mut self.long_way, "Long way (through −q1)");
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut self.shells, "Shells");
            crate::ui::widgets::slider(ui, &mut self.fibres, 0..=24, false, |s| s.text("Hopf fibres"));
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Centre of the picture:");
            if ui.selectable_label(!self.has_pole(), "1").clicked() {
                self.pole = DQuat::IDENTITY;
            }
            let at_q0 = self.pole.dot(self.from).abs() > 1.0 - 1e-12;
            if ui
                .selectable_label(at_q0, "q0")
                .on_hover_text("every great circle through q0, slerp's included, is then a straight line")
                .clicked()
            {
                self.pole = self.from;
            }
        });
        ui.label(
            RichText::new("In the S³ view: drag q0, q1 or the q(t) marker; Shift+drag turns the picture in 4-D.")
                .small(),
        );
        crate::ui::s3::turn_in_4d_toggle(ui);
        let dot = self.from.dot(self.to);
        let short = math::quat_angle_between(self.from, self.to).to_degrees();
        ui.label(format!(
            "q0·q1 = {}. The short way turns {}°, the long way {}°. {}",
            fmt_num(dot, 3),
            fmt_num(short, 1),
            fmt_num(360.0 - short, 1),
            way_note(dot, self.long_way)
        ));

        ui.separator();
        let fields = [
            KeyField { name: "q0", color: Some(theme.key_start()), text: &mut self.from_text },
            KeyField { name: "q1", color: Some(theme.key_end()), text: &mut self.to_text },
        ];
        let title = "Keys (any spec, Enter to apply)";
        if let Some([a, b]) = key_editor(ui, theme, title, fields, parse_rotation, &mut self.text_error) {
            self.from = math::to_canonical(a.quat);
            self.to = math::to_canonical(b.quat);
        }
        ui.horizontal(|ui| {
            ui.label("Drag in the gimbal view turns:");
            ui.selectable_value(&mut self.drag, DragTarget::Camera, "camera");
            ui.selectable_value(&mut self.drag, DragTarget::From, "q0");
            ui.selectable_value(&mut self.drag, DragTarget::To, "q1");
        });

        ui.separator();
        let cur = self.current();
        let w = math::to_wxyz(cur);
        ui.label(
            RichText::new(format!(
                "q(t) = ({}, {}, {}, {})",
                fmt_num(w[0], 4),
                fmt_num(w[1], 4),
                fmt_num(w[2], 4),
                fmt_num(w[3], 4)
            ))
            .monospace(),
        );
        if let Some(p) = self.path(self.method) {
            let s = p.sample(self.t);
            ui.label(
                RichText::new(format!(
                    "{}° from q0, {}°/t",
                    fmt_num(s.angle_from_start.to_degrees(), 2),
                    fmt_num(s.angular_speed.to_degrees(), 1)
                ))
                .monospace(),
            );
            if let Some(n) = s.norm {
                ui.label(
                    RichText::new(format!("raw chord |q| = {} (not a rotation until normalized)", fmt_num(n, 4)))
                        .color(warn),
                );
            }
        }
        crate::ui::widgets::representation_readout(ui, cur, self.seq, warn);
        egui::CollapsingHeader::new("q0 and q1 as w, x, y, z (kept unit as you slide)").show(ui, |ui| {
            let mut changed = false;
            for (name, key) in [("q0", &mut self.from), ("q1", &mut self.to)] {
                ui.label(RichText::new(name).strong());
                changed |= crate::ui::widgets::unit_quat_sliders(ui, key);
            }
            if changed {
                self.from_text = format_quat_spec(self.from);
                self.to_text = format_quat_spec(self.to);
            }
        });
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            self.t = (self.t + (cx.time - last).clamp(0.0, 0.1) * 0.2) % 1.0;
        }
        let plot_h = (rect.height() * 0.24).clamp(64.0, 170.0);
        let views_rect = Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h));
        let plot_rect = Rect::from_min_max(Pos2::new(rect.min.x, rect.max.y - plot_h), rect.max);
        let rects = split_rect(views_rect, 2);

        // Left: S³. A press on q0, q1 or the marker grabs it; Shift + drag turns the picture in 4-D.
        let pic = self.picture();
        let s3_framing = Framing::at(5.2);
        let s3_camera = cx.next_camera(s3_framing);
        if !cx.is_interactive() {
            self.s3_grab = None;
        } else if let Some(at) = pressed_in(ui, rects[0]) {
            let points = [self.current(), self.from, self.to_drawn()];
            self.s3_grab = if crate::ui::s3::turns_in_4d(ui) {
                Some(S3Grab::Turn)
            } else {
                match pic.pick(&s3_camera, rects[0], at, &points, GRAB_RADIUS) {
                    Some(0) => Some(S3Grab::Marker),
                    Some(1) => Some(S3Grab::From),
                    Some(_) => Some(S3Grab::To),
                    None => None,
                }
            };
        } else if !primary_down(ui) {
            self.s3_grab = None;
        }
        let mut s3 = cx.view_held(ui, egui::Id::unique("slerp s3"), rects[0], s3_framing, self.s3_grab.is_some());
        if let Some(grab) = self.s3_grab
            && s3.response.dragged()
        {
            self.drag_on_s3(grab, &s3);
        }
        let mut labels = Vec::new();
        self.draw_s3(&mut s3.draw, &mut labels, &theme);
        for l in labels {
            s3.place(l, Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
        }
        s3.finish(ui);

        // Right: the gimbal at q(t), with ghosts of the keys and a trail.
        let drag_key = self.drag != DragTarget::Camera;
        let mut gv = cx.view_held(ui, egui::Id::unique("slerp gimbal"), rects[1], Framing::default(), drag_key);
        if drag_key
            && cx.is_interactive()
            && gv.response.dragged()
            && let Some(p1) = gv.response.interact_pointer_pos()
        {
            let p0 = p1 - gv.response.drag_delta();
            let world_drag = crate::ui::viewport::world_drag_rotation(rects[1], &gv.draw.camera, p0, p1);
            let key = if self.drag == DragTarget::From { &mut self.from } else { &mut self.to };
            *key = math::to_canonical((world_drag * *key).normalize());
            self.from_text = format_quat_spec(self.from);
            self.to_text = format_quat_spec(self.to);
        }
        let cur = self.current();
        let g = GimbalRig::posed(self.seq, cur);
        let mut glabels = Vec::new();
        g.draw(&mut gv.draw, &mut glabels, &theme);
        for (q, c) in [(self.from, theme.key_start()), (self.to, theme.key_end())] {
            gv.draw.airplane(q, 0.41, c.with_alpha(0.4), c.with_alpha(0.4));
        }
        let tracer = DVec3::new(0.9, 0.0, 0.0) * 0.42 * 1.15;
        if let Some(path) = self.path(self.method) {
            let pts: Vec<DVec3> = (0..=64).map(|i| path.eval(i as f64 / 64.0).normalize() * tracer).collect();
            gv.draw.polyline(&pts, Stroke::new(theme.faint(), 1.5).dashed(0.05));
            let done = ((self.t * 64.0).round() as usize).min(64);
            gv.draw.trail(&pts[..=done], Stroke::new(theme.foreground(), 3.0).on_top(), 0.2);
        }
        for (at, text, color) in glabels {
            gv.label_offset(at, text, color, Vec2::new(6.0, -6.0), Align2::LEFT_BOTTOM);
        }
        gv.finish(ui);
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        self.speed_plot(plot_rect, &theme).paint(&ui.painter_at(plot_rect), plot_rect, &theme);
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Camera;

    #[test]
    fn the_way_readout_follows_the_long_way_box() {
        for dot in [-0.5, 0.0, 0.5] {
            assert!(way_note(dot, true).starts_with("Long way") && !way_note(dot, true).contains("short way"));
            assert!(way_note(dot, false).contains("the short way"));
        }
    }

    #[test]
    fn drawn_arc_is_the_math_cores_slerp() {
        let s = Slerp::default();
        let path = s.path(InterpMethod::Slerp).expect("path");
        // Against the textbook formula, written out here: (sin((1−t)Ω) q0 + sin(tΩ) q1) / sin Ω,
        // Ω the angle between q0 and q1 on S³ (the default pair is less than 90° apart).
        let (q0, q1) = (s.from, s.to);
        let cos = q0.x * q1.x + q0.y * q1.y + q0.z * q1.z + q0.w * q1.w;
        assert!(cos > 0.0 && cos < 0.999, "the default pair is a short arc, not a point: cos Ω = {cos}");
        let omega = cos.acos();
        for i in 0..=SAMPLES {
            let t = i as f64 / SAMPLES as f64;
            let (a, b) = (((1.0 - t) * omega).sin() / omega.sin(), (t * omega).sin() / omega.sin());
            let expect = [a * q0.x + b * q1.x, a * q0.y + b * q1.y, a * q0.z + b * q1.z, a * q0.w + b * q1.w];
            let got = path.eval(t).to_array();
            let err = got.iter().zip(expect).map(|(g, e)| (g - e).abs()).fold(0.0, f64::max);
            assert!(err < 1e-12, "t = {t}: {got:?} vs {expect:?}");
        }
        let runs = s.projected_path(&path);
        let drawn: usize = runs.iter().map(Vec::len).sum();
        assert_eq!(drawn, SAMPLES + 1, "every sample of the short arc is drawn");
        for (i, p) in runs[0].iter().enumerate() {
            let t = i as f64 / SAMPLES as f64;
            let expect = math::stereographic_from_s3(math::slerp(s.from, s.to, t)).expect("finite");
            assert!((*p - expect).length() < 1e-12);
        }
    }

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let mut s = Slerp::default();
        let mut notes = Vec::new();
        s.read_state(
            &HashState::parse("from=axis-angle:0,0,1,10&to=euler:xyz:0,0,170&t=0.8&proj=ortho&long=1&method=nlerp"),
            &mut notes,
        );
        assert!(notes.is_empty(), "{notes:?}");
        let mut h = HashState::new();
        s.write_state(&mut h);
        let mut s2 = Slerp::default();
        s2.read_state(&h, &mut notes);
        assert!(notes.is_empty(), "{notes:?}");
        assert!(s.from.dot(s2.from) > 1.0 - 1e-9 && s.to.dot(s2.to) > 1.0 - 1e-9);
        assert_eq!((s2.t, s2.proj, s2.long_way, s2.method), (0.8, Projection::Ortho, true, InterpMethod::Nlerp));
        s.read_state(&HashState::parse("t=7&proj=fisheye&method=squad&from=wxyz:0,0,0,0"), &mut notes);
        assert_eq!(notes.len(), 4, "{notes:?}");
        assert_eq!(s.t, 0.35);
    }

    #[test]
    fn s3_keys_round_trip_and_default_off() {
        let mut s = Slerp::default();
        let mut h = HashState::new();
        s.write_state(&mut h);
        let text = h.to_hash_string();
        assert!(!text.contains("pole") && !text.contains("shells") && !text.contains("fibres"), "{text}");
        let mut notes = Vec::new();
        s.read_state(&HashState::parse("pole=axis-angle:0,1,0,120&shells=1&fibres=7"), &mut notes);
        assert!(notes.is_empty(), "{notes:?}");
        let mut h = HashState::new();
        s.write_state(&mut h);
        let mut s2 = Slerp::default();
        s2.read_state(&h, &mut notes);
        assert!(math::is_same_rotation(s2.pole, s.pole, 1e-6) && s2.shells && s2.fibres == 7, "{notes:?}");
        s.read_state(&HashState::parse("pole=wxyz:0,0,0,0&fibres=30&shells=2"), &mut notes);
        assert_eq!(notes.len(), 3, "{notes:?}");
    }

    #[test]
    fn with_the_pole_at_q0_slerp_is_a_straight_line_from_the_centre() {
        let s = Slerp { pole: default_from(), ..Slerp::default() };
        let path = s.path(InterpMethod::Slerp).expect("path");
        let runs = s.projected_path(&path);
        let pts: Vec<DVec3> = runs.into_iter().flatten().collect();
        assert!(pts[0].length() < 1e-12, "q0 at the centre");
        let dir = pts[pts.len() - 1].normalize();
        for p in &pts {
            assert!(p.cross(dir).length() < 1e-9, "{p:?} off the line");
        }
    }

    /// The S³ view's rect in the test harness's 800×600 frame.
    fn s3_rect() -> Rect {
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
        let plot_h = (rect.height() * 0.24).clamp(64.0, 170.0);
        split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, rect.max.y - plot_h)), 2)[0]
    }

    #[test]
    fn dragging_q0_on_s3_moves_it_and_shift_drag_turns_the_picture() {
        use crate::scenes::testing::drag;
        let ctx = egui::Context::default();
        let mut s = Slerp { t: 0.6, ..Slerp::default() };
        let mut camera = Camera::default();
        let cam = Camera { distance: 5.2, ..camera };
        let from = s.picture().screen(&cam, s3_rect(), s.from).expect("visible");
        let (q0, q1) = (s.from, s.to);
        drag(&ctx, &mut s, &mut camera, from, Vec2::new(5.0, 4.0), 5);
        assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
        let moved = s.picture().screen(&cam, s3_rect(), s.from).expect("visible") - from;
        assert!(moved.x > 12.0 && moved.x < 26.0 && moved.y > 9.0 && moved.y < 21.0, "moved {moved:?}");
        assert!(math::is_same_rotation(s.to, q1, 1e-12) && !math::is_same_rotation(s.from, q0, 1e-4));

        // The marker: dragging it along the arc changes t only.
        let ctx = egui::Context::default();
        let mut s = Slerp { t: 0.5, ..Slerp::default() };
        let at = s.picture().screen(&cam, s3_rect(), s.current()).expect("visible");
        let towards = s.picture().screen(&cam, s3_rect(), s.from).expect("visible") - at;
        drag(&ctx, &mut s, &mut camera, at, towards / 6.0, 5);
        assert!(s.t < 0.3, "t = {}", s.t);
        assert!(math::is_same_rotation(s.from, q0, 1e-12));

        // Shift + drag anywhere: the pole moves, the keys stay.
        let ctx = egui::Context::default();
        let mut s = Slerp::default();
        let shift = egui::Modifiers { shift: true, ..Default::default() };
        let p = s3_rect().min + Vec2::new(30.0, 30.0);
        // Modifiers stay held from the event that changes them.
        let first = vec![egui::Event::ModifiersChanged(shift), egui::Event::PointerMoved(p)];
        crate::scenes::testing::frame(&ctx, &mut s, &mut camera, first, 0.0);
        let press = egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed: true,
            modifiers: shift,
        };
        crate::scenes::testing::frame(&ctx, &mut s, &mut camera, vec![press], 0.1);
        for k in 0..5 {
            let m = p + Vec2::new(6.0 * (k + 1) as f32, 0.0);
            crate::scenes::testing::frame(
                &ctx,
                &mut s,
                &mut camera,
                vec![egui::Event::PointerMoved(m)],
                0.2 + 0.05 * f64::from(k),
            );
        }
        assert!(s.has_pole(), "the picture turned in 4-D");
        assert!(math::is_same_rotation(s.from, q0, 1e-12) && math::is_same_rotation(s.to, q1, 1e-12));
    }
}
