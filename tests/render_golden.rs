//! Offscreen renders on the headless GPU (lavapipe in CI) compared with golden PNGs in
//! `tests/golden/`. `UPDATE_GOLDEN=1 cargo test --test render_golden` re-blesses them; on a
//! mismatch the actual image and a diff are written to `target/golden-failures/`.
//!
//! Tolerance: lavapipe is deterministic for one Mesa build, but other builds may differ in
//! MSAA edge coverage and in the last bits of `pow`/`normalize`, which moves anti-aliased
//! edge pixels by a few levels and rarely flips one. egui's text is tessellated on the CPU
//! and identical everywhere. So: a pixel "differs" when a channel is off by more than
//! 16/255, and at most 0.3 % of pixels may differ, with a mean absolute error under 0.6/255.

use rotlab::headless::{HeadlessRenderer, RenderOptions};
use rotlab::render::offscreen::{read_png, write_png};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

const CHANNEL_TOLERANCE: u8 = 16;
const MAX_DIFFERING_FRACTION: f64 = 0.003;
const MAX_MEAN_ABS_ERROR: f64 = 0.6;

fn renderer() -> &'static Mutex<HeadlessRenderer> {
    static R: OnceLock<Mutex<HeadlessRenderer>> = OnceLock::new();
    R.get_or_init(|| {
        Mutex::new(HeadlessRenderer::new().unwrap_or_else(|e| {
            panic!("golden renders need a GPU adapter (lavapipe: apt-get install mesa-vulkan-drivers): {e}")
        }))
    })
}

fn render(state: &str, w: u32, h: u32, dark: bool) -> Vec<u8> {
    let mut r = renderer().lock().unwrap_or_else(|p| p.into_inner());
    let opts = RenderOptions { width: w, height: h, pixels_per_point: 1.0, dark };
    r.render(state, opts).unwrap_or_else(|e| panic!("render {state:?} failed: {e}"))
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

struct Diff {
    differing: usize,
    mean_abs: f64,
    image: Vec<u8>,
}

fn diff(a: &[u8], b: &[u8]) -> Diff {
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

fn check_golden(name: &str, state: &str, w: u32, h: u32, dark: bool) {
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

#[test]
fn golden_representations_light() {
    check_golden("representations-light", "scene=representations&rot=euler:xyz:20,30,40", 640, 360, false);
}

#[test]
fn golden_representations_dark() {
    check_golden("representations-dark", "scene=representations&rot=wxyz:0.5,0.5,0.5,0.5", 640, 360, true);
}

#[test]
fn golden_representations_iframe_size() {
    check_golden("representations-400x300", "scene=representations&rot=axis-angle:0,1,0,90", 400, 300, false);
}

/// Fraction of pixels that are not the background colour of the top-left corner.
fn coverage(px: &[u8]) -> f64 {
    let bg = &px[..3];
    let n = px.chunks_exact(4).filter(|p| p.iter().zip(bg).any(|(a, b)| a.abs_diff(*b) > 24)).count();
    n as f64 / (px.len() / 4) as f64
}

#[test]
fn render_draws_the_object_and_follows_the_rotation() {
    let a = render("scene=representations&rot=euler:xyz:0,0,0", 320, 240, false);
    let b = render("scene=representations&rot=euler:xyz:0,90,0", 320, 240, false);
    let c = coverage(&a);
    assert!(c > 0.03, "the view looks empty: only {:.1}% of pixels drawn", c * 100.0);
    let d = diff(&a, &b);
    assert!(d.differing > 500, "turning the object by 90° changed only {} pixels", d.differing);
}

#[test]
fn light_and_dark_themes_differ() {
    let light = render("scene=representations", 200, 150, false);
    let dark = render("scene=representations", 200, 150, true);
    let l = light[0] as u32 + light[1] as u32 + light[2] as u32;
    let k = dark[0] as u32 + dark[1] as u32 + dark[2] as u32;
    assert!(l > 600 && k < 150, "background light {l}, dark {k}");
}

#[test]
fn hostile_states_render_with_defaults() {
    for s in [
        "scene=representations&rot=wxyz:nan,0,0,0",
        "scene=representations&rot=axis-angle:0,0,0,90",
        "scene=nope&cam=wxyz:0,0,0,0",
        "%%%&&==&rot=",
        "scene=representations&rot=matrix:1,2,3,4,5,6,7,8,9",
        "scene=representations&embed=maybe",
    ] {
        let px = render(s, 160, 120, false);
        assert_eq!(px.len(), 160 * 120 * 4, "{s}");
    }
}

#[test]
fn out_of_range_sizes_are_errors() {
    let mut r = renderer().lock().unwrap_or_else(|p| p.into_inner());
    for (w, h) in [(0, 10), (10, 0), (100_000, 10)] {
        let opts = RenderOptions { width: w, height: h, pixels_per_point: 1.0, dark: false };
        assert!(r.render("scene=representations", opts).is_err(), "{w}x{h}");
    }
}

#[test]
fn golden_gimbal_locked() {
    check_golden("gimbal-locked", "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10", 640, 360, false);
}

#[test]
fn golden_gimbal_free_dark() {
    check_golden("gimbal-free-dark", "scene=gimbal&seq=zxz&rot=euler:zxz:30,60,20", 640, 360, true);
}

#[test]
fn golden_gimbal_demo_iframe_size() {
    check_golden("gimbal-demo-400x300", "scene=gimbal&seq=xyz&rot=euler:xyz:20,90,0&demo=1", 400, 300, false);
}

#[test]
fn golden_euler_same_image() {
    check_golden("euler-same", "scene=euler", 640, 360, false);
}

#[test]
fn golden_euler_paths() {
    check_golden("euler-paths", "scene=euler&part=paths&t=0.6", 640, 360, true);
}

/// Pixels of the warning colour (#CC79A7, reddish purple), which only gimbal lock shows.
fn warning_pixels(px: &[u8]) -> usize {
    px.chunks_exact(4)
        .filter(|p| p[0].abs_diff(0xCC) < 20 && p[1].abs_diff(0x79) < 20 && p[2].abs_diff(0xA7) < 20)
        .count()
}

#[test]
fn locked_gimbal_shows_the_lock_highlight() {
    let locked = render("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10", 640, 360, false);
    let free = render("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10", 640, 360, false);
    let (l, f) = (warning_pixels(&locked), warning_pixels(&free));
    assert!(l > 1000 && f < 50, "warning-coloured pixels: locked {l}, free {f}");
}

#[test]
fn golden_slerp_stereo() {
    check_golden("slerp-stereo", "scene=slerp", 640, 360, false);
}

#[test]
fn golden_slerp_ortho_dark() {
    check_golden("slerp-ortho-dark", "scene=slerp&proj=ortho&t=0.5", 640, 360, true);
}

#[test]
fn golden_slerp_long_way_iframe_size() {
    check_golden("slerp-long-400x300", "scene=slerp&long=1&t=0.7", 400, 300, false);
}

#[test]
fn default_page_is_slerp() {
    let default = render("", 320, 240, false);
    let slerp = render("scene=slerp", 320, 240, false);
    assert_eq!(diff(&default, &slerp).differing, 0, "an empty hash must open the slerp scene");
}
