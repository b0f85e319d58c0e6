//! The quaternion scene's unit tests: the slide's examples, the half-angle reading, the matrix
//! entries on the card against the math core, the state and the panel.

use super::view::{TRACER, arc};
use super::*;
use crate::math::ProductTerms;
use crate::scenes::Scene;
use crate::scenes::SceneState;
use crate::spec::hash::HashState;
use crate::ui::Theme;
use card::{SYMBOLIC_COLUMN_FORM, eval_symbolic};

fn scene(state: &str) -> Quaternion {
    crate::scenes::testing::scene(state)
}

#[test]
fn slide_example_y_then_z_is_pi_about_x_with_either_sign() {
    let s = scene("preset=y-then-z");
    // The slide: (0, (0, 1, 0)) times (0, (0, 0, 1)) = (0, (0,1,0) × (0,0,1)) = (0, (1, 0, 0)).
    let t = ProductTerms::new(s.q1, s.q2);
    assert_eq!(t.w1v2, DVec3::ZERO);
    assert_eq!(t.w2v1, DVec3::ZERO);
    assert_eq!(t.cross, DVec3::X);
    assert_eq!(t.scalar(), 0.0);
    assert_eq!(s.slide_product(), DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
    // Apply Ry(π), then Rz(π): the spec's q2 * q1 = −(slide's product).
    assert_eq!(s.applied(), DQuat::from_xyzw(-1.0, 0.0, 0.0, 0.0));
    assert_eq!(order_relation(s.slide_product(), s.applied()), Order::Negated);
    // Both are π about x, the same matrix: Rz(π) Ry(π) = Rx(π).
    let expect =
        math::matrix_from_elementary(2, std::f64::consts::PI) * math::matrix_from_elementary(1, std::f64::consts::PI);
    for q in [s.slide_product(), s.applied()] {
        let m = math::matrix_from_quat(q);
        let rx = math::matrix_from_elementary(0, std::f64::consts::PI);
        assert!(m.abs_diff_eq(expect, 1e-12) && m.abs_diff_eq(rx, 1e-12), "{m:?}");
    }
    // The views: q and −q read as 180° about −x and about +x, ending at the same point.
    let (h, hn) = (half_angle(s.applied()), half_angle(-s.applied()));
    assert!((h.theta - std::f64::consts::PI).abs() < 1e-12 && (hn.theta - std::f64::consts::PI).abs() < 1e-12);
    assert!((h.axis + DVec3::X).length() < 1e-12 && (hn.axis - DVec3::X).length() < 1e-12);
    let (a, b) = (arc(h, TRACER), arc(hn, TRACER));
    let (ea, eb) = (a.last().copied().unwrap_or(DVec3::NAN), b.last().copied().unwrap_or(DVec3::NAN));
    assert!((ea - eb).length() < 1e-9 && (ea - s.applied() * TRACER).length() < 1e-9);
}

#[test]
fn single_rolls_are_cos_half_pi_sin_half_pi_axis() {
    for (p, i) in [(Preset::XRoll, 0), (Preset::YRoll, 1), (Preset::ZRoll, 2)] {
        let (q1, q2) = p.keys();
        assert_eq!(q2, DQuat::IDENTITY);
        let h = half_angle(q1);
        assert!((h.theta - std::f64::consts::PI).abs() < 1e-15);
        assert_eq!(h.axis, DVec3::AXES[i]);
        assert!(math::is_same_rotation(q1, math::quat_from_elementary(i, std::f64::consts::PI), 1e-15));
    }
    // Twice 180° about x is 360°: the product is −1, the identity rotation.
    let s = scene("preset=x-twice");
    assert_eq!(s.applied(), DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0));
    assert!(math::is_same_rotation(s.applied(), DQuat::IDENTITY, 0.0));
    assert!((half_angle(s.applied()).theta - std::f64::consts::TAU).abs() < 1e-15);
}

#[test]
fn a_further_full_turn_negates_q() {
    for q in crate::math::testing::random_unit_quats(32) {
        let h = half_angle(q);
        let back = DQuat::from_axis_angle(h.axis, h.theta);
        assert!(math::quat_norm(back - q) < 1e-12, "the half-angle reading gives q back, sign included");
        let turned = DQuat::from_axis_angle(h.axis, h.theta + std::f64::consts::TAU);
        assert!(math::quat_norm(turned + q) < 1e-12, "θ + 360° gives −q");
        let hn = half_angle(-q);
        assert!((h.theta + hn.theta - std::f64::consts::TAU).abs() < 1e-12);
    }
}

#[test]
fn row_vector_matrix_is_the_transpose_and_matches_the_slides_entries() {
    for q in crate::math::testing::random_unit_quats(32) {
        let col = math::matrix_from_quat(q);
        let row = math::matrix_from_quat_row_vector(q);
        assert!((row - col.transpose()).to_cols_array().iter().all(|x| x.abs() < 1e-15));
        let (c, r) = (math::to_rows(col), math::to_rows(row));
        for i in 0..3 {
            for j in 0..3 {
                let label = SYMBOLIC_COLUMN_FORM[i][j];
                assert!((eval_symbolic(label, q) - c[i][j]).abs() < 1e-12, "{label} at [{i}][{j}]");
                assert!((eval_symbolic(label, q) - r[j][i]).abs() < 1e-12, "{label} transposed");
            }
        }
        // The slide's first row, row-vector form: [1−2y²−2z², 2xy+2wz, 2xz−2wy].
        let (x, y, z, w) = (q.x, q.y, q.z, q.w);
        let slide = [1.0 - 2.0 * y * y - 2.0 * z * z, 2.0 * x * y + 2.0 * w * z, 2.0 * x * z - 2.0 * w * y];
        for j in 0..3 {
            assert!((slide[j] - r[0][j]).abs() < 1e-12);
        }
    }
    // The evaluator reads what it is given (so the checks above could fail).
    let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9);
    assert!((eval_symbolic("1−2y²−2z²", q) - (1.0 - 0.08 - 0.18)).abs() < 1e-15);
    assert!((eval_symbolic("2xy−2wz", q) - (0.04 - 0.54)).abs() < 1e-15);
    assert!(eval_symbolic("2xq", q).is_nan());
}

#[test]
fn state_round_trips_with_the_sign_kept() {
    let s = scene("from=wxyz:-0.5,0.5,-0.5,0.5&to=axis-angle:1,1,0,75&part=matrix");
    assert!(s.q1.w < 0.0, "a typed wxyz keeps its sign");
    assert_eq!(s.preset, Some(DEFAULT_PRESET));
    assert_eq!(s.current_preset(), None);
    let mut h = HashState::new();
    s.write_state(&mut h);
    assert_eq!(h.get("preset"), None);
    let s2 = scene(&h.to_hash_string());
    assert!(math::quat_norm(s.q1 - s2.q1) < 1e-6 && math::quat_norm(s.q2 - s2.q2) < 1e-6);
    assert_eq!(s2.part, Part::Matrix);
    // A preset writes itself and reads back.
    let p = scene("preset=z-then-y");
    let mut h = HashState::new();
    p.write_state(&mut h);
    assert_eq!(h.get("preset"), Some("z-then-y"));
    let p2 = scene(&h.to_hash_string());
    assert_eq!((p2.q1, p2.q2, p2.current_preset()), (p.q1, p.q2, Some(Preset::ZThenY)));
    // keys= sets both.
    let k = scene("keys=wxyz:0,0,0,1;wxyz:0,1,0,0");
    assert_eq!(k.applied(), (DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0) * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)));
}

#[test]
fn bad_values_fall_back_with_notes() {
    let mut s = Quaternion::default();
    let mut notes = Vec::new();
    s.read_state(
        &HashState::parse("preset=w-roll&from=wxyz:0,0,0,0&to=euler:xyz:nan,0,0&part=bogus&keys=wxyz:1,0,0,0"),
        &mut notes,
    );
    assert_eq!(notes.len(), 5, "{notes:?}");
    let d = Quaternion::default();
    assert_eq!((s.q1, s.q2, s.part), (d.q1, d.q2, d.part));
    // A non-unit quaternion is normalized, with a note, and the card says so.
    let mut notes = Vec::new();
    s.read_state(&HashState::parse("from=wxyz:2,0,0,0&part=angle"), &mut notes);
    assert_eq!(notes.len(), 1, "{notes:?}");
    assert_eq!(s.q1, DQuat::IDENTITY);
    assert!((s.typed_norm1 - 2.0).abs() < 1e-12);
    let text: Vec<String> = s.card_lines(false, &Theme { dark: false }).into_iter().map(|l| l.text).collect();
    assert!(text.iter().any(|t| t.contains("normalized")), "{text:?}");
}

#[test]
fn card_numbers_are_finite_for_every_part_and_preset() {
    for p in Preset::ALL {
        for part in Part::ALL {
            for compact in [false, true] {
                let mut s = Quaternion::default();
                s.apply_preset(p);
                s.part = part;
                for l in s.card_lines(compact, &Theme { dark: true }) {
                    assert!(!l.text.contains('?') && !l.text.contains("NaN"), "{}", l.text);
                }
            }
        }
    }
}

#[test]
fn panel_and_steps_run_for_every_preset_and_part() {
    let ctx = egui::Context::default();
    let mut s = Quaternion::default();
    s.show_step(0);
    assert_eq!(s.current_preset(), Some(Preset::ALL[0]));
    let mut seen = 1;
    for i in 1..s.steps().len() {
        s.show_step(i);
        seen += 1;
        for part in Part::ALL {
            s.part = part;
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| s.panel(ui, &Theme { dark: false }));
            out.textures_delta.clear();
        }
        assert!(!s.describe().is_empty());
    }
    assert_eq!(seen, Preset::ALL.len());
}
