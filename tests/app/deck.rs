//! Playing a deck (spec "Decks"): a `deck=1.DATA&step=S` link opens at its step, PageDown moves
//! within a scene by a transition and across scenes by a cut, PageUp goes back, Home / End go
//! to the ends, the ends say so, the address bar carries the deck and its step while the view's
//! own state is reported beside it, and a link that does not read is a note, never a panic.

use crate::host::Recorder;
use rotlab::app::harness::{self, Harness};
use rotlab::spec::deck::{Deck, Step};
use rotlab::spec::hash::HashState;
use rotlab::spec::rotation::parse_rotation;
use rotlab::ui::viewport::Orbit;

fn step(id: &str, state: &str, caption: &str, ms: u32) -> Step {
    Step { id: id.into(), state: state.into(), caption: Some(caption.into()), notes: None, transition_ms: ms }
}

/// The spec's gimbal story, three steps: two in the gimbal (a 1 s move), then a cut to slerp.
fn gimbal_deck() -> Deck {
    Deck {
        title: "Gimbal lock".into(),
        steps: vec![
            step("rings", "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,40,20", "Three rings, three angles.", 0),
            step("lock", "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,20", "Two rings in one plane.", 1000),
            step("way-out", "scene=slerp", "Quaternions have no such pose.", 800),
        ],
    }
}

/// Every text drawn in a frame.
fn texts(out: &egui::FullOutput) -> Vec<String> {
    fn walk(shape: &egui::Shape, out: &mut Vec<String>) {
        match shape {
            egui::Shape::Text(t) => out.push(t.galley.text().to_owned()),
            egui::Shape::Vec(v) => v.iter().for_each(|s| walk(s, out)),
            _ => {}
        }
    }
    let mut all = Vec::new();
    for c in &out.shapes {
        walk(&c.shape, &mut all);
    }
    all
}

fn says(out: &egui::FullOutput, what: &str) -> bool {
    texts(out).iter().any(|t| t.contains(what))
}

/// The state's `rot=` (NaN where it has none, which no rotation matches).
fn rotation(state: &str) -> glam::DQuat {
    let s = HashState::parse(state);
    s.get("rot").and_then(|r| parse_rotation(r).ok()).map_or(glam::DQuat::NAN, |r| r.quat)
}

fn same_rotation(a: glam::DQuat, b: glam::DQuat) -> bool {
    a.dot(b).abs() > 1.0 - 1e-9
}

fn app_on(link: &str) -> (Harness, crate::host::Log) {
    let log = crate::host::Log::default();
    let h = Harness::with_host(Box::new(Recorder(link.to_owned(), log.clone())), Some("test"), Orbit::Fixed);
    (h, log)
}

#[test]
fn a_deck_link_plays_with_page_keys_transitions_cuts_and_its_ends() {
    let deck = gimbal_deck();
    let link = format!("deck={}&step=rings", deck.to_link_value());
    let (mut h, log) = app_on(&link);
    let out = h.frames(2);
    let at_rings = h.state();
    assert!(at_rings.starts_with("scene=gimbal"), "{at_rings}");
    assert!(same_rotation(rotation(&at_rings), parse_rotation("euler:XYZ:30,40,20").unwrap().quat), "{at_rings}");
    assert!(says(&out, "Three rings, three angles."), "the step's caption: {:?}", texts(&out));
    assert!(says(&out, "Step 1 of 3 · Gimbal lock"), "the counter: {:?}", texts(&out));
    let address = |log: &crate::host::Log| log.borrow().last().cloned().expect("a publish");
    assert_eq!(address(&log).0, link, "the address bar carries the deck and its step");

    // PageDown within the gimbal: a 1 s transition, the rotation half way in the middle.
    h.press(egui::Key::PageDown);
    assert_eq!(address(&log), (format!("deck={}&step=lock", deck.to_link_value()), true), "a new entry");
    let lock = parse_rotation("euler:XYZ:30,90,20").unwrap().quat;
    let mut seen = Vec::new();
    for _ in 0..12 {
        h.frame();
        seen.push(rotation(&h.state()));
    }
    let start = parse_rotation("euler:XYZ:30,40,20").unwrap().quat;
    let mid = seen[4];
    assert!(!same_rotation(mid, start) && !same_rotation(mid, lock), "no move was drawn: {seen:?}");
    let (a, b) = (start.angle_between(mid), mid.angle_between(lock));
    assert!(a > 0.1 && b > 0.1, "the middle frame is between the ends: {a} {b}");
    assert!(same_rotation(*seen.last().unwrap(), lock), "the move ends at the step: {seen:?}");
    let out = h.frame();
    assert!(says(&out, "Two rings in one plane."), "{:?}", texts(&out));
    assert!(says(&out, "Step 2 of 3"), "{:?}", texts(&out));

    // Into another scene: a cut, at once.
    h.press(egui::Key::PageDown);
    assert!(h.state().starts_with("scene=slerp"), "{}", h.state());
    let out = h.frame();
    assert!(says(&out, "Quaternions have no such pose."), "{:?}", texts(&out));
    // The end says so and stays.
    h.press(egui::Key::PageDown);
    let out = h.frame();
    assert!(h.state().starts_with("scene=slerp"));
    assert!(says(&out, "The end of the deck"), "{:?}", texts(&out));

    // PageUp plays the move back: a cut into the gimbal at the lock.
    h.press(egui::Key::PageUp);
    h.frames(2);
    assert!(same_rotation(rotation(&h.state()), lock), "{}", h.state());
    // Home and End.
    h.press(egui::Key::Home);
    h.frames(15);
    assert!(same_rotation(rotation(&h.state()), start), "Home: {}", h.state());
    assert!(address(&log).0.ends_with("&step=rings"));
    let out = h.run(vec![harness::key_event(egui::Key::PageUp, true)]);
    let out2 = h.frame();
    assert!(says(&out, "The start of the deck") || says(&out2, "The start of the deck"));
    h.press(egui::Key::End);
    h.frame();
    assert!(h.state().starts_with("scene=slerp"), "End: {}", h.state());
}

#[test]
fn a_detour_is_kept_out_of_the_deck_and_back_and_forward_walk_its_steps() {
    let deck = gimbal_deck();
    let value = deck.to_link_value();
    let (mut h, log) = app_on(&format!("deck={value}&step=2&embed=1"));
    h.frames(2);
    assert!(same_rotation(rotation(&h.state()), parse_rotation("euler:XYZ:30,90,20").unwrap().quat));
    assert!(h.state().contains("embed=1"), "{}", h.state());
    // Back to step 1: the page hands the app the address it went back to.
    h.app.apply_state(&format!("deck={value}&step=rings&embed=1"), h.time);
    h.frames(3);
    let last = log.borrow().last().cloned().unwrap();
    assert_eq!(last.0, format!("deck={value}&step=rings&embed=1"), "an embed keeps embed=1 beside the deck");
    assert!(h.state().contains("embed=1"), "{}", h.state());
    // Back plays the move to the lock in reverse, over its 1 s (not step 1's 0 ms, a cut).
    assert!(!same_rotation(rotation(&h.state()), parse_rotation("euler:XYZ:30,40,20").unwrap().quat));
    h.frames(10);
    assert!(same_rotation(rotation(&h.state()), parse_rotation("euler:XYZ:30,40,20").unwrap().quat));
    // A link without the deck stops it: PageDown walks the lecture again.
    h.app.apply_state("scene=euler", h.time);
    h.frame();
    assert_eq!(log.borrow().last().unwrap().0, h.state(), "no deck in the address once it stopped");
}

#[test]
fn a_deck_that_does_not_read_or_has_bad_steps_is_a_note_and_the_good_steps_play() {
    for bad in ["deck=1.***", "deck=2.abc&step=3", "deck=@nowhere.rotlab.json", "deck=1."] {
        let (mut h, _) = app_on(bad);
        let out = h.frames(2);
        assert!(h.state().starts_with("scene=slerp"), "{bad}: {}", h.state());
        assert!(texts(&out).iter().any(|t| t.contains("deck")), "{bad}: no note: {:?}", texts(&out));
        h.press(egui::Key::PageDown);
    }
    let mut deck = gimbal_deck();
    deck.steps.insert(1, step("nowhere", "scene=nowhere", "", 0));
    let (mut h, _) = app_on(&format!("deck={}&step=zzz", deck.to_link_value()));
    let out = h.frames(2);
    assert!(says(&out, "step 2 (nowhere)"), "the bad step is named: {:?}", texts(&out));
    assert!(says(&out, "step=zzz"), "{:?}", texts(&out));
    assert!(h.state().starts_with("scene=gimbal"), "step 1 plays: {}", h.state());
}

#[test]
fn a_step_reached_by_a_transition_is_applied_whole_at_its_end() {
    // The second step opens an exercise: it opens when the move ends, as a cut to it would.
    let deck = Deck {
        title: String::new(),
        steps: vec![
            step("rings", "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,40,20", "Rings.", 0),
            step("try", "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,60,20&ex=gimbal-lock&seed=3", "Now you.", 500),
        ],
    };
    let (mut h, _) = app_on(&format!("deck={}", deck.to_link_value()));
    h.frames(2);
    assert!(!h.state().contains("ex="), "{}", h.state());
    h.press(egui::Key::PageDown);
    h.frame();
    assert!(!h.state().contains("ex=gimbal-lock"), "mid-move: {}", h.state());
    h.frames(8);
    assert!(h.state().contains("ex=gimbal-lock") && h.state().contains("seed=3"), "at the end: {}", h.state());
}

/// A host that reads decks as the page does: `Pending` for its first `n` asks (the browser
/// inflating), then the deck's JSON; it records the address bar.
struct SlowReader {
    start: String,
    pending: u32,
    log: crate::host::Log,
}

impl rotlab::app::Host for SlowReader {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.start)
    }
    fn publish(&mut self, p: &rotlab::app::Published<'_>) {
        let mut log = self.log.borrow_mut();
        if log.last().is_none_or(|(s, _)| s != p.address) {
            log.push((p.address.to_owned(), p.new_entry));
        }
    }
    fn read_deck(&mut self, link: &str) -> rotlab::app::DeckFetch {
        if self.pending > 0 {
            self.pending -= 1;
            return rotlab::app::DeckFetch::Pending;
        }
        let json = rotlab::spec::deck::json_from_link_value(link);
        rotlab::app::DeckFetch::Ready(json)
    }
}

#[test]
fn a_deck_the_page_is_still_reading_opens_at_its_step_once_read_and_the_address_keeps_it() {
    let deck = gimbal_deck();
    let link = format!("deck={}&step=lock&embed=1", deck.to_link_value());
    let log = crate::host::Log::default();
    let host = SlowReader { start: link.clone(), pending: 3, log: log.clone() };
    let mut h = Harness::with_host(Box::new(host), Some("test"), Orbit::Fixed);
    h.frames(1);
    // While it reads, the address bar is the link as given (never the view shown meanwhile).
    assert!(log.borrow().iter().all(|(a, _)| *a == link), "{:?}", log.borrow());
    let out = h.frames(6);
    let state = h.state();
    assert!(state.starts_with("scene=gimbal"), "{state}");
    assert!(same_rotation(rotation(&state), parse_rotation("euler:XYZ:30,90,20").unwrap().quat), "{state}");
    assert!(state.contains("embed=1"), "an embed stays an embed: {state}");
    assert!(says(&out, "Step 2 of 3 · Gimbal lock"), "{:?}", texts(&out));
    let (address, _) = log.borrow().last().cloned().expect("published");
    assert_eq!(HashState::parse(&address).get("step"), Some("lock"), "{address}");
}

/// What the page's reader answers for a link that does not read is a note, and the view works.
struct FailingReader(String);

impl rotlab::app::Host for FailingReader {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
    fn read_deck(&mut self, _link: &str) -> rotlab::app::DeckFetch {
        let said = "deck=@x.json: http://example.edu/x.json answered 404 Not Found".to_owned();
        rotlab::app::DeckFetch::Ready(Err(rotlab::spec::deck::DeckError::Page(said)))
    }
}

#[test]
fn a_deck_file_that_did_not_fetch_is_a_note_and_the_page_works_on() {
    let mut h = Harness::with_host(Box::new(FailingReader("deck=@x.json&step=2".into())), Some("test"), Orbit::Fixed);
    let out = h.frames(2);
    assert!(says(&out, "answered 404 Not Found"), "{:?}", texts(&out));
    let state = h.state();
    assert!(!state.contains("deck=") && !state.contains("step=2"), "{state}");
}

/// Where a text (a button's label) was drawn in `out`: the centre of the first galley that is
/// exactly `label`.
fn text_at(out: &egui::FullOutput, label: &str) -> Option<egui::Pos2> {
    fn walk(shape: &egui::Shape, label: &str, found: &mut Option<egui::Pos2>) {
        match shape {
            egui::Shape::Text(t) if found.is_none() && t.galley.text() == label => {
                *found = Some(t.pos + t.galley.rect.center().to_vec2());
            }
            egui::Shape::Vec(v) => v.iter().for_each(|s| walk(s, label, found)),
            _ => {}
        }
    }
    let mut found = None;
    for c in &out.shapes {
        walk(&c.shape, label, &mut found);
    }
    found
}

/// Clicks the button labelled `label` in the frame drawn last (`out`); returns a frame after.
fn click(h: &mut Harness, out: &egui::FullOutput, label: &str) -> egui::FullOutput {
    click_frames(h, out, label).1
}

/// As [`click`], also returning the frame of the release (where a click acts). A control the
/// layout publishes by that name (`data-rotlab-layout`'s `controls`, as the page's tests find
/// it) is pressed there; any other label where it was drawn.
fn click_frames(h: &mut Harness, out: &egui::FullOutput, label: &str) -> (egui::FullOutput, egui::FullOutput) {
    let marked = h.app.layout().controls.iter().find(|(n, _)| *n == label).map(|(_, r)| r.center());
    let at = marked.or_else(|| text_at(out, label)).unwrap_or_else(|| panic!("no {label:?} drawn: {:?}", texts(out)));
    let release = h.click(at);
    (release, h.frames(2))
}

/// The text a frame copied to the clipboard, if it copied any.
fn copied(out: &egui::FullOutput) -> Option<String> {
    out.platform_output.commands.iter().find_map(|c| match c {
        egui::OutputCommand::CopyText(t) => Some(t.clone()),
        _ => None,
    })
}

#[test]
fn a_lecturer_authors_a_three_step_deck_in_the_app_and_its_link_plays_the_same_deck() {
    let (mut h, _) = app_on("scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20");
    let mut out = h.frames(2);
    out = click(&mut h, &out, "Menu");
    out = click(&mut h, &out, "Deck");
    click(&mut h, &out, "Add this view as a step");
    h.app.apply_state("scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20", h.time);
    out = h.frames(2);
    click(&mut h, &out, "Add this view as a step");
    h.app.apply_state("scene=slerp", h.time);
    out = h.frames(2);
    out = click(&mut h, &out, "Add this view as a step");
    assert!(says(&out, "3. slerp · "), "{:?}", texts(&out));
    // A caption for the selected step (the third), then it moves up one place; the editor's
    // controls are in the layout by name (the menu's "Deck" while the menu is open).
    let named: Vec<&str> = h.app.layout().controls.iter().map(|(n, _)| *n).collect();
    for want in ["Menu", "Add this view as a step", "Caption", "Up", "Copy deck link"] {
        assert!(named.contains(&want), "{want:?} is not in the layout's controls: {named:?}");
    }
    click(&mut h, &out, "Caption");
    h.run(vec![egui::Event::Text("Quaternions have no such pose.".into())]);
    out = h.frames(2);
    out = click(&mut h, &out, "Up");
    assert!(says(&out, "2. slerp · Quaternions have no such pose."), "{:?}", texts(&out));
    // The step retaken from the view as it is now (interpolating with nlerp).
    h.app.apply_state("scene=slerp&method=nlerp", h.time);
    out = h.frames(2);
    out = click(&mut h, &out, "Use this view");
    let (release, out) = click_frames(&mut h, &out, "Copy deck link");
    let link = copied(&release).expect("the deck link was copied");
    assert!(says(&out, "Deck link copied ("), "{:?}", texts(&out));
    let value = link.split("#deck=").nth(1).expect("a deck link").to_owned();

    // A fresh app on that link: the same deck, in the order made.
    let (deck, problems) = Deck::from_link_value(&value).expect("the link reads");
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(deck.steps.iter().map(|s| s.id.as_str()).collect::<Vec<_>>(), ["gimbal", "slerp", "gimbal-2"]);
    assert_eq!(deck.steps[1].caption.as_deref(), Some("Quaternions have no such pose."));
    assert!(HashState::parse(&deck.steps[1].state).get("method") == Some("nlerp"), "{}", deck.steps[1].state);
    let (mut fresh, _) = app_on(&format!("deck={value}"));
    let out = fresh.frames(2);
    assert!(says(&out, "Step 1 of 3"), "{:?}", texts(&out));
    assert!(same_rotation(rotation(&fresh.state()), parse_rotation("euler:xyz:30,40,20").unwrap().quat));
    fresh.press(egui::Key::PageDown);
    let out = fresh.frames(3);
    assert!(fresh.state().starts_with("scene=slerp"), "{}", fresh.state());
    assert!(says(&out, "Quaternions have no such pose."), "{:?}", texts(&out));
}

/// A host that keeps the deck editor's draft as the page's localStorage does.
struct DraftHost(String, std::rc::Rc<std::cell::RefCell<Option<String>>>);

impl rotlab::app::Host for DraftHost {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
    fn load_deck_draft(&mut self) -> Option<rotlab::spec::json::Json> {
        self.1.borrow().as_deref().and_then(rotlab::spec::json::Json::from_text)
    }
    fn save_deck_draft(&mut self, json: &str) {
        *self.1.borrow_mut() = Some(json.to_owned());
    }
}

#[test]
fn the_deck_being_made_survives_a_reload() {
    let kept = std::rc::Rc::new(std::cell::RefCell::new(None));
    let host = DraftHost("scene=euler".into(), kept.clone());
    let mut h = Harness::with_host(Box::new(host), Some("test"), Orbit::Fixed);
    let mut out = h.frames(2);
    out = click(&mut h, &out, "Menu");
    out = click(&mut h, &out, "Deck");
    out = click(&mut h, &out, "Add this view as a step");
    assert!(says(&out, "1. euler · "), "{:?}", texts(&out));
    let saved = kept.borrow().clone().expect("the draft was kept at once");
    let (deck, _) = Deck::parse(&saved).expect("a deck file");
    assert_eq!(deck.steps.len(), 1);
    assert!(deck.steps[0].state.starts_with("scene=euler"), "{}", deck.steps[0].state);
    // The page again (a reload, or the browser after a crash): the draft is there.
    let mut again = Harness::with_host(Box::new(DraftHost("scene=slerp".into(), kept)), Some("test"), Orbit::Fixed);
    let mut out = again.frames(2);
    out = click(&mut again, &out, "Menu");
    out = click(&mut again, &out, "Deck");
    assert!(says(&out, "1. euler · "), "{:?}", texts(&out));
}
