//! Golden renders of the `squad` scene (piecewise slerp vs squad through several keys).

mod common;
use common::*;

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
fn the_object_follows_the_chosen_method() {
    let squad = render("scene=squad&t=0.6&method=squad", 480, 270, false);
    let slerp = render("scene=squad&t=0.6&method=slerp", 480, 270, false);
    assert!(coverage(&squad) > 0.05);
    let d = diff(&squad, &slerp);
    assert!(d.differing > 100, "switching the method changed only {} pixels", d.differing);
}

#[test]
fn hostile_states_render_with_defaults() {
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
