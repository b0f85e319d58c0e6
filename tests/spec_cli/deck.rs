//! Decks: the file ↔ link round trip (a property), and `rotlab deck` end to end: check names
//! each bad step and exits 2, link and builtin print what the page reads, export writes pages
//! that embed every step.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use std::process::{Command, Output};

use proptest::prelude::*;
use rotlab::spec::deck::{Deck, Step};

fn rotlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rotlab")).args(args).output().expect("run rotlab")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn write_temp(name: &str, body: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotlab-deck-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

fn step() -> impl Strategy<Value = Step> {
    (
        "[a-z0-9-]{1,40}",
        "scene=(gimbal|slerp|euler)&t=0\\.[0-9]{1,3}",
        proptest::option::of("[ -~θ°²]{0,120}"),
        proptest::option::of("\\PC{0,80}"),
        0u32..=10_000,
    )
        .prop_map(|(id, state, caption, notes, transition_ms)| Step { id, state, caption, notes, transition_ms })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn a_deck_reads_back_the_same_from_its_file_and_from_its_link(
        title in "\\PC{0,60}",
        steps in proptest::collection::vec(step(), 0..12),
    ) {
        // Ids are unique in a deck: keep the first of each.
        let mut seen = std::collections::HashSet::new();
        let steps: Vec<Step> = steps.into_iter().filter(|s| seen.insert(s.id.clone())).collect();
        let deck = Deck { title, steps };
        let (from_file, problems) = Deck::parse(&deck.to_json()).expect("its file reads");
        prop_assert!(problems.is_empty(), "{:?}", problems);
        prop_assert_eq!(&from_file, &deck);
        let (from_link, problems) = Deck::from_link_value(&deck.to_link_value()).expect("its link reads");
        prop_assert!(problems.is_empty());
        prop_assert_eq!(from_link, deck);
    }
}

#[test]
fn check_names_every_bad_step_and_the_good_ones_still_link() {
    let file = write_temp(
        "mixed.rotlab.json",
        r#"{"rotlab_deck": 1, "title": "Mixed", "steps": [
            {"id": "good", "state": "scene=gimbal&rot=euler:XYZ:30,90,20&seq=XYZ"},
            {"id": "nowhere", "state": "scene=atlantis"},
            {"id": "bad-t", "state": "scene=slerp&t=2"},
            {"id": "BAD", "state": "scene=slerp"}]}"#,
    );
    let o = rotlab(&["deck", "check", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 3, "{err}");
    assert!(lines.iter().any(|l| l.contains("step 4 (BAD): the id must be")), "{err}");
    assert!(lines.iter().any(|l| l.contains("step 2 (nowhere): ")), "{err}");
    assert!(lines.iter().any(|l| l.contains("step 3 (bad-t): t=")), "{err}");
    // The link keeps what plays: the good step and the one whose t falls back.
    let o = rotlab(&["deck", "link", file.to_str().unwrap(), "--base", "https://example.edu/rotlab/"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let link = text(&o.stdout);
    let value = link.trim().strip_prefix("https://example.edu/rotlab/#deck=").expect("the page link");
    let (deck, _) = Deck::from_link_value(value).expect("reads");
    assert_eq!(deck.steps.iter().map(|s| s.id.as_str()).collect::<Vec<_>>(), ["good", "bad-t"]);
}

#[test]
fn what_is_no_deck_is_a_usage_error_never_a_panic() {
    for body in ["", "not json", "{}", r#"{"rotlab_deck": 9, "steps": []}"#] {
        let file = write_temp("bad.rotlab.json", body);
        let o = rotlab(&["deck", "check", file.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{body:?}: {}", text(&o.stderr));
        assert!(text(&o.stderr).contains("not a rotlab deck"), "{body:?}: {}", text(&o.stderr));
    }
    let o = rotlab(&["deck", "check", "/nonexistent/deck.rotlab.json"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn the_builtin_deck_checks_clean_and_exports_an_embed_per_step() {
    let o = rotlab(&["deck", "builtin"]);
    assert_eq!(o.status.code(), Some(0));
    let json = text(&o.stdout);
    let (deck, problems) = Deck::parse(&json).expect("the builtin deck reads");
    assert!(problems.is_empty());
    let n: usize = rotlab::scenes::REGISTRY.iter().map(|e| (e.make)().steps().len().max(1)).sum();
    assert_eq!(deck.steps.len(), n, "every step of every scene");
    let file = write_temp("builtin.rotlab.json", &json);
    let f = file.to_str().unwrap();
    assert_eq!(rotlab(&["deck", "check", f]).status.code(), Some(0));
    for (to, marker) in [("revealjs", "<section data-rotlab-step="), ("markdown", "<iframe src=")] {
        let o = rotlab(&["deck", "export", f, "--to", to, "--base", "https://x.test/r/"]);
        assert_eq!(o.status.code(), Some(0), "{to}: {}", text(&o.stderr));
        let page = text(&o.stdout);
        assert_eq!(page.matches(marker).count(), n, "{to}");
        assert_eq!(page.matches("https://x.test/r/#deck=1.").count(), n, "{to}");
        for s in &deck.steps {
            assert!(page.contains(&format!("step={}&amp;embed=1", s.id)), "{to}: {}", s.id);
        }
    }
}
