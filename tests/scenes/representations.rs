//! Golden renders of the `representations` scene: one rotation in every form, in both themes
//! and at the iframe size.

use crate::common::*;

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
