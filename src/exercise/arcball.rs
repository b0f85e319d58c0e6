//! Exercises of the `arcball` scene: matching a ghost; what a drag does.

use glam::DVec2;

use super::rng::Rng;
use super::text;
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target};
use crate::math::{axis_angle_from_quat, quat_from_arcball_drag, sphere_point_from_screen_arcball};
use crate::spec::rotation::{format_axis_angle_spec, format_quat_spec};

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&GHOST, &DRAG];

pub(super) static GHOST: Exercise = Exercise {
    id: "arcball-ghost",
    scene: "arcball",
    kind: Kind::Make,
    answer: AnswerKind::State,
    slide: "Quaternion Code (camera control: gltb.c)",
    title: "Drag until the object matches the ghost",
    setup: ghost,
};

fn ghost(rng: &mut Rng, _seed: u64) -> Setup {
    let (axis, deg, q) = rng.axis_angle(40.0, 140.0);
    Setup {
        question: format!(
            "Drag the arcball (left view) until the object matches the translucent ghost, which is turned {} from \
             the start. Within 3°.",
            text::about(axis, deg)
        ),
        // The ghost is drawn in the views: the words alone give no picture to match.
        keys: vec![("rot", "wxyz:1,0,0,0".to_owned()), ("axis", "none".to_owned()), ("ghost", format_quat_spec(q))],
        reveal: vec![("rot", format_quat_spec(q))],
        target: Target::StateRotation { scene: "arcball", key: "rot", q, tol_deg: 3.0 },
        hints: [
            "An arcball drag turns the object by twice the arc you drag on the ball, about the axis p0 × p1."
                .to_owned(),
            format!(
                "Drag across the ball perpendicular to {}, about {} of the ball's radius (half the angle, {}); \
                 constrain to an axis if the ghost's axis is one.",
                text::vec3(axis),
                text::round((deg / 2.0).to_radians().sin(), 2),
                text::deg(deg / 2.0)
            ),
        ],
        why: format!(
            "The ghost is {} = {}. Arcball's rotation depends only on where the drag starts and ends (q = p1 p0*), \
             so any drag that lands there is correct, and a closed loop brings the object home.",
            format_axis_angle_spec(q),
            format_quat_spec(q)
        ),
    }
}

pub(super) static DRAG: Exercise = Exercise {
    id: "arcball-drag",
    scene: "arcball",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "Quaternion Code (camera control: gltb.c)",
    title: "What does an arcball drag do?",
    setup: drag,
};

fn drag(rng: &mut Rng, _seed: u64) -> Setup {
    let coords = [-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6];
    let (p0, p1) = loop {
        let p0 = DVec2::new(rng.pick(&coords), rng.pick(&coords));
        let p1 = DVec2::new(rng.pick(&coords), rng.pick(&coords));
        if p0.distance(p1) > 0.3 && p0.length() < 0.95 && p1.length() < 0.95 {
            break (p0, p1);
        }
    };
    let q = quat_from_arcball_drag(p0, p1);
    let (a, b) = (sphere_point_from_screen_arcball(p0), sphere_point_from_screen_arcball(p1));
    let aa = axis_angle_from_quat(q);
    Setup {
        question: format!(
            "An arcball of radius 1 centred on the screen (x right, y up, z towards you). The pointer drags from \
             ({}, {}) to ({}, {}). Which rotation does the object get? Any spec form.",
            text::num(p0.x),
            text::num(p0.y),
            text::num(p1.x),
            text::num(p1.y)
        ),
        keys: vec![("rot", "wxyz:1,0,0,0".to_owned()), ("axis", "none".to_owned())],
        reveal: vec![("rot", format_quat_spec(q))],
        target: Target::Rotation { q, tol_deg: 0.5, rule: RotRule::Any, traps: Vec::new() },
        hints: [
            "Lift each point onto the ball: z = √(1 − x² − y²).".to_owned(),
            "Shoemake: q = p1 p0* = (p0 · p1, p0 × p1), twice the arc between the lifted points.".to_owned(),
        ],
        why: format!(
            "p0 = {}, p1 = {} on the ball; q = (p0·p1, p0×p1) = {}: {} about {}, twice the {} arc.",
            text::vec3r(a, 4),
            text::vec3r(b, 4),
            format_quat_spec(q),
            text::deg(aa.angle.to_degrees()),
            text::vec3r(aa.axis, 4),
            text::deg(aa.angle.to_degrees() / 2.0)
        ),
    }
}
