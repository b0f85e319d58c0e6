//! The rotation spec parser and printers: every form, every error path, fuzzing.

#![allow(clippy::needless_range_loop)] // index loops read like the math

use glam::{DQuat, DVec3};
use proptest::prelude::*;
use rotlab::math::*;
use rotlab::spec::*;

fn q_of(s: &str) -> DQuat {
    parse_rotation(s).unwrap_or_else(|e| panic!("{s}: {e}")).quat
}

fn err_of(s: &str) -> String {
    match parse_rotation(s) {
        Ok(p) => panic!("{s} parsed as {p:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn every_form_parses_to_the_same_rotation() {
    let want = quat_from_axis_angle(DVec3::Z, 90f64.to_radians()).unwrap();
    let s = std::f64::consts::FRAC_1_SQRT_2;
    for spec in [
        format!("wxyz:{s},0,0,{s}"),
        format!("xyzw:0,0,{s},{s}"),
        "euler:xyz:0,0,90".to_owned(),
        "euler:ZYX:90,0,0".to_owned(),
        format!("euler-rad:zxz:{},0,0", std::f64::consts::FRAC_PI_2),
        "axis-angle:0,0,5,90".to_owned(),
        format!("rotvec:0,0,{}", std::f64::consts::FRAC_PI_2),
        "matrix:0,-1,0,1,0,0,0,0,1".to_owned(),
        "  euler:xyz: 0, 0, 90  ".to_owned(),
        "wxyz:1,0,0,1".to_owned(),
    ] {
        let p = parse_rotation(&spec).unwrap();
        assert!(is_same_rotation(p.quat, want, 1e-12), "{spec}");
        assert!(is_canonical(p.quat) && is_unit_quat(p.quat, 1e-15));
    }
}

#[test]
fn original_form_is_kept() {
    let p = parse_rotation("euler:zxy:90,45,45").unwrap();
    let (seq, a) = p.euler().unwrap();
    assert_eq!(seq.name(), "zxy");
    assert!((a[0] - 90f64.to_radians()).abs() < 1e-15);
    assert_eq!(p.to_spec_string(), "euler:zxy:90,45,45");
    let p = parse_rotation("xyzw:0, 0, 0, -2").unwrap();
    assert_eq!(p.form, SpecForm::Quat { order: QuatOrder::Xyzw, raw: [-2.0, 0.0, 0.0, 0.0] });
    assert_eq!(p.quat, DQuat::IDENTITY);
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert!(p.warnings[0].contains("norm 2"));
    assert_eq!(p.to_spec_string(), "xyzw:0,0,0,-2");
    assert_eq!(parse_rotation("euler-rad:ZXZ:1,2,3").unwrap().to_spec_string(), "euler-rad:ZXZ:1,2,3");
    assert_eq!(parse_rotation("matrix:1,0,0,0,1,0,0,0,1").unwrap().to_spec_string(), "matrix:1,0,0,0,1,0,0,0,1");
    assert_eq!(parse_rotation("axis-angle:0,0,2,30").unwrap().to_spec_string(), "axis-angle:0,0,2,30");
    assert_eq!(parse_rotation("rotvec:0.5,0,0").unwrap().to_spec_string(), "rotvec:0.5,0,0");
}

#[test]
fn errors_name_the_offending_part() {
    let cases: &[(&str, &[&str])] = &[
        ("", &["empty"]),
        ("   ", &["empty"]),
        ("euler", &["missing ':'"]),
        ("quat:1,0,0,0", &["form \"quat\"", "unknown"]),
        ("WXYZ:1,0,0,0", &["form \"WXYZ\"", "unknown"]),
        ("wxyz:1,0,0", &["wxyz", "expected 4", "got 3"]),
        ("wxyz:1,0,0,0,0", &["got 5"]),
        ("wxyz:", &["got 0"]),
        ("wxyz:1,,0,0", &["wxyz field 2 of 4", "empty"]),
        ("wxyz:1,0,0,NaN", &["field 4 of 4", "\"NaN\"", "NaN"]),
        ("wxyz:inf,0,0,0", &["field 1 of 4", "infinity"]),
        ("wxyz:-Infinity,0,0,0", &["infinity"]),
        ("wxyz:1e400,0,0,0", &["\"1e400\"", "not finite"]),
        ("wxyz:0x1,0,0,0", &["\"0x1\"", "not a decimal"]),
        ("wxyz:1.2.3,0,0,0", &["\"1.2.3\"", "not a decimal"]),
        ("wxyz:0,0,0,0", &["zero quaternion"]),
        ("xyzw:1e-13,0,0,0", &["zero quaternion"]),
        ("euler:xyz", &["expected euler:SEQ:A,B,C"]),
        ("euler:xxy:1,2,3", &["euler sequence \"xxy\"", "equal neighbouring"]),
        ("euler:xYz:1,2,3", &["euler sequence \"xYz\"", "mixed case"]),
        ("euler:abc:1,2,3", &["not one of x, y, z"]),
        ("euler:xyzx:1,2,3", &["expected 3 axis letters"]),
        ("euler:xyz:1,2", &["euler angles", "expected 3", "got 2"]),
        ("euler:xyz:1,2,z", &["euler angles field 3 of 3", "\"z\""]),
        ("euler-rad:xyz:1,2,nan", &["euler-rad angles field 3", "NaN"]),
        ("axis-angle:0,0,0,90", &["axis-angle axis", "zero axis"]),
        ("axis-angle:0,0,1", &["axis-angle", "expected 4"]),
        ("axis-angle:0,0,1,inf", &["field 4 of 4", "infinity"]),
        ("rotvec:1,2", &["rotvec", "expected 3"]),
        ("matrix:1,0,0,0,1,0,0,0,2", &["matrix", "not a rotation", "‖MᵀM − I‖ = 3", "det = 2"]),
        ("matrix:1,0,0,0,1,0,0,0,-1", &["not a rotation", "‖MᵀM − I‖ = 0", "det = -1"]),
        ("matrix:1,0,0,0,1,0,0,0", &["expected 9", "got 8"]),
    ];
    for (spec, needles) in cases {
        let e = err_of(spec);
        for n in *needles {
            assert!(e.contains(n), "{spec:?}: {e:?} lacks {n:?}");
        }
    }
    // Huge input: rejected quickly with its length.
    let huge = format!("wxyz:{}", "1".repeat(100_000));
    assert!(err_of(&huge).contains("too long"));
    let huge = format!("euler:xyz:{}", "1,".repeat(10));
    assert!(err_of(&huge).contains("expected 3"));
}

#[test]
fn matrix_orthonormalize_option() {
    let m = "matrix:1,0.01,0,0,1,0,0,0,1";
    assert!(parse_rotation(m).is_err());
    for method in [OrthoMethod::Polar, OrthoMethod::GramSchmidtColumns] {
        let opts = ParseOptions { orthonormalize: Some(method) };
        let p = parse_rotation_with(m, &opts).unwrap();
        assert!(is_unit_quat(p.quat, 1e-15));
        assert_eq!(p.warnings.len(), 1);
        assert!(p.warnings[0].contains("re-orthonormalized"), "{:?}", p.warnings);
        assert!(p.warnings[0].contains("‖MᵀM − I‖"));
    }
    // Reflections and singular matrices are refused even then.
    let opts = ParseOptions { orthonormalize: Some(OrthoMethod::Polar) };
    let e = parse_rotation_with("matrix:1,0,0,0,1,0,0,0,-1", &opts).unwrap_err();
    assert!(e.to_string().contains("reflection"), "{e}");
    let e = parse_rotation_with("matrix:0,0,0,0,0,0,0,0,0", &opts).unwrap_err();
    assert!(e.to_string().contains("det = 0"), "{e}");
    // Within 1e-6 it is accepted as is.
    assert!(parse_rotation("matrix:1,0,0,0,1,0,0,0,1.0000001").is_ok());
    assert_eq!(ortho_method_from_name("gram-schmidt"), Some(OrthoMethod::GramSchmidtColumns));
    assert_eq!(ortho_method_name(OrthoMethod::Polar), "polar");
}

#[test]
fn unit_quaternions_are_silent_and_others_warn() {
    assert!(parse_rotation("wxyz:1,0,0,0").unwrap().warnings.is_empty());
    assert!(parse_rotation("wxyz:0.5,0.5,0.5,0.5").unwrap().warnings.is_empty());
    let p = parse_rotation("wxyz:-1,0,0,0").unwrap();
    assert_eq!(p.quat, DQuat::IDENTITY);
    assert!(p.warnings.is_empty());
    assert_eq!(parse_rotation("wxyz:0,0,3,4").unwrap().warnings.len(), 1);
}

#[test]
fn number_printer() {
    assert_eq!(format_number(0.0), "0");
    assert_eq!(format_number(-0.0), "0");
    assert_eq!(format_number(1e-17), "0");
    assert_eq!(format_number(-1e-13), "0");
    assert_eq!(format_number(1.0), "1");
    assert_eq!(format_number(-0.5), "-0.5");
    assert_eq!(format_number(0.923_879_532_511_286_7), "0.92388");
    assert_eq!(format_number(0.382_683_432_365_089_8), "0.382683");
    assert_eq!(format_number(90.000_000_000_01), "90");
    assert_eq!(format_number(-179.999_999_999), "-180");
    assert_eq!(format_number(123.456_789), "123.457");
    assert_eq!(format_number(0.000_123_456_78), "0.000123457");
    assert_eq!(format_number(-0.000_004), "-0.000004");
    assert_eq!(format_number(-0.000_000_4), "-4e-7");
    assert_eq!(format_number(3.2e-8), "3.2e-8");
    assert_eq!(format_number(2e20), "2e20");
}

#[test]
fn spec_printers() {
    let q = quat_from_euler_deg(EulerSeq::from_name("XYZ").unwrap(), [90.0, 90.0, 0.0]);
    assert_eq!(format_quat_spec(q), "wxyz:0.5,0.5,0.5,0.5");
    assert_eq!(format_quat_spec(-q), "wxyz:0.5,0.5,0.5,0.5");
    assert_eq!(format_quat_spec(DQuat::from_xyzw(0.0, -1.0, 0.0, 1e-17)), "wxyz:0,0,1,0");
    assert_eq!(format_quat_spec(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), "wxyz:1,0,0,0");
    assert_eq!(format_euler_spec(EulerSeq::from_name("zxy").unwrap(), [90.0, 45.0, -45.0]), "euler:zxy:90,45,-45");
    let z90 = quat_from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(format_axis_angle_spec(z90), "axis-angle:0,0,1,90");
    assert_eq!(format_rotvec_spec(z90), "rotvec:0,0,1.5708");
    assert_eq!(format_matrix_spec(z90), "matrix:0,-1,0,1,0,0,0,0,1");
    // Printed specs parse back to (about) the same rotation.
    for s in [format_quat_spec(q), format_axis_angle_spec(q), format_matrix_spec(z90)] {
        let p = parse_rotation(&s).unwrap();
        assert!(quat_angle_between(p.quat, if s.starts_with("matrix") { z90 } else { q }) < 1e-5);
    }
}

#[test]
fn rotation_lists() {
    let l = parse_rotation_list("wxyz:1,0,0,0;euler:xyz:0,0,90;;", &ParseOptions::default()).unwrap();
    assert_eq!(l.len(), 2);
    let e = parse_rotation_list("wxyz:1,0,0,0;euler:xyz:0,0", &ParseOptions::default()).unwrap_err();
    assert!(e.to_string().starts_with("key 2 euler angles"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn parser_never_panics_on_any_string(s in ".{0,80}") {
        let _ = parse_rotation(&s);
        let _ = parse_rotation_with(&s, &ParseOptions { orthonormalize: Some(OrthoMethod::Polar) });
    }

    #[test]
    fn parser_never_panics_on_near_valid_strings(
        prefix in prop_oneof![Just("wxyz:"), Just("xyzw:"), Just("euler:"), Just("euler-rad:"), Just("axis-angle:"), Just("rotvec:"), Just("matrix:"), Just("")],
        seq in prop_oneof![Just("xyz:"), Just("ZXZ:"), Just("xXy:"), Just(""), Just("xxy:")],
        nums in prop::collection::vec(prop_oneof![
            Just("nan".to_owned()), Just("inf".to_owned()), Just("".to_owned()), Just("1e309".to_owned()),
            Just("-0".to_owned()), Just("1e-320".to_owned()), Just(" 2 ".to_owned()),
            any::<f64>().prop_map(|x| format!("{x}")),
            (-1e3f64..1e3).prop_map(|x| format!("{x}")),
        ], 0..12),
        gs in any::<bool>(),
    ) {
        let s = format!("{prefix}{seq}{}", nums.join(","));
        let opts = ParseOptions { orthonormalize: if gs { Some(OrthoMethod::GramSchmidtColumns) } else { None } };
        if let Ok(p) = parse_rotation_with(&s, &opts) {
            prop_assert!(p.quat.is_finite());
            prop_assert!(is_unit_quat(p.quat, 1e-12), "{s} -> {:?}", p.quat);
            prop_assert!(is_canonical(p.quat));
            // The reprinted spec parses again.
            let again = parse_rotation_with(&p.to_spec_string(), &opts);
            prop_assert!(again.is_ok(), "{s} -> {} -> {:?}", p.to_spec_string(), again);
        }
    }

    #[test]
    fn quat_spec_round_trip(x in -1.0f64..1.0, y in -1.0f64..1.0, z in -1.0f64..1.0, w in -1.0f64..1.0) {
        prop_assume!(x * x + y * y + z * z + w * w > 1e-6);
        let q = DQuat::from_xyzw(x, y, z, w).normalize();
        let back = parse_rotation(&format_quat_spec(q)).unwrap();
        prop_assert!(quat_angle_between(back.quat, q) < 1e-5);
        // Degrees to 6 significant digits: up to 5e-4° per angle.
        let e = euler_from_quat_deg(EulerSeq::from_name("zyx").unwrap(), q);
        let back = parse_rotation(&format_euler_spec(EulerSeq::from_name("zyx").unwrap(), e.angles)).unwrap();
        prop_assert!(quat_angle_between(back.quat, q) < 3e-5);
    }
}

#[test]
fn every_valid_form_of_random_rotations_agrees() {
    let q = quat_from_euler_deg(EulerSeq::from_name("ZXZ").unwrap(), [10.0, 20.0, 30.0]);
    let aa = axis_angle_from_quat(q);
    let rv = rotvec_from_quat(q);
    let m = to_row_major(matrix_from_quat(q));
    let specs = [
        format!("wxyz:{},{},{},{}", q.w, q.x, q.y, q.z),
        format!("xyzw:{},{},{},{}", q.x, q.y, q.z, q.w),
        "euler:ZXZ:10,20,30".to_owned(),
        format!("euler-rad:ZXZ:{},{},{}", 10f64.to_radians(), 20f64.to_radians(), 30f64.to_radians()),
        format!("axis-angle:{},{},{},{}", aa.axis.x, aa.axis.y, aa.axis.z, aa.angle.to_degrees()),
        format!("rotvec:{},{},{}", rv.x, rv.y, rv.z),
        format!("matrix:{}", m.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")),
    ];
    for s in specs {
        assert!(is_same_rotation(q_of(&s), q, 1e-12), "{s}");
    }
}

#[test]
fn huge_finite_components_are_normalized_not_called_zero() {
    for spec in ["wxyz:1e308,1e308,0,0", "xyzw:0,0,-1e300,1e300", "axis-angle:1e200,1e200,0,90", "rotvec:1e155,0,0"] {
        let r = rotlab::spec::rotation::parse_rotation(spec).unwrap_or_else(|e| panic!("{spec}: {e}"));
        assert!(r.quat.is_finite() && (r.quat.length() - 1.0).abs() < 1e-12, "{spec}: {:?}", r.quat);
    }
    let r = rotlab::spec::rotation::parse_rotation("wxyz:1e308,1e308,0,0").expect("parses");
    assert!((r.quat.w - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12 && !r.warnings.is_empty());
}
