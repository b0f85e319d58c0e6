//! Golden renders of the `slerp` scene: stereographic and orthographic, the long way, the
//! pole at q0 with shells, and fibres at the iframe size.

use crate::common::*;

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
