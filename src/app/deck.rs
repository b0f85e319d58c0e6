//! The deck player: a lecturer's own sequence of views (spec "Decks"), opened from a
//! `deck=1.DATA&step=S` link and played with PageDown / PageUp, Home / End, the step bar, Back
//! and Forward, and a parent page's `rotlab:goto`. A step in the scene of the view shown is
//! reached by a transition ([`crate::spec::deck::between`]), one in another scene by a cut.
//! Between steps the student may explore: the next step starts from wherever they are.

use crate::spec::deck::{Deck, between};
use crate::spec::hash::HashState;

/// Where a key asked the deck to go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Go {
    /// By `n` steps (PageDown +1, PageUp −1).
    By(i32),
    /// The first step (Home).
    First,
    /// The last step (End).
    Last,
}

/// A transition under way: from the view as it was to the step's view.
struct Move {
    from: HashState,
    to: HashState,
    /// Page time (s) it started, and its length (s).
    start: f64,
    length: f64,
}

/// The deck being played.
struct Playing {
    deck: Deck,
    /// The link's `deck=` value, as the address bar carries it.
    link: String,
    /// The step shown (index into `deck.steps`).
    at: usize,
    moving: Option<Move>,
}

/// What reading a state's `deck=` came to.
pub(super) enum Opened {
    /// The state names no deck (one that played stops), or one that does not read (the notes
    /// say why): the state is a plain view.
    NoDeck,
    /// Show this view now (the step's, with no transition).
    Cut(String),
    /// A transition to the step has started ([`DeckPlayer::frame`] draws it).
    Moving,
}

/// Whether this build plays decks. The page's does not yet: the reader (11 KB of gzip) and the
/// player (6 KB) are over its size budget (web/build.sh, issue 32); with this `false` the
/// compiler leaves all of it out of the wasm.
pub(crate) const PLAYS: bool = !cfg!(target_arch = "wasm32");

#[derive(Default)]
pub(super) struct DeckPlayer {
    playing: Option<Playing>,
}

impl DeckPlayer {
    /// Whether a deck plays.
    pub(super) fn is_playing(&self) -> bool {
        self.playing().is_some()
    }

    /// The deck playing (never, where this build plays none).
    fn playing(&self) -> Option<&Playing> {
        if PLAYS { self.playing.as_ref() } else { None }
    }

    fn playing_mut(&mut self) -> Option<&mut Playing> {
        if PLAYS { self.playing.as_mut() } else { None }
    }

    /// Reads `state`'s `deck=` (and `step=`): another deck starts at that step; the deck
    /// playing moves there from the view `current` (Back, Forward, an edited step), as PageDown
    /// would. Problems (a link that does not read, bad steps) are said in `notes`.
    pub(super) fn open(&mut self, state: &HashState, current: &str, now: f64, notes: &mut Vec<String>) -> Opened {
        let Some(link) = state.get("deck") else {
            self.playing = None;
            return Opened::NoDeck;
        };
        if !PLAYS {
            notes.push("this page does not play decks yet; the desktop app does (see docs/decks.md)".to_owned());
            return Opened::NoDeck;
        }
        let step = state.get("step").unwrap_or("1");
        if let Some(p) = self.playing_mut().filter(|p| p.link == link) {
            return match p.deck.step_index(step) {
                Some(target) => p.to(target, current, now).map_or(Opened::Moving, Opened::Cut),
                None => {
                    notes.push(format!("step={step}: the deck has no such step"));
                    Opened::Cut(step_view(&p.deck, p.at))
                }
            };
        }
        self.playing = None;
        if link.starts_with('@') {
            // A deck file by URL is the page's to fetch (it reads it into a `1.` link).
            notes.push("deck=@URL: this page cannot fetch deck files yet; use a deck=1. link".to_owned());
            return Opened::NoDeck;
        }
        let (deck, problems) = match Deck::from_link_value(link) {
            Ok(r) => r,
            Err(e) => {
                notes.push(e.to_string());
                return Opened::NoDeck;
            }
        };
        notes.extend(problems.iter().map(ToString::to_string));
        notes.extend(crate::scenes::deck::check(&deck));
        if deck.steps.is_empty() {
            notes.push("the deck has no step that plays".to_owned());
            return Opened::NoDeck;
        }
        let at = deck.step_index(step).unwrap_or_else(|| {
            notes.push(format!("step={step}: the deck has no such step (showing step 1)"));
            0
        });
        let view = step_view(&deck, at);
        self.playing = Some(Playing { deck, link: link.to_owned(), at, moving: None });
        Opened::Cut(view)
    }

    /// Moves as `go` asks from the view `current` (as it is now: where the student explored
    /// to). Returns the target's view when it is a cut (another scene, or
    /// a transition of 0 ms); a transition instead runs over the coming frames ([`Self::frame`]).
    /// `Err` says why it did not move (the deck's ends).
    pub(super) fn go(&mut self, go: Go, current: &str, now: f64) -> Result<Option<String>, &'static str> {
        let Some(p) = self.playing_mut() else { return Ok(None) };
        let last = p.deck.steps.len() - 1;
        let target = match go {
            Go::By(n) if n > 0 && p.at == last => return Err("The end of the deck: this is its last step."),
            Go::By(n) if n < 0 && p.at == 0 => return Err("The start of the deck: this is its first step."),
            Go::By(n) => p.at.saturating_add_signed(n as isize).min(last),
            Go::First => 0,
            Go::Last => last,
        };
        Ok(p.to(target, current, now))
    }

    /// Moves to step `s` (an id or a 1-based index: `rotlab:goto`), from the view `current`.
    pub(super) fn go_to(&mut self, s: &str, current: &str, now: f64) -> Result<Option<String>, String> {
        let Some(p) = self.playing_mut() else { return Err("rotlab:goto: no deck is playing".to_owned()) };
        let Some(target) = p.deck.step_index(s) else { return Err(format!("rotlab:goto: the deck has no step {s}")) };
        Ok(p.to(target, current, now))
    }

    /// The view for this frame while a transition runs, or `None` when none runs. The last
    /// frame is the step exactly, marked `true` (the app applies it whole: its notes, an
    /// exercise it opens).
    pub(super) fn frame(&mut self, now: f64) -> Option<(String, bool)> {
        let p = self.playing_mut()?;
        let m = p.moving.as_ref()?;
        let s = ((now - m.start) / m.length).clamp(0.0, 1.0);
        let view = between(&m.from, &m.to, ease(s)).to_hash_string();
        let done = s >= 1.0;
        if done {
            p.moving = None;
        }
        Some((view, done))
    }

    /// Whether a transition is under way (it needs the next frame).
    pub(super) fn is_moving(&self) -> bool {
        self.playing().is_some_and(|p| p.moving.is_some())
    }

    /// The student took the view elsewhere mid-transition (a drag, a key): it stops there.
    pub(super) fn stop_moving(&mut self) {
        if let Some(p) = self.playing_mut() {
            p.moving = None;
        }
    }

    /// The step shown, for the caption, the counter and the page's signals.
    pub(super) fn step(&self) -> Option<&crate::spec::deck::Step> {
        self.playing().map(|p| &p.deck.steps[p.at])
    }

    /// "Step 3 of 12 · title", and whether Previous and Next lead anywhere.
    pub(super) fn step_bar(&self) -> Option<super::steps::StepBar> {
        let p = self.playing()?;
        let n = p.deck.steps.len();
        let title = if p.deck.title.is_empty() { String::new() } else { format!(" · {}", p.deck.title) };
        Some(super::steps::StepBar {
            label: format!("Step {} of {n}{title}", p.at + 1),
            back: p.at > 0,
            next: p.at + 1 < n,
        })
    }

    /// The address bar while a deck plays: `deck=…&step=ID` (a reload resumes there).
    pub(super) fn write_keys(&self, state: &mut HashState) {
        if let Some(p) = self.playing() {
            state.set("deck", &p.link);
            state.set("step", &p.deck.steps[p.at].id);
        }
    }
}

impl Playing {
    /// To step `target` from the view `current`: a transition where both are in one scene and
    /// the step gives it time, else a cut (the step's view, returned).
    fn to(&mut self, target: usize, current: &str, now: f64) -> Option<String> {
        self.at = target;
        let view = step_view(&self.deck, target);
        let (from, to) = (HashState::parse(current), HashState::parse(&view));
        let ms = self.deck.steps[target].transition_ms;
        if ms == 0 || from.get("scene") != to.get("scene") {
            self.moving = None;
            return Some(view);
        }
        self.moving = Some(Move { from, to, start: now, length: f64::from(ms) / 1000.0 });
        None
    }
}

/// Step `i`'s view: its state, with the scene named (a state without one is the default scene).
fn step_view(deck: &Deck, i: usize) -> String {
    let mut state = HashState::parse(&deck.steps[i].state);
    if state.get("scene").is_none() {
        state.set("scene", crate::scenes::REGISTRY[crate::scenes::from_state(&state).0].info.name);
    }
    // The page's own keys are the link's, not a step's.
    for k in ["deck", "embed", "controls", "backend"] {
        state.remove(k);
    }
    state.to_hash_string()
}

/// Smooth start and stop (smoothstep), `s` in 0..1.
fn ease(s: f64) -> f64 {
    s * s * (3.0 - 2.0 * s)
}
