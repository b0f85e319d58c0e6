//! The deck editor: a lecturer makes a deck of their own views ("Add this view as a step": the
//! whole state, camera and zoom included), gives each step its caption, notes and transition,
//! orders, duplicates and deletes them, and shares the deck as a link or a file (spec "Decks").
//! The draft is handed to the host after every edit (the page's localStorage, the desktop's
//! data folder), so a reload or a crash never loses it; a deck opened over it keeps the one it
//! replaced, one click away.

use egui::Ui;

use super::host::Host;
use super::{Command, Controls, mark};
use crate::spec::deck::{Deck, MAX_TRANSITION_MS, Step, is_step_id};
use crate::spec::hash::HashState;
use crate::spec::json::Json;

/// A link longer than this (characters) may be cut by some sites and mail programs.
pub const LONG_LINK: usize = 2_000;
/// Longer than this, a link is no way to share a deck: the file is.
pub const TOO_LONG_LINK: usize = 8_000;

/// The page's own keys: a deck's steps are views, the link says how it is shown.
pub const PAGE_KEYS: [&str; 4] = ["deck", "embed", "controls", "backend"];

/// What a deck link is being made for (the page deflates it asynchronously).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum LinkUse {
    Copy,
    Play,
}

#[derive(Default)]
pub(super) struct DeckEditor {
    /// A link asked for and not made yet: what it is for.
    pub pending_link: Option<LinkUse>,
    pub window_open: bool,
    pub draft: Deck,
    /// The step being edited (index into `draft.steps`).
    selected: usize,
    /// The draft as the host last kept it (its file text).
    saved: String,
    /// The draft an opened deck replaced, to bring back.
    before: Option<Deck>,
    /// What the last action came to (a link's length, a file that did not read).
    pub note: Option<String>,
    /// The draft changed since it was last handed to the host.
    edited: bool,
}

impl DeckEditor {
    /// The draft the host kept, if any (a fresh, empty one else).
    pub(super) fn load(host: &mut dyn Host) -> Self {
        let mut editor = Self::default();
        if let Some((deck, _)) = host.load_deck_draft().and_then(|j| Deck::from_json(&j).ok()) {
            editor.saved = deck.to_json();
            editor.draft = deck;
        }
        editor
    }

    /// Hands the draft to the host when an edit changed it (written only then, not per frame).
    pub(super) fn keep(&mut self, host: &mut dyn Host) {
        if !std::mem::take(&mut self.edited) {
            return;
        }
        let text = self.draft.to_json();
        if text != self.saved {
            host.save_deck_draft(&text);
            self.saved = text;
        }
    }

    /// Adds the view `state` (the app's current state) as a step after the one selected.
    pub fn add_view(&mut self, state: &str) {
        let view = HashState::parse(&view_of(state));
        let base = view.get("scene").unwrap_or("view").to_owned();
        let step = Step {
            id: self.unique_id(&base),
            state: view.to_hash_string(),
            caption: None,
            notes: None,
            transition_ms: crate::spec::deck::DEFAULT_TRANSITION_MS,
        };
        let at = if self.draft.steps.is_empty() { 0 } else { (self.selected + 1).min(self.draft.steps.len()) };
        self.draft.steps.insert(at, step);
        self.selected = at;
        self.edited = true;
    }

    /// Step `i` becomes the view `state` (the app's current state).
    pub fn retake(&mut self, i: usize, state: &str) {
        if let Some(s) = self.draft.steps.get_mut(i) {
            s.state = view_of(state);
            self.edited = true;
        }
    }

    /// An id like `base` (made a valid one) that no step has: `base`, `base-2`, `base-3`, …
    fn unique_id(&self, base: &str) -> String {
        let mut stem: String = base
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' })
            .take(32)
            .collect();
        if !is_step_id(&stem) {
            stem = "step".to_owned();
        }
        let taken = |id: &str| self.draft.steps.iter().any(|s| s.id == id);
        if !taken(&stem) {
            return stem;
        }
        (2..).map(|n| format!("{stem}-{n}")).find(|id| !taken(id)).unwrap_or(stem)
    }

    /// Moves step `i` by `by` places (−1 up, +1 down); the selection follows it.
    pub fn move_step(&mut self, i: usize, by: isize) {
        let j = i.saturating_add_signed(by);
        if i < self.draft.steps.len() && j < self.draft.steps.len() {
            self.draft.steps.swap(i, j);
            self.selected = j;
            self.edited = true;
        }
    }

    /// A copy of step `i` after it, with an id of its own.
    pub fn duplicate(&mut self, i: usize) {
        if let Some(step) = self.draft.steps.get(i).cloned() {
            let id = self.unique_id(&step.id);
            self.draft.steps.insert(i + 1, Step { id, ..step });
            self.selected = i + 1;
            self.edited = true;
        }
    }

    pub fn delete(&mut self, i: usize) {
        if i < self.draft.steps.len() {
            self.draft.steps.remove(i);
            self.selected = self.selected.min(self.draft.steps.len().saturating_sub(1));
            self.edited = true;
        }
    }

    /// Makes `deck` the draft; the one it replaces can be brought back.
    pub fn replace(&mut self, deck: Deck) {
        let old = std::mem::replace(&mut self.draft, deck);
        if !old.steps.is_empty() {
            self.before = Some(old);
        }
        self.selected = 0;
        self.edited = true;
    }

    /// Reads a deck file's JSON (opened or dropped) into the draft; says what it came to.
    pub fn open_file(&mut self, name: &str, json: Option<Json>) {
        let read =
            json.ok_or_else(|| "not JSON".to_owned()).and_then(|j| Deck::from_json(&j).map_err(|e| e.to_string()));
        self.note = Some(match read {
            Ok((deck, _)) if deck.steps.is_empty() => format!("{name}: the deck has no step that plays"),
            Ok((deck, problems)) => {
                let said = problems.iter().map(ToString::to_string).collect::<Vec<_>>().join("; ");
                let n = deck.steps.len();
                self.replace(deck);
                if said.is_empty() { format!("Opened {name}: {n} steps.") } else { format!("Opened {name}: {said}") }
            }
            Err(e) => format!("{name}: {e}"),
        });
    }

    /// The page link that plays the draft from its first step (`value`: its `deck=`), and what
    /// to say of its length.
    pub fn link(page: Option<String>, value: &str) -> (String, String) {
        let link = format!("{}#deck={value}", page.unwrap_or_default());
        let n = link.chars().count();
        let said = if n > TOO_LONG_LINK {
            format!("The link is {n} characters, too long to share: download the deck and share the file.")
        } else if n > LONG_LINK {
            format!("Deck link copied ({n} characters: some sites cut links over {LONG_LINK}; the file is safer).")
        } else {
            format!("Deck link copied ({n} characters).")
        };
        (link, said)
    }

    /// The deck file's name: its title made a file name.
    pub fn file_name(&self) -> String {
        let stem: String = self
            .draft
            .title
            .chars()
            .map(|c| if c.is_alphanumeric() { c.to_ascii_lowercase() } else { '-' })
            .collect::<String>()
            .split('-')
            .filter(|s| !s.is_empty())
            .collect::<Vec<_>>()
            .join("-");
        format!("{}.rotlab.json", if stem.is_empty() { "deck" } else { &stem })
    }

    /// Once the link asked for is made (`value`), what it was for: copied (and its length said)
    /// or played.
    pub(super) fn link_made(&mut self, ctx: &egui::Context, value: &str, page: Option<String>) -> Option<Command> {
        match self.pending_link.take()? {
            LinkUse::Play => Some(Command::Open(format!("deck={value}"))),
            LinkUse::Copy => {
                let (link, said) = Self::link(page, value);
                if link.chars().count() <= TOO_LONG_LINK {
                    ctx.copy_text(link);
                }
                self.note = Some(said);
                None
            }
        }
    }

    /// The editor's window, while open.
    pub(super) fn window(&mut self, ui: &mut Ui, cx: EditorCx<'_>) {
        let mut open = self.window_open;
        egui::Window::new("Deck")
            .open(&mut open)
            .default_width(360.0)
            // Its height follows what it holds (a note said after a copy included).
            .resizable([true, false])
            .show(ui.ctx(), |ui| self.body(ui, cx));
        self.window_open &= open;
    }

    fn body(&mut self, ui: &mut Ui, cx: EditorCx<'_>) {
        ui.horizontal(|ui| {
            ui.label("Title");
            self.edited |= ui.text_edit_singleline(&mut self.draft.title).changed();
        });
        if mark(cx.controls, ui.button("Add this view as a step"), "Add this view as a step")
            .on_hover_text("The view as it is now: camera and zoom too")
            .clicked()
        {
            // The app's state, read only when asked for (the app adds it: `add_view`).
            cx.commands.push(Command::AddDeckView);
        }
        let n = self.draft.steps.len();
        egui::ScrollArea::vertical().max_height(160.0).show(ui, |ui| {
            for (i, s) in self.draft.steps.iter().enumerate() {
                let text = format!("{}. {} · {}", i + 1, s.id, s.caption.as_deref().unwrap_or(""));
                if ui.selectable_label(i == self.selected, text).clicked() {
                    self.selected = i;
                }
            }
        });
        if let Some(i) = (self.selected < n).then_some(self.selected) {
            ui.separator();
            self.step_ui(ui, i, cx.commands, cx.controls);
        }
        ui.separator();
        ui.horizontal_wrapped(|ui| self.share_ui(ui, cx));
        if let Some(note) = &self.note {
            let r = ui.label(note).rect;
            // A new note: the window grows to hold it from the next frame, which is asked for
            // (else it waits for the next input). A window the screen cannot grow asks nothing.
            if !ui.clip_rect().contains_rect(r) && r.bottom() <= ui.ctx().content_rect().bottom() {
                ui.ctx().request_repaint();
            }
        }
    }

    /// The selected step: its words, its time, its place.
    fn step_ui(&mut self, ui: &mut Ui, i: usize, commands: &mut Vec<Command>, controls: &mut Controls) {
        let n = self.draft.steps.len();
        let s = &mut self.draft.steps[i];
        ui.label(format!("Step {} of {n}: {}", i + 1, s.id));
        let mut caption = s.caption.clone().unwrap_or_default();
        ui.label("Caption (in place of the scene's own)");
        let mut edited = false;
        if mark(controls, ui.add(egui::TextEdit::multiline(&mut caption).desired_rows(2).char_limit(600)), "Caption")
            .changed()
        {
            s.caption = (!caption.is_empty()).then_some(caption);
            edited = true;
        }
        let mut notes = s.notes.clone().unwrap_or_default();
        ui.label("Notes (for the presenter only)");
        if ui.add(egui::TextEdit::multiline(&mut notes).desired_rows(2)).changed() {
            s.notes = (!notes.is_empty()).then_some(notes);
            edited = true;
        }
        ui.horizontal(|ui| {
            ui.label("Transition");
            let ms = egui::DragValue::new(&mut s.transition_ms).range(0..=MAX_TRANSITION_MS).suffix(" ms").speed(10.0);
            edited |= ui.add(ms).changed();
        });
        self.edited |= edited;
        let state = s.state.clone();
        ui.horizontal_wrapped(|ui| {
            if ui.button("Show").on_hover_text("Show this step's view").clicked() {
                commands.push(Command::Open(state));
            }
            let retake = ui.button("Use this view").on_hover_text("This step becomes the view as it is now").clicked();
            let up = mark(controls, ui.add_enabled(i > 0, egui::Button::new("Up")), "Up").clicked();
            let down = ui.add_enabled(i + 1 < n, egui::Button::new("Down")).clicked();
            let copy = ui.button("Duplicate").clicked();
            let delete = ui.button("Delete").clicked();
            if retake {
                commands.push(Command::RetakeDeckStep(i));
            }
            match (up, down, copy, delete) {
                (true, ..) => self.move_step(i, -1),
                (_, true, ..) => self.move_step(i, 1),
                (_, _, true, _) => self.duplicate(i),
                (.., true) => self.delete(i),
                _ => {}
            }
        });
    }

    /// Play, share, keep and open.
    fn share_ui(&mut self, ui: &mut Ui, cx: EditorCx<'_>) {
        let has_steps = !self.draft.steps.is_empty();
        if ui
            .add_enabled(has_steps, egui::Button::new("Play"))
            .on_hover_text("Play the deck from its first step")
            .clicked()
        {
            self.pending_link = Some(LinkUse::Play);
        }
        if mark(cx.controls, ui.add_enabled(has_steps, egui::Button::new("Copy deck link")), "Copy deck link").clicked()
        {
            self.pending_link = Some(LinkUse::Copy);
        }
        if ui.add_enabled(has_steps, egui::Button::new("Download deck")).clicked() {
            cx.commands.push(Command::SaveFile(self.file_name(), self.draft.to_json()));
        }
        if ui.button("Open deck…").on_hover_text("A .rotlab.json file (or drop one on the page)").clicked() {
            if cx.can_pick {
                cx.commands.push(Command::PickFile);
            } else {
                self.note = Some("Drop a .rotlab.json file on this window to open it.".to_owned());
            }
        }
        if let Some(deck) = cx.playing.filter(|d| **d != self.draft)
            && ui.button("Edit the deck playing").clicked()
        {
            self.replace(deck.clone());
        }
        if self.before.is_some()
            && ui.button("Bring back the deck before").clicked()
            && let Some(before) = self.before.take()
        {
            self.replace(before);
        }
    }
}

/// A view's state as a step keeps it: without the page's own keys.
fn view_of(state: &str) -> String {
    let mut view = HashState::parse(state);
    for k in PAGE_KEYS {
        view.remove(k);
    }
    view.to_hash_string()
}

/// What the editor's window needs of the app.
pub(super) struct EditorCx<'a> {
    /// The deck playing, if any.
    pub playing: Option<&'a Deck>,
    /// The host can show a file picker (the page); else files are dropped.
    pub can_pick: bool,
    pub commands: &'a mut Vec<Command>,
    /// Its named controls, for the layout ([`mark`]).
    pub controls: &'a mut Controls,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn editor_with(views: &[&str]) -> DeckEditor {
        let mut e = DeckEditor::default();
        for v in views {
            e.add_view(v);
        }
        e
    }

    fn ids(e: &DeckEditor) -> Vec<&str> {
        e.draft.steps.iter().map(|s| s.id.as_str()).collect()
    }

    #[test]
    fn a_view_becomes_a_step_after_the_one_selected_without_the_page_keys() {
        let mut e = editor_with(&["scene=gimbal&rot=euler:xyz:1,2,3&cam=a&zoom=2&embed=1&controls=min", "scene=slerp"]);
        assert_eq!(ids(&e), ["gimbal", "slerp"]);
        assert_eq!(e.draft.steps[0].state, "scene=gimbal&rot=euler:xyz:1,2,3&cam=a&zoom=2");
        e.selected = 0;
        e.add_view("scene=gimbal&rot=euler:xyz:4,5,6");
        assert_eq!(ids(&e), ["gimbal", "gimbal-2", "slerp"], "inserted after the selected step, its own id");
        assert_eq!(e.selected, 1);
        assert!(e.draft.steps.iter().all(|s| is_step_id(&s.id)));
    }

    #[test]
    fn steps_move_duplicate_and_delete_and_the_selection_follows() {
        let mut e = editor_with(&["scene=euler", "scene=gimbal", "scene=slerp"]);
        e.move_step(2, -1);
        assert_eq!(ids(&e), ["euler", "slerp", "gimbal"]);
        assert_eq!(e.selected, 1);
        e.move_step(0, -1);
        e.move_step(2, 1);
        assert_eq!(ids(&e), ["euler", "slerp", "gimbal"], "nothing moves past the ends");
        e.duplicate(1);
        assert_eq!(ids(&e), ["euler", "slerp", "slerp-2", "gimbal"]);
        assert_eq!(e.draft.steps[2].state, e.draft.steps[1].state);
        e.delete(3);
        e.delete(7);
        assert_eq!(ids(&e), ["euler", "slerp", "slerp-2"]);
        assert!(e.selected < 3);
    }

    #[test]
    fn a_deck_opened_over_the_draft_keeps_the_one_it_replaced() {
        let mut e = editor_with(&["scene=euler"]);
        let other = editor_with(&["scene=slerp", "scene=squad"]).draft;
        let text = other.to_json();
        e.open_file("other.rotlab.json", Json::from_text(&text));
        assert_eq!(ids(&e), ["slerp", "squad"]);
        assert_eq!(e.note.as_deref(), Some("Opened other.rotlab.json: 2 steps."));
        assert_eq!(e.before.as_ref().map(|d| d.steps.len()), Some(1));
        e.open_file("bad.json", None);
        assert_eq!(e.note.as_deref(), Some("bad.json: not JSON"));
        assert_eq!(ids(&e), ["slerp", "squad"], "a file that does not read leaves the draft alone");
        e.open_file("nodeck.json", Json::from_text("{\"steps\": []}"));
        assert!(e.note.as_deref().is_some_and(|n| n.contains("not a rotlab deck")), "{:?}", e.note);
    }

    #[test]
    fn the_link_says_its_length_and_a_long_one_offers_the_file() {
        let mut e = editor_with(&["scene=gimbal&rot=euler:xyz:30,40,20"]);
        let link_of = |e: &DeckEditor, page| DeckEditor::link(page, &e.draft.to_link_value());
        let (link, said) = link_of(&e, Some("https://example.edu/rotlab/".into()));
        assert!(link.starts_with("https://example.edu/rotlab/#deck=1."), "{link}");
        assert_eq!(said, format!("Deck link copied ({} characters).", link.len()));
        // Steps of incompressible captions: the link grows past both limits.
        let mut n = 0u64;
        while link_of(&e, None).0.len() <= TOO_LONG_LINK {
            n += 1;
            e.add_view("scene=slerp");
            let caption: String = (0..400).map(|k| char::from(b'a' + ((n * 7919 + k * 104729) % 26) as u8)).collect();
            let last = e.selected;
            e.draft.steps[last].caption = Some(caption);
        }
        let said = link_of(&e, None).1;
        assert!(said.contains("too long to share: download the deck"), "{said}");
        assert_eq!(DeckEditor::default().file_name(), "deck.rotlab.json");
        e.draft.title = "Gimbal lock, in 6 steps!".into();
        assert_eq!(e.file_name(), "gimbal-lock-in-6-steps.rotlab.json");
    }
}
