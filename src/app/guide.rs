//! The guided layer: "Start here" (the route through the lecture, with the progress along it)
//! and the glossary, reachable from the top bar, the help and every term a caption uses.

use super::exercises::Progress;
use super::steps::{StepBar, step_bar};
use crate::scenes::{self, glossary, route};
use egui::{RichText, Ui};

/// Which guide windows are open, and where the glossary looks.
#[derive(Default)]
pub struct Guide {
    pub route_open: bool,
    pub glossary_open: bool,
    /// The glossary shows this entry first (a term clicked in a caption).
    pub term: Option<&'static str>,
    /// The glossary's search text.
    pub filter: String,
    /// The terms of the caption last shown (found once per caption, not every frame).
    caption_terms: Option<(String, Vec<&'static glossary::Term>)>,
}

/// What the route asked for.
pub enum RouteAction {
    /// Go to scene `i` (registry index), at its first step.
    Scene(usize),
    /// Go to scene `i` at its step `k` (0-based).
    Step(usize, usize),
    /// One step of the walk, as PageDown (+1) or PageUp (−1).
    Walk(i32),
    /// Open this exercise (in its scene).
    Exercise(&'static str),
}

impl Guide {
    /// Opens the glossary at `term`.
    pub fn show_term(&mut self, term: &'static str) {
        self.glossary_open = true;
        self.term = Some(term);
        self.filter.clear();
    }
}

/// The route window: the step bar (where the walk is, and Previous / Next), then every scene
/// in lecture order with its paragraph, a task per step (each step a button that shows it) and
/// its exercises, ✓ where done. `touch`: buttons at the touch target size.
pub fn route_window(
    ctx: &egui::Context,
    guide: &mut Guide,
    progress: &Progress,
    current: usize,
    bar: Option<&StepBar>,
    touch: bool,
) -> Option<RouteAction> {
    let mut action = None;
    let mut open = guide.route_open;
    let visited = scenes::REGISTRY.iter().filter(|e| progress.visited.contains(e.info.name)).count();
    egui::Window::new("Start here: the lecture, scene by scene")
        .open(&mut open)
        .collapsible(false)
        .default_width(520.0)
        // The route is long: the window takes the height it may (egui's default is a strip).
        .default_height(ctx.content_rect().height() * 0.85)
        .max_height(ctx.content_rect().height() * 0.85)
        .show(ctx, |ui| {
            if touch {
                super::style::touch_style(ui.style_mut());
            }
            ui.label(format!(
                "{} scenes, in the lecture's order. Each has a short explanation, a task for each of its \
                 steps (Next and Previous walk them, as PageDown and PageUp do) and exercises that check \
                 themselves. So far: {visited} of {} scenes visited, {}.",
                route::count_in_words(),
                scenes::REGISTRY.len(),
                progress.summary()
            ));
            if let Some(bar) = bar
                && let Some(delta) = step_bar(ui, bar, None)
            {
                action = Some(RouteAction::Walk(delta));
            }
            egui::ScrollArea::vertical().show(ui, |ui| {
                for (i, (e, stop)) in scenes::REGISTRY.iter().zip(route::stops()).enumerate() {
                    ui.separator();
                    ui.horizontal(|ui| {
                        let seen = if progress.visited.contains(e.info.name) { "✓ " } else { "" };
                        let here = if i == current { " (you are here)" } else { "" };
                        ui.label(RichText::new(format!("{seen}{}. {}{here}", i + 1, e.info.title)).strong());
                        if ui.small_button("Go").on_hover_text(e.info.slides).clicked() {
                            action = Some(RouteAction::Scene(i));
                        }
                    });
                    ui.label(stop.intro);
                    for (k, task) in stop.tasks.iter().enumerate() {
                        if stop.tasks.len() > 1 {
                            ui.horizontal_wrapped(|ui| {
                                let go = ui.button(format!("Step {}", k + 1)).on_hover_text("Show this step");
                                if go.clicked() {
                                    action = Some(RouteAction::Step(i, k));
                                }
                                ui.label(*task);
                            });
                        } else {
                            ui.label(format!("• {task}"));
                        }
                    }
                    ui.horizontal_wrapped(|ui| {
                        for x in crate::exercise::for_scene(e.info.name) {
                            let mark = if progress.is_solved(x.id) { "✓" } else { "○" };
                            if ui.small_button(format!("{mark} {}", x.title)).clicked() {
                                action = Some(RouteAction::Exercise(x.id));
                            }
                        }
                    });
                }
            });
        });
    // Walking keeps the route open beside the view; going to a place closes it.
    guide.route_open = open && matches!(action, None | Some(RouteAction::Walk(_)));
    action
}

/// The glossary window: every term, the clicked one first, with a search box.
pub fn glossary_window(ctx: &egui::Context, guide: &mut Guide) {
    let mut open = guide.glossary_open;
    egui::Window::new("Glossary")
        .open(&mut open)
        .collapsible(false)
        .default_width(420.0)
        .max_height(ctx.content_rect().height() * 0.8)
        .show(ctx, |ui| {
            ui.horizontal(|ui| {
                ui.label("Find:");
                if ui.text_edit_singleline(&mut guide.filter).changed() {
                    guide.term = None;
                }
            });
            let filter = guide.filter.to_lowercase();
            let first = guide.term.and_then(glossary::find);
            egui::ScrollArea::vertical().show(ui, |ui| {
                let rest = glossary::TERMS.iter().filter(|t| first.is_none_or(|f| f.term != t.term));
                for t in first.into_iter().chain(rest) {
                    let hit = filter.is_empty()
                        || t.term.to_lowercase().contains(&filter)
                        || t.text.to_lowercase().contains(&filter);
                    if hit {
                        ui.label(RichText::new(t.term).strong());
                        ui.label(t.text);
                        ui.add_space(4.0);
                    }
                }
            });
        });
    guide.glossary_open = open;
}

/// "Terms:" and a button per glossary term that `text` uses, opening its entry.
pub fn terms_row(ui: &mut Ui, text: &str, guide: &mut Guide) {
    let terms = match guide.caption_terms.take() {
        Some((t, terms)) if t == text => terms,
        _ => glossary::terms_in(text),
    };
    if !terms.is_empty() {
        draw_terms(ui, &terms, guide);
    }
    guide.caption_terms = Some((text.to_owned(), terms));
}

fn draw_terms(ui: &mut Ui, terms: &[&'static glossary::Term], guide: &mut Guide) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Terms:").small());
        for t in terms {
            if ui.small_button(t.term).on_hover_text(t.text).clicked() {
                guide.show_term(t.term);
            }
        }
    });
}
