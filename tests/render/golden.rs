//! The render layer's own pixel checks, about no one scene: the object is drawn and follows the
//! rotation, the themes differ, hostile states render as their defaults, sizes out of range are
//! errors, an empty hash is the default scene. Each scene's golden images are in
//! `tests/scenes/NAME.rs` (see `tests/common/mod.rs` for the tolerance and `UPDATE_GOLDEN=1`).

use crate::common::*;
use rotlab::headless::RenderOptions;

#[test]
fn render_draws_the_object_and_follows_the_rotation() {
    if no_gpu() {
        return;
    }
    let a = render("scene=representations&rot=euler:xyz:0,0,0", 320, 240, false);
    let b = render("scene=representations&rot=euler:xyz:0,90,0", 320, 240, false);
    let c = coverage(&a);
    assert!(c > 0.03, "the view looks empty: only {:.1}% of pixels drawn", c * 100.0);
    let d = diff(&a, &b);
    assert!(d.differing > 500, "turning the object by 90° changed only {} pixels", d.differing);
}

#[test]
fn light_and_dark_themes_differ() {
    if no_gpu() {
        return;
    }
    let light = render("scene=representations", 200, 150, false);
    let dark = render("scene=representations", 200, 150, true);
    let l = light[0] as u32 + light[1] as u32 + light[2] as u32;
    let k = dark[0] as u32 + dark[1] as u32 + dark[2] as u32;
    assert!(l > 600 && k < 150, "background light {l}, dark {k}");
}

/// A bad value shows its default, and a note says so: the picture is the default state's
/// everywhere but under the notes.
#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for (hostile, fallback) in [
        ("scene=representations&rot=wxyz:nan,0,0,0", "scene=representations"),
        ("scene=representations&rot=axis-angle:0,0,0,90", "scene=representations"),
        ("scene=nope&cam=wxyz:0,0,0,0", "scene=slerp"),
        ("%%%&&==&rot=", ""),
        ("scene=representations&rot=matrix:1,2,3,4,5,6,7,8,9", "scene=representations"),
        ("scene=representations&embed=maybe", "scene=representations"),
    ] {
        let notes = assert_renders_as(hostile, fallback, 320, 240);
        assert!(notes > 1000, "{hostile:?}: no note about the bad value ({notes} warning pixels)");
    }
}

#[test]
fn out_of_range_sizes_are_errors() {
    let Some(r) = renderer() else { return };
    let mut r = r.lock().unwrap_or_else(|p| p.into_inner());
    for (w, h) in [(0, 10), (10, 0), (100_000, 10)] {
        let opts = RenderOptions { width: w, height: h, pixels_per_point: 1.0, dark: false };
        assert!(r.render("scene=representations", opts).is_err(), "{w}x{h}");
    }
}

#[test]
fn default_page_is_slerp() {
    if no_gpu() {
        return;
    }
    let default = render("", 320, 240, false);
    let slerp = render("scene=slerp", 320, 240, false);
    assert_eq!(diff(&default, &slerp).differing, 0, "an empty hash must open the slerp scene");
}
