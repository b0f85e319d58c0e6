//! The euler scene's side panel, a list of its controls: the part, the convention, the keys as
//! angle triples (with what they do to +x, or the interpolation's t), then a key typed as text.

use super::{Euler, Part};
use crate::math;
use crate::spec::rotation::parse_rotation;
use crate::ui::Theme;
use crate::ui::panel::{Panel, SeqWording, Unit, degrees3};
use crate::ui::widgets::fmt_num;
use egui::Ui;
use glam::DVec3;

pub(super) fn panel(s: &mut Euler, ui: &mut Ui, theme: &Theme) {
    let mut p = Panel::new(ui, theme);
    part(s, &mut p);
    p.section();
    let seq = p.euler_seq("euler sequence", s.seq, SeqWording::Full);
    s.set_seq(seq);
    match s.part {
        Part::Same => {
            same_image_keys(s, &mut p);
            p.section();
            every_triple(s, &mut p);
        }
        Part::Paths => {
            path_keys(s, &mut p);
            p.section();
            p.named_slider("t", &mut s.t, 0.0..=1.0, Unit::Fraction);
            if p.play_button(s.playing) {
                s.playing = !s.playing;
                s.last_time = None;
            }
        }
    }
    p.section();
    key_from_text(s, &mut p);
}

/// Which half of the lesson: choosing one starts it afresh.
fn part(s: &mut Euler, p: &mut Panel<'_>) {
    let mut part = s.part;
    let options = vec![(Part::Same, "Same image of +x".into()), (Part::Paths, "Two interpolations".into())];
    if p.choice(&mut part, options) {
        *s = Euler::for_part(part);
    }
}

/// Both triples, each with where it sends +x, and whether the two images agree.
fn same_image_keys(s: &mut Euler, p: &mut Panel<'_>) {
    for (i, name) in ["Left", "Right"].iter().enumerate() {
        p.title(name);
        p.euler_angles(s.seq, &mut s.keys[i]);
        let img = s.quat(s.keys[i]) * DVec3::X;
        p.mono(format!("+x goes to ({}, {}, {})", fmt_num(img.x, 4), fmt_num(img.y, 4), fmt_num(img.z, 4)));
    }
    let (qa, qb) = (s.quat(s.keys[0]), s.quat(s.keys[1]));
    let apart = fmt_num(math::quat_angle_between(qa, qb).to_degrees(), 2);
    p.space(4.0);
    if (qa * DVec3::X).distance(qb * DVec3::X) < 1e-9 {
        p.text(format!("Same image of +x, yet {apart}° apart as rotations: the other axes land in different places."));
    } else {
        p.text(format!("These send +x to different points ({apart}° apart as rotations)."));
    }
}

/// The left rotation's two triples, or at gimbal lock a few of its whole family.
fn every_triple(s: &Euler, p: &mut Panel<'_>) {
    p.title("Every triple for the left rotation");
    let qa = s.quat(s.keys[0]);
    match math::euler_second_solution(s.seq, qa) {
        Some(second) => {
            let principal = math::euler_from_quat_deg(s.seq, qa).angles;
            p.mono(format!("principal: {}", degrees3(principal, 2)));
            p.mono(format!("second:    {}", degrees3(math::to_degrees3(second), 2)));
            p.note("(plus multiples of 360° on any angle)");
        }
        None => {
            p.warning("At gimbal lock: a whole family of triples");
            for first in [-90.0f64, 0.0, 90.0] {
                if let Some(f) = math::euler_lock_family(s.seq, qa, first.to_radians()) {
                    p.mono(degrees3(math::to_degrees3(f), 1));
                }
            }
        }
    }
}

/// The start and the two ends, and how far apart the ends are as rotations.
fn path_keys(s: &mut Euler, p: &mut Panel<'_>) {
    for (i, name) in ["Start", "End, left path", "End, right path"].iter().enumerate() {
        p.title(name);
        p.euler_angles(s.seq, &mut s.keys[i]);
    }
    let apart = math::quat_angle_between(s.path(0, 1.0), s.path(1, 1.0)).to_degrees();
    p.text(format!("The two ends differ by {}° as rotations.", fmt_num(apart, 3)));
}

/// The last key typed as `euler:SEQ:a,b,c` (in the scene's convention), applied on Enter.
fn key_from_text(s: &mut Euler, p: &mut Panel<'_>) {
    p.text("Set a key from text (euler:SEQ:a,b,c), then Enter:");
    if p.text_entry(&mut s.edit_text) {
        s.edit_error = match parse_rotation(s.edit_text.trim()) {
            Ok(r) => match r.euler() {
                Some((seq, a)) if seq == s.seq => {
                    let last = s.keys.len() - 1;
                    s.keys[last] = math::to_degrees3(a);
                    None
                }
                _ => Some(format!("give Euler angles in {} (euler:{}:a,b,c)", s.seq.name(), s.seq.name())),
            },
            Err(e) => Some(e.to_string()),
        };
    }
    if let Some(e) = &s.edit_error {
        p.warning(e);
    }
}
