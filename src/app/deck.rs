//! The deck player: a lecturer's own sequence of views (spec "Decks"), opened from a
//! `deck=1.DATA&step=S` link and played with PageDown / PageUp, Home / End, the step bar, Back
//! and Forward, and a parent page's `rotlab:goto`. A step in the scene of the view shown is
//! reached by a transition ([`crate::spec::deck::between`]), one in another scene by a cut.
//! Between steps the student may explore: the next step starts from wherever they are.
//! The lecture's own walk (no deck playing) moves between a scene's steps the same way
//! ([`DeckPlayer::glide`]): one step model, whether the steps are a deck's or the scenes'.

use egui::Ui;

use super::host::DeckFetch;
use crate::scenes;
use crate::spec::deck::{Deck, between};
use crate::spec::hash::HashState;
use crate::ui::viewport::ViewCameras;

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
    /// `to` as text: where the move is heading (the address bar's, while it runs).
    target: String,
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
    /// The deck is still being read (the page inflates or fetches it): the view stays as it is
    /// and the state is opened again once it has ([`DeckPlayer::waiting`]).
    Waiting,
}

#[derive(Default)]
pub(super) struct DeckPlayer {
    playing: Option<Playing>,
    /// The transition under way (a deck's, or the lecture walk's within a scene).
    moving: Option<Move>,
    /// A state whose deck is still being read: the address bar keeps it meanwhile.
    waiting: Option<String>,
}

impl DeckPlayer {
    /// Whether a deck plays.
    pub(super) fn is_playing(&self) -> bool {
        self.playing.is_some()
    }

    /// The state (URL-hash text) waiting for its deck to be read, if any.
    pub(super) fn waiting(&self) -> Option<&str> {
        self.waiting.as_deref()
    }

    /// Reads `state` (whose text is `text`)'s `deck=` (and `step=`) through `read`: another
    /// deck starts at that step; the deck playing moves there from the view `current` (Back,
    /// Forward, an edited step), as PageDown would. Problems (a link that does not read, bad
    /// steps) are said in `notes`.
    pub(super) fn open(
        &mut self,
        (state, text): (&HashState, &str),
        current: &str,
        now: f64,
        read: &mut dyn FnMut(&str) -> DeckFetch,
        notes: &mut Vec<String>,
    ) -> Opened {
        self.waiting = None;
        // Whatever the state is, it takes the place of a move under way (Back, a parent's set).
        self.moving = None;
        let Some(link) = state.get("deck") else {
            self.playing = None;
            return Opened::NoDeck;
        };
        let step = state.get("step").unwrap_or("1");
        if let Some(p) = self.playing.as_mut().filter(|p| p.link == link) {
            return match p.deck.step_index(step) {
                Some(target) => {
                    let (view, ms) = p.to(target);
                    self.glide(current, view, ms, now).map_or(Opened::Moving, Opened::Cut)
                }
                None => {
                    notes.push(format!("step={step}: the deck has no such step"));
                    Opened::Cut(step_view(&p.deck, p.at))
                }
            };
        }
        self.playing = None;
        let json = match read(link) {
            DeckFetch::Pending => {
                self.waiting = Some(text.to_owned());
                return Opened::Waiting;
            }
            DeckFetch::Ready(r) => r,
        };
        let (deck, problems) = match json.and_then(|j| Deck::from_json(&j)) {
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
        self.playing = Some(Playing { deck, link: link.to_owned(), at });
        Opened::Cut(view)
    }

    /// Moves as `go` asks from the view `current` (as it is now: where the student explored
    /// to). Returns the target's view when it is a cut (another scene, or
    /// a transition of 0 ms); a transition instead runs over the coming frames ([`Self::frame`]).
    /// `Err` says why it did not move (the deck's ends).
    pub(super) fn go(&mut self, go: Go, current: &str, now: f64) -> Result<Option<String>, &'static str> {
        let Some(p) = self.playing.as_mut() else { return Ok(None) };
        let last = p.deck.steps.len() - 1;
        let target = match go {
            Go::By(n) if n > 0 && p.at == last => return Err("The end of the deck: this is its last step."),
            Go::By(n) if n < 0 && p.at == 0 => return Err("The start of the deck: this is its first step."),
            Go::By(n) => p.at.saturating_add_signed(n as isize).min(last),
            Go::First => 0,
            Go::Last => last,
        };
        let (view, ms) = p.to(target);
        Ok(self.glide(current, view, ms, now))
    }

    /// Moves to step `s` (an id or a 1-based index: `rotlab:goto`), from the view `current`.
    pub(super) fn go_to(&mut self, s: &str, current: &str, now: f64) -> Result<Option<String>, String> {
        let Some(p) = self.playing.as_mut() else { return Err("rotlab:goto: no deck is playing".to_owned()) };
        let Some(target) = p.deck.step_index(s) else { return Err(format!("rotlab:goto: the deck has no step {s}")) };
        let (view, ms) = p.to(target);
        Ok(self.glide(current, view, ms, now))
    }

    /// From the view `current` to the view `view` over `ms` milliseconds where both are in one
    /// scene (the coming frames draw it, [`Self::frame`]); else, or at 0 ms, a cut: `view` is
    /// returned for the caller to show now.
    pub(super) fn glide(&mut self, current: &str, view: String, ms: u32, now: f64) -> Option<String> {
        let (from, to) = (HashState::parse(current), HashState::parse(&view));
        if ms == 0 || from.get("scene") != to.get("scene") {
            self.moving = None;
            return Some(view);
        }
        self.moving = Some(Move { from, to, target: view, start: now, length: f64::from(ms) / 1000.0 });
        None
    }

    /// The view for this frame while a transition runs, or `None` when none runs. The last
    /// frame is the step exactly, marked `true` (a deck's step the app then applies whole: its
    /// notes, an exercise it opens).
    pub(super) fn frame(&mut self, now: f64) -> Option<(String, bool)> {
        let m = self.moving.as_ref()?;
        let s = ((now - m.start) / m.length).clamp(0.0, 1.0);
        let view = between(&m.from, &m.to, ease(s)).to_hash_string();
        let done = s >= 1.0;
        if done {
            self.moving = None;
        }
        Some((view, done))
    }

    /// Whether a transition is under way (it needs the next frame).
    pub(super) fn is_moving(&self) -> bool {
        self.moving.is_some()
    }

    /// Whether the lecture's own walk (no deck playing) is on its way to a step.
    pub(super) fn is_walking(&self) -> bool {
        self.moving.is_some() && self.playing.is_none()
    }

    /// Where the transition under way is heading (its last view), if one runs.
    pub(super) fn heading(&self) -> Option<&str> {
        self.moving.as_ref().map(|m| m.target.as_str())
    }

    /// The student took the view elsewhere mid-transition (a drag, a key): it stops there.
    pub(super) fn stop_moving(&mut self) {
        self.moving = None;
    }

    /// The deck playing, if one does.
    pub(super) fn deck(&self) -> Option<&Deck> {
        self.playing.as_ref().map(|p| &p.deck)
    }

    /// The step shown, for the caption, the counter and the page's signals.
    pub(super) fn step(&self) -> Option<&crate::spec::deck::Step> {
        self.playing.as_ref().map(|p| &p.deck.steps[p.at])
    }

    /// "Step 3 of 12 · title", and whether Previous and Next lead anywhere.
    pub(super) fn step_bar(&self) -> Option<super::steps::StepBar> {
        let p = self.playing.as_ref()?;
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
        if let Some(p) = self.playing.as_ref() {
            state.set("deck", &p.link);
            state.set("step", &p.deck.steps[p.at].id);
        }
    }
}

impl Playing {
    /// To step `target`: its view, and the time the move there takes (going back, the step
    /// left gives it: Back is the move forward played in reverse).
    fn to(&mut self, target: usize) -> (String, u32) {
        let timed = if target < self.at { target + 1 } else { target };
        self.at = target;
        (step_view(&self.deck, target), self.deck.steps[timed].transition_ms)
    }
}

/// Step `i`'s view: its state, with the scene named (a state without one is the default scene).
fn step_view(deck: &Deck, i: usize) -> String {
    let mut state = HashState::parse(&deck.steps[i].state);
    if state.get("scene").is_none() {
        state.set("scene", crate::scenes::REGISTRY[crate::scenes::from_state(&state).0].info.name);
    }
    // The page's own keys are the link's, not a step's.
    for k in super::deck_editor::PAGE_KEYS {
        state.remove(k);
    }
    state.to_hash_string()
}

/// Smooth start and stop (smoothstep), `s` in 0..1.
fn ease(s: f64) -> f64 {
    s * s * (3.0 - 2.0 * s)
}

/// The app's side of the deck: reading a deck's file or link for the editor, a frame of the
/// player (a transition, a parent's `rotlab:goto`), and a step's view applied.
impl super::RotlabApp {
    /// One frame of a deck's transition: the scene's keys and the cameras as the move has
    /// them now (no notes: the ends were checked when the deck was read).
    pub(super) fn show_moving(&mut self, view: &str) {
        let state = HashState::parse(view);
        let (scene, _) = scenes::from_state(&state);
        let cameras = ViewCameras::from_keys(&state, &mut Vec::new());
        if self.lecture.open(scene, cameras, &state, &mut Vec::new()) {
            self.left_scene();
        }
    }

    /// A deck file picked or dropped on the window opens in the deck editor. (The page takes
    /// drops itself, web/deck.js, as the browser reads a dropped file only asynchronously.)
    pub(super) fn deck_files(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        let mut files: Vec<(String, Option<String>)> = ctx.input(|i| {
            let name = |f: &egui::DroppedFileHandle| f.path().file_name().map(|n| n.to_string_lossy().into_owned());
            let text = |f: &egui::DroppedFileHandle| f.bytes().ok().and_then(|b| String::from_utf8(b).ok());
            i.raw.dropped_files.iter().map(|f| (name(f).unwrap_or_default(), text(f))).collect()
        });
        #[cfg(target_arch = "wasm32")]
        let mut files: Vec<(String, Option<String>)> = {
            let _ = ctx;
            Vec::new()
        };
        files.extend(self.host.take_picked_file().map(|(name, text)| (name, Some(text))));
        for (name, text) in files {
            let json = text.as_deref().and_then(|t| self.host.parse_json(t));
            self.deck_editor.open_file(if name.is_empty() { "the file" } else { &name }, json);
            self.deck_editor.window_open = true;
        }
    }

    /// The deck editor's link, once the host has made it (Copy, Play).
    pub(super) fn deck_link(&mut self, ctx: &egui::Context) {
        if self.deck_editor.pending_link.is_none() {
            return;
        }
        match self.host.deck_link(&self.deck_editor.draft.to_link_json()) {
            Some(value) => {
                let page = self.host.page_url();
                if let Some(c) = self.deck_editor.link_made(ctx, &value, page) {
                    self.commands.push(c);
                    ctx.request_repaint();
                }
            }
            // The host asks for a repaint when it is made; this is its backstop.
            None => ctx.request_repaint_after(std::time::Duration::from_millis(100)),
        }
    }

    /// The deck's part of a frame: a parent page's `rotlab:goto`, and the transition under way
    /// (a press or drag in the view stops it where it is: the student takes over).
    pub(super) fn deck_frame(&mut self, ui: &Ui, now: f64) {
        if let Some(text) = self.deck.waiting().map(str::to_owned) {
            self.apply_state(&text, now);
            if self.deck.waiting().is_some() {
                // The host asks for a repaint when the read ends; this is its backstop.
                ui.ctx().request_repaint_after(std::time::Duration::from_millis(100));
                return;
            }
        }
        if let Some(step) = self.host.take_goto() {
            let current = self.state_string();
            match self.deck.go_to(&step, &current, now) {
                Ok(cut) => self.deck_moved(cut, now),
                Err(e) => self.host.warn(&e),
            }
        }
        if self.deck.is_moving() && ui.input(|i| i.pointer.any_pressed() || i.pointer.is_decidedly_dragging()) {
            self.deck.stop_moving();
        }
        match self.deck.frame(now) {
            Some((step, true)) if self.deck.is_playing() => self.apply_step_view(&step, now),
            // The lecture walk's last frame is its step's view; nothing else of the page changes.
            Some((view, _)) => self.show_moving(&view),
            None => return,
        }
        ui.ctx().request_repaint();
    }

    /// After the deck moved to a step: a cut shows its view now (a transition runs from the
    /// next frame); either is a new history entry.
    pub(super) fn deck_moved(&mut self, cut: Option<String>, now: f64) {
        if let Some(view) = cut {
            self.apply_step_view(&view, now);
        }
        self.new_entry = true;
    }

    /// A deck step's view applied whole, with the page's own keys (an embed stays an embed).
    pub(super) fn apply_step_view(&mut self, view: &str, now: f64) {
        let mut state = HashState::parse(view);
        self.page.write(&mut state);
        self.apply_view(state, now, Vec::new());
    }

    /// A deck key (PageDown, Home, …): on through the deck, or a note at its ends.
    pub(super) fn deck_go(&mut self, go: Go, now: f64) {
        if !self.deck.is_playing() {
            return;
        }
        let current = self.state_string();
        match self.deck.go(go, &current, now) {
            Ok(cut) => self.deck_moved(cut, now),
            Err(end) => self.notes.say(end, now, 4.0),
        }
    }
}
