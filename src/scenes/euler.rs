//! `euler`: Euler angles are not unique (slide "Euler Angles": two triples that send +x to the
//! same point) and interpolating them is not unique either (slide "Interpolation": two paths to
//! one end orientation).

use super::state::{self, Key};
use super::{Framing, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq};
use crate::render::draw::Stroke;
use crate::spec::hash::HashState;
use crate::spec::rotation::{format_euler_spec, format_number, parse_rotation};
use crate::ui::Theme;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fit_size;
use crate::ui::widgets::fmt_num;
use crate::ui::widgets::slider;
use egui::{Align2, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "euler",
    title: "Euler angles are not unique",
    tab: "Euler angles",
    slides: "Euler Angles (non-uniqueness) · Interpolation",
    caption: "Left part: extrinsic zxy (90°, 45°, 45°) and (45°, 0°, −45°) both take the +x axis \
              to the same point (the slide says (1, 1, 1); the true image is (0.5, 0.707, 0.5)), \
              yet they are different rotations. Right part: (0,0,0)→(180,0,0) and \
              (0,0,0)→(0,180,180) in xyz end at the same orientation by different paths, because \
              interpolating each angle on its own is not interpolating the rotation.",
    keys: || state::names(KEYS),
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Euler>] = &[
    // The part picks the lecture's sequence and keys, so it is read first.
    Key {
        name: "part",
        read: |s, v, _| {
            *s = Euler::for_part(if state::choice(v, &["same", "paths"])? == "paths" {
                Part::Paths
            } else {
                Part::Same
            });
            Ok(())
        },
        write: |s| Some(if s.part == Part::Same { "same" } else { "paths" }.to_owned()),
    },
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "keys",
        read: |s, v, w| {
            // Keys must be Euler triples in this scene's sequence: the point is the angles.
            let list = state::rotation_list(v, w)?;
            let angles: Option<Vec<[f64; 3]>> = list.iter().map(|r| state::typed_euler_deg(r, s.seq)).collect();
            match angles {
                Some(a) if a.len() == s.needed_keys() => state::set(&mut s.keys, a),
                _ => Err(format!("need {} euler:{}:… specs for this part", s.needed_keys(), s.seq.name())),
            }
        },
        write: |s| Some(s.keys.iter().map(|k| format_euler_spec(s.seq, *k)).collect::<Vec<_>>().join(";")),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| (s.part == Part::Paths).then(|| format_number(s.t)),
    },
    // Only the interpolation part plays.
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)? && s.part == Part::Paths),
        write: |s| state::write_flag(s.part == Part::Paths && s.playing),
    },
];

/// Which half of the lecture's point is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    /// Two triples, one image of +x.
    Same,
    /// Two interpolation paths to one orientation.
    Paths,
}

const SAME_SEQ: &str = "zxy";
const SAME_KEYS: [[f64; 3]; 2] = [[90.0, 45.0, 45.0], [45.0, 0.0, -45.0]];
const PATHS_SEQ: &str = "xyz";
const PATHS_KEYS: [[f64; 3]; 3] = [[0.0, 0.0, 0.0], [180.0, 0.0, 0.0], [0.0, 180.0, 180.0]];
/// The body-fixed point whose trail is drawn (object space, on the left wing's tip side).
const TRACER: DVec3 = DVec3::new(0.35, 0.45, 0.85);

pub struct Euler {
    part: Part,
    seq: EulerSeq,
    /// Degrees. Same: the two triples. Paths: start, end A, end B.
    keys: Vec<[f64; 3]>,
    t: f64,
    playing: bool,
    last_time: Option<f64>,
    edit_text: String,
    edit_error: Option<String>,
}

impl Default for Euler {
    fn default() -> Self {
        Self::for_part(Part::Same)
    }
}

impl Euler {
    fn for_part(part: Part) -> Self {
        let (seq, keys): (&str, Vec<[f64; 3]>) = match part {
            Part::Same => (SAME_SEQ, SAME_KEYS.to_vec()),
            Part::Paths => (PATHS_SEQ, PATHS_KEYS.to_vec()),
        };
        Self {
            part,
            seq: EulerSeq::from_name(seq).unwrap_or(EulerSeq::ALL[0]),
            keys,
            t: 0.5,
            playing: false,
            last_time: None,
            edit_text: String::new(),
            edit_error: None,
        }
    }

    fn quat(&self, angles_deg: [f64; 3]) -> DQuat {
        math::quat_from_euler_deg(self.seq, angles_deg)
    }

    fn needed_keys(&self) -> usize {
        match self.part {
            Part::Same => 2,
            Part::Paths => 3,
        }
    }

    /// Path `which` (0 or 1) at `t`: Euler lerp from the start to end `which`, as given.
    fn path(&self, which: usize, t: f64) -> DQuat {
        let a = math::to_radians3(self.keys[0]);
        let b = math::to_radians3(self.keys[1 + which]);
        math::euler_lerp(self.seq, a, b, t)
    }

    /// All 24 conventions; choosing one re-expresses the keys in it, so the rotations (and
    /// the lesson) stay and the triples show how the new convention writes them.
    fn sequence_picker(&mut self, ui: &mut Ui) {
        let describe = |s: EulerSeq| {
            let kind = if s.is_tait_bryan() { "Tait–Bryan" } else { "proper Euler" };
            let frame =
                if s.is_intrinsic() { "intrinsic: about the turning axes" } else { "extrinsic: about fixed axes" };
            format!("{} ({kind}, {frame})", s.name())
        };
        let mut chosen = self.seq;
        ui.horizontal_wrapped(|ui| {
            ui.label("Sequence");
            egui::ComboBox::from_id_salt("euler sequence").selected_text(describe(self.seq)).show_ui(ui, |ui| {
                for s in EulerSeq::ALL {
                    ui.selectable_value(&mut chosen, s, describe(s));
                }
            });
        });
        self.set_seq(chosen);
    }

    /// Switches the convention to `seq`, writing every key's rotation in it.
    fn set_seq(&mut self, seq: EulerSeq) {
        if seq == self.seq {
            return;
        }
        for k in &mut self.keys {
            *k = math::euler_from_quat_deg(seq, math::quat_from_euler_deg(self.seq, *k)).angles;
        }
        self.seq = seq;
    }

    fn angle_row(ui: &mut Ui, theme: &Theme, seq: EulerSeq, angles: &mut [f64; 3]) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            for (i, a) in angles.iter_mut().enumerate() {
                let axis = seq.axes()[i];
                ui.label(RichText::new(["x", "y", "z"][axis]).color(theme.ink(theme.axis(axis))).strong());
                changed |= ui
                    .add(egui::DragValue::new(a).speed(0.5).range(-360.0..=360.0).suffix("°").max_decimals(2))
                    .changed();
            }
        });
        changed
    }
}

impl Scene for Euler {
    fn info(&self) -> &'static SceneInfo {
        &INFO
    }

    fn caption(&self) -> &'static str {
        match self.part {
            Part::Same => {
                "Two Euler triples can take the +x axis to the same point and still be different \
                 rotations: look at where y goes (y′). The slide's example is extrinsic zxy (90°, 45°, 45°) \
                 and (45°, 0°, −45°); the slide says +x lands on (1, 1, 1), the true image is \
                 (0.5, 0.707, 0.5). Try another sequence: the rotations stay, their triples change."
            }
            Part::Paths => {
                "Interpolating each Euler angle on its own is not interpolating the rotation: \
                 (0,0,0)→(180,0,0) and (0,0,0)→(0,180,180) in xyz end at the same orientation, by \
                 different paths: the faint ghosts are the start and the shared end, the curve is where the \
                 nose goes on the way."
            }
        }
    }

    fn read_state(&mut self, hash: &HashState, notes: &mut Vec<String>) {
        *self = Self::for_part(Part::Same);
        state::read(KEYS, self, hash, notes);
    }

    fn write_state(&self, hash: &mut HashState) {
        state::write(KEYS, self, hash);
    }

    fn steps(&self) -> &'static [&'static str] {
        &["Two triples, one orientation", "Two paths to one orientation"]
    }

    fn current_step(&self) -> Option<usize> {
        Some(match self.part {
            Part::Same => 0,
            Part::Paths => 1,
        })
    }

    fn show_step(&mut self, i: usize) {
        match i {
            0 => *self = Self::for_part(Part::Same),
            1 => *self = Self::for_part(Part::Paths),
            _ => {}
        }
    }

    fn describe(&self) -> String {
        let k: Vec<String> = self
            .keys
            .iter()
            .map(|k| format!("({}°, {}°, {}°)", fmt_num(k[0], 1), fmt_num(k[1], 1), fmt_num(k[2], 1)))
            .collect();
        match self.part {
            Part::Same => {
                let img = self.quat(self.keys[0]) * DVec3::X;
                format!(
                    "Sequence {}: {} and {} both send +x to ({}, {}, {}), {}° apart as rotations.",
                    self.seq.name(),
                    k[0],
                    k[1],
                    fmt_num(img.x, 3),
                    fmt_num(img.y, 3),
                    fmt_num(img.z, 3),
                    fmt_num(math::quat_angle_between(self.quat(self.keys[0]), self.quat(self.keys[1])).to_degrees(), 1)
                )
            }
            Part::Paths => format!(
                "Sequence {}: from {} to {} (left) and to {} (right), t = {}.",
                self.seq.name(),
                k[0],
                k[1],
                k[2],
                fmt_num(self.t, 2)
            ),
        }
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        ui.horizontal(|ui| {
            if ui.selectable_label(self.part == Part::Same, "Same image of +x").clicked() && self.part != Part::Same {
                *self = Self::for_part(Part::Same);
            }
            if ui.selectable_label(self.part == Part::Paths, "Two interpolations").clicked() && self.part != Part::Paths
            {
                *self = Self::for_part(Part::Paths);
            }
        });
        ui.separator();
        self.sequence_picker(ui);
        let seq = self.seq;
        let warn = theme.ink(theme.warning());
        match self.part {
            Part::Same => {
                for (i, name) in ["Left", "Right"].iter().enumerate() {
                    ui.label(RichText::new(*name).strong());
                    let mut k = self.keys[i];
                    if Self::angle_row(ui, theme, seq, &mut k) {
                        self.keys[i] = k;
                    }
                    let img = self.quat(self.keys[i]) * DVec3::X;
                    ui.label(
                        RichText::new(format!(
                            "+x goes to ({}, {}, {})",
                            fmt_num(img.x, 4),
                            fmt_num(img.y, 4),
                            fmt_num(img.z, 4)
                        ))
                        .monospace(),
                    );
                }
                let (qa, qb) = (self.quat(self.keys[0]), self.quat(self.keys[1]));
                let apart = math::quat_angle_between(qa, qb).to_degrees();
                let same_x = (qa * DVec3::X).distance(qb * DVec3::X) < 1e-9;
                ui.add_space(4.0);
                if same_x {
                    ui.label(format!(
                        "Same image of +x, yet {}° apart as rotations: the other axes land in different places.",
                        fmt_num(apart, 2)
                    ));
                } else {
                    ui.label(format!("These send +x to different points ({}° apart as rotations).", fmt_num(apart, 2)));
                }
                ui.separator();
                ui.label(RichText::new("Every triple for the left rotation").strong());
                match math::euler_second_solution(seq, qa) {
                    Some(s) => {
                        let p = math::euler_from_quat_deg(seq, qa).angles;
                        ui.label(
                            RichText::new(format!(
                                "principal: ({}°, {}°, {}°)",
                                fmt_num(p[0], 2),
                                fmt_num(p[1], 2),
                                fmt_num(p[2], 2)
                            ))
                            .monospace(),
                        );
                        let s = math::to_degrees3(s);
                        ui.label(
                            RichText::new(format!(
                                "second:    ({}°, {}°, {}°)",
                                fmt_num(s[0], 2),
                                fmt_num(s[1], 2),
                                fmt_num(s[2], 2)
                            ))
                            .monospace(),
                        );
                        ui.label(RichText::new("(plus multiples of 360° on any angle)").small());
                    }
                    None => {
                        ui.label(RichText::new("At gimbal lock: a whole family of triples").color(warn));
                        for first in [-90.0f64, 0.0, 90.0] {
                            if let Some(f) = math::euler_lock_family(seq, qa, first.to_radians()) {
                                let f = math::to_degrees3(f);
                                ui.label(
                                    RichText::new(format!(
                                        "({}°, {}°, {}°)",
                                        fmt_num(f[0], 1),
                                        fmt_num(f[1], 1),
                                        fmt_num(f[2], 1)
                                    ))
                                    .monospace(),
                                );
                            }
                        }
                    }
                }
            }
            Part::Paths => {
                for (i, name) in ["Start", "End, left path", "End, right path"].iter().enumerate() {
                    ui.label(RichText::new(*name).strong());
                    let mut k = self.keys[i];
                    if Self::angle_row(ui, theme, seq, &mut k) {
                        self.keys[i] = k;
                    }
                }
                let apart = math::quat_angle_between(self.path(0, 1.0), self.path(1, 1.0)).to_degrees();
                ui.label(format!("The two ends differ by {}° as rotations.", fmt_num(apart, 3)));
                ui.separator();
                slider(ui, &mut self.t, 0.0..=1.0, false, |s| s.text("t").fixed_decimals(3));
                if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
                    self.playing = !self.playing;
                    self.last_time = None;
                }
            }
        }
        ui.separator();
        ui.label("Set a key from text (euler:SEQ:a,b,c), then Enter:");
        let resp = ui.add(
            egui::TextEdit::singleline(&mut self.edit_text)
                .font(egui::TextStyle::Monospace)
                .desired_width(f32::INFINITY),
        );
        if resp.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            match parse_rotation(self.edit_text.trim()) {
                Ok(r) => match r.euler() {
                    Some((s, a)) if s == self.seq => {
                        let last = self.keys.len() - 1;
                        self.keys[last] = math::to_degrees3(a);
                        self.edit_error = None;
                    }
                    _ => {
                        self.edit_error =
                            Some(format!("give Euler angles in {} (euler:{}:a,b,c)", self.seq.name(), self.seq.name()))
                    }
                },
                Err(e) => self.edit_error = Some(e.to_string()),
            }
        }
        if let Some(e) = &self.edit_error {
            ui.label(RichText::new(e).color(warn));
        }
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            self.t = (self.t + (cx.time - last).clamp(0.0, 0.1) * 0.25) % 1.0;
        }
        let rects = split_rect(rect, 2);
        for (i, r) in rects.iter().enumerate() {
            let mut view = cx.view(ui, egui::Id::unique(("euler view", i)), *r, Framing::default());
            view.draw.world_axes(1.7, 0.012);
            for (a, name) in ["x", "y", "z"].iter().enumerate() {
                view.label(DVec3::AXES[a] * 1.85, *name, theme.axis(a));
            }
            let title = match self.part {
                Part::Same => {
                    let q = self.quat(self.keys[i]);
                    view.draw.airplane(q, 0.8, theme.foreground(), theme.accent());
                    let img = q * DVec3::X;
                    view.draw.line(DVec3::ZERO, img * 1.5, Stroke::new(theme.warning(), 3.0).on_top());
                    view.draw.point(img * 1.5, theme.warning(), 12.0);
                    // Narrow views (an iframe's halves) get the short form.
                    let goes = if view.rect.width() < 320.0 { "+x →" } else { "+x goes to" };
                    view.label_offset(
                        img * 1.5,
                        format!("{goes} ({}, {}, {})", fmt_num(img.x, 2), fmt_num(img.y, 2), fmt_num(img.z, 2)),
                        theme.warning(),
                        Vec2::new(10.0, -6.0),
                        Align2::LEFT_BOTTOM,
                    );
                    // The object's own y axis shows that the rotations differ.
                    let y = q * DVec3::Y;
                    view.draw.line(DVec3::ZERO, y * 1.2, Stroke::new(theme.axis(1), 2.5).on_top());
                    view.label_offset(y * 1.2, "y'", theme.axis(1), Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM);
                    let k = self.keys[i];
                    format!("{} ({}°, {}°, {}°)", self.seq.name(), fmt_num(k[0], 1), fmt_num(k[1], 1), fmt_num(k[2], 1))
                }
                Part::Paths => {
                    let q = self.path(i, self.t);
                    let full: Vec<DVec3> = (0..=96).map(|s| self.path(i, s as f64 / 96.0) * TRACER * 1.1).collect();
                    let done = ((self.t * 96.0).round() as usize).min(96);
                    view.draw.polyline(&full, Stroke::new(theme.faint(), 1.5).dashed(0.08));
                    view.draw.trail(&full[..=done], Stroke::new(theme.foreground(), 3.0), 0.25);
                    // Ghosts a touch smaller, so where they coincide with the object they hide
                    // inside it instead of z-fighting.
                    view.draw.airplane(
                        self.path(i, 0.0),
                        0.79,
                        theme.key_start().with_alpha(0.3),
                        theme.key_start().with_alpha(0.3),
                    );
                    view.draw.airplane(
                        self.path(i, 1.0),
                        0.79,
                        theme.key_end().with_alpha(0.3),
                        theme.key_end().with_alpha(0.3),
                    );
                    view.draw.airplane(q, 0.8, theme.foreground(), theme.accent());
                    view.draw.point(q * TRACER * 1.1, theme.warning(), 10.0);
                    let (a, b) = (self.keys[0], self.keys[1 + i]);
                    let f = |k: [f64; 3]| format!("({},{},{})", fmt_num(k[0], 0), fmt_num(k[1], 0), fmt_num(k[2], 0));
                    format!("{}→{}  t={}", f(a), f(b), fmt_num(self.t, 2))
                }
            };
            view.finish(ui);
            // Shrink the caption to fit narrow views (a 400×300 iframe holds two 200-wide views).
            let size = fit_size(r.width(), title.chars().count(), 0.62, 15.0);
            ui.painter_at(*r).text(
                r.center_bottom() - Vec2::new(0.0, 10.0),
                Align2::CENTER_BOTTOM,
                title,
                egui::FontId::monospace(size),
                theme.text(),
            );
        }
        crate::ui::viewport::paint_split_lines(ui, &rects, &theme);
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_sequence_keeps_the_rotations_and_rewrites_the_triples() {
        for part in [Part::Same, Part::Paths] {
            let mut s = Euler::for_part(part);
            let before: Vec<DQuat> = s.keys.iter().map(|k| s.quat(*k)).collect();
            let old_keys = s.keys.clone();
            for seq in EulerSeq::ALL {
                s.set_seq(seq);
                assert_eq!(s.seq, seq);
                for (k, q) in s.keys.iter().zip(&before) {
                    let angle = math::quat_angle_between(s.quat(*k), *q);
                    assert!(angle < 1e-9, "{part:?} in {}: key {k:?} is {angle} rad off", seq.name());
                }
            }
            let other = EulerSeq::ALL.iter().copied().find(|q| q.name() == "ZYX").expect("ZYX");
            s.set_seq(other);
            assert_ne!(s.keys, old_keys, "{part:?}: the triples should change with the convention");
            // The new sequence is in the URL.
            let mut state = HashState::default();
            s.write_state(&mut state);
            assert_eq!(state.get("seq"), Some("ZYX"));
        }
    }
}
