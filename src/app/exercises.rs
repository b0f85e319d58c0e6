//! The exercises in the page: the open one (its answer box, checks, hints and reveal), the
//! student's progress in this browser, and the report a course page hears for every attempt.
//! The checking itself is `crate::exercise`'s, the same code the CLI's answer key uses.

use crate::exercise::{self, AnswerError, AnswerKind, Problem, Target, Verdict};
use crate::spec::json::Json;
use crate::ui::Theme;
use egui::{RichText, Ui};
use std::collections::BTreeMap;

/// One exercise being worked on.
pub struct Session {
    pub problem: Problem,
    /// The answer box's text.
    pub answer: String,
    /// Answers that parsed at this (id, seed), in this browser (an answer that does not parse is
    /// no attempt): carried over a reload, so a course page's count never goes back.
    pub attempts: u32,
    /// Answered right at least once (with or without credit).
    pub solved: bool,
    /// Hints shown: 0, 1 or 2 (kept over a reload, like the reveal).
    pub hints: usize,
    /// The solution was shown for this (id, seed): later right answers earn no credit.
    pub revealed: bool,
    /// Under `lock=1`: the course page's graded seed. A problem at another seed is practice.
    pub graded: Option<u64>,
    /// The last answer's verdict, or why it did not parse.
    pub last: Option<Result<Verdict, AnswerError>>,
    /// For an exercise answered in the view: the state last measured and how far it is.
    pub live: Option<(String, Verdict)>,
    /// App time (seconds) of the last attempt, or of the opening: time spent is summed from it.
    since: f64,
    /// Solved with credit in this browser before it was opened (the progress): the card keeps
    /// its ✓ over a reload or another visit.
    pub solved_before: bool,
    /// Solved with credit: before now, or in this sitting before the solution was shown.
    pub credited: bool,
}

impl Session {
    /// Opens `problem` where this browser left it: the attempts, hints and reveal recorded
    /// for its (id, seed) in `progress` come back, so a reload never clears a shown solution.
    pub fn open(problem: Problem, now: f64, progress: &Progress, graded: Option<u64>) -> Self {
        let r = progress.record(problem.id, problem.seed).cloned().unwrap_or_default();
        Self {
            problem,
            answer: String::new(),
            attempts: r.attempts,
            solved: r.solved || r.correct,
            hints: usize::from(r.hints.min(2)),
            revealed: r.revealed,
            graded,
            last: None,
            live: None,
            since: now,
            solved_before: r.solved,
            credited: r.solved,
        }
    }

    /// A practice problem beside a course page's graded seed (`lock=1`, another seed).
    pub fn is_practice(&self) -> bool {
        self.graded.is_some_and(|g| g != self.problem.seed)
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

    /// One more hint (at most two), recorded so a reload shows it and the report counts it.
    pub fn hint(&mut self, progress: &mut Progress) {
        self.hints = (self.hints + 1).min(2);
        progress.entry(&self.problem, self.is_practice()).hints = self.hints as u8;
    }

    /// The solution is shown: recorded for this (id, seed), so no later answer earns credit.
    pub fn reveal(&mut self, progress: &mut Progress) {
        self.revealed = true;
        progress.entry(&self.problem, self.is_practice()).revealed = true;
    }

    /// Checks `answer` (typed, the view's state, or sent by a course page): one that parses is
    /// an attempt and is recorded in `progress`. Returns the `rotlab:exercise` message (JSON).
    pub fn submit(&mut self, answer: &str, now: f64, progress: &mut Progress) -> String {
        let result = self.problem.check(answer);
        let practice = self.is_practice();
        let (error, score) = match &result {
            Ok(v) => {
                self.attempts += 1;
                self.solved |= v.correct;
                // Credit only for an answer of the student's own: none once the solution was shown.
                let credit = v.correct && !self.revealed;
                let spent = now - self.since;
                self.since = now;
                let r = progress.entry(&self.problem, practice);
                r.attempts = self.attempts;
                r.correct |= v.correct;
                r.solved |= credit;
                self.credited |= credit;
                if spent.is_finite() && spent > 0.0 {
                    r.seconds += spent;
                }
                (None, if self.revealed { 0.0 } else { v.score })
            }
            Err(e) => (Some(e.to_string()), 0.0),
        };
        // A `rotlab:exercise` message (spec "Iframe message API"): what a course page records
        // of one attempt; `practice` (a practice seed beside a graded one) and `error` only
        // where they apply.
        let mut report = Json::object([
            ("type", Json::text("rotlab:exercise")),
            ("id", Json::text(self.problem.id)),
            ("seed", Json::Whole(self.problem.seed)),
            ("solved", Json::Bool(self.solved)),
            ("attempts", Json::Whole(u64::from(self.attempts))),
            ("answer", Json::text(answer)),
            ("score", Json::Number(score)),
            ("hints", Json::Whole(self.hints as u64)),
            ("revealed", Json::Bool(self.revealed)),
        ]);
        if let Json::Object(fields) = &mut report {
            if practice {
                fields.push(("practice".to_owned(), Json::Bool(true)));
            }
            if let Some(e) = error {
                fields.push(("error".to_owned(), Json::Text(e)));
            }
        }
        self.last = Some(result);
        report.to_text(false)
    }

    /// Measures the view's `state` (for an exercise answered in the view), when it changed: the
    /// live "how far" readout. Not an attempt.
    pub fn measure(&mut self, state: &str) {
        if !self.answered_in_view() || self.live.as_ref().is_some_and(|(s, _)| s == state) {
            return;
        }
        self.live = self.problem.check(state).ok().map(|v| (state.to_owned(), v));
    }

    /// What the last verdict means for credit, where it is not plain: "(after the solution was
    /// shown: no credit)".
    fn credit_note(&self) -> Option<&'static str> {
        let right = matches!(&self.last, Some(Ok(v)) if v.correct);
        (right && self.revealed && !self.credited).then_some("(after the solution was shown: no credit)")
    }

    /// The question and where the student stands, in words (for screen readers).
    pub fn describe(&self) -> String {
        let mut s = format!("Exercise: {} {}", self.problem.title, self.problem.question);
        if self.solved_before && self.last.is_none() {
            s.push_str(" (Solved before in this browser.)");
        }
        if let Some(g) = self.graded.filter(|_| self.is_practice()) {
            s.push_str(&format!(" Practice: the course page grades seed {g}."));
        }
        if self.revealed {
            s.push_str(" The solution is shown.");
        }
        match &self.last {
            // How far off too, as the card says it: "incorrect" alone gives nothing to go on.
            Some(Ok(v)) => {
                s.push_str(&format!(" Last answer: {}", verdict_line(v)));
                if let Some(n) = self.credit_note() {
                    s.push_str(&format!(" {n}"));
                }
            }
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

/// The student's exercises in this browser (localStorage): one [`Record`] per (id, seed), so
/// another seed never overwrites the one a course page grades.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Progress {
    /// Keyed `ID@SEED` ([`record_key`]). Progress saved before records were kept per seed has
    /// bare `ID` keys: their ✓ stays. (One map of one type: the wasm pays for one.)
    pub exercises: BTreeMap<String, Record>,
    /// Scenes opened at least once (the route's ✓).
    pub visited: std::collections::BTreeSet<String>,
}

/// What one (id, seed) came to.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    /// Solved with credit: answered right before the solution was shown.
    pub solved: bool,
    /// Answered right at all (after the solution too).
    pub correct: bool,
    pub attempts: u32,
    /// Seconds spent, summed over the sittings (from opening, or the attempt before, to each attempt).
    pub seconds: f64,
    /// Hints shown (0–2).
    pub hints: u8,
    /// The solution was shown.
    pub revealed: bool,
    /// A practice seed beside a course page's graded one.
    pub practice: bool,
}

impl Record {
    fn from_tree(json: &Json) -> Self {
        let flag = |k: &str| json.get(k).and_then(Json::as_bool).unwrap_or(false);
        let number = |k: &str| json.get(k).and_then(Json::as_f64).filter(|n| n.is_finite() && *n >= 0.0);
        Record {
            solved: flag("solved"),
            correct: flag("correct"),
            // `as` saturates: a count beyond the type stays its largest.
            attempts: number("attempts").map_or(0, |n| n as u32),
            seconds: number("seconds").unwrap_or(0.0),
            hints: number("hints").map_or(0, |n| n as u8),
            revealed: flag("revealed"),
            practice: flag("practice"),
        }
    }

    fn to_tree(&self) -> Json {
        Json::object([
            ("solved", Json::Bool(self.solved)),
            ("correct", Json::Bool(self.correct)),
            ("attempts", Json::Whole(u64::from(self.attempts))),
            ("seconds", Json::Number(self.seconds)),
            ("hints", Json::Whole(u64::from(self.hints))),
            ("revealed", Json::Bool(self.revealed)),
            ("practice", Json::Bool(self.practice)),
        ])
    }
}

/// The progress key of exercise `id` at `seed`: `quat-product@3`.
pub fn record_key(id: &str, seed: u64) -> String {
    format!("{id}@{seed}")
}

impl Progress {
    /// Progress saved as JSON text; anything unreadable starts afresh (a note is not worth it).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_json(json: &str) -> Self {
        Json::from_text(json).map(|j| Progress::from_tree(&j)).unwrap_or_default()
    }

    /// Progress from its parsed JSON, `{"exercises": {"ID@SEED": Record}, "visited": [NAME]}`:
    /// a field missing or of another type takes its default, and the rest is kept (a student's
    /// progress is never dropped for one odd field).
    pub fn from_tree(json: &Json) -> Self {
        let mut p = Progress::default();
        if let Some(Json::Object(records)) = json.get("exercises") {
            for (key, r) in records {
                p.exercises.insert(key.clone(), Record::from_tree(r));
            }
        }
        if let Some(Json::List(names)) = json.get("visited") {
            p.visited.extend(names.iter().filter_map(Json::as_str).map(str::to_owned));
        }
        p
    }

    /// As JSON text, the form [`Progress::from_tree`] reads.
    pub fn to_json(&self) -> String {
        let records = self.exercises.iter().map(|(k, r)| (k.clone(), r.to_tree())).collect();
        let visited = self.visited.iter().map(|v| Json::text(v)).collect();
        Json::object([("exercises", Json::Object(records)), ("visited", Json::List(visited))]).to_text(false)
    }

    /// The record of (id, seed), if any.
    pub fn record(&self, id: &str, seed: u64) -> Option<&Record> {
        self.exercises.get(&record_key(id, seed))
    }

    fn entry(&mut self, p: &Problem, practice: bool) -> &mut Record {
        let r = self.exercises.entry(record_key(p.id, p.seed)).or_default();
        r.practice |= practice;
        r
    }

    /// Solved with credit at some seed (or before progress was kept per seed).
    pub fn is_solved(&self, id: &str) -> bool {
        self.exercises
            .iter()
            .any(|(k, r)| r.solved && k.strip_prefix(id).is_some_and(|rest| rest.is_empty() || rest.starts_with('@')))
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
    /// New numbers: under a course page's lock, a practice seed beside the graded one.
    Another,
    /// Back from practice to the course page's graded seed.
    Graded,
    Close,
}

/// The open exercise: question, answer box (or the options, or "Check my view"), the result
/// with how far off, hints and the reveal.
pub fn card(ui: &mut Ui, s: &mut Session, theme: &Theme) -> Option<Action> {
    let mut action = card_head(ui, s);
    action = answer_box(ui, s, theme).or(action);
    if s.last.is_some() || s.attempts > 0 {
        verdict_row(ui, s, theme);
    }
    // The buttons before the hints and the solution: in a small embed the card scrolls, and
    // its actions stay in sight however long the worked solution is.
    action = card_buttons(ui, s).or(action);
    let p = &s.problem;
    for level in 1..=s.hints {
        ui.label(format!("Hint {level}: {}", p.hint(level)));
    }
    if s.revealed {
        ui.label(RichText::new(format!("Solution: {}", p.solution)).monospace());
        ui.label(&p.why);
        if !s.credited {
            ui.label(RichText::new("The solution was shown: answers to these numbers earn no credit.").small());
        }
    }
    action
}

/// The card's title (with Close), what kind of exercise it is, a practice seed's line and the
/// question.
fn card_head(ui: &mut Ui, s: &Session) -> Option<Action> {
    let mut action = None;
    let p = &s.problem;
    ui.horizontal(|ui| {
        let done = if s.credited { "✓ " } else { "" };
        ui.label(RichText::new(format!("{done}Exercise: {}", p.title)).strong());
        if target_button(ui, "Close").on_hover_text("Close the exercise (the scene stays)").clicked() {
            action = Some(Action::Close);
        }
    });
    ui.label(RichText::new(format!("{} · slide “{}” · seed {}", p.kind.name(), p.slide, p.seed)).small());
    if let Some(g) = s.graded.filter(|_| s.is_practice()) {
        ui.label(RichText::new(format!("Practice: the course page grades seed {g}.")).small());
    }
    ui.label(&p.question);
    action
}

/// Where the answer goes: "Check my view" under the live measure, a button per choice, or a
/// text field with Check (Enter checks too).
fn answer_box(ui: &mut Ui, s: &mut Session, theme: &Theme) -> Option<Action> {
    let mut action = None;
    match (s.problem.answer, s.problem.target()) {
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
    action
}

/// One wrapped row: the verdict, what it earns and the count (a small embed has few rows).
fn verdict_row(ui: &mut Ui, s: &Session, theme: &Theme) {
    ui.horizontal_wrapped(|ui| {
        match &s.last {
            Some(Ok(v)) => {
                ui.label(RichText::new(verdict_line(v)).strong());
                if let Some(n) = s.credit_note() {
                    ui.label(RichText::new(n).small());
                }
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
            let n = s.attempts;
            ui.label(RichText::new(format!("{n} attempt{}", if n == 1 { "" } else { "s" })).small());
        }
    });
}

/// Hint, the solution, another seed and the way back to the graded one.
fn card_buttons(ui: &mut Ui, s: &Session) -> Option<Action> {
    let mut action = None;
    ui.horizontal_wrapped(|ui| {
        if s.hints < 2 && target_button(ui, if s.hints == 0 { "Hint" } else { "Another hint" }).clicked() {
            action = Some(Action::Hint);
        }
        if !s.revealed
            && target_button(ui, "Show the solution").on_hover_text("Sets the scene to it, and says why").clicked()
        {
            action = Some(Action::Reveal);
        }
        let (another, why) = match s.graded {
            Some(_) => ("Practise another", "New numbers to practise on; the graded one stays as it is"),
            None => ("Another one", "The same exercise with new numbers"),
        };
        if target_button(ui, another).on_hover_text(why).clicked() {
            action = Some(Action::Another);
        }
        if s.is_practice() && target_button(ui, "Back to the graded one").clicked() {
            action = Some(Action::Graded);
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
        let mut progress = Progress::default();
        let mut s = Session::open(p.clone(), 0.0, &progress, None);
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
        assert_eq!((v["hints"].as_u64(), v["revealed"].as_bool()), (Some(0), Some(false)));
        assert!(v.get("practice").is_none(), "{right}");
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
        let mut progress = Progress::default();
        let mut s = Session::open(p.clone(), 0.0, &progress, None);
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

    fn report(json: &str) -> serde_json::Value {
        serde_json::from_str(json).expect("JSON")
    }

    #[test]
    fn a_right_answer_after_the_solution_was_shown_earns_no_credit_even_after_a_reload() {
        let p = exercise::problem("quat-product", 3).expect("a known exercise");
        let mut progress = Progress::default();
        let mut s = Session::open(p.clone(), 0.0, &progress, None);
        s.hint(&mut progress);
        let v = report(&s.submit(&p.near_miss(), 5.0, &mut progress));
        assert_eq!((v["hints"].as_u64(), v["revealed"].as_bool()), (Some(1), Some(false)));
        s.reveal(&mut progress);
        let v = report(&s.submit(&p.solution, 9.0, &mut progress));
        assert_eq!(v["solved"], true, "the answer is right");
        assert_eq!((v["score"].as_f64(), v["revealed"].as_bool()), (Some(0.0), Some(true)));
        assert_eq!(v["attempts"], 2);
        assert!(!progress.is_solved("quat-product") && !s.credited, "no ✓ for a shown solution");
        assert!(s.describe().contains("no credit"), "{}", s.describe());
        // A reload (progress read back) opens the same numbers as they were left: the reveal
        // and the hint stay, attempts go on counting, and a right answer still earns nothing.
        let progress2 = Progress::from_json(&progress.to_json());
        let mut again = Session::open(p.clone(), 20.0, &progress2, None);
        assert!(again.revealed && again.hints == 1 && again.attempts == 2);
        let mut progress2 = progress2;
        let v = report(&again.submit(&p.solution, 21.0, &mut progress2));
        assert_eq!((v["score"].as_f64(), v["attempts"].as_u64()), (Some(0.0), Some(3)));
        let r = progress2.record("quat-product", 3).expect("a record");
        assert!(r.revealed && r.correct && !r.solved && r.attempts == 3 && r.hints == 1, "{r:?}");
        assert!((r.seconds - 10.0).abs() < 1e-9, "5 s + 4 s + 1 s: {r:?}");
    }

    #[test]
    fn each_seed_keeps_its_own_record_and_practice_is_said() {
        let graded = exercise::problem("quat-product", 3).expect("a known exercise");
        let mut progress = Progress::default();
        let mut s = Session::open(graded.clone(), 0.0, &progress, Some(3));
        assert!(!s.is_practice());
        let v = report(&s.submit(&graded.solution, 1.0, &mut progress));
        assert_eq!((v["seed"].as_u64(), v["score"].as_f64()), (Some(3), Some(1.0)));
        assert!(v.get("practice").is_none());
        let other = exercise::problem("quat-product", 603_164).expect("a known exercise");
        let mut practice = Session::open(other.clone(), 2.0, &progress, Some(3));
        assert!(practice.is_practice() && practice.attempts == 0 && !practice.solved_before);
        for _ in 0..2 {
            let v = report(&practice.submit(&other.near_miss(), 3.0, &mut progress));
            assert_eq!((v["seed"].as_u64(), v["practice"].as_bool()), (Some(603_164), Some(true)));
        }
        let g = progress.record("quat-product", 3).expect("the graded record");
        assert!(g.solved && g.attempts == 1 && !g.practice, "the graded row is untouched: {g:?}");
        let p = progress.record("quat-product", 603_164).expect("the practice record");
        assert!(!p.solved && p.attempts == 2 && p.practice, "{p:?}");
        // Back on the graded seed: it opens solved, as it was.
        let back = Session::open(graded, 4.0, &progress, Some(3));
        assert!(back.solved_before && back.credited && back.attempts == 1);
        assert!(back.describe().contains("Solved before in this browser"), "{}", back.describe());
    }

    #[test]
    fn progress_saved_before_seeds_keeps_its_ticks() {
        let old =
            r#"{"exercises":{"quat-product":{"solved":true,"attempts":2,"seconds":31.0}},"visited":["quaternion"]}"#;
        let p = Progress::from_json(old);
        assert!(p.is_solved("quat-product") && !p.is_solved("quat-order"));
        assert!(p.visited.contains("quaternion"));
        assert_eq!(Progress::from_json(&p.to_json()), p);
    }
}
