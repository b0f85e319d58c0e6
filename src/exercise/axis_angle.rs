//! Exercises of the `axis-angle` scene: Rodrigues' steps; rotation vectors do not add.

use glam::DVec3;

use super::rng::Rng;
use super::text::{self, vec3r};
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target, Trap};
use crate::math::{
    quat_angle_between, quat_compose, quat_from_rotvec, rodrigues_pieces, rotate_rodrigues, rotvec_from_quat,
};
use crate::spec::rotation::format_quat_spec;

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&RODRIGUES, &PERPENDICULAR, &COMPOSE];

pub(super) static RODRIGUES: Exercise = Exercise {
    id: "aa-rodrigues",
    scene: "axis-angle",
    kind: Kind::Compute,
    answer: AnswerKind::Vector,
    slide: "Axis-angle Rotation (Rodrigues)",
    title: "Rodrigues: where does r go?",
    setup: rodrigues,
};

/// An axis, an angle and a vector r not along the axis.
fn draw(rng: &mut Rng) -> (DVec3, f64, DVec3) {
    loop {
        let axis = rng.axis();
        let theta = rng.step(20.0, 340.0, 5.0);
        let r = rng.small_vector();
        if axis.normalize().cross(r.normalize()).length() > 0.3 && (theta - 180.0).abs() > 1.0 {
            return (axis, theta, r);
        }
    }
}

fn keys(axis: DVec3, theta: f64, r: DVec3, step: u8) -> Vec<(&'static str, String)> {
    vec![
        ("part", "rodrigues".to_owned()),
        ("rot", text::axis_angle(axis, theta)),
        ("r", text::csv3(r)),
        ("step", step.to_string()),
    ]
}

fn pieces_text(axis: DVec3, theta: f64, r: DVec3) -> String {
    let Some(p) = rodrigues_pieces(r, axis, theta.to_radians()) else { return String::new() };
    format!(
        "n = {}; r_par = (n·r) n = {}; r_perp = r − r_par = {}; v = n × r = {}; R r = cos θ r_perp + sin θ v + \
         r_par = {}",
        vec3r(axis.normalize(), 4),
        vec3r(p.r_par, 4),
        vec3r(p.r_perp, 4),
        vec3r(p.v, 4),
        vec3r(p.result, 4)
    )
}

fn rodrigues(rng: &mut Rng, _seed: u64) -> Setup {
    let (axis, theta, r) = draw(rng);
    let out = rotate_rodrigues(r, axis, theta.to_radians()).unwrap_or(r);
    Setup {
        question: format!(
            "Rotate r = {} by {} about the axis {} (normalize it first). Where does r go? Answer x,y,z.",
            text::vec3(r),
            text::deg(theta),
            text::vec3(axis)
        ),
        keys: keys(axis, theta, r, 1),
        reveal: vec![("step", "4".to_owned())],
        target: Target::Vector { v: out, tol: 0.01 * r.length().max(1.0) },
        hints: [
            "Split r into the part along n, which stays, and the part across it, which turns by θ.".to_owned(),
            "R r = (cos θ) r + (1 − cos θ) n (n·r) + (sin θ) n × r, with n the unit axis.".to_owned(),
        ],
        why: pieces_text(axis, theta, r),
    }
}

pub(super) static PERPENDICULAR: Exercise = Exercise {
    id: "aa-perp",
    scene: "axis-angle",
    kind: Kind::Compute,
    answer: AnswerKind::Vector,
    slide: "Axis-angle Rotation (steps 1 and 2)",
    title: "The part of r that turns",
    setup: perpendicular,
};

fn perpendicular(rng: &mut Rng, _seed: u64) -> Setup {
    let (axis, theta, r) = draw(rng);
    let n = axis.normalize();
    let perp = r - n * n.dot(r);
    Setup {
        question: format!(
            "Rodrigues' construction for r = {} about the axis {}: step 1 takes r_par = (n·r) n, step 2 r_perp = \
             r − (n·r) n. What is r_perp? Answer x,y,z.",
            text::vec3(r),
            text::vec3(axis)
        ),
        keys: keys(axis, theta, r, 1),
        reveal: vec![("step", "2".to_owned())],
        target: Target::Vector { v: perp, tol: 0.01 * r.length().max(1.0) },
        hints: [
            "n must be the unit axis: divide the axis by its length first.".to_owned(),
            format!("n = {}, n·r = {}.", vec3r(n, 4), text::round(n.dot(r), 4)),
        ],
        why: format!(
            "n = {}, n·r = {}, r_par = {}, r_perp = r − r_par = {}: the part of r that sweeps a circle about n \
             (it is perpendicular to n: n · r_perp = 0).",
            vec3r(n, 4),
            text::round(n.dot(r), 4),
            vec3r(n * n.dot(r), 4),
            vec3r(perp, 4)
        ),
    }
}

pub(super) static COMPOSE: Exercise = Exercise {
    id: "aa-compose",
    scene: "axis-angle",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "Axis-angle Notation (no easy way to concatenate)",
    title: "Compose two axis-angle rotations",
    setup: compose,
};

fn compose(rng: &mut Rng, _seed: u64) -> Setup {
    let (a, b, qa, qb, q, sum) = loop {
        let a = rng.axis_angle(30.0, 150.0);
        let b = rng.axis_angle(30.0, 150.0);
        let q = quat_compose(a.2, b.2);
        let sum = quat_from_rotvec(rotvec_from_quat(a.2) + rotvec_from_quat(b.2)).unwrap_or(q);
        if quat_angle_between(q, sum).to_degrees() > 5.0 {
            break (a, b, a.2, b.2, q, sum);
        }
    };
    Setup {
        question: format!(
            "Rotate by A = {}, then by B = {}. Give the single rotation that does both (any spec form).",
            text::about(a.0, a.1),
            text::about(b.0, b.1)
        ),
        keys: vec![
            ("part", "concat".to_owned()),
            ("keys", format!("{};{}", text::axis_angle(a.0, a.1), text::axis_angle(b.0, b.1))),
        ],
        reveal: Vec::new(),
        target: Target::Rotation {
            q,
            tol_deg: 0.5,
            rule: RotRule::Any,
            traps: vec![Trap {
                q: sum, message: "that is θ_A n_A + θ_B n_B: rotation vectors do not add".to_owned()
            }],
        },
        hints: [
            "There is no simple rule in axis-angle: convert to quaternions and multiply.".to_owned(),
            format!(
                "A then B is q_B * q_A, with q_A = {} and q_B = {} (w, x, y, z).",
                text::quat4(qa),
                text::quat4(qb)
            ),
        ],
        why: format!(
            "q_B * q_A = {}, which is {}. Adding the rotation vectors would give a rotation {} away from it.",
            format_quat_spec(q),
            crate::spec::rotation::format_axis_angle_spec(q),
            super::check::deg_text(quat_angle_between(q, sum).to_degrees())
        ),
    }
}
