//! The axis-angle scene's unit tests: Rodrigues' pieces against the math core, the steps, the
//! concatenation against the quaternion product, the state.

use super::concat::concat;
use super::*;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;
use glam::DQuat;

fn scene(state: &str) -> AxisAngle {
    crate::scenes::testing::scene(state)
}

#[test]
fn drawn_result_is_the_math_cores_rodrigues() {
    for st in [
        "",
        "rot=axis-angle:1,2,3,-75&r=0.8,0.3,0.5",
        "rot=euler:xyz:10,20,30&r=-1,2,0.5",
        "rot=axis-angle:0,1,0,30&r=0,2,0",
    ] {
        let s = scene(st);
        let drawn = s.drawn();
        let result = drawn.iter().find(|d| d.role == Role::Result).expect("step 4 draws the result");
        let expect = math::rotate_rodrigues(s.r, s.axis, s.theta_deg.to_radians()).expect("axis");
        assert!((result.to - expect).length() < 1e-12, "{st}");
        let by_matrix = math::matrix_from_axis_angle(s.axis, s.theta_deg.to_radians()).expect("axis") * s.r;
        assert!((result.to - by_matrix).length() < 1e-12, "{st}");
        let q = math::quat_from_axis_angle(s.axis, s.theta_deg.to_radians()).expect("axis");
        assert!((result.to - math::quat_rotate_vector(q, s.r)).length() < 1e-12, "{st}");
        // The pieces drawn are the slide's: r_par along n, r_perp ⟂ n, v = n × r ⟂ both.
        let p = s.pieces().expect("pieces");
        let get = |role| drawn.iter().find(|d| d.role == role).map(|d| d.to - d.from).expect("drawn");
        assert!((get(Role::RPar) - p.n.dot(s.r) * p.n).length() < 1e-12);
        assert!((get(Role::RPar) + get(Role::RPerp) - s.r).length() < 1e-12);
        assert!(get(Role::RPerp).dot(p.n).abs() < 1e-12);
        assert!((get(Role::V) - p.n.cross(get(Role::RPerp))).length() < 1e-12, "v = n × r_perp");
        assert!((get(Role::V) - p.n.cross(s.r)).length() < 1e-12, "= n × r");
        assert!((get(Role::V).length() - get(Role::RPerp).length()).abs() < 1e-12);
        assert!(result.to.is_finite());
    }
}

#[test]
fn steps_add_pieces_one_by_one() {
    let counts: Vec<usize> = (1..=4).map(|k| scene(&format!("step={k}")).drawn().len()).collect();
    assert_eq!(counts, vec![3, 4, 5, 8]);
    assert!(scene("step=3").drawn().iter().all(|d| d.role != Role::Result));
}

#[test]
fn r_along_the_axis_does_not_move_and_draws_nothing_degenerate() {
    let s = scene("rot=axis-angle:0,2,0,77&r=0,1.5,0");
    for d in s.drawn() {
        assert!(d.from.is_finite() && d.to.is_finite());
    }
    let res = s.drawn().iter().find(|d| d.role == Role::Result).map(|d| d.to).expect("result");
    assert!((res - s.r).length() < 1e-12);
}

#[test]
fn concatenation_is_the_quaternion_product_and_the_naive_sum_is_off() {
    let s = scene("part=concat");
    let (truth, naive) = concat(&s.keys).expect("keys");
    // Rx(90°) then Ry(90°): 120° about (1, 1, −1)/√3.
    let q = math::quat_compose(
        DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2),
        DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2),
    );
    assert!(math::is_same_rotation(truth, q, 1e-12));
    let aa = math::axis_angle_from_quat(truth);
    assert!((aa.angle.to_degrees() - 120.0).abs() < 1e-9);
    assert!((aa.axis - DVec3::new(1.0, 1.0, -1.0).normalize()).length() < 1e-9);
    // The matrix product agrees.
    let m = math::matrix_from_quat(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2))
        * math::matrix_from_quat(DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2));
    assert!(math::frobenius_norm(m - math::matrix_from_quat(truth)) < 1e-12);
    let off = math::quat_angle_between(truth, naive).to_degrees();
    assert!(off > 30.0, "{off}");
    let lines = s.concat_lines(truth, naive, false);
    assert!(lines[3].text.contains(&format!("{}° from the truth", fmt_num(off, 1))), "{:?}", lines[3]);
    // Same axis: adding does work.
    let same = scene("part=concat&keys=axis-angle:0,0,1,30;axis-angle:0,0,2,50");
    let (t, n) = concat(&same.keys).expect("keys");
    assert!(math::quat_angle_between(t, n) < 1e-12);
}

#[test]
fn state_round_trips() {
    for st in [
        "part=rodrigues&rot=axis-angle:1,2,3,-75&r=0.8,0.3,0.5&step=2",
        "rot=wxyz:0.9,0.1,0.3,0.2",
        "part=concat&keys=axis-angle:1,0,0,45;euler:xyz:0,0,60",
    ] {
        let a = scene(st);
        let mut h = HashState::new();
        a.write_state(&mut h);
        let b = scene(&h.to_hash_string());
        let mut h2 = HashState::new();
        b.write_state(&mut h2);
        assert_eq!(h.to_hash_string(), h2.to_hash_string(), "{st}");
    }
    let s = scene("rot=axis-angle:1,2,3,-75");
    assert_eq!((s.axis, s.theta_deg), (DVec3::new(1.0, 2.0, 3.0), -75.0), "axis-angle kept as written");
}

#[test]
fn bad_values_fall_back_with_notes() {
    let mut s = AxisAngle::default();
    let mut notes = Vec::new();
    s.read_state(
        &HashState::parse("part=x&rot=axis-angle:0,0,0,30&r=0,0,0&step=5&keys=axis-angle:1,0,0,10&play=yes"),
        &mut notes,
    );
    assert_eq!(notes.len(), 6, "{notes:?}");
    assert_eq!((s.axis, s.theta_deg, s.r, s.step), (DEFAULT_AXIS, DEFAULT_THETA_DEG, DEFAULT_R, DEFAULT_STEP));
    for bad in ["r=1,nan,0", "r=1,2", "r=inf,0,0", "r=1e9,0,0", "r=a,b,c", "step=0", "keys=foo;bar"] {
        notes.clear();
        s.read_state(&HashState::parse(bad), &mut notes);
        assert_eq!(notes.len(), 1, "{bad}: {notes:?}");
    }
    assert!(!scene("").is_animating());
    assert!(scene("play=1").is_animating());
}

#[test]
fn an_open_question_keeps_the_composition_out_of_the_readout() {
    let p = crate::exercise::problem("aa-compose", 3).expect("known");
    let mut s = scene(p.link.split("scene=axis-angle&").nth(1).unwrap_or_default());
    let (truth, naive) = concat(&s.keys).expect("keys");
    let angle = fmt_num(math::axis_angle_from_quat(truth).angle.to_degrees(), 1);
    let shown = |s: &AxisAngle| s.concat_lines(truth, naive, false).iter().map(|l| l.text.clone()).collect::<Vec<_>>();
    assert!(shown(&s).iter().any(|l| l.contains(&format!("{angle}° about"))), "{:?}", shown(&s));
    s.hide_answers(true);
    let hidden = shown(&s);
    assert!(!hidden.iter().any(|l| l.contains(&format!("{angle}° about")) || l.contains("truth")), "{hidden:?}");
    assert!(hidden.len() >= 2, "the keys stay: {hidden:?}");
}
