//! The step bar: Previous / Next and "Step k of n · title", PageUp / PageDown for a touch
//! screen. One widget wherever the walk shows: under the caption, at the foot of a phone's
//! screen, in an embed with steps and in the route window. It only asks; the app walks
//! (`RotlabApp::walk`), so a button press is exactly a PageDown's.

use egui::{RichText, Ui, WidgetText};

/// What the bar says and which of its buttons go anywhere.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StepBar {
    /// "Step 2 of 6 · The lock", or what stands in for it where the view is at no step.
    pub label: String,
    /// Previous leads somewhere (not at the start of the lecture, or of an embed's scene).
    pub back: bool,
    /// Next leads somewhere.
    pub next: bool,
}

/// The bar's words for a scene of `count` steps at step `at` (`None`: the view has left its
/// steps; `next_step` is where Next goes then), or, for a scene without steps, the title of
/// the scene Next goes on to.
pub fn label(count: usize, at: Option<usize>, title: &str, next_step: usize, next_scene: Option<&str>) -> String {
    match at {
        _ if count == 0 => match next_scene {
            Some(s) => format!("No steps in this scene · Next: {s}"),
            None => "No steps in this scene".to_owned(),
        },
        Some(i) => format!("Step {} of {count} · {title}", i + 1),
        None => format!("{count} steps · Next shows step {}", next_step.min(count - 1) + 1),
    }
}

/// Draws `bar` across `ui`'s width: Previous at the left, Next at the right, the label between
/// them (centred, wrapping where narrow), its text at `size` points (the caption's size beside
/// the caption; `None`: the body's). Buttons are the style's target size (44 points on touch
/// layouts). Returns −1 or +1 when Previous or Next was pressed.
pub fn step_bar(ui: &mut Ui, bar: &StepBar, size: Option<f32>) -> Option<i32> {
    let sized = |t: RichText| match size {
        Some(s) => t.size(s),
        None => t,
    };
    let side = ui.spacing().interact_size.y;
    let button = |text: &str| egui::Button::new(sized(RichText::new(text))).min_size(egui::vec2(side, side));
    let mut walk = None;
    ui.horizontal(|ui| {
        let prev = ui.add_enabled(bar.back, button("Previous")).on_hover_text("The step before (PageUp)");
        if prev.clicked() {
            walk = Some(-1);
        }
        let gap = ui.spacing().item_spacing.x;
        let next_width = WidgetText::from(sized(RichText::new("Next")))
            .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, egui::TextStyle::Button)
            .size()
            .x
            + 2.0 * ui.spacing().button_padding.x;
        let room = (ui.available_width() - next_width.max(side) - gap).max(side);
        let galley = WidgetText::from(sized(RichText::new(&bar.label).strong())).into_galley(
            ui,
            Some(egui::TextWrapMode::Wrap),
            room,
            egui::TextStyle::Body,
        );
        let height = galley.size().y.max(side);
        ui.add_sized(egui::vec2(room, height), egui::Label::new(galley));
        let next = ui.add_enabled(bar.next, button("Next")).on_hover_text("The next step (PageDown)");
        if next.clicked() {
            walk = Some(1);
        }
    });
    walk
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_label_says_where_the_walk_is() {
        assert_eq!(label(6, Some(1), "The lock", 0, None), "Step 2 of 6 · The lock");
        assert_eq!(label(6, None, "", 3, None), "6 steps · Next shows step 4");
        assert_eq!(label(0, None, "", 0, Some("Squad")), "No steps in this scene · Next: Squad");
        assert_eq!(label(0, None, "", 0, None), "No steps in this scene");
    }
}
