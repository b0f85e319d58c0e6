//! `rotlab scenes [--json]`: the scene registry in lecture order; `--write-docs` /
//! `--check-docs`: the documentation generated from it and from the CLI ([`super::docs`]).

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use super::output::to_json_line;
use super::{CliError, Io, docs};

pub(super) const HELP: &str = "\
The scene registry itself, in lecture order (the order PageDown steps through): the names
`scene=` accepts in a STATE (slerp is the default), each with its title, the lecture slides
it serves and the URL keys the scene reads (besides scene, cam, embed and controls, which
every scene has). Tests and tools read the list from here (web/build.sh writes
dist/scenes.json with --json).

Plain text: one line per scene, `NAME  TITLE  (slides: …; keys: …)`.
JSON: an array of {\"name\", \"title\", \"slides\", \"keys\": [...]}, one object a line.

--write-docs writes the files generated from the registry and the CLI, in place: docs/scenes.md,
the usage blocks of docs/cli.md, the README's scene list and the fuzz dictionary's scene block.
--check-docs writes nothing and exits 1 naming every one of them that is stale.

Examples:
  rotlab scenes
  rotlab scenes --json
  rotlab scenes | cut -d' ' -f1     # the names alone
  rotlab scenes --write-docs        # from the repository root (or --root DIR)";

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// Print a JSON array of {name, title, slides, keys}.
    #[arg(long)]
    json: bool,
    /// Write the generated docs in place (docs/, the README's and the fuzz dictionary's scene lists).
    #[arg(long, conflicts_with_all = ["json", "check_docs"])]
    write_docs: bool,
    /// Exit 1 naming every generated file that is stale; write nothing.
    #[arg(long, conflicts_with = "json")]
    check_docs: bool,
    /// The repository root for --write-docs / --check-docs (default: the current directory).
    #[arg(long, value_name = "DIR")]
    root: Option<PathBuf>,
}

/// One scene as `rotlab scenes --json` prints it.
#[derive(Serialize)]
struct SceneJson {
    name: &'static str,
    title: &'static str,
    slides: &'static str,
    keys: Vec<&'static str>,
    /// The app's own keys, read beside the scene's in every state (`spec::hash::APP_KEYS`).
    app_keys: Vec<&'static str>,
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    let docs_err = |e: docs::DocsError| CliError::Usage(e.to_string());
    if a.root.is_some() && !a.write_docs && !a.check_docs {
        return Err(CliError::Usage("--root goes with --write-docs or --check-docs".to_owned()));
    }
    let root = a.root.unwrap_or_else(|| PathBuf::from("."));
    if a.write_docs {
        for path in docs::write(&root).map_err(docs_err)? {
            writeln!(io.out, "wrote {path}")?;
        }
        return Ok(());
    }
    if a.check_docs {
        let stale = docs::check(&root).map_err(docs_err)?;
        if stale.is_empty() {
            return Ok(());
        }
        for path in stale {
            let _ = writeln!(io.err, "rotlab scenes: {path} is stale (run rotlab scenes --write-docs)");
        }
        return Err(CliError::Failed(1));
    }
    list(a.json, io.out)
}

/// The registry, in lecture order.
fn list(json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let scenes: Vec<SceneJson> = crate::scenes::REGISTRY
        .iter()
        .map(|e| SceneJson {
            name: e.info.name,
            title: e.info.title,
            slides: e.info.slides,
            keys: (e.info.keys)(),
            app_keys: crate::spec::hash::APP_KEYS.iter().map(|k| k.name).collect(),
        })
        .collect();
    if json {
        let lines: Vec<String> = scenes.iter().map(to_json_line).collect();
        writeln!(out, "[\n{}\n]", lines.join(",\n"))?;
    } else {
        let width = scenes.iter().map(|s| s.name.len()).max().unwrap_or(0);
        for s in &scenes {
            let keys = if s.keys.is_empty() { "none".to_owned() } else { s.keys.join(", ") };
            writeln!(out, "{:<width$}  {}  (slides: {}; keys: {keys})", s.name, s.title, s.slides)?;
        }
    }
    Ok(())
}
