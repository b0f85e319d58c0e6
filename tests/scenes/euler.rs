//! Golden renders of the `euler` scene: two triples of one orientation, and their two paths.

use crate::common::*;

#[test]
fn golden_euler_same_image() {
    check_golden("euler-same", "scene=euler", 640, 360, false);
}

#[test]
fn golden_euler_paths() {
    check_golden("euler-paths", "scene=euler&part=paths&t=0.6", 640, 360, true);
}
