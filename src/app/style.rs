//! The app's look, in one place: egui's defaults tuned to `spec/visual.md`, touch sizes, large
//! type, the caption's size, and text that must fit a width.

use egui::{Color32, Ui};

/// Below this width (points) the side panel moves under the view (phones, narrow iframes).
pub(super) const NARROW: f32 = 700.0;

/// F2's zoom: body text (12.5 points) and readouts (12-point monospace) come out at 30 and
/// 29 pixels on a 1080p projector, legible from the back of a lecture hall.
pub(super) const LARGE_TYPE: f32 = 2.4;

/// egui's defaults, tuned to `spec/visual.md`: controls at least 24 points tall, small print
/// no smaller than 12 points (it is read off a projector too), and control outlines that show
/// (≥ 3:1 against the panel) in both themes.
pub(super) fn legible_style(ctx: &egui::Context) {
    ctx.all_styles_mut(|style| {
        style.spacing.interact_size.y = style.spacing.interact_size.y.max(24.0);
        if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
            small.size = small.size.max(12.0);
        }
    });
    for (theme, outline) in
        [(egui::Theme::Light, Color32::from_gray(118)), (egui::Theme::Dark, Color32::from_gray(150))]
    {
        ctx.style_mut_of(theme, |style| {
            let w = &mut style.visuals.widgets;
            w.inactive.bg_stroke = egui::Stroke::new(1.0, outline);
            w.hovered.bg_stroke.color = outline;
        });
    }
}

/// A finger that rests before it moves still drags. egui turns a still touch held past
/// `max_click_duration` (0.8 s) into a long press: a secondary click that cancels the drag on
/// any widget that also senses clicks (every view, for its double-tap reset, and every slider).
/// rotlab has no context menus, so that press could only lose a student's orbit or slider
/// drag on a tablet; with no limit, a press becomes a drag once it moves, however long it rested.
pub(super) fn resting_finger_drags(ctx: &egui::Context) {
    ctx.options_mut(|o| o.input_options.max_click_duration = f64::INFINITY);
}

/// Turns large type (F2) on or off.
pub(super) fn toggle_large_type(ctx: &egui::Context) {
    let zoom = ctx.zoom_factor();
    ctx.set_zoom_factor(if zoom > 1.2 { 1.0 } else { LARGE_TYPE });
}

/// The caption's type size beside the views (points): about a 52nd of the screen's height,
/// so 20 px on a 1080p screen (read from the back of a room) and 14 at 1280×720; never under
/// the body text (with large type, F2, it is the body's, zoomed), never over 26.
pub(super) fn caption_size(ui: &Ui) -> f32 {
    let screen = ui.ctx().content_rect().size();
    let body = egui::TextStyle::Body.resolve(ui.style()).size;
    (screen.y / 52.0).min(screen.x / 90.0).clamp(body, body.max(26.0))
}

/// The help window's type: body, buttons and monospace at `size` points (the caption's),
/// small print in proportion.
pub(super) fn help_type(style: &mut egui::Style, size: f32) {
    let body = egui::TextStyle::Body;
    let scale = style.text_styles.get(&body).map_or(1.0, |f| size / f.size.max(1.0));
    if scale <= 1.0 {
        return;
    }
    for font in style.text_styles.values_mut() {
        font.size *= scale;
    }
}

/// Style for touch: every button, slider and checkbox at least 44 points tall, and small
/// print no smaller than 12 points (a phone is held further off than its size suggests).
pub(super) fn touch_style(style: &mut egui::Style) {
    let spacing = &mut style.spacing;
    spacing.interact_size.y = spacing.interact_size.y.max(44.0);
    spacing.button_padding.y = spacing.button_padding.y.max(12.0);
    spacing.icon_width = spacing.icon_width.max(24.0);
    spacing.slider_width = spacing.slider_width.max(150.0);
    if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
        small.size = small.size.max(12.0);
    }
}

/// Points a row of buttons labelled `labels` takes (text, padding, spacing).
pub(super) fn row_width(ui: &Ui, labels: &[&str]) -> f32 {
    let font = egui::TextStyle::Button.resolve(ui.style());
    let pad = 2.0 * ui.spacing().button_padding.x + ui.spacing().item_spacing.x;
    labels
        .iter()
        .map(|l| ui.painter().layout_no_wrap((*l).to_owned(), font.clone(), Color32::WHITE).size().x + pad)
        .sum()
}

/// `text` cut with "…" to fit `width` points in the button font.
pub(super) fn fit_text(ui: &Ui, text: &str, width: f32) -> String {
    let font = egui::TextStyle::Button.resolve(ui.style());
    let fits = |t: &str| ui.painter().layout_no_wrap(t.to_owned(), font.clone(), Color32::WHITE).size().x <= width;
    if fits(text) {
        return text.to_owned();
    }
    let chars: Vec<char> = text.chars().collect();
    (1..chars.len())
        .rev()
        .map(|n| format!("{}…", chars[..n].iter().collect::<String>().trim_end()))
        .find(|t| fits(t))
        .unwrap_or_else(|| "…".to_owned())
}
