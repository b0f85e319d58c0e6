//! How a frame is laid out around the views: the full app's top bar, side panel (under the
//! view on a phone) and caption with its step bar, and the windows; or an embed's strip of
//! controls under its view. The rooms draw their parts; this file only places them.

use std::borrow::Cow;

use egui::{RichText, Ui};

use super::style::{NARROW, caption_size, touch_style};
use super::{Command, RotlabApp, guide, share, steps, top_bar};
use crate::ui::Theme;

/// The least height (points) of an embed with the step bar (a 400×300 one keeps its view),
/// and the least its view must have left over its controls to take the bar as well.
const EMBED_HEIGHT_WITH_STEP_BAR: f32 = 360.0;
const EMBED_VIEW_WITH_STEP_BAR: f32 = 220.0;

impl RotlabApp {
    /// The full app's chrome around the scene: the top bar, the side panel (below the view on a
    /// phone) with the exercise and the scene's controls, the caption, and the windows.
    pub(super) fn chrome(&mut self, ui: &mut Ui, theme: &Theme) {
        let narrow = ui.available_width() < NARROW;
        if narrow {
            // Phones: every control a 44-point target, as spec/visual.md asks for touch.
            touch_style(ui.style_mut());
        }
        let cx = top_bar::TopBarCx {
            current: self.lecture.current(),
            deck_editor: &mut self.deck_editor.window_open,
            presenter: &mut self.presenter,
            guide: &mut self.guide,
            help_open: self.help.open,
            can_export: self.export.is_available(),
            commands: &mut self.commands,
            controls: &mut self.layout.controls,
        };
        top_bar::top_bar(ui, narrow, cx);
        if self.presenter.panel_hidden {
            self.caption_panel(ui);
        } else if narrow {
            self.phone_panel(ui, theme);
        } else {
            // At most a third of the width: the scene stays the largest thing on screen, also
            // with large type on a projector.
            let most = (ui.available_width() * 0.34).max(240.0);
            let side = egui::Panel::left("scene panel")
                .resizable(true)
                .default_size(320.0f32.min(most))
                .min_size(240.0)
                .max_size(most)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().id_salt(("scene panel", self.lecture.current())).show(ui, |ui| {
                        self.exercise_ui(ui, theme);
                        self.scene_panel(ui, theme);
                    });
                });
            self.layout.side_panel = Some(side.response.rect);
            self.caption_panel(ui);
        }
        self.windows(ui, theme.dark);
    }

    /// The windows over the app: the snippet, the help, the route and glossary, Export PNG.
    fn windows(&mut self, ui: &mut Ui, dark: bool) {
        // The snippet's poster: the embed's own size at 2×, sharp on any screen.
        let poster =
            self.share.snippet_window(ui, self.export.is_available()).then_some(share::SNIPPET_SIZE.map(|v| v * 2));
        let caption = self.caption();
        let about = (self.lecture.info(), &*caption);
        self.help.window(ui, about, &self.study.progress, &mut self.guide, &mut self.commands);
        if self.deck_editor.window_open {
            let cx = super::deck_editor::EditorCx {
                playing: self.deck.deck(),
                can_pick: self.host.can_pick_file(),
                commands: &mut self.commands,
                controls: &mut self.layout.controls,
            };
            self.deck_editor.window(ui, cx);
        }
        self.guide_windows(ui);
        if let Some((size, ppp)) = self.export.window(ui).map(|size| (size, 1.0)).or(poster.map(|size| (size, 2.0)))
            && let Err(e) = self.request_export(size, ppp, dark)
        {
            self.notes.say(&format!("Export failed: {e}"), ui.input(|i| i.time), 8.0);
        }
    }

    /// Phones: the step bar at the foot, always in reach of a thumb; above it the controls and
    /// then the caption, scrolling; the view on top.
    fn phone_panel(&mut self, ui: &mut Ui, theme: &Theme) {
        if let Some(b) = self.step_bar(false) {
            let walk = egui::Panel::bottom("step bar").show(ui, |ui| steps::step_bar(ui, &b, None)).inner;
            self.commands.extend(walk.map(Command::Walk));
        }
        let caption = self.caption();
        egui::Panel::bottom("scene panel").resizable(true).default_size(ui.available_height() * 0.45).show(ui, |ui| {
            // Each scene has its own scroll position: a scene opens at its top.
            egui::ScrollArea::vertical().id_salt(("scene panel", self.lecture.current())).show(ui, |ui| {
                self.exercise_ui(ui, theme);
                self.scene_panel(ui, theme);
                ui.separator();
                ui.label(&*caption);
                guide::terms_row(ui, &caption, &mut self.guide);
            });
        });
    }

    /// The caption under the views, read from across a room (its type grows with the screen),
    /// its glossary terms, and the step bar at the foot: however long a step's caption, Next
    /// stays where the finger or the pointer left it.
    fn caption_panel(&mut self, ui: &mut Ui) {
        let caption = self.caption();
        let bar = self.step_bar(false);
        let size = caption_size(ui);
        let walk = egui::Panel::bottom("caption")
            .show(ui, |ui| {
                ui.add_space(4.0);
                ui.label(RichText::new(&*caption).size(size));
                guide::terms_row(ui, &caption, &mut self.guide);
                // A deck step's notes are the presenter's: shown in presenter mode, never in an
                // embed (this panel is the full app's).
                if let Some(notes) = self.deck.step().and_then(|s| s.notes.as_deref()).filter(|_| self.presenter.on) {
                    ui.label(RichText::new(format!("Notes: {notes}")).italics());
                }
                let walk = bar.as_ref().and_then(|b| {
                    ui.add_space(2.0);
                    steps::step_bar(ui, b, Some(size))
                });
                ui.add_space(4.0);
                walk
            })
            .inner;
        self.commands.extend(walk.map(Command::Walk));
    }

    /// The caption under the views: a deck step's own, else the scene's (its step's); while a
    /// question is open, a line saying where it went.
    pub(super) fn caption(&mut self) -> Cow<'static, str> {
        let scene = self.lecture.caption(self.deck.is_walking());
        let caption = self.study.caption(scene);
        if caption != scene {
            return Cow::Borrowed(caption);
        }
        match self.deck.step().and_then(|s| s.caption.clone()) {
            Some(own) => Cow::Owned(own),
            None => Cow::Borrowed(caption),
        }
    }

    /// The step bar: a deck's while one plays, else the lecture's walk (`within`: only through
    /// this scene's own steps, for an embed).
    fn step_bar(&mut self, within: bool) -> Option<steps::StepBar> {
        let moving = self.deck.is_walking();
        self.deck.step_bar().or_else(|| self.lecture.step_bar(within, moving))
    }

    /// The scene's side panel, or while a question is open a line saying where it went.
    fn scene_panel(&mut self, ui: &mut Ui, theme: &Theme) {
        if !self.study.hold_back_panel(ui) {
            self.lecture.scene().panel(ui, theme);
        }
    }

    /// The open exercise's card, or this scene's exercises to open one.
    fn exercise_ui(&mut self, ui: &mut Ui, theme: &Theme) {
        match self.study.card(ui, self.lecture.info().name, theme) {
            Some(Ok(action)) => self.commands.push(Command::Exercise(action)),
            Some(Err(id)) => self.commands.push(Command::StartExercise(id)),
            None => {}
        }
    }

    /// "Start here" and the glossary, when open; the scene is marked visited for the route.
    fn guide_windows(&mut self, ui: &Ui) {
        let name = self.lecture.info().name;
        if !self.study.progress.visited.contains(name) && self.backend.is_some() {
            self.study.progress.visited.insert(name.to_owned());
            self.study.save(self.host.as_mut());
        }
        if self.guide.route_open {
            // Over the whole lecture's list the bar says which scene its steps are of.
            let tab = self.lecture.info().tab;
            let bar = self
                .lecture
                .step_bar(false, self.deck.is_walking())
                .map(|b| steps::StepBar { label: format!("{tab}: {}", b.label), ..b });
            let touch = ui.ctx().content_rect().width() < NARROW;
            let current = self.lecture.current();
            let asked =
                guide::route_window(ui.ctx(), &mut self.guide, &self.study.progress, current, bar.as_ref(), touch);
            self.commands.extend(asked.map(|a| match a {
                guide::RouteAction::Scene(i) => Command::ShowStep(i, 0),
                guide::RouteAction::Step(i, k) => Command::ShowStep(i, k),
                guide::RouteAction::Walk(delta) => Command::WalkLecture(delta),
                guide::RouteAction::Exercise(id) => Command::StartExercise(id),
            }));
        }
        if self.guide.glossary_open {
            guide::glossary_window(ui.ctx(), &mut self.guide);
        }
    }

    /// An embed's strip under the view: the open exercise's card, the scene's essentials
    /// (`controls=min`) or its whole panel, scrolling (`controls=full`); and its step bar.
    pub(super) fn embed_strip(&mut self, ui: &mut Ui, theme: &Theme) {
        use super::keys::Controls;
        if self.study.exercise.is_some() {
            // An exercise in an embed: its card above the scene's essentials (or panel).
            // A fixed share of the embed: the card's height is known before its first frame.
            let height = (ui.available_height() * 0.45).max(120.0);
            let card = egui::Panel::bottom("embed exercise").resizable(false).exact_size(height).show(ui, |ui| {
                egui::ScrollArea::vertical().auto_shrink(false).show(ui, |ui| {
                    self.exercise_ui(ui, theme);
                    let scene = self.lecture.scene();
                    if self.page.controls != Controls::None && scene.has_essentials() && !self.study.question_open() {
                        ui.separator();
                        scene.essentials(ui, theme);
                    }
                });
            });
            self.layout.side_panel = Some(card.response.rect);
            return;
        }
        let show = match self.page.controls {
            Controls::None => false,
            Controls::Min => self.lecture.scene().has_essentials(),
            Controls::Full => true,
        };
        if !show {
            self.embed_step_bar(ui, ui.available_height());
            return;
        }
        let full = self.page.controls == Controls::Full;
        let before = ui.available_height();
        let max = before * 0.5;
        let strip = egui::Panel::bottom("embed controls").resizable(false).show(ui, |ui| {
            ui.add_space(2.0);
            if full {
                // The bar always shows, so a row cut at the strip's foot reads as "scroll for more".
                egui::ScrollArea::vertical()
                    .max_height(max)
                    .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
                    .show(ui, |ui| self.lecture.scene().panel(ui, theme));
            } else {
                // A few rows: the strip takes their height (a scroll area would start too small).
                self.lecture.scene().essentials(ui, theme);
            }
        });
        self.layout.side_panel = Some(strip.response.rect);
        // A whole panel's strip may grow to its most over the next frames (its scroll area
        // settles): the view's room is counted without it.
        let left = if full { ui.available_height().min(before - max) } else { ui.available_height() };
        self.embed_step_bar(ui, left);
    }

    /// An embed walks its own scene's steps: the step bar over its controls, where the view
    /// (`view_height` points tall without it) keeps room for its picture and labels (not in a
    /// 400×300 embed, nor over a whole panel in a 640×400 one).
    fn embed_step_bar(&mut self, ui: &mut Ui, view_height: f32) {
        // Buttons are dead in a picture (`rotlab render`, Export PNG), as the link is.
        let room =
            ui.ctx().content_rect().height() >= EMBED_HEIGHT_WITH_STEP_BAR && view_height >= EMBED_VIEW_WITH_STEP_BAR;
        if !self.share.open_link || !room {
            return;
        }
        let Some(bar) = self.step_bar(true) else { return };
        let walk = egui::Panel::bottom("embed steps").show(ui, |ui| steps::step_bar(ui, &bar, None)).inner;
        self.commands.extend(walk.map(Command::Walk));
    }
}
