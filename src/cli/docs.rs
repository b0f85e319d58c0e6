//! The generated documentation: `rotlab scenes --write-docs` writes it, `--check-docs` names
//! what is stale, and a test (`tests/app/docs.rs`) runs the same check in-process.
//!
//! What is generated, from the code that is the truth for it:
//! - `docs/scenes.md` (whole): every scene of [`crate::scenes::REGISTRY`] in lecture order, its
//!   title, slides, steps, caption and URL keys with their defaults, and the common keys.
//! - `README.md`, between `<!-- scenes:begin -->` and `<!-- scenes:end -->`: the scene list.
//! - `fuzz/dict/rotlab.dict`, between `# scenes:begin` and `# scenes:end`: the scene names and
//!   every URL key (`"key="`).
//! - `docs/cli.md`, between `<!-- usage:ID:begin -->` and `<!-- usage:ID:end -->`: each verb's
//!   `--help` as clap renders it (`ID` is the verb, `exercise-show` for a nested one, `rotlab`
//!   for `rotlab --help` itself, whose verb list is clap's). A verb
//!   without its markers is appended at the end by `--write-docs`.
//!
//! The app's keys come from their one table, [`APP_KEYS`]; the keys several scenes share
//! ([`SHARED_SCENE_KEYS`]) have their one-line meanings in [`COMMON_KEYS`] here.

use std::fmt;
use std::path::{Path, PathBuf};

use clap::CommandFactory;

use crate::scenes::REGISTRY;
use crate::spec::hash::{APP_KEYS, DEFAULT_SCENE, HashState, SHARED_SCENE_KEYS};

/// One line of meaning for each key several scenes share (every one of [`SHARED_SCENE_KEYS`]
/// must be here).
pub const COMMON_KEYS: &[(&str, &str)] = &[
    ("rot", "a rotation spec: the scene's rotation"),
    ("from", "a rotation spec: where an interpolation starts"),
    ("to", "a rotation spec: where an interpolation ends"),
    ("keys", "rotation specs joined by `;`: the keys of a path"),
    ("t", "the interpolation parameter, 0..1"),
    ("seq", "an Euler sequence (`xyz` … `ZYX`, `zxz` …: lowercase extrinsic, UPPERCASE intrinsic)"),
    ("method", "an interpolation method: `slerp`, `nlerp`, `lerp`, `euler`, `squad`, `spline`, `min-accel`"),
    ("proj", "how S³ is drawn: `stereo` | `ortho`"),
    ("play", "`1`: the scene's animation plays"),
];

/// Keys of the contract in neither table (read elsewhere, or coming).
pub const OTHER_KEYS: &[(&str, &str)] = &[
    ("step", "1-based step, in scenes with steps (each such scene reads it: see its keys below)"),
    ("deck", "a deck to play, `deck=1.DATA` or `deck=@URL`, with `step=ID|K` (see decks.md)"),
];

/// A file `--check-docs` found stale or could not check.
#[derive(Debug)]
pub enum DocsError {
    /// A file could not be read or written.
    Io { path: PathBuf, error: std::io::Error },
    /// A file lacks the marker a generated block needs.
    NoMarker { path: &'static str, marker: String },
    /// A common key without its line in [`COMMON_KEYS`].
    Undescribed(&'static str),
    /// The root is not a rotlab checkout.
    NotARoot(PathBuf),
}

impl fmt::Display for DocsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DocsError::Io { path, error } => write!(f, "{}: {error}", path.display()),
            DocsError::NoMarker { path, marker } => {
                write!(f, "{path}: no {marker:?} line (the generated block's marker)")
            }
            DocsError::Undescribed(k) => write!(f, "the common key {k:?} has no line in src/cli/docs.rs COMMON_KEYS"),
            DocsError::NotARoot(p) => {
                write!(
                    f,
                    "{}: not the rotlab repository (no Cargo.toml and README.md; run from its root or give --root DIR)",
                    p.display()
                )
            }
        }
    }
}

impl std::error::Error for DocsError {}

/// The generated files: path (relative to the root) and its text as it should be.
pub struct Generated {
    pub path: &'static str,
    pub text: String,
    /// Whether the file on disk differs (or is missing).
    pub stale: bool,
}

/// Every generated file under `root`, as it should read, each marked stale or not.
pub fn generate(root: &Path) -> Result<Vec<Generated>, DocsError> {
    if !root.join("Cargo.toml").is_file() || !root.join("README.md").is_file() {
        return Err(DocsError::NotARoot(root.to_path_buf()));
    }
    let scenes = scenes_md()?;
    let readme = with_block(
        &read(root, "README.md")?,
        "README.md",
        "<!-- scenes:begin -->",
        "<!-- scenes:end -->",
        &readme_list(),
    )?;
    let dict = with_block(&read(root, DICT)?, DICT, "# scenes:begin", "# scenes:end", &dict_block())?;
    let cli_now = read(root, CLI_MD).unwrap_or_else(|_| "# The rotlab CLI\n".to_owned());
    let cli = cli_md(&cli_now)?;
    // The lecture walk as a deck, beside the example decks (the page serves them: a short
    // `deck=@decks/lecture.rotlab.json` link plays the whole lecture).
    let lecture = crate::scenes::deck::builtin().to_json();
    let files =
        [("docs/scenes.md", scenes), ("README.md", readme), (DICT, dict), (CLI_MD, cli), (LECTURE_DECK, lecture)];
    Ok(files
        .into_iter()
        .map(|(path, text)| {
            let stale = std::fs::read_to_string(root.join(path)).map_or(true, |now| now != text);
            Generated { path, text, stale }
        })
        .collect())
}

/// The stale files under `root` (empty: all up to date).
pub fn check(root: &Path) -> Result<Vec<&'static str>, DocsError> {
    Ok(generate(root)?.into_iter().filter(|g| g.stale).map(|g| g.path).collect())
}

/// Writes every stale file under `root`; returns those written.
pub fn write(root: &Path) -> Result<Vec<&'static str>, DocsError> {
    let mut written = Vec::new();
    for g in generate(root)?.into_iter().filter(|g| g.stale) {
        let path = root.join(g.path);
        let io = |error| DocsError::Io { path: path.clone(), error };
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        std::fs::write(&path, &g.text).map_err(io)?;
        written.push(g.path);
    }
    Ok(written)
}

const DICT: &str = "fuzz/dict/rotlab.dict";
const LECTURE_DECK: &str = "docs/decks/lecture.rotlab.json";
const CLI_MD: &str = "docs/cli.md";
const GENERATED: &str = "Generated by `rotlab scenes --write-docs`";

fn read(root: &Path, rel: &str) -> Result<String, DocsError> {
    let path = root.join(rel);
    std::fs::read_to_string(&path).map_err(|error| DocsError::Io { path, error })
}

/// `text` with the lines between the `begin` and `end` marker lines replaced by `body`.
fn with_block(text: &str, path: &'static str, begin: &str, end: &str, body: &str) -> Result<String, DocsError> {
    let no = |m: &str| DocsError::NoMarker { path, marker: m.to_owned() };
    let b = text.find(begin).ok_or_else(|| no(begin))?;
    let after = b + begin.len();
    let e = after + text[after..].find(end).ok_or_else(|| no(end))?;
    Ok(format!("{}\n{body}{}", &text[..after], &text[e..]))
}

/// `s` fit for a Markdown table cell.
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// A scene's state at its defaults: the keys it writes with their values.
fn defaults(i: usize) -> HashState {
    let mut scene = (REGISTRY[i].make)();
    scene.read_state(&HashState::new(), &mut Vec::new());
    let mut out = HashState::new();
    scene.write_state(&mut out);
    out
}

/// The common keys' table: the app's, then those several scenes share (each described, else an
/// error), then the rest of the contract's.
fn common_keys_table() -> Result<String, DocsError> {
    let mut s = String::from("| key | meaning |\n|---|---|\n");
    for k in APP_KEYS {
        s.push_str(&format!("| `{}` | {} ({}) |\n", k.name, cell(k.meaning), cell(k.values)));
    }
    for k in SHARED_SCENE_KEYS {
        let d = COMMON_KEYS.iter().find(|(n, _)| *n == k).ok_or(DocsError::Undescribed(k))?;
        s.push_str(&format!("| `{k}` | {} |\n", cell(d.1)));
    }
    for (k, d) in OTHER_KEYS {
        s.push_str(&format!("| `{k}` | {} |\n", cell(d)));
    }
    Ok(s)
}

/// `docs/scenes.md`.
fn scenes_md() -> Result<String, DocsError> {
    let mut s = format!(
        "# Scenes\n\n<!-- {GENERATED} from `scenes::REGISTRY`; `rotlab scenes --check-docs` fails while it is \
         stale. Do not edit by hand. -->\n\n\
         The scenes in lecture order (the order PageDown walks them). Each opens at `index.html#scene=NAME`, \
         `{DEFAULT_SCENE}` when the name is missing or unknown; the state grammar and the page's other keys \
         are in [embedding.md](embedding.md).\n\n## Common keys\n\nThe keys the page knows whatever the \
         scene (never warned about as unknown). The app reads the view and exercise keys for every scene; \
         the value keys (`rot`, `from`, `t`, `play`, …) are read by the scenes that list them below, with \
         the defaults given there.\n\n{}",
        common_keys_table()?
    );
    for (i, e) in REGISTRY.iter().enumerate() {
        s.push_str(&scene_section(i, e));
    }
    Ok(s)
}

/// One scene's section of `docs/scenes.md`.
fn scene_section(i: usize, e: &crate::scenes::Entry) -> String {
    let info = e.info;
    let default = if info.name == DEFAULT_SCENE { " (the default scene)" } else { "" };
    let mut s = format!("\n## {}. `{}`: {}{default}\n\n", i + 1, info.name, info.title);
    s.push_str(&format!("Slides: {}.\n\n> {}\n\n", info.slides, info.caption.replace('\n', "\n> ")));
    let steps = (e.make)().steps();
    if !steps.is_empty() {
        s.push_str("Steps (PageDown walks them in this order):\n\n");
        for (k, t) in steps.iter().enumerate() {
            s.push_str(&format!("{}. {t}\n", k + 1));
        }
        s.push('\n');
    }
    let keys = (info.keys)();
    if keys.is_empty() {
        s.push_str("Keys: none of its own.\n");
        return s;
    }
    let d = defaults(i);
    s.push_str("| key | default |\n|---|---|\n");
    for k in keys {
        let v = d.get(k).map_or_else(|| "(not written at the defaults)".to_owned(), |v| format!("`{}`", cell(v)));
        s.push_str(&format!("| `{k}` | {v} |\n"));
    }
    s.push_str(&format!("\nLink at its defaults: `#scene={}", info.name));
    if !d.to_hash_string().is_empty() {
        s.push_str(&format!("&{}", d.to_hash_string()));
    }
    s.push_str("`\n");
    s
}

/// The README's scene list.
fn readme_list() -> String {
    let mut s = format!(
        "<!-- {GENERATED}; the details of each are in docs/scenes.md. -->\nScenes, in lecture order \
         ([docs/scenes.md](docs/scenes.md) has each one's slides, steps and URL keys):\n\n"
    );
    for e in REGISTRY {
        let default = if e.info.name == DEFAULT_SCENE { " (the default)" } else { "" };
        s.push_str(&format!("- `{}`{default}: {}\n", e.info.name, e.info.title));
    }
    s
}

/// The fuzz dictionary's block: the scene names, then every URL key as `"key="`.
fn dict_block() -> String {
    let mut s = format!("# {GENERATED} from the scene registry and the common keys.\n");
    let mut seen: Vec<String> = Vec::new();
    let names = REGISTRY.iter().map(|e| e.info.name.to_owned());
    let common = APP_KEYS.iter().map(|k| k.name).chain(SHARED_SCENE_KEYS).map(|k| format!("{k}="));
    let scene_keys = REGISTRY.iter().flat_map(|e| (e.info.keys)()).map(|k| format!("{k}="));
    for entry in names.chain(common).chain(scene_keys) {
        if !seen.contains(&entry) {
            s.push_str(&format!("\"{entry}\"\n"));
            seen.push(entry);
        }
    }
    s
}

/// `rotlab --help` (id `rotlab`), then every verb's help as clap renders it, with its marker
/// id: `convert`, `exercise-show`, ….
fn usages() -> Vec<(String, String)> {
    let mut cmd = super::Cli::command();
    cmd.build();
    let mut out = vec![("rotlab".to_owned(), cmd.render_long_help().to_string())];
    fn walk(c: &mut clap::Command, id: &str, out: &mut Vec<(String, String)>) {
        let names: Vec<String> = c.get_subcommands().map(|s| s.get_name().to_owned()).filter(|n| n != "help").collect();
        for n in names {
            let full = if id.is_empty() { n.clone() } else { format!("{id}-{n}") };
            if let Some(sub) = c.find_subcommand_mut(&n) {
                out.push((full.clone(), sub.render_long_help().to_string()));
                walk(sub, &full, out);
            }
        }
    }
    walk(&mut cmd, "", &mut out);
    out
}

/// `docs/cli.md` from its text `now`: each verb's usage block refreshed (or appended).
fn cli_md(now: &str) -> Result<String, DocsError> {
    let mut text = now.to_owned();
    for (id, help) in usages() {
        let (begin, end) = (format!("<!-- usage:{id}:begin -->"), format!("<!-- usage:{id}:end -->"));
        if !text.contains(&begin) {
            let title = if id == "rotlab" { id.clone() } else { format!("rotlab {}", id.replace('-', " ")) };
            text.push_str(&format!("\n### `{title}`\n\n{begin}\n{end}\n"));
        }
        let body = format!("```text\n{}\n```\n", help.trim_end());
        text = with_block(&text, CLI_MD, &begin, &end, &body)?;
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_block_is_replaced_between_its_markers_only() {
        let text = "a\n<!-- x:begin -->\nold\n<!-- x:end -->\nb\n";
        let got = with_block(text, "t", "<!-- x:begin -->", "<!-- x:end -->", "new\n");
        assert_eq!(got.ok().as_deref(), Some("a\n<!-- x:begin -->\nnew\n<!-- x:end -->\nb\n"));
        assert!(matches!(
            with_block("a\n", "t", "<!-- x:begin -->", "<!-- x:end -->", ""),
            Err(DocsError::NoMarker { .. })
        ));
    }

    #[test]
    fn every_common_key_is_described_and_every_verb_has_its_usage() {
        assert!(common_keys_table().is_ok());
        let ids: Vec<String> = usages().into_iter().map(|(id, _)| id).collect();
        for id in ["convert", "interpolate", "scenes", "exercise", "exercise-check"] {
            assert!(ids.iter().any(|i| i == id), "{id} in {ids:?}");
        }
        assert!(!ids.iter().any(|i| i.ends_with("help")), "{ids:?}");
    }

    #[test]
    fn cli_md_gains_a_block_for_a_verb_without_one() {
        let text = cli_md("# CLI\n").unwrap_or_default();
        assert!(text.contains("### `rotlab exercise show`\n\n<!-- usage:exercise-show:begin -->\n```text\n"), "{text}");
        assert!(text.contains("Usage: rotlab convert"), "{text}");
        assert_eq!(cli_md(&text).ok().as_deref(), Some(text.as_str()), "a second pass changes nothing");
    }
}
