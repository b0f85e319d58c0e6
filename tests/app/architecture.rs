//! ARCHITECTURE.md stays true: it names every folder of `src/` and every integration test
//! binary, and the items it names (`scenes::REGISTRY`, `Framing::at`, …) are still there.

use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn dirs(rel: &str) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(root().join(rel))
        .unwrap_or_else(|e| panic!("{rel}: {e}"))
        .filter_map(Result::ok)
        .filter(|e| e.path().is_dir())
        .filter_map(|e| e.file_name().into_string().ok())
        .collect();
    out.sort();
    out
}

/// All Rust source under `src/`, concatenated.
fn source() -> String {
    fn walk(dir: &Path, out: &mut String) {
        for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push_str(&std::fs::read_to_string(&p).unwrap_or_default());
            }
        }
    }
    let mut s = String::new();
    walk(&root().join("src"), &mut s);
    s
}

#[test]
fn architecture_md_names_every_folder_and_test_binary() {
    let doc = read("ARCHITECTURE.md");
    for d in dirs("src") {
        assert!(doc.contains(&format!("`src/{d}/`")), "ARCHITECTURE.md does not say what src/{d}/ is");
    }
    for d in dirs("tests") {
        if root().join("tests").join(&d).join("main.rs").exists() {
            assert!(doc.contains(&format!("`tests/{d}/`")), "ARCHITECTURE.md does not name the test binary tests/{d}/");
        }
    }
}

#[test]
fn the_items_architecture_md_names_exist() {
    let doc = read("ARCHITECTURE.md");
    let src = source();
    let mut checked = 0;
    // `a::b::C`, `Type::method`, `cx.view`: the last segment must be defined in the source.
    for span in doc.split('`').skip(1).step_by(2) {
        let item = span.split('(').next().unwrap_or(span);
        if !(item.contains("::") || item.starts_with("cx.")) || item.contains(' ') || item.contains('/') {
            continue;
        }
        let last = item.rsplit(['.', ':']).next().unwrap_or(item);
        if last.is_empty() {
            continue;
        }
        let defined = [
            format!("fn {last}"),
            format!("struct {last}"),
            format!("enum {last}"),
            format!("trait {last}"),
            format!("static {last}"),
            format!("const {last}"),
            format!("mod {last}"),
        ]
        .iter()
        .any(|d| src.contains(d.as_str()));
        assert!(defined, "ARCHITECTURE.md names `{item}`, but nothing defines {last} in src/");
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} items checked: the parser lost the doc");
}
