//! Golden renders and pixel checks of every scene (see `tests/common/mod.rs` for the
//! tolerance and `UPDATE_GOLDEN=1`).

use crate::common::*;
use rotlab::headless::RenderOptions;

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

#[test]
fn locked_gimbal_shows_the_lock_highlight() {
    if no_gpu() {
        return;
    }
    let locked = render("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10", 640, 360, false);
    let free = render("scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10", 640, 360, false);
    let (l, f) = (warning_pixels(&locked), warning_pixels(&free));
    // (The locked pair also carries dashes of its own axis colours over part of the pink: a
    // cue that is not colour alone.)
    assert!(l > 600 && f < 50, "warning-coloured pixels: locked {l}, free {f}");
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
fn golden_slerp_pole_at_q0_with_shells() {
    // Seen from q0, slerp is a straight line out of the centre; the shells are about q0.
    check_golden("slerp-pole-q0-light", "scene=slerp&pole=axis-angle:0,1,0,120&shells=1&t=0.6", 640, 360, false);
}

#[test]
fn golden_slerp_fibres_dark_iframe_size() {
    check_golden("slerp-fibres-dark-400x300", "scene=slerp&fibres=4&proj=stereo&t=0.5", 400, 300, true);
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
