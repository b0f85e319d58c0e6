//! `euler`: Euler angles are not unique (slide "Euler Angles": two triples that send +x to the
//! same point) and interpolating them is not unique either (slide "Interpolation": two paths to
//! one end orientation).
//!
//! Here: the info, URL keys, state and steps; `panel.rs` the side panel, `view.rs` the views.

mod panel;
mod view;

use super::route::Stop;
use super::state::{self, Key};
use super::{Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq};
use crate::spec::rotation::{format_euler_spec, format_number};
use crate::ui::Theme;
use crate::ui::panel::degrees3;
use crate::ui::widgets::fmt_num;
use egui::Ui;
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
    keys: state::names_of::<Euler>,
    route: Stop {
        intro: "Euler angles write a rotation as three turns about coordinate axes, in one of 24 orders. \
                The same orientation has more than one triple, and mixing the angles does not give the \
                shortest turn between two orientations.",
        tasks: &[
            "Two triples, one orientation: check that both send +x to the same place.",
            "Play both paths: they start and end alike. Why do they travel differently?",
        ],
    },
    label_states: &["", "part=paths"],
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
    /// "Where does +x go?" is open: the objects wait unturned, with no image of +x.
    answers_hidden: bool,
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
            answers_hidden: false,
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
}

impl Lesson for Euler {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }

    fn fresh() -> Self {
        Self::for_part(Part::Same)
    }
}

impl Scene for Euler {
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

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn describe(&self) -> String {
        let k: Vec<String> = self.keys.iter().map(|k| degrees3(*k, 1)).collect();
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
        panel::panel(self, ui, theme);
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        view::view(self, ui, rect, cx);
    }

    fn is_animating(&self) -> bool {
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::SceneState;
    use crate::spec::hash::HashState;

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
