//! The reference in `docs/` stays true. The generated files (docs/scenes.md, docs/cli.md's usage
//! blocks, the README's scene list, the fuzz dictionary's scene block) are what
//! `rotlab scenes --write-docs` would write now: the same check as `rotlab scenes --check-docs`,
//! run in-process. And docs/embedding.md names every message type and page signal that the
//! page's code (`src/web.rs`, `web/loader.js`) uses.

use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

#[test]
fn generated_docs_are_up_to_date() {
    let stale = rotlab::cli::docs::check(root()).unwrap_or_else(|e| panic!("{e}"));
    assert!(stale.is_empty(), "stale: {stale:?}; run `cargo run -- scenes --write-docs` from the repository root");
}

#[test]
fn generated_docs_hold_every_scene_and_key() {
    let scenes = read("docs/scenes.md");
    let readme = read("README.md");
    let dict = read("fuzz/dict/rotlab.dict");
    for e in rotlab::scenes::REGISTRY {
        let name = e.info.name;
        assert!(scenes.contains(&format!("`{name}`: {}", e.info.title)), "docs/scenes.md lacks {name}");
        assert!(readme.contains(&format!("- `{name}`")), "README.md's list lacks {name}");
        assert!(dict.lines().any(|l| l == format!("\"{name}\"")), "the fuzz dictionary lacks \"{name}\"");
        for k in (e.info.keys)() {
            assert!(scenes.contains(&format!("| `{k}` |")), "docs/scenes.md lacks {name}'s key {k}");
            assert!(dict.lines().any(|l| l == format!("\"{k}=\"")), "the fuzz dictionary lacks \"{k}=\"");
        }
    }
    let app_keys = rotlab::spec::hash::APP_KEYS.iter().map(|k| k.name);
    for k in app_keys.chain(rotlab::spec::hash::SHARED_SCENE_KEYS) {
        assert!(scenes.contains(&format!("| `{k}` |")), "docs/scenes.md lacks the common key {k}");
    }
    let default = format!("- `{}` (the default)", rotlab::spec::hash::DEFAULT_SCENE);
    assert!(readme.contains(&default), "README.md's list does not mark {default}");
}

/// `camelCase` (a `dataset` property) as its attribute, `data-camel-case`.
fn attribute(prop: &str) -> String {
    let mut s = String::from("data-");
    for c in prop.chars() {
        if c.is_ascii_uppercase() {
            s.push('-');
        }
        s.push(c.to_ascii_lowercase());
    }
    s
}

/// The identifier at the start of `s`.
fn ident(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// Every `rotlab:…` string (message types, events, marks) in `code`, quoted or in backticks.
fn rotlab_strings(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in code.match_indices("rotlab:") {
        let quoted = code[..i].ends_with(['"', '\'', '`']);
        let rest = &code[i + "rotlab:".len()..];
        let end = rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '-')).unwrap_or(rest.len());
        if quoted && end > 0 {
            out.push(format!("rotlab:{}", &rest[..end]));
        }
    }
    out
}

/// Every body data attribute `code` names: `data-…` text, `dataset().set("x")` (Rust),
/// `dataset.x` and an alias of `document.body.dataset` (JS).
fn data_attributes(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in code.match_indices("data-") {
        let rest = &code[i..];
        let end = rest.find(|c: char| !(c.is_ascii_lowercase() || c == '-')).unwrap_or(rest.len());
        if end > "data-".len() {
            out.push(rest[..end].trim_end_matches('-').to_owned());
        }
    }
    let mut props: Vec<&str> = Vec::new();
    for lead in ["dataset().set(\"", "dataset().get(\"", "dataset."] {
        props.extend(code.match_indices(lead).map(|(i, _)| ident(&code[i + lead.len()..])));
    }
    for (i, _) in code.match_indices("= document.body.dataset;") {
        let alias = code[..i].trim_end().rsplit(' ').next().unwrap_or("");
        if !alias.is_empty() {
            let dotted = format!("{alias}.");
            // `body.x` on its own, not `document.body.x`; `body.dataset` is another alias's.
            let own = |j: usize| !code[..j].ends_with(|c: char| c == '.' || c.is_ascii_alphanumeric());
            let found = code.match_indices(&dotted).filter(|&(j, _)| own(j));
            props.extend(found.map(|(j, _)| ident(&code[j + dotted.len()..])).filter(|p| *p != "dataset"));
        }
    }
    out.extend(props.into_iter().filter(|p| !p.is_empty()).map(attribute));
    out
}

#[test]
fn embedding_md_names_every_message_and_page_signal() {
    let doc = read("docs/embedding.md");
    let mut checked = 0;
    for file in ["src/web.rs", "web/loader.js", "web/figure.js", "web/slots.js", "web/deck.js"] {
        let code = read(file);
        for name in rotlab_strings(&code).into_iter().chain(data_attributes(&code)) {
            let named = doc.contains(&format!("`{name}`")) || doc.contains(&format!("\"{name}\""));
            assert!(named, "docs/embedding.md does not name `{name}` ({file} uses it)");
            checked += 1;
        }
    }
    for name in
        ["rotlab:set", "rotlab:state", "rotlab:answer", "data-app-ready", "data-rotlab-state", "data-backend-choice"]
    {
        assert!(doc.contains(&format!("`{name}`")) || doc.contains(&format!("\"{name}\"")), "{name}");
    }
    assert!(checked >= 20, "only {checked} names found: the scanner lost the code");
}

/// The example decks in docs/decks/ (a lecturer copies them) read whole, every step's state is
/// good in its scene, and docs/decks.md names each.
#[test]
fn the_example_decks_check_clean() {
    let dir = root().join("docs/decks");
    let guide = read("docs/decks.md");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("docs/decks: {e}")) {
        let path = entry.unwrap_or_else(|e| panic!("docs/decks: {e}")).path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default().to_owned();
        if !name.ends_with(".rotlab.json") {
            continue;
        }
        let (deck, problems) = rotlab::spec::deck::Deck::parse(&read(&format!("docs/decks/{name}")))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(problems.is_empty(), "{name}: {problems:?}");
        let bad = rotlab::scenes::deck::check(&deck);
        assert!(bad.is_empty(), "{name}: {bad:?}");
        assert!(deck.steps.len() >= 6, "{name}: {} steps", deck.steps.len());
        assert!(guide.contains(&format!("decks/{name}")), "docs/decks.md does not name {name}");
        seen += 1;
    }
    assert!(seen > 0, "no example deck in docs/decks/");
}
