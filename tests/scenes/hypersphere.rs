//! Golden renders of the `hypersphere` scene (S³ itself; slides "Quaternion" and "q and −q"):
//! every presenter step, both themes, the embed sizes, and the keys `act`, `pole`, `fibres`,
//! `shells`, `proj`.

use crate::common::*;

#[test]
fn golden_hypersphere_step1_down_twice() {
    check_golden("hypersphere-1-down-light", "scene=hypersphere&step=1&t=0.4", 640, 360, false);
}

#[test]
fn golden_hypersphere_step2_s3_in_space_dark() {
    check_golden("hypersphere-2-space-dark", "scene=hypersphere&step=2", 640, 360, true);
}

#[test]
fn golden_hypersphere_step3_fibres() {
    check_golden("hypersphere-3-fibres-light", "scene=hypersphere&step=3&fibres=12", 640, 360, false);
    check_golden("hypersphere-3-fibres-dark-400x300", "scene=hypersphere&step=3", 400, 300, true);
}

#[test]
fn golden_hypersphere_step4_double_cover() {
    // t = 0.5: a 360° turn, the quaternion at −q.
    check_golden("hypersphere-4-double-cover-light", "scene=hypersphere&step=4&t=0.5", 640, 360, false);
    check_golden("hypersphere-4-double-cover-400x300", "scene=hypersphere&step=4&t=0.3", 400, 300, false);
}

#[test]
fn golden_hypersphere_step5_multiplication() {
    check_golden("hypersphere-5-left-dark", "scene=hypersphere&step=5&act=left&t=0.6", 640, 360, true);
    check_golden("hypersphere-5-right-400x300", "scene=hypersphere&step=5&act=right&t=0.6", 400, 300, false);
}

#[test]
fn golden_hypersphere_step6_ortho_with_a_pole() {
    check_golden(
        "hypersphere-6-ortho-pole-light",
        "scene=hypersphere&step=6&proj=ortho&pole=axis-angle:1,0,0,60&rot=euler:xyz:10,150,30",
        640,
        360,
        false,
    );
}

#[test]
fn every_step_draws_something_at_every_size() {
    if no_gpu() {
        return;
    }
    for step in 1..=6 {
        for (w, h) in [(1280, 720), (400, 300), (360, 640)] {
            let px = render(&format!("scene=hypersphere&step={step}&fibres=24"), w, h, step % 2 == 0);
            // Thin lines and faint shells on a plain ground (step 1 the thinnest): little ink.
            let least = if step == 1 { 0.01 } else { 0.02 };
            let c = coverage(&px);
            assert!(c > least, "step {step} at {w}x{h}: nearly blank ({c})");
        }
    }
}

/// Bad values show the defaults with a note: the same picture as the defaults but for the note.
#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for (hostile, fallback) in [
        ("scene=hypersphere&step=9&fibres=99&act=up", "scene=hypersphere"),
        ("scene=hypersphere&rot=wxyz:0,0,0,0&pole=xyzw:nan,0,0,1&shells=maybe", "scene=hypersphere"),
        ("scene=hypersphere&step=3&fibres=-1&t=2", "scene=hypersphere&step=3"),
    ] {
        let notes = assert_renders_as(hostile, fallback, 400, 300);
        assert!(notes > 1000, "{hostile:?}: no note about the bad value ({notes} warning pixels)");
    }
}
