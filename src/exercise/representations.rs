//! Exercises of the `representations` scene: one rotation in every form.

use glam::{DMat3, DVec3};

use super::rng::Rng;
use super::text::{self, round};
use super::{AnswerKind, Exercise, Kind, RotRule, Setup, Target};
use crate::math::{axis_angle_from_quat, matrix_from_quat, quat_from_matrix, to_canonical, to_rows};
use crate::spec::rotation::format_quat_spec;

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&MATRIX_TO_AXIS_ANGLE, &MATCH_AXES];

pub(super) static MATRIX_TO_AXIS_ANGLE: Exercise = Exercise {
    id: "rep-matrix-axis-angle",
    scene: "representations",
    kind: Kind::Compute,
    answer: AnswerKind::Rotation,
    slide: "Representing 3 Rotational DOFs",
    title: "Axis and angle of a matrix",
    setup: matrix_to_axis_angle,
};

fn matrix_to_axis_angle(rng: &mut Rng, _seed: u64) -> Setup {
    let (_, _, q) = rng.axis_angle(30.0, 170.0);
    let m = to_rows(matrix_from_quat(q));
    let rows: Vec<String> =
        m.iter().map(|r| format!("[{}]", r.iter().map(|x| round(*x, 4)).collect::<Vec<_>>().join(", "))).collect();
    let aa = axis_angle_from_quat(q);
    let tr = m[0][0] + m[1][1] + m[2][2];
    let skew = DVec3::new(m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]);
    Setup {
        question: format!(
            "This rotation matrix (rows; column vectors, v' = R v) is {}. Give the same rotation as an axis and \
             an angle (axis-angle:X,Y,Z,DEG); any spec form but matrix: is accepted.",
            rows.join(" ")
        ),
        keys: vec![("seq", "xyz".to_owned())],
        reveal: vec![("rot", format_quat_spec(q))],
        target: Target::Rotation {
            q,
            tol_deg: 0.5,
            rule: RotRule::NotForm("matrix"),
            traps: vec![super::Trap {
                q: q.inverse(),
                message: "that is the inverse, Rᵀ: the axis from (m12 − m21, …) or the rows read as columns turns \
                          the other way"
                    .to_owned(),
            }],
        },
        hints: [
            "The trace gives the angle: tr R = 1 + 2 cos θ. The axis is the vector that R leaves where it is."
                .to_owned(),
            format!(
                "tr R = {}, so cos θ = {}; the axis points along (m21 − m12, m02 − m20, m10 − m01) = {}.",
                round(tr, 4),
                round((tr - 1.0) / 2.0, 4),
                text::vec3r(skew, 4)
            ),
        ],
        why: format!(
            "tr R = {} = 1 + 2 cos θ gives θ = {}; (m21 − m12, m02 − m20, m10 − m01) = 2 sin θ · n = {}, so n = {}. \
             Nine numbers, six constraints (unit, orthogonal rows): three degrees of freedom.",
            round(tr, 4),
            text::deg(aa.angle.to_degrees()),
            text::vec3r(skew, 4),
            text::vec3r(aa.axis, 4)
        ),
    }
}

pub(super) static MATCH_AXES: Exercise = Exercise {
    id: "rep-match-axes",
    scene: "representations",
    kind: Kind::Make,
    answer: AnswerKind::State,
    slide: "Rotation Matrix (rows define orthogonal axes)",
    title: "Point the object's axes",
    setup: match_axes,
};

const AXES: [(DVec3, &str); 6] = [
    (DVec3::X, "+X"),
    (DVec3::NEG_X, "−X"),
    (DVec3::Y, "+Y"),
    (DVec3::NEG_Y, "−Y"),
    (DVec3::Z, "+Z"),
    (DVec3::NEG_Z, "−Z"),
];

fn match_axes(rng: &mut Rng, _seed: u64) -> Setup {
    let (ix, iy) = loop {
        let a = rng.pick(&AXES);
        let b = rng.pick(&AXES);
        if a.0.dot(b.0).abs() < 0.5 && !(a.0 == DVec3::X && b.0 == DVec3::Y) {
            break (a, b);
        }
    };
    let iz = ix.0.cross(iy.0);
    let m = DMat3::from_cols(ix.0, iy.0, iz);
    let q = to_canonical(quat_from_matrix(m));
    let mat = to_rows(m);
    let spec =
        format!("matrix:{}", mat.iter().flat_map(|r| r.iter()).map(|x| round(*x, 0)).collect::<Vec<_>>().join(","));
    Setup {
        question: format!(
            "Set the rotation (type it in any form in the panel) so that the object's x axis points along {} and \
             its y axis along {} (world axes).",
            ix.1, iy.1
        ),
        keys: vec![("seq", "xyz".to_owned()), ("rot", "wxyz:1,0,0,0".to_owned())],
        reveal: vec![("rot", format_quat_spec(q))],
        target: Target::StateRotation { scene: "representations", key: "rot", q, tol_deg: 1.0 },
        hints: [
            "The columns of R are where x, y and z go: R e_x is the first column.".to_owned(),
            format!(
                "The first column is {}, the second {}, and the third must be their cross product {}: type {spec}.",
                text::vec3(ix.0),
                text::vec3(iy.0),
                text::vec3(iz)
            ),
        ],
        why: format!(
            "With column vectors R e_x is R's first column, so R = [x' y' x'×y'] = {spec} (the third column is \
             forced: the rows and columns are orthonormal with det +1), which is {}.",
            format_quat_spec(q)
        ),
    }
}
