//! Fuzzes `rotlab convert -` (JSON Lines batch) in-process with the input as stdin.
//! Invariants: no panic; exit code 0 or 1 (1 iff some line failed); one output line per
//! non-blank input line, each a JSON object with that line as "input" and either "wxyz"
//! (four finite numbers, unit, the rotation `parse_rotation` gives) or "error" (a string,
//! exactly when `parse_rotation` fails).
#![no_main]

use std::io::Cursor;

use glam::DQuat;
use libfuzzer_sys::fuzz_target;
use rotlab::math::is_same_rotation;
use rotlab::spec::parse_rotation;
use serde_json::Value;

/// The lines `convert -` reads: split on `\n`, lossy UTF-8, `\r\n` trimmed, blank and `#`
/// comment lines skipped.
fn expected_lines(data: &[u8]) -> Vec<String> {
    let mut v = Vec::new();
    for chunk in data.split_inclusive(|&b| b == b'\n') {
        let line = String::from_utf8_lossy(chunk);
        let line = line.trim_end_matches(['\n', '\r']);
        let t = line.trim();
        if !t.is_empty() && !t.starts_with('#') {
            v.push(line.to_owned());
        }
    }
    v
}

fuzz_target!(|data: &[u8]| {
    let args = ["rotlab", "convert", "-"].map(std::ffi::OsString::from).to_vec();
    let mut stdin = Cursor::new(data);
    let mut out = Vec::new();
    let mut err = Vec::new();
    let code = rotlab::cli::run(args, &mut stdin, &mut out, &mut err);
    assert!(code == 0 || code == 1, "exit code {code}");

    let text = String::from_utf8(out).expect("stdout is UTF-8");
    let want = expected_lines(data);
    let got: Vec<&str> = text.lines().collect();
    assert_eq!(got.len(), want.len(), "one output line per input line\n{text}");
    let mut any_error = false;
    for (line, input) in got.iter().zip(&want) {
        let v: Value = serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {line}"));
        assert_eq!(v.get("input").and_then(Value::as_str), Some(input.as_str()), "{line}");
        match (v.get("wxyz"), v.get("error")) {
            (Some(q), None) => {
                let q: Vec<f64> = q.as_array().expect("wxyz array").iter().filter_map(Value::as_f64).collect();
                assert_eq!(q.len(), 4, "{line}");
                let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((n - 1.0).abs() < 1e-9, "|wxyz| = {n}: {line}");
                // The batch agrees with the parser (it never prints a made-up rotation).
                let p = parse_rotation(input)
                    .unwrap_or_else(|e| panic!("CLI accepted what the parser rejects ({e}): {line}"));
                let cli = DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
                assert!(is_same_rotation(cli, p.quat, 1e-9), "CLI {cli:?} vs parser {:?}: {line}", p.quat);
            }
            (None, Some(e)) => {
                assert!(e.is_string(), "{line}");
                assert!(parse_rotation(input).is_err(), "CLI rejected what the parser accepts: {line}");
                any_error = true;
            }
            _ => panic!("neither wxyz nor error (or both): {line}"),
        }
    }
    assert_eq!(code, i32::from(any_error), "exit code vs failed lines");
});
