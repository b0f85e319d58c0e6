//! Labels in the 3-D views never overlap, in every scene and its presets/steps, at the
//! projector size and the 400×300 iframe size; at 1280×720 every label finds room (at 400×300
//! a few reference labels may be left out: they are dropped, never drawn over another), and no
//! label sits on a title drawn over the view (the embed's, the quaternion views'). And in
//! the rendered pictures, every label's text reads at WCAG AA (4.5:1) against what is drawn
//! behind it, in both themes.

use crate::common::or_skip;
use rotlab::headless::{HeadlessRenderer, RenderOptions};

/// One state per scene and per preset/step that changes what is labelled: each scene's
/// `SceneInfo::label_states`, in registry order, so a new scene is checked with its own.
fn states() -> Vec<String> {
    let mut out = Vec::new();
    for e in rotlab::scenes::REGISTRY {
        for keys in e.info.label_states {
            let sep = if keys.is_empty() { "" } else { "&" };
            out.push(format!("scene={}{sep}{keys}", e.info.name));
        }
    }
    out
}

/// Every scene of the registry (the one list of scenes) has a state, and each names its scene.
#[test]
fn states_cover_the_registry() {
    let states = states();
    let scene = |s: &str| rotlab::spec::HashState::parse(s).get("scene").unwrap_or_default().to_owned();
    for name in rotlab::scenes::names() {
        assert!(states.iter().any(|s| scene(s) == name), "no label state for the scene {name}");
    }
    for s in &states {
        let st = rotlab::spec::HashState::parse(s);
        assert!(st.issues.is_empty(), "{s}: {:?}", st.issues);
    }
}

#[test]
fn labels_never_overlap_and_find_room_on_a_projector() {
    let Some(mut r) = or_skip(HeadlessRenderer::new()) else { return };
    let mut dropped_small = Vec::new();
    let mut placed = 0;
    let mut kept_clear = 0;
    let states = states();
    for state in &states {
        for (w, h) in [(1280, 720), (400, 300)] {
            let (_, report) = r.render_with_labels(state, RenderOptions::new(w, h)).expect("renders");
            assert!(!report.views.is_empty(), "{state} at {w}x{h}: no 3-D view reported");
            for v in &report.views {
                placed += v.rects.len();
                for (i, a) in v.rects.iter().enumerate() {
                    for b in &v.rects[i + 1..] {
                        assert!(!a.intersects(*b), "{state} at {w}x{h}: labels overlap: {a:?} and {b:?}");
                    }
                    for c in &v.kept_clear {
                        assert!(!a.intersects(*c), "{state} at {w}x{h}: a label {a:?} is over a title {c:?}");
                    }
                }
                kept_clear += v.kept_clear.len();
                if w == 1280 {
                    assert_eq!(v.dropped, 0, "{state} at 1280x720: {} label(s) found no room", v.dropped);
                } else if v.dropped > 0 {
                    dropped_small.push(format!("{state}: {}", v.dropped));
                }
            }
        }
    }
    assert!(placed > 300, "only {placed} labels placed in all: is the report wired up?");
    // Every render is an embed: its title (and the quaternion views' titles) are kept clear.
    assert!(kept_clear >= states.len() * 2, "only {kept_clear} kept-clear areas: are the titles registered?");
    // Small iframes: left-out labels stay rare (each is a reference label or a crowded key).
    assert!(dropped_small.len() <= 4, "labels left out at 400x300: {dropped_small:?}");
    println!("labels left out at 400x300: {dropped_small:?}");
}

/// sRGB pixel at (x, y) of an RGBA8 picture `width` wide.
fn pixel(px: &[u8], width: usize, x: usize, y: usize) -> egui::Color32 {
    let i = 4 * (y * width + x);
    egui::Color32::from_rgb(px[i], px[i + 1], px[i + 2])
}

#[test]
fn label_text_contrasts_with_what_is_behind_it_in_the_rendered_picture() {
    use rotlab::ui::theme::contrast_ratio;
    let Some(mut r) = or_skip(HeadlessRenderer::new()) else { return };
    let (w, h) = (640usize, 400usize);
    let mut checked = 0;
    let mut worst = (f64::INFINITY, String::new());
    for state in &states() {
        for dark in [false, true] {
            let opts = RenderOptions { dark, ..RenderOptions::new(w as u32, h as u32) };
            let (px, report) = r.render_with_labels(state, opts).expect("renders");
            for v in &report.views {
                for (rect, text) in v.rects.iter().zip(&v.colors) {
                    // What is behind the text: the label's backdrop just outside the glyphs (its
                    // halo, 3 points wider than the text and drawn over whatever geometry is
                    // there), along the row above the text, clear of the rounded corners and of
                    // the halo's soft edge.
                    let (x0, x1) =
                        (rect.left().ceil().max(0.0) as usize + 1, (rect.right().floor() as usize).min(w - 1) - 1);
                    let y = (rect.top().floor() as usize).saturating_sub(1).min(h - 1);
                    for x in (x0..=x1).step_by(3) {
                        let behind = pixel(&px, w, x, y);
                        let c = contrast_ratio(*text, behind);
                        checked += 1;
                        if c < worst.0 {
                            worst = (c, format!("{state} (dark {dark}): {text:?} on {behind:?} at ({x}, {y})"));
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 2000, "only {checked} samples: are labels reported?");
    println!("{checked} samples; lowest {:.2}:1 for {}", worst.0, worst.1);
    assert!(worst.0 >= 4.5, "label text below 4.5:1: {:.2}:1 for {}", worst.0, worst.1);
}
