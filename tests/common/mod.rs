#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test
#![allow(dead_code)] // each test binary uses a different subset
//! Golden-image machinery shared by the render and scene tests (`tests/render/`, `tests/scenes/`,
//! each `#[path]`-including this module): offscreen renders on the headless GPU (lavapipe in CI)
//! compared with golden PNGs in `tests/golden/`. `UPDATE_GOLDEN=1 cargo test --test render --test
//! scenes` re-blesses them; on a mismatch the actual image and a diff are written to
//! `target/golden-failures/`.
//!
//! Tolerance: lavapipe is deterministic for one Mesa build, but other builds may differ in
//! MSAA edge coverage and in the last bits of `pow`/`normalize`, which moves anti-aliased
//! edge pixels by a few levels and rarely flips one. egui's text is tessellated on the CPU
//! and identical everywhere. So: a pixel "differs" when a channel is off by more than
//! 16/255, and at most 0.3 % of pixels may differ, with a mean absolute error under 0.6/255.
//!
//! Without a GPU adapter the tests that need one say "no GPU adapter: golden images skipped" (once)
//! and pass, so `cargo test` on a machine without Vulkan still runs the rest. `ROTLAB_REQUIRE_GPU=1`
//! (set by `tests/run.sh`, which installs lavapipe) makes them fail instead.

use rotlab::headless::{HeadlessRenderer, RenderOptions};
use rotlab::render::offscreen::{read_png, write_png};
use std::fmt::Display;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once, OnceLock};

const CHANNEL_TOLERANCE: u8 = 16;
const MAX_DIFFERING_FRACTION: f64 = 0.003;
const MAX_MEAN_ABS_ERROR: f64 = 0.6;

/// What to install, where the error does not say it already (`RenderError::NoAdapter` does).
const INSTALL: &str = "lavapipe, Mesa's software Vulkan: apt-get install mesa-vulkan-drivers libvulkan1";

/// `ROTLAB_REQUIRE_GPU=1`: a missing adapter fails the test instead of skipping it.
pub fn gpu_required() -> bool {
    std::env::var("ROTLAB_REQUIRE_GPU").is_ok_and(|v| v.trim() == "1")
}

/// `Ok` as `Some`; a failed GPU set-up as `None` after the skip note (printed once per test
/// binary, straight to stderr so that libtest's capture of passing tests does not hide it), or
/// a panic saying what to install where `ROTLAB_REQUIRE_GPU=1`.
pub fn or_skip<T, E: Display>(gpu: Result<T, E>) -> Option<T> {
    let e = match gpu {
        Ok(t) => return Some(t),
        Err(e) => e.to_string(),
    };
    let install = if e.contains("apt-get install") { String::new() } else { format!("; install {INSTALL}") };
    if gpu_required() {
        panic!("ROTLAB_REQUIRE_GPU=1 and no GPU adapter for the golden images: {e}{install}");
    }
    static SAID: Once = Once::new();
    SAID.call_once(|| {
        let _ = writeln!(
            std::io::stderr(),
            "no GPU adapter: golden images skipped ({e}{install}; ROTLAB_REQUIRE_GPU=1 makes this fail)"
        );
    });
    None
}

/// The shared headless renderer, or `None` (see [`or_skip`]) without a GPU adapter.
pub fn renderer() -> Option<&'static Mutex<HeadlessRenderer>> {
    static R: OnceLock<Option<Mutex<HeadlessRenderer>>> = OnceLock::new();
    R.get_or_init(|| or_skip(HeadlessRenderer::new()).map(Mutex::new)).as_ref()
}

/// True when there is no GPU adapter and the test should return at once (as passed); panics
/// instead where `ROTLAB_REQUIRE_GPU=1`. Every test that renders starts with
/// `if no_gpu() { return; }`.
pub fn no_gpu() -> bool {
    renderer().is_none()
}

pub fn render(state: &str, w: u32, h: u32, dark: bool) -> Vec<u8> {
    let r = renderer()
        .unwrap_or_else(|| panic!("no GPU adapter: a test that renders must begin with `if no_gpu() {{ return; }}`"));
    let mut r = r.lock().unwrap_or_else(|p| p.into_inner());
    let opts = RenderOptions { width: w, height: h, pixels_per_point: 1.0, dark };
    r.render(state, opts).unwrap_or_else(|e| panic!("render {state:?} failed: {e}"))
}

pub fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

pub struct Diff {
    pub differing: usize,
    pub mean_abs: f64,
    pub image: Vec<u8>,
}

pub fn diff(a: &[u8], b: &[u8]) -> Diff {
    let mut differing = 0;
    let mut sum = 0u64;
    let mut image = Vec::with_capacity(a.len());
    for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let d = pa.iter().zip(pb).take(3).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        sum += pa.iter().zip(pb).take(3).map(|(x, y)| u64::from(x.abs_diff(*y))).sum::<u64>();
        if d > CHANNEL_TOLERANCE {
            differing += 1;
            image.extend_from_slice(&[255, 0, 255, 255]);
        } else {
            let g = pa[1] / 3 + 170;
            image.extend_from_slice(&[g, g, g, 255]);
        }
    }
    Diff { differing, mean_abs: sum as f64 / (a.len() as f64 / 4.0 * 3.0), image }
}

/// Renders `state` and compares it with `tests/golden/{name}.png`; returns at once (as passed)
/// without a GPU adapter, like every render test (see [`or_skip`]).
pub fn check_golden(name: &str, state: &str, w: u32, h: u32, dark: bool) {
    if no_gpu() {
        return;
    }
    let actual = render(state, w, h, dark);
    let path = golden_dir().join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        write_png(&path, w, h, &actual).expect("write golden");
        eprintln!("blessed {}", path.display());
        return;
    }
    let (gw, gh, golden) = read_png(&path)
        .unwrap_or_else(|e| panic!("missing golden {name} ({e}); run with UPDATE_GOLDEN=1 to create it"));
    let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/golden-failures");
    if (gw, gh) != (w, h) {
        panic!("golden {name} is {gw}x{gh}, render is {w}x{h}");
    }
    let d = diff(&actual, &golden);
    let fraction = d.differing as f64 / f64::from(w * h);
    if fraction > MAX_DIFFERING_FRACTION || d.mean_abs > MAX_MEAN_ABS_ERROR {
        let _ = std::fs::create_dir_all(&out);
        let _ = write_png(&out.join(format!("{name}.actual.png")), w, h, &actual);
        let _ = write_png(&out.join(format!("{name}.diff.png")), w, h, &d.image);
        panic!(
            "{name}: {:.3}% of pixels differ by > {CHANNEL_TOLERANCE}/255 (allowed {:.3}%), mean abs error {:.3} \
             (allowed {MAX_MEAN_ABS_ERROR}); wrote {}",
            fraction * 100.0,
            MAX_DIFFERING_FRACTION * 100.0,
            d.mean_abs,
            out.display()
        );
    }
}

/// Fraction of pixels that are not the background colour of the top-left corner.
pub fn coverage(px: &[u8]) -> f64 {
    let bg = &px[..3];
    let n = px.chunks_exact(4).filter(|p| p.iter().zip(bg).any(|(a, b)| a.abs_diff(*b) > 24)).count();
    n as f64 / (px.len() / 4) as f64
}

/// The warning colour (#CC79A7, reddish purple) and its text shades in both themes
/// (`Theme::ink`: warning words are drawn in the shade that reads at 4.5:1).
fn warning_colours() -> [[u8; 3]; 3] {
    use rotlab::ui::Theme;
    let shade = |dark| {
        let t = Theme { dark };
        let c = t.ink(t.warning());
        [c.r(), c.g(), c.b()]
    };
    [[0xCC, 0x79, 0xA7], shade(false), shade(true)]
}

fn is_warning(p: &[u8], colours: &[[u8; 3]; 3]) -> bool {
    colours.iter().any(|c| p[0].abs_diff(c[0]) < 20 && p[1].abs_diff(c[1]) < 20 && p[2].abs_diff(c[2]) < 20)
}

/// Pixels of the warning colour or its text shades: gimbal lock and notes on bad values.
pub fn warning_pixels(px: &[u8]) -> usize {
    let colours = warning_colours();
    px.chunks_exact(4).filter(|p| is_warning(p, &colours)).count()
}

/// Renders `hostile` and `fallback` at `w`×`h` and checks that they are the same picture
/// except inside the box of warning-coloured pixels (the notes that name the bad values, which
/// may cover the "open in rotlab" link). Returns how many warning pixels `hostile` shows.
pub fn assert_renders_as(hostile: &str, fallback: &str, w: u32, h: u32) -> usize {
    let (a, b) = (render(hostile, w, h, false), render(fallback, w, h, false));
    let (w, h) = (w as usize, h as usize);
    let colours = warning_colours();
    let warn = |p: &[u8]| is_warning(p, &colours);
    let mut notes: Option<(usize, usize, usize, usize)> = None; // x0, y0, x1, y1 (inclusive)
    let mut count = 0;
    for (i, p) in a.chunks_exact(4).enumerate() {
        if warn(p) {
            count += 1;
            let (x, y) = (i % w, i / w);
            let r = notes.get_or_insert((x, y, x, y));
            *r = (r.0.min(x), r.1.min(y), r.2.max(x), r.3.max(y));
        }
    }
    // The notes' rounded corners and text edges blend into the background just outside the box.
    let inside = |x: usize, y: usize| {
        notes.is_some_and(|(x0, y0, x1, y1)| x + 2 >= x0 && x <= x1 + 2 && y + 2 >= y0 && y <= y1 + 2)
    };
    let outside_differs = (0..w * h)
        .filter(|&i| !inside(i % w, i / w))
        .filter(|&i| {
            a[4 * i..4 * i + 3].iter().zip(&b[4 * i..4 * i + 3]).any(|(x, y)| x.abs_diff(*y) > CHANNEL_TOLERANCE)
        })
        .count();
    assert_eq!(outside_differs, 0, "{hostile:?} differs from {fallback:?} outside its notes ({notes:?})");
    count
}
