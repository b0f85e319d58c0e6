//! Fuzzes `rotlab convert … -` (the batch CLI, `rotlab::cli::batch::run`, as `cli::run` calls it
//! after parsing its fixed arguments) in-process with the input as stdin. The first byte picks the
//! output, the rest is stdin:
//!   0: `convert -` (JSON Lines, every form: the formatting of all 24 Euler conventions too)
//!   1: `convert --to wxyz -` (JSON Lines trimmed to one form)
//!   2: `convert --format csv --to wxyz -` (a header, then one row per line)
//! Invariants: no panic; exit code 0 or 1 (1 iff some line failed); one output line/row per
//! non-blank input line. JSON: an object with that line as "input" and either "wxyz" (four finite
//! numbers, unit, the rotation `parse_rotation` gives) or "error" (a string, exactly when
//! `parse_rotation` fails). CSV: four such numbers, or four empty fields exactly on failure.
#![no_main]

use std::borrow::Cow;
use std::io::Cursor;

use glam::DQuat;
use libfuzzer_sys::fuzz_target;
use rotlab::cli::batch::{Batch, Format, all_forms, parse_to};
use rotlab::math::is_same_rotation;
use rotlab::spec::{ParseOptions, parse_rotation};
use serde::Deserialize;

/// The members the check needs; the others are skipped unparsed (cheaper than a `Value`).
#[derive(Deserialize)]
struct Row<'a> {
    #[serde(borrow)]
    input: Cow<'a, str>,
    wxyz: Option<[f64; 4]>,
    #[serde(borrow)]
    error: Option<Cow<'a, str>>,
}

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

/// Checks one accepted line: unit, and the rotation the parser gives.
fn check_quat(q: [f64; 4], input: &str, line: &str) {
    assert!(q.iter().all(|x| x.is_finite()), "{line}");
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((n - 1.0).abs() < 1e-9, "|wxyz| = {n}: {line}");
    // The batch agrees with the parser (it never prints a made-up rotation).
    let p = parse_rotation(input).unwrap_or_else(|e| panic!("CLI accepted what the parser rejects ({e}): {line}"));
    let cli = DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    assert!(is_same_rotation(cli, p.quat, 1e-9), "CLI {cli:?} vs parser {:?}: {line}", p.quat);
}

fn check_rejected(input: &str, line: &str) {
    assert!(parse_rotation(input).is_err(), "CLI rejected what the parser accepts: {line}");
}

fuzz_target!(init: rotlab::check_fuzzing_build(), |data: &[u8]| {
    let Some((&mode, data)) = data.split_first() else { return };
    let mode = mode % 3;
    let wxyz = || parse_to("wxyz").expect("--to wxyz");
    let (to, format) = match mode {
        0 => (all_forms(), Format::Jsonl),
        1 => (wxyz(), Format::Jsonl),
        _ => (wxyz(), Format::Csv),
    };
    let batch = Batch { from: None, to, format, opts: ParseOptions::default() };
    let mut stdin = Cursor::new(data);
    let mut out = Vec::new();
    let mut err = Vec::new();
    let code = rotlab::cli::batch::run(&batch, &mut stdin, &mut out, &mut err);
    assert!(code == 0 || code == 1, "exit code {code}");

    let text = String::from_utf8(out).expect("stdout is UTF-8");
    let want = expected_lines(data);
    let mut got = text.lines();
    if mode == 2 {
        assert_eq!(got.next(), Some("w,x,y,z"), "CSV header\n{text}");
    }
    let got: Vec<&str> = got.collect();
    assert_eq!(got.len(), want.len(), "one output line per input line\n{text}");
    let mut any_error = false;
    for (line, input) in got.iter().zip(&want) {
        if mode == 2 {
            if *line == ",,," {
                check_rejected(input, line);
                any_error = true;
            } else {
                let q: Vec<f64> = line.split(',').map(|f| f.parse().unwrap_or(f64::NAN)).collect();
                assert_eq!(q.len(), 4, "{line}");
                check_quat([q[0], q[1], q[2], q[3]], input, line);
            }
            continue;
        }
        let row: Row = serde_json::from_str(line).unwrap_or_else(|e| panic!("not a row object ({e}): {line}"));
        assert_eq!(row.input, input.as_str(), "{line}");
        match (row.wxyz, row.error) {
            (Some(q), None) => check_quat(q, input, line),
            (None, Some(_)) => {
                check_rejected(input, line);
                any_error = true;
            }
            _ => panic!("neither wxyz nor error (or both): {line}"),
        }
    }
    assert_eq!(code, i32::from(any_error), "exit code vs failed lines");
});
