use crate::common::*;

// Golden renders and pixel checks of the `matrix-drift` scene (see `tests/common/mod.rs`;
// `UPDATE_GOLDEN=1 cargo test --test scenes matrix_drift::` re-blesses).

#[test]
fn golden_matrix_drift_light() {
    check_golden("matrix-drift-light", "scene=matrix-drift", 640, 360, false);
}

#[test]
fn golden_matrix_drift_repair_dark() {
    check_golden("matrix-drift-repair-dark", "scene=matrix-drift&part=repair&steps=100", 640, 360, true);
}

#[test]
fn golden_matrix_drift_lerp_iframe_size() {
    check_golden("matrix-drift-lerp-400x300", "scene=matrix-drift&part=lerp&t=0.5", 400, 300, false);
}

#[test]
fn steps_key_jumps_to_a_drifted_state_deterministically() {
    if no_gpu() {
        return;
    }
    let start = render("scene=matrix-drift&steps=0", 320, 240, false);
    let a = render("scene=matrix-drift&steps=80", 320, 240, false);
    let b = render("scene=matrix-drift&steps=80", 320, 240, false);
    assert_eq!(diff(&a, &b).differing, 0, "the same URL renders the same drifted state");
    assert!(diff(&start, &a).differing > 500, "80 steps should move and stretch the object");
    assert!(coverage(&a) > 0.03, "the views look empty");
}

#[test]
fn lerp_changes_with_t_and_bad_values_show_a_note() {
    if no_gpu() {
        return;
    }
    let a = render("scene=matrix-drift&part=lerp&t=0", 320, 240, false);
    let b = render("scene=matrix-drift&part=lerp&t=0.5", 320, 240, false);
    assert!(diff(&a, &b).differing > 300);
    let ok = render("scene=matrix-drift&part=drift", 320, 240, false);
    let bad = render("scene=matrix-drift&part=drift&dt=-1", 320, 240, false);
    assert!(warning_pixels(&bad) > warning_pixels(&ok) + 200, "a bad dt shows a (warning-coloured) note");
}
