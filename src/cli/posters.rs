//! `rotlab posters --out DIR [PAGE.html …]`: the pictures a course page shows before an embed's
//! first frame (web/figure.js): each scene's default embed and every rotlab iframe of the
//! given pages, light and dark, 1× and 2×, rendered offscreen as `rotlab render` does, with an
//! `index.json` that maps each link to its files.

use std::collections::BTreeMap;
use std::path::PathBuf;

use super::{CliError, Io};
use crate::headless::{HeadlessRenderer, RenderOptions};
use crate::render::offscreen::write_png;

pub(super) const HELP: &str = "\
Each link is keyed by its hash's keys sorted, without `backend` (web/figure.js's posterKey);
an iframe's size comes from its width and height attributes (480×300 without them).
index.json: {\"rotlab_posters\": 1, \"posters\": {KEY: {\"light@1x\": FILE, \"dark@2x\": FILE, …}}}.

Examples:
  rotlab posters --out dist/posters web/many-embeds.html web/embed-example.html
  rotlab posters --out /tmp/p --scales 1 --themes light";

/// An embed's size when its iframe does not say (many-embeds.html's).
const DEFAULT_SIZE: (u32, u32) = (480, 300);

#[derive(clap::Args, Debug)]
pub(super) struct Args {
    /// Directory to write the pictures and index.json into (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Device pixel ratios to render, comma-separated.
    #[arg(long, value_name = "LIST", default_value = "1,2", value_delimiter = ',')]
    scales: Vec<u32>,
    /// Themes to render, comma-separated (light, dark).
    #[arg(long, value_name = "LIST", default_value = "light,dark", value_delimiter = ',')]
    themes: Vec<String>,
    /// Course pages whose rotlab iframes (`index.html#STATE`) get a poster each.
    #[arg(value_name = "PAGE.html")]
    pages: Vec<PathBuf>,
}

/// The key a poster is found by: the hash's `key=value` pairs sorted, without `backend` (the
/// picture does not depend on it) and without a leading `#`.
pub fn poster_key(hash: &str) -> String {
    let mut pairs: Vec<&str> =
        hash.trim_start_matches('#').split('&').filter(|kv| !kv.is_empty() && !kv.starts_with("backend=")).collect();
    pairs.sort_unstable();
    pairs.join("&")
}

/// The rotlab iframes of an HTML page: (hash state, width, height), in page order.
pub fn iframes(html: &str) -> Vec<(String, u32, u32)> {
    let mut out = Vec::new();
    for tag in html.split("<iframe").skip(1) {
        let tag = tag.split('>').next().unwrap_or_default();
        let attr = |name: &str| -> Option<String> {
            let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
            tag[at..].split('"').next().map(|v| v.replace("&amp;", "&"))
        };
        let Some(src) = attr("src") else { continue };
        let Some((page, hash)) = src.split_once('#') else { continue };
        if !page.ends_with("index.html") {
            continue;
        }
        let side = |name: &str, default: u32| attr(name).and_then(|v| v.parse().ok()).unwrap_or(default);
        out.push((hash.to_owned(), side("width", DEFAULT_SIZE.0), side("height", DEFAULT_SIZE.1)));
    }
    out
}

/// A short stable file stem for a key (FNV-1a, 64 bits).
fn stem(key: &str) -> String {
    let h = key.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
    format!("{h:016x}")
}

pub(super) fn run(a: Args, io: Io<'_>) -> Result<(), CliError> {
    for t in &a.themes {
        if t != "light" && t != "dark" {
            return Err(CliError::Usage(format!("--themes: {t:?} is neither light nor dark")));
        }
    }
    if let Some(s) = a.scales.iter().find(|s| !(1..=3).contains(*s)) {
        return Err(CliError::Usage(format!("--scales: {s} is not 1, 2 or 3")));
    }
    let mut links: BTreeMap<String, (String, u32, u32)> = BTreeMap::new();
    for name in crate::scenes::names() {
        let state = format!("scene={name}&embed=1");
        links.insert(poster_key(&state), (state, DEFAULT_SIZE.0, DEFAULT_SIZE.1));
    }
    for page in &a.pages {
        let html = std::fs::read_to_string(page)
            .map_err(|e| CliError::Usage(format!("cannot read {}: {e}", page.display())))?;
        for (state, w, h) in iframes(&html) {
            links.insert(poster_key(&state), (state, w, h));
        }
    }
    std::fs::create_dir_all(&a.out).map_err(|e| CliError::Usage(format!("cannot create {}: {e}", a.out.display())))?;
    let mut renderer = match HeadlessRenderer::new() {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(io.err, "rotlab posters: error: {e}");
            return Err(CliError::Failed(1));
        }
    };
    let mut index: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    let mut failed = 0;
    for (key, (state, w, h)) in &links {
        for theme in &a.themes {
            for &scale in &a.scales {
                let variant = format!("{theme}@{scale}x");
                let file = format!("{}-{variant}.png", stem(key));
                let opts = RenderOptions {
                    width: w * scale,
                    height: h * scale,
                    pixels_per_point: scale as f32,
                    dark: theme == "dark",
                };
                let done = renderer
                    .render_poster(state, opts)
                    .and_then(|px| write_png(&a.out.join(&file), opts.width, opts.height, &px));
                match done {
                    Ok(()) => {
                        index.entry(key.clone()).or_default().insert(variant, file);
                    }
                    Err(e) => {
                        failed += 1;
                        let _ = writeln!(io.err, "rotlab posters: {state} ({variant}): {e}");
                    }
                }
            }
        }
    }
    let json = serde_json::json!({ "rotlab_posters": 1, "posters": index });
    let path = a.out.join("index.json");
    std::fs::write(&path, format!("{json:#}\n"))
        .map_err(|e| CliError::Usage(format!("cannot write {}: {e}", path.display())))?;
    writeln!(
        io.out,
        "wrote {} posters of {} links and {}",
        index.values().map(BTreeMap::len).sum::<usize>(),
        links.len(),
        path.display()
    )?;
    if failed > 0 { Err(CliError::Failed(1)) } else { Ok(()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_ignore_order_and_backend_as_figure_js_does() {
        assert_eq!(poster_key("#scene=slerp&t=0.5&embed=1"), "embed=1&scene=slerp&t=0.5");
        assert_eq!(poster_key("t=0.5&backend=webgl2&scene=slerp&embed=1&"), poster_key("scene=slerp&embed=1&t=0.5"));
    }

    #[test]
    fn iframes_are_read_with_their_sizes_and_others_skipped() {
        let html = r#"<p>x</p><iframe src="../index.html#scene=gimbal&amp;embed=1" width="640" height="400" title="a"></iframe>
            <iframe src="https://example.org/video"></iframe><iframe title="b" src="../index.html#scene=slerp&amp;embed=1">"#;
        assert_eq!(
            iframes(html),
            vec![("scene=gimbal&embed=1".to_owned(), 640, 400), ("scene=slerp&embed=1".to_owned(), 480, 300)]
        );
    }

    #[test]
    fn the_course_page_has_thirty_distinct_posters() {
        let page = include_str!("../../web/many-embeds.html");
        let keys: std::collections::BTreeSet<String> = iframes(page).iter().map(|(s, ..)| poster_key(s)).collect();
        assert_eq!(keys.len(), 30);
    }
}
