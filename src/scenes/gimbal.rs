//! `gimbal`: a 3-D gimbal realising any of the 24 Euler conventions, and gimbal lock (slides
//! "Euler Angles", "Gimbal Lock", "A Gimbal"). Drag a ring to turn it; as the middle angle
//! nears its singular value the outer and inner axes align and one way of turning is lost.

use super::route::Stop;
use super::state::{self, Key};
use super::{Framing, Lesson, Scene, SceneCx, SceneInfo};
use crate::math::{self, EulerSeq};
use crate::spec::rotation::{format_euler_spec, format_number};
use crate::ui::Theme;
use crate::ui::figure::{self, Mark, Place, Tag};
use crate::ui::gimbal::{GimbalRig, LOCKED, NEAR_LOCK};
use crate::ui::panel::{Button, Panel, SeqWording, Unit, play_text};
use crate::ui::theme::to_egui;
use crate::ui::viewport::Overlay;
use crate::ui::widgets::{fmt_num, representation_readout};
use egui::{Align2, Pos2, Ui, Vec2};
use glam::{DQuat, DVec2, DVec3};

pub static INFO: SceneInfo = SceneInfo {
    name: "gimbal",
    title: "A gimbal, and gimbal lock",
    tab: "Gimbal lock",
    slides: "Euler Angles · Gimbal Lock · A Gimbal",
    caption: "A gimbal is Euler angles in hardware: each ring turns about one axis inside the \
              ring around it, and the object rides in the innermost ring. When the middle angle \
              reaches its singular value (90° for Tait–Bryan orders, 0° or 180° for proper Euler \
              orders) the outer and inner axes line up, and turning either ring does the same \
              thing: one degree of freedom is lost. Drag a ring to turn it.",
    keys: state::names_of::<Gimbal>,
    route: Stop {
        intro: "A gimbal is Euler angles made of metal: three rings, each turning about one axis inside \
                the next. When the middle angle reaches its singular value (90° for orders like xyz) the \
                outer and inner axes line up, and one way of turning is lost: gimbal lock.",
        tasks: &[
            "Drag each ring in turn: each one changes exactly one angle.",
            "30° from lock: turn the first ring, then the third. Do they still turn the object different \
             ways?",
            "5° from lock: how different are those two turns now?",
            "At lock: set θ2 = 90°, then turn θ1 and θ3. What do you notice?",
            "The ghosts, labelled θ3 + δ and θ1 − δ (θ1 + δ in orders whose lock takes the other sign: the \
             labels say which), are one orientation. Which way of turning can no ring give now?",
        ],
    },
    label_states: &[
        "",
        "rot=euler:xyz:30,90,20",
        "demo=1&rot=euler:xyz:30,90,20",
        // The example course page's demonstration (web/many-embeds.html): no name on the object.
        "seq=xyz&rot=euler:xyz:20,90,0&demo=1",
    ],
};

/// The scene's URL keys (spec/rotations.md), each declared once, in the order they are read.
static KEYS: &[Key<Gimbal>] = &[
    Key {
        name: "seq",
        read: |s, v, _| state::set(&mut s.rig.seq, state::seq(v)?),
        write: |s| Some(s.rig.seq.name().to_owned()),
    },
    Key {
        name: "rot",
        read: |s, v, w| {
            let r = state::parsed_rotation(v, w)?;
            // Angles typed in this very sequence are kept as given (30, 90, 10 stays so, at
            // lock); any other form is converted.
            match state::typed_euler_deg(&r, s.rig.seq) {
                Some(angles) => {
                    for (i, a) in angles.into_iter().enumerate() {
                        s.rig.set_angle(i, a);
                    }
                }
                None => s.rig.angles_deg = math::euler_from_quat_deg(s.rig.seq, r.quat).angles,
            }
            Ok(())
        },
        write: |s| Some(format_euler_spec(s.rig.seq, s.rig.angles_deg)),
    },
    Key {
        name: "demo",
        read: |s, v, _| state::set(&mut s.demo, state::flag(v)?),
        write: |s| state::write_flag(s.demo),
    },
    // The demonstration's δ, where it is not the default and not playing (a played δ changes
    // every frame).
    Key {
        name: "delta",
        read: |s, v, _| state::set(&mut s.demo_delta_deg, state::f64_in(v, -90.0..=90.0)?),
        write: |s| (s.demo && !s.playing && s.demo_delta_deg != DEFAULT_DELTA).then(|| format_number(s.demo_delta_deg)),
    },
    // Only the lock demonstration plays.
    Key {
        name: "play",
        read: |s, v, _| state::set(&mut s.playing, state::flag(v)? && s.demo),
        write: |s| state::write_flag(s.playing),
    },
];

const DEFAULT_SEQ: &str = "xyz";
/// Where the view's labels sit from their points (above right).
const LABEL_OFFSET: Vec2 = Vec2::new(6.0, -6.0);
/// The presenter's steps towards lock: the middle angle's distance from its singular value
/// (degrees), and whether the lock demonstration shows.
const LOCK_STEPS: [(f64, bool); 5] = [(50.0, false), (30.0, false), (5.0, false), (0.0, false), (0.0, true)];
const DEFAULT_ANGLES: [f64; 3] = [30.0, 40.0, 20.0];
/// The lock demonstration's δ before it plays (degrees).
const DEFAULT_DELTA: f64 = 30.0;
/// What each of the steps towards lock shows (the caption at that step).
const STEP_CAPTIONS: [&str; 5] = [
    "Far from lock: the middle angle is 50° from its singular value, the three rings' axes are well \
     apart, and each ring turns the object its own way — together they reach any small turn (the \
     freedom bar is high). Drag a ring: only its own angle changes.",
    "30° from lock: the middle ring has tilted the outer and inner axes towards each other. Turning \
     the first ring and turning the third still move the object differently, but less so, and the \
     freedom bar has dropped.",
    "5° from lock: the outer and inner axes nearly line up, so the first and third rings turn the \
     object almost the same way, and a small turn about the direction left out needs large swings \
     of all three angles (freedom near 0).",
    "Gimbal lock: the middle angle is at its singular value (90° for Tait–Bryan orders, 0° or 180° \
     for proper Euler orders). The outer and inner axes coincide — drawn dashed in the warning \
     colour, and named — so turning the first ring or the third does the same thing: one degree of \
     freedom is lost.",
    "At lock, two rings do one job: the orange ghost turns the third ring by δ, the sky-blue one the \
     first by ±δ (as labelled), and as δ plays they stay one orientation. Only θ1 ± θ3 is fixed by \
     the orientation, which is why the Euler readout shows a canonical triple, third angle 0.",
];

pub struct Gimbal {
    /// The rings and their angles.
    rig: GimbalRig,
    /// Lock demonstration: ghosts for "third + δ" and "first ∓ δ".
    demo: bool,
    demo_delta_deg: f64,
    playing: bool,
    play_started: Option<f64>,
    /// Ring being dragged (0 = outer).
    dragging: Option<usize>,
    /// A question about the lock is open: the meter says "lock", not which rings match.
    answers_hidden: bool,
}

impl Default for Gimbal {
    fn default() -> Self {
        Self {
            rig: GimbalRig {
                seq: EulerSeq::from_name(DEFAULT_SEQ).unwrap_or(EulerSeq::ALL[0]),
                angles_deg: DEFAULT_ANGLES,
            },
            demo: false,
            demo_delta_deg: DEFAULT_DELTA,
            playing: false,
            play_started: None,
            dragging: None,
            answers_hidden: false,
        }
    }
}

/// What the freedom bar measures, in words.
const FREEDOM_NOTE: &str = "How freely the three rings can still turn the object: 1 when their axes are \
    perpendicular (a small turn any way is a small change of angles), 0 when two rings line up and one \
    way of turning is lost. (σmin: the smallest singular value of the map from angle rates to angular \
    velocity.)";

impl Gimbal {
    /// The convention; a new one keeps the rotation and re-expresses its angles.
    fn sequence(&mut self, p: &mut Panel<'_>) {
        let seq = p.euler_seq("gimbal seq", self.rig.seq, SeqWording::Frame);
        if seq != self.rig.seq {
            let q = self.rig.rotation();
            self.rig.seq = seq;
            self.rig.angles_deg = math::euler_from_quat_deg(seq, q).angles;
        }
        if self.rig.seq.is_extrinsic() {
            p.note(&format!(
                "A gimbal realises the intrinsic form: extrinsic {} (a, b, c) is built as intrinsic {} (c, b, a), so the outer ring turns the last angle.",
                self.rig.seq.name(),
                self.rig.seq.to_dual().name()
            ));
        }
    }

    /// The three angle sliders, each labelled with its axis in that axis' colour.
    fn angle_sliders(&mut self, p: &mut Panel<'_>) {
        let axes = self.rig.seq.axes();
        for (i, axis) in axes.into_iter().enumerate() {
            let mut a = self.rig.angles_deg[i];
            let label = format!("θ{} about {}", i + 1, ["x", "y", "z"][axis]);
            if p.angle_slider(&label, axis, &mut a, self.rig.range(i)) {
                self.rig.set_angle(i, a);
            }
        }
    }

    /// The lock meter (σmin of the angle-rate map, 1 free, 0 locked), what it means, and a
    /// warning near lock.
    fn freedom(&self, p: &mut Panel<'_>) {
        let freedom = self.rig.freedom();
        p.title("Freedom left");
        p.ui.add(egui::ProgressBar::new(freedom as f32).text(format!("freedom {} (σmin)", fmt_num(freedom, 3))));
        p.note(FREEDOM_NOTE);
        if freedom < LOCKED {
            p.alarm("GIMBAL LOCK: one degree of freedom is lost");
        } else if freedom < NEAR_LOCK {
            p.warning("Near gimbal lock");
        }
    }

    /// The lock demonstration: its button, then while it shows δ, the two ghosts compared,
    /// and play / end.
    fn lock_demo(&mut self, p: &mut Panel<'_>) {
        let hover = "Set the middle angle to its singular value and compare turning the first and the third ring";
        if p.button(Button::new("Demonstrate gimbal lock").hover(hover)) {
            self.demo = true;
            self.rig.angles_deg[1] = self.rig.lock_angle();
            // The demonstration moves at once: the two ghosts turn together.
            self.playing = true;
            self.play_started = None;
        }
        if !self.demo {
            return;
        }
        let s = if self.rig.lock_sign() > 0.0 { "+" } else { "−" };
        p.named_slider("δ", &mut self.demo_delta_deg, -90.0..=90.0, Unit::Degrees);
        p.text(format!("Ghosts, labelled in the view: orange \"θ3 + δ\", sky blue \"θ1 {s} δ\"."));
        let [q3, q1] = self.ghosts();
        p.mono(format!("angle between them: {}°", fmt_num(math::quat_angle_between(q3, q1).to_degrees(), 4)));
        if self.rig.freedom() < LOCKED {
            p.text(format!("At lock, turning the third ring by δ is the same as turning the first by {s}δ (the slide: \"if Rot y = 90°, Rot z == −Rot x\" for x, y, z)."));
        } else {
            p.warning("Not at lock now: the two differ.");
        }
        match p.buttons(&[Button::new(play_text(self.playing)), Button::new("End demonstration")]) {
            Some(0) => {
                self.playing = !self.playing;
                self.play_started = None;
            }
            Some(_) => {
                self.demo = false;
                self.playing = false;
            }
            None => {}
        }
    }

    /// At lock, why the readout's Euler triple is not the rings' angles: only θ1 ± θ3 is fixed
    /// by the orientation, and the readout gives the canonical triple (third angle 0).
    fn lock_readout_note(&self) -> Option<String> {
        if self.rig.freedom() >= LOCKED {
            return None;
        }
        let a = self.rig.angles_deg;
        let s = self.rig.lock_sign();
        let (op, sum) = if s > 0.0 { ("+", a[0] + a[2]) } else { ("−", a[0] - a[2]) };
        Some(format!(
            "At lock the orientation fixes only θ1 {op} θ3 (here {}°), not θ1 and θ3 apart: the rings at ({}°, {}°, {}°) \
             and every other split of it are the same orientation. The readout below gives the canonical triple, \
             third angle 0 and the first carrying all of θ1 {op} θ3 (scipy's choice).",
            fmt_num(sum, 1),
            fmt_num(a[0], 1),
            fmt_num(a[1], 1),
            fmt_num(a[2], 1),
        ))
    }

    /// The demonstration in words (its ghosts' names may be left out of a small view).
    fn demo_words(&self) -> String {
        if !self.demo {
            return String::new();
        }
        let s = if self.rig.lock_sign() > 0.0 { "+" } else { "−" };
        let [q3, q1] = self.ghosts();
        format!(
            " Lock demonstration, δ = {}°: the ghosts θ3 + δ (orange) and θ1 {s} δ (sky blue) are {}° apart.",
            fmt_num(self.demo_delta_deg, 1),
            fmt_num(math::quat_angle_between(q3, q1).to_degrees(), 1)
        )
    }

    /// The demonstration's ghosts: the third angle turned by δ, and the first by ±δ (the sign
    /// that matches it at lock).
    fn ghosts(&self) -> [DQuat; 2] {
        let a = self.rig.angles_rad();
        let dl = self.demo_delta_deg.to_radians();
        let sign = self.rig.lock_sign();
        [
            math::quat_from_euler(self.rig.seq, [a[0], a[1], a[2] + dl]),
            math::quat_from_euler(self.rig.seq, [a[0] + sign * dl, a[1], a[2]]),
        ]
    }
}

/// The lock meter over the view: σmin as a bar, and in words above it.
struct FreedomMeter {
    bar: egui::Rect,
    freedom: f64,
    text: Overlay,
}

impl FreedomMeter {
    fn paint(self, ui: &Ui, theme: &Theme) {
        let painter = ui.painter();
        painter.rect_filled(self.bar, 3.0, theme.halo());
        let fill = to_egui(if self.freedom < NEAR_LOCK { theme.warning() } else { theme.foreground() });
        let filled = Vec2::new(self.bar.width() * self.freedom.clamp(0.0, 1.0) as f32, self.bar.height());
        painter.rect_filled(egui::Rect::from_min_size(self.bar.min, filled), 3.0, fill);
        painter.rect_stroke(self.bar, 3.0, egui::Stroke::new(1.0, theme.text()), egui::StrokeKind::Outside);
        self.text.paint(ui);
    }
}

impl Gimbal {
    /// The demo's two ghosts: the object turned by θ3 + δ and by θ1 ± δ, which land on the
    /// same place at the lock; each named at its nose, so colour is not the only cue.
    fn demo_ghosts(&self, theme: &Theme) -> Vec<Mark> {
        let a = self.rig.angles_rad();
        let dl = self.demo_delta_deg.to_radians();
        let sign = self.rig.lock_sign();
        let q3 = math::quat_from_euler(self.rig.seq, [a[0], a[1], a[2] + dl]);
        let q1 = math::quat_from_euler(self.rig.seq, [a[0] + sign * dl, a[1], a[2]]);
        let s = if sign > 0.0 { "+" } else { "−" };
        let nose = DVec3::new(0.5, 0.0, 0.0);
        let place = Place::Offset(LABEL_OFFSET, Align2::LEFT_BOTTOM);
        let (c3, c1) = (theme.key_start(), theme.key_end());
        vec![
            // The ghosts' names sit at their noses, on the object in a small view: keep them off.
            Mark::KeepClear { centre: DVec3::ZERO, radius: 0.3 },
            Mark::ghost(q3, 0.42, c3, 0.45),
            Mark::ghost(q1, 0.4, c1, 0.45),
            Mark::Label { at: math::quat_rotate_vector(q3, nose), tag: Tag::new("θ3 + δ", c3, place) },
            Mark::Label { at: math::quat_rotate_vector(q1, nose), tag: Tag::new(format!("θ1 {s} δ"), c1, place) },
        ]
    }
}

impl Gimbal {
    /// The meter at the view's bottom left, kept clear of the view's labels.
    fn freedom_meter(&self, ui: &Ui, rect: egui::Rect, theme: &Theme) -> FreedomMeter {
        let freedom = self.rig.freedom();
        let origin = rect.left_bottom() + Vec2::new(12.0, -16.0);
        let bar = egui::Rect::from_min_size(origin - Vec2::new(0.0, 10.0), Vec2::new(140.0, 10.0));
        crate::ui::viewport::keep_clear(ui.ctx(), bar.expand(3.0));
        let words = if freedom < LOCKED && self.answers_hidden {
            "GIMBAL LOCK".to_owned()
        } else if freedom < LOCKED {
            // In words too: which two turns have become the same.
            let axes = self.rig.ring_axes();
            let names = ["x", "y", "z"];
            let sign = if self.rig.lock_sign() > 0.0 { "" } else { "−" };
            format!("GIMBAL LOCK: {} ≡ {sign}{}", names[axes[2]], names[axes[0]])
        } else {
            format!("freedom to turn {} (1 any way, 0 locked)", fmt_num(freedom, 2))
        };
        let color = if freedom < NEAR_LOCK { theme.ink(theme.warning()) } else { theme.text() };
        let galley = ui.painter().layout_no_wrap(words, egui::FontId::proportional(15.0), color);
        let at = Align2::LEFT_BOTTOM.anchor_size(bar.left_top() - Vec2::new(0.0, 4.0), galley.size());
        FreedomMeter { bar, freedom, text: Overlay::at(ui, at, galley, theme) }
    }
}

impl Lesson for Gimbal {
    const INFO: &'static SceneInfo = &INFO;

    fn keys() -> &'static [Key<Self>] {
        KEYS
    }
}

impl Scene for Gimbal {
    fn steps(&self) -> &'static [&'static str] {
        &[
            "Middle angle 50° from lock",
            "30° from lock",
            "5° from lock: the outer and inner axes nearly line up",
            "Gimbal lock",
            "At lock, two rings turn the object the same way",
        ]
    }

    fn step_caption(&self, i: usize) -> Option<&'static str> {
        STEP_CAPTIONS.get(i).copied()
    }

    fn current_step(&self) -> Option<usize> {
        let from_lock = (self.rig.angles_deg[1] - self.rig.lock_angle()).abs();
        LOCK_STEPS.iter().position(|&(d, demo)| (from_lock - d).abs() < 1e-9 && demo == self.demo)
    }

    fn show_step(&mut self, i: usize) {
        let Some(&(d, demo)) = LOCK_STEPS.get(i) else { return };
        // Towards lock from the side the middle angle's range allows.
        let sign = if self.rig.seq.is_tait_bryan() { -1.0 } else { 1.0 };
        self.rig.angles_deg[1] = self.rig.lock_angle() + sign * d;
        self.demo = demo;
    }

    fn hide_answers(&mut self, hidden: bool) {
        self.answers_hidden = hidden;
    }

    fn describe(&self) -> String {
        let a = self.rig.angles_deg;
        let f = self.rig.freedom();
        format!(
            "Gimbal in sequence {}: angles {}°, {}°, {}°. Freedom {}{}. Rotation {}.",
            self.rig.seq.name(),
            fmt_num(a[0], 1),
            fmt_num(a[1], 1),
            fmt_num(a[2], 1),
            fmt_num(f, 2),
            if f < LOCKED { ": gimbal lock, one degree of freedom lost" } else { "" },
            super::describe_rotation(self.rig.rotation())
        ) + &self.demo_words()
    }

    fn essentials(&mut self, ui: &mut Ui, theme: &Theme) {
        // The lock meter is already in the view; the embed adds the three angles (and, in the
        // lock demonstration, its δ, without which the two ghosts cannot move).
        let mut p = Panel::new(ui, theme);
        self.angle_sliders(&mut p);
        if self.demo {
            p.named_slider("δ", &mut self.demo_delta_deg, -90.0..=90.0, Unit::Degrees);
        }
    }

    fn has_essentials(&self) -> bool {
        true
    }

    fn panel(&mut self, ui: &mut Ui, theme: &Theme) {
        let mut p = Panel::new(ui, theme);
        p.heading("Euler sequence");
        self.sequence(&mut p);
        p.space(6.0);
        self.angle_sliders(&mut p);
        p.section();
        self.freedom(&mut p);
        p.section();
        self.lock_demo(&mut p);
        p.section();
        p.heading("The same rotation, every way");
        if let Some(note) = self.lock_readout_note() {
            p.note(&note);
        }
        representation_readout(p.ui, self.rig.rotation(), self.rig.seq, theme.ink(theme.warning()));
    }

    fn view(&mut self, ui: &mut Ui, rect: egui::Rect, cx: &mut SceneCx<'_>) {
        let theme = cx.theme;
        let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
        let (pressed, down, pos, delta) = ui.input(|i| {
            (i.pointer.primary_pressed(), i.pointer.primary_down(), i.pointer.interact_pos(), i.pointer.delta())
        });
        let rel = |p: Pos2| DVec2::new(f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y));
        let framing = Framing::default();
        let camera = cx.next_camera(framing);
        if cx.is_interactive()
            && pressed
            && let Some(p) = pos.filter(|p| rect.contains(*p))
        {
            self.dragging = self.rig.hit_ring(rel(p), &camera, size);
        }
        if !down {
            self.dragging = None;
        }
        if let (Some(i), Some(p)) = (self.dragging, pos) {
            self.rig.drag_ring(i, rel(p), DVec2::new(f64::from(delta.x), f64::from(delta.y)), &camera, size);
        }
        if self.playing {
            let start = *self.play_started.get_or_insert(cx.time);
            self.demo_delta_deg = 60.0 * ((cx.time - start) * 0.8).sin();
        }
        let mut view = cx.view_held(ui, egui::Id::unique("gimbal view"), rect, framing, self.dragging.is_some());
        let mut labels = Vec::new();
        self.rig.draw(&mut view.draw, &mut labels, &theme);
        // The demonstration's ghost names first: in a small view they are the step's point, and
        // a ring's angle the placer leaves out is still in the readout and the sliders.
        if self.demo {
            figure::draw(&mut view, self.demo_ghosts(&theme), &theme);
        }
        for (at, text, color) in labels {
            view.label_offset(at, text, color, LABEL_OFFSET, Align2::LEFT_BOTTOM);
        }
        // Over the view: the Euler readout top right (below an embed's title where they would
        // meet), the freedom meter bottom left; the view's labels keep out of both.
        let a = self.rig.angles_deg.map(|x| fmt_num(x, 1));
        let euler = format!("Euler {} ({}°, {}°, {}°)", self.rig.seq.name(), a[0], a[1], a[2]);
        let readout = Overlay::corner(ui, rect, Align2::RIGHT_TOP, &euler, egui::FontId::monospace(14.0), &theme);
        let meter = self.freedom_meter(ui, rect, &theme);
        view.finish(ui);
        readout.paint(ui);
        meter.paint(ui, &theme);
    }

    fn is_animating(&self) -> bool {
        self.playing || self.dragging.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Camera;
    use crate::scenes::SceneState;
    use crate::scenes::testing;
    use crate::spec::hash::HashState;

    fn scene(state: &str) -> Gimbal {
        crate::scenes::testing::scene(state)
    }

    #[test]
    fn dragging_a_ring_changes_exactly_its_angle() {
        for ring in 0..3 {
            let mut g = scene("seq=XYZ&rot=euler:XYZ:20,30,40");
            let before = g.rig.angles_deg;
            let ctx = egui::Context::default();
            let mut camera = Camera::default();
            let size = DVec2::new(800.0, 600.0);
            // A point on this ring's circle, on screen, where no other ring is closer.
            let target = g
                .rig
                .ring_points(ring, 96)
                .filter_map(|w| camera.project(w, size))
                .find(|s| g.rig.hit_ring(*s, &camera, size) == Some(ring))
                .expect("a grabbable point on the ring");
            let p0 = Pos2::new(target.x as f32, target.y as f32);
            testing::drag(&ctx, &mut g, &mut camera, p0, Vec2::new(6.0, 5.0), 6);
            let idx = g.rig.angle_index(ring);
            for (i, (now, was)) in g.rig.angles_deg.iter().zip(before).enumerate() {
                let changed = (now - was).abs() > 1e-9;
                assert_eq!(changed, i == idx, "ring {ring}: angle {i} {was} → {now}");
            }
            assert_eq!(camera, Camera::default(), "a ring drag must not orbit the camera");
        }
    }

    #[test]
    fn state_round_trips() {
        let g = scene("seq=zxz&rot=euler:zxz:10,20,30&demo=1");
        let mut s = HashState::new();
        g.write_state(&mut s);
        let g2 = scene(&s.to_hash_string());
        assert_eq!(g.rig.seq, g2.rig.seq);
        assert_eq!(g.demo, g2.demo);
        for i in 0..3 {
            assert!((g.rig.angles_deg[i] - g2.rig.angles_deg[i]).abs() < 1e-9);
        }
    }

    #[test]
    fn the_route_names_the_ghosts_as_the_view_labels_them() {
        let task = crate::scenes::route::stop("gimbal").and_then(|s| s.tasks.get(4)).copied().unwrap_or_default();
        let theme = Theme { dark: false };
        for seq in ["xyz", "XYZ", "zyx", "zxz"] {
            let mut g = scene(&format!("seq={seq}"));
            g.show_step(4);
            let labels: Vec<String> = g
                .demo_ghosts(&theme)
                .into_iter()
                .filter_map(|m| if let Mark::Label { tag, .. } = m { Some(tag.text) } else { None })
                .collect();
            assert_eq!(labels.len(), 2, "{seq}");
            for l in labels {
                assert!(task.contains(&l), "{seq}: the view labels a ghost {l:?}; the route says {task:?}");
            }
        }
        // The default walk's own sign comes first.
        let mut g = Gimbal::default();
        g.show_step(4);
        let first = if g.rig.lock_sign() > 0.0 { "θ1 + δ" } else { "θ1 − δ" };
        assert!(task.find(first) < task.find(if first == "θ1 + δ" { "θ1 − δ" } else { "θ1 + δ" }), "{task}");
    }

    #[test]
    fn the_same_effect_reveal_keeps_the_questions_lock_and_shows_k_as_delta() {
        for seed in 0..20 {
            let p = crate::exercise::problem("gimbal-same-effect", seed).expect("known");
            let asked = scene(&p.link);
            let g = scene(&p.reveal);
            assert_eq!(g.rig.angles_deg, asked.rig.angles_deg, "seed {seed}: the question's triple");
            assert!(g.demo && !g.playing, "seed {seed}");
            assert!((g.demo_delta_deg - p.solution.parse::<f64>().unwrap_or(f64::NAN)).abs() < 1e-9, "seed {seed}");
            let [q3, q1] = g.ghosts();
            assert!(math::quat_angle_between(q3, q1) < 1e-9, "seed {seed}: the two ghosts are one orientation");
            // δ survives the state (written while the demonstration stands still).
            let mut st = HashState::new();
            g.write_state(&mut st);
            assert_eq!(scene(&st.to_hash_string()).demo_delta_deg, g.demo_delta_deg, "seed {seed}");
        }
    }

    #[test]
    fn at_lock_the_panel_says_why_the_readout_differs_from_the_rings() {
        for state in
            ["seq=XYZ&rot=euler:XYZ:30,90,20", "seq=xyz&rot=euler:xyz:30,-90,20", "seq=zxz&rot=euler:zxz:50,0,25"]
        {
            let g = scene(state);
            let note = g.lock_readout_note().unwrap_or_else(|| panic!("{state}: no note at lock"));
            // The readout's canonical triple: its first angle carries θ1 ± θ3, its third is 0.
            let canon = math::euler_from_quat_deg(g.rig.seq, g.rig.rotation()).angles;
            let first = fmt_num(canon[0], 1);
            assert!(note.contains(&format!("(here {first}°)")), "{state}: {note} vs readout {canon:?}");
            assert!(canon[2].abs() < 1e-6 && note.contains("canonical"), "{state}: {note}");
        }
        assert!(scene("seq=xyz&rot=euler:xyz:30,40,20").lock_readout_note().is_none());
    }

    #[test]
    fn locked_state_keeps_typed_angles_and_reports_lock() {
        let g = scene("seq=XYZ&rot=euler:XYZ:30,90,10");
        for (a, b) in g.rig.angles_deg.iter().zip([30.0, 90.0, 10.0]) {
            assert!((a - b).abs() < 1e-9, "{:?}", g.rig.angles_deg);
        }
        assert!(g.rig.freedom() < LOCKED);
        // At lock, third + δ equals first ± δ, with the sign the panel reports.
        let a = g.rig.angles_rad();
        let s = g.rig.lock_sign();
        let q3 = math::quat_from_euler(g.rig.seq, [a[0], a[1], a[2] + 0.4]);
        let q1 = math::quat_from_euler(g.rig.seq, [a[0] + s * 0.4, a[1], a[2]]);
        assert!(math::quat_angle_between(q3, q1) < 1e-9);
    }

    #[test]
    fn lecture_slide_sign_for_extrinsic_xyz() {
        // "If Rot y = 90°, Rot z == −Rot x" for the lecture's Rz Ry Rx (extrinsic xyz).
        let g = scene("seq=xyz&rot=euler:xyz:30,90,10");
        assert_eq!(g.rig.lock_sign(), -1.0);
    }

    #[test]
    fn bad_values_fall_back_with_notes() {
        let mut g = Gimbal::default();
        let notes = testing::read(&mut g, "seq=xxy&rot=euler:xyz:nan,0,0&demo=2");
        assert_eq!(notes.len(), 3, "{notes:?}");
        assert_eq!(g.rig.angles_deg, DEFAULT_ANGLES);
    }
}
