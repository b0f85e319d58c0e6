//! Fuzzes the deck reader (`Deck::parse` on a file's text, `Deck::from_link_value` on a link's
//! `deck=` value, and the scenes' check of every step read). Invariants: no panic; every step
//! read has a valid id, a caption within the limit and a transition within range; a deck read
//! writes out (file and link) and reads back the same.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotlab::spec::deck::{Deck, MAX_CAPTION_CHARS, MAX_TRANSITION_MS, is_step_id};

fn check(deck: &Deck) {
    for s in &deck.steps {
        assert!(is_step_id(&s.id), "bad id {:?} read", s.id);
        assert!(s.caption.as_ref().is_none_or(|c| c.chars().count() <= MAX_CAPTION_CHARS));
        assert!(s.transition_ms <= MAX_TRANSITION_MS);
    }
    let _ = rotlab::scenes::deck::check(deck);
    let again = Deck::parse(&deck.to_json()).expect("a deck's own file reads").0;
    assert_eq!(&again, deck, "file round trip");
    let linked = Deck::from_link_value(&deck.to_link_value()).expect("a deck's own link reads").0;
    assert_eq!(&linked, deck, "link round trip");
}

fuzz_target!(init: rotlab::check_fuzzing_build(), |data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok((deck, _)) = Deck::parse(&text) {
        check(&deck);
    }
    if let Ok((deck, _)) = Deck::from_link_value(&text) {
        check(&deck);
    }
});
