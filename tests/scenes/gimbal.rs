//! Golden renders of the `gimbal` scene (locked, free, the demonstration at the iframe size)
//! and its lock highlight.

use crate::common::*;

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
