//! The app's URL-hash state: every scene loads from its deep link and writes back a state that
//! loads to the same state; bad values never panic.

use crate::host::Recorder;
use rotlab::app::harness;
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::ui::viewport::Orbit;

fn app(state: &str) -> RotlabApp {
    let ctx = egui::Context::default();
    RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some("test".into()), Orbit::Fixed)
}

#[test]
fn every_scene_round_trips_its_state() {
    let names: Vec<&str> = rotlab::scenes::names().collect();
    assert!(names.len() >= 4, "{names:?}");
    for s in names {
        let first = app(&format!("scene={s}")).state_string();
        assert!(first.starts_with(&format!("scene={s}")), "{first}");
        let second = app(&first).state_string();
        assert_eq!(first, second, "scene {s}");
    }
}

#[test]
fn explicit_values_survive_a_round_trip() {
    for state in [
        "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10&demo=1",
        "scene=euler&part=paths&seq=xyz&keys=euler:xyz:0,0,0;euler:xyz:90,0,0;euler:xyz:0,90,90&t=0.25",
        "scene=representations&rot=wxyz:0.5,0.5,0.5,0.5&seq=ZYX",
        "scene=representations&rot=axis-angle:0,0,1,90&cam=wxyz:0.9,0.1,0.3,0&embed=1",
    ] {
        let a = app(state).state_string();
        let b = app(&a).state_string();
        assert_eq!(a, b, "{state}");
        for key in state.split('&').map(|kv| kv.split('=').next().unwrap_or("")) {
            assert!(a.contains(&format!("{key}=")), "{key} lost from {state}: {a}");
        }
    }
}

#[test]
fn hostile_states_never_panic() {
    let long = "x".repeat(100_000);
    for state in [
        "",
        "#",
        "scene=",
        "scene=%ZZ&rot=%",
        "scene=gimbal&rot=euler:XYZ:1e308,1e308,-0",
        "scene=gimbal&seq=XYZ&rot=euler:XYZ:inf,0,0",
        "scene=euler&keys=;;;;&t=nan",
        "scene=euler&t=2&play=yes",
        "scene=representations&cam=matrix:1,0,0,0,1,0,0,0,2",
        long.as_str(),
    ] {
        let s = app(state).state_string();
        assert!(s.starts_with("scene="), "{state:?} gave {s}");
    }
}

/// An unknown or missing scene opens the spec's default (`slerp`, as `HashState::scene` says),
/// never whichever scene happens to be listed first.
#[test]
fn unknown_scene_falls_back_to_the_default_scene() {
    assert_eq!(rotlab::spec::hash::DEFAULT_SCENE, "slerp");
    for state in ["scene=nope", "scene=", "scene=SLERP&t=0.5", "", "t=0.5"] {
        let s = app(state).state_string();
        assert!(s.starts_with("scene=slerp"), "{state:?} opened {s}");
    }
}

// The lists of scenes outside the registry (the README's, docs/scenes.md, the fuzz
// dictionary's) are generated from it and checked in docs.rs.

/// Window resized to 0×0 or tiny, minimised, DPI changes: every scene keeps running, no panic.
#[test]
fn degenerate_windows_and_dpi_changes_never_panic() {
    let names: Vec<&str> = rotlab::scenes::names().collect();
    for name in names {
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(
            &ctx,
            Box::new(StaticHost(format!("scene={name}&play=1"))),
            Some("test".into()),
            Orbit::Interactive,
        );
        for (i, (w, h, ppp)) in
            [(0.0, 0.0, 1.0), (1.0, 1.0, 1.0), (1280.0, 0.0, 2.0), (360.0, 640.0, 3.0), (800.0, 600.0, 0.5)]
                .into_iter()
                .enumerate()
        {
            let mut input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w, h))),
                time: Some(i as f64 * 0.1),
                ..Default::default()
            };
            input.viewports.entry(egui::ViewportId::ROOT).or_default().native_pixels_per_point = Some(ppp);
            harness::run(&ctx, &mut app, input);
        }
        assert!(app.state_string().starts_with(&format!("scene={name}")));
    }
}

/// Presenter mode: PageDown walks through a scene's steps, then to the next scene.
#[test]
fn presenter_keys_step_through_the_lecture() {
    let ctx = egui::Context::default();
    let mut app = app("scene=euler");
    let key = |k: egui::Key| egui::Event::Key {
        key: k,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: Default::default(),
    };
    let mut press = |k: egui::Key, time: f64| {
        let input = egui::RawInput { events: vec![key(k)], time: Some(time), ..Default::default() };
        harness::run(&ctx, &mut app, input);
        app.state_string()
    };
    let seen: Vec<String> = (0..4).map(|i| press(egui::Key::PageDown, f64::from(i))).collect();
    assert!(seen[0].starts_with("scene=euler") && seen[0].contains("part=paths"), "{seen:?}");
    assert!(seen[1].starts_with("scene=gimbal"), "{seen:?}");
    // Then the gimbal's own steps: each press changes its rotation.
    for w in seen.windows(2) {
        assert_ne!(w[0], w[1], "a key press changed nothing: {seen:?}");
    }
    assert!(seen[2..].iter().all(|s| s.starts_with("scene=gimbal") && s.contains("rot=")), "{seen:?}");
    // PageUp takes the last step back.
    assert_eq!(press(egui::Key::PageUp, 4.0), seen[2], "{seen:?}");
}

/// Work is never lost: bare arrows step nothing outside presenter mode, a step is a new history
/// entry, and a scene left and come back to is as it was (its state and its camera).
#[test]
fn arrows_history_entries_and_scenes_that_keep_their_state() {
    let ctx = egui::Context::default();
    let log = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
    let start = "scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20&cam=euler:xyz:10,0,0";
    let mut app =
        RotlabApp::with_host(&ctx, Box::new(Recorder(start.into(), log.clone())), Some("test".into()), Orbit::Fixed);
    let mut t = 0.0;
    let mut press = |app: &mut RotlabApp, k: egui::Key| {
        t += 1.0;
        let ev = egui::Event::Key {
            key: k,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Default::default(),
        };
        harness::run(&ctx, app, egui::RawInput { events: vec![ev], time: Some(t), ..Default::default() });
        app.state_string()
    };
    let s0 = press(&mut app, egui::Key::ArrowRight);
    assert!(s0.starts_with("scene=gimbal") && s0.contains("rot=") && s0.contains("cam="), "{s0}");
    assert_eq!(press(&mut app, egui::Key::ArrowRight), s0, "arrows outside presenter mode step nothing");
    let s1 = press(&mut app, egui::Key::PageDown);
    assert_ne!(s1, s0);
    assert_eq!(log.borrow().last(), Some(&(s1.clone(), true)), "a step is a new history entry");
    // Presenter mode: arrows step, until the next scene.
    press(&mut app, egui::Key::P);
    let mut before = s1.clone();
    let mut now = s1;
    for _ in 0..12 {
        if !now.starts_with("scene=gimbal") {
            break;
        }
        before = now;
        now = press(&mut app, egui::Key::ArrowRight);
    }
    assert!(!now.starts_with("scene=gimbal"), "never left the gimbal: {now}");
    assert!(!now.contains("cam="), "the next scene has its own (default) camera: {now}");
    // Back through the next scene's own steps into the gimbal: exactly as it was left.
    for _ in 0..8 {
        if now.starts_with("scene=gimbal") {
            break;
        }
        now = press(&mut app, egui::Key::ArrowLeft);
    }
    assert_eq!(now, before, "coming back restores the scene and its camera");
    assert!(
        log.borrow().iter().skip(1).all(|(_, new_entry)| *new_entry),
        "every step was a navigation: {:?}",
        log.borrow()
    );
}

/// F1 opens the help overlay, and F1 again closes it.
#[test]
fn help_opens_from_the_keyboard() {
    let ctx = egui::Context::default();
    let mut app = app("scene=slerp");
    let frame = |app: &mut RotlabApp, events: Vec<egui::Event>, t: f64| {
        let input = egui::RawInput {
            events,
            time: Some(t),
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 720.0))),
            ..Default::default()
        };
        harness::run(&ctx, app, input);
    };
    let f1 = || {
        vec![egui::Event::Key {
            key: egui::Key::F1,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Default::default(),
        }]
    };
    let help_shown = || {
        ctx.memory(|m| {
            m.areas().visible_last_frame(&egui::LayerId::new(
                egui::Order::Middle,
                egui::Id::unique(rotlab::app::HELP_WINDOW_ID),
            ))
        })
    };
    frame(&mut app, vec![], 0.0);
    assert!(!help_shown(), "help is closed at start");
    frame(&mut app, f1(), 1.0);
    frame(&mut app, vec![], 1.1);
    assert!(help_shown(), "F1 opens the help");
    frame(&mut app, f1(), 2.0);
    frame(&mut app, vec![], 2.1);
    assert!(!help_shown(), "F1 again closes it");
}

/// `controls=none|min|full` (embeds): kept in the deep link when not the default, a bad value is
/// a note and falls back to `min`.
#[test]
fn embed_controls_key_round_trips() {
    for (state, written) in [
        ("scene=slerp&embed=1&controls=full", Some("full")),
        ("scene=slerp&embed=1&controls=none", Some("none")),
        ("scene=slerp&embed=1&controls=min", None),
        ("scene=slerp&embed=1&controls=most", None),
    ] {
        let out = app(state).state_string();
        let got = out.split('&').find_map(|kv| kv.strip_prefix("controls="));
        assert_eq!(got, written, "{state} -> {out}");
    }
}

/// `backend=` is the loader's, but it stays in the state the app writes back, so a reload or a
/// shared link forces the same backend; a bad value is noted and left out.
#[test]
fn a_forced_backend_survives_the_state_round_trip() {
    for b in ["webgpu", "webgl2"] {
        let s = app(&format!("scene=gimbal&backend={b}")).state_string();
        assert!(s.contains(&format!("backend={b}")), "{s}");
        assert_eq!(app(&s).state_string(), s);
    }
    assert!(!app("scene=gimbal&backend=metal").state_string().contains("backend"));
}

/// While a predict or compute question is open the state carries nothing that answers it,
/// whatever the view was moved to: slerp-way's `long=1` and `t` stay the question's.
#[test]
fn an_open_question_keeps_its_answer_out_of_the_state() {
    let long = (0..200u64)
        .map(|seed| rotlab::exercise::problem("slerp-way", seed).expect("known"))
        .find(|p| p.solution == "long")
        .expect("a long-way seed");
    let moved = format!("{}&long=1&t=0.5", long.link);
    let written = app(&moved).state_string();
    let st = rotlab::spec::hash::HashState::parse(&written);
    assert_eq!(st.get("long"), None, "{written}");
    assert_eq!(st.get("t"), Some("0"), "{written}");
    assert_eq!(st.get("ex"), Some("slerp-way"), "{written}");
    // Without the exercise the same view writes its keys as ever.
    let plain = format!("{}&long=1&t=0.5", long.link.split("&ex=").next().unwrap_or_default());
    assert!(app(&plain).state_string().contains("long=1"), "{plain}");
}

/// An embed's title comes from its state: the example course page's three slerp embeds each
/// say what they show, and the long way round says so.
#[test]
fn embed_titles_follow_the_state() {
    let page = include_str!("../../web/many-embeds.html");
    let slerps: Vec<String> = page
        .split("#scene=slerp")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .map(|s| format!("scene=slerp{}", s.replace("&amp;", "&")))
        .collect();
    assert!(slerps.len() >= 3, "{slerps:?}");
    let titles: Vec<String> = slerps.iter().map(|s| app(s).scene_title()).collect();
    for (i, t) in titles.iter().enumerate() {
        assert!(!titles[i + 1..].contains(t), "two slerp embeds share the title {t:?}: {slerps:?}");
        let long = rotlab::spec::hash::HashState::parse(&slerps[i]).get("long") == Some("1");
        assert_eq!(t.contains("long way"), long, "{}: {t}", slerps[i]);
    }
    assert_eq!(app("scene=gimbal").scene_title(), rotlab::scenes::gimbal::INFO.title);
}
