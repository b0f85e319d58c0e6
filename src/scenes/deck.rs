//! The built-in lecture walk as a deck (`rotlab deck builtin`): every step of every scene in
//! lecture order, each its scene's state at that step with the step's caption; a scene without
//! steps is one step at its defaults. PageDown walks the same sequence.

use super::REGISTRY;
use crate::spec::deck::{DEFAULT_TRANSITION_MS, Deck, MAX_CAPTION_CHARS, Step};
use crate::spec::hash::HashState;

/// The lecture, as a deck.
pub fn builtin() -> Deck {
    let mut steps = Vec::new();
    for e in REGISTRY {
        let mut scene = (e.make)();
        scene.read_state(&HashState::new(), &mut Vec::new());
        let n = scene.steps().len();
        for k in 0..n.max(1) {
            if n > 0 {
                scene.show_step(k);
            }
            let mut state = HashState::new();
            state.set("scene", e.info.name);
            scene.write_state(&mut state);
            let id = if n > 0 { format!("{}-{}", e.info.name, k + 1) } else { e.info.name.to_owned() };
            // A caption longer than a deck's is left out: the scene shows its own anyway.
            let caption = scene.caption();
            let fits = caption.chars().count() <= MAX_CAPTION_CHARS;
            steps.push(Step {
                id,
                state: state.to_hash_string(),
                caption: fits.then(|| caption.to_owned()),
                notes: None,
                transition_ms: DEFAULT_TRANSITION_MS,
            });
        }
    }
    Deck { title: "Representing Rotations (CS 445/645, lecture 21)".to_owned(), steps }
}

/// Problems of `deck`'s steps that only the scenes can see: a scene that does not exist, or
/// keys its scene reads as bad values. Each names the step (1-based index and id).
pub fn check(deck: &Deck) -> Vec<String> {
    let mut out = Vec::new();
    for (i, s) in deck.steps.iter().enumerate() {
        let state = HashState::parse(&s.state);
        let (index, issue) = super::from_state(&state);
        if let Some(e) = issue {
            out.push(format!("step {} ({}): {e}", i + 1, s.id));
            continue;
        }
        let mut scene = (REGISTRY[index].make)();
        let mut notes = Vec::new();
        scene.read_state(&state, &mut notes);
        out.extend(notes.into_iter().map(|n| format!("step {} ({}): {n}", i + 1, s.id)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_deck_is_every_step_of_every_scene_and_checks_clean() {
        let deck = builtin();
        let want: usize = REGISTRY.iter().map(|e| (e.make)().steps().len().max(1)).sum();
        assert_eq!(deck.steps.len(), want);
        assert!(check(&deck).is_empty(), "{:?}", check(&deck));
        let (again, problems) = Deck::parse(&deck.to_json()).expect("a deck");
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(again, deck);
    }

    #[test]
    fn a_step_of_no_scene_or_with_a_bad_value_is_named() {
        let deck = Deck {
            title: String::new(),
            steps: vec![
                Step { id: "a".into(), state: "scene=nowhere".into(), caption: None, notes: None, transition_ms: 0 },
                Step { id: "b".into(), state: "scene=slerp&t=7".into(), caption: None, notes: None, transition_ms: 0 },
            ],
        };
        let problems = check(&deck);
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems[0].starts_with("step 1 (a): "), "{problems:?}");
        assert!(problems[1].starts_with("step 2 (b): t="), "{problems:?}");
    }
}
