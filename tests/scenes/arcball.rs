//! Golden renders of the `arcball` scene (slide "Quaternion Code": camera control, gltb.c):
//! Shoemake's arcball beside the gltb.c trackball, after the scripted closed loop.

use crate::common::*;

#[test]
fn golden_arcball_loop_light() {
    check_golden("arcball-loop-light", "scene=arcball&loop=1", 640, 360, false);
}

#[test]
fn golden_arcball_constrained_dark() {
    check_golden("arcball-constrained-dark", "scene=arcball&loop=1&axis=y&rot=axis-angle:1,0,0,30", 640, 360, true);
}

#[test]
fn golden_arcball_iframe_size() {
    check_golden(
        "arcball-two-rots-400x300",
        "scene=arcball&rot=euler:xyz:20,30,0;euler:xyz:-10,50,20&axis=x",
        400,
        300,
        false,
    );
}

#[test]
fn only_the_loop_shows_the_warning_for_gltb() {
    if no_gpu() {
        return;
    }
    // gltb's "NOT home" line is in the warning colour; nothing else in the scene is.
    for dark in [false, true] {
        let looped = render("scene=arcball&loop=1", 640, 360, dark);
        assert!(warning_pixels(&looped) > 40, "dark={dark}: no warning text after the loop");
        let still = render("scene=arcball", 640, 360, dark);
        // A few anti-aliased edge pixels can fall within the tolerance of the dark theme's
        // lighter warning shade; words in it would be hundreds.
        assert!(warning_pixels(&still) <= 5, "dark={dark}: {} warning pixels without the loop", warning_pixels(&still));
    }
}

#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for s in [
        "scene=arcball&rot=wxyz:0,0,0,0&axis=w&loop=2&play=x",
        "scene=arcball&rot=euler:xyz:1,2,3;euler:xyz:1,2,3;euler:xyz:1,2,3",
        "scene=arcball&loop=1&play=1&axis=z",
    ] {
        let px = render(s, 200, 150, false);
        assert_eq!(px.len(), 200 * 150 * 4, "{s}");
    }
}
