//! `squad`: through more than two keys (slide "To interpolate more than two points"). Four curves
//! through the same keys, from rough to smooth: piecewise slerp joins great arcs at the keys
//! (C⁰: a corner at every interior key, its angular speed jumps there); Shoemake's squad bends
//! each arc towards control points sᵢ so the speed is continuous (C¹) but its angular
//! acceleration jumps at the keys; the C² rotation spline (scipy's `RotationSpline`) has
//! continuous speed and acceleration; min-accel is the curve with the least `∫‖dω/dt‖² dt`
//! (a Riemannian cubic, natural ends). Left: the curves on S³ (stereographic or orthographic);
//! right: the object at q(t) with the trails of a body-fixed point; below: angular speed and
//! angular acceleration against t, with each curve's `∫‖dω/dt‖²` in the panel.
//!
//! Here: the info, URL keys, curves and state; `curves.rs` what is computed from the keys,
//! `panel.rs` the side panel, `view.rs` the views and plots.

mod curves;
mod panel;
#[cfg(test)]
mod tests;
mod view;

use std::cell::RefCell;
use std::rc::Rc;

use curves::{Curves, Energies};

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, InterpMethod, S3Projection as Projection};
use crate::render::Color;
use crate::render::color::palette;
use crate::render::draw::Stroke;
use crate::spec::rotation::{format_number, format_quat_spec, parse_rotation};
use crate::ui::Theme;
use crate::ui::plot::LineStyle;
use crate::ui::widgets::fmt_num;
use egui::{Rect, Ui};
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
    keys: state::names_of::<Squad>,
    route: Stop {
        intro: "Through more than two keys, slerp turns a corner at every key. Squad, the cubic rotation \
                spline and min-accel bend smoothly through the keys; the plots show angular speed and \
                acceleration.",
        tasks: &["Drag a key, or its time below, and compare the acceleration plots: which curve jumps at \
                  the keys?"],
    },
    label_states: &["", "proj=ortho"],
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
    /// A question about the speeds or the control points is open: no plot or s_i answers it.
    answers_hidden: bool,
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
            answers_hidden: false,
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

    /// Key `i`'s time.
    fn key_t(&self, i: usize) -> f64 {
        self.times.get(i).copied().unwrap_or(1.0)
    }

    fn shown(&self) -> impl Iterator<Item = Method> + '_ {
        self.show.iter()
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

    /// Back to the default keys (evenly timed), keeping the selection in range.
    fn restore_default_keys(&mut self) {
        self.keys = default_keys();
        self.reset_times();
        self.selected = self.selected.min(self.keys.len() - 1);
        self.sync_texts();
    }

    /// The object jumps to the selected key (a drag that turns it has begun) and stops.
    fn show_selected_key(&mut self) {
        self.t = self.key_t(self.selected);
        self.playing = false;
    }

    /// While playing, t runs on by the time since the last frame (0.15 a second, wrapping).
    fn advance(&mut self, time: f64) {
        if self.playing {
            let last = self.last_time.replace(time).unwrap_or(time);
            self.t = (self.t + (time - last).clamp(0.0, 0.1) * 0.15) % 1.0;
        }
    }
}

impl Lesson for Squad {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }
}

impl Scene for Squad {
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
        panel::essentials(self, ui, theme);
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        panel::panel(self, ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        view::view(self, ui, rect, cx);
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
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
