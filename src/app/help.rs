//! The help overlay ("?" / F1): what the scene shows, the keys, the route and glossary, the
//! exercises, sharing and embedding. Esc closes it and gives the keyboard focus back.

use egui::{Color32, RichText, Ui};

use super::exercises::Progress;
use super::{Command, guide, style};
use crate::scenes::{self, SceneInfo};

/// The help window's egui id (tests look for it).
pub const HELP_WINDOW_ID: &str = "rotlab help";

/// The help overlay's key table: key, what it does.
pub const HELP_KEYS: &[(&str, &str)] = &[
    (
        "PageDown / PageUp",
        "next / previous step of the lecture (as the Next / Previous buttons): every step of this scene, then \
         the next scene from its first step; while a deck plays, its steps",
    ),
    ("Home / End", "a deck's first / last step (while a deck plays)"),
    ("P", "presenter mode on/off: then → / ←, Space and N step too (when no control has focus)"),
    ("F2", "large type, for the back of a lecture hall"),
    ("H", "hide / show the side panel"),
    ("F", "full screen on/off"),
    ("? or F1", "this help (Esc closes it)"),
    ("Tab, Enter, Space", "move between controls and press them; arrows move a focused slider"),
    ("drag / wheel, pinch", "turn the camera / zoom the view under the pointer; double-click resets it"),
    ("+ / −", "zoom the view under the pointer (every view when it is over none)"),
];

#[derive(Default)]
pub(super) struct Help {
    /// The overlay is open.
    pub open: bool,
    /// The widget that had keyboard focus when the help opened (it gets it back on Esc).
    focus_before: Option<egui::Id>,
}

impl Help {
    /// Opens or closes the help, remembering where keyboard focus was.
    pub(super) fn toggle(&mut self, ctx: &egui::Context) {
        if self.open {
            self.open = false;
        } else {
            self.focus_before = ctx.memory(|m| m.focused());
            self.open = true;
        }
    }

    /// Closes it; with `restore_focus` (Esc) the widget that had the keys gets them back.
    pub(super) fn close(&mut self, ctx: &egui::Context, restore_focus: bool) {
        if self.open
            && restore_focus
            && let Some(id) = self.focus_before.take()
        {
            ctx.memory_mut(|m| m.request_focus(id));
        }
        self.open = false;
    }

    /// The window, when open: about the scene `info` (its `caption` now), and the student's
    /// exercises (`progress`).
    pub(super) fn window(
        &mut self,
        ui: &mut Ui,
        (info, caption): (&SceneInfo, &str),
        progress: &Progress,
        guide: &mut guide::Guide,
        commands: &mut Vec<Command>,
    ) {
        if !self.open {
            return;
        }
        let mut open = true;
        // Read from as far off as the caption: its type size, and about 45 of its ems wide, so
        // every key row shows at once on a 1080p screen (on a phone: the screen's width).
        let size = style::caption_size(ui);
        let screen = ui.ctx().content_rect();
        let width = (size * 45.0).min(screen.width() * 0.92);
        egui::Window::new(RichText::new(format!("Help: {}", info.title)).size(size))
            .id(egui::Id::unique(HELP_WINDOW_ID))
            .open(&mut open)
            .collapsible(false)
            .default_width(width)
            .default_height(screen.height() * 0.85)
            .max_width(screen.width() * 0.96)
            .max_height(screen.height() * 0.9)
            .show(ui.ctx(), |ui| {
                style::help_type(ui.style_mut(), size);
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.label(RichText::new(format!("Slides: {}", info.slides)).strong());
                    ui.label(caption);
                    ui.add_space(6.0);
                    key_table(ui);
                    ui.add_space(6.0);
                    ui.horizontal(|ui| {
                        if ui.button("Start here").on_hover_text("The lecture as a route").clicked() {
                            guide.route_open = true;
                        }
                        if ui.button("Glossary").on_hover_text("Every term the scenes use").clicked() {
                            guide.glossary_open = true;
                        }
                    });
                    ui.add_space(6.0);
                    if let Some(c) = exercise_index(ui, progress) {
                        if let Command::StartExercise(_) = c {
                            self.open = false;
                        }
                        commands.push(c);
                    }
                    ui.add_space(6.0);
                    ui.label(RichText::new("Share and embed").strong());
                    ui.label(
                        "The address bar always links to exactly this view; Share copies it. Back and Forward \
                         move between scenes and steps. Embed gives an <iframe> snippet for a course page \
                         (plain HTML, Moodle, Canvas, Jupyter Book, Quarto, reveal.js); Export PNG saves \
                         the view as an image.",
                    );
                });
            });
        if !open {
            self.open = false;
        }
    }
}

/// The keys, their column as wide as the widest key; each row's words wrap beside it.
fn key_table(ui: &mut Ui) {
    ui.label(RichText::new("Keys").strong());
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let key_width = HELP_KEYS
        .iter()
        .map(|(k, _)| ui.painter().layout_no_wrap((*k).to_owned(), font.clone(), Color32::WHITE).size().x)
        .fold(0.0, f32::max);
    for (key, what) in HELP_KEYS {
        ui.horizontal(|ui| {
            let key = ui.add(egui::Label::new(RichText::new(*key).monospace()).extend());
            ui.add_space((key_width - key.rect.width()).max(0.0));
            ui.add(egui::Label::new(*what).wrap());
        });
    }
}

/// Every exercise with a ✓ where solved in this browser, grouped by scene; "Reset progress".
/// Returns what was asked: an exercise to open, or the reset.
fn exercise_index(ui: &mut Ui, progress: &Progress) -> Option<Command> {
    let mut chosen = None;
    ui.label(RichText::new(format!("Exercises ({})", progress.summary())).strong());
    for e in scenes::REGISTRY {
        let mut of_scene = crate::exercise::for_scene(e.info.name).peekable();
        if of_scene.peek().is_none() {
            continue;
        }
        ui.label(RichText::new(e.info.title).small());
        for x in of_scene {
            let mark = if progress.is_solved(x.id) { "✓" } else { "○" };
            if ui.selectable_label(false, format!("{mark} {} ({})", x.title, x.kind.name())).clicked() {
                chosen = Some(Command::StartExercise(x.id));
            }
        }
    }
    if ui.button("Reset progress").on_hover_text("Forget what was solved in this browser").clicked() {
        chosen = Some(Command::ResetProgress);
    }
    chosen
}
