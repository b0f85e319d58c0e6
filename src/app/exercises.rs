//! The exercises in the page: the open one (its answer box, checks, hints and reveal), the
//! student's progress in this browser, and the report a course page hears for every attempt.
//! The checking itself is `crate::exercise`'s, the same code the CLI's answer key uses.

use crate::exercise::{self, AnswerError, AnswerKind, Problem, Target, Verdict};
use crate::ui::Theme;
use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One exercise being worked on.
pub struct Session {
    pub problem: Problem,
    /// The answer box's text.
    pub answer: String,
    /// Answers that parsed (an answer that does not parse is no attempt).
    pub attempts: u32,
    pub solved: bool,
    /// Hints shown: 0, 1 or 2.
    pub hints: usize,
    /// The solution was shown in the scene.
    pub revealed: bool,
    /// The last answer's verdict, or why it did not parse.
    pub last: Option<Result<Verdict, AnswerError>>,
    /// For an exercise answered in the view: the state last measured and how far it is.
    pub live: Option<(String, Verdict)>,
    /// App time when it was opened (seconds).
    pub opened: f64,
    /// Solved in this browser before it was opened (the progress): the card keeps its ✓ over
    /// a reload or another visit.
    pub solved_before: bool,
}

/// A `rotlab:exercise` message: what a course page records of one attempt.
#[derive(Serialize)]
struct Report<'a> {
    #[serde(rename = "type")]
    kind: &'static str,
    id: &'a str,
    seed: u64,
    solved: bool,
    attempts: u32,
    answer: &'a str,
    score: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

impl Session {
    pub fn new(problem: Problem, now: f64) -> Self {
        Self {
            problem,
            answer: String::new(),
            attempts: 0,
            solved: false,
            hints: 0,
            revealed: false,
            last: None,
            live: None,
            opened: now,
            solved_before: false,
        }
    }

    /// A question still open: predicted or computed, not yet answered right nor shown. The
    /// scene's readouts would give it away until then.
    pub fn is_open_question(&self) -> bool {
        self.problem.kind != exercise::Kind::Make && !self.solved && !self.revealed
    }

    /// Whether the answer is the scene's own state (the student works in the view).
    pub fn answered_in_view(&self) -> bool {
        self.problem.answer == AnswerKind::State
    }

    /// Checks `answer` (typed, the view's state, or sent by a course page): one that parses is
    /// an attempt and is recorded in `progress`. Returns the `rotlab:exercise` message (JSON).
    pub fn submit(&mut self, answer: &str, now: f64, progress: &mut Progress) -> String {
        let result = self.problem.check(answer);
        let error = match &result {
            Ok(v) => {
                self.attempts += 1;
                self.solved |= v.correct;
                progress.record(self.problem.id, v.correct, now - self.opened);
                None
            }
            Err(e) => Some(e.to_string()),
        };
        let score = result.as_ref().map_or(0.0, |v| v.score);
        let report = Report {
            kind: "rotlab:exercise",
            id: self.problem.id,
            seed: self.problem.seed,
            solved: self.solved,
            attempts: self.attempts,
            answer,
            score,
            error,
        };
        self.last = Some(result);
        serde_json::to_string(&report).unwrap_or_default()
    }

    /// Measures the view's `state` (for an exercise answered in the view), when it changed: the
    /// live "how far" readout. Not an attempt.
    pub fn measure(&mut self, state: &str) {
        if !self.answered_in_view() || self.live.as_ref().is_some_and(|(s, _)| s == state) {
            return;
        }
        self.live = self.problem.check(state).ok().map(|v| (state.to_owned(), v));
    }

    /// The question and where the student stands, in words (for screen readers).
    pub fn describe(&self) -> String {
        let mut s = format!("Exercise: {} {}", self.problem.title, self.problem.question);
        if self.solved_before && !self.solved {
            s.push_str(" (Solved before in this browser.)");
        }
        match &self.last {
            // How far off too, as the card says it: "incorrect" alone gives nothing to go on.
            Some(Ok(v)) => s.push_str(&format!(" Last answer: {}", verdict_line(v))),
            Some(Err(e)) => s.push_str(&format!(" The answer did not parse: {e}.")),
            None => {}
        }
        s
    }
}

/// The live line under an exercise answered in the view: where the view stands now, and
/// whether that is the answer (true: in the text colour). Once solved it never says "not
/// yet": moving on after a ✓ is exploring, not a wrong answer.
pub fn live_line(s: &Session) -> Option<(String, bool)> {
    let (_, v) = s.live.as_ref()?;
    let how = v.off_by.as_deref().map_or(String::new(), |o| format!(" ({o})"));
    Some(if v.correct {
        ("The view is there now.".to_owned(), true)
    } else if s.solved {
        (format!("Solved; the view has moved on since{how}."), false)
    } else {
        (format!("Not yet{how}."), false)
    })
}

/// A verdict in one line, for the card and the screen reader alike: "✓ Correct: it matches.",
/// "✗ Not yet: 173° away.". The checker's bare words ("incorrect", "not yet") only repeat the
/// mark and are left out; its reasons (a trap's, "turn only the middle ring") are kept.
pub fn verdict_line(v: &Verdict) -> String {
    let mark = if v.correct { "✓ Correct" } else { "✗ Not yet" };
    let reason = v.message.strip_prefix("correct: ").unwrap_or(&v.message);
    let bare = ["correct", "incorrect", "not yet", "not locked yet"].contains(&reason);
    let parts: Vec<&str> = [(!bare).then_some(reason), v.off_by.as_deref()].into_iter().flatten().collect();
    if parts.is_empty() { format!("{mark}.") } else { format!("{mark}: {}.", parts.join("; ")) }
}

/// Per exercise id: solved, attempts and time spent, kept in this browser (localStorage).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    pub exercises: BTreeMap<String, Entry>,
    /// Scenes opened at least once (the route's ✓).
    #[serde(default)]
    pub visited: std::collections::BTreeSet<String>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    pub solved: bool,
    pub attempts: u32,
    /// Seconds from opening to the last attempt, summed over sessions.
    pub seconds: f64,
}

impl Progress {
    /// Progress saved as JSON; anything unreadable starts afresh (a note is not worth it).
    pub fn from_json(json: &str) -> Self {
        serde_json::from_str(json).unwrap_or_default()
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    fn record(&mut self, id: &str, correct: bool, seconds: f64) {
        let e = self.exercises.entry(id.to_owned()).or_default();
        e.attempts += 1;
        e.solved |= correct;
        if seconds.is_finite() && seconds > 0.0 {
            e.seconds = seconds;
        }
    }

    pub fn is_solved(&self, id: &str) -> bool {
        self.exercises.get(id).is_some_and(|e| e.solved)
    }

    /// "3 of 29 solved".
    pub fn summary(&self) -> String {
        let solved = exercise::all().iter().filter(|e| self.is_solved(e.id)).count();
        format!("{solved} of {} solved", exercise::all().len())
    }
}

/// What the student asked for on the card.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Check this answer (the box's text, or the view's state).
    Check(String),
    /// Check the view as it is now.
    CheckView,
    Hint,
    Reveal,
    Another,
    Close,
}

/// The open exercise: question, answer box (or the options, or "Check my view"), the result
/// with how far off, hints and the reveal.
pub fn card(ui: &mut Ui, s: &mut Session, theme: &Theme) -> Option<Action> {
    let mut action = None;
    let p = &s.problem;
    ui.horizontal(|ui| {
        let done = if s.solved || s.solved_before { "✓ " } else { "" };
        ui.label(RichText::new(format!("{done}Exercise: {}", p.title)).strong());
        if target_button(ui, "Close").on_hover_text("Close the exercise (the scene stays)").clicked() {
            action = Some(Action::Close);
        }
    });
    ui.label(RichText::new(format!("{} · slide “{}” · seed {}", p.kind.name(), p.slide, p.seed)).small());
    ui.label(&p.question);
    match (p.answer, p.target()) {
        (AnswerKind::State, _) => {
            if let Some((text, strong)) = live_line(s) {
                ui.label(RichText::new(text).color(if strong { theme.text() } else { theme.ink(theme.faint()) }));
            }
            if target_button(ui, "Check my view").on_hover_text("Counts as an attempt").clicked() {
                action = Some(Action::CheckView);
            }
        }
        (AnswerKind::Choice, Target::Choice { options, .. }) => {
            ui.horizontal_wrapped(|ui| {
                for o in options {
                    if target_button(ui, o).clicked() {
                        action = Some(Action::Check((*o).to_owned()));
                    }
                }
            });
        }
        (kind, _) => {
            let hint = match kind {
                AnswerKind::Rotation => "any form: wxyz:…, euler:xyz:…, axis-angle:…, matrix:…",
                AnswerKind::Vector => "x,y,z",
                _ => "a number",
            };
            ui.horizontal(|ui| {
                let edit = ui.add(
                    egui::TextEdit::singleline(&mut s.answer)
                        .hint_text(hint)
                        .desired_width((ui.available_width() - 70.0).max(80.0)),
                );
                let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if target_button(ui, "Check").clicked() || enter {
                    action = Some(Action::Check(s.answer.clone()));
                }
            });
        }
    }
    match &s.last {
        Some(Ok(v)) => {
            ui.label(RichText::new(verdict_line(v)).strong());
        }
        Some(Err(e)) => {
            ui.label(
                RichText::new(format!("Could not read the answer: {e}. (Not counted.)"))
                    .color(theme.ink(theme.warning())),
            );
        }
        None => {}
    }
    if s.attempts > 0 {
        ui.label(RichText::new(format!("{} attempt{}", s.attempts, if s.attempts == 1 { "" } else { "s" })).small());
    }
    for level in 1..=s.hints {
        ui.label(format!("Hint {level}: {}", p.hint(level)));
    }
    if s.revealed {
        ui.label(RichText::new(format!("Solution: {}", p.solution)).monospace());
        ui.label(&p.why);
    }
    ui.horizontal_wrapped(|ui| {
        if s.hints < 2 && target_button(ui, if s.hints == 0 { "Hint" } else { "Another hint" }).clicked() {
            action = Some(Action::Hint);
        }
        if !s.revealed
            && target_button(ui, "Show the solution").on_hover_text("Sets the scene to it, and says why").clicked()
        {
            action = Some(Action::Reveal);
        }
        if target_button(ui, "Another one").on_hover_text("The same exercise with new numbers").clicked() {
            action = Some(Action::Another);
        }
    });
    action
}

/// A card button at least as wide as it is tall: the style's height is the target size
/// (spec/visual.md: 44 px on touch layouts), and "Hint" or "+x" alone would be narrower.
fn target_button(ui: &mut Ui, text: &str) -> egui::Response {
    let side = ui.spacing().interact_size.y;
    ui.add(egui::Button::new(text).min_size(egui::vec2(side, side)))
}

/// The scene's exercises, ✓ where solved in this browser; returns the one to open.
pub fn list(ui: &mut Ui, scene: &str, progress: &Progress) -> Option<&'static str> {
    let mut open = None;
    let exercises: Vec<_> = exercise::for_scene(scene).collect();
    if exercises.is_empty() {
        return None;
    }
    egui::CollapsingHeader::new(format!("Exercises ({})", exercises.len())).default_open(false).show(ui, |ui| {
        for e in exercises {
            let mark = if progress.is_solved(e.id) { "✓" } else { "○" };
            let text = format!("{mark} {} ({})", e.title, e.kind.name());
            if ui.selectable_label(false, text).on_hover_text(e.slide).clicked() {
                open = Some(e.id);
            }
        }
    });
    open
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_answer_that_parses_is_an_attempt_and_one_that_does_not_is_not() {
        let p = exercise::problem("quat-product", 7).expect("a known exercise");
        let mut s = Session::new(p.clone(), 0.0);
        let mut progress = Progress::default();
        let bad = s.submit("wxyz:1,2", 1.0, &mut progress);
        assert_eq!(s.attempts, 0);
        assert!(bad.contains("\"error\""), "{bad}");
        let wrong = s.submit(&p.near_miss(), 2.0, &mut progress);
        assert_eq!((s.attempts, s.solved), (1, false), "{wrong}");
        let right = s.submit(&p.solution, 3.0, &mut progress);
        assert_eq!((s.attempts, s.solved), (2, true));
        let v: serde_json::Value = serde_json::from_str(&right).expect("JSON");
        assert_eq!(v["type"], "rotlab:exercise");
        assert_eq!(v["id"], "quat-product");
        assert_eq!(v["seed"], 7);
        assert_eq!(v["solved"], true);
        assert_eq!(v["attempts"], 2);
        assert_eq!(v["score"], 1.0);
        assert!(progress.is_solved("quat-product"));
        // Progress survives its JSON, and unreadable JSON starts afresh.
        assert_eq!(Progress::from_json(&progress.to_json()), progress);
        assert_eq!(Progress::from_json("{not json"), Progress::default());
    }

    /// Every wrong answer says why: each wrong option of a choice (the misconception it
    /// matches), and every near miss (how far off, or which slip), never the bare mark alone.
    #[test]
    fn every_wrong_answer_says_why() {
        for e in exercise::all() {
            for seed in [0, 1, 2, 5, 17, 634689] {
                let p = e.problem(seed);
                let mut wrong = vec![p.near_miss()];
                match p.target() {
                    Target::Choice { options, correct, .. } => {
                        wrong.extend(
                            options.iter().enumerate().filter(|(i, _)| i != correct).map(|(_, o)| o.to_string()),
                        );
                    }
                    Target::Number { x, .. } if x.abs() > 1.0 => {
                        wrong.extend([format!("{}", -x), format!("{}", x / 2.0), format!("{}", 2.0 * x)]);
                    }
                    _ => {}
                }
                for w in wrong {
                    let v = p.check(&w).unwrap_or_else(|err| panic!("{} seed {seed}: {w:?}: {err}", e.id));
                    if v.correct {
                        continue; // −x may be right modulo a period
                    }
                    let line = verdict_line(&v);
                    assert!(line.len() > "✗ Not yet.".len() + 8, "{} seed {seed}: {w:?} → {line:?}", e.id);
                }
            }
        }
        // The slips are named.
        let p = exercise::problem("quat-order", 0).expect("known");
        let v = p.check("+x").expect("parses");
        assert!(verdict_line(&v).contains("row-vector order"), "{}", verdict_line(&v));
        let p = exercise::problem("gimbal-same-effect", 0).expect("known");
        let Target::Number { x, .. } = p.target() else { panic!("a number") };
        let v = p.check(&format!("{}", -x)).expect("parses");
        assert!(verdict_line(&v).contains("wrong sign"), "{}", verdict_line(&v));
    }

    #[test]
    fn once_solved_the_live_line_never_says_not_yet() {
        let p = exercise::problem("gimbal-lock", 5).expect("a known exercise");
        let mut s = Session::new(p.clone(), 0.0);
        let mut progress = Progress::default();
        s.measure(&p.near_miss());
        assert!(live_line(&s).is_some_and(|(l, _)| l.starts_with("Not yet")), "{:?}", live_line(&s));
        s.submit(&p.solution, 1.0, &mut progress);
        s.measure(&p.solution);
        assert!(live_line(&s).is_some_and(|(l, strong)| strong && l.contains("there now")));
        // θ3 moved after the ✓: the view moved on; the ✓ stands.
        s.measure(&p.near_miss());
        let (line, _) = live_line(&s).expect("measured");
        assert!(!line.contains("Not yet") && line.contains("moved on"), "{line}");
        assert!(s.last.as_ref().is_some_and(|v| v.as_ref().is_ok_and(|v| v.correct)));
    }

    #[test]
    fn a_verdict_reads_as_one_line_that_says_how_far_off() {
        let p = exercise::problem("quat-product", 3).expect("a known exercise");
        let line = |answer: &str| verdict_line(&p.check(answer).expect("parses"));
        assert_eq!(line("wxyz:1,0,0,0"), "✗ Not yet: 173° away.");
        assert!(line(&p.solution).starts_with("✓ Correct"), "{}", line(&p.solution));
    }
}
