//! Labels in the 3-D views never overlap, in every scene and its presets/steps, at the
//! projector size and the 400×300 iframe size; at 1280×720 every label finds room (at 400×300
//! a few reference labels may be left out: they are dropped, never drawn over another).

use rotlab::headless::{HeadlessRenderer, RenderOptions};

/// One state per scene and per preset/step that changes what is labelled.
const STATES: &[&str] = &[
    "scene=representations",
    "scene=matrix-drift",
    "scene=matrix-drift&part=repair",
    "scene=matrix-drift&part=lerp",
    "scene=euler",
    "scene=euler&part=paths",
    "scene=gimbal",
    "scene=gimbal&rot=euler:xyz:30,90,20",
    "scene=gimbal&demo=1&rot=euler:xyz:30,90,20",
    "scene=axis-angle&step=1",
    "scene=axis-angle&step=2",
    "scene=axis-angle&step=3",
    "scene=axis-angle&step=4",
    "scene=axis-angle&part=concat",
    "scene=quaternion",
    "scene=quaternion&preset=x-twice&part=angle",
    "scene=quaternion&part=matrix",
    "scene=hypersphere&step=1",
    "scene=hypersphere&step=2",
    "scene=hypersphere&step=3",
    "scene=hypersphere&step=4",
    "scene=hypersphere&step=5",
    "scene=hypersphere&step=5&act=right",
    "scene=hypersphere&step=6",
    "scene=slerp",
    "scene=slerp&proj=ortho",
    "scene=slerp&proj=ortho&long=1",
    "scene=slerp&from=wxyz:1,0,0,0",
    "scene=squad",
    "scene=squad&proj=ortho",
    "scene=paths",
    "scene=arcball",
];

#[test]
fn labels_never_overlap_and_find_room_on_a_projector() {
    let mut r = match HeadlessRenderer::new() {
        Ok(r) => r,
        Err(e) => panic!("no headless GPU: {e}"),
    };
    let mut dropped_small = Vec::new();
    let mut placed = 0;
    for state in STATES {
        for (w, h) in [(1280, 720), (400, 300)] {
            let report = r.placed_labels(state, RenderOptions::new(w, h)).expect("renders");
            assert!(!report.views.is_empty(), "{state} at {w}x{h}: no 3-D view reported");
            for v in &report.views {
                placed += v.rects.len();
                for (i, a) in v.rects.iter().enumerate() {
                    for b in &v.rects[i + 1..] {
                        assert!(!a.intersects(*b), "{state} at {w}x{h}: labels overlap: {a:?} and {b:?}");
                    }
                }
                if w == 1280 {
                    assert_eq!(v.dropped, 0, "{state} at 1280x720: {} label(s) found no room", v.dropped);
                } else if v.dropped > 0 {
                    dropped_small.push(format!("{state}: {}", v.dropped));
                }
            }
        }
    }
    assert!(placed > 300, "only {placed} labels placed in all: is the report wired up?");
    // Small iframes: left-out labels stay rare (each is a reference label or a crowded key).
    assert!(dropped_small.len() <= 4, "labels left out at 400x300: {dropped_small:?}");
    println!("labels left out at 400x300: {dropped_small:?}");
}
