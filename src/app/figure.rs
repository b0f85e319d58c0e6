//! This figure's life on a course page of many (the page's side is web/figure.js): the poster the
//! page asks for before it may release the embed, and the work the state string does not hold
//! (the answer being typed), kept by the host so that a released or restarted embed comes back
//! as the student left it.

use super::exercises::Session;
use super::host::Host;
use super::study::Study;

/// The first line of the kept text: what reads it knows the rest ("id seed", then the answer).
const EXTRA_TAG: &str = "rotlab-extra 1";

/// What a restart needs beyond the state string, as text: the open exercise and its answer
/// box, or nothing. (Plain lines rather than JSON: this is all of it, and the wasm stays small.)
fn extra_of(exercise: Option<&Session>) -> String {
    match exercise {
        Some(s) if !s.answer.is_empty() => format!("{EXTRA_TAG}\n{} {}\n{}", s.problem.id, s.problem.seed, s.answer),
        _ => String::new(),
    }
}

#[derive(Default)]
pub(super) struct Figure {
    /// The text last handed to the host (handed again only when it changes).
    saved: String,
}

impl Figure {
    /// Puts back what the host kept for this figure (after the state string has been applied):
    /// the answer being typed, when the same exercise is open again. A record this build cannot
    /// read is only a lost draft, never an error to show.
    pub(super) fn restore(&mut self, host: &mut dyn Host, study: &mut Study) {
        let Some(text) = host.load_extra() else { return };
        let mut lines = text.splitn(3, '\n');
        let (Some(EXTRA_TAG), Some(which), Some(answer)) = (lines.next(), lines.next(), lines.next()) else { return };
        if let Some(s) = study.exercise.as_mut()
            && which == format!("{} {}", s.problem.id, s.problem.seed)
            && s.answer.is_empty()
        {
            answer.clone_into(&mut s.answer);
        }
        self.saved = extra_of(study.exercise.as_ref());
    }

    /// Once per frame: keeps the extra state with the host whenever it changes. Returns true
    /// when the page asked for a poster (the app then renders one, see `Export::start_poster`).
    pub(super) fn frame(&mut self, host: &mut dyn Host, study: &Study) -> bool {
        let text = extra_of(study.exercise.as_ref());
        if text != self.saved {
            host.save_extra(&text);
            self.saved = text;
        }
        host.take_poster_request()
    }
}
