//! `squad`: through more than two keys (slide "To interpolate more than two points"). Four curves
//! through the same keys, from rough to smooth: piecewise slerp joins great arcs at the keys
//! (C⁰: a corner at every interior key, its angular speed jumps there); Shoemake's squad bends
//! each arc towards control points sᵢ so the speed is continuous (C¹) but its angular
//! acceleration jumps at the keys; the C² rotation spline (scipy's `RotationSpline`) has
//! continuous speed and acceleration; min-accel is the curve with the least `∫‖dω/dt‖² dt`
//! (a Riemannian cubic, natural ends). Left: the curves on S³ (stereographic or orthographic);
//! right: the object at q(t) with the trails of a body-fixed point; below: angular speed and
//! angular acceleration against t, with each curve's `∫‖dω/dt‖²` in the panel.

use std::cell::RefCell;
use std::rc::Rc;

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, InterpMethod, MinAccelSpline, Motion, RotationPath, RotationSpline, SquadSpline};
use crate::math::{S3Projection as Projection, project_s3};
use crate::render::color::palette;
use crate::render::draw::Stroke;
use crate::render::{Camera, Color, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_number, format_quat_spec, parse_rotation};
use crate::ui::Theme;
use crate::ui::plot::{Curve, Frame, LineStyle, Mark, Plot};
use crate::ui::s3::{Labels, draw_reference as draw_s3_reference};
use crate::ui::theme::to_egui;
use crate::ui::viewport::ViewLabel;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "squad",
    title: "Many keys: slerp, squad, spline, min-accel",
    tab: "Many keys",
    slides: "To interpolate more than two points",
    caption: "Four curves through the same keys (blue). Slerp from key to key (orange) turns a corner \
              at every interior key: its angular speed jumps there. Squad (black; white on the dark theme) bends each arc \
              towards control points s1, s2, … (Shoemake: s = q·exp(−(log(q*·next) + \
              log(q*·previous))/4)) so speed runs on smoothly (C¹), but its angular acceleration \
              jumps at the keys. The C² rotation spline (green, scipy's RotationSpline) keeps \
              speed and acceleration continuous; min-accel (purple) is the curve with the least \
              ∫|dω/dt|² dt through the keys. Left: the curves on S³; right: the object at t and \
              the paths of a point fixed on it; below: angular speed and acceleration against t.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Squad>] = &[
    Key {
        name: "keys",
        read: |s, v, w| {
            let list = state::rotation_list(v, w)?;
            if !URL_KEYS.contains(&list.len()) {
                return Err(format!(
                    "{} given, this scene takes {} to {}",
                    list.len(),
                    URL_KEYS.start(),
                    URL_KEYS.end()
                ));
            }
            s.keys = list.iter().map(|r| math::to_canonical(r.quat)).collect();
            s.reset_times();
            s.selected = s.selected.min(s.keys.len() - 1);
            s.sync_texts();
            Ok(())
        },
        write: |s| Some(s.keys.iter().map(|q| format_quat_spec(*q)).collect::<Vec<_>>().join(";")),
    },
    // After `keys`: one time per key.
    Key {
        name: "times",
        read: |s, v, _| state::set(&mut s.times, parse_times(v, s.keys.len())?),
        write: |s| {
            (s.times != math::uniform_times(s.keys.len()))
                .then(|| s.times.iter().map(|t| fmt_num(*t, 4)).collect::<Vec<_>>().join(","))
        },
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "method",
        read: |s, v, _| {
            let m = state::method(v)?;
            let m = Method::of(m)
                .ok_or_else(|| format!("this scene shows slerp, squad, spline and min-accel, not {}", m.name()))?;
            state::set(&mut s.method, m)
        },
        write: |s| Some(s.method.interp().name().to_owned()),
    },
    Key {
        name: "show",
        read: |s, v, _| {
            let mut show = Shown::NONE;
            for name in v.split(',').filter(|n| !n.is_empty()) {
                let m = Method::ALL
                    .into_iter()
                    .find(|m| m.short_name() == name)
                    .ok_or("expected names from slerp, squad, spline, min-accel")?;
                show = show.with(m);
            }
            state::set(&mut s.show, show)
        },
        write: |s| (s.show != Shown::ALL).then(|| s.shown().map(Method::short_name).collect::<Vec<_>>().join(",")),
    },
    Key {
        name: "proj",
        read: |s, v, _| state::set(&mut s.proj, state::projection(v)?),
        write: |s| state::projection_name(s.proj),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
];

/// Keys a URL may give; the panel keeps at least [`PANEL_MIN_KEYS`].
const URL_KEYS: std::ops::RangeInclusive<usize> = 2..=8;
const PANEL_MIN_KEYS: usize = 3;
const MAX_KEYS: usize = 8;
/// Samples per segment for the drawn curves.
const SEG_SAMPLES: usize = 48;
/// The body-fixed point whose paths the right view draws (object space: ahead of the left wing,
/// outside the object).
const TRACER: DVec3 = DVec3::new(0.3, 1.0, 0.6);
const OBJECT_SCALE: f64 = 0.6;
/// Stereographic points farther out than this are treated as "at infinity" and not drawn.
const FAR: f64 = 6.0;
/// The closest two key times may come when dragged (units of t).
const MIN_GAP: f64 = 0.03;
/// Default keys: spread around the identity so the stereographic picture reads, with segments
/// of 75°, 150° and 97°, so piecewise slerp turns sharp corners and its speed steps up and down.
fn default_keys() -> Vec<DQuat> {
    let aa = |x: f64, y: f64, z: f64, deg: f64| {
        math::quat_from_axis_angle(DVec3::new(x, y, z), deg.to_radians()).unwrap_or(DQuat::IDENTITY)
    };
    vec![
        aa(-0.84, -0.47, 0.28, 113.0),
        aa(-0.9, 0.3, 0.3, 73.0),
        aa(0.74, 0.64, -0.21, 101.0),
        aa(0.81, -0.12, 0.58, 94.0),
    ]
}

/// The scene's four curves through the keys, in drawing and legend order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Method {
    Slerp,
    Squad,
    Spline,
    MinAccel,
}

impl Method {
    const ALL: [Method; 4] = [Method::Slerp, Method::Squad, Method::Spline, Method::MinAccel];

    /// The math's name for it (URL `method=`).
    fn interp(self) -> InterpMethod {
        match self {
            Method::Slerp => InterpMethod::Slerp,
            Method::Squad => InterpMethod::Squad,
            Method::Spline => InterpMethod::Spline,
            Method::MinAccel => InterpMethod::MinAccel,
        }
    }

    /// The curve of the math's `m`, if this scene draws one.
    fn of(m: InterpMethod) -> Option<Method> {
        match m {
            InterpMethod::Slerp => Some(Method::Slerp),
            InterpMethod::Squad => Some(Method::Squad),
            InterpMethod::Spline => Some(Method::Spline),
            InterpMethod::MinAccel => Some(Method::MinAccel),
            InterpMethod::Nlerp | InterpMethod::Lerp | InterpMethod::Euler => None,
        }
    }

    /// The short name of a curve (legend, URL `show=`).
    fn short_name(self) -> &'static str {
        match self {
            Method::Slerp => "slerp",
            Method::Squad => "squad",
            Method::Spline => "spline",
            Method::MinAccel => "min-accel",
        }
    }

    fn color(self, theme: &Theme) -> Color {
        match self {
            Method::Slerp => theme.key_start(),
            Method::Squad => theme.foreground(),
            Method::Spline => Color::from_srgb_hex(palette::AXIS_Y),
            Method::MinAccel => Color::from_srgb_hex(palette::WARNING),
        }
    }

    fn width(self) -> f32 {
        match self {
            Method::Slerp => 2.0,
            Method::Squad | Method::Spline => 2.5,
            Method::MinAccel => 3.0,
        }
    }

    /// The line style that tells the curves apart beside their colour.
    fn style(self) -> LineStyle {
        match self {
            Method::Slerp => LineStyle::Solid,
            Method::Squad => LineStyle::Dashed,
            Method::Spline => LineStyle::DashDot,
            Method::MinAccel => LineStyle::Dotted,
        }
    }

    /// The same idea in the 3-D views: a dash period (world units; 0 = solid) per curve. Where
    /// squad, spline and min-accel run together, the two dashed ones show on the widest,
    /// min-accel, which is drawn first (see [`Squad::drawn`]); slerp is thin and solid.
    fn dash(self) -> f32 {
        match self {
            Method::Squad => 0.16,
            Method::Spline => 0.08,
            Method::Slerp | Method::MinAccel => 0.0,
        }
    }

    /// Its stroke in the 3-D views.
    fn stroke(self, theme: &Theme) -> Stroke {
        Stroke::new(self.color(theme), self.width()).dashed(self.dash())
    }
}

/// Which curves are drawn: a set of [`Method`]s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Shown(u8);

impl Shown {
    const ALL: Shown = Shown(0b1111);
    const NONE: Shown = Shown(0);

    fn bit(m: Method) -> u8 {
        1 << m as u8
    }

    fn contains(self, m: Method) -> bool {
        self.0 & Self::bit(m) != 0
    }

    fn set(&mut self, m: Method, on: bool) {
        self.0 = if on { self.0 | Self::bit(m) } else { self.0 & !Self::bit(m) };
    }

    fn with(mut self, m: Method) -> Shown {
        self.set(m, true);
        self
    }

    /// The curves in the set, in [`Method::ALL`] order.
    fn iter(self) -> impl DoubleEndedIterator<Item = Method> {
        Method::ALL.into_iter().filter(move |m| self.contains(*m))
    }
}

/// Everything derived from the keys and times, rebuilt only when they change (min-accel is a
/// solve).
#[derive(Debug)]
struct Curves {
    keys: Vec<DQuat>,
    times: Vec<f64>,
    /// Squad's (sign-aligned keys, control points).
    squad: SquadSpline,
    /// Squad with its keys at `times`.
    squad_path: RotationPath,
    spline: Option<RotationSpline>,
    min: Option<MinAccelSpline>,
}

impl Curves {
    fn new(keys: &[DQuat], times: &[f64]) -> Option<Curves> {
        let squad = SquadSpline::new(keys)?;
        let uniform = times == math::uniform_times(keys.len()).as_slice();
        let squad_path = if uniform {
            RotationPath::Squad(squad.clone())
        } else {
            RotationPath::Squad(squad.clone()).with_times(times).ok()?
        };
        Some(Curves {
            keys: keys.to_vec(),
            times: times.to_vec(),
            squad,
            squad_path,
            spline: RotationSpline::new(times, keys).ok(),
            min: MinAccelSpline::new(times, keys).ok(),
        })
    }

    /// Segment `i` and local `h ∈ [0, 1]` of `t` under the key times.
    fn locate(&self, t: f64) -> (usize, f64) {
        let (i, tau) = math::locate(&self.times, t);
        (i, (tau / (self.times[i + 1] - self.times[i])).clamp(0.0, 1.0))
    }

    /// Rotation, world ω (rad/t) and dω/dt (rad/t²) of `method` at `t`. Slerp's rates are
    /// constant on each segment (ω = 2Ω/Δt along the arc's axis); at a key, the segment to the
    /// right.
    fn motion(&self, method: Method, t: f64) -> Motion {
        let fallback = || Motion { quat: self.squad.eval(t), omega: DVec3::ZERO, alpha: DVec3::ZERO };
        match method {
            Method::Slerp => {
                let (i, h) = self.locate(t);
                let k = &self.squad.keys;
                let dt = self.times[i + 1] - self.times[i];
                let path = RotationPath::Slerp { a: k[i], b: k[i + 1] };
                let m = path.motion(h);
                Motion { quat: math::slerp_raw(k[i], k[i + 1], h), omega: m.omega / dt, alpha: DVec3::ZERO }
            }
            Method::Squad => self.squad_path.motion(t),
            Method::Spline => self.spline.as_ref().map_or_else(fallback, |s| s.motion(t)),
            Method::MinAccel => self.min.as_ref().map_or_else(fallback, |m| m.motion(t)),
        }
    }

    fn eval(&self, method: Method, t: f64) -> DQuat {
        match method {
            Method::Slerp => {
                let (i, h) = self.locate(t);
                math::slerp_raw(self.squad.keys[i], self.squad.keys[i + 1], h)
            }
            Method::Squad => self.squad_path.eval(t),
            Method::Spline => self.spline.as_ref().map_or_else(|| self.squad.eval(t), |s| s.eval(t)),
            Method::MinAccel => self.min.as_ref().map_or_else(|| self.squad.eval(t), |m| m.eval(t)),
        }
    }

    /// `∫‖dω/dt‖² dt` (rad²/t³) of `method`; infinite where ω itself jumps at a key (slerp
    /// always, squad with uneven key times), which is an impulse of acceleration.
    fn energy(&self, method: Method) -> f64 {
        let k = self.keys.len();
        let jumps = (1..k - 1).any(|i| {
            let t = self.times[i];
            let (a, b) = (self.motion(method, t - 1e-9), self.motion(method, t));
            (a.omega - b.omega).length() > 1e-5 * (1.0 + b.speed())
        });
        if jumps {
            return f64::INFINITY;
        }
        let breaks = match (method, &self.min) {
            (Method::MinAccel, Some(m)) => m.sample_times().to_vec(),
            (Method::MinAccel, None) | (Method::Slerp | Method::Squad | Method::Spline, _) => self.times.clone(),
        };
        let per = if method == Method::MinAccel { 2 } else { 16 };
        math::accel_energy(|t| self.motion(method, t).alpha, &breaks, per)
    }
}

/// What the panel shows per curve, computed with the curves.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Energies([f64; 4]);

pub struct Squad {
    /// Canonical unit keys as the user gave them (the spline aligns their signs).
    keys: Vec<DQuat>,
    /// Key times in `[0, 1]`: first 0, last 1, strictly increasing.
    times: Vec<f64>,
    texts: Vec<String>,
    text_error: Option<String>,
    selected: usize,
    t: f64,
    /// What the object follows.
    method: Method,
    /// Which curves are drawn.
    show: Shown,
    proj: Projection,
    playing: bool,
    last_time: Option<f64>,
    /// Whether a drag in the right view turns the selected key (else it orbits the camera).
    drag_key: bool,
    cache: RefCell<Option<(Rc<Curves>, Energies)>>,
}

impl Default for Squad {
    fn default() -> Self {
        let keys = default_keys();
        let mut s = Self {
            times: math::uniform_times(keys.len()),
            keys,
            texts: Vec::new(),
            text_error: None,
            selected: 1,
            t: 0.55,
            method: Method::Squad,
            show: Shown::ALL,
            proj: Projection::Stereo,
            playing: false,
            last_time: None,
            drag_key: false,
            cache: RefCell::new(None),
        };
        s.sync_texts();
        s
    }
}

impl Squad {
    fn sync_texts(&mut self) {
        self.texts = self.keys.iter().map(|q| format_quat_spec(*q)).collect();
    }

    /// Uniform key times for the current key count (after adding or removing keys).
    fn reset_times(&mut self) {
        self.times = math::uniform_times(self.keys.len());
    }

    /// The curves for the current keys and times (rebuilt when those changed).
    fn curves(&self) -> Option<(Rc<Curves>, Energies)> {
        let mut cache = self.cache.borrow_mut();
        if let Some((c, e)) = cache.as_ref()
            && c.keys == self.keys
            && c.times == self.times
        {
            return Some((c.clone(), *e));
        }
        let c = Rc::new(Curves::new(&self.keys, &self.times)?);
        let e = Energies(Method::ALL.map(|m| c.energy(m)));
        *cache = Some((c.clone(), e));
        Some((c, e))
    }

    fn spline(&self) -> Option<SquadSpline> {
        self.curves().map(|(c, _)| c.squad.clone())
    }

    /// The rotation of `method` at `t`.
    fn eval_method(&self, method: Method, t: f64) -> DQuat {
        self.curves().map_or(DQuat::IDENTITY, |(c, _)| c.eval(method, t))
    }

    fn current(&self) -> DQuat {
        self.eval_method(self.method, self.t)
    }

    /// Key `i`'s time.
    fn key_t(&self, i: usize) -> f64 {
        self.times.get(i).copied().unwrap_or(1.0)
    }

    /// The drawn samples of `method`, segment by segment (`SEG_SAMPLES` steps each), as
    /// `(t, q)`; consecutive segments share their key.
    fn samples(&self, method: Method) -> Vec<(f64, DQuat)> {
        let Some((c, _)) = self.curves() else { return Vec::new() };
        let segs = self.keys.len() - 1;
        let mut out = Vec::with_capacity(segs * SEG_SAMPLES + 1);
        for i in 0..segs {
            let (t0, t1) = (self.times[i], self.times[i + 1]);
            for j in 0..SEG_SAMPLES + usize::from(i + 1 == segs) {
                let t = t0 + (t1 - t0) * j as f64 / SEG_SAMPLES as f64;
                out.push((t, c.eval(method, t)));
            }
        }
        out
    }

    /// `samples` projected to 3-D, split where the curve leaves for infinity.
    fn s3_runs(&self, method: Method) -> Vec<Vec<DVec3>> {
        let mut runs: Vec<Vec<DVec3>> = vec![Vec::new()];
        for (_, q) in self.samples(method) {
            match project_s3(self.proj, q).filter(|p| p.length() < FAR) {
                Some(p) => {
                    if let Some(run) = runs.last_mut() {
                        run.push(p);
                    }
                }
                None => runs.push(Vec::new()),
            }
        }
        runs.retain(|r| r.len() > 1);
        runs
    }

    /// Angular speed (°/t) or acceleration (°/t², `accel`) of `method` against t, sampled a
    /// hair inside each segment so that a jump at a key is a vertical piece there.
    fn rate_curve(&self, method: Method, accel: bool) -> Vec<(f64, f64)> {
        let Some((c, _)) = self.curves() else { return Vec::new() };
        let segs = self.keys.len() - 1;
        let mut out = Vec::with_capacity(segs * (SEG_SAMPLES + 1));
        for i in 0..segs {
            let (t0, t1) = (self.times[i], self.times[i + 1]);
            for j in 0..=SEG_SAMPLES {
                let h = (j as f64 / SEG_SAMPLES as f64).clamp(1e-9, 1.0 - 1e-9);
                let t = t0 + (t1 - t0) * h;
                let m = c.motion(method, t);
                out.push((t, if accel { m.accel() } else { m.speed() }.to_degrees()));
            }
        }
        out
    }

    /// Speeds (°/t) just before and just after interior key `i` for piecewise slerp and squad.
    fn speeds_at_key(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        let t = self.key_t(i);
        let eps = 1e-7;
        let Some((c, _)) = self.curves() else { return ([0.0; 2], [0.0; 2]) };
        let f = |m| [c.motion(m, t - eps).speed(), c.motion(m, t + eps).speed()].map(f64::to_degrees);
        (f(Method::Slerp), f(Method::Squad))
    }

    /// The shown curves in drawing order for the 3-D views: widest first (Method::ALL backwards),
    /// so the thinner dashed ones stay visible on it.
    fn drawn(&self) -> impl Iterator<Item = Method> + '_ {
        self.show.iter().rev()
    }

    fn shown(&self) -> impl Iterator<Item = Method> + '_ {
        self.show.iter()
    }

    /// `labels` go above right of their point, `below` below left (the control points', so
    /// they stay clear of the keys' labels).
    fn draw_s3(&self, d: &mut DrawData, labels: &mut Labels, below: &mut Labels, theme: &Theme) {
        // The keys crowd round the identity here: a short label keeps them readable.
        draw_s3_reference(d, labels, theme, self.proj, "1");
        let Some(spline) = self.spline() else { return };
        for m in self.drawn() {
            for run in self.s3_runs(m) {
                d.polyline(&run, m.stroke(theme));
            }
        }
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            if let Some(p) = project_s3(self.proj, *q).filter(|p| p.length() < FAR) {
                d.point(p, key_c, if i == self.selected && self.drag_key { 16.0 } else { 12.0 });
                labels.push(ViewLabel::new(p, format!("q{i}"), key_c));
            }
        }
        if self.show.contains(Method::Squad) {
            let n = spline.controls.len();
            for (i, s) in spline.controls.iter().enumerate().take(n.saturating_sub(1)).skip(1) {
                if let Some(p) = project_s3(self.proj, *s).filter(|p| p.length() < FAR) {
                    d.point(p, theme.accent(), 9.0);
                    below.push(ViewLabel::new(p, format!("s{i}"), theme.foreground().with_alpha(0.7)));
                }
            }
        }
        if let Some(p) = project_s3(self.proj, self.current()) {
            d.point(p, theme.foreground(), 16.0);
            d.point(p, theme.background(), 7.0);
        }
    }

    fn draw_object(&self, d: &mut DrawData, labels: &mut Labels, theme: &Theme) {
        let Some(spline) = self.spline() else { return };
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            let a = if i == self.selected && self.drag_key { 0.4 } else { 0.14 };
            d.airplane(*q, OBJECT_SCALE - 0.01, key_c.with_alpha(a), key_c.with_alpha(a));
            let p = *q * TRACER;
            d.point(p, key_c, 11.0);
            labels.push(ViewLabel::new(p, format!("q{i}"), key_c));
        }
        for m in self.drawn() {
            let pts: Vec<DVec3> = self.samples(m).iter().map(|(_, q)| *q * TRACER).collect();
            d.polyline(&pts, m.stroke(theme));
        }
        let cur = self.current();
        d.airplane(cur, OBJECT_SCALE, theme.foreground(), theme.accent());
        let follow = self.method.color(theme);
        d.line(DVec3::ZERO, cur * TRACER, Stroke::new(follow.with_alpha(0.7), 1.5));
        d.point(cur * TRACER, follow, 14.0);
        d.point(cur * TRACER, theme.background(), 6.0);
    }

    /// A rate plot for `rect`: speed (°/t) or, with `accel`, acceleration (°/t²) of every shown
    /// curve, the keys marked on the t axis. With `legend`, the curves' names go across the top.
    fn rate_plot(&self, rect: Rect, theme: &Theme, accel: bool, legend: bool) -> Plot {
        let narrow = rect.width() < 420.0;
        let title = match (accel, narrow) {
            (false, true) => "speed (°/t)",
            (false, false) => "angular speed (°/t)",
            (true, true) => "accel (°/t²)",
            (true, false) => "angular acceleration (°/t²)",
        };
        // A floor on the top, so nearly flat curves are not blown up to fill the plot.
        let floor = if accel { 100.0 } else { 10.0 };
        let mut plot = Plot::new(title).x_range(0.0, 1.0).y_include(0.0).y_include(floor).without_x_ticks();
        if !legend {
            plot = plot.without_legend();
        }
        let interior: Vec<f64> = (1..self.keys.len().saturating_sub(1)).map(|i| self.key_t(i)).collect();
        for m in self.shown() {
            let name = if narrow && m == Method::MinAccel { "min-acc" } else { m.short_name() };
            let mut c = Curve::new(name, self.rate_curve(m, accel), m.color(theme), m.style()).width(m.width());
            if accel && m == Method::Slerp {
                // Slerp's speed jumps at each interior key: an impulse of acceleration there.
                c = c.impulses(interior.clone());
            }
            plot = plot.curve(c);
        }
        for i in 0..self.keys.len() {
            let guide = i > 0 && i + 1 < self.keys.len();
            plot = plot.mark(Mark { x: self.key_t(i), label: format!("q{i}"), color: theme.key_end(), guide });
        }
        plot.cursor(self.t, None)
    }

    /// Moves the selected key's point in the S³ picture by the screen drag `delta` (points), in
    /// the view plane through the point, and takes the rotation it projects from
    /// ([`math::unproject_s3`]; orthographically on the key's own sheet).
    fn drag_selected_on_s3(&mut self, rect: Rect, camera: &Camera, delta: Vec2) {
        let Some(spline) = self.spline() else { return };
        let Some(&key) = spline.keys.get(self.selected) else { return };
        let size = glam::DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        let moved = crate::ui::s3::S3Picture::of(self.proj).dragged(camera, size, key, delta);
        if let (Some(q), Some(k)) = (moved, self.keys.get_mut(self.selected)) {
            *k = math::to_canonical(q);
            self.sync_texts();
        }
    }

    /// Drags of the interior key ticks on a plot's t axis (mapped by `frame`) move those keys'
    /// times; true when one moved.
    fn drag_key_times(&mut self, ui: &Ui, frame: &Frame, salt: &str) -> bool {
        let mut moved = false;
        for i in 1..self.keys.len().saturating_sub(1) {
            let Some(handle) = frame.mark_handle(self.times[i]) else { continue };
            let r = ui.interact(handle, egui::Id::unique(("squad key time", salt, i)), egui::Sense::drag());
            if r.hovered() || r.dragged() {
                ui.ctx().set_cursor_icon(egui::CursorIcon::ResizeHorizontal);
            }
            if r.dragged() {
                let old = self.times[i];
                self.move_key_time(i, frame.x_from_screen(handle.center().x + r.drag_delta().x));
                moved |= self.times[i] != old;
            }
        }
        moved
    }

    /// Sets interior key `i`'s time to `t`, kept [`MIN_GAP`] from its neighbours.
    fn move_key_time(&mut self, i: usize, t: f64) {
        if i == 0 || i + 1 >= self.times.len() || !t.is_finite() {
            return;
        }
        let (lo, hi) = (self.times[i - 1] + MIN_GAP, self.times[i + 1] - MIN_GAP);
        if lo < hi {
            self.times[i] = t.clamp(lo, hi);
        }
    }

    /// Applies the panel's key texts; an error names the key.
    fn apply_texts(&mut self) {
        let mut keys = Vec::with_capacity(self.texts.len());
        for (i, text) in self.texts.iter().enumerate() {
            match parse_rotation(text.trim()) {
                Ok(r) => keys.push(math::to_canonical(r.quat)),
                Err(e) => {
                    self.text_error = Some(format!("q{i}: {e}"));
                    return;
                }
            }
        }
        if keys.len() != self.keys.len() {
            self.times = math::uniform_times(keys.len());
        }
        self.keys = keys;
        self.text_error = None;
        self.sync_texts();
    }

    fn add_key(&mut self) {
        if self.keys.len() >= MAX_KEYS {
            return;
        }
        let last = self.keys.last().copied().unwrap_or(DQuat::IDENTITY);
        let turn = math::quat_from_elementary(self.keys.len() % 3, 75f64.to_radians());
        self.keys.push(math::to_canonical((turn * last).normalize()));
        self.reset_times();
        self.selected = self.keys.len() - 1;
        self.sync_texts();
    }

    fn remove_key(&mut self, i: usize) {
        if self.keys.len() > PANEL_MIN_KEYS && i < self.keys.len() {
            self.keys.remove(i);
            self.reset_times();
            self.selected = self.selected.min(self.keys.len() - 1);
            self.sync_texts();
        }
    }

    /// Turns the selected key by the arcball drag `p0 → p1` over `rect` seen by `camera`.
    fn turn_selected(&mut self, rect: Rect, camera: &Camera, p0: Pos2, p1: Pos2) {
        let world = crate::ui::viewport::world_drag_rotation(rect, camera, p0, p1);
        if let Some(k) = self.keys.get_mut(self.selected)
            && world.is_finite()
        {
            *k = math::to_canonical((world * *k).normalize());
            self.sync_texts();
        }
    }
}

impl Scene for Squad {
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

    fn describe(&self) -> String {
        format!(
            "{} keys; the object follows {}, t = {}: rotation {}.",
            self.keys.len(),
            self.method.short_name(),
            fmt_num(self.t, 2),
            super::describe_rotation(self.current())
        )
    }

    fn essentials(&mut self, ui: &mut Ui, theme: &Theme) {
        let method = &mut self.method;
        crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
            ui.label("The object follows:");
            for m in Method::ALL {
                let label = RichText::new(m.short_name()).color(theme.ink(m.color(theme)));
                ui.selectable_value(method, m, label);
            }
        });
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = theme.ink(theme.warning());
        self.essentials(ui, theme);
        ui.horizontal_wrapped(|ui| {
            ui.label("Draw:");
            for m in Method::ALL {
                let mut on = self.show.contains(m);
                if ui.checkbox(&mut on, RichText::new(m.short_name()).color(theme.ink(m.color(theme)))).changed() {
                    self.show.set(m, on);
                }
            }
        });
        ui.horizontal(|ui| {
            ui.label("Projection:");
            ui.selectable_value(&mut self.proj, Projection::Stereo, "stereographic");
            ui.selectable_value(&mut self.proj, Projection::Ortho, "orthographic (drop w)");
        });

        ui.separator();
        ui.label(
            RichText::new(format!("Keys ({} to {}; any spec, Enter to apply)", PANEL_MIN_KEYS, MAX_KEYS)).strong(),
        );
        let key_c = theme.ink(theme.key_end());
        let mut apply = false;
        let mut remove = None;
        let can_remove = self.keys.len() > PANEL_MIN_KEYS;
        for i in 0..self.texts.len() {
            ui.horizontal(|ui| {
                ui.radio_value(&mut self.selected, i, RichText::new(format!("q{i}")).color(key_c).strong())
                    .on_hover_text("select: a drag in the right view turns this key");
                if ui.add_enabled(can_remove, egui::Button::new("Remove")).clicked() {
                    remove = Some(i);
                }
                let r = ui.add(
                    egui::TextEdit::singleline(&mut self.texts[i])
                        .font(egui::TextStyle::Monospace)
                        .desired_width(f32::INFINITY),
                );
                apply |= r.lost_focus() && ui.input(|inp| inp.key_pressed(egui::Key::Enter));
            });
        }
        if apply {
            self.apply_texts();
        }
        if let Some(i) = remove {
            self.remove_key(i);
        }
        ui.horizontal(|ui| {
            if ui.add_enabled(self.keys.len() < MAX_KEYS, egui::Button::new("Add key")).clicked() {
                self.add_key();
            }
            if ui.button("Defaults").clicked() {
                self.keys = default_keys();
                self.reset_times();
                self.selected = self.selected.min(self.keys.len() - 1);
                self.sync_texts();
            }
        });
        if let Some(e) = &self.text_error {
            ui.label(RichText::new(e).color(warn));
        }
        ui.horizontal(|ui| {
            ui.label("Drags in the views move:");
            ui.selectable_value(&mut self.drag_key, false, "camera");
            ui.selectable_value(&mut self.drag_key, true, format!("key q{}", self.selected));
        });
        ui.horizontal_wrapped(|ui| {
            let t: Vec<String> = self.times.iter().map(|t| fmt_num(*t, 2)).collect();
            ui.label(format!("Key times {} (drag the q ticks under the plots)", t.join(", ")));
            if ui.add_enabled(self.times != math::uniform_times(self.keys.len()), egui::Button::new("Even")).clicked() {
                self.reset_times();
            }
        });

        ui.separator();
        let Some((curves, energies)) = self.curves() else { return };
        ui.label(RichText::new("∫|dω/dt|² dt over t ∈ [0, 1] (rad²/t³)").strong());
        egui::Grid::new("squad energies").num_columns(2).spacing([12.0, 2.0]).show(ui, |ui| {
            for (m, e) in Method::ALL.into_iter().zip(energies.0) {
                ui.label(RichText::new(m.short_name()).color(theme.ink(m.color(theme))));
                let v = if e.is_finite() { fmt_num(e, 1) } else { "∞ (ω jumps at keys)".to_owned() };
                ui.label(RichText::new(v).monospace());
                ui.end_row();
            }
        });
        if let Some(r) = curves.min.as_ref().map(|m| m.report()) {
            ui.label(format!(
                "min-accel: {} Gauss–Newton steps{}, last step {:.1e} rad.",
                r.iterations,
                if r.converged { "" } else { " (not converged)" },
                r.last_step
            ));
        }
        ui.label(RichText::new("Angular speed at the interior keys (°/t, before → after)").strong());
        let (slerp_c, squad_c) = (Method::Slerp.color(theme), Method::Squad.color(theme));
        egui::Grid::new("squad speeds").num_columns(3).spacing([12.0, 2.0]).show(ui, |ui| {
            ui.label("");
            ui.label(RichText::new("slerp").color(theme.ink(slerp_c)));
            ui.label(RichText::new("squad").color(theme.ink(squad_c)));
            ui.end_row();
            for i in 1..self.keys.len() - 1 {
                let (a, b) = self.speeds_at_key(i);
                let f = |s: [f64; 2]| format!("{:>6} → {:>6}", fmt_num(s[0], 1), fmt_num(s[1], 1));
                ui.label(RichText::new(format!("q{i}")).color(key_c));
                ui.label(RichText::new(f(a)).monospace());
                ui.label(RichText::new(f(b)).monospace());
                ui.end_row();
            }
        });
        let w = math::to_wxyz(self.current());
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
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            self.t = (self.t + (cx.time - last).clamp(0.0, 0.1) * 0.15) % 1.0;
        }
        let split_y = plot_rects(rect).0.top();
        let rects = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, split_y)), 2);

        let turning = self.drag_key && cx.is_interactive();
        let mut s3 = cx.view_held(ui, egui::Id::unique("squad s3"), rects[0], Framing::at(4.0), turning);
        if turning && s3.response.dragged() {
            if s3.response.drag_started() {
                self.t = self.key_t(self.selected);
                self.playing = false;
            }
            let camera = s3.draw.camera;
            let delta = s3.response.drag_delta();
            self.drag_selected_on_s3(rects[0], &camera, delta);
        }
        let (mut labels, mut below) = (Vec::new(), Vec::new());
        self.draw_s3(&mut s3.draw, &mut labels, &mut below, &theme);
        for l in labels {
            s3.place(l, Vec2::new(7.0, -5.0), Align2::LEFT_BOTTOM);
        }
        for l in below {
            s3.place(l, Vec2::new(-6.0, 5.0), Align2::RIGHT_TOP);
        }
        s3.finish(ui);

        let mut obj = cx.view_held(ui, egui::Id::unique("squad object"), rects[1], Framing::at(6.0), turning);
        if turning
            && obj.response.dragged()
            && let Some(p1) = obj.response.interact_pointer_pos()
        {
            if obj.response.drag_started() {
                // Show the key being turned: the object jumps to it.
                self.t = self.key_t(self.selected);
                self.playing = false;
            }
            let camera = obj.draw.camera;
            self.turn_selected(rects[1], &camera, p1 - obj.response.drag_delta(), p1);
        }
        let mut labels = Vec::new();
        self.draw_object(&mut obj.draw, &mut labels, &theme);
        for l in labels {
            obj.place(l, Vec2::new(7.0, -5.0), Align2::LEFT_BOTTOM);
        }
        obj.finish(ui);
        let r = rects[1];
        ui.painter_at(r).text(
            r.center_bottom() - Vec2::new(0.0, 8.0),
            Align2::CENTER_BOTTOM,
            format!("object follows {}, t = {}", self.method.short_name(), fmt_num(self.t, 2)),
            FontId::proportional(if r.width() < 300.0 { 12.0 } else { 14.0 }),
            theme.text(),
        );
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        let (speed, accel) = plot_rects(rect);
        let (plots, mid) = (speed.union(accel), speed.max.x + 1.0);
        let parts = [(speed, false, "speed"), (accel, true, "accel")];
        let build = |s: &Self| parts.map(|(r, is_accel, _)| s.rate_plot(r, &theme, is_accel, !is_accel));
        let mut built = build(self);
        if cx.is_interactive() {
            let mut moved = false;
            for ((r, _, salt), plot) in parts.iter().zip(&built) {
                if let Some(f) = plot.frame(ui.ctx(), *r) {
                    moved |= self.drag_key_times(ui, &f, salt);
                }
            }
            if moved {
                // Built again, so the plots show the keys where the drag put them.
                built = build(self);
            }
        }
        for ((r, _, _), plot) in parts.iter().zip(&built) {
            plot.paint(&ui.painter_at(*r), *r, &theme);
        }
        ui.painter().line_segment(
            [Pos2::new(mid, plots.top()), Pos2::new(mid, plots.bottom())],
            egui::Stroke::new(1.0, to_egui(theme.faint())),
        );
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}

/// The speed and acceleration plots' rects at the bottom of the view `rect`, side by side.
fn plot_rects(rect: Rect) -> (Rect, Rect) {
    let plot_h = (rect.height() * 0.3).clamp(64.0, 220.0);
    let top = rect.max.y - plot_h;
    let mid = rect.center().x;
    (
        Rect::from_min_max(Pos2::new(rect.min.x, top), Pos2::new(mid - 1.0, rect.max.y)),
        Rect::from_min_max(Pos2::new(mid + 1.0, top), rect.max),
    )
}

/// `times=`: one number per key, strictly increasing, rescaled onto `[0, 1]`.
fn parse_times(text: &str, keys: usize) -> Result<Vec<f64>, String> {
    let t: Vec<f64> = text
        .split(',')
        .map(|p| p.trim().parse::<f64>().ok().filter(|t| t.is_finite()).ok_or_else(|| format!("'{p}' is not a number")))
        .collect::<Result<_, _>>()?;
    math::check_times(&t, keys).map_err(|e| e.to_string())?;
    let (lo, hi) = (t[0], t[t.len() - 1]);
    let mut out: Vec<f64> = t.iter().map(|x| (x - lo) / (hi - lo)).collect();
    out[0] = 0.0;
    out[keys - 1] = 1.0;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> Squad {
        crate::scenes::testing::scene(state)
    }

    fn math_stereo(q: DQuat) -> DVec3 {
        DVec3::new(q.x, q.y, q.z) / (1.0 + q.w)
    }

    #[test]
    fn drawn_curves_are_the_math_cores() {
        let s = Squad::default();
        let spline = SquadSpline::new(&s.keys).expect("spline");
        let times = math::uniform_times(s.keys.len());
        let c2 = RotationSpline::new(&times, &s.keys).expect("c2");
        let min = MinAccelSpline::new(&times, &s.keys).expect("min");
        let segs = s.keys.len() - 1;
        for (t, q) in s.samples(Method::Squad) {
            assert!(q.dot(spline.eval(t)).abs() > 1.0 - 1e-12, "squad at t = {t}");
        }
        for (t, q) in s.samples(Method::Spline) {
            assert!(q.dot(c2.eval(t)).abs() > 1.0 - 1e-12, "spline at t = {t}");
        }
        for (t, q) in s.samples(Method::MinAccel) {
            assert!(q.dot(min.eval(t)).abs() > 1.0 - 1e-12, "min-accel at t = {t}");
        }
        for (t, q) in s.samples(Method::Slerp) {
            let (i, h) = math::segment(s.keys.len(), t);
            let expect = math::slerp(s.keys[i], s.keys[i + 1], h);
            assert!(q.dot(expect).abs() > 1.0 - 1e-12, "slerp at t = {t}");
        }
        // The default keys stay well inside the stereographic picture: nothing is cut.
        for m in Method::ALL {
            let runs = s.s3_runs(m);
            assert_eq!(runs.len(), 1, "{}", m.short_name());
            assert_eq!(runs[0].len(), segs * SEG_SAMPLES + 1);
            for (p, (_, q)) in runs[0].iter().zip(s.samples(m)) {
                assert!((*p - math_stereo(q)).length() < 1e-12);
            }
        }
    }

    #[test]
    fn all_four_curves_pass_through_the_keys() {
        for state in [
            "",
            "keys=euler:xyz:0,0,0;euler:xyz:170,0,0;wxyz:0,0,1,0;axis-angle:1,1,1,-120;rotvec:0,3,0",
            "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0;euler:xyz:0,90,90&times=0,0.15,0.8,1",
        ] {
            let s = if state.is_empty() { Squad::default() } else { scene(state) };
            for (i, k) in s.keys.iter().enumerate() {
                let t = s.key_t(i);
                for m in Method::ALL {
                    let q = s.eval_method(m, t);
                    assert!(math::quat_angle_between(q, *k) < 1e-9, "{state}: {} misses q{i}", m.short_name());
                }
            }
        }
    }

    /// The plotted value of `method` just before and just after interior key `i`.
    fn plotted_at_key(s: &Squad, m: Method, accel: bool, i: usize) -> (f64, f64) {
        let c = s.rate_curve(m, accel);
        let per = SEG_SAMPLES + 1;
        (c[per * i - 1].1, c[per * i].1)
    }

    #[test]
    fn the_3d_views_draw_the_widest_curve_first() {
        let s = Squad::default();
        let order: Vec<Method> = s.drawn().collect();
        assert_eq!(order.len(), Method::ALL.len());
        assert!(order.windows(2).all(|w| w[0].width() >= w[1].width()), "{order:?}");
    }

    #[test]
    fn the_plots_show_slerps_speed_jumps_and_squads_acceleration_jumps() {
        let s = Squad::default();
        for i in 1..s.keys.len() - 1 {
            let (slerp, squad) = s.speeds_at_key(i);
            assert!((slerp[0] - slerp[1]).abs() > 20.0, "q{i}: slerp {slerp:?} should jump");
            let rel = (squad[0] - squad[1]).abs() / squad[0].max(squad[1]);
            assert!(rel < 1e-3, "q{i}: squad {squad:?} should be continuous");
            // Speed plot: slerp jumps, the others are continuous.
            let (a, b) = plotted_at_key(&s, Method::Slerp, false, i);
            assert!((a - b).abs() > 20.0, "q{i}: plotted slerp speed {a} → {b}");
            for m in [Method::Squad, Method::Spline, Method::MinAccel] {
                let (a, b) = plotted_at_key(&s, m, false, i);
                assert!((a - b).abs() < 1e-3 * a.max(1.0), "q{i}: {} speed {a} → {b}", m.short_name());
            }
            // Acceleration plot: squad jumps, spline and min-accel do not.
            let (a, b) = plotted_at_key(&s, Method::Squad, true, i);
            assert!((a - b).abs() > 50.0, "q{i}: squad accel {a} → {b}");
            for m in [Method::Spline, Method::MinAccel] {
                let (a, b) = plotted_at_key(&s, m, true, i);
                assert!((a - b).abs() < 2e-3 * a.max(1.0), "q{i}: {} accel {a} → {b}", m.short_name());
            }
        }
        // Slerp's speed on a segment is the math core's constant 2Ω per unit parameter.
        let slerp = s.rate_curve(Method::Slerp, false);
        for (i, w) in s.keys.windows(2).enumerate() {
            let path = math::RotationPath::from_two(InterpMethod::Slerp, w[0], w[1], false).expect("path");
            let expect = path.angular_speed(0.5) * (s.keys.len() - 1) as f64;
            assert!((slerp[(SEG_SAMPLES + 1) * i + 3].1 - expect.to_degrees()).abs() < 1e-9);
        }
    }

    #[test]
    fn min_accel_has_the_least_acceleration_and_slerp_an_infinite_amount() {
        for state in
            ["", "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0;euler:xyz:0,90,90;euler:xyz:30,0,120"]
        {
            let s = if state.is_empty() { Squad::default() } else { scene(state) };
            let (_, Energies([slerp, squad, spline, min])) = s.curves().expect("curves");
            assert!(slerp.is_infinite(), "{state}");
            assert!(min.is_finite() && min < spline && min < squad, "{state}: {min} {spline} {squad}");
        }
        // Uneven times: squad's speed jumps too (its shape is kept, its pace is not).
        let s = scene("times=0,0.1,0.5,1");
        let (_, Energies(e)) = s.curves().expect("curves");
        assert!(e[1].is_infinite() && e[3] < e[2], "{e:?}");
    }

    #[test]
    fn squad_speed_is_continuous_for_many_key_sets() {
        for state in [
            "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0",
            "keys=axis-angle:0,0,1,10;axis-angle:0,1,0,170;axis-angle:1,0,0,-150;axis-angle:1,1,0,60;wxyz:1,0,0,0",
        ] {
            let s = scene(state);
            for i in 1..s.keys.len() - 1 {
                let (_, squad) = s.speeds_at_key(i);
                assert!((squad[0] - squad[1]).abs() < 1e-3 * squad[0].max(1.0), "{state}: q{i} {squad:?}");
            }
        }
    }

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let s = scene(
            "keys=euler:xyz:10,0,0;euler:xyz:0,80,0;euler:xyz:0,0,60&times=2,3,6&t=0.7&method=min-accel&show=squad,min-accel&proj=ortho&play=1",
        );
        assert_eq!(s.keys.len(), 3);
        assert_eq!(s.times, vec![0.0, 0.25, 1.0]);
        assert_eq!(s.show, Shown::NONE.with(Method::Squad).with(Method::MinAccel));
        assert!(s.playing && s.is_animating());
        let mut h = HashState::new();
        s.write_state(&mut h);
        let s2 = scene(&h.to_hash_string());
        for (a, b) in s.keys.iter().zip(&s2.keys) {
            assert!(a.dot(*b) > 1.0 - 1e-9);
        }
        assert_eq!(s2.times, s.times);
        assert_eq!(s2.show, s.show);
        assert_eq!((s2.t, s2.method, s2.proj, s2.playing), (0.7, Method::MinAccel, Projection::Ortho, true));
        // Defaults leave times and show out of the link.
        let mut h = HashState::new();
        Squad::default().write_state(&mut h);
        assert!(h.get("times").is_none() && h.get("show").is_none());

        let mut bad = Squad::default();
        for (state, count) in [
            ("keys=wxyz:1,0,0,0", 1),
            (
                "keys=euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3",
                1,
            ),
            ("keys=wxyz:0,0,0,0;euler:xyz:0,0,0", 1),
            ("keys=wxyz:2,0,0,0;euler:xyz:nan,0,0", 1),
            ("t=1.5&method=nlerp&proj=fisheye&play=yes", 4),
            ("method=warp", 1),
            ("times=0,1", 1),
            ("times=0,0.5,0.5,1", 1),
            ("times=0,a,0.6,1", 1),
            ("show=slerp,cubic", 1),
        ] {
            let mut notes = Vec::new();
            bad.read_state(&HashState::parse(state), &mut notes);
            assert_eq!(notes.len(), count, "{state}: {notes:?}");
            assert_eq!(bad.keys, default_keys(), "{state}");
            assert_eq!(bad.times, math::uniform_times(4), "{state}");
            assert!(!bad.playing && bad.t == 0.55 && bad.method == Method::Squad && bad.show == Shown::ALL);
        }
        // A non-unit key is normalized with a note, the rest is used.
        let mut notes = Vec::new();
        bad.read_state(&HashState::parse("keys=wxyz:2,0,0,0;euler:xyz:0,90,0"), &mut notes);
        assert_eq!((notes.len(), bad.keys.len()), (1, 2), "{notes:?}");
    }

    #[test]
    fn panel_edits_keep_the_key_count_in_range() {
        let mut s = Squad::default();
        s.move_key_time(1, 0.1);
        for _ in 0..10 {
            s.add_key();
        }
        assert_eq!(s.keys.len(), MAX_KEYS);
        assert_eq!(s.times, math::uniform_times(MAX_KEYS), "adding a key spaces the times evenly again");
        for _ in 0..10 {
            s.remove_key(0);
        }
        assert_eq!(s.keys.len(), PANEL_MIN_KEYS);
        assert_eq!((s.texts.len(), s.times.len()), (s.keys.len(), s.keys.len()));
        s.texts[1] = "euler:xyz:0,0,45".into();
        s.apply_texts();
        assert!(s.text_error.is_none());
        assert!(math::quat_angle_between(s.keys[1], DQuat::from_rotation_z(45f64.to_radians())) < 1e-12);
        s.texts[2] = "euler:xyz:0,0".into();
        s.apply_texts();
        assert!(s.text_error.as_deref().is_some_and(|e| e.starts_with("q2")), "{:?}", s.text_error);
    }

    #[test]
    fn key_times_move_between_their_neighbours() {
        let mut s = Squad::default();
        s.move_key_time(1, 0.9);
        assert!((s.times[1] - (s.times[2] - MIN_GAP)).abs() < 1e-12);
        s.move_key_time(2, -1.0);
        assert!((s.times[2] - (s.times[1] + MIN_GAP)).abs() < 1e-12);
        s.move_key_time(0, 0.5);
        s.move_key_time(3, 0.5);
        assert_eq!((s.times[0], s.times[3]), (0.0, 1.0), "the ends stay at 0 and 1");
        assert!(s.times.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn dragging_a_key_tick_on_the_plot_moves_that_keys_time() {
        let mut s = Squad::default();
        let ctx = egui::Context::default();
        let mut camera = Camera::default();
        let (speed, _) = plot_rects(Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0)));
        // The plot's mapping needs the fonts: one frame first.
        crate::scenes::testing::frame(&ctx, &mut s, &mut camera, Vec::new(), 0.0);
        let frame = s.rate_plot(speed, &Theme { dark: false }, false, true).frame(&ctx, speed).expect("room");
        let grab = frame.mark_handle(s.times[1]).expect("finite").center();
        crate::scenes::testing::drag(&ctx, &mut s, &mut camera, grab, Vec2::new(5.0, 0.0), 6);
        assert!(s.times[1] > 1.0 / 3.0 + 0.05, "{:?}", s.times);
        assert_eq!((s.times[0], s.times[2], s.times[3]), (0.0, 2.0 / 3.0, 1.0));
        assert_eq!(camera, Camera::default(), "a tick drag must not orbit the camera");
    }

    #[test]
    fn dragging_in_the_right_view_turns_only_the_selected_key() {
        let mut s = Squad { drag_key: true, selected: 2, ..Squad::default() };
        let before = s.keys.clone();
        let ctx = egui::Context::default();
        let mut camera = Camera::default();
        crate::scenes::testing::drag(&ctx, &mut s, &mut camera, Pos2::new(560.0, 200.0), Vec2::new(8.0, 4.0), 6);
        assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
        for (i, (now, was)) in s.keys.iter().zip(&before).enumerate() {
            let moved = math::quat_angle_between(*now, *was) > 1e-6;
            assert_eq!(moved, i == 2, "q{i}");
        }
        assert_eq!(s.t, s.key_t(2), "the object shows the key being turned");
        assert_eq!(s.texts[2], format_quat_spec(s.keys[2]));
    }

    #[test]
    fn dragging_on_s3_moves_the_selected_keys_point_with_the_pointer() {
        let mut s = Squad { drag_key: true, selected: 1, ..Squad::default() };
        let before = s.keys.clone();
        let ctx = egui::Context::default();
        let mut camera = Camera::default();
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
        let s3_rect = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, plot_rects(rect).0.top())), 2)[0];
        let cam = Camera { distance: 4.0, ..camera };
        let size = glam::DVec2::new(f64::from(s3_rect.width()), f64::from(s3_rect.height()));
        let screen = |q: DQuat| cam.project(project_s3(Projection::Stereo, q).expect("finite"), size).expect("visible");
        let aligned = |s: &Squad| s.spline().expect("spline").keys[1];
        let start = screen(aligned(&s));
        let from = s3_rect.min + Vec2::new(start.x as f32, start.y as f32);
        crate::scenes::testing::drag(&ctx, &mut s, &mut camera, from, Vec2::new(4.0, -3.0), 5);
        assert_eq!(camera, Camera::default(), "a key drag must not orbit the camera");
        let end = screen(aligned(&s));
        // The first frame's movement only starts the drag; the point follows the rest.
        let moved = end - start;
        assert!(moved.x > 10.0 && moved.y < -7.0 && moved.x < 21.0 && moved.y > -16.0, "moved {moved:?}");
        for (i, (now, was)) in s.keys.iter().zip(&before).enumerate() {
            assert_eq!(math::quat_angle_between(*now, *was) > 1e-6, i == 1, "q{i}");
        }
    }

    #[test]
    fn nothing_plays_unless_asked() {
        let s = scene("");
        assert!(!s.is_animating());
    }

    #[test]
    fn panel_and_view_run_for_a_few_frames() {
        crate::scenes::testing::panel_and_view_run::<Squad>(&[
            "",
            "keys=wxyz:1,0,0,0;wxyz:0,1,0,0&method=slerp&proj=ortho",
            "method=spline&show=spline&times=0,0.6,0.7,1",
        ]);
    }
}
