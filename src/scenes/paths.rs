//! `paths`: the lecture's Figure 15.25. A point R fixed on the object is traced as the object
//! moves through three keys: white when the rotation is interpolated with quaternions, black
//! when the Euler angles are. Left panel linear (piecewise slerp vs piecewise Euler lerp),
//! right panel cubic (squad vs a Catmull–Rom spline through the Euler angles).

use super::route::Stop;
use super::state::{self, Key};
use super::{Framing, Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq, SquadSpline};
use crate::render::draw::Stroke;
use crate::render::{Color, DrawData};
use crate::spec::rotation::{format_euler_spec, format_number};
use crate::ui::Theme;
use crate::ui::viewport::split_rect;
use crate::ui::widgets::fmt_num;
use egui::{Align2, FontId, Rect, RichText, Ui, Vec2};
use glam::{DQuat, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "paths",
    title: "Quaternion (white) vs Euler (black)",
    tab: "Paths",
    slides: "Quaternion Interpolation (Figure 15.25)",
    caption: "As in the lecture's Figure 15.25 (drawn on grey, so that both white and black \
              show): the white line is the path of a point R fixed on the \
              object when the rotation is interpolated with quaternions, the black line when its \
              Euler angles are. Left: linear (slerp from key to key vs the angles lerped from key \
              to key); right: cubic (squad vs a Catmull–Rom spline through the angles). Both \
              pass through R at the three keys (orange rings) but take different routes between \
              them; the dots mark t.",
    keys: state::names_of::<Paths>,
    route: Stop {
        intro: "The lecture's figure: mixing Euler angles (black) against slerp (white) between the same \
                two orientations. The Euler path wanders off; the quaternion path is the shortest turn.",
        tasks: &["Play: how far apart are the two paths at the worst t?"],
    },
    label_states: &[""],
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Paths>] = &[
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.seq, state::seq(v)?),
        write: |s| Some(s.seq.name().to_owned()),
    },
    Key {
        name: "keys",
        read: |s, v, w| {
            let list = state::rotation_list(v, w)?;
            let euler: Option<Vec<(EulerSeq, [f64; 3])>> = list.iter().map(|r| r.euler()).collect();
            // Without `seq`, the keys' own (common) sequence is taken.
            let seq = if w.hash.get("seq").is_some() {
                Some(s.seq)
            } else {
                euler.as_ref().and_then(|e| e.first()).map(|e| e.0)
            };
            match (euler, seq) {
                (Some(e), Some(seq)) if e.len() == 3 && e.iter().all(|(q, _)| *q == seq) => {
                    s.seq = seq;
                    for (slot, (_, a)) in s.keys.iter_mut().zip(e) {
                        *slot = math::to_degrees3(a);
                    }
                    Ok(())
                }
                _ => Err(format!(
                    "need 3 euler:{}:a,b,c specs (one sequence for all, so both interpolations are defined)",
                    s.seq.name()
                )),
            }
        },
        write: |s| Some(s.keys.iter().map(|k| format_euler_spec(s.seq, *k)).collect::<Vec<_>>().join(";")),
    },
    Key {
        name: "t",
        read: |s, v, _| state::set(&mut s.t, state::f64_in(v, 0.0..=1.0)?),
        write: |s| Some(format_number(s.t)),
    },
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)?),
        write: |s| state::write_flag(s.playing),
    },
];

const DEFAULT_SEQ: &str = "xyz";
/// Degrees: every angle changes a lot between keys, so the two interpolations part ways.
const DEFAULT_KEYS: [[f64; 3]; 3] = [[0.0, 0.0, 0.0], [90.0, 45.0, -90.0], [30.0, -30.0, 120.0]];
/// The body-fixed point R (object space).
const R: DVec3 = DVec3::new(1.0, 0.4, 0.3);
const SAMPLES: usize = 160;

/// Mid-grey (sRGB #808080): the figure's backdrop, in both themes.
fn backdrop() -> Color {
    Color::from_srgb_hex(0x808080)
}

fn quat_color() -> Color {
    Color::from_srgb_hex(0xFFFFFF)
}

fn euler_color() -> Color {
    Color::from_srgb_hex(0x000000)
}

/// Linear or cubic: one panel each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Linear,
    Cubic,
}

pub struct Paths {
    seq: EulerSeq,
    /// Degrees, in `seq`.
    keys: [[f64; 3]; 3],
    t: f64,
    playing: bool,
    last_time: Option<f64>,
}

fn default_seq() -> EulerSeq {
    EulerSeq::from_name(DEFAULT_SEQ).unwrap_or(EulerSeq::ALL[0])
}

impl Default for Paths {
    fn default() -> Self {
        Self { seq: default_seq(), keys: DEFAULT_KEYS, t: 0.3, playing: false, last_time: None }
    }
}

impl Paths {
    fn keys_rad(&self) -> Vec<[f64; 3]> {
        self.keys.iter().map(|k| math::to_radians3(*k)).collect()
    }

    fn key_quats(&self) -> Vec<DQuat> {
        self.keys.iter().map(|k| math::quat_from_euler_deg(self.seq, *k)).collect()
    }

    /// The quaternion interpolation at `t`: piecewise slerp (linear) or squad (cubic).
    fn quat_at(&self, kind: Kind, t: f64) -> DQuat {
        match SquadSpline::new(&self.key_quats()) {
            Some(s) if kind == Kind::Cubic => s.eval(t),
            Some(s) => math::piecewise_slerp(&s.keys, t),
            None => DQuat::IDENTITY,
        }
    }

    /// The Euler-angle interpolation at `t`: angles lerped key to key (linear) or the
    /// Catmull–Rom spline through them (cubic).
    fn euler_at(&self, kind: Kind, t: f64) -> DQuat {
        let keys = self.keys_rad();
        match kind {
            Kind::Linear => {
                let (i, h) = math::segment(keys.len(), t);
                math::euler_lerp(self.seq, keys[i], keys[i + 1], h)
            }
            Kind::Cubic => math::quat_from_euler(self.seq, math::euler_catmull_rom(&keys, t)),
        }
    }

    /// R's path under the quaternion (`quat = true`) or Euler interpolation.
    fn trace(&self, kind: Kind, quat: bool) -> Vec<DVec3> {
        (0..=SAMPLES)
            .map(|j| {
                let t = j as f64 / SAMPLES as f64;
                let q = if quat { self.quat_at(kind, t) } else { self.euler_at(kind, t) };
                q * R
            })
            .collect()
    }

    /// The largest angle (degrees) between the two interpolations of `kind` along t.
    fn max_gap_deg(&self, kind: Kind) -> f64 {
        (0..=SAMPLES)
            .map(|j| {
                let t = j as f64 / SAMPLES as f64;
                math::quat_angle_between(self.quat_at(kind, t), self.euler_at(kind, t)).to_degrees()
            })
            .fold(0.0, f64::max)
    }

    fn draw_panel(&self, d: &mut DrawData, labels: &mut Vec<(DVec3, String, Color)>, kind: Kind, theme: &Theme) {
        d.clear = Some(backdrop());
        let radius = R.length();
        // Every position of R lies on this sphere; a faint shell gives the paths depth.
        d.sphere(DVec3::ZERO, radius * 0.98, Color::from_srgb_hex(0xB0B0B0).with_alpha(0.07)).rim = 0.25;
        for i in 0..3 {
            let c = theme.axis(i);
            d.line(DVec3::ZERO, DVec3::AXES[i] * 0.45, Stroke::new(c, 2.5));
            labels.push((DVec3::AXES[i] * 0.5, ["x", "y", "z"][i].into(), c));
        }
        d.polyline(&self.trace(kind, false), Stroke::new(euler_color(), 3.0));
        d.polyline(&self.trace(kind, true), Stroke::new(quat_color(), 3.0));
        let key_c = theme.key_start();
        for (i, q) in self.key_quats().iter().enumerate() {
            let p = *q * R;
            d.point(p, key_c, 17.0);
            d.point(p, backdrop(), 9.0);
            labels.push((p, format!("key {}", i + 1), key_c));
        }
        let (qe, qq) = (self.euler_at(kind, self.t) * R, self.quat_at(kind, self.t) * R);
        // Where R is at t: a black dot ringed in white (Euler), a white dot ringed in black.
        d.point(qe, quat_color(), 15.0);
        d.point(qe, euler_color(), 11.0);
        d.point(qq, euler_color(), 15.0);
        d.point(qq, quat_color(), 11.0);
    }

    fn angle_grid(&mut self, ui: &mut Ui, theme: &Theme) {
        let axes = self.seq.axes();
        egui::Grid::new("paths keys").num_columns(4).spacing([6.0, 4.0]).show(ui, |ui| {
            ui.label("");
            for a in axes {
                ui.label(RichText::new(["x", "y", "z"][a]).color(theme.ink(theme.axis(a))).strong());
            }
            ui.end_row();
            for (i, key) in self.keys.iter_mut().enumerate() {
                ui.label(RichText::new(format!("key {}", i + 1)).color(theme.ink(theme.key_start())));
                for v in key.iter_mut() {
                    crate::ui::widgets::value_box(ui, v, |d| {
                        d.speed(0.5).range(-360.0..=360.0).suffix("°").max_decimals(1)
                    });
                }
                ui.end_row();
            }
        });
    }
}

impl Lesson for Paths {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }
}

impl Scene for Paths {
    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        ui.label("White: quaternion interpolation. Black: Euler-angle interpolation.");
        self.essentials(ui, theme);
        ui.separator();
        ui.horizontal(|ui| {
            ui.label("Euler sequence");
            egui::ComboBox::from_id_salt("paths seq").selected_text(self.seq.name()).show_ui(ui, |ui| {
                for s in EulerSeq::ALL {
                    ui.selectable_value(&mut self.seq, s, s.name());
                }
            });
            ui.label(if self.seq.is_intrinsic() { "(intrinsic)" } else { "(extrinsic: fixed axes)" });
        });
        ui.label(RichText::new("Keys (Euler angles)").strong());
        self.angle_grid(ui, theme);
        if ui.button("Lecture-style defaults").clicked() {
            self.keys = DEFAULT_KEYS;
        }
        ui.separator();
        for (kind, name) in [(Kind::Linear, "Linear"), (Kind::Cubic, "Cubic")] {
            let now = math::quat_angle_between(self.quat_at(kind, self.t), self.euler_at(kind, self.t)).to_degrees();
            ui.label(
                RichText::new(format!(
                    "{name}: {}° apart at t, at most {}°",
                    fmt_num(now, 1),
                    fmt_num(self.max_gap_deg(kind), 1)
                ))
                .monospace(),
            );
        }
        ui.label(
            "Both agree at the keys; in between the Euler path depends on the sequence and on the angles as typed.",
        );
    }

    fn view(&mut self, ui: &mut Ui, rect: Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        if self.playing {
            let last = self.last_time.replace(cx.time).unwrap_or(cx.time);
            self.t = (self.t + (cx.time - last).clamp(0.0, 0.1) * 0.2) % 1.0;
        }
        let rects = split_rect(rect, 2);
        for (r, kind) in rects.iter().zip([Kind::Linear, Kind::Cubic]) {
            let id = egui::Id::unique(("paths view", kind == Kind::Cubic));
            let mut view = cx.view(ui, id, *r, Framing::at(4.7));
            let mut labels = Vec::new();
            self.draw_panel(&mut view.draw, &mut labels, kind, &theme);
            for (at, text, color) in labels {
                view.label_offset(at, text, color, Vec2::new(8.0, -6.0), Align2::LEFT_BOTTOM);
            }
            view.finish(ui);
            let narrow = r.width() < 330.0;
            let title = match (kind, narrow) {
                (Kind::Linear, false) => "linear: slerp (white) vs Euler lerp (black)",
                (Kind::Cubic, false) => "cubic: squad (white) vs Euler Catmull–Rom (black)",
                (Kind::Linear, true) => "linear",
                (Kind::Cubic, true) => "cubic",
            };
            let painter = ui.painter_at(*r);
            let at = r.center_bottom() - Vec2::new(0.0, 8.0);
            let font = FontId::proportional(if narrow { 14.0 } else { 15.0 });
            let g = painter.layout_no_wrap(title.to_owned(), font, egui::Color32::BLACK);
            let box_rect = Align2::CENTER_BOTTOM.anchor_size(at, g.size());
            painter.rect_filled(
                box_rect.expand(3.0),
                3.0,
                egui::Color32::from_rgba_unmultiplied(0xA8, 0xA8, 0xA8, 220),
            );
            painter.galley(box_rect.min, g, egui::Color32::BLACK);
        }
    }

    fn is_animating(&self) -> bool {
        self.playing
    }

    fn essentials(&mut self, ui: &mut Ui, _theme: &Theme) {
        let gaps = [Kind::Linear, Kind::Cubic]
            .map(|k| math::quat_angle_between(self.quat_at(k, self.t), self.euler_at(k, self.t)).to_degrees());
        crate::ui::widgets::t_and_play(ui, &mut self.t, &mut self.playing, &mut self.last_time, |ui| {
            ui.label(format!("apart at t: linear {}°, cubic {}°", fmt_num(gaps[0], 1), fmt_num(gaps[1], 1)));
        });
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn describe(&self) -> String {
        let gap = |k: Kind| math::quat_angle_between(self.quat_at(k, self.t), self.euler_at(k, self.t)).to_degrees();
        format!(
            "Point R traced through three keys at t = {}: the quaternion and Euler-angle paths are {} degrees apart (linear) and {} degrees apart (cubic) here, at most {} and {} degrees.",
            fmt_num(self.t, 2),
            fmt_num(gap(Kind::Linear), 1),
            fmt_num(gap(Kind::Cubic), 1),
            fmt_num(self.max_gap_deg(Kind::Linear), 1),
            fmt_num(self.max_gap_deg(Kind::Cubic), 1)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::SceneState;
    use crate::spec::hash::HashState;

    fn scene(state: &str) -> Paths {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn all_four_paths_pass_through_the_keys_r() {
        for state in ["", "seq=ZXZ&keys=euler:ZXZ:10,20,30;euler:ZXZ:100,80,-40;euler:ZXZ:-170,30,200"] {
            let p = scene(state);
            for (i, q) in p.key_quats().iter().enumerate() {
                let r = *q * R;
                let j = i * SAMPLES / 2;
                for kind in [Kind::Linear, Kind::Cubic] {
                    for quat in [true, false] {
                        let drawn = p.trace(kind, quat)[j];
                        assert!((drawn - r).length() < 1e-9, "{state} {kind:?} quat={quat} key {i}");
                    }
                }
            }
        }
    }

    #[test]
    fn drawn_paths_are_the_math_cores() {
        let p = Paths::default();
        let qs = p.key_quats();
        let keys = p.keys_rad();
        let spline = SquadSpline::new(&qs).expect("spline");
        let cubic = math::RotationPath::EulerCubic { seq: p.seq, keys: keys.clone() };
        for j in 0..=SAMPLES {
            let t = j as f64 / SAMPLES as f64;
            let (i, h) = math::segment(3, t);
            let expect = [
                (Kind::Linear, true, math::slerp(qs[i], qs[i + 1], h)),
                (
                    Kind::Linear,
                    false,
                    math::quat_from_euler(p.seq, [0, 1, 2].map(|c| keys[i][c] + (keys[i + 1][c] - keys[i][c]) * h)),
                ),
                (Kind::Cubic, true, spline.eval(t)),
                (Kind::Cubic, false, cubic.eval(t)),
            ];
            for (kind, quat, q) in expect {
                let drawn = p.trace(kind, quat)[j];
                assert!((drawn - q * R).length() < 1e-9, "{kind:?} quat={quat} t={t}");
            }
        }
    }

    #[test]
    fn the_default_keys_make_the_difference_obvious() {
        let p = Paths::default();
        for kind in [Kind::Linear, Kind::Cubic] {
            let gap = p.max_gap_deg(kind);
            assert!(gap > 30.0, "{kind:?}: only {gap}° apart");
            let far =
                p.trace(kind, true).iter().zip(p.trace(kind, false)).map(|(a, b)| a.distance(b)).fold(0.0, f64::max);
            assert!(far > 0.4 * R.length(), "{kind:?}: R's paths only {far} apart");
        }
    }

    #[test]
    fn backdrop_is_mid_grey_in_both_themes() {
        let p = Paths::default();
        for dark in [false, true] {
            let mut d = DrawData::new(crate::render::Camera::default(), Theme { dark }.background());
            p.draw_panel(&mut d, &mut Vec::new(), Kind::Linear, &Theme { dark });
            assert_eq!(d.clear.map(|c| c.to_srgba_u8()), Some([0x80, 0x80, 0x80, 0xFF]));
        }
    }

    #[test]
    fn state_round_trips_and_bad_values_fall_back() {
        let p = scene("keys=euler:YXZ:0,10,20;euler:YXZ:30,40,50;euler:YXZ:60,70,80&t=0.25&play=1");
        assert_eq!(p.seq.name(), "YXZ", "the keys' sequence is taken when seq is absent");
        assert!(p.is_animating());
        let mut h = HashState::new();
        p.write_state(&mut h);
        let p2 = scene(&h.to_hash_string());
        assert_eq!((p2.seq, p2.keys, p2.t, p2.playing), (p.seq, p.keys, 0.25, true));

        let mut bad = Paths::default();
        for (state, count) in [
            ("keys=euler:xyz:1,2,3;euler:xyz:4,5,6", 1),
            ("keys=euler:xyz:1,2,3;euler:zyx:4,5,6;euler:xyz:1,1,1", 1),
            ("seq=zyx&keys=euler:xyz:1,2,3;euler:xyz:4,5,6;euler:xyz:1,1,1", 1),
            ("keys=wxyz:1,0,0,0;euler:xyz:4,5,6;euler:xyz:1,1,1", 1),
            ("keys=euler:xyz:nan,0,0", 1),
            ("seq=xxy&t=-1&play=2", 3),
        ] {
            let mut notes = Vec::new();
            bad.read_state(&HashState::parse(state), &mut notes);
            assert_eq!(notes.len(), count, "{state}: {notes:?}");
            assert_eq!(bad.keys, DEFAULT_KEYS, "{state}");
            assert!(!bad.playing && bad.t == 0.3);
        }
        // `seq` alone keeps the default angles, read in that sequence.
        let p = scene("seq=ZYX");
        assert_eq!((p.seq.name(), p.keys), ("ZYX", DEFAULT_KEYS));
    }

    #[test]
    fn panel_and_view_run_for_a_few_frames() {
        crate::scenes::testing::panel_and_view_run::<Paths>(&[
            "",
            "seq=ZXZ&keys=euler:ZXZ:0,90,0;euler:ZXZ:10,0,10;euler:ZXZ:0,180,0",
        ]);
    }
}
