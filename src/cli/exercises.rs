//! `rotlab exercises` and `rotlab exercise show|check|sheet`: the exercise engine
//! ([`crate::exercise`]) for the lecturer and the TA, the same checker code as the page.

use std::io::Write;

use clap::Subcommand;
use serde::Serialize;

use super::output::to_json_line;
use super::{CliError, Io};
use crate::exercise::{self, AnswerError, Exercise, Problem, Verdict};

pub(super) const HELP: &str = "\
Exercises: make (reach a target in the scene; answer: its URL-hash state or a rotation), predict
(answer before the animation) and compute (a rotation in any SPEC form, a vector x,y,z, a number,
a choice). The parameters come from --seed (a whole number): the same seed gives every student the
same problem, as the deep link #scene=…&ex=ID&seed=N does on the page.

Examples:
  rotlab exercises --json
  rotlab exercise show euler-where --seed 0          # the lecture's own example, answer key
  rotlab exercise show gimbal-lock --seed 7 --json   # id, scene, kind, answer, question, link, solution, …
  rotlab exercise check quat-product --seed 7 'axis-angle:1,2,3,45'
  rotlab exercise check gimbal-lock --seed 7 'scene=gimbal&seq=xyz&rot=euler:xyz:10,90,5'
  rotlab exercise check euler-where --seed 0 0.5,0.7071,0.5
  rotlab exercise sheet --seed 3 --scenes gimbal,slerp > sheet.md

check exits 0 when correct, 1 when incorrect (it says how far off), 2 when the answer does not
parse (it names the part; that is no attempt) or the id or seed is bad.";

// `rotlab exercises [--json]`.
#[derive(clap::Args, Debug)]
pub(super) struct ListArgs {
    /// Print a JSON array.
    #[arg(long)]
    json: bool,
}

#[derive(Subcommand, Debug)]
pub(super) enum ExerciseCmd {
    /// Print one exercise at a seed: the question, its deep link, hints and the solution.
    #[command(after_help = HELP)]
    Show {
        /// The exercise id (rotlab exercises lists them).
        #[arg(value_name = "ID")]
        id: String,
        /// The seed its parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Check an answer: exit 0 correct, 1 incorrect, 2 bad input.
    #[command(after_help = HELP)]
    Check {
        /// The exercise id.
        #[arg(value_name = "ID")]
        id: String,
        /// The seed its parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// The answer as a student would type it (a spec, x,y,z, a number, a choice or a state).
        #[arg(value_name = "ANSWER", allow_hyphen_values = true)]
        answer: String,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Write a Markdown problem sheet (a deep link per problem), then its answer key.
    #[command(after_help = HELP)]
    Sheet {
        /// The seed every problem's parameters are drawn from.
        #[arg(long, value_name = "N", value_parser = crate::exercise::parse_seed)]
        seed: u64,
        /// Only these scenes, comma-separated (default: all).
        #[arg(long, value_name = "A,B,…")]
        scenes: Option<String>,
        /// What the links start with, before `#` (your copy of the page).
        #[arg(long, value_name = "URL", default_value = "index.html")]
        base: String,
    },
}

/// `rotlab exercises`.
pub(super) fn run_list(a: ListArgs, io: Io<'_>) -> Result<(), CliError> {
    list(a.json, io.out)
}

/// `rotlab exercise show|check|sheet`.
pub(super) fn run(cmd: ExerciseCmd, io: Io<'_>) -> Result<(), CliError> {
    match cmd {
        ExerciseCmd::Show { id, seed, json } => show(&id, seed, json, io.out),
        ExerciseCmd::Check { id, seed, answer, json } => check(&id, seed, &answer, json, io.out, io.err),
        ExerciseCmd::Sheet { seed, scenes, base } => sheet(seed, scenes.as_deref(), &base, io.out),
    }
}

/// `rotlab exercises [--json]`.
fn list(json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let all = exercise::all();
    if json {
        writeln!(out, "{}", to_json_line(&all))?;
        return Ok(());
    }
    writeln!(out, "{:<22} {:<16} {:<8} {:<9} title", "id", "scene", "kind", "answer")?;
    for e in all {
        writeln!(out, "{:<22} {:<16} {:<8} {:<9} {}", e.id, e.scene, e.kind.name(), e.answer.name(), e.title)?;
    }
    writeln!(out, "\n{} exercises; rotlab exercise show ID --seed N prints one with its answer key.", all.len())?;
    Ok(())
}

fn find(id: &str) -> Result<&'static Exercise, CliError> {
    exercise::find(id).ok_or_else(|| {
        CliError::Usage(format!("unknown exercise {id:?} (see rotlab exercises; known: {})", exercise::ids()))
    })
}

/// `rotlab exercise show ID --seed N [--json]`.
fn show(id: &str, seed: u64, json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let p = find(id)?.problem(seed);
    if json {
        writeln!(out, "{}", to_json_line(&p))?;
        return Ok(());
    }
    writeln!(out, "{} (seed {}): {}", p.id, p.seed, p.title)?;
    writeln!(out, "scene {}, {}, answer: {}; slide: {}", p.scene, p.kind.name(), p.answer.name(), p.slide)?;
    writeln!(out, "\nquestion  {}", p.question)?;
    writeln!(out, "link      #{}", p.link)?;
    writeln!(out, "hint 1    {}", p.hints[0])?;
    writeln!(out, "hint 2    {}", p.hints[1])?;
    writeln!(out, "solution  {}", p.solution)?;
    writeln!(out, "why       {}", p.why)?;
    writeln!(out, "reveal    #{}", p.reveal)?;
    Ok(())
}

#[derive(Serialize)]
struct CheckJson<'a> {
    id: &'a str,
    seed: u64,
    answer: &'a str,
    #[serde(flatten)]
    verdict: &'a Verdict,
}

#[derive(Serialize)]
struct ErrorJson<'a> {
    id: &'a str,
    seed: u64,
    answer: &'a str,
    error: String,
    #[serde(flatten)]
    detail: &'a AnswerError,
}

/// `rotlab exercise check ID --seed N ANSWER [--json]`: exit 0 correct, 1 incorrect, 2 bad input.
fn check(
    id: &str,
    seed: u64,
    answer: &str,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let p = find(id)?.problem(seed);
    match p.check(answer) {
        Ok(v) => {
            if json {
                writeln!(out, "{}", to_json_line(&CheckJson { id, seed, answer, verdict: &v }))?;
            } else {
                let off = v.off_by.as_deref().map(|o| format!(" ({o})")).unwrap_or_default();
                let word = if v.correct { "correct" } else { "incorrect" };
                let msg =
                    if v.message.starts_with(word) { v.message.clone() } else { format!("{word}: {}", v.message) };
                writeln!(out, "{msg}{off}; score {}", crate::spec::format_number(v.score))?;
                writeln!(out, "read as {}", v.normalized)?;
            }
            if v.correct { Ok(()) } else { Err(CliError::Failed(1)) }
        }
        Err(e) => {
            if json {
                let error = e.to_string();
                writeln!(out, "{}", to_json_line(&ErrorJson { id, seed, answer, error, detail: &e }))?;
            }
            let _ = writeln!(err, "rotlab exercise check: cannot read the answer: {e} (not counted as an attempt)");
            Err(CliError::Failed(2))
        }
    }
}

/// `rotlab exercise sheet --seed N [--scenes a,b] [--base URL]`: Markdown problems with deep
/// links, then an answer key.
fn sheet(seed: u64, scenes: Option<&str>, base: &str, out: &mut dyn Write) -> Result<(), CliError> {
    let known: Vec<&str> = {
        let mut v: Vec<&str> = exercise::all().iter().map(|e| e.scene).collect();
        v.dedup();
        v
    };
    let wanted: Vec<&str> = match scenes {
        None => known.clone(),
        Some(list) => {
            let w: Vec<&str> = list.split(',').map(str::trim).filter(|s| !s.is_empty()).collect();
            if let Some(bad) = w.iter().find(|s| !known.contains(s)) {
                return Err(CliError::Usage(format!(
                    "--scenes: unknown scene {bad:?} (expected some of {})",
                    known.join(",")
                )));
            }
            if w.is_empty() {
                return Err(CliError::Usage("--scenes: no scene given".to_owned()));
            }
            w
        }
    };
    let problems: Vec<Problem> =
        exercise::all().iter().filter(|e| wanted.contains(&e.scene)).map(|e| e.problem(seed)).collect();
    writeln!(out, "# Representing rotations: problems (seed {seed})\n")?;
    writeln!(
        out,
        "Conventions: right-handed, column vectors (v' = R v = q v q*), Hamilton quaternions; Euler sequences \
         lowercase = extrinsic, UPPERCASE = intrinsic; angles in degrees. Rotations may be given in any rotlab \
         spec form (`wxyz:`, `xyzw:`, `euler:SEQ:`, `euler-rad:SEQ:`, `axis-angle:X,Y,Z,DEG`, `rotvec:`, \
         `matrix:`), vectors as `x,y,z`. Each problem links to its scene, set up for it.\n"
    )?;
    for (i, p) in problems.iter().enumerate() {
        writeln!(out, "## {}. {}\n", i + 1, p.title)?;
        writeln!(out, "*{} · {} · answer: {}* · slide: {}\n", p.scene, p.kind.name(), p.answer.name(), p.slide)?;
        writeln!(out, "{}\n", p.question)?;
        writeln!(
            out,
            "[Open in rotlab]({base}#{}) · check: `rotlab exercise check {} --seed {seed} ANSWER`\n",
            p.link, p.id
        )?;
    }
    writeln!(out, "---\n\n# Answer key (seed {seed})\n")?;
    for (i, p) in problems.iter().enumerate() {
        writeln!(out, "## {}. {} (`{}`)\n", i + 1, p.title, p.id)?;
        writeln!(out, "**Answer:** `{}`\n", p.solution)?;
        writeln!(out, "{}\n", p.why)?;
        writeln!(out, "[Shown in rotlab]({base}#{})\n", p.reveal)?;
    }
    Ok(())
}
