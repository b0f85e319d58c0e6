//! The `rotlab` CLI end to end: golden JSON (re-bless with `UPDATE_GOLDEN=1`), key order,
//! human output, and every documented error path with its exit code.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

use serde_json::Value;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rotlab"));
    c.env_remove("ROTLAB_STATE");
    c
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run rotlab")
}

fn run_stdin(args: &[&str], input: &str) -> Output {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn rotlab");
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/cli").join(format!("{name}.json"))
}

/// Structural equality with a numeric tolerance (libm may differ in the last bits).
fn assert_json_close(got: &Value, want: &Value, path: &str) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{path}: {a} vs {b}");
        }
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{path}: length");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                assert_json_close(x, y, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            let ka: Vec<_> = a.keys().collect();
            let kb: Vec<_> = b.keys().collect();
            assert_eq!(ka, kb, "{path}: keys");
            for (k, v) in a {
                assert_json_close(v, &b[k], &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(got, want, "{path}"),
    }
}

/// Re-indents compact JSON text without reordering keys; arrays of scalars stay on one line.
fn indent_json(s: &str) -> String {
    let c: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut depth = 0usize;
    let mut inline = 0usize; // > 0 while inside a scalar-only array
    let mut i = 0;
    let nl = |out: &mut String, d: usize| {
        out.push('\n');
        out.push_str(&"  ".repeat(d));
    };
    while i < c.len() {
        let ch = c[i];
        match ch {
            '"' => {
                // Copy the string literal verbatim.
                out.push(ch);
                i += 1;
                while i < c.len() {
                    out.push(c[i]);
                    if c[i] == '\\' {
                        i += 1;
                        if i < c.len() {
                            out.push(c[i]);
                        }
                    } else if c[i] == '"' {
                        break;
                    }
                    i += 1;
                }
            }
            '[' if inline == 0 && {
                let mut j = i + 1;
                let mut in_str = false;
                let mut ok = true;
                while j < c.len() {
                    match c[j] {
                        '"' => in_str = !in_str,
                        '[' | '{' if !in_str => {
                            ok = false;
                            break;
                        }
                        ']' if !in_str => break,
                        _ => {}
                    }
                    j += 1;
                }
                ok
            } =>
            {
                inline = 1;
                out.push('[');
            }
            ']' if inline > 0 => {
                inline = 0;
                out.push(']');
            }
            ',' if inline > 0 => out.push_str(", "),
            '{' | '[' => {
                out.push(ch);
                depth += 1;
                nl(&mut out, depth);
            }
            '}' | ']' => {
                depth = depth.saturating_sub(1);
                nl(&mut out, depth);
                out.push(ch);
            }
            ',' => {
                out.push(',');
                nl(&mut out, depth);
            }
            ':' => out.push_str(": "),
            _ => out.push(ch),
        }
        i += 1;
    }
    out.push('\n');
    out
}

/// Compares the command's stdout (JSON, or JSON Lines gathered into an array) with its golden
/// file; `UPDATE_GOLDEN=1` rewrites the file instead.
fn golden(name: &str, args: &[&str], stdin: Option<&str>, want_code: i32) {
    let o = match stdin {
        Some(s) => run_stdin(args, s),
        None => run(args),
    };
    assert_eq!(o.status.code(), Some(want_code), "{args:?}: {}", stderr(&o));
    let text = stdout(&o);
    let got: Value = if stdin.is_some() {
        Value::Array(text.lines().map(|l| serde_json::from_str(l).expect("JSON line")).collect())
    } else {
        serde_json::from_str(&text).expect("JSON output")
    };
    let path = golden_path(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        // Keep the output's key order in the file (serde_json's Value would sort keys).
        let raw = if stdin.is_some() {
            format!("[{}]", text.lines().collect::<Vec<_>>().join(","))
        } else {
            text.trim().to_owned()
        };
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, indent_json(&raw)).unwrap();
        return;
    }
    let want: Value = serde_json::from_str(
        &std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("missing {path:?}; run with UPDATE_GOLDEN=1")),
    )
    .unwrap();
    assert_json_close(&got, &want, name);
}

#[test]
fn golden_convert() {
    golden("convert_zxy_90_45_45", &["convert", "--json", "euler:zxy:90,45,45"], None, 0);
    golden("convert_xyz_gimbal_lock", &["convert", "--json", "euler:xyz:10,90,20"], None, 0);
    golden("convert_identity", &["convert", "--json", "wxyz:1,0,0,0"], None, 0);
    golden("convert_x_roll_pi", &["convert", "--json", "axis-angle:1,0,0,180"], None, 0);
    golden("convert_non_unit_quat", &["convert", "--json", "xyzw:0,0,1,1"], None, 0);
    golden(
        "convert_matrix_polar",
        &["convert", "--json", "--orthonormalize", "polar", "matrix:1,0.01,0,0,1,0,0,0,1"],
        None,
        0,
    );
}

#[test]
fn golden_compose_and_batch() {
    golden("compose_ry_pi_then_rz_pi", &["compose", "--json", "euler:xyz:0,180,0", "euler:xyz:0,0,180"], None, 0);
    golden(
        "convert_batch",
        &["convert", "-"],
        Some("euler:XYZ:90,90,0\n\nwxyz:0,0,0,0\r\nrotvec:0,0,1.5707963267948966\neuler:xXy:1,2,3\n"),
        1,
    );
}

#[test]
fn golden_interpolate() {
    let z90 = "axis-angle:0,0,1,90";
    golden(
        "interpolate_slerp",
        &["interpolate", "--method", "slerp", "--samples", "5", "--json", "wxyz:1,0,0,0", z90],
        None,
        0,
    );
    golden(
        "interpolate_slerp_long",
        &["interpolate", "--method", "slerp", "--samples", "3", "--long-way", "--json", "wxyz:1,0,0,0", z90],
        None,
        0,
    );
    golden(
        "interpolate_nlerp",
        &["interpolate", "--method", "nlerp", "--samples", "5", "--json", "wxyz:1,0,0,0", z90],
        None,
        0,
    );
    golden(
        "interpolate_lerp",
        &["interpolate", "--method", "lerp", "--samples", "3", "--json", "wxyz:1,0,0,0", "axis-angle:0,0,1,180"],
        None,
        0,
    );
    golden(
        "interpolate_euler",
        &["interpolate", "--method", "euler", "--samples", "3", "--json", "euler:xyz:0,0,0", "euler:xyz:0,180,180"],
        None,
        0,
    );
    golden(
        "interpolate_squad",
        &[
            "interpolate",
            "--method",
            "squad",
            "--samples",
            "9",
            "--json",
            "euler:xyz:0,0,0",
            "euler:xyz:90,0,0",
            "euler:xyz:90,90,0",
            "euler:xyz:0,90,90",
        ],
        None,
        0,
    );
}

#[test]
fn json_key_order_is_the_spec_order() {
    let o = run(&["convert", "--json", "euler:zxy:90,45,45"]);
    let s = stdout(&o);
    let order = [
        "\"input\"",
        "\"wxyz\"",
        "\"xyzw\"",
        "\"matrix\"",
        "\"axis_angle\"",
        "\"axis\"",
        "\"angle_deg\"",
        "\"rotvec\"",
        "\"euler\"",
        "\"xyz\"",
        "\"xzy\"",
        "\"yxz\"",
        "\"yzx\"",
        "\"zxy\"",
        "\"zyx\"",
        "\"xyx\"",
        "\"xzx\"",
        "\"yxy\"",
        "\"yzy\"",
        "\"zxz\"",
        "\"zyz\"",
        "\"XYZ\"",
        "\"XZY\"",
        "\"YXZ\"",
        "\"YZX\"",
        "\"ZXY\"",
        "\"ZYX\"",
        "\"XYX\"",
        "\"XZX\"",
        "\"YXY\"",
        "\"YZY\"",
        "\"ZXZ\"",
        "\"ZYZ\"",
        "\"warnings\"",
    ];
    let mut at = 0;
    for k in order {
        let i = s[at..].find(k).unwrap_or_else(|| panic!("{k} missing or out of order"));
        at += i + k.len();
    }
    assert!(s.contains("\"zxy\":{\"angles_deg\":["), "{s}");
    assert!(!s.contains("-0.0,") && !s.contains("-0.0]"), "no negative zeros: {s}");
    let v: Value = serde_json::from_str(&s).unwrap();
    assert_eq!(v["euler"].as_object().unwrap().len(), 24);
    let zxy = &v["euler"]["zxy"];
    for (k, want) in [90.0, 45.0, 45.0].iter().enumerate() {
        assert!((zxy["angles_deg"][k].as_f64().unwrap() - want).abs() < 1e-9);
    }
    assert_eq!(zxy["gimbal_lock"], Value::Bool(false));
    // +x goes to (0.5, 0.70711, 0.5): the matrix's first column.
    let m = &v["matrix"];
    assert!((m[1][0].as_f64().unwrap() - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
    // Interpolation samples: exactly the spec's keys, in order; lerp adds norm.
    let o = run(&["interpolate", "--method", "lerp", "--samples", "2", "--json", "wxyz:1,0,0,0", "euler:xyz:0,0,90"]);
    let s = stdout(&o);
    let i: Vec<usize> = ["\"t\"", "\"wxyz\"", "\"angle_from_start_deg\"", "\"angular_speed_deg_per_t\"", "\"norm\""]
        .iter()
        .map(|k| s.find(k).unwrap())
        .collect();
    assert!(i.windows(2).all(|w| w[0] < w[1]), "{s}");
    let o = run(&["interpolate", "--method", "slerp", "--samples", "2", "--json", "wxyz:1,0,0,0", "euler:xyz:0,0,90"]);
    assert!(!stdout(&o).contains("norm"));
}

#[test]
fn lecture_numbers_through_the_cli() {
    let o =
        run(&["interpolate", "--method", "slerp", "--samples", "3", "--json", "wxyz:1,0,0,0", "axis-angle:0,0,1,90"]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let mid = &v[1]["wxyz"];
    assert!((mid[0].as_f64().unwrap() - 0.92388).abs() < 1e-5);
    assert!((mid[3].as_f64().unwrap() - 0.38268).abs() < 1e-5);
    assert!((v[1]["angular_speed_deg_per_t"].as_f64().unwrap() - 90.0).abs() < 1e-9);
    let o =
        run(&["interpolate", "--method", "nlerp", "--samples", "5", "--json", "wxyz:1,0,0,0", "axis-angle:0,0,1,90"]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!((v[1]["angle_from_start_deg"].as_f64().unwrap() - 21.598).abs() < 1e-3);
    let o = run(&["convert", "--json", "euler:XYZ:90,90,0"]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for k in 0..4 {
        assert!((v["wxyz"][k].as_f64().unwrap() - 0.5).abs() < 1e-15);
    }
    assert_eq!(v["euler"]["XYZ"]["gimbal_lock"], Value::Bool(true));
    assert_eq!(v["euler"]["XYZ"]["angles_deg"][2].as_f64(), Some(0.0));
    // Ry(π) then Rz(π) is an x-roll of π, printed with the canonical sign.
    let o = run(&["compose", "--json", "euler:xyz:0,180,0", "euler:xyz:0,0,180"]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["wxyz"], serde_json::json!([0.0, 1.0, 0.0, 0.0]));
    assert_eq!(v["input"], "euler:xyz:0,180,0;euler:xyz:0,0,180");
}

#[test]
fn human_output_is_labelled() {
    let o = run(&["convert", "euler:zxy:90,45,45"]);
    assert_eq!(o.status.code(), Some(0));
    let s = stdout(&o);
    for needle in [
        "quaternion   wxyz",
        "xyzw",
        "matrix",
        "axis-angle",
        "°",
        "rotvec",
        "rad",
        "zxy",
        "ZYZ",
        "extrinsic",
        "intrinsic",
    ] {
        assert!(s.contains(needle), "{needle} in {s}");
    }
    assert!(!s.contains("-0.000000"), "{s}");
    let o = run(&["convert", "euler:xyz:10,90,20"]);
    assert!(stdout(&o).contains("gimbal lock"));
    let o = run(&["convert", "wxyz:2,0,0,0"]);
    assert!(stderr(&o).contains("warning: quaternion norm 2"));
    let o = run(&["interpolate", "--method", "lerp", "--samples", "3", "wxyz:1,0,0,0", "axis-angle:0,0,1,90"]);
    let s = stdout(&o);
    assert!(s.contains("from start (°)") && s.contains("speed (°/t)") && s.contains("norm"), "{s}");
    assert_eq!(s.lines().count(), 5);
    let o = run(&["compose", "axis-angle:1,0,0,90", "axis-angle:0,1,0,90"]);
    assert_eq!(o.status.code(), Some(0));
}

#[test]
fn help_has_examples() {
    let o = run(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let s = stdout(&o);
    for n in ["convert", "compose", "interpolate", "render", "scenes", "Examples", "euler:SEQ:A,B,C"] {
        assert!(s.contains(n), "{n}");
    }
    for sub in ["convert", "compose", "interpolate", "render", "scenes"] {
        let o = run(&[sub, "--help"]);
        assert_eq!(o.status.code(), Some(0), "{sub}");
        assert!(stdout(&o).contains("Examples"), "{sub}");
    }
    let o = run(&["--version"]);
    assert_eq!(o.status.code(), Some(0));
}

/// `rotlab scenes [--json]` is the registry: every scene, in lecture order, with its title,
/// slides and keys; the plain list has one line per scene, in the same order.
#[test]
fn scenes_lists_the_registry() {
    let o = run(&["scenes", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let list: Value = serde_json::from_str(&text).expect("scenes --json is JSON");
    let list = list.as_array().expect("an array");
    assert_eq!(list.len(), rotlab::scenes::REGISTRY.len());
    // One object a line, its fields in the spec's order.
    let objects: Vec<&str> = text.lines().filter(|l| l.starts_with('{')).collect();
    assert_eq!(objects.len(), list.len(), "{text}");
    for line in objects {
        let at: Vec<usize> =
            ["name", "title", "slides", "keys", "app_keys"].map(|k| line.find(&format!("\"{k}\":")).unwrap()).into();
        assert!(at.windows(2).all(|w| w[0] < w[1]), "{line}");
    }
    for (got, e) in list.iter().zip(rotlab::scenes::REGISTRY) {
        assert_eq!(got.as_object().expect("an object per scene").len(), 5, "{got}");
        // The app's own keys, from their one table (the e2e tests read them here).
        let app_keys: Vec<&str> = got["app_keys"].as_array().unwrap().iter().map(|k| k.as_str().unwrap()).collect();
        assert_eq!(app_keys, rotlab::spec::hash::APP_KEYS.iter().map(|k| k.name).collect::<Vec<_>>());
        assert_eq!(got["name"], e.info.name);
        assert_eq!(got["title"], e.info.title);
        assert_eq!(got["slides"], e.info.slides);
        let keys: Vec<&str> = got["keys"].as_array().unwrap().iter().map(|k| k.as_str().unwrap()).collect();
        assert_eq!(keys, (e.info.keys)(), "{}", e.info.name);
    }
    assert!(list.iter().any(|s| s["name"] == rotlab::spec::DEFAULT_SCENE));

    let o = run(&["scenes"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), list.len(), "{text}");
    for (line, s) in lines.iter().zip(list) {
        let name = s["name"].as_str().unwrap();
        assert_eq!(line.split_whitespace().next(), Some(name), "{line}");
        assert!(line.contains(s["title"].as_str().unwrap()), "{line}");
        assert!(line.contains("slides: ") && line.contains("keys: "), "{line}");
    }
}

/// (args, exit code, substrings of stderr)
const ERRORS: &[(&[&str], i32, &[&str])] = &[
    (&["convert", "euler:xyz:nan,0,0"], 2, &["field 1 of 3", "NaN"]),
    (&["convert", "wxyz:inf,0,0,1"], 2, &["field 1 of 4", "infinity"]),
    (&["convert", "wxyz:1,,0,0"], 2, &["field 2 of 4", "empty"]),
    (&["convert", ""], 2, &["empty"]),
    (&["convert", "quat:1,0,0,0"], 2, &["form \"quat\"", "unknown"]),
    (&["convert", "axis-angle:0,0,0,45"], 2, &["zero axis"]),
    (&["convert", "wxyz:0,0,0,0"], 2, &["zero quaternion"]),
    (&["convert", "matrix:1,0,0,0,1,0,0,0,2"], 2, &["not a rotation", "‖MᵀM − I‖ = 3", "det = 2"]),
    (&["convert", "--orthonormalize", "polar", "matrix:-1,0,0,0,1,0,0,0,1"], 2, &["reflection"]),
    (&["convert", "--orthonormalize", "svd", "wxyz:1,0,0,0"], 2, &["svd"]),
    (&["convert", "euler:xYz:1,2,3"], 2, &["euler sequence \"xYz\"", "mixed case"]),
    (&["convert", "euler:xxy:1,2,3"], 2, &["euler sequence \"xxy\"", "neighbouring"]),
    (&["convert", "euler:xyz:1,2"], 2, &["expected 3", "got 2"]),
    (&["convert"], 2, &["SPEC"]),
    (&["compose"], 2, &["SPEC"]),
    (&["compose", "wxyz:1,0,0,0", "bad"], 2, &["spec 2 of 2", "missing ':'"]),
    (&["frobnicate"], 2, &["frobnicate"]),
    (&["interpolate", "--method", "slerp", "--samples", "3", "wxyz:1,0,0,0"], 2, &["exactly 2 keys", "got 1"]),
    (
        &["interpolate", "--method", "nlerp", "--samples", "3", "wxyz:1,0,0,0", "wxyz:1,0,0,0", "wxyz:1,0,0,0"],
        2,
        &["exactly 2 keys", "got 3"],
    ),
    (&["interpolate", "--method", "squad", "--samples", "3", "wxyz:1,0,0,0"], 2, &["at least 2 keys"]),
    (&["interpolate", "--method", "euler", "--samples", "3", "wxyz:1,0,0,0", "euler:xyz:1,2,3"], 2, &["two euler:"]),
    (
        &["interpolate", "--method", "euler", "--samples", "3", "euler:zyx:1,2,3", "euler:xyz:1,2,3"],
        2,
        &["one sequence", "zyx", "xyz"],
    ),
    (&["interpolate", "--method", "slerp", "--samples", "0", "wxyz:1,0,0,0", "wxyz:1,0,0,0"], 2, &["--samples 0"]),
    (&["interpolate", "--method", "cubic", "--samples", "3", "wxyz:1,0,0,0", "wxyz:1,0,0,0"], 2, &["cubic"]),
    (&["interpolate", "--samples", "3", "wxyz:1,0,0,0", "wxyz:1,0,0,0"], 2, &["--method"]),
    (&["interpolate", "--method", "slerp", "wxyz:1,0,0,0", "wxyz:1,0,0,0"], 2, &["--samples"]),
    (
        &["interpolate", "--method", "slerp", "--samples", "3", "wxyz:1,0,0,0", "wxyz:nan,0,0,0"],
        2,
        &["spec 2 of 2", "NaN"],
    ),
    (&["render", "scene=slerp"], 2, &["--out"]),
    (&["render", "scene=slerp", "--out", "x.png", "--size", "12"], 2, &["WxH"]),
    (&["render", "scene=slerp", "--out", "x.png", "--size", "0x10"], 2, &["16..=8192"]),
    // Exactly what rendering accepts: too small or too large is a usage error, not a failed render.
    (&["render", "scene=slerp", "--out", "x.png", "--size", "10x10"], 2, &["\"10\"", "16..=8192"]),
    (&["render", "scene=slerp", "--out", "x.png", "--size", "640x8193"], 2, &["\"8193\"", "16..=8192"]),
    (&["render", "scene=slerp", "--out", "x.png", "--size", "16384x16384"], 2, &["16..=8192"]),
];

#[test]
fn error_paths_exit_codes_and_messages() {
    for (args, code, needles) in ERRORS {
        let o = run(args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(*code), "{args:?}: {e}");
        assert!(stdout(&o).is_empty(), "{args:?}: nothing on stdout");
        for n in *needles {
            assert!(e.contains(n), "{args:?}: stderr {e:?} lacks {n:?}");
        }
    }
}

#[test]
fn batch_goes_on_after_a_bad_line() {
    let input = "wxyz:1,0,0,0\nnope\neuler:xyz:0,0,inf\nmatrix:2,0,0,0,1,0,0,0,1\naxis-angle:0,0,1,90\n";
    let o = run_stdin(&["convert", "-"], input);
    assert_eq!(o.status.code(), Some(1));
    let lines: Vec<Value> = stdout(&o).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 5);
    assert!(lines[0].get("error").is_none() && lines[4].get("error").is_none());
    assert_eq!(lines[1]["input"], "nope");
    for (i, needle) in [(1, "missing ':'"), (2, "infinity"), (3, "det = 2")] {
        let e = lines[i]["error"].as_str().unwrap();
        assert!(e.contains(needle), "{e}");
        assert_eq!(lines[i].as_object().unwrap().len(), 2, "only input and error");
    }
    // All good → exit 0; --orthonormalize applies to the batch.
    let o = run_stdin(&["convert", "-", "--orthonormalize", "gram-schmidt"], "matrix:1,0.001,0,0,1,0,0,0,1\n");
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["warnings"].as_array().unwrap().len(), 1);
    // Invalid UTF-8 and empty input never crash.
    let o = run_stdin(&["convert", "-"], "");
    assert_eq!(o.status.code(), Some(0));
    let mut child = bin()
        .args(["convert", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(b"wxyz:1,0,0,\xff\n").unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("\"error\""));
}

#[test]
fn render_failure_exits_1_with_a_message() {
    let o = run(&["render", "scene=slerp", "--out", "/nonexistent-dir/rotlab/x.png", "--size", "16x16"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(!stderr(&o).trim().is_empty());
}

/// The edges of the `--size` range render (what the CLI takes, rendering takes).
#[test]
fn render_accepts_the_edges_of_the_size_range() {
    let dir = std::env::temp_dir().join("rotlab-size-edges");
    let _ = std::fs::create_dir_all(&dir);
    for (size, w, h) in [("16x16", 16, 16), ("8192x16", 8192, 16)] {
        let file = dir.join(format!("{size}.png"));
        let o = bin().args(["render", "scene=gimbal", "--size", size, "--out"]).arg(&file).output().expect("run");
        // Without an adapter this passes as the golden tests do (tests/common), unless required.
        let required = std::env::var("ROTLAB_REQUIRE_GPU").is_ok_and(|v| v.trim() == "1");
        if o.status.code() == Some(1) && stderr(&o).contains("no GPU adapter") && !required {
            let _ = writeln!(std::io::stderr(), "no GPU adapter: `rotlab render` size test skipped");
            return;
        }
        assert_eq!(o.status.code(), Some(0), "{size}: {}", stderr(&o));
        let bytes = std::fs::read(&file).expect("the PNG was written");
        // The IHDR chunk holds width and height, big-endian, at bytes 16..24.
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{size}");
        let side = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        assert_eq!((side(16), side(20)), (w, h), "{size}");
    }
}

/// No adapter (a backend this machine lacks) → exit 1 with a clear message, never a panic.
#[test]
fn render_without_an_adapter_says_so() {
    let dir = std::env::temp_dir().join("rotlab-no-adapter");
    let _ = std::fs::create_dir_all(&dir);
    let backend = if cfg!(target_os = "macos") { "dx12" } else { "metal" };
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(["render", "scene=gimbal", "--out"])
        .arg(dir.join("x.png"))
        .env("WGPU_BACKEND", backend)
        .output()
        .expect("run rotlab");
    assert_eq!(out.status.code(), Some(1), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no GPU adapter"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}
