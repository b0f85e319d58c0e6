//! The exercise engine (`rotlab::exercise`) from outside: every exercise's deep link and reveal
//! open its scene without a note, `check` never panics on any text, and the CLI's
//! `exercises` / `exercise show|check|sheet` with their exit codes.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use std::process::{Command, Output};

use proptest::prelude::*;
use rotlab::exercise;
use rotlab::spec::hash::HashState;
use serde_json::Value;

fn run(args: &[&str]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rotlab"));
    c.env_remove("ROTLAB_STATE");
    c.args(args).output().expect("run rotlab")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn every_exercise_names_a_scene_and_its_links_open_it_cleanly() {
    let names: Vec<&str> = rotlab::scenes::names().collect();
    for scene in &names {
        assert!(exercise::for_scene(scene).count() >= 2, "{scene}: fewer than two exercises");
    }
    for e in exercise::all() {
        assert!(names.contains(&e.scene), "{}: scene {} is not in scenes::names()", e.id, e.scene);
        let entry = rotlab::scenes::REGISTRY.iter().find(|r| r.info.name == e.scene).unwrap();
        let known = (entry.info.keys)();
        for seed in [0, 1, 2, 3, 50, 199] {
            let p = e.problem(seed);
            for link in [&p.link, &p.reveal] {
                let st = HashState::parse(link);
                let unknown: Vec<String> =
                    st.unknown_keys(&known).into_iter().filter(|k| k != "ex" && k != "seed").collect();
                assert!(unknown.is_empty(), "{} seed {seed}: {link}: keys {unknown:?} unknown to the scene", e.id);
                let mut scene = (entry.make)();
                let mut notes = Vec::new();
                scene.read_state(&st, &mut notes);
                assert!(notes.is_empty(), "{} seed {seed}: {link}: {notes:?}", e.id);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn check_never_panics_on_any_answer(idx in 0usize..64, seed in any::<u64>(), text in ".{0,80}") {
        let all = exercise::all();
        let p = all[idx % all.len()].problem(seed);
        match p.check(&text) {
            Ok(v) => prop_assert!((0.0..=1.0).contains(&v.score) && v.correct == (v.score == 1.0)),
            Err(e) => prop_assert!(!e.part.is_empty() && !e.message.is_empty()),
        }
    }

    #[test]
    fn check_never_panics_on_spec_like_answers(
        idx in 0usize..64,
        seed in 0u64..1000,
        prefix in prop::sample::select(vec!["wxyz:", "xyzw:", "euler:xyz:", "euler-rad:ZXZ:", "axis-angle:", "rotvec:", "matrix:", "scene=gimbal&rot=", "scene=arcball&rot=", ""]),
        nums in prop::collection::vec(prop_oneof![any::<f64>(), -400.0f64..400.0], 0..10),
    ) {
        let all = exercise::all();
        let p = all[idx % all.len()].problem(seed);
        let body: Vec<String> = nums.iter().map(|x| x.to_string()).collect();
        let text = format!("{prefix}{}", body.join(","));
        if let Ok(v) = p.check(&text) {
            prop_assert!(v.score.is_finite() && (0.0..=1.0).contains(&v.score));
        }
    }
}

#[test]
fn cli_lists_the_exercises_as_json() {
    let o = run(&["exercises", "--json"]);
    assert!(o.status.success());
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let list = v.as_array().unwrap();
    assert_eq!(list.len(), exercise::all().len());
    assert!(list.len() >= 24);
    for e in list {
        for k in ["id", "scene", "kind", "answer", "slide", "title"] {
            assert!(e[k].is_string(), "{k} missing in {e}");
        }
        assert!(["make", "predict", "compute"].contains(&e["kind"].as_str().unwrap()));
        assert!(["rotation", "vector", "number", "choice", "state"].contains(&e["answer"].as_str().unwrap()));
    }
    let human = stdout(&run(&["exercises"]));
    assert!(human.contains("gimbal-lock") && human.contains("arcball-ghost"));
}

#[test]
fn cli_show_prints_an_answer_key_that_check_accepts() {
    for e in exercise::all() {
        let o = run(&["exercise", "show", e.id, "--seed", "11", "--json"]);
        assert!(o.status.success(), "{}", e.id);
        let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
        for k in ["id", "scene", "kind", "answer", "slide", "title", "question", "link", "solution"] {
            assert!(v[k].is_string(), "{}: {k} missing", e.id);
        }
        assert_eq!(v["seed"], 11);
        let link = v["link"].as_str().unwrap();
        assert!(link.starts_with(&format!("scene={}&", e.scene)) && link.ends_with(&format!("&ex={}&seed=11", e.id)));
        let sol = v["solution"].as_str().unwrap();
        let o = run(&["exercise", "check", e.id, "--seed", "11", sol]);
        assert_eq!(o.status.code(), Some(0), "{}: {sol}: {}", e.id, stdout(&o));
        assert!(stdout(&o).starts_with("correct"));
    }
}

#[test]
fn cli_check_exit_codes_and_how_far_off() {
    let o = run(&["exercise", "check", "euler-where", "--seed", "0", "1,1,1"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("away"), "{}", stdout(&o));
    let o = run(&["exercise", "check", "euler-where", "--seed", "0", "--json", "0.5,0.7071,0.5"]);
    assert_eq!(o.status.code(), Some(0));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["correct"], true);
    assert_eq!(v["score"], 1.0);
    let o = run(&["exercise", "check", "euler-where", "--seed", "0", "0.5,oops,0.5"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("component 2") && err.contains("not counted"), "{err}");
    let p = exercise::problem("quat-product", 4).unwrap();
    let o = run(&["exercise", "check", "quat-product", "--seed", "4", &p.near_miss()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("° away"), "{}", stdout(&o));
    for bad in [
        vec!["exercise", "check", "nope", "--seed", "1", "x"],
        vec!["exercise", "show", "gimbal-lock", "--seed", "-3"],
        vec!["exercise", "show", "gimbal-lock", "--seed", "1.5"],
        vec!["exercise", "sheet", "--seed", "1", "--scenes", "gimbal,nowhere"],
    ] {
        let o = run(&bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        assert!(!o.stderr.is_empty(), "{bad:?}");
    }
}

#[test]
fn cli_sheet_has_a_link_per_problem_and_an_answer_key() {
    let o = run(&["exercise", "sheet", "--seed", "3", "--scenes", "gimbal,slerp", "--base", "https://x.edu/rotlab/"]);
    assert!(o.status.success());
    let md = stdout(&o);
    let n = exercise::for_scene("gimbal").count() + exercise::for_scene("slerp").count();
    assert_eq!(md.matches("](https://x.edu/rotlab/#scene=").count(), 2 * n, "{md}");
    let (problems, key) = md.split_once("# Answer key").unwrap();
    assert_eq!(problems.matches("[Open in rotlab]").count(), n);
    assert_eq!(key.matches("**Answer:**").count(), n);
    assert!(!problems.contains("**Answer:**") && !md.contains("scene=euler"));
    for e in exercise::for_scene("gimbal") {
        assert!(key.contains(&format!("`{}`", e.problem(3).solution)), "{}", e.id);
    }
}

#[test]
fn cli_help_has_exercise_examples() {
    let h = stdout(&run(&["--help"]));
    assert!(h.contains("rotlab exercise show") && h.contains("rotlab exercise check"), "{h}");
    let h = stdout(&run(&["exercise", "check", "--help"]));
    assert!(h.contains("exits 0 when correct"), "{h}");
}

#[test]
fn the_engine_depends_only_on_math_and_spec() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/exercise");
    for f in std::fs::read_dir(&dir).unwrap() {
        let path = f.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        for layer in ["crate::render", "crate::ui", "crate::scenes", "crate::app", "crate::cli", "egui", "wgpu"] {
            assert!(!text.contains(layer), "{}: uses {layer}", path.display());
        }
    }
}

/// The quaternions a question prints, `(w, x, y, z)` or `wxyz:w,x,y,z`, signs as written.
fn quats_in(text: &str) -> Vec<[f64; 4]> {
    let nums = |s: &str| -> Option<[f64; 4]> {
        let v: Vec<f64> =
            s.split(',').map(|p| p.trim().replace('−', "-").parse::<f64>()).collect::<Result<_, _>>().ok()?;
        <[f64; 4]>::try_from(v).ok()
    };
    let mut out = Vec::new();
    for (i, _) in text.match_indices('(') {
        if let Some(end) = text[i + 1..].find(')') {
            out.extend(nums(&text[i + 1..i + 1 + end]));
        }
    }
    for (i, _) in text.match_indices("wxyz:") {
        let rest = &text[i + 5..];
        let end = rest.find(|c: char| !(c.is_ascii_digit() || ",.-e".contains(c))).unwrap_or(rest.len());
        out.extend(nums(rest[..end].trim_end_matches(['.', ','])));
    }
    out
}

/// After the reveal (answered or shown), the scene holds the question's own numbers and signs:
/// every quaternion the question prints is one the scene's state carries, sign for sign (so
/// its readouts, q0·q1 included, are the question's). (A make exercise's reveal puts the answer
/// where the student makes it: quat-other's q becomes −q there.)
#[test]
fn the_reveal_shows_the_questions_own_quaternions_sign_for_sign() {
    let mut checked = 0;
    for e in exercise::all().iter().filter(|e| e.kind != exercise::Kind::Make) {
        let entry = rotlab::scenes::REGISTRY.iter().find(|r| r.info.name == e.scene).unwrap();
        for seed in [0, 1, 2, 3, 7, 50, 634689] {
            let p = e.problem(seed);
            let asked = quats_in(&p.question);
            if asked.is_empty() {
                continue;
            }
            let mut scene = (entry.make)();
            scene.read_state(&HashState::parse(&p.reveal), &mut Vec::new());
            let mut st = HashState::new();
            scene.write_state(&mut st);
            let held: Vec<[f64; 4]> = st.iter().flat_map(|(_, v)| quats_in(v)).collect();
            for q in asked {
                let near = |h: &[f64; 4]| h.iter().zip(q).all(|(a, b)| (a - b).abs() < 6e-4);
                assert!(held.iter().any(near), "{} seed {seed}: {q:?} of the question is not in {st:?}", e.id);
                checked += 1;
            }
        }
    }
    assert!(checked > 50, "only {checked} quaternions checked");
}

/// The link carries the question, never its answer: its keys are the same whatever the answer
/// is (slerp-way's `long=1` belongs to the reveal), and the reveal, masked as the app masks
/// it while the question is open, is the link again.
#[test]
fn the_link_never_carries_the_answer_and_the_masked_reveal_is_the_link() {
    let sorted = |s: &HashState| {
        let mut v: Vec<(String, String)> = s.iter().map(|(k, v)| (k.to_owned(), v.to_owned())).collect();
        v.sort();
        v
    };
    for e in exercise::all() {
        let keys = |seed| HashState::parse(&e.problem(seed).link).keys().map(str::to_owned).collect::<Vec<_>>();
        let first = keys(1);
        for seed in 1..60 {
            let p = e.problem(seed);
            assert_eq!(keys(seed), first, "{} seed {seed}: the link's keys depend on the seed: {}", e.id, p.link);
            let mut reveal = HashState::parse(&p.reveal);
            p.mask_answer(&mut reveal);
            assert_eq!(sorted(&reveal), sorted(&HashState::parse(&p.link)), "{} seed {seed}", e.id);
        }
    }
}
