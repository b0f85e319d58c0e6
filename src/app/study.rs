//! The student's exercises in the app: the one open (`ex`, `seed` in the URL) and the progress
//! kept in this browser; answers typed, dragged or sent by a course page, each reported to it.
//! (The card and the records themselves are [`super::exercises`].)

use egui::{RichText, Ui};

use super::exercises::{self, Action, Progress, Session};
use super::host::Host;
use crate::spec::hash::HashState;
use crate::ui::Theme;

/// The caption while a predict or compute question is open (see [`Study::caption`]).
pub(super) const QUESTION_CAPTION: &str = "What the views show is explained here once you answer the question or show \
    its solution.";

#[derive(Default)]
pub(super) struct Study {
    /// The exercise being worked on, if any.
    pub exercise: Option<Session>,
    /// The student's progress in this browser.
    pub progress: Progress,
}

impl Study {
    /// The progress the host saved (none yet: a fresh record).
    pub(super) fn load(host: &mut dyn Host) -> Self {
        let progress = host.load_progress().map(|j| Progress::from_tree(&j)).unwrap_or_default();
        Self { exercise: None, progress }
    }

    /// Saves the progress through the host.
    pub(super) fn save(&self, host: &mut dyn Host) {
        host.save_progress(&self.progress.to_json());
    }

    /// `ex=ID&seed=N` in `state`: opens that exercise of scene `scene` (the one open already
    /// keeps its attempts), or says why not in `notes`; without `ex` none is open.
    pub(super) fn open(&mut self, state: &HashState, scene: &str, now: f64, notes: &mut Vec<String>) {
        match crate::exercise::from_hash(state) {
            None => self.exercise = None,
            Some(Err(e)) => {
                notes.push(e);
                self.exercise = None;
            }
            Some(Ok(p)) if p.scene != scene => {
                notes.push(format!("ex={}: an exercise of the {} scene, not this one", p.id, p.scene));
                self.exercise = None;
            }
            Some(Ok(p)) => {
                let graded = crate::exercise::graded_seed(state).unwrap_or_else(|e| {
                    notes.push(e);
                    None
                });
                let same = self.exercise.as_ref().is_some_and(|s| s.problem.id == p.id && s.problem.seed == p.seed);
                match self.exercise.as_mut() {
                    Some(s) if same => s.graded = graded,
                    _ => self.exercise = Some(Session::open(p, now, &self.progress, graded)),
                }
            }
        }
    }

    /// Whether an open question (see [`Session::is_open_question`]) hides the scene's readouts.
    pub(super) fn question_open(&self) -> bool {
        self.exercise.as_ref().is_some_and(Session::is_open_question)
    }

    /// The caption under the views: the scene's (`scene_caption`), or while a question is open a
    /// line saying where it went — a scene's caption is its lesson, which is what the question
    /// asks about (quat-product's trap, nlerp's fast middle, the slide's worked example).
    pub(super) fn caption(&self, scene_caption: &'static str) -> &'static str {
        if self.question_open() { QUESTION_CAPTION } else { scene_caption }
    }

    /// What a closed card leaves of the side panel while a question is open: a line saying
    /// where the scene's controls went. Returns whether it drew it (then the scene's panel is
    /// held back).
    pub(super) fn hold_back_panel(&self, ui: &mut Ui) -> bool {
        if self.question_open() {
            ui.label(
                RichText::new("The scene's controls and readouts come back once you answer or show the solution.")
                    .small(),
            );
        }
        self.question_open()
    }

    /// The open exercise's card, or scene `scene`'s exercises to open one; returns what was
    /// asked (an exercise to start is `Err(id)`).
    pub(super) fn card(&mut self, ui: &mut Ui, scene: &str, theme: &Theme) -> Option<Result<Action, &'static str>> {
        if let Some(s) = self.exercise.as_mut() {
            let a = exercises::card(ui, s, theme);
            ui.separator();
            a.map(Ok)
        } else {
            exercises::list(ui, scene, &self.progress).map(Err)
        }
    }

    /// Checks an answer to the open exercise, saves the progress and tells a course page.
    /// Returns the reveal's state when it was an open question answered right (predict, then
    /// see: the scene shows the solution with the question's own numbers).
    pub(super) fn submit(&mut self, answer: &str, now: f64, host: &mut dyn Host) -> Option<String> {
        let Some(s) = self.exercise.as_mut() else {
            let none = r#"{"type":"rotlab:exercise","error":"no exercise is open (open one with ex=ID&seed=N)"}"#;
            host.report_exercise(none);
            return None;
        };
        let was_open = s.is_open_question();
        let report = s.submit(answer, now, &mut self.progress);
        let reveal = (was_open && s.solved).then(|| s.problem.reveal.clone());
        self.save(host);
        host.report_exercise(&report);
        reveal
    }

    /// While a question is open: takes out of the scene's keys in `state` whatever answers it.
    pub(super) fn mask_answer(&self, state: &mut HashState) {
        if let Some(s) = self.exercise.as_ref().filter(|s| s.is_open_question()) {
            s.problem.mask_answer(state);
        }
    }

    /// The open exercise's keys: `ex`, `seed`, a lock and the graded seed beside a practice one.
    pub(super) fn write_keys(&self, state: &mut HashState) {
        let Some(s) = &self.exercise else { return };
        state.set("ex", s.problem.id);
        state.set("seed", &s.problem.seed.to_string());
        if let Some(g) = s.graded {
            state.set("lock", "1");
            if s.is_practice() {
                state.set("graded", &g.to_string());
            }
        }
    }

    /// The screen reader's line for the open exercise, if any.
    pub(super) fn describe(&self) -> Option<String> {
        self.exercise.as_ref().map(Session::describe)
    }
}

/// `state` with the keys its exercise (`ex=ID&seed=N`) sets the scene up with, where it does
/// not give them itself: a hand-written `#scene=gimbal&ex=gimbal-lock&seed=5` opens the scene
/// as the exercise's own link does, while a state the student has since moved keeps its values.
pub(super) fn with_exercise_setup(mut state: HashState) -> HashState {
    if let Some(Ok(p)) = crate::exercise::from_hash(&state) {
        let setup = HashState::parse(&p.link);
        for (k, v) in setup.iter() {
            if state.get(k).is_none() {
                state.set(k, v);
            }
        }
    }
    state
}

/// The link of exercise `link` (a new seed, the reveal, the graded one) as the page is set up
/// now (`page`: an embed stays an embed with its controls and backend), a lock kept on.
pub(super) fn link_as_set_up(link: &str, page: &super::keys::PageKeys, graded: Option<u64>) -> String {
    let mut state = HashState::parse(link);
    page.write(&mut state);
    if let Some(g) = graded {
        state.set("lock", "1");
        if state.get("seed").and_then(|s| crate::exercise::parse_seed(s).ok()) != Some(g) {
            state.set("graded", &g.to_string());
        }
    }
    state.to_hash_string()
}

/// The link exercise `action` leads to from session `s` (Another, the graded one, the reveal),
/// with the lock it keeps; `None` for actions that open no link.
pub(super) fn action_link(s: &Session, action: &Action) -> Option<(String, Option<u64>)> {
    let graded = s.graded;
    match action {
        Action::Reveal => Some((s.problem.reveal.clone(), graded)),
        Action::Another => {
            let mut next = crate::exercise::next_seed(s.problem.seed);
            if Some(next) == graded {
                next = crate::exercise::next_seed(next);
            }
            crate::exercise::problem(s.problem.id, next).ok().map(|p| (p.link, graded))
        }
        Action::Graded => graded.and_then(|g| crate::exercise::problem(s.problem.id, g).ok()).map(|p| (p.link, graded)),
        _ => None,
    }
}

/// The app's side of an exercise: opening one, what its card asked, an answer checked.
impl super::RotlabApp {
    /// Opens an exercise's own link (a new seed, the reveal, the graded one) as the page is set
    /// up now: an embed stays an embed with its controls and backend, a lock stays on.
    pub(super) fn open_exercise_link(&mut self, link: &str, graded: Option<u64>, now: f64) {
        self.apply_state(&link_as_set_up(link, &self.page, graded), now);
        self.new_entry = true;
    }

    /// Does what the exercise card asked.
    pub(super) fn exercise_action(&mut self, action: exercises::Action, now: f64) {
        use exercises::Action;
        let Some(s) = self.study.exercise.as_mut() else { return };
        let link = action_link(s, &action);
        match action {
            Action::Check(answer) => self.submit_answer(&answer, now),
            Action::CheckView => {
                let state = self.state_string();
                self.submit_answer(&state, now);
            }
            Action::Hint => {
                s.hint(&mut self.study.progress);
                self.study.save(self.host.as_mut());
            }
            Action::Reveal => {
                s.reveal(&mut self.study.progress);
                self.study.save(self.host.as_mut());
            }
            Action::Another | Action::Graded => {}
            Action::Close => self.study.exercise = None,
        }
        if let Some((link, graded)) = link {
            self.open_exercise_link(&link, graded, now);
        }
    }

    /// Checks an answer to the open exercise, saves the progress and tells a course page; a
    /// question just answered right shows its solution in the scene (only the scene's keys
    /// move: an embed stays an embed).
    pub(super) fn submit_answer(&mut self, answer: &str, now: f64) {
        if let Some(reveal) = self.study.submit(answer, now, self.host.as_mut()) {
            self.lecture.scene().read_state(&HashState::parse(&reveal), &mut Vec::new());
            self.new_entry = true;
        }
    }

    /// Opens exercise `id` of this scene with a fresh seed (from the list in the panel).
    pub(super) fn start_exercise(&mut self, id: &str, now: f64) {
        let seed = crate::exercise::next_seed((now * 1000.0) as u64 ^ self.frames);
        if let Ok(p) = crate::exercise::problem(id, seed) {
            self.open_exercise_link(&p.link, None, now);
        }
    }
}
