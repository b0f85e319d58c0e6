//! The app driven frame by frame: the walk, exercises a course page grades, overlays.

use super::*;
use crate::app::harness;

mod walk_tests {
    use super::*;

    /// Presses `key` in `app` once (a frame at `time`) and returns the state once the step's
    /// transition has ended (a frame 0.9 s later).
    fn press(ctx: &egui::Context, app: &mut RotlabApp, key: egui::Key, time: f64) -> String {
        let ev =
            egui::Event::Key { key, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() };
        harness::run(ctx, app, egui::RawInput { events: vec![ev], time: Some(time), ..Default::default() });
        harness::run(ctx, app, egui::RawInput { time: Some(time + 0.9), ..Default::default() });
        assert!(!app.is_moving(), "a step's transition outlasted its 0.8 s");
        app.state_string()
    }

    /// One step model: from a fresh start, PageDown shows `rotlab deck builtin`'s steps, view
    /// for view (each reached within its scene by a transition, into a scene by a cut).
    #[test]
    fn walking_a_fresh_lecture_shows_the_builtin_deck_step_for_step() {
        let deck = scenes::deck::builtin();
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(deck.steps[0].state.clone())), None, Orbit::Fixed);
        harness::run(&ctx, &mut app, egui::RawInput { time: Some(0.0), ..Default::default() });
        assert_eq!(app.state_string(), deck.steps[0].state, "step 1 ({})", deck.steps[0].id);
        for (i, step) in deck.steps.iter().enumerate().skip(1) {
            let seen = press(&ctx, &mut app, egui::Key::PageDown, i as f64);
            assert_eq!(seen, step.state, "step {} ({}) of the built-in deck", i + 1, step.id);
        }
        // And back again, step for step.
        for (i, step) in deck.steps.iter().enumerate().rev().skip(1) {
            let seen = press(&ctx, &mut app, egui::Key::PageUp, (2 * deck.steps.len() - i) as f64);
            assert_eq!(seen, step.state, "PageUp to step {} ({})", i + 1, step.id);
        }
    }

    #[test]
    fn page_down_walks_the_whole_lecture_from_the_first_step_and_says_where_it_ends() {
        let ctx = egui::Context::default();
        let first = scenes::REGISTRY[0].info.name;
        let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(format!("scene={first}"))), None, Orbit::Fixed);
        let mut time = 0.0;
        let mut walked: Vec<(usize, Option<usize>)> = Vec::new();
        for _ in 0..200 {
            time += 1.0;
            press(&ctx, &mut app, egui::Key::PageDown, time);
            let here = (app.lecture.current(), app.lecture.scene().current_step());
            if walked.last() == Some(&here) {
                break;
            }
            walked.push(here);
        }
        let mut want = Vec::new();
        for (i, e) in scenes::REGISTRY.iter().enumerate() {
            let n = (e.make)().steps().len();
            if n == 0 {
                want.push((i, None));
            }
            want.extend((0..n).map(|k| (i, Some(k))));
        }
        // The first press leaves the first scene's default state (its step 1 where it has steps).
        let start = want.iter().position(|w| Some(w) == walked.first()).expect("the walk starts in the lecture");
        assert_eq!(walked, want[start..], "PageDown skipped or repeated a step");
        assert!(
            app.notes.texts().any(|t| t.starts_with("The end of the lecture")),
            "no word at the end of the lecture"
        );
        assert_eq!(app.lecture.current(), scenes::REGISTRY.len() - 1, "the walk wrapped around");
    }
}

mod exercise_tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    /// A host that hands the app queued answers and records what it reports and saves.
    #[derive(Default, Clone)]
    struct CourseHost {
        start: String,
        answers: Rc<RefCell<Vec<String>>>,
        reports: Rc<RefCell<Vec<String>>>,
        saved: Rc<RefCell<Option<String>>>,
    }

    impl Host for CourseHost {
        fn initial_state(&mut self) -> String {
            self.start.clone()
        }
        fn take_answer(&mut self) -> Option<String> {
            self.answers.borrow_mut().pop()
        }
        fn report_exercise(&mut self, json: &str) {
            self.reports.borrow_mut().push(json.to_owned());
        }
        fn load_progress(&mut self) -> Option<crate::spec::json::Json> {
            self.saved.borrow().as_deref().and_then(crate::spec::json::Json::from_text)
        }
        fn save_progress(&mut self, json: &str) {
            *self.saved.borrow_mut() = Some(json.to_owned());
        }
    }

    fn frame(ctx: &egui::Context, app: &mut RotlabApp, t: f64) {
        harness::run(ctx, app, egui::RawInput { time: Some(t), ..Default::default() });
    }

    #[test]
    fn a_course_page_answers_an_exercise_and_hears_every_attempt() {
        let p = crate::exercise::problem("quat-product", 11).expect("known");
        let host = CourseHost { start: p.link.clone(), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(app.state_string().contains("ex=quat-product&seed=11"), "{}", app.state_string());
        // Not parsing, wrong, right: one report each, only two attempts.
        for a in [p.solution.clone(), p.near_miss(), "wxyz:1,".to_owned()] {
            host.answers.borrow_mut().push(a);
        }
        for t in 0..3 {
            frame(&ctx, &mut app, f64::from(t));
        }
        let reports: Vec<serde_json::Value> =
            host.reports.borrow().iter().map(|r| serde_json::from_str(r).expect("JSON")).collect();
        assert_eq!(reports.len(), 3);
        assert!(reports[0]["error"].is_string() && reports[0]["attempts"] == 0, "{:?}", reports[0]);
        assert_eq!((reports[1]["solved"].as_bool(), reports[1]["attempts"].as_u64()), (Some(false), Some(1)));
        assert_eq!((reports[2]["solved"].as_bool(), reports[2]["attempts"].as_u64()), (Some(true), Some(2)));
        assert_eq!(reports[2]["score"], 1.0);
        // Progress was saved, and a new app (a reload) reads it back.
        let again = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(again.study.progress.is_solved("quat-product"));
    }

    /// While a predict or compute question is open, the caption under the views and the views'
    /// values in words hold back the lesson (quat-product's caption names its very trap); once
    /// the solution is shown they come back, and the state carries the reveal's keys.
    #[test]
    fn an_open_question_holds_back_the_caption_until_answered_or_shown() {
        for (id, seed) in [("quat-product", 3), ("quat-order", 0), ("slerp-nlerp-fastest", 2), ("euler-where", 0)] {
            let p = crate::exercise::problem(id, seed).expect("known");
            let host = CourseHost { start: p.link.clone(), ..Default::default() };
            let ctx = egui::Context::default();
            let mut app = RotlabApp::with_host(&ctx, Box::new(host), None, Orbit::Fixed);
            assert_eq!(app.caption(), study::QUESTION_CAPTION, "{id}");
            app.exercise_action(exercises::Action::Reveal, 1.0);
            assert!(app.study.exercise.as_ref().is_some_and(|s| s.revealed), "{id}");
            assert_ne!(app.caption(), study::QUESTION_CAPTION, "{id}");
            let state = HashState::parse(&app.state_string());
            for (k, v) in HashState::parse(&p.reveal).iter() {
                assert_eq!(state.get(k), Some(v), "{id}: {k} in {}", app.state_string());
            }
        }
        let p = crate::exercise::problem("quat-product", 3).expect("known");
        let app = RotlabApp::with_host(
            &egui::Context::default(),
            Box::new(StaticHost(p.link.split("&ex=").next().unwrap_or_default().to_owned())),
            None,
            Orbit::Fixed,
        );
        assert!(app.lecture.info().caption.contains("q2 * q1"), "the scene's own caption names the order");
    }

    /// A predict question answered right shows what was predicted: slerp-way's long way round,
    /// with q1's sign as the question wrote it; the embed stays an embed.
    #[test]
    fn a_right_prediction_then_shows_it_in_the_scene() {
        let p = (0..200u64)
            .map(|seed| crate::exercise::problem("slerp-way", seed).expect("known"))
            .find(|p| p.solution == "long")
            .expect("a long-way seed");
        let host = CourseHost { start: format!("{}&embed=1", p.link), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        assert!(!app.state_string().contains("long=1"), "{}", app.state_string());
        host.answers.borrow_mut().push("short".to_owned());
        frame(&ctx, &mut app, 0.0);
        assert!(!app.state_string().contains("long=1"), "a wrong answer moves nothing: {}", app.state_string());
        host.answers.borrow_mut().push("long".to_owned());
        frame(&ctx, &mut app, 1.0);
        let state = HashState::parse(&app.state_string());
        for (k, v) in HashState::parse(&p.reveal).iter() {
            assert_eq!(state.get(k), Some(v), "{k} in {}", app.state_string());
        }
        assert_eq!(state.get("embed"), Some("1"));
        assert!(app.study.exercise.as_ref().is_some_and(|s| s.solved && !s.revealed));
    }

    #[test]
    fn bad_exercise_links_open_the_scene_with_a_note() {
        for (state, says) in [
            ("scene=gimbal&ex=nope&seed=1", "unknown exercise"),
            ("scene=gimbal&ex=gimbal-lock&seed=-3", "seed"),
            ("scene=slerp&ex=gimbal-lock&seed=1", "gimbal scene"),
        ] {
            let ctx = egui::Context::default();
            let app = RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), None, Orbit::Fixed);
            assert!(app.study.exercise.is_none(), "{state}");
            assert!(
                app.notes.texts().any(|t| t.contains(says)),
                "{state}: {:?}",
                app.notes.texts().collect::<Vec<_>>()
            );
            assert!(!app.state_string().contains("ex="), "{state}");
        }
    }

    #[test]
    fn a_make_exercise_is_measured_live_and_checked_from_the_view() {
        let p = crate::exercise::problem("gimbal-lock", 5).expect("known");
        let host = CourseHost { start: p.link.clone(), ..Default::default() };
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        frame(&ctx, &mut app, 0.0);
        let live = app.study.exercise.as_ref().and_then(|s| s.live.as_ref()).map(|(_, v)| v.correct);
        assert_eq!(live, Some(false), "the start is not at lock");
        // The solution applied as the scene's state (what a drag there would reach).
        app.apply_state(&p.reveal, 1.0);
        frame(&ctx, &mut app, 1.0);
        let live = app.study.exercise.as_ref().and_then(|s| s.live.as_ref()).map(|(_, v)| v.correct);
        assert_eq!(live, Some(true), "the revealed state is at lock: {}", app.state_string());
        app.exercise_action(exercises::Action::CheckView, 2.0);
        let last = host.reports.borrow().last().cloned().unwrap_or_default();
        assert!(last.contains("\"solved\":true"), "{last}");
    }
}

mod grading_tests {
    //! The course page, step by step: a student shows a solution, practises another,
    //! then solves the graded one; an embed stays an embed through every button.
    use super::*;
    use crate::app::exercises::Action;

    fn app(start: &str) -> (egui::Context, RotlabApp) {
        let ctx = egui::Context::default();
        let app = RotlabApp::with_host(&ctx, Box::new(StaticHost(start.to_owned())), None, Orbit::Fixed);
        (ctx, app)
    }

    fn keys(app: &RotlabApp) -> HashState {
        HashState::parse(&app.state_string())
    }

    #[test]
    fn every_card_button_keeps_an_embed_an_embed() {
        for ex in ["gimbal-lock", "slerp-way", "quat-product"] {
            let p = crate::exercise::problem(ex, 5).expect("known");
            let (_ctx, mut app) = app(&format!("{}&embed=1&controls=full&backend=webgl2", p.link));
            for action in [Action::Hint, Action::Reveal, Action::Another, Action::Close] {
                app.exercise_action(action.clone(), 1.0);
                let st = keys(&app);
                for (k, v) in [("embed", "1"), ("controls", "full"), ("backend", "webgl2")] {
                    assert_eq!(st.get(k), Some(v), "{ex} after {action:?}: {}", app.state_string());
                }
            }
        }
    }

    #[test]
    fn a_locked_seed_is_never_replaced_and_practice_is_said() {
        let p = crate::exercise::problem("quat-product", 3).expect("known");
        let (_ctx, mut app) = app(&format!("{}&embed=1&lock=1", p.link));
        app.exercise_action(Action::Reveal, 1.0);
        assert!(app.study.exercise.as_ref().is_some_and(|s| s.revealed && !s.is_practice()));
        app.exercise_action(Action::Another, 2.0);
        let st = keys(&app);
        assert_eq!((st.get("lock"), st.get("graded"), st.get("embed")), (Some("1"), Some("3"), Some("1")));
        let practice_seed = app.study.exercise.as_ref().map(|s| s.problem.seed);
        assert!(practice_seed.is_some_and(|s| s != 3), "{}", app.state_string());
        let practice = app.study.exercise.as_ref().map(|s| s.problem.clone()).expect("open");
        app.submit_answer(&practice.solution, 3.0);
        assert!(app.study.exercise.as_ref().is_some_and(|s| s.is_practice() && s.solved));
        // A reload of the practice link opens the practice numbers, the graded seed still known.
        let (_ctx2, reloaded) = app_with_progress(&app.state_string(), &app.study.progress);
        assert_eq!(
            reloaded.study.exercise.as_ref().map(|s| (s.problem.seed, s.graded)),
            Some((practice.seed, Some(3)))
        );
        app.exercise_action(Action::Graded, 4.0);
        assert_eq!(keys(&app).get("seed"), Some("3"));
        assert_eq!(keys(&app).get("graded"), None);
        let s = app.study.exercise.as_ref().expect("open");
        assert!(s.revealed && !s.is_practice(), "the graded seed's reveal is remembered");
        app.submit_answer(&p.solution, 5.0);
        let graded = app.study.progress.record("quat-product", 3).expect("graded record");
        assert!(graded.correct && !graded.solved && graded.revealed && !graded.practice, "{graded:?}");
        let other = app.study.progress.record("quat-product", practice.seed).expect("practice record");
        assert!(other.solved && other.practice, "{other:?}");
    }

    fn app_with_progress(start: &str, progress: &exercises::Progress) -> (egui::Context, RotlabApp) {
        let (ctx, mut app) = app(start);
        app.study.progress = progress.clone();
        app.apply_state(start, 0.0);
        app.study.exercise = None;
        app.apply_state(start, 0.0);
        (ctx, app)
    }
}

mod overlay_tests {
    use super::*;

    fn press(ctx: &egui::Context, app: &mut RotlabApp, key: egui::Key, t: f64) {
        let ev =
            egui::Event::Key { key, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() };
        harness::run(ctx, app, egui::RawInput { events: vec![ev], time: Some(t), ..Default::default() });
    }

    #[test]
    fn esc_closes_the_help_and_a_scene_change_closes_it_too() {
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost("scene=gimbal".into())), None, Orbit::Fixed);
        press(&ctx, &mut app, egui::Key::F1, 0.0);
        assert!(app.help.open, "F1 opens the help");
        app.guide.glossary_open = true;
        press(&ctx, &mut app, egui::Key::Escape, 0.5);
        assert!(!app.help.open && !app.guide.glossary_open, "Esc closes the help and the glossary");
        press(&ctx, &mut app, egui::Key::F1, 1.0);
        assert!(app.help.open);
        press(&ctx, &mut app, egui::Key::PageDown, 1.5);
        press(&ctx, &mut app, egui::Key::PageDown, 2.0);
        for t in 0..8 {
            press(&ctx, &mut app, egui::Key::PageDown, 2.5 + f64::from(t));
        }
        assert_ne!(app.lecture.info().name, "gimbal", "the walk left the gimbal");
        assert!(!app.help.open, "a scene change closes the help");
    }

    #[test]
    fn the_4d_toggle_turns_drags_in_s3_views_into_4d_turns() {
        let ctx = egui::Context::default();
        let mut seen = Vec::new();
        for on in [false, true] {
            ctx.data_mut(|d| d.remove::<bool>(egui::Id::unique("rotlab turn S3 in 4-D")));
            let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
                if on {
                    // What a click on the toggle does.
                    ui.ctx().data_mut(|d| d.insert_temp(egui::Id::unique("rotlab turn S3 in 4-D"), true));
                }
                seen.push(crate::ui::s3::turns_in_4d(ui));
            });
            out.textures_delta.clear();
        }
        assert_eq!(seen, [false, true]);
    }
}

mod key_rule_tests {
    //! One rule for keys: typing into any text or number field is never a shortcut.
    use super::*;
    use egui::{Event, Key, Pos2, Rect, Vec2};

    fn key(k: Key) -> Event {
        Event::Key { key: k, physical_key: None, pressed: true, repeat: false, modifiers: Default::default() }
    }

    fn frame(ctx: &egui::Context, app: &mut RotlabApp, size: Vec2, t: &mut f64, events: Vec<Event>) {
        *t += 0.05;
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, size)),
            time: Some(*t),
            events,
            ..Default::default()
        };
        harness::run(ctx, app, input);
    }

    /// Everything a shortcut changes: the scene, its step, every view's zoom, the help, presenter
    /// mode, the hidden panel and large type.
    fn shortcuts(ctx: &egui::Context, app: &mut RotlabApp) -> String {
        let step = app.lecture.scene().current_step();
        format!(
            "scene {} step {step:?} zoom {:?} help {} presenter {} hidden {} type {}",
            app.lecture.current(),
            app.lecture.cameras().zoom,
            app.help.open,
            app.presenter.on,
            app.presenter.panel_hidden,
            ctx.zoom_factor()
        )
    }

    /// Every key egui has that types one visible character, with that character.
    fn printable() -> Vec<(Key, String)> {
        Key::ALL
            .iter()
            .filter_map(|&k| {
                // The minus key's symbol is "−"; it types "-". (Arrows' symbols type nothing.)
                let s = k.symbol_or_name().replace('−', "-");
                (s.len() == 1 && s.chars().all(|c| c.is_ascii_graphic())).then_some((k, s))
            })
            .collect()
    }

    /// Tabs through the page at `size`; in every text or number field reached, types every
    /// printable key (one frame each) and then clicks it and types `−` within one frame. Returns
    /// how many fields it typed into.
    fn type_everywhere(state: &str, size: Vec2) -> usize {
        let ctx = egui::Context::default();
        let mut app =
            RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some("test".into()), Orbit::Interactive);
        let mut t = 0.0;
        for _ in 0..3 {
            frame(&ctx, &mut app, size, &mut t, vec![]);
        }
        let keys = printable();
        let mut seen = Vec::new();
        for _ in 0..80 {
            frame(&ctx, &mut app, size, &mut t, vec![key(Key::Tab)]);
            frame(&ctx, &mut app, size, &mut t, vec![]);
            let Some(id) = ctx.memory(|m| m.focused()) else { continue };
            if !ctx.text_edit_focused() || seen.contains(&id) {
                continue;
            }
            seen.push(id);
            let before = shortcuts(&ctx, &mut app);
            for (k, text) in &keys {
                let focus = ctx.memory(|m| m.focused());
                assert_eq!(focus, Some(id), "{state} at {size:?}: the key before {text:?} took the field's focus");
                frame(&ctx, &mut app, size, &mut t, vec![key(*k), Event::Text(text.clone())]);
                let after = shortcuts(&ctx, &mut app);
                assert_eq!(after, before, "{state} at {size:?}: typing {text:?} into a field was a shortcut");
            }
            // A click on the field and a key typed within one frame (a quick student, or a slow
            // frame): the key is still the field's.
            frame(&ctx, &mut app, size, &mut t, vec![key(Key::Escape)]);
            frame(&ctx, &mut app, size, &mut t, vec![]);
            // (A number box is a narrow button again once it lets go of the keys.)
            // A field scrolled out of sight cannot be clicked.
            let screen = Rect::from_min_size(Pos2::ZERO, size);
            if let Some(r) = ctx
                .read_response(id)
                .filter(|r| r.interact_rect.is_positive() && screen.contains(r.interact_rect.center()))
            {
                let at = r.interact_rect.center();
                let press = |pressed| Event::PointerButton {
                    pos: at,
                    button: egui::PointerButton::Primary,
                    pressed,
                    modifiers: Default::default(),
                };
                frame(&ctx, &mut app, size, &mut t, vec![Event::PointerMoved(at)]);
                frame(
                    &ctx,
                    &mut app,
                    size,
                    &mut t,
                    vec![press(true), press(false), key(Key::Minus), Event::Text("-".into())],
                );
                let after = shortcuts(&ctx, &mut app);
                assert_eq!(after, before, "{state} at {size:?}: click then `-` in a field was a shortcut");
                // Back to where the Tab walk was.
                ctx.memory_mut(|m| m.request_focus(id));
                frame(&ctx, &mut app, size, &mut t, vec![]);
            }
        }
        seen.len()
    }

    #[test]
    fn typing_into_any_field_is_never_a_shortcut() {
        let mut states: Vec<String> = scenes::names().map(|n| format!("scene={n}")).collect();
        // The answer box of a compute exercise, and a make exercise's panel of sliders.
        states.push(crate::exercise::problem("quat-product", 3).expect("known").link);
        states.push(crate::exercise::problem("gimbal-lock", 5).expect("known").link);
        let mut total = 0;
        for state in &states {
            for size in [Vec2::new(1280.0, 720.0), Vec2::new(360.0, 640.0)] {
                total += type_everywhere(state, size);
            }
        }
        // Number boxes beside every slider, key editors, the answer box: dozens in all.
        assert!(total >= 20, "only {total} fields reached by Tab");
    }

    #[test]
    fn keys_are_still_shortcuts_when_no_field_has_them() {
        let ctx = egui::Context::default();
        let mut app = RotlabApp::with_host(
            &ctx,
            Box::new(StaticHost("scene=gimbal".to_owned())),
            Some("test".into()),
            Orbit::Interactive,
        );
        let size = Vec2::new(1280.0, 720.0);
        let mut t = 0.0;
        frame(&ctx, &mut app, size, &mut t, vec![]);
        frame(&ctx, &mut app, size, &mut t, vec![key(Key::Minus), Event::Text("-".into())]);
        let zoom = &app.lecture.cameras().zoom;
        assert!(!zoom.is_empty() && zoom.iter().all(|&z| z < 1.0), "{zoom:?}");
        frame(&ctx, &mut app, size, &mut t, vec![key(Key::P), Event::Text("p".into())]);
        assert!(app.presenter.on);
    }
}

mod figure_tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    /// A page that keeps what a figure hands it (web/figure.js's sessionStorage record).
    #[derive(Clone)]
    struct KeepingHost {
        start: String,
        extra: Rc<RefCell<Option<String>>>,
    }

    impl Host for KeepingHost {
        fn initial_state(&mut self) -> String {
            self.start.clone()
        }
        fn load_extra(&mut self) -> Option<String> {
            self.extra.borrow().clone()
        }
        fn save_extra(&mut self, text: &str) {
            *self.extra.borrow_mut() = Some(text.to_owned());
        }
    }

    fn open(host: &KeepingHost) -> (egui::Context, RotlabApp) {
        let ctx = egui::Context::default();
        let app = RotlabApp::with_host(&ctx, Box::new(host.clone()), None, Orbit::Fixed);
        (ctx, app)
    }

    fn answer(app: &RotlabApp) -> Option<&str> {
        app.study.exercise.as_ref().map(|s| s.answer.as_str())
    }

    #[test]
    fn a_restarted_figure_gets_back_the_answer_being_typed_and_only_for_its_exercise() {
        let host = KeepingHost { start: "scene=matrix-drift&ex=drift-det&seed=7".into(), extra: Rc::default() };
        let (ctx, mut app) = open(&host);
        harness::run(&ctx, &mut app, egui::RawInput { time: Some(0.1), ..Default::default() });
        app.study.exercise.as_mut().expect("drift-det is open").answer = "1.0\nand a second line".into();
        harness::run(&ctx, &mut app, egui::RawInput { time: Some(0.2), ..Default::default() });
        let kept = host.extra.borrow().clone().expect("the figure handed its extra state to the page");
        assert!(kept.contains("drift-det 7"), "{kept}");

        // The embed was released and reloads: the same state, the same record.
        let (_ctx, again) = open(&host);
        assert_eq!(answer(&again), Some("1.0\nand a second line"));

        // Another seed is another problem: its answer box starts empty.
        let other = KeepingHost { start: "scene=matrix-drift&ex=drift-det&seed=8".into(), ..host.clone() };
        assert_eq!(answer(&open(&other).1), Some(""));

        // A record this build cannot read is a lost draft, not an error.
        for broken in ["{not ours", "rotlab-extra 1", "rotlab-extra 9\ndrift-det 7\n1.0", ""] {
            *host.extra.borrow_mut() = Some(broken.into());
            assert_eq!(answer(&open(&host).1), Some(""), "{broken:?}");
        }
    }

    #[test]
    fn an_emptied_answer_box_is_kept_empty() {
        let host = KeepingHost { start: "scene=matrix-drift&ex=drift-det&seed=7".into(), extra: Rc::default() };
        let (ctx, mut app) = open(&host);
        app.study.exercise.as_mut().expect("open").answer = "0.5".into();
        harness::run(&ctx, &mut app, egui::RawInput { time: Some(0.1), ..Default::default() });
        app.study.exercise.as_mut().expect("open").answer.clear();
        harness::run(&ctx, &mut app, egui::RawInput { time: Some(0.2), ..Default::default() });
        assert_eq!(host.extra.borrow().as_deref(), Some(""));
        assert_eq!(answer(&open(&host).1), Some(""));
    }
}
