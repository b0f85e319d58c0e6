//! Golden renders of the `squad` scene (piecewise slerp, squad, the C² spline and min-accel
//! through several keys, with speed and acceleration plots).

use crate::common::*;

#[test]
fn golden_squad_light() {
    check_golden("squad-light", "scene=squad", 640, 360, false);
}

#[test]
fn golden_squad_dark_slerp_ortho() {
    check_golden("squad-slerp-ortho-dark", "scene=squad&method=slerp&proj=ortho&t=0.3", 640, 360, true);
}

#[test]
fn golden_squad_iframe_size() {
    check_golden(
        "squad-five-keys-400x300",
        "scene=squad&keys=euler:xyz:0,0,0;euler:xyz:60,0,0;euler:xyz:60,70,0;euler:xyz:0,70,60;euler:xyz:-40,20,100&t=0.6",
        400,
        300,
        false,
    );
}

#[test]
fn golden_squad_four_curves_1280x720() {
    check_golden("squad-four-1280x720", "scene=squad&method=min-accel&t=0.4", 1280, 720, false);
}

#[test]
fn golden_squad_uneven_times_dark_1280x720() {
    check_golden("squad-times-dark-1280x720", "scene=squad&method=spline&times=0,0.15,0.7,1&t=0.5", 1280, 720, true);
}

#[test]
fn golden_squad_dark_400x300() {
    check_golden("squad-dark-400x300", "scene=squad&method=spline&t=0.35", 400, 300, true);
}

#[test]
fn hiding_curves_removes_them() {
    if no_gpu() {
        return;
    }
    let all = render("scene=squad&t=0.5", 480, 270, false);
    let two = render("scene=squad&t=0.5&show=slerp,squad", 480, 270, false);
    let d = diff(&all, &two);
    assert!(d.differing > 200, "hiding spline and min-accel changed only {} pixels", d.differing);
}

#[test]
fn the_object_follows_the_chosen_method() {
    if no_gpu() {
        return;
    }
    let squad = render("scene=squad&t=0.6&method=squad", 480, 270, false);
    let slerp = render("scene=squad&t=0.6&method=slerp", 480, 270, false);
    assert!(coverage(&squad) > 0.05);
    let d = diff(&squad, &slerp);
    assert!(d.differing > 100, "switching the method changed only {} pixels", d.differing);
    let min = render("scene=squad&t=0.6&method=min-accel", 480, 270, false);
    assert!(diff(&squad, &min).differing > 50, "min-accel and squad should put the object apart");
}

#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for s in [
        "scene=squad&keys=wxyz:0,0,0,0",
        "scene=squad&keys=euler:xyz:1,2,3",
        "scene=squad&keys=;;;&t=nan&method=euler&proj=x&play=7",
        "scene=squad&keys=wxyz:1,0,0,0;wxyz:-1,0,0,0;wxyz:0,1,0,0;wxyz:0,-1,0,0",
        "scene=squad&keys=axis-angle:1,0,0,179;axis-angle:1,0,0,-179;axis-angle:0,1,0,180",
    ] {
        let px = render(s, 200, 150, false);
        assert_eq!(px.len(), 200 * 150 * 4, "{s}");
    }
}
