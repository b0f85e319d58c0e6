//! Exercises of the `euler` scene: 24 conventions, two triples for one orientation, Euler paths.

use glam::DVec3;

use super::check::other_triple;
use super::rng::Rng;
use super::text::{self, round};
use super::{AnswerKind, Exercise, Kind, Setup, Target};
use crate::math::{EulerSeq, euler_lerp, quat_angle_between, quat_from_elementary, quat_rotate_vector, to_radians3};
use crate::spec::rotation::format_euler_spec;

const AXIS: [&str; 3] = ["x", "y", "z"];

/// This scene's exercises, in the order they are listed (`exercise::all`).
pub(super) static EXERCISES: &[&Exercise] = &[&WHERE_DOES_X_GO, &SECOND_TRIPLE, &PATHS_APART];

pub(super) static WHERE_DOES_X_GO: Exercise = Exercise {
    id: "euler-where",
    scene: "euler",
    kind: Kind::Predict,
    answer: AnswerKind::Vector,
    slide: "Euler Angles (rotations not uniquely defined)",
    title: "Where does the vector go?",
    setup: where_does_x_go,
};

/// The elementary rotations of `seq` with angles `deg`, in the order they act on a vector.
fn acting_order(seq: EulerSeq, deg: [f64; 3]) -> Vec<(usize, f64)> {
    let ax = seq.axes();
    let mut v: Vec<(usize, f64)> = (0..3).map(|i| (ax[i], deg[i])).collect();
    if seq.is_intrinsic() {
        v.reverse();
    }
    v
}

fn keys_same(seq: EulerSeq, a: [f64; 3], b: [f64; 3]) -> Vec<(&'static str, String)> {
    vec![
        ("part", "same".to_owned()),
        ("seq", seq.name().to_owned()),
        ("keys", format!("{};{}", format_euler_spec(seq, a), format_euler_spec(seq, b))),
    ]
}

fn where_does_x_go(rng: &mut Rng, seed: u64) -> Setup {
    let lecture = seed == 0;
    let (seq, a, v) = if lecture {
        (EulerSeq::ALL[4], [90.0, 45.0, 45.0], DVec3::X)
    } else {
        let seq = EulerSeq::ALL[rng.index(24)];
        let nice = [-135.0, -90.0, -60.0, -45.0, -30.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 180.0];
        let mid: Vec<f64> = if seq.is_proper() {
            vec![30.0, 45.0, 60.0, 90.0, 120.0, 135.0]
        } else {
            vec![-60.0, -45.0, -30.0, 30.0, 45.0, 60.0]
        };
        let v = rng.pick(&[DVec3::X, DVec3::Y, DVec3::Z, DVec3::NEG_X, DVec3::NEG_Y, DVec3::NEG_Z]);
        (seq, [rng.pick(&nice), rng.pick(&mid), rng.pick(&nice)], v)
    };
    let order = acting_order(seq, a);
    let mut steps = Vec::new();
    let mut w = v;
    for (axis, d) in &order {
        w = quat_rotate_vector(quat_from_elementary(*axis, d.to_radians()), w);
        steps.push(format!("R{}({}) → {}", AXIS[*axis], text::deg(*d), text::vec3r(w, 4)));
    }
    let formula = {
        let f: Vec<String> = order.iter().rev().map(|(ax, d)| format!("R{}({})", AXIS[*ax], text::deg(*d))).collect();
        f.join(" ")
    };
    let other = if lecture { [45.0, 0.0, -45.0] } else { other_triple(seq, a) };
    let mut why = format!(
        "With {} (column vectors) R = {formula}, so the rotations act on {} in this order: {}.",
        text::seq_words(seq),
        text::vec3(v),
        steps.join(", ")
    );
    if lecture {
        why.push_str(
            " The slide prints (1, 1, 1), which is wrong: a rotation keeps lengths, and (1, 1, 1) has length √3. \
             Both (90, 45, 45) and (45, 0, −45) take +x to (0.5, 0.7071, 0.5), yet they are different rotations.",
        );
    }
    Setup {
        question: format!(
            "Where does {} go under {} ({}, {}, {})? Lowercase = extrinsic (fixed axes), UPPERCASE = intrinsic \
             (moving axes); column vectors. Answer x,y,z before you look.",
            text::vec3(v),
            text::seq_words(seq),
            text::num(a[0]),
            text::num(a[1]),
            text::num(a[2])
        ),
        keys: keys_same(seq, a, other),
        reveal: Vec::new(),
        target: Target::Vector { v: w, tol: 0.01 },
        hints: [
            format!(
                "Apply the three elementary rotations one at a time. {}: {}.",
                seq.name(),
                if seq.is_extrinsic() {
                    "the first letter acts first, about the fixed axis"
                } else {
                    "R = R1 R2 R3, so on a vector the last letter acts first, about the fixed axis"
                }
            ),
            format!("The order on the vector: {formula} read right to left; the first gives {}.", steps[0]),
        ],
        why,
    }
}

pub(super) static SECOND_TRIPLE: Exercise = Exercise {
    id: "euler-second-triple",
    scene: "euler",
    kind: Kind::Make,
    answer: AnswerKind::Rotation,
    slide: "Euler Angles (rotations not uniquely defined)",
    title: "A second Euler triple",
    setup: second_triple,
};

fn second_triple(rng: &mut Rng, _seed: u64) -> Setup {
    let seq = EulerSeq::ALL[rng.index(24)];
    let given = rng.euler_deg(seq, 20.0);
    let other = other_triple(seq, given);
    let rule = if seq.is_proper() { "(a + 180°, −b, c + 180°)" } else { "(a + 180°, 180° − b, c + 180°)" };
    Setup {
        question: format!(
            "The orientation {} ({}, {}, {}) has a second Euler triple in the same sequence. Find it: type \
             euler:{}:A,B,C with angles that are not just these plus multiples of 360°.",
            text::seq_words(seq),
            text::num(given[0]),
            text::num(given[1]),
            text::num(given[2]),
            seq.name()
        ),
        keys: keys_same(seq, given, given),
        reveal: keys_same(seq, given, other).split_off(2),
        target: Target::EulerOther { seq, given, tol_deg: 0.5 },
        hints: [
            "Take the middle angle outside its usual range and make up for it with half-turns of the other two."
                .to_owned(),
            format!(
                "For {} the other solution is {rule}.",
                if seq.is_proper() { "proper Euler" } else { "Tait–Bryan" }
            ),
        ],
        why: format!(
            "{rule} = ({}, {}, {}) is the same rotation: the half-turns about the first and third axes cancel \
             through the middle one. Away from gimbal lock every orientation has exactly these two triples (up to \
             360°); at lock it has infinitely many.",
            text::num(other[0]),
            text::num(other[1]),
            text::num(other[2])
        ),
    }
}

pub(super) static PATHS_APART: Exercise = Exercise {
    id: "euler-paths-apart",
    scene: "euler",
    kind: Kind::Compute,
    answer: AnswerKind::Number,
    slide: "Interpolation (between two Euler angles is not unique)",
    title: "Same ends, different paths",
    setup: paths_apart,
};

fn paths_apart(rng: &mut Rng, seed: u64) -> Setup {
    let (seq, k0, e1, e2, t, gap) = loop {
        let (seq, k0, e1, e2, t) = if seed == 0 {
            (EulerSeq::ALL[0], [0.0; 3], [180.0, 0.0, 0.0], [0.0, 180.0, 180.0], 0.5)
        } else {
            let seq = rng.tait_bryan_seq();
            let e1 = rng.euler_deg(seq, 20.0);
            (seq, rng.euler_deg(seq, 30.0), e1, other_triple(seq, e1), rng.pick(&[0.25, 0.5, 0.75]))
        };
        let qa = euler_lerp(seq, to_radians3(k0), to_radians3(e1), t);
        let qb = euler_lerp(seq, to_radians3(k0), to_radians3(e2), t);
        let gap = quat_angle_between(qa, qb).to_degrees();
        if gap >= 10.0 || seed == 0 {
            break (seq, k0, e1, e2, t, gap);
        }
    };
    let spec = |a: [f64; 3]| format_euler_spec(seq, a);
    Setup {
        question: format!(
            "In {} the triples {} and {} are the same orientation. Interpolate the angles linearly from {} to \
             each of them. At t = {t}, how many degrees apart are the two orientations?",
            seq.name(),
            spec(e1),
            spec(e2),
            spec(k0)
        ),
        keys: vec![
            ("part", "paths".to_owned()),
            ("seq", seq.name().to_owned()),
            ("keys", format!("{};{};{}", spec(k0), spec(e1), spec(e2))),
            ("t", "0".to_owned()),
        ],
        reveal: vec![("t", text::num(t))],
        target: Target::Number { x: gap, tol: 0.5, degrees: true, period: None, traps: Vec::new() },
        hints: [
            "Lerp each angle on its own, build the two rotations at t, and measure the rotation between them."
                .to_owned(),
            "The angle between q_a and q_b is 2 acos |q_a · q_b| (rotlab interpolate --method euler gives both)."
                .to_owned(),
        ],
        why: format!(
            "At t = {t} the angles are {} and {}: rotations {}° apart, though both paths end at the same \
             orientation. Interpolating the angles one by one is not interpolating the rotation (the axes are \
             not independent).",
            round_triple(k0, e1, t),
            round_triple(k0, e2, t),
            round(gap, 2)
        ),
    }
}

fn round_triple(a: [f64; 3], b: [f64; 3], t: f64) -> String {
    let l: Vec<String> = (0..3).map(|i| round(a[i] + (b[i] - a[i]) * t, 2)).collect();
    format!("({})", l.join(", "))
}
