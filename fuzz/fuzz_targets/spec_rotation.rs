//! Fuzzes the rotation-spec parser (`parse_rotation`, `parse_rotation_with`,
//! `parse_rotation_list`) on the input as UTF-8 and on its lossy decoding (arbitrary bytes).
//! Invariants: no panic; every accepted rotation is a finite unit quaternion
//! (`| |q| − 1 | < 1e-9`, never NaN) and re-prints as a spec that parses without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotlab::math::OrthoMethod;
use rotlab::spec::{ParseOptions, ParsedRotation, parse_rotation, parse_rotation_list, parse_rotation_with};

fn check(r: &ParsedRotation, input: &str) {
    let q = r.quat;
    let c = [q.w, q.x, q.y, q.z];
    assert!(c.iter().all(|x| x.is_finite()), "non-finite quaternion {c:?} from {input:?}");
    let n = c.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((n - 1.0).abs() < 1e-9, "|q| = {n} from {input:?}");
    // The re-printed spec must not panic either (it may legitimately fail, e.g. a matrix
    // rounded to 6 digits can drift outside the 1e-6 orthonormality tolerance).
    let _ = parse_rotation(&r.to_spec_string());
}

fn run(s: &str, opts: &[ParseOptions]) {
    if let Ok(r) = parse_rotation(s) {
        check(&r, s);
    }
    for o in opts {
        if let Ok(r) = parse_rotation_with(s, o) {
            check(&r, s);
        }
        if let Ok(list) = parse_rotation_list(s, o) {
            for r in &list {
                check(r, s);
            }
        }
    }
}

fuzz_target!(init: rotlab::check_fuzzing_build(), |data: &[u8]| {
    let opts = [
        ParseOptions { orthonormalize: None },
        ParseOptions { orthonormalize: Some(OrthoMethod::Polar) },
        ParseOptions { orthonormalize: Some(OrthoMethod::GramSchmidtColumns) },
        ParseOptions { orthonormalize: Some(OrthoMethod::GramSchmidtRows) },
        ParseOptions { orthonormalize: Some(OrthoMethod::ViaQuat) },
    ];
    match std::str::from_utf8(data) {
        Ok(s) => run(s, &opts),
        // Arbitrary bytes: what a host hands over after a lossy decode (stdin, URL bytes).
        Err(_) => run(&String::from_utf8_lossy(data), &opts),
    }
});
