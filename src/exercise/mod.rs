//! Exercises in the scenes: *make it* (reach a target in the live view), *predict then see*
//! (answer before the animation runs) and *compute* (type a rotation, a vector or a number).
//!
//! One engine for the CLI (`rotlab exercises`, `rotlab exercise show|check|sheet`) and the page:
//! it depends only on [`crate::math`] and [`crate::spec`]; scenes are named by their URL names.
//!
//! - [`all`] lists the exercises in lecture order, [`find`] looks one up by id.
//! - [`Exercise::problem`] draws the parameters from a seed (the same for everyone who opens
//!   `#scene=…&ex=ID&seed=N`; degenerate draws are avoided) and gives a [`Problem`]: the question,
//!   its deep [`Problem::link`], two levels of [`Problem::hints`], the [`Problem::solution`]
//!   (text that [`Problem::check`] accepts), [`Problem::why`] and a [`Problem::reveal`] state that
//!   shows the solution in the scene.
//! - [`Problem::check`] judges an answer string (any spec form for rotations, `x,y,z`, a number,
//!   a choice, or a scene's URL-hash state for `state` answers): a [`Verdict`] (correct, score
//!   0..1, a message, how far off, the answer normalized), or an [`AnswerError`] naming the part
//!   that does not parse, which is no attempt.
//! - [`from_hash`] reads `ex=ID&seed=N` from a URL-hash state: `None` without `ex`, an error
//!   note for an unknown id or a bad seed (the scene then opens without the exercise).

use std::fmt;
use std::sync::LazyLock;

use serde::Serialize;

use crate::spec::hash::HashState;
use crate::spec::rotation::excerpt;

mod arcball;
mod axis_angle;
pub mod check;
mod euler;
mod gimbal;
mod hypersphere;
mod matrix_drift;
mod paths;
mod quaternion;
mod representations;
pub mod rng;
mod slerp;
mod squad;
mod text;

pub use check::{RotRule, Target, Trap};
use rng::Rng;

/// The three kinds of exercise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Reach a target in the live view.
    Make,
    /// Answer before the animation runs.
    Predict,
    /// Type a computed rotation, vector or number.
    Compute,
}

impl Kind {
    /// `make`, `predict` or `compute`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Make => "make",
            Kind::Predict => "predict",
            Kind::Compute => "compute",
        }
    }
}

/// What an answer is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum AnswerKind {
    /// A rotation in any spec form (`wxyz:`, `euler:SEQ:`, `axis-angle:`, …).
    Rotation,
    /// A vector `x,y,z`.
    Vector,
    /// A number (angles in degrees; `rad` converts).
    Number,
    /// One of the options the question lists.
    Choice,
    /// The scene's URL-hash state (`scene=…&key=value&…`).
    State,
}

impl AnswerKind {
    /// `rotation`, `vector`, `number`, `choice` or `state`.
    pub fn name(self) -> &'static str {
        match self {
            AnswerKind::Rotation => "rotation",
            AnswerKind::Vector => "vector",
            AnswerKind::Number => "number",
            AnswerKind::Choice => "choice",
            AnswerKind::State => "state",
        }
    }
}

/// What one seed of an exercise sets up (built by each scene's exercise file).
pub(crate) struct Setup {
    pub question: String,
    /// The scene's URL keys for the deep link (besides `scene`, `ex`, `seed`).
    pub keys: Vec<(&'static str, String)>,
    /// Keys changed or added to show the solution in the scene.
    pub reveal: Vec<(&'static str, String)>,
    pub target: Target,
    pub hints: [String; 2],
    pub why: String,
}

/// One exercise: its description and how a seed sets it up.
#[derive(Serialize)]
pub struct Exercise {
    pub id: &'static str,
    /// The scene's URL name (one of `scenes::names()`).
    pub scene: &'static str,
    pub kind: Kind,
    pub answer: AnswerKind,
    /// The lecture slide it is about.
    pub slide: &'static str,
    pub title: &'static str,
    #[serde(skip)]
    pub(crate) setup: fn(&mut Rng, u64) -> Setup,
}

impl fmt::Debug for Exercise {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Exercise").field("id", &self.id).field("scene", &self.scene).finish_non_exhaustive()
    }
}

/// One exercise with its parameters drawn from a seed.
#[derive(Clone, Debug, Serialize)]
pub struct Problem {
    pub id: &'static str,
    pub scene: &'static str,
    pub kind: Kind,
    pub answer: AnswerKind,
    pub slide: &'static str,
    pub title: &'static str,
    pub seed: u64,
    pub question: String,
    /// The deep link's hash state, `scene=…&…&ex=ID&seed=N` (no `#`).
    pub link: String,
    /// A correct answer, as text [`Problem::check`] accepts.
    pub solution: String,
    /// Why it is the answer (worked, with our conventions).
    pub why: String,
    /// Two levels of hints: a nudge, then most of the way.
    pub hints: [String; 2],
    /// A hash state that shows the solution in the scene (with `ex` and `seed`).
    pub reveal: String,
    /// The keys the reveal sets, with the question's own values (`None`: the link leaves the key
    /// out): while the question is open the state carries these, whatever the view shows
    /// ([`Problem::mask_answer`]).
    #[serde(skip)]
    answer_keys: Vec<(&'static str, Option<String>)>,
    #[serde(skip)]
    target: Target,
}

/// The result of checking an answer that parsed (an attempt).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    pub correct: bool,
    /// 1 when correct; otherwise below 1, higher the closer (half at twice the tolerance).
    pub score: f64,
    /// A short message in plain words.
    pub message: String,
    /// How far off, where it applies ("12.3° away").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub off_by: Option<String>,
    /// The answer as understood (e.g. a rotation as `wxyz:`).
    pub normalized: String,
}

/// An answer that does not parse: not an attempt. `part` names the offending piece.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct AnswerError {
    pub part: String,
    pub message: String,
}

impl fmt::Display for AnswerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.part, self.message)
    }
}

impl std::error::Error for AnswerError {}

/// Each scene's exercises (its file's `EXERCISES`), in lecture order of the scenes: one line
/// per scene. The list stays in this layer, below the scenes, so the CLI's answer key and
/// [`from_hash`] need no scene; a test in `scenes` holds it to the registry's order.
static BY_SCENE: &[&[&Exercise]] = &[
    representations::EXERCISES,
    matrix_drift::EXERCISES,
    euler::EXERCISES,
    gimbal::EXERCISES,
    axis_angle::EXERCISES,
    quaternion::EXERCISES,
    hypersphere::EXERCISES,
    slerp::EXERCISES,
    squad::EXERCISES,
    paths::EXERCISES,
    arcball::EXERCISES,
];

/// Every exercise, in lecture order of their scenes.
pub fn all() -> &'static [&'static Exercise] {
    static ALL: LazyLock<Vec<&'static Exercise>> = LazyLock::new(|| BY_SCENE.concat());
    &ALL
}

/// The exercise with this id.
pub fn find(id: &str) -> Option<&'static Exercise> {
    all().iter().copied().find(|e| e.id == id)
}

/// The exercises of one scene.
pub fn for_scene(scene: &str) -> impl Iterator<Item = &'static Exercise> + '_ {
    all().iter().copied().filter(move |e| e.scene == scene)
}

/// The ids, comma-separated (for messages).
pub fn ids() -> String {
    all().iter().map(|e| e.id).collect::<Vec<_>>().join(", ")
}

/// Parses a seed: a non-negative whole number (`u64`).
pub fn parse_seed(text: &str) -> Result<u64, String> {
    let t = text.trim();
    if !t.is_empty()
        && t.bytes().all(|b| b.is_ascii_digit())
        && let Ok(n) = t.parse::<u64>()
    {
        return Ok(n);
    }
    Err(format!("seed {}: expected a whole number from 0 to {}", excerpt(text), u64::MAX))
}

/// A fresh seed after `seed` ("another one"), below one million so links stay short.
pub fn next_seed(seed: u64) -> u64 {
    Rng::new("next", seed).next_u64() % 1_000_000
}

/// The problem of exercise `id` at `seed`; an error names an unknown id.
pub fn problem(id: &str, seed: u64) -> Result<Problem, String> {
    find(id).map(|e| e.problem(seed)).ok_or_else(|| format!("unknown exercise {} (known: {})", excerpt(id), ids()))
}

/// Reads `ex=ID&seed=N` from `state`: `None` without `ex`; `Err` with a note to show (the scene
/// opens without the exercise) for an unknown id or a bad seed. A missing seed is seed 0.
pub fn from_hash(state: &HashState) -> Option<Result<Problem, String>> {
    let id = state.get("ex")?;
    let Some(ex) = find(id) else {
        return Some(Err(format!("ex={}: unknown exercise; the scene opens without it", excerpt(id))));
    };
    let seed = match state.get("seed") {
        None => 0,
        Some(s) => match parse_seed(s) {
            Ok(n) => n,
            Err(e) => return Some(Err(format!("{e}; the scene opens without exercise {id}"))),
        },
    };
    Some(Ok(ex.problem(seed)))
}

/// The course page's graded seed in `state`, for `ex=ID&seed=N&lock=1`: `N`, or the `graded`
/// key's seed while the student practises on another seed (`…&seed=M&lock=1&graded=N`, what
/// "Another one" opens under a lock). `None` without `lock` (or `lock=0`); `Err` with a note
/// for a bad `lock` or `graded` value (the exercise then opens unlocked).
pub fn graded_seed(state: &HashState) -> Result<Option<u64>, String> {
    match state.get_bool("lock") {
        None | Some(Ok(false)) => return Ok(None),
        Some(Err(e)) => return Err(format!("{e} (the exercise opens without a graded seed)")),
        Some(Ok(true)) => {}
    }
    let seed = |key: &str| state.get(key).map(parse_seed).transpose();
    match (seed("graded"), seed("seed")) {
        (Err(e), _) => Err(format!("graded: {e} (the exercise opens without a graded seed)")),
        (Ok(Some(g)), _) => Ok(Some(g)),
        (Ok(None), Ok(s)) => Ok(Some(s.unwrap_or(0))),
        (Ok(None), Err(e)) => Err(e),
    }
}

fn state_string(scene: &str, keys: &[(&'static str, String)], id: &str, seed: u64) -> String {
    let mut st = HashState::new();
    st.set("scene", scene);
    for (k, v) in keys {
        st.set(k, v);
    }
    st.set("ex", id);
    st.set("seed", &seed.to_string());
    st.to_hash_string()
}

impl Exercise {
    /// The problem drawn from `seed` (deterministic).
    pub fn problem(&'static self, seed: u64) -> Problem {
        let mut rng = Rng::new(self.id, seed);
        let s = (self.setup)(&mut rng, seed);
        let mut reveal_keys = s.keys.clone();
        for (k, v) in &s.reveal {
            match reveal_keys.iter_mut().find(|(key, _)| key == k) {
                Some(e) => e.1 = v.clone(),
                None => reveal_keys.push((k, v.clone())),
            }
        }
        Problem {
            id: self.id,
            scene: self.scene,
            kind: self.kind,
            answer: self.answer,
            slide: self.slide,
            title: self.title,
            seed,
            question: s.question,
            link: state_string(self.scene, &s.keys, self.id, seed),
            solution: s.target.solution(),
            why: s.why,
            hints: s.hints,
            reveal: state_string(self.scene, &reveal_keys, self.id, seed),
            answer_keys: s
                .reveal
                .iter()
                .map(|(k, _)| (*k, s.keys.iter().find(|(q, _)| q == k).map(|(_, v)| v.clone())))
                .collect(),
            target: s.target,
        }
    }
}

impl Problem {
    /// Checks an answer (see the module docs). Never panics.
    pub fn check(&self, answer: &str) -> Result<Verdict, AnswerError> {
        self.target.check(answer)
    }

    /// While the question is open: puts the question's own values back into `state` for the keys
    /// that show the answer (those the reveal sets), so the address bar, a course page's
    /// `rotlab:state` and a shared link never answer it, whatever the view has been moved to.
    pub fn mask_answer(&self, state: &mut HashState) {
        for (k, v) in &self.answer_keys {
            match v {
                Some(v) => state.set(k, v),
                None => {
                    state.remove(k);
                }
            }
        }
    }

    /// Hint `level` (1 or 2; others clamp).
    pub fn hint(&self, level: usize) -> &str {
        &self.hints[level.clamp(1, 2) - 1]
    }

    /// Other correct answers the exercise promises to accept (another spec form, `−q`, the
    /// other Euler triple, radians, …).
    pub fn equivalents(&self) -> Vec<String> {
        self.target.equivalents()
    }

    /// The solution pushed past twice its tolerance: checks incorrect (for tests and demos).
    pub fn near_miss(&self) -> String {
        self.target.near_miss()
    }

    /// What a correct answer is, with its tolerance.
    pub fn target(&self) -> &Target {
        &self.target
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEEDS: u64 = 200;

    #[test]
    fn at_least_two_per_scene_24_in_all_every_kind() {
        // Two per scene of the registry: tests/spec_cli/exercises.rs (the registry is above this layer).
        assert!(all().len() >= 24, "{} exercises", all().len());
        for k in [Kind::Make, Kind::Predict, Kind::Compute] {
            assert!(all().iter().any(|e| e.kind == k), "no {k:?} exercise");
        }
        for (i, e) in all().iter().enumerate() {
            assert!(!all()[i + 1..].iter().any(|o| o.id == e.id), "{} twice", e.id);
        }
    }

    /// Each scene's list names that scene only, and no scene has two lists.
    #[test]
    fn each_list_is_one_scenes_own() {
        for (i, list) in BY_SCENE.iter().enumerate() {
            let scene = list.first().map_or("", |e| e.scene);
            assert!(!scene.is_empty() && list.iter().all(|e| e.scene == scene), "list {i}: {list:?}");
            assert!(!BY_SCENE[..i].iter().any(|l| l.iter().any(|e| e.scene == scene)), "{scene}: two lists");
        }
        assert_eq!(all().len(), BY_SCENE.iter().map(|l| l.len()).sum::<usize>());
    }

    #[test]
    fn every_solution_checks_correct_and_every_near_miss_incorrect() {
        for e in all() {
            for seed in 0..SEEDS {
                let p = e.problem(seed);
                let ctx = format!("{} seed {seed}", e.id);
                let v = p.check(&p.solution).unwrap_or_else(|err| panic!("{ctx}: solution {:?}: {err}", p.solution));
                assert!(v.correct && v.score == 1.0, "{ctx}: solution {:?} → {v:?}", p.solution);
                let miss = p.near_miss();
                let v = p.check(&miss).unwrap_or_else(|err| panic!("{ctx}: near miss {miss:?}: {err}"));
                assert!(!v.correct && v.score < 1.0, "{ctx}: near miss {miss:?} → {v:?}");
                for eq in p.equivalents() {
                    let v = p.check(&eq).unwrap_or_else(|err| panic!("{ctx}: equivalent {eq:?}: {err}"));
                    assert!(v.correct, "{ctx}: equivalent {eq:?} → {v:?}");
                }
            }
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_problem_and_two_seeds_differ() {
        for e in all() {
            assert_eq!(e.problem(5).question, e.problem(5).question, "{}", e.id);
            assert_eq!(e.problem(5).solution, e.problem(5).solution, "{}", e.id);
            let distinct: std::collections::HashSet<String> = (0..10).map(|s| e.problem(s).question).collect();
            assert!(distinct.len() >= 3, "{}: only {} distinct questions in 10 seeds", e.id, distinct.len());
        }
    }

    #[test]
    fn links_open_the_scene_with_the_exercise() {
        for e in all() {
            for seed in [0, 1, 17, u64::MAX] {
                let p = e.problem(seed);
                for link in [&p.link, &p.reveal] {
                    let st = HashState::parse(link);
                    assert!(st.issues.is_empty(), "{}: {link}: {:?}", e.id, st.issues);
                    assert_eq!(st.get("scene"), Some(e.scene), "{link}");
                    assert_eq!(st.get("ex"), Some(e.id), "{link}");
                    assert_eq!(st.get("seed").map(parse_seed), Some(Ok(seed)), "{link}");
                    let back = from_hash(&st).and_then(Result::ok).map(|p| p.question);
                    assert_eq!(back.as_deref(), Some(p.question.as_str()), "{link}");
                }
                assert!(p.hints.iter().all(|h| !h.is_empty()) && !p.why.is_empty(), "{}", e.id);
            }
        }
    }

    #[test]
    fn bad_ex_and_seed_give_a_note() {
        assert!(from_hash(&HashState::parse("scene=gimbal")).is_none());
        let e = from_hash(&HashState::parse("scene=gimbal&ex=nope&seed=1")).and_then(Result::err);
        assert!(e.is_some_and(|m| m.contains("unknown exercise")));
        for bad in ["-1", "1.5", "abc", "", "99999999999999999999999"] {
            let st = HashState::parse(&format!("scene=gimbal&ex=gimbal-lock&seed={bad}"));
            let e = from_hash(&st).and_then(Result::err);
            assert!(e.as_ref().is_some_and(|m| m.contains("seed")), "{bad}: {e:?}");
        }
        assert_eq!(parse_seed(" 42 "), Ok(42));
        assert!(problem("nope", 0).is_err());
        assert!(next_seed(3) < 1_000_000 && next_seed(3) != next_seed(4));
    }

    #[test]
    fn lock_names_the_graded_seed_and_practice_keeps_it() {
        let graded = |s: &str| graded_seed(&HashState::parse(s));
        assert_eq!(graded("scene=quaternion&ex=quat-product&seed=3"), Ok(None));
        assert_eq!(graded("scene=quaternion&ex=quat-product&seed=3&lock=0"), Ok(None));
        assert_eq!(graded("scene=quaternion&ex=quat-product&seed=3&lock=1"), Ok(Some(3)));
        assert_eq!(graded("scene=quaternion&ex=quat-product&seed=77&lock=1&graded=3"), Ok(Some(3)));
        assert_eq!(graded("scene=quaternion&ex=quat-product&lock=1"), Ok(Some(0)));
        for bad in ["lock=yes", "lock=1&graded=-2", "lock=1&graded=x"] {
            let e = graded(&format!("scene=quaternion&ex=quat-product&seed=3&{bad}"));
            assert!(e.is_err(), "{bad}: {e:?}");
        }
    }

    #[test]
    fn lecture_examples_at_seed_zero() {
        let p = problem("euler-where", 0).unwrap();
        assert!(p.question.contains("zxy (90, 45, 45)"), "{}", p.question);
        assert!(p.why.contains("(1, 1, 1), which is wrong"), "{}", p.why);
        assert!(p.check("1,1,1").is_ok_and(|v| !v.correct));
        assert!(p.check("0.5, 0.7071, 0.5").is_ok_and(|v| v.correct));
        let p = problem("quat-order", 0).unwrap();
        assert_eq!(p.solution, "-x");
        assert!(p.check("+x").is_ok_and(|v| !v.correct));
        let p = problem("gimbal-same-effect", 0).unwrap();
        assert!(p.question.contains("xyz gimbal is locked at") && p.solution.starts_with('-'), "{}", p.solution);
        let p = problem("euler-paths-apart", 0).unwrap();
        assert!(p.question.contains("euler:xyz:180,0,0") && p.question.contains("euler:xyz:0,180,180"));
    }

    #[test]
    fn traps_and_equivalences_say_what_they_are() {
        let p = problem("quat-other", 3).unwrap();
        let Target::Rotation { q, .. } = p.target() else { panic!() };
        let v = p.check(&check::signed_spec(-*q)).unwrap();
        assert!(!v.correct && v.message.contains("q itself"), "{v:?}");
        assert!(p.check("euler:xyz:0,0,0").is_err(), "a sign-blind form is no attempt here");
        let p = problem("aa-compose", 1).unwrap();
        let Target::Rotation { traps, .. } = p.target() else { panic!() };
        let v = p.check(&crate::spec::rotation::format_quat_spec(traps[0].q)).unwrap();
        assert!(!v.correct && v.message.contains("do not add"), "{v:?}");
        let p = problem("rep-matrix-axis-angle", 1).unwrap();
        let Target::Rotation { q, .. } = p.target() else { panic!() };
        assert!(p.check(&crate::spec::rotation::format_matrix_spec(*q)).is_err());
        let p = problem("euler-second-triple", 2).unwrap();
        let Target::EulerOther { seq, given, .. } = p.target() else { panic!() };
        let v = p.check(&crate::spec::rotation::format_euler_spec(*seq, *given)).unwrap();
        assert!(!v.correct && v.message.contains("you were given"), "{v:?}");
        let v = p.check(&p.near_miss()).unwrap();
        assert!(v.off_by.as_deref().is_some_and(|o| o.ends_with("° away")), "{v:?}");
        // Numbers name their slips: a half angle, the other shell, the ends of nlerp.
        for (id, wrong, says) in
            [("quat-angle", 0.5, "θ/2"), ("s3-shell", 2.0, "tan(θ/4)"), ("drift-det", 0.0, "rotation's determinant")]
        {
            for seed in 0..20 {
                let p = problem(id, seed).unwrap();
                let Target::Number { x, .. } = p.target() else { panic!("{id}") };
                let answer = if wrong == 0.0 {
                    "1".to_owned()
                } else if id == "s3-shell" {
                    let theta = 4.0 * x.atan();
                    format!("{}", (theta / 2.0).tan())
                } else {
                    format!("{}", x * wrong)
                };
                let v = p.check(&answer).unwrap();
                assert!(!v.correct && v.message.contains(says), "{id} seed {seed}: {answer} → {v:?}");
            }
        }
        let p = problem("slerp-at-t", 4).unwrap();
        let Target::Rotation { traps, .. } = p.target() else { panic!() };
        for t in traps {
            let v = p.check(&crate::spec::rotation::format_quat_spec(t.q)).unwrap();
            assert!(!v.correct && v.message == t.message, "{v:?}");
        }
        let v = problem("slerp-nlerp-fastest", 3).unwrap().check("0").unwrap();
        assert!(v.message.contains("slowest"), "{v:?}");
        let p = problem("gimbal-lock", 4).unwrap();
        assert!(p.check("scene=slerp&t=0.5").is_err());
        assert!(p.check("scene=gimbal&rot=bogus").is_err_and(|e| e.part.starts_with("rot=")));
    }
}
