//! Golden renders of the `squad` scene (piecewise slerp, squad, the C² spline and min-accel
//! through several keys, with speed and acceleration plots).

use crate::common::*;
use glam::DQuat;
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::math::{MinAccelSpline, RotationSpline, SquadSpline, uniform_times};
use rotlab::spec::{ParseOptions, parse_rotation_list};
use rotlab::ui::viewport::Orbit;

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

fn state_of(state: &str) -> String {
    let ctx = egui::Context::default();
    RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), None, Orbit::Fixed).state_string()
}

/// The keys a state string holds (as the app wrote them back).
fn keys_of(state: &str) -> Vec<DQuat> {
    let v = state.split('&').find_map(|kv| kv.strip_prefix("keys=")).unwrap_or_else(|| panic!("no keys in {state}"));
    parse_rotation_list(v, &ParseOptions::default())
        .unwrap_or_else(|e| panic!("{state}: {e}"))
        .iter()
        .map(|r| r.quat)
        .collect()
}

/// Bad values (a zero quaternion, one key, empty keys, NaN `t`, unknown method, projection and
/// flag) are refused: the app keeps the defaults, writes back the default state, and draws the
/// default picture with a note naming the bad value. Key sets that are valid but hard (q and −q,
/// repeated keys, keys 180° apart) are kept, and every curve through them (squad, the C²
/// spline, min-accel) is a finite unit quaternion with finite ω and dω/dt, and draws.
#[test]
fn hostile_states_render_with_defaults() {
    let defaults = state_of("scene=squad");
    let refused = [
        "scene=squad&keys=wxyz:0,0,0,0",
        "scene=squad&keys=euler:xyz:1,2,3",
        "scene=squad&keys=;;;&t=nan&method=euler&proj=x&play=7",
    ];
    for s in refused {
        assert_eq!(state_of(s), defaults, "{s}: a bad value changed the state");
    }
    let hard = [
        "scene=squad&keys=wxyz:1,0,0,0;wxyz:-1,0,0,0;wxyz:0,1,0,0;wxyz:0,-1,0,0",
        "scene=squad&keys=axis-angle:1,0,0,179;axis-angle:1,0,0,-179;axis-angle:0,1,0,180",
    ];
    for s in hard {
        let state = state_of(s);
        assert_ne!(state, defaults, "{s}: valid keys were dropped");
        assert_eq!(state_of(&state), state, "{s}: the state does not round trip");
        let keys = keys_of(&state);
        let n = s.matches(';').count() + 1;
        assert_eq!(keys.len(), n, "{s}: {state}");
        let times = uniform_times(keys.len());
        let squad = SquadSpline::new(&keys).unwrap_or_else(|| panic!("{s}: no squad"));
        let spline = RotationSpline::new(&times, &keys).unwrap_or_else(|e| panic!("{s}: spline: {e}"));
        let min = MinAccelSpline::new(&times, &keys).unwrap_or_else(|e| panic!("{s}: min-accel: {e}"));
        for i in 0..=200 {
            let t = f64::from(i) / 200.0;
            for (name, m) in [("squad", squad.motion(t)), ("spline", spline.motion(t)), ("min-accel", min.motion(t))] {
                let finite = m.quat.is_finite() && m.omega.is_finite() && m.alpha.is_finite();
                assert!(finite, "{s}: {name} at t = {t}: {m:?}");
                assert!((m.quat.length() - 1.0).abs() < 1e-9, "{s}: {name} at t = {t}: |q| = {}", m.quat.length());
            }
        }
    }

    if no_gpu() {
        return;
    }
    for s in refused {
        let notes = assert_renders_as(s, "scene=squad", 400, 300);
        assert!(notes > 1000, "{s}: no note about the bad value ({notes} warning pixels)");
    }
    let default_px = render("scene=squad", 200, 150, false);
    for s in hard {
        let px = render(s, 200, 150, false);
        assert_eq!(px.len(), 200 * 150 * 4, "{s}");
        assert!(coverage(&px) > 0.05, "{s}: the picture is nearly empty ({:.3})", coverage(&px));
        assert!(diff(&px, &default_px).differing > 200, "{s}: drawn as the default keys");
    }
}
