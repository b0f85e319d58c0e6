//! The top bar: the scene picker and the actions (Start here, help, presenter mode, Share,
//! Embed, Export PNG, the theme), always one row, folding into a menu where they do not fit.

use egui::{RichText, Ui};

use super::presenter::Presenter;
use super::style::{fit_text, row_width};
use super::{Command, guide};
use crate::scenes;

/// What the bar shows and changes.
pub(super) struct TopBarCx<'a> {
    /// The scene shown (registry index).
    pub current: usize,
    pub presenter: &'a mut Presenter,
    /// The deck editor's window is open.
    pub deck_editor: &'a mut bool,
    pub guide: &'a mut guide::Guide,
    pub help_open: bool,
    /// Export PNG is offered (the app has a GPU of its own).
    pub can_export: bool,
    pub commands: &'a mut Vec<Command>,
    /// The bar's named controls, for the layout ([`super::mark`]).
    pub controls: &'a mut super::Controls,
}

/// How the top bar fits its one row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fold {
    /// A tab per scene, then the actions.
    Tabs,
    /// A tab per scene, then one "Menu" holding the actions (but "Start here" and help beside
    /// it where they fit: `guide`).
    TabsAndMenu { guide: bool },
    /// A scene drop-down and one "Menu" holding the actions.
    MenuOnly,
}

/// The scene picker and the actions, always one row: the scene tabs and the actions where
/// they fit; else the tabs and one "Menu" holding the actions; else (phones, large type) a
/// scene drop-down and the "Menu", so the view keeps the screen.
pub(super) fn top_bar(ui: &mut Ui, narrow: bool, mut cx: TopBarCx) {
    egui::Panel::top("top bar").show(ui, |ui| {
        ui.horizontal(|ui| {
            ui.label(RichText::new("rotlab").strong().size(18.0));
            ui.separator();
            let fold = fold(ui, narrow, &cx);
            let chosen = match fold {
                Fold::Tabs | Fold::TabsAndMenu { .. } => {
                    let chosen = tabs(ui, cx.current);
                    ui.separator();
                    match fold {
                        Fold::TabsAndMenu { guide: true } => {
                            guide_actions(ui, &mut cx);
                            menu(ui, &mut cx, false);
                        }
                        Fold::TabsAndMenu { guide: false } => menu(ui, &mut cx, true),
                        _ => actions(ui, &mut cx),
                    }
                    chosen
                }
                Fold::MenuOnly => {
                    let rest = ui.max_rect().right() - ui.cursor().left();
                    // Room for "Menu" and the combo box's own arrow and padding beside the text.
                    let menu_width = 2.0 * ui.spacing().button_padding.x + 48.0;
                    let arrow = ui.spacing().icon_width + 3.0 * ui.spacing().button_padding.x;
                    let width = (rest - menu_width - arrow - 3.0 * ui.spacing().item_spacing.x).clamp(90.0, 320.0);
                    let chosen = scene_menu(ui, cx.current, width);
                    menu(ui, &mut cx, true);
                    chosen
                }
            };
            if let Some(i) = chosen {
                cx.commands.push(Command::SwitchScene(i));
            }
        });
    });
}

/// How the bar folds into the room left beside the name.
fn fold(ui: &Ui, narrow: bool, cx: &TopBarCx) -> Fold {
    let rest = ui.max_rect().right() - ui.cursor().left();
    let tabs: Vec<&str> = scenes::REGISTRY.iter().map(|e| e.info.tab).collect();
    let actions = actions_width(ui, cx);
    let spacing = 2.0 * ui.spacing().item_spacing.x + 8.0;
    let menu_button = row_width(ui, &["Menu"]);
    let tabs_width = row_width(ui, &tabs) + spacing;
    let guide = row_width(ui, &["Start here", " ? "]);
    if !narrow && tabs_width + actions <= rest {
        Fold::Tabs
    } else if !narrow && tabs_width + guide + menu_button <= rest {
        Fold::TabsAndMenu { guide: true }
    } else if !narrow && tabs_width + menu_button <= rest {
        Fold::TabsAndMenu { guide: false }
    } else {
        Fold::MenuOnly
    }
}

/// A tab per scene; returns the one clicked.
fn tabs(ui: &mut Ui, current: usize) -> Option<usize> {
    let mut chosen = None;
    for (i, e) in scenes::REGISTRY.iter().enumerate() {
        let tab = ui.selectable_label(i == current, e.info.tab);
        // `&str`, as every hover text here: egui's hover code is generic, one copy in the wasm.
        if tab.on_hover_text(format!("{}: {}", e.info.title, e.info.slides).as_str()).clicked() {
            chosen = Some(i);
        }
    }
    chosen
}

/// The scene picker as a drop-down of `width` points showing the current scene's title.
fn scene_menu(ui: &mut Ui, current: usize, width: f32) -> Option<usize> {
    let mut chosen = None;
    let shown = fit_text(ui, scenes::REGISTRY[current].info.title, width);
    egui::ComboBox::from_id_salt("scene menu").selected_text(shown).width(width).show_ui(ui, |ui| {
        for (i, e) in scenes::REGISTRY.iter().enumerate() {
            if ui.selectable_label(i == current, e.info.title).clicked() {
                chosen = Some(i);
            }
        }
    });
    chosen
}

/// The width the actions take in a row (their buttons, as [`actions`] lays them out).
fn actions_width(ui: &Ui, cx: &TopBarCx) -> f32 {
    let mut labels = vec!["Start here", " ? ", "Presenter"];
    if cx.presenter.on {
        labels.extend(["Hide panel", "Full screen"]);
    }
    labels.extend(["Share", "Embed", "Deck"]);
    if cx.can_export {
        labels.push("Export PNG");
    }
    // The theme picker: its widest choice, the arrow and the padding.
    let theme = row_width(ui, &["System"]) + ui.spacing().icon_width + 2.0 * ui.spacing().button_padding.x;
    row_width(ui, &labels) + ui.spacing().item_spacing.x + theme
}

/// Help, presenter mode, sharing, embedding, export and the theme: the top bar's actions
/// (in a row on wide screens, in the menu on phones).
fn actions(ui: &mut Ui, cx: &mut TopBarCx) {
    guide_actions(ui, cx);
    more_actions(ui, cx);
}

/// "Menu", holding the actions (`guide`: "Start here" and help too). One call of egui's
/// generic `menu_button`, so its code is in the wasm once (9 KB a copy).
fn menu(ui: &mut Ui, cx: &mut TopBarCx, guide: bool) {
    let menu = ui.menu_button("Menu", |ui| {
        if guide {
            guide_actions(ui, cx);
        }
        more_actions(ui, cx);
    });
    super::mark(cx.controls, menu.response, "Menu");
}

/// "Start here" and help: where a student begins, kept in the bar beside the tabs.
fn guide_actions(ui: &mut Ui, cx: &mut TopBarCx) {
    if ui
        .selectable_label(cx.guide.route_open, "Start here")
        .on_hover_text("The lecture as a route: every scene, its tasks and exercises")
        .clicked()
    {
        cx.guide.route_open = !cx.guide.route_open;
    }
    if ui
        .selectable_label(cx.help_open, " ? ")
        .on_hover_text("Help: this scene, its keys, sharing (? or F1; Esc closes)")
        .clicked()
    {
        cx.commands.push(Command::ToggleHelp);
    }
}

/// Presenter mode, sharing, embedding, export and the theme.
fn more_actions(ui: &mut Ui, cx: &mut TopBarCx) {
    ui.toggle_value(&mut cx.presenter.on, "Presenter").on_hover_text(
        "Presenter mode (P): → / ← step through the presets and scenes like PageDown / PageUp; \
         F2: large type",
    );
    if cx.presenter.on {
        ui.toggle_value(&mut cx.presenter.panel_hidden, "Hide panel").on_hover_text("The view the whole width (H)");
        if ui.button("Full screen").on_hover_text("Full screen on and off (F)").clicked() {
            cx.commands.push(Command::ToggleFullscreen);
        }
    }
    if ui.button("Share").on_hover_text("Copy a link to exactly this view").clicked() {
        cx.commands.push(Command::CopyShareLink);
    }
    if ui.button("Embed").on_hover_text("An <iframe> snippet for this view").clicked() {
        cx.commands.push(Command::OpenSnippet);
    }
    super::mark(cx.controls, ui.toggle_value(cx.deck_editor, "Deck"), "Deck")
        .on_hover_text("Make a deck of your own views: captions, notes, order; share it as a link or a file");
    if cx.can_export && ui.button("Export PNG").on_hover_text("This view as an image, at a size you choose").clicked() {
        cx.commands.push(Command::OpenExport);
    }
    theme_picker(ui);
}

/// Theme: follow the system (the default), or force light or dark. Plain words, no icon glyphs.
fn theme_picker(ui: &mut Ui) {
    use egui::ThemePreference as P;
    let mut pref = ui.options(|o| o.theme_preference);
    let name = |p: P| match p {
        P::System => "System theme",
        P::Light => "Light",
        P::Dark => "Dark",
    };
    let before = pref;
    egui::ComboBox::from_id_salt("theme").selected_text(name(pref)).show_ui(ui, |ui| {
        for p in [P::System, P::Light, P::Dark] {
            ui.selectable_value(&mut pref, p, name(p));
        }
    });
    if pref != before {
        ui.ctx().set_theme(pref);
    }
}
