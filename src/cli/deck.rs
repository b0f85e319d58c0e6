//! `rotlab deck check | link | render | export | builtin`: decks (spec "Decks"), a lecturer's
//! own sequence of views. Every sub-verb reads the file the same way ([`read`]): a file that is
//! no deck is exit 2; a bad step is named (`step N (ID): …`) and skipped.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::{CliError, Io};
use crate::spec::deck::{Deck, MAX_DECK_BYTES};
use crate::spec::hash::HashState;

pub(super) const HELP: &str = "\
A deck file (NAME.rotlab.json) is {\"rotlab_deck\": 1, \"title\": …, \"steps\": [{\"id\", \"state\",
\"caption\", \"notes\", \"transition\": {\"ms\"}}]}; see docs/decks.md.

Examples:
  rotlab deck builtin > lecture.rotlab.json
  rotlab deck check lecture.rotlab.json
  rotlab deck link lecture.rotlab.json --base https://example.edu/rotlab/
  rotlab deck render lecture.rotlab.json --out slides/ --size 1280x720
  rotlab deck export lecture.rotlab.json --to markdown --base https://example.edu/rotlab/";

#[derive(clap::Subcommand, Debug)]
pub(super) enum Cmd {
    /// Check a deck: exit 0 when every step is good, 2 with one line per problem.
    #[command(after_help = HELP)]
    Check {
        #[arg(value_name = "FILE")]
        file: PathBuf,
    },
    /// Print the page link that plays the deck (`BASE#deck=1.…`).
    #[command(after_help = HELP)]
    Link {
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// The page's address (default: index.html, relative).
        #[arg(long, value_name = "URL", default_value = "index.html")]
        base: String,
    },
    /// Render every step to DIR/01-ID.png, 02-ID.png, … as the page shows it in embed mode.
    #[command(after_help = HELP)]
    Render {
        #[arg(value_name = "FILE")]
        file: PathBuf,
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Image size in physical pixels.
        #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = super::render::parse_size)]
        size: (u32, u32),
    },
    /// Write a page that plays the deck: a reveal.js page, or a Markdown snippet (Quarto / MyST).
    #[command(after_help = HELP)]
    Export {
        #[arg(value_name = "FILE")]
        file: PathBuf,
        #[arg(long, value_enum)]
        to: ExportTo,
        /// The rotlab page the embeds load (default: index.html, relative).
        #[arg(long, value_name = "URL", default_value = "index.html")]
        base: String,
    },
    /// Print the built-in lecture walk as a deck (what PageDown walks).
    #[command(after_help = HELP)]
    Builtin,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum ExportTo {
    Revealjs,
    Markdown,
}

pub(super) fn run(cmd: Cmd, io: Io<'_>) -> Result<(), CliError> {
    match cmd {
        Cmd::Check { file } => {
            let problems = read(&file, io.err)?.1;
            if problems.is_empty() {
                return Ok(());
            }
            for p in problems {
                let _ = writeln!(io.err, "{}: {p}", file.display());
            }
            Err(CliError::Failed(2))
        }
        Cmd::Link { file, base } => {
            let deck = read(&file, io.err)?.0;
            writeln!(io.out, "{base}#deck={}", deck.to_link_value())?;
            Ok(())
        }
        Cmd::Render { file, out, size } => render(&read(&file, io.err)?.0, &out, size, io),
        Cmd::Export { file, to, base } => {
            let deck = read(&file, io.err)?.0;
            let page = match to {
                ExportTo::Revealjs => revealjs(&deck, &base),
                ExportTo::Markdown => markdown(&deck, &base),
            };
            write!(io.out, "{page}")?;
            Ok(())
        }
        Cmd::Builtin => {
            writeln!(io.out, "{}", crate::scenes::deck::builtin().to_json())?;
            Ok(())
        }
    }
}

/// Reads and checks `file`: the deck's good steps, and one line per problem (the file's own and
/// what the scenes say of each step). A file that is no deck is a usage error.
fn read(file: &Path, err: &mut dyn std::io::Write) -> Result<(Deck, Vec<String>), CliError> {
    let meta = std::fs::metadata(file).map_err(|e| CliError::Usage(format!("{}: {e}", file.display())))?;
    if meta.len() > MAX_DECK_BYTES as u64 {
        return Err(CliError::Usage(format!(
            "{}: {} bytes; a deck is at most {MAX_DECK_BYTES}",
            file.display(),
            meta.len()
        )));
    }
    let text = std::fs::read_to_string(file).map_err(|e| CliError::Usage(format!("{}: {e}", file.display())))?;
    let (mut deck, problems) = Deck::parse(&text).map_err(|e| CliError::Usage(format!("{}: {e}", file.display())))?;
    let mut said: Vec<String> = problems.iter().map(ToString::to_string).collect();
    let bad = crate::scenes::deck::check(&deck);
    // A step of no scene cannot play; one with a bad value plays with that key's default.
    let lost: Vec<usize> = deck
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| crate::scenes::from_state(&HashState::parse(&s.state)).1.is_some())
        .map(|(i, _)| i)
        .collect();
    for i in lost.into_iter().rev() {
        deck.steps.remove(i);
    }
    said.extend(bad);
    if deck.steps.is_empty() {
        let _ = writeln!(err, "{}: the deck has no step that plays", file.display());
    }
    Ok((deck, said))
}

/// One PNG per step, `NN-ID.png`, with one renderer for all.
fn render(deck: &Deck, dir: &Path, (w, h): (u32, u32), io: Io<'_>) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::Usage(format!("{}: {e}", dir.display())))?;
    let mut renderer = crate::headless::HeadlessRenderer::new().map_err(|e| render_failed(io.err, e))?;
    for (i, step) in deck.steps.iter().enumerate() {
        let path = dir.join(png_name(i, &step.id));
        let px = renderer
            .render(&step.state, crate::ui::offscreen::RenderOptions::new(w, h))
            .map_err(|e| render_failed(io.err, e))?;
        crate::render::offscreen::write_png(&path, w, h, &px).map_err(|e| render_failed(io.err, e))?;
        writeln!(io.out, "wrote {}", path.display())?;
    }
    Ok(())
}

/// Says why rendering failed: exit 2 for a bad size or state, 1 when rendering itself failed.
fn render_failed(err: &mut dyn std::io::Write, e: crate::render::RenderError) -> CliError {
    let _ = writeln!(err, "rotlab deck render: error: {e}");
    CliError::Failed(if e.is_usage() { 2 } else { 1 })
}

/// `01-ID.png`: the step's picture's file name.
fn png_name(i: usize, id: &str) -> String {
    format!("{:02}-{id}.png", i + 1)
}

/// `text` for HTML (element text and attribute values).
fn html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The embed of step `id` of the deck behind `link` (`BASE#deck=…`).
fn embed_src(link: &str, id: &str) -> String {
    format!("{link}&step={id}&embed=1")
}

/// A reveal.js page, a slide per step, each an embed of the deck at that step; notes become
/// speaker notes. reveal.js itself is the lecturer's copy (`reveal.js/` beside the page, from
/// npm: `dist/reveal.js`, its css and white theme, `dist/plugin/notes.js`), so nothing is
/// fetched from elsewhere. A clicker's PageDown / PageUp inside an embed reach reveal.js (the
/// embed forwards them, web/figure.js). The start is one inline script: a host whose CSP
/// forbids inline scripts needs it moved to a file (docs/decks.md).
fn revealjs(deck: &Deck, base: &str) -> String {
    let link = format!("{base}#deck={}", deck.to_link_value());
    let mut slides = String::new();
    for s in &deck.steps {
        let caption =
            s.caption.as_deref().map(|c| format!("\n      <p class=\"caption\">{}</p>", html(c))).unwrap_or_default();
        let notes = s
            .notes
            .as_deref()
            .map(|n| format!("\n      <aside class=\"notes\">{}</aside>", html(n)))
            .unwrap_or_default();
        let _ = write!(
            slides,
            "\n    <section data-rotlab-step=\"{id}\">\n      <iframe data-src=\"{src}\" title=\"rotlab: {id}\" \
             allow=\"fullscreen\" loading=\"lazy\"></iframe>{caption}{notes}\n    </section>",
            id = html(&s.id),
            src = html(&embed_src(&link, &s.id)),
        );
    }
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n  <meta charset=\"utf-8\">\n  <title>{title}</title>\n  <link rel=\"icon\" href=\"data:,\">\n  \
         <link rel=\"stylesheet\" href=\"reveal.js/dist/reveal.css\">\n  <link rel=\"stylesheet\" \
         href=\"reveal.js/dist/theme/white.css\">\n  <style>.reveal iframe {{ width: 100%; height: 78vh; border: 0; }} \
         .reveal .caption {{ font-size: 0.6em; }}</style>\n</head>\n<body>\n<div class=\"reveal\">\n  <div class=\"slides\">\
         {slides}\n  </div>\n</div>\n<script src=\"reveal.js/dist/reveal.js\"></script>\n<script src=\"reveal.js/dist/plugin/notes.js\">\
         </script>\n<script>Reveal.initialize({{ hash: true, plugins: typeof RevealNotes === 'undefined' ? [] : \
         [RevealNotes] }});\n// A slide left with the focus in its embed (a clicker's key it passed on) gives the focus back,\n\
         // so the next key reaches the presentation.\nReveal.on('slidechanged', () => {{ const f = document.activeElement; \
         if (f && f.tagName === 'IFRAME') f.blur(); }});</script>\n</body>\n</html>\n",
        title = html(&deck.title),
    )
}

/// A Markdown snippet (Quarto; MyST reads the HTML too): per step its caption, the live embed
/// for the web and its rendered PNG (`rotlab deck render`) for print.
fn markdown(deck: &Deck, base: &str) -> String {
    let link = format!("{base}#deck={}", deck.to_link_value());
    let mut out = format!("## {}\n", deck.title);
    for (i, s) in deck.steps.iter().enumerate() {
        let caption = s.caption.clone().unwrap_or_default();
        let _ = write!(
            out,
            "\n::: {{.content-visible when-format=\"html\"}}\n<iframe src=\"{src}\" width=\"640\" height=\"400\" \
             title=\"rotlab: {id}\" style=\"border:0\" loading=\"lazy\"></iframe>\n:::\n\n\
             ::: {{.content-visible unless-format=\"html\"}}\n![{alt}]({png})\n:::\n\n{caption}\n",
            src = html(&embed_src(&link, &s.id)),
            id = html(&s.id),
            alt = caption.replace(['[', ']'], ""),
            png = png_name(i, &s.id),
        );
    }
    out
}
