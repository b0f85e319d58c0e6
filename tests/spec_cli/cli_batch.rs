//! The batch CLI (`convert --from/--to/--format csv`) and the operations `inverse`, `apply`,
//! `mean`, `align`, run in-process through `rotlab::cli::run` with byte streams.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use glam::DQuat;
use rotlab::math::{EulerSeq, is_same_rotation, quat_from_axis_angle, quat_from_euler_deg};
use serde_json::Value;

struct Out {
    code: i32,
    stdout: String,
    stderr: String,
}

fn run_bytes(args: &[&str], input: &[u8]) -> Out {
    let mut argv: Vec<std::ffi::OsString> = vec!["rotlab".into()];
    argv.extend(args.iter().map(|a| a.into()));
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let mut inp = input;
    let code = rotlab::cli::run(argv, &mut inp, &mut out, &mut err);
    Out { code, stdout: String::from_utf8(out).expect("stdout is UTF-8"), stderr: String::from_utf8_lossy(&err).into() }
}

fn run(args: &[&str], input: &str) -> Out {
    run_bytes(args, input.as_bytes())
}

fn nums(row: &str) -> Vec<f64> {
    row.split(',').map(|f| f.parse::<f64>().unwrap_or_else(|_| panic!("number {f:?} in {row:?}"))).collect()
}

fn quat_wxyz(v: &[f64]) -> DQuat {
    DQuat::from_xyzw(v[1], v[2], v[3], v[0])
}

#[test]
fn euler_csv_to_quaternions_with_header_comments_crlf_and_bad_rows() {
    let input = "roll,pitch,yaw\r\n# a comment\r\n10,20,30\r\n\r\n0 0 90\r\n1,2\r\n5,nan,3\r\n-45, 0 ,180\r\n";
    let o = run(&["convert", "--from", "euler:xyz", "--to", "wxyz", "--format", "csv", "-"], input);
    assert_eq!(o.code, 1, "a bad row fails the batch: {}", o.stderr);
    let lines: Vec<&str> = o.stdout.lines().collect();
    assert_eq!(lines[0], "w,x,y,z");
    assert_eq!(lines.len(), 1 + 5, "one row per data line: {lines:?}");
    let want = [[10.0, 20.0, 30.0], [0.0, 0.0, 90.0]];
    for (row, a) in lines[1..3].iter().zip(want) {
        let q = quat_wxyz(&nums(row));
        assert!(is_same_rotation(q, quat_from_euler_deg(EulerSeq::from_name("xyz").unwrap(), a), 1e-15), "{row}");
        assert!(q.w > 0.0, "canonical sign");
    }
    // Bad rows keep their place as empty fields; stderr names the input line.
    assert_eq!(lines[3], ",,,");
    assert_eq!(lines[4], ",,,");
    assert!(o.stderr.contains("line 6: euler: expected 3 numbers, got 2"), "{}", o.stderr);
    assert!(o.stderr.contains("line 7: field 2 (\"nan\"): NaN is not allowed"), "{}", o.stderr);
    let last = quat_wxyz(&nums(lines[5]));
    assert!(is_same_rotation(
        last,
        quat_from_euler_deg(EulerSeq::from_name("xyz").unwrap(), [-45.0, 0.0, 180.0]),
        1e-15
    ));
}

#[test]
fn every_form_round_trips_through_csv() {
    let q = quat_from_axis_angle(glam::DVec3::new(0.3, -0.5, 0.8), 2.2).unwrap();
    let spec = format!("wxyz:{},{},{},{}", q.w, q.x, q.y, q.z);
    let forms = ["wxyz", "xyzw", "matrix", "axis-angle", "rotvec", "euler:zxz", "euler-rad:YXZ"];
    for form in forms {
        let o = run(&["convert", "--to", form, "--format", "csv", &spec], "");
        assert_eq!(o.code, 0, "{form}: {}", o.stderr);
        let row = o.stdout.lines().nth(1).expect("a data row");
        // axis-angle's CSV ends in degrees, as its spec does: the row is a valid --from line.
        let back = run(&["convert", "--from", form, "--to", "wxyz", "--format", "csv", "-"], &format!("{row}\n"));
        assert_eq!(back.code, 0, "{form}: {}", back.stderr);
        let q2 = quat_wxyz(&nums(back.stdout.lines().nth(1).unwrap()));
        assert!(is_same_rotation(q, q2, 1e-14), "{form}: {row} -> {q2:?}");
    }
    // Headers name each column.
    let o = run(&["convert", "--to", "matrix,axis-angle,rotvec,euler:ZYX,xyzw", "--format", "csv", &spec], "");
    assert_eq!(
        o.stdout.lines().next().unwrap(),
        "m00,m01,m02,m10,m11,m12,m20,m21,m22,axis_x,axis_y,axis_z,angle_deg,rotvec_x,rotvec_y,rotvec_z,ZYX_1,ZYX_2,ZYX_3,x,y,z,w"
    );
    assert_eq!(nums(o.stdout.lines().nth(1).unwrap()).len(), 23);
}

#[test]
fn numbers_print_shortest_round_trip() {
    let o =
        run(&["convert", "--from", "rotvec", "--to", "rotvec,wxyz", "--format", "csv", "-"], "1e-7,0,0\n0.1,0.2,0.3\n");
    let rows: Vec<&str> = o.stdout.lines().collect();
    assert_eq!(o.code, 0);
    let r1 = nums(rows[1]);
    assert_eq!(r1[0], 1e-7, "exactly the input back: {}", rows[1]);
    let r2 = nums(rows[2]);
    // The rotation vector comes back through the quaternion: equal to ~1 ulp, printed so that
    // parsing gives exactly the f64 that was computed.
    assert!((r2[0] - 0.1).abs() < 1e-16 && (r2[1] - 0.2).abs() < 1e-16 && (r2[2] - 0.3).abs() < 1e-16, "{}", rows[2]);
    // Shortest: no padding digits (`0.1`, not `0.10000000000000001`).
    assert!(
        rows[1].starts_with("1e-7,") || rows[1].starts_with("1e-07,") || rows[1].starts_with("0.0000001,"),
        "{}",
        rows[1]
    );
}

#[test]
fn jsonl_with_from_and_to() {
    let o = run(&["convert", "--from", "wxyz", "--to", "euler:xyz,euler-rad:xyz", "-"], "1,0,0,0\n2 0 0 0\n0,0,0,0\n");
    assert_eq!(o.code, 1);
    let lines: Vec<Value> = o.stdout.lines().map(|l| serde_json::from_str(l).expect("JSON line")).collect();
    assert_eq!(lines.len(), 3);
    let keys: Vec<&String> = lines[0].as_object().unwrap().keys().collect();
    assert_eq!(keys.len(), 4, "input, euler, euler_rad, warnings only: {keys:?}");
    assert_eq!(lines[0]["euler"]["xyz"]["angles_deg"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(lines[0]["euler_rad"]["xyz"]["gimbal_lock"], Value::Bool(false));
    assert!(lines[1]["warnings"][0].as_str().unwrap().contains("normalized"));
    assert!(lines[2]["error"].as_str().unwrap().contains("zero quaternion"), "{}", lines[2]);
}

#[test]
fn lock_distance_in_json() {
    let o = run(&["convert", "--json", "--to", "euler:xyz,euler:zxz", "euler:xyz:10,89.999999,20"], "");
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: Value = serde_json::from_str(&o.stdout).unwrap();
    let d = v["euler"]["xyz"]["lock_distance_deg"].as_f64().unwrap();
    assert!((d - 1e-6).abs() < 1e-12, "{d}");
    assert_eq!(v["euler"]["xyz"]["gimbal_lock"], Value::Bool(false));
    let a = v["euler"]["xyz"]["angles_deg"].as_array().unwrap();
    assert!((a[0].as_f64().unwrap() - 10.0).abs() < 1e-6 && (a[2].as_f64().unwrap() - 20.0).abs() < 1e-6, "{a:?}");
    let locked = run(&["convert", "--json", "--to", "euler:xyz", "euler:xyz:10,90,20"], "");
    let v: Value = serde_json::from_str(&locked.stdout).unwrap();
    assert_eq!(v["euler"]["xyz"]["gimbal_lock"], Value::Bool(true));
    assert_eq!(v["euler"]["xyz"]["lock_distance_deg"].as_f64(), Some(0.0));
}

#[test]
fn garbage_long_lines_and_usage_errors() {
    let mut input = b"\xff\xfe\x00binary\n".to_vec();
    input.extend(std::iter::repeat_n(b'1', 200_000));
    input.extend(b"\n0,0,0\n");
    let o = run_bytes(&["convert", "--from", "rotvec", "--to", "wxyz", "--format", "csv", "-"], &input);
    assert_eq!(o.code, 1);
    let lines: Vec<&str> = o.stdout.lines().collect();
    assert_eq!(lines, ["w,x,y,z", ",,,", ",,,", "1.0,0.0,0.0,0.0"], "{}", o.stderr);
    assert!(o.stderr.contains("line 1: not UTF-8 text"), "{}", o.stderr);
    assert!(o.stderr.contains("line 2: line too long"), "{}", o.stderr);
    // Usage errors: exit 2 and a message.
    for args in [
        &["convert", "--from", "quat", "-"][..],
        &["convert", "--to", "wxyz,euler:abc", "wxyz:1,0,0,0"],
        &["convert", "--json", "--format", "csv", "wxyz:1,0,0,0"],
        &["convert", "--from", "euler", "-"],
    ] {
        let o = run(args, "");
        assert_eq!(o.code, 2, "{args:?}: {}", o.stderr);
        assert!(o.stderr.contains("error"), "{args:?}: {}", o.stderr);
    }
}

#[test]
fn inverse_apply_mean_align() {
    let o = run(&["inverse", "--to", "axis-angle", "--format", "csv", "axis-angle:0,0,1,30"], "");
    let r = nums(o.stdout.lines().nth(1).unwrap());
    assert!((r[2] + 1.0).abs() < 1e-15 && (r[3] - 30.0).abs() < 1e-12, "{r:?}");
    let o = run(&["apply", "axis-angle:0,0,1,90", "1,0,0"], "");
    assert_eq!(o.stdout.trim(), "0.0,1.0,0.0", "{}", o.stderr);
    let o = run(&["apply", "--json", "axis-angle:0,0,1,90", "2,0,0"], "");
    assert_eq!(o.stdout.trim(), r#"{"vector":[0.0,2.0,0.0]}"#);
    // Mean of two equal-weight rotations about one axis: the midpoint.
    let o = run(&["mean", "--to", "axis-angle", "--format", "csv", "axis-angle:0,0,1,10", "axis-angle:0,0,1,50"], "");
    let r = nums(o.stdout.lines().nth(1).unwrap());
    assert!((r[3] - 30.0).abs() < 1e-12, "{r:?}");
    let o = run(&["mean", "--weights", "1,3", "--json", "-"], "wxyz:1,0,0,0\naxis-angle:1,0,0,90\n");
    assert_eq!(o.code, 0, "{}", o.stderr);
    let o = run_bytes(&["mean", "-"], b"wxyz:1,0,0,0\n\xff\n");
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("line 2: reading stdin"), "{}", o.stderr);
    let o = run(&["mean", "--weights", "1,-3", "wxyz:1,0,0,0", "wxyz:1,0,0,0"], "");
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("weight 2 is negative"), "{}", o.stderr);
    // align: R with a ≈ R b.
    let o = run(&["align", "--json", "--to", "axis-angle", "0,1,0;0,0,1", "1,0,0;0,0,1"], "");
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: Value = serde_json::from_str(&o.stdout).unwrap();
    assert!((v["axis_angle"]["angle_deg"].as_f64().unwrap() - 90.0).abs() < 1e-12, "{v}");
    assert!(v["rssd"].as_f64().unwrap() < 1e-15);
    let o = run(&["align", "1,0,0", "1,0,0;0,1,0"], "");
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("A has 1 vectors but B has 2"), "{}", o.stderr);
    let o = run(&["align", "1,0,0;2,0,0", "0,1,0;0,3,0"], "");
    assert_eq!(o.code, 0);
    assert!(o.stderr.contains("not determined"), "parallel pairs warn: {}", o.stderr);
    assert!(o.stdout.contains("rssd"), "{}", o.stdout);
}
