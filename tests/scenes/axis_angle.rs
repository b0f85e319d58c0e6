use crate::common::*;

// Golden renders and pixel checks of the `axis-angle` scene (see `tests/common/mod.rs`;
// `UPDATE_GOLDEN=1 cargo test --test scenes axis_angle::` re-blesses).

#[test]
fn golden_axis_angle_light() {
    check_golden("axis-angle-light", "scene=axis-angle", 640, 360, false);
}

#[test]
fn golden_axis_angle_step2_dark() {
    check_golden(
        "axis-angle-step2-dark",
        "scene=axis-angle&step=2&rot=axis-angle:0,1,0.3,70&r=1,0.5,0.2",
        640,
        360,
        true,
    );
}

#[test]
fn golden_axis_angle_concat_iframe_size() {
    check_golden("axis-angle-concat-400x300", "scene=axis-angle&part=concat", 400, 300, false);
}

#[test]
fn each_step_adds_to_the_picture_and_theta_turns_the_result() {
    if no_gpu() {
        return;
    }
    let shots: Vec<Vec<u8>> = (1..=4).map(|k| render(&format!("scene=axis-angle&step={k}"), 320, 240, false)).collect();
    for k in 1..4 {
        assert!(diff(&shots[k - 1], &shots[k]).differing > 100, "step {} → {} changed too little", k, k + 1);
    }
    let a = render("scene=axis-angle&rot=axis-angle:0.2,1,0.1,30", 320, 240, false);
    let b = render("scene=axis-angle&rot=axis-angle:0.2,1,0.1,150", 320, 240, false);
    assert!(diff(&a, &b).differing > 200);
}

#[test]
fn a_bad_vector_shows_a_note_and_keeps_the_default() {
    if no_gpu() {
        return;
    }
    let ok = render("scene=axis-angle", 320, 240, false);
    let bad = render("scene=axis-angle&r=0,0,0", 320, 240, false);
    assert!(warning_pixels(&bad) > warning_pixels(&ok) + 200, "the note is drawn");
    let nan = render("scene=axis-angle&r=nan,1,0", 320, 240, false);
    assert!(warning_pixels(&nan) > warning_pixels(&ok) + 200);
}
