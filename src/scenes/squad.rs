//! `squad`: through more than two keys (slide "To interpolate more than two points"). Piecewise
//! slerp joins great arcs at the keys: continuous (C⁰) but with a kink, and its angular speed
//! jumps at every interior key. Shoemake's squad bends each arc towards control points sᵢ so
//! that the tangent, and with it the speed, is continuous (C¹). Left: both curves on S³
//! (stereographic or orthographic); right: the object at q(t) with both trails of a body-fixed
//! point; below: angular speed against t.

use super::slerp::{Projection, draw_s3_reference, project_s3};
use super::{Scene, SceneCx, SceneInfo};
use crate::math::{self, InterpMethod, SquadSpline};
use crate::render::draw::Stroke;
use crate::render::{Camera, Color, DrawData};
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_quat_spec, parse_rotation};
use crate::ui::theme::to_egui;
use crate::ui::viewport::{Orbit, split_rect};
use crate::ui::widgets::fmt_num;
use crate::ui::{Theme, View};
use egui::{Align2, FontId, Pos2, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

static INFO: SceneInfo = SceneInfo {
    name: "squad",
    title: "Many keys: slerp vs squad",
    slides: "To interpolate more than two points",
    caption: "Slerp from key to key (orange) is continuous but turns a corner at every interior key, \
              and its angular speed jumps there. Squad (dark) bends each arc towards control points \
              s1, s2, … (Shoemake: s = q·exp(−(log(q*·next) + log(q*·previous))/4) at each key q) so \
              that direction and speed run on smoothly through the keys (C¹). Left: both curves on \
              S³ with the keys (blue) and the control points (grey); right: the object at t, the \
              paths of a point fixed on it under both methods, and ghosts of the keys; below: \
              angular speed against t, with slerp's jumps at the keys.",
    keys: &["keys", "t", "method", "proj", "play"],
};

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

/// Piecewise slerp at global `t` through `aligned` keys (sign-aligned along the chain, as in
/// [`SquadSpline::keys`]); key `i` at `t = i/(K−1)`.
pub(crate) fn piecewise_slerp(aligned: &[DQuat], t: f64) -> DQuat {
    match aligned {
        [] => DQuat::IDENTITY,
        [only] => *only,
        _ => {
            let (i, h) = math::segment(aligned.len(), t);
            math::slerp_raw(aligned[i], aligned[i + 1], h)
        }
    }
}

/// Angular speed (rad per unit t) of [`piecewise_slerp`] on segment `seg`: constant there,
/// `2 Ω (K − 1)` with `Ω` the S³ angle between the segment's keys.
pub(crate) fn piecewise_slerp_speed(aligned: &[DQuat], seg: usize) -> f64 {
    match (aligned.get(seg), aligned.get(seg + 1)) {
        (Some(a), Some(b)) => 2.0 * math::s3_angle(*a, *b) * (aligned.len() - 1) as f64,
        _ => 0.0,
    }
}

pub struct Squad {
    /// Canonical unit keys as the user gave them (the spline aligns their signs).
    keys: Vec<DQuat>,
    texts: Vec<String>,
    text_error: Option<String>,
    selected: usize,
    t: f64,
    /// What the object follows: `Slerp` (piecewise) or `Squad`.
    method: InterpMethod,
    proj: Projection,
    playing: bool,
    last_time: Option<f64>,
    /// Whether a drag in the right view turns the selected key (else it orbits the camera).
    drag_key: bool,
}

impl Default for Squad {
    fn default() -> Self {
        let mut s = Self {
            keys: default_keys(),
            texts: Vec::new(),
            text_error: None,
            selected: 1,
            t: 0.55,
            method: InterpMethod::Squad,
            proj: Projection::Stereo,
            playing: false,
            last_time: None,
            drag_key: false,
        };
        s.sync_texts();
        s
    }
}

impl Squad {
    fn sync_texts(&mut self) {
        self.texts = self.keys.iter().map(|q| format_quat_spec(*q)).collect();
    }

    fn spline(&self) -> Option<SquadSpline> {
        SquadSpline::new(&self.keys)
    }

    /// The rotation of `method` at `t`.
    fn eval(&self, spline: &SquadSpline, method: InterpMethod, t: f64) -> DQuat {
        if method == InterpMethod::Squad { spline.eval(t) } else { piecewise_slerp(&spline.keys, t) }
    }

    fn current(&self) -> DQuat {
        self.spline().map_or(DQuat::IDENTITY, |s| self.eval(&s, self.method, self.t))
    }

    /// Key `i`'s parameter.
    fn key_t(&self, i: usize) -> f64 {
        i as f64 / (self.keys.len().max(2) - 1) as f64
    }

    /// The drawn samples of `method`, segment by segment (`SEG_SAMPLES` steps each), as
    /// `(t, q)`; consecutive segments share their key.
    fn samples(&self, method: InterpMethod) -> Vec<(f64, DQuat)> {
        let Some(spline) = self.spline() else { return Vec::new() };
        let segs = spline.keys.len() - 1;
        (0..=segs * SEG_SAMPLES)
            .map(|j| {
                let t = j as f64 / (segs * SEG_SAMPLES) as f64;
                (t, self.eval(&spline, method, t))
            })
            .collect()
    }

    /// `samples` projected to 3-D, split where the curve leaves for infinity.
    fn s3_runs(&self, method: InterpMethod) -> Vec<Vec<DVec3>> {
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

    /// Angular speed (degrees per unit t) against t: piecewise slerp as a step per segment
    /// (the jumps are vertical pieces at the keys), squad sampled within each segment.
    fn speed_curves(&self) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let Some(spline) = self.spline() else { return (Vec::new(), Vec::new()) };
        let segs = spline.keys.len() - 1;
        let mut slerp = Vec::with_capacity(2 * segs);
        let mut squad = Vec::with_capacity(segs * (SEG_SAMPLES + 1));
        for i in 0..segs {
            let (t0, t1) = (self.key_t(i), self.key_t(i + 1));
            let v = piecewise_slerp_speed(&spline.keys, i).to_degrees();
            slerp.push([t0, v]);
            slerp.push([t1, v]);
            for j in 0..=SEG_SAMPLES {
                // Stay a hair inside the segment so the speed is this segment's at its ends.
                let h = (j as f64 / SEG_SAMPLES as f64).clamp(1e-9, 1.0 - 1e-9);
                let t = t0 + (t1 - t0) * h;
                squad.push([t, spline.angular_speed(t).to_degrees()]);
            }
        }
        (slerp, squad)
    }

    /// Speeds (°/t) just before and just after interior key `i` for piecewise slerp and squad.
    fn speeds_at_key(&self, spline: &SquadSpline, i: usize) -> ([f64; 2], [f64; 2]) {
        let t = self.key_t(i);
        let eps = 1e-7;
        let slerp = [piecewise_slerp_speed(&spline.keys, i - 1), piecewise_slerp_speed(&spline.keys, i)];
        let squad = [spline.angular_speed(t - eps), spline.angular_speed(t + eps)];
        (slerp.map(f64::to_degrees), squad.map(f64::to_degrees))
    }

    fn colors(theme: &Theme) -> (Color, Color) {
        (theme.key_start(), theme.foreground())
    }

    /// `labels` go above right of their point, `below` below left (the control points', so
    /// they stay clear of the keys' labels).
    fn draw_s3(
        &self,
        d: &mut DrawData,
        labels: &mut Vec<(DVec3, String, Color)>,
        below: &mut Vec<(DVec3, String, Color)>,
        theme: &Theme,
    ) {
        draw_s3_reference(d, labels, theme, self.proj);
        // The keys crowd round the identity here: a short label keeps them readable.
        for l in labels.iter_mut().filter(|l| l.1 == "1 (identity)") {
            l.1 = "1".into();
        }
        let Some(spline) = self.spline() else { return };
        let (slerp_c, squad_c) = Self::colors(theme);
        for run in self.s3_runs(InterpMethod::Slerp) {
            d.polyline(&run, Stroke::new(slerp_c, 2.5));
        }
        for run in self.s3_runs(InterpMethod::Squad) {
            d.polyline(&run, Stroke::new(squad_c, 3.0));
        }
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            if let Some(p) = project_s3(self.proj, *q).filter(|p| p.length() < FAR) {
                d.point(p, key_c, if i == self.selected && self.drag_key { 16.0 } else { 12.0 });
                labels.push((p, format!("q{i}"), key_c));
            }
        }
        let n = spline.controls.len();
        for (i, s) in spline.controls.iter().enumerate().take(n.saturating_sub(1)).skip(1) {
            if let Some(p) = project_s3(self.proj, *s).filter(|p| p.length() < FAR) {
                d.point(p, theme.accent(), 9.0);
                below.push((p, format!("s{i}"), theme.foreground().with_alpha(0.7)));
            }
        }
        if let Some(p) = project_s3(self.proj, self.eval(&spline, self.method, self.t)) {
            d.point(p, theme.foreground(), 16.0);
            d.point(p, theme.background(), 7.0);
        }
    }

    fn draw_object(&self, d: &mut DrawData, labels: &mut Vec<(DVec3, String, Color)>, theme: &Theme) {
        let Some(spline) = self.spline() else { return };
        let key_c = theme.key_end();
        for (i, q) in spline.keys.iter().enumerate() {
            let a = if i == self.selected && self.drag_key { 0.4 } else { 0.14 };
            d.airplane(*q, OBJECT_SCALE - 0.01, key_c.with_alpha(a), key_c.with_alpha(a));
            let p = *q * TRACER;
            d.point(p, key_c, 11.0);
            labels.push((p, format!("q{i}"), key_c));
        }
        let (slerp_c, squad_c) = Self::colors(theme);
        for (m, c, w) in [(InterpMethod::Slerp, slerp_c, 2.5), (InterpMethod::Squad, squad_c, 3.0)] {
            let pts: Vec<DVec3> = self.samples(m).iter().map(|(_, q)| *q * TRACER).collect();
            d.polyline(&pts, Stroke::new(c, w));
        }
        let cur = self.eval(&spline, self.method, self.t);
        d.airplane(cur, OBJECT_SCALE, theme.foreground(), theme.accent());
        let follow = if self.method == InterpMethod::Squad { squad_c } else { slerp_c };
        d.line(DVec3::ZERO, cur * TRACER, Stroke::new(follow.with_alpha(0.7), 1.5));
        d.point(cur * TRACER, follow, 14.0);
        d.point(cur * TRACER, theme.background(), 6.0);
    }

    fn speed_plot(&self, ui: &Ui, rect: Rect, theme: &Theme) {
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, to_egui(theme.background()));
        let narrow = rect.width() < 600.0;
        let area = Rect::from_min_max(rect.min + Vec2::new(50.0, 24.0), rect.max - Vec2::new(14.0, 20.0));
        if area.width() < 40.0 || area.height() < 16.0 {
            return;
        }
        let (slerp, squad) = self.speed_curves();
        let top = slerp.iter().chain(&squad).map(|p| p[1]).filter(|v| v.is_finite()).fold(10.0, f64::max) * 1.12;
        let at = |p: [f64; 2]| -> Pos2 {
            let y = (p[1] / top).clamp(0.0, 1.0) as f32;
            Pos2::new(area.left() + area.width() * p[0] as f32, area.bottom() - area.height() * y)
        };
        let text = theme.text();
        let font = FontId::proportional(13.0);
        let faint = to_egui(theme.faint());
        // Keys: ticks and labels on the t axis, faint guides up through the plot.
        for i in 0..self.keys.len() {
            let x = at([self.key_t(i), 0.0]).x;
            if i > 0 && i + 1 < self.keys.len() {
                painter.add(egui::Shape::dashed_line(
                    &[Pos2::new(x, area.top()), Pos2::new(x, area.bottom())],
                    egui::Stroke::new(1.0, faint),
                    4.0,
                    4.0,
                ));
            }
            let align = match i {
                0 => Align2::LEFT_TOP,
                _ if i + 1 == self.keys.len() => Align2::RIGHT_TOP,
                _ => Align2::CENTER_TOP,
            };
            painter.text(
                Pos2::new(x, area.bottom() + 3.0),
                align,
                format!("q{i}"),
                font.clone(),
                to_egui(theme.key_end()),
            );
        }
        painter.line_segment([area.left_bottom(), area.right_bottom()], egui::Stroke::new(1.0, faint));
        painter.line_segment([area.left_bottom(), area.left_top()], egui::Stroke::new(1.0, faint));
        let ylabel = |v: f64, align: Align2| {
            painter.text(at([0.0, v]) - Vec2::new(6.0, 0.0), align, format!("{}°", fmt_num(v, 0)), font.clone(), text);
        };
        ylabel(top, Align2::RIGHT_TOP);
        ylabel(0.0, Align2::RIGHT_BOTTOM);
        let (slerp_c, squad_c) = Self::colors(theme);
        let legend: [(&[[f64; 2]], Color, &str); 2] = [
            (&slerp, slerp_c, if narrow { "slerp" } else { "piecewise slerp (jumps at keys)" }),
            (&squad, squad_c, if narrow { "squad" } else { "squad (continuous)" }),
        ];
        let mut x = rect.left() + if narrow { 8.0 } else { 56.0 };
        for (pts, c, name) in legend {
            let stroke = egui::Stroke::new(2.5, to_egui(c));
            painter.add(egui::Shape::line(pts.iter().map(|p| at(*p)).collect(), stroke));
            let y = rect.top() + 12.0;
            painter.line_segment([Pos2::new(x, y), Pos2::new(x + 18.0, y)], stroke);
            let r = painter.text(Pos2::new(x + 22.0, y), Align2::LEFT_CENTER, name, font.clone(), text);
            x = r.right() + 18.0;
        }
        let title = if narrow { "speed °/t" } else { "angular speed (° per unit t)" };
        painter.text(rect.right_top() + Vec2::new(-8.0, 5.0), Align2::RIGHT_TOP, title, font, text);
        let now = at([self.t, 0.0]).x;
        painter.line_segment([Pos2::new(now, area.top()), Pos2::new(now, area.bottom())], egui::Stroke::new(1.0, text));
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
        self.selected = self.keys.len() - 1;
        self.sync_texts();
    }

    fn remove_key(&mut self, i: usize) {
        if self.keys.len() > PANEL_MIN_KEYS && i < self.keys.len() {
            self.keys.remove(i);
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

    fn read_state(&mut self, state: &HashState, notes: &mut Vec<String>) {
        *self = Self::default();
        match state.get_rotations("keys") {
            None => {}
            Some(Ok(list)) if URL_KEYS.contains(&list.len()) => {
                for (i, r) in list.iter().enumerate() {
                    notes.extend(r.warnings.iter().map(|w| format!("keys: q{i}: {w}")));
                }
                self.keys = list.iter().map(|r| math::to_canonical(r.quat)).collect();
                self.selected = self.selected.min(self.keys.len() - 1);
                self.sync_texts();
            }
            Some(Ok(list)) => notes.push(format!(
                "keys: {} given, this scene takes {} to {} (using the defaults)",
                list.len(),
                URL_KEYS.start(),
                URL_KEYS.end()
            )),
            Some(Err(e)) => notes.push(format!("keys: {e} (using the defaults)")),
        }
        match state.get_f64_in("t", 0.0..=1.0) {
            Some(Ok(t)) => self.t = t,
            Some(Err(e)) => notes.push(e.to_string()),
            None => {}
        }
        match state.get_method("method") {
            Some(Ok(m @ (InterpMethod::Slerp | InterpMethod::Squad))) => self.method = m,
            Some(Ok(m)) => notes.push(format!("method={}: this scene compares slerp and squad", m.name())),
            Some(Err(e)) => notes.push(e.to_string()),
            None => {}
        }
        if let Some(p) = state.get_choice("proj", &["stereo", "ortho"]) {
            match p {
                Ok("ortho") => self.proj = Projection::Ortho,
                Ok(_) => self.proj = Projection::Stereo,
                Err(e) => notes.push(e.to_string()),
            }
        }
        if let Some(p) = state.get_bool("play") {
            match p {
                Ok(b) => self.playing = b,
                Err(e) => notes.push(e.to_string()),
            }
        }
    }

    fn write_state(&self, state: &mut HashState) {
        let keys: Vec<String> = self.keys.iter().map(|q| format_quat_spec(*q)).collect();
        state.set("keys", &keys.join(";"));
        state.set_f64("t", self.t);
        state.set("method", self.method.name());
        state.set("proj", if self.proj == Projection::Ortho { "ortho" } else { "stereo" });
        if self.playing {
            state.set("play", "1");
        }
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let warn = to_egui(theme.warning());
        let (slerp_c, squad_c) = Self::colors(theme);
        ui.add(egui::Slider::new(&mut self.t, 0.0..=1.0).text("t").fixed_decimals(3));
        ui.horizontal(|ui| {
            if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                self.playing = !self.playing;
                self.last_time = None;
            }
            ui.label("The object follows:");
            ui.selectable_value(&mut self.method, InterpMethod::Slerp, RichText::new("slerp").color(to_egui(slerp_c)));
            ui.selectable_value(&mut self.method, InterpMethod::Squad, RichText::new("squad").color(to_egui(squad_c)));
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
        let key_c = to_egui(theme.key_end());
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
                self.selected = self.selected.min(self.keys.len() - 1);
                self.sync_texts();
            }
        });
        if let Some(e) = &self.text_error {
            ui.label(RichText::new(e).color(warn));
        }
        ui.horizontal(|ui| {
            ui.label("Drag in the right view turns:");
            ui.selectable_value(&mut self.drag_key, false, "camera");
            ui.selectable_value(&mut self.drag_key, true, format!("key q{}", self.selected));
        });

        ui.separator();
        let Some(spline) = self.spline() else { return };
        ui.label(RichText::new("Angular speed at the interior keys (°/t, before → after)").strong());
        egui::Grid::new("squad speeds").num_columns(3).spacing([12.0, 2.0]).show(ui, |ui| {
            ui.label("");
            ui.label(RichText::new("slerp").color(to_egui(slerp_c)));
            ui.label(RichText::new("squad").color(to_egui(squad_c)));
            ui.end_row();
            for i in 1..self.keys.len() - 1 {
                let (a, b) = self.speeds_at_key(&spline, i);
                let f = |s: [f64; 2]| format!("{:>6} → {:>6}", fmt_num(s[0], 1), fmt_num(s[1], 1));
                ui.label(RichText::new(format!("q{i}")).color(key_c));
                ui.label(RichText::new(f(a)).monospace());
                ui.label(RichText::new(f(b)).monospace());
                ui.end_row();
            }
        });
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
        let gap = math::quat_angle_between(spline.eval(self.t), piecewise_slerp(&spline.keys, self.t));
        ui.label(format!(
            "Squad and slerp differ by {}° at this t (and agree at the keys).",
            fmt_num(gap.to_degrees(), 2)
        ));
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            self.t = (self.t + (cx.time - last).clamp(0.0, 0.1) * 0.15) % 1.0;
        }
        let plot_h = (rect.height() * 0.26).clamp(64.0, 180.0);
        let split_y = rect.max.y - plot_h;
        let rects = split_rect(Rect::from_min_max(rect.min, Pos2::new(rect.max.x, split_y)), 2);

        let mut s3 = View::begin(ui, egui::Id::unique("squad s3"), rects[0], cx.camera, cx.orbit, &theme);
        s3.draw.camera.distance = 4.0;
        let (mut labels, mut below) = (Vec::new(), Vec::new());
        self.draw_s3(&mut s3.draw, &mut labels, &mut below, &theme);
        for (at, text, color) in labels {
            s3.label_offset(at, text, color, Vec2::new(7.0, -5.0), Align2::LEFT_BOTTOM);
        }
        for (at, text, color) in below {
            s3.label_offset(at, text, color, Vec2::new(-6.0, 5.0), Align2::RIGHT_TOP);
        }
        s3.finish(ui);

        let turning = self.drag_key && cx.orbit == Orbit::Interactive;
        let orbit = if turning { Orbit::Fixed } else { cx.orbit };
        let mut obj = View::begin(ui, egui::Id::unique("squad object"), rects[1], cx.camera, orbit, &theme);
        obj.draw.camera.distance = 6.0;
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
        for (at, text, color) in labels {
            obj.label_offset(at, text, color, Vec2::new(7.0, -5.0), Align2::LEFT_BOTTOM);
        }
        obj.finish(ui);
        let r = rects[1];
        let follows = if self.method == InterpMethod::Squad { "squad" } else { "piecewise slerp" };
        ui.painter_at(r).text(
            r.center_bottom() - Vec2::new(0.0, 8.0),
            Align2::CENTER_BOTTOM,
            format!("object follows {follows}, t = {}", fmt_num(self.t, 2)),
            FontId::proportional(if r.width() < 300.0 { 12.0 } else { 14.0 }),
            theme.text(),
        );
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
        self.speed_plot(ui, Rect::from_min_max(Pos2::new(rect.min.x, split_y), rect.max), &theme);
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(state: &str) -> Squad {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn drawn_curves_are_the_math_cores() {
        let s = Squad::default();
        let spline = SquadSpline::new(&s.keys).expect("spline");
        let segs = s.keys.len() - 1;
        for (t, q) in s.samples(InterpMethod::Squad) {
            assert!(q.dot(spline.eval(t)).abs() > 1.0 - 1e-12, "squad at t = {t}");
        }
        for (t, q) in s.samples(InterpMethod::Slerp) {
            let (i, h) = math::segment(s.keys.len(), t);
            let expect = math::slerp(s.keys[i], s.keys[i + 1], h);
            assert!(q.dot(expect).abs() > 1.0 - 1e-12, "slerp at t = {t}");
        }
        // The default keys stay well inside the stereographic picture: nothing is cut.
        for m in [InterpMethod::Slerp, InterpMethod::Squad] {
            let runs = s.s3_runs(m);
            assert_eq!(runs.len(), 1);
            assert_eq!(runs[0].len(), segs * SEG_SAMPLES + 1);
            for (p, (_, q)) in runs[0].iter().zip(s.samples(m)) {
                assert!((*p - math_stereo(q)).length() < 1e-12);
            }
        }
    }

    fn math_stereo(q: DQuat) -> DVec3 {
        DVec3::new(q.x, q.y, q.z) / (1.0 + q.w)
    }

    #[test]
    fn both_curves_pass_through_the_keys() {
        for state in ["", "keys=euler:xyz:0,0,0;euler:xyz:170,0,0;wxyz:0,0,1,0;axis-angle:1,1,1,-120;rotvec:0,3,0"] {
            let s = if state.is_empty() { Squad::default() } else { scene(state) };
            let spline = s.spline().expect("spline");
            for (i, k) in s.keys.iter().enumerate() {
                let t = s.key_t(i);
                for m in [InterpMethod::Slerp, InterpMethod::Squad] {
                    let q = s.eval(&spline, m, t);
                    assert!(math::quat_angle_between(q, *k) < 1e-9, "{} misses q{i}", m.name());
                }
            }
        }
    }

    #[test]
    fn slerp_speed_jumps_at_interior_keys_and_squads_does_not() {
        let s = Squad::default();
        let spline = s.spline().expect("spline");
        for i in 1..s.keys.len() - 1 {
            let (slerp, squad) = s.speeds_at_key(&spline, i);
            assert!((slerp[0] - slerp[1]).abs() > 20.0, "q{i}: slerp {slerp:?} should jump");
            let rel = (squad[0] - squad[1]).abs() / squad[0].max(squad[1]);
            assert!(rel < 1e-3, "q{i}: squad {squad:?} should be continuous");
        }
        // The plotted curves say the same: the step has a vertical piece at each interior key,
        // and squad's samples on both sides of a key agree.
        let (slerp, squad) = s.speed_curves();
        for i in 1..s.keys.len() - 1 {
            let (l, r) = (slerp[2 * i - 1], slerp[2 * i]);
            assert_eq!(l[0], r[0]);
            assert!((l[1] - r[1]).abs() > 20.0);
            let per = SEG_SAMPLES + 1;
            let (l, r) = (squad[per * i - 1], squad[per * i]);
            assert!((l[0] - r[0]).abs() < 1e-6 && (l[1] - r[1]).abs() < 0.05 * l[1].max(1.0), "{l:?} {r:?}");
        }
        // Slerp's steps are the math core's constant slerp speeds, 2Ω per segment.
        for (i, w) in s.keys.windows(2).enumerate() {
            let path = math::RotationPath::from_two(InterpMethod::Slerp, w[0], w[1], false).expect("path");
            let expect = path.angular_speed(0.5) * (s.keys.len() - 1) as f64;
            assert!((slerp[2 * i][1] - expect.to_degrees()).abs() < 1e-9);
        }
    }

    #[test]
    fn squad_speed_is_continuous_for_many_key_sets() {
        for state in [
            "keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:90,90,0",
            "keys=axis-angle:0,0,1,10;axis-angle:0,1,0,170;axis-angle:1,0,0,-150;axis-angle:1,1,0,60;wxyz:1,0,0,0",
        ] {
            let s = scene(state);
            let spline = s.spline().expect("spline");
            for i in 1..s.keys.len() - 1 {
                let (_, squad) = s.speeds_at_key(&spline, i);
                assert!((squad[0] - squad[1]).abs() < 1e-3 * squad[0].max(1.0), "{state}: q{i} {squad:?}");
            }
        }
    }

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let s = scene("keys=euler:xyz:10,0,0;euler:xyz:0,80,0;euler:xyz:0,0,60&t=0.7&method=slerp&proj=ortho&play=1");
        assert_eq!(s.keys.len(), 3);
        assert!(s.playing && s.is_animating());
        let mut h = HashState::new();
        s.write_state(&mut h);
        let s2 = scene(&h.to_hash_string());
        for (a, b) in s.keys.iter().zip(&s2.keys) {
            assert!(a.dot(*b) > 1.0 - 1e-9);
        }
        assert_eq!((s2.t, s2.method, s2.proj, s2.playing), (0.7, InterpMethod::Slerp, Projection::Ortho, true));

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
        ] {
            let mut notes = Vec::new();
            bad.read_state(&HashState::parse(state), &mut notes);
            assert_eq!(notes.len(), count, "{state}: {notes:?}");
            assert_eq!(bad.keys, default_keys(), "{state}");
            assert!(!bad.playing && bad.t == 0.55 && bad.method == InterpMethod::Squad);
        }
        // A non-unit key is normalized with a note, the rest is used.
        let mut notes = Vec::new();
        bad.read_state(&HashState::parse("keys=wxyz:2,0,0,0;euler:xyz:0,90,0"), &mut notes);
        assert_eq!((notes.len(), bad.keys.len()), (1, 2), "{notes:?}");
    }

    #[test]
    fn panel_edits_keep_the_key_count_in_range() {
        let mut s = Squad::default();
        for _ in 0..10 {
            s.add_key();
        }
        assert_eq!(s.keys.len(), MAX_KEYS);
        for _ in 0..10 {
            s.remove_key(0);
        }
        assert_eq!(s.keys.len(), PANEL_MIN_KEYS);
        assert_eq!(s.texts.len(), s.keys.len());
        s.texts[1] = "euler:xyz:0,0,45".into();
        s.apply_texts();
        assert!(s.text_error.is_none());
        assert!(math::quat_angle_between(s.keys[1], DQuat::from_rotation_z(45f64.to_radians())) < 1e-12);
        s.texts[2] = "euler:xyz:0,0".into();
        s.apply_texts();
        assert!(s.text_error.as_deref().is_some_and(|e| e.starts_with("q2")), "{:?}", s.text_error);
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
    fn nothing_plays_unless_asked() {
        let s = scene("");
        assert!(!s.is_animating());
    }

    #[test]
    fn panel_and_view_run_for_a_few_frames() {
        crate::scenes::testing::panel_and_view_run::<Squad>(&[
            "",
            "keys=wxyz:1,0,0,0;wxyz:0,1,0,0&method=slerp&proj=ortho",
        ]);
    }
}
