//! Hostile input at every text entry point: NaN, ±inf, 1e308, −0.0, empty, whitespace, 1 MB
//! strings, non-ASCII and random text, fed to the rotation-spec parser, the URL-hash getters,
//! the CLI (in-process) and the app's state application. Nothing may panic, and nothing
//! non-finite may be accepted as a value: every accepted rotation is a finite unit quaternion.
//! (The fuzz targets in `fuzz/` push the same invariants much further: `bash tests/fuzz.sh`.)

use rotlab::app::harness;
use std::ffi::OsString;
use std::io::Cursor;

use glam::DQuat;
use proptest::prelude::*;
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::math::{OrthoMethod, quat_normalize};
use rotlab::spec::{
    FORMS, HashState, ParseOptions, ParsedRotation, parse_rotation, parse_rotation_list, parse_rotation_with,
};
use rotlab::ui::viewport::Orbit;

// ------------------------------------------------------------------------------- helpers

/// Numbers as text that must never turn into an accepted NaN/inf.
const BAD_NUMBERS: [&str; 22] = [
    "NaN",
    "nan",
    "-nan",
    "+NaN",
    "inf",
    "-inf",
    "+inf",
    "infinity",
    "-Infinity",
    "INF",
    "1e309",
    "-1e309",
    "1e99999",
    "0x10",
    "1_000",
    "١",
    "1,5",
    "--1",
    "1e",
    "e5",
    ".",
    "",
];

/// Specs that may be accepted or rejected (the spec leaves room, or overflow inside the math),
/// but never as a non-finite or non-unit rotation.
const EDGE_SPECS: [&str; 10] = [
    "rotvec:0,0,0",
    "rotvec:1e308,20,30",
    "rotvec:1e200,0,0",
    "rotvec:1e154,1e154,1e154",
    "wxyz:1e308,1e308,1e308,1e308",
    "wxyz:1e-300,0,0,0",
    "xyzw:1e200,0,0,1e200",
    "axis-angle:1e308,1e308,1e308,90",
    "axis-angle:1e-300,0,0,1e308",
    "matrix:1e308,0,0,0,1e308,0,0,0,1e308",
];

/// Numbers that are finite (some extreme): accepted or rejected, never a NaN result.
const EDGE_NUMBERS: [&str; 12] = [
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "-0.0",
    "-0",
    "0",
    "5e-324",
    "1e-320",
    "1e-12",
    "360",
    "-720",
    "1e18",
];

fn assert_unit(r: &ParsedRotation, input: &str) {
    let q = r.quat;
    assert!(q.is_finite(), "{input:?} was accepted as a non-finite quaternion {q:?}");
    let n = q.length();
    assert!((n - 1.0).abs() < 1e-9, "{input:?} was accepted with |q| = {n}");
}

/// Parses with every option set; any accepted rotation must be finite and unit.
fn parse_everywhere(s: &str) {
    if let Ok(r) = parse_rotation(s) {
        assert_unit(&r, s);
    }
    for o in [None, Some(OrthoMethod::Polar), Some(OrthoMethod::GramSchmidtColumns)] {
        let opts = ParseOptions { orthonormalize: o };
        if let Ok(r) = parse_rotation_with(s, &opts) {
            assert_unit(&r, s);
        }
        if let Ok(list) = parse_rotation_list(s, &opts) {
            list.iter().for_each(|r| assert_unit(r, s));
        }
    }
}

/// Every spec form with `n` numeric fields, each field replaced in turn by `x`.
fn specs_with(x: &str) -> Vec<String> {
    let forms: [(&str, usize); 8] = [
        ("wxyz:", 4),
        ("xyzw:", 4),
        ("euler:xyz:", 3),
        ("euler:ZXZ:", 3),
        ("euler-rad:zyx:", 3),
        ("axis-angle:", 4),
        ("rotvec:", 3),
        ("matrix:", 9),
    ];
    let base = |n: usize| -> Vec<&str> {
        match n {
            4 => vec!["1", "0", "0", "1"],
            3 => vec!["10", "20", "30"],
            _ => vec!["1", "0", "0", "0", "1", "0", "0", "0", "1"],
        }
    };
    let mut out = Vec::new();
    for (prefix, n) in forms {
        for i in 0..n {
            let mut f = base(n);
            f[i] = x;
            out.push(format!("{prefix}{}", f.join(",")));
        }
        out.push(format!("{prefix}{}", vec![x; n].join(",")));
    }
    out
}

fn huge(c: &str) -> String {
    c.repeat(1_000_000 / c.len().max(1))
}

/// Text that every entry point gets besides the spec-shaped cases.
fn hostile_strings() -> Vec<String> {
    let mut v: Vec<String> = [
        "",
        " ",
        "\t",
        "\n",
        "\r\n",
        "\u{a0}",
        "\u{2003}",
        "\u{feff}",
        "\0",
        ":",
        "::",
        ",,,",
        ";",
        ";;;",
        "&",
        "=",
        "%",
        "#",
        "wxyz:",
        "wxyz: , , , ",
        "euler:",
        "euler:xyz",
        "euler:xyz:",
        "euler:xxy:1,2,3",
        "euler:xYz:1,2,3",
        "matrix:0,0,0,0,0,0,0,0,0",
        "matrix:-1,0,0,0,-1,0,0,0,-1",
        "matrix:1,0,0,0,1,0,0,0,-1",
        "wxyz:0,0,0,0",
        "axis-angle:0,0,0,90",
        "wxyz:1e-13,0,0,0",
        "ωxyz:1,0,0,0",
        "wxyz:１,0,0,0",
        "euler:xyz:1٫5,0,0",
        "🙃:🙃",
        "wxyz:1,0,0,0\u{0}",
        "\u{202e}wxyz:1,0,0,0",
        "e\u{301}uler:xyz:1,2,3",
        "WXYZ:1,0,0,0",
    ]
    .map(str::to_owned)
    .to_vec();
    v.push(huge("x"));
    v.push(huge(" "));
    v.push(huge("é"));
    v.push(huge("wxyz:1,0,0,0;"));
    v.push(format!("wxyz:{}", huge("1")));
    v.push(format!("euler:xyz:{},0,0", "9".repeat(400)));
    v.push(format!("matrix:{}", huge("0,")));
    v.push(huge("%"));
    v.push(huge("&a=b"));
    v
}

// ------------------------------------------------------------------------------- rotation spec

#[test]
fn bad_numbers_are_errors_in_every_form_and_field() {
    for x in BAD_NUMBERS {
        for s in specs_with(x) {
            let r = parse_rotation(&s);
            assert!(r.is_err(), "{s:?} was accepted: {r:?}");
            let e = r.unwrap_err();
            assert!(!e.part.is_empty() && !e.message.is_empty(), "{s:?}: {e:?}");
            parse_everywhere(&s);
        }
    }
}

#[test]
fn nan_and_inf_are_named_in_the_error() {
    for (x, word) in [("nan", "NaN"), ("NaN", "NaN"), ("-inf", "infinity"), ("inf", "infinity"), ("1e309", "finite")] {
        let e = parse_rotation(&format!("euler:xyz:{x},0,0")).unwrap_err();
        assert!(e.to_string().contains(word), "{x}: {e}");
    }
}

#[test]
fn extreme_finite_numbers_give_unit_rotations_or_errors() {
    for x in EDGE_NUMBERS {
        for s in specs_with(x) {
            parse_everywhere(&s);
        }
    }
    for s in EDGE_SPECS {
        parse_everywhere(s);
    }
    // −0.0 is an ordinary zero.
    let r = parse_rotation("euler:xyz:-0.0,-0,0").unwrap();
    assert_eq!(r.quat, DQuat::IDENTITY);
    let r = parse_rotation("wxyz:-1,-0.0,0,-0").unwrap();
    assert_unit(&r, "wxyz:-1,-0.0,0,-0");
    assert!(r.quat.w > 0.0, "canonical sign: {:?}", r.quat);
}

#[test]
fn empty_whitespace_huge_and_non_ascii_text_is_an_error() {
    for s in hostile_strings() {
        parse_everywhere(&s);
        assert!(parse_rotation(&s).is_err(), "{:?} was accepted", rotlab::spec::excerpt(&s));
    }
    // The error for a 1 MB spec is short (it names the length, not the text).
    let e = parse_rotation(&huge("x")).unwrap_err().to_string();
    assert!(e.len() < 200, "{} bytes of error", e.len());
}

#[test]
fn rotation_lists_take_bad_pieces_and_name_the_key() {
    for s in ["wxyz:1,0,0,0;nan", "wxyz:1,0,0,0;;euler:xyz:inf,0,0", ";;;", "", "   ;  ;"] {
        parse_everywhere(s);
    }
    let e = parse_rotation_list("wxyz:1,0,0,0;euler:xyz:nan,0,0", &ParseOptions::default()).unwrap_err();
    assert!(e.part.starts_with("key 2"), "{e}");
    assert!(parse_rotation_list(&huge("wxyz:1,0,0,0;"), &ParseOptions::default()).is_err());
}

// ------------------------------------------------------------------------------- URL hash

/// Calls every typed getter on every key; accepted numbers are finite and in range.
fn exercise_hash(text: &str) {
    let st = HashState::parse(text);
    let _ = st.scene_name();
    assert!(rotlab::scenes::from_state(&st).0 < rotlab::scenes::REGISTRY.len());
    let keys: Vec<String> = st.keys().map(str::to_owned).collect();
    for k in keys.iter().map(String::as_str).chain(["scene", "rot", "t", "keys", "missing"]) {
        if let Some(Ok(r)) = st.get_rotation(k) {
            assert_unit(&r, text);
        }
        if let Some(Ok(list)) = st.get_rotations(k) {
            list.iter().for_each(|r| assert_unit(r, text));
        }
        for range in [0.0..=1.0, f64::MIN..=f64::MAX] {
            if let Some(Ok(x)) = st.get_f64_in(k, range.clone()) {
                assert!(x.is_finite() && range.contains(&x), "{k}={x} accepted from {text:?}");
            }
        }
        if let Some(Ok(n)) = st.get_usize_in(k, 2..=64) {
            assert!((2..=64).contains(&n));
        }
        let _ = st.get_bool(k).map(|r| r.map_err(|e| e.to_string()));
        let _ = st.get_choice(k, &["stereo", "ortho"]);
        let _ = st.get_euler_seq(k);
        let _ = st.get_method(k);
    }
    let again = HashState::parse(&st.to_hash_string());
    if st.to_hash_string().len() <= rotlab::spec::MAX_HASH_LEN {
        assert_eq!(st.iter().collect::<Vec<_>>(), again.iter().collect::<Vec<_>>(), "{text:?}");
    }
}

#[test]
fn hash_getters_reject_non_finite_numbers() {
    for x in BAD_NUMBERS.iter().chain(["%4E%61%4E", "1e308", "-0.0", "2"].iter()) {
        let st = HashState::parse(&format!("t={x}&n={x}&play={x}"));
        let t = st.get_f64_in("t", 0.0..=1.0).unwrap();
        if let Ok(v) = t {
            assert!(v.is_finite() && (0.0..=1.0).contains(&v), "t={x} accepted as {v}");
        }
        if let Some(Ok(v)) = st.get_f64_in("n", f64::MIN..=f64::MAX) {
            assert!(v.is_finite(), "n={x} accepted as {v}");
        }
    }
    assert!(HashState::parse("t=nan").get_f64_in("t", 0.0..=1.0).unwrap().is_err());
    assert!(HashState::parse("t=-inf").get_f64_in("t", f64::MIN..=f64::MAX).unwrap().is_err());
    assert_eq!(HashState::parse("t=-0.0").get_f64_in("t", 0.0..=1.0).unwrap(), Ok(0.0));
}

#[test]
fn hash_getters_survive_hostile_text() {
    for s in hostile_strings() {
        exercise_hash(&s);
        for key in ["scene", "rot", "keys", "t", "seq", "method", "proj", "cam", "embed", "play", s.as_str()] {
            exercise_hash(&format!("{key}={}", rotlab::spec::percent_encode(&s)));
            exercise_hash(&format!("#{key}={s}"));
        }
    }
    let mut specs: Vec<String> = EDGE_SPECS.map(str::to_owned).to_vec();
    for x in BAD_NUMBERS.iter().chain(EDGE_NUMBERS.iter()) {
        specs.extend(specs_with(x));
    }
    for spec in specs {
        exercise_hash(&format!("rot={spec}&keys={spec};{spec}&cam={spec}"));
    }
}

// ------------------------------------------------------------------------------- CLI

fn cli(args: &[&str], stdin: &[u8]) -> (i32, String, String) {
    let argv: Vec<OsString> = std::iter::once("rotlab").chain(args.iter().copied()).map(OsString::from).collect();
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let code = rotlab::cli::run(argv, &mut Cursor::new(stdin), &mut out, &mut err);
    (code, String::from_utf8_lossy(&out).into_owned(), String::from_utf8_lossy(&err).into_owned())
}

fn assert_usage_error(args: &[&str]) {
    let (code, out, err) = cli(args, b"");
    let shown: Vec<String> = args.iter().map(|a| rotlab::spec::excerpt(a)).collect();
    assert_eq!(code, 2, "{shown:?}: exit {code}; stdout {}; stderr {}", rotlab::spec::excerpt(&out), err);
    assert!(!err.trim().is_empty(), "{shown:?}: exit 2 without a message");
    assert!(err.len() < 20_000, "{shown:?}: {} bytes on stderr", err.len());
    assert!(!out.to_ascii_lowercase().contains("nan"), "{shown:?}: {out}");
}

#[test]
fn cli_bad_specs_exit_2_with_a_message() {
    let mut bad: Vec<String> = hostile_strings();
    for x in BAD_NUMBERS {
        bad.extend(specs_with(x));
    }
    bad.retain(|s| !s.contains('\0')); // an OS argument cannot hold NUL
    for s in &bad {
        let s = s.as_str();
        assert_usage_error(&["convert", s]);
        assert_usage_error(&["convert", "--json", s]);
        assert_usage_error(&["compose", "wxyz:1,0,0,0", s]);
        assert_usage_error(&["compose", "--json", s, "euler:xyz:1,2,3"]);
        assert_usage_error(&["interpolate", "--method", "slerp", "--samples", "3", "wxyz:1,0,0,0", s]);
    }
}

#[test]
fn cli_bad_arguments_exit_2_with_a_message() {
    let k = ["wxyz:1,0,0,0", "axis-angle:0,0,1,90"];
    for args in [
        vec![],
        vec!["bogus"],
        vec!["convert"],
        vec!["convert", "--orthonormalize", "nan", "matrix:1,0,0,0,1,0,0,0,1"],
        vec!["convert", "--bogus", k[0]],
        vec!["compose"],
        vec!["interpolate"],
        vec!["interpolate", "--method", "slerp", k[0], k[1]],
        vec!["interpolate", "--samples", "3", k[0], k[1]],
        vec!["interpolate", "--method", "nan", "--samples", "3", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "0", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "-1", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "nan", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "inf", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "1e308", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "1000001", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "99999999999999999999999", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "", k[0], k[1]],
        vec!["interpolate", "--method", "slerp", "--samples", "3", k[0]],
        vec!["interpolate", "--method", "lerp", "--samples", "3", k[0], k[1], k[0]],
        vec!["interpolate", "--method", "squad", "--samples", "3", k[0]],
        vec!["interpolate", "--method", "euler", "--samples", "3", k[0], k[1]],
        vec!["interpolate", "--method", "euler", "--samples", "3", "euler:xyz:0,0,0", "euler:zyx:0,0,0"],
        vec!["interpolate", "--method", "euler", "--samples", "3", "euler:xyz:0,0,0", "euler:xyz:nan,0,0"],
        vec!["interpolate", "--method", "slerp", "--samples", "3", "wxyz:0,0,0,0", k[1]],
        vec!["render", "scene=slerp"],
        vec!["render", "scene=slerp", "--out", "/nonexistent/x.png", "--size", "0x0"],
        vec!["render", "scene=slerp", "--out", "/nonexistent/x.png", "--size", "nanxnan"],
        vec!["render", "scene=slerp", "--out", "/nonexistent/x.png", "--size", "99999999x1"],
    ] {
        assert_usage_error(&args);
    }
}

#[test]
fn cli_batch_takes_hostile_lines_and_goes_on() {
    let mut input = Vec::new();
    let mut lines = 0;
    for s in hostile_strings().into_iter().chain(BAD_NUMBERS.iter().flat_map(|x| specs_with(x))) {
        // Blank lines and `#` comment lines are skipped by the batch reader (spec).
        if s.contains(['\n', '\r']) || s.trim().is_empty() || s.trim().starts_with('#') {
            continue;
        }
        input.extend_from_slice(s.as_bytes());
        input.push(b'\n');
        lines += 1;
    }
    input.extend_from_slice(b"wxyz:1,0,0,0\n\xff\xfe invalid utf-8\n\n  \r\neuler:xyz:1e308,-0.0,5e-324");
    lines += 3; // wxyz, the invalid UTF-8 line and the euler line (blank lines are skipped)
    let (code, out, err) = cli(&["convert", "-"], &input);
    assert_eq!(code, 1, "a failed line exits 1; stderr {err}");
    let rows: Vec<serde_json::Value> =
        out.lines().map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}"))).collect();
    assert_eq!(rows.len(), lines, "one line out per non-blank line in");
    let mut ok = 0;
    for r in &rows {
        assert!(r.get("input").is_some_and(|v| v.is_string()), "{r}");
        match (r.get("wxyz"), r.get("error")) {
            (Some(q), None) => {
                let q: Vec<f64> = q.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
                let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((n - 1.0).abs() < 1e-9, "{r}");
                ok += 1;
            }
            (None, Some(e)) => assert!(e.as_str().is_some_and(|e| !e.is_empty()), "{r}"),
            _ => panic!("neither wxyz nor error: {r}"),
        }
    }
    assert_eq!(ok, 2, "only wxyz:1,0,0,0 and the 1e308 euler line are valid");
    for spec in EDGE_SPECS {
        let (code, out, _) = cli(&["convert", "-"], format!("{spec}\n").as_bytes());
        assert!(code == 0 || code == 1, "{spec}: exit {code}");
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap_or_else(|e| panic!("{spec}: {e}: {out}"));
        assert!(v.get("wxyz").is_some() != v.get("error").is_some(), "{spec}: {v}");
    }
    let (code, out, _) = cli(&["convert", "-"], b"rotvec:0,0,0\n");
    assert_eq!(code, 0, "the zero rotation vector is the identity: {out}");
}

// ------------------------------------------------------------------------------- the app

fn app(state: &str) -> RotlabApp {
    RotlabApp::with_host(
        &egui::Context::default(),
        Box::new(StaticHost(state.to_owned())),
        Some("test".into()),
        Orbit::Fixed,
    )
}

/// The app's written state: starts with `scene=`, no number in it is NaN or infinite, every
/// rotation in it parses to a unit quaternion, and (when `fixpoint`) it loads back to itself.
fn check_app_state(input: &str, written: &str, fixpoint: bool) {
    let shown = rotlab::spec::excerpt(input);
    assert!(written.starts_with("scene="), "{shown} gave {written}");
    let st = HashState::parse(written);
    for (k, v) in st.iter() {
        for token in v.split([',', ':', ';', ' ']) {
            if let Ok(x) = token.parse::<f64>() {
                assert!(x.is_finite(), "{shown}: the app wrote {k}={v}");
            }
        }
    }
    for key in ["rot", "from", "to", "cam"] {
        if let Some(r) = st.get_rotation(key) {
            let r = r.unwrap_or_else(|e| panic!("{shown}: the app wrote {key} it cannot read: {e}"));
            assert_unit(&r, written);
        }
    }
    if let Some(r) = st.get_rotations("keys") {
        r.unwrap_or_else(|e| panic!("{shown}: the app wrote keys it cannot read: {e}"));
    }
    if let Some(t) = st.get_f64_in("t", 0.0..=1.0) {
        t.unwrap_or_else(|e| panic!("{shown}: the app wrote {e}"));
    }
    if fixpoint {
        let again = app(written).state_string();
        assert!(same_state(written, &again), "{shown}: the written state does not load back:\n{written}\n{again}");
    }
}

/// Two written states name the same view: same keys in order; values equal, or the same
/// rotations (within 1e-5, either sign) or numbers (within 1e-6) after the app re-prints them
/// with 6 significant digits.
fn same_state(a: &str, b: &str) -> bool {
    let (a, b) = (HashState::parse(a), HashState::parse(b));
    let (ka, kb): (Vec<&str>, Vec<&str>) = (a.keys().collect(), b.keys().collect());
    ka == kb
        && a.iter().zip(b.iter()).all(|((_, x), (_, y))| {
            if x == y {
                return true;
            }
            let opts = ParseOptions::default();
            if let (Ok(p), Ok(q)) = (parse_rotation_list(x, &opts), parse_rotation_list(y, &opts))
                && !p.is_empty()
            {
                return p.len() == q.len()
                    && p.iter().zip(&q).all(|(p, q)| rotlab::math::is_same_rotation(p.quat, q.quat, 1e-5));
            }
            matches!((x.parse::<f64>(), y.parse::<f64>()), (Ok(u), Ok(v)) if (u - v).abs() <= 1e-6 * u.abs().max(1.0))
        })
}

#[test]
fn app_state_application_rejects_non_finite_values() {
    let scenes: Vec<&str> = rotlab::scenes::names().collect();
    let mut states = Vec::new();
    for scene in &scenes {
        for spec in EDGE_SPECS {
            states.push(format!("scene={scene}&rot={spec}&from={spec}&to={spec}&keys={spec};{spec}&cam={spec}"));
        }
        for x in BAD_NUMBERS.iter().chain(EDGE_NUMBERS.iter()) {
            states.push(format!("scene={scene}&t={x}&embed={x}&play={x}&seq={x}&method={x}&proj={x}"));
            for spec in specs_with(x).iter().step_by(3) {
                let e = rotlab::spec::percent_encode(spec);
                states.push(format!("scene={scene}&rot={e}&from={e}&to={e}&keys={e};{e}&cam={e}"));
            }
        }
    }
    for s in &states {
        check_app_state(s, &app(s).state_string(), true);
    }
}

#[test]
fn app_survives_hostile_states_and_frames() {
    let ctx = egui::Context::default();
    let mut a = RotlabApp::with_host(&ctx, Box::new(StaticHost(String::new())), Some("test".into()), Orbit::Fixed);
    let mut all = hostile_strings();
    all.extend(FORMS.iter().map(|f| format!("scene=representations&rot={f}:")));
    for (i, s) in all.iter().enumerate() {
        check_app_state(s, &app(s).state_string(), true);
        a.apply_state(s, i as f64);
        check_app_state(s, &a.state_string(), true);
    }
    // A few frames with hostile states applied (no GPU: the 3-D view is replaced by a label).
    let mut headless = RotlabApp::with_host(
        &ctx,
        Box::new(StaticHost("scene=euler&t=nan&play=1&rot=euler:xyz:inf,0,0".into())),
        None,
        Orbit::Fixed,
    );
    for (i, s) in ["", "scene=gimbal&rot=euler:XYZ:1e308,90,-0.0", "scene=slerp&t=-inf&keys=;;;", huge("é").as_str()]
        .iter()
        .enumerate()
    {
        headless.apply_state(s, i as f64);
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(800.0, 600.0))),
            time: Some(i as f64),
            ..Default::default()
        };
        harness::run(&ctx, &mut headless, input);
        check_app_state(s, &headless.state_string(), true);
    }
}

// ------------------------------------------------------------------------------- random text

fn spec_like() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        any::<f64>().prop_map(|x| format!("{x}")),
        any::<f64>().prop_map(|x| format!("{x:e}")),
        (-1e6f64..1e6).prop_map(|x| format!("{x}")),
        prop::sample::select(BAD_NUMBERS.to_vec()).prop_map(str::to_owned),
        prop::sample::select(EDGE_NUMBERS.to_vec()).prop_map(str::to_owned),
        "[-+0-9.eE ]{0,12}",
    ];
    let prefix = prop::sample::select(vec![
        "wxyz:",
        "xyzw:",
        "euler:xyz:",
        "euler:ZYZ:",
        "euler-rad:yxz:",
        "axis-angle:",
        "rotvec:",
        "matrix:",
        "euler:",
        "",
        "wxyz",
    ]);
    (prefix, prop::collection::vec(number, 0..11), prop::sample::select(vec![",", ", ", " , ", ";", ":"]))
        .prop_map(|(p, n, sep)| format!("{p}{}", n.join(sep)))
}

proptest! {
    // No failure-persistence files: a failing case is printed (shrunk) in the test output.
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_text_never_panics_the_parser(s in any::<String>()) {
        parse_everywhere(&s);
        exercise_hash(&s);
    }

    #[test]
    fn random_spec_shaped_text_gives_unit_rotations_or_errors(s in spec_like()) {
        parse_everywhere(&s);
        exercise_hash(&format!("rot={s}&keys={s};{s}&t={s}"));
    }

    #[test]
    fn random_bytes_through_the_batch_cli(data in prop::collection::vec(any::<u8>(), 0..512), s in spec_like()) {
        let mut input = data;
        input.push(b'\n');
        input.extend_from_slice(s.as_bytes());
        let (code, out, _) = cli(&["convert", "-"], &input);
        prop_assert!(code == 0 || code == 1);
        for l in out.lines() {
            let v: serde_json::Value = serde_json::from_str(l).map_err(|e| TestCaseError::fail(format!("{e}: {l}")))?;
            prop_assert!(v.get("input").is_some() && (v.get("wxyz").is_some() != v.get("error").is_some()), "{}", l);
        }
    }

    #[test]
    fn random_args_to_the_cli_exit_0_or_2(s in spec_like(), t in any::<String>()) {
        let (s, t) = (s.as_str(), t.as_str());
        for args in [vec!["convert", s], vec!["compose", s, t], vec!["interpolate", "--method", "squad", "--samples", "4", s, t]] {
            if args.iter().any(|a| a.contains('\0')) {
                continue;
            }
            let (code, out, err) = cli(&args, b"");
            prop_assert!(code == 0 || code == 2, "exit {}", code);
            prop_assert!(code == 0 || !err.trim().is_empty());
            prop_assert!(!out.to_ascii_lowercase().contains("nan"), "{}", out);
        }
    }

    #[test]
    fn random_states_apply_to_the_app(s in spec_like(), t in any::<String>(), scene in prop::sample::select(vec!["representations", "euler", "gimbal", "slerp", "bogus"])) {
        let e = rotlab::spec::percent_encode(&s);
        for state in [format!("scene={scene}&rot={e}&keys={e};{e}&t={e}&cam={e}"), t.clone()] {
            check_app_state(&state, &app(&state).state_string(), false);
        }
    }
}

// ------------------------------------------------------------------------------- numerical soak

/// 10⁶ composed small rotations, renormalized after each product, stay unit to 1e-12; about
/// one axis they also match the closed form (the angles add up).
#[test]
fn a_million_composed_small_rotations_stay_unit() {
    const N: u32 = 1_000_000;
    let axis = glam::DVec3::new(1.0, 2.0, 3.0).normalize();
    let step_angle = 1e-3_f64;
    let step = DQuat::from_axis_angle(axis, step_angle);
    // Two non-commuting factors, so the product wanders over S³ instead of one great circle.
    let wobble = DQuat::from_axis_angle(glam::DVec3::Z, 7e-4);
    let (mut q, mut p) = (DQuat::IDENTITY, DQuat::IDENTITY);
    let (mut worst_q, mut worst_p): (f64, f64) = (0.0, 0.0);
    for _ in 0..N {
        q = quat_normalize(step * q).expect("stays non-zero");
        p = quat_normalize(wobble * (step * p)).expect("stays non-zero");
        assert!(q.is_finite() && p.is_finite());
        worst_q = worst_q.max((q.length() - 1.0).abs());
        worst_p = worst_p.max((p.length() - 1.0).abs());
    }
    assert!(worst_q < 1e-12 && worst_p < 1e-12, "|q| drifted by {worst_q:e}, {worst_p:e}");
    let expected = DQuat::from_axis_angle(axis, step_angle * f64::from(N));
    let off = 2.0 * (expected.conjugate() * q).w.abs().min(1.0).acos();
    assert!(off < 1e-6, "10⁶ steps drifted {off:e} rad from the closed form");
}
