//! What the app says: short notes over the view (a bad URL value, an export's result, the end
//! of the lecture) and the screen reader's mirror of the scene.

use egui::{Color32, Ui};

use super::host::Host;
use crate::ui::Theme;

/// A visible, non-blocking message (bad URL values and the like).
struct Note {
    text: String,
    /// App time (s) after which it is gone.
    until: f64,
}

/// The notes shown now and what the screen reader was last told.
pub(super) struct Notes {
    shown: Vec<Note>,
    /// Last text given to [`Host::announce`], and when (app time, s).
    announced: (String, f64),
}

impl Default for Notes {
    fn default() -> Self {
        Self { shown: Vec::new(), announced: (String::new(), f64::NEG_INFINITY) }
    }
}

impl Notes {
    /// Shows `text` for `secs` seconds from `now` (app time), once: the same words already
    /// shown are not shown twice.
    pub(super) fn say(&mut self, text: &str, now: f64, secs: f64) {
        if !self.shown.iter().any(|n| n.text == text) {
            self.shown.push(Note { text: text.to_owned(), until: now + secs });
        }
    }

    /// The notes shown now.
    #[cfg(test)]
    pub(super) fn texts(&self) -> impl Iterator<Item = &str> {
        self.shown.iter().map(|n| n.text.as_str())
    }

    /// Drops the notes whose time is up.
    pub(super) fn expire(&mut self, now: f64) {
        self.shown.retain(|n| n.until > now);
    }

    /// The notes, stacked at the top left of `rect`, on the warning colour.
    pub(super) fn show(&self, ui: &Ui, rect: egui::Rect, theme: &Theme) {
        let mut y = rect.top() + 34.0;
        for n in &self.shown {
            let galley = ui.painter().layout(
                n.text.clone(),
                egui::FontId::proportional(14.0),
                Color32::WHITE,
                (rect.width() - 40.0).max(100.0),
            );
            let r = egui::Rect::from_min_size(egui::pos2(rect.left() + 10.0, y), galley.size()).expand(6.0);
            ui.painter().rect_filled(r, 4.0, crate::ui::theme::to_egui(theme.warning()).gamma_multiply(0.95));
            ui.painter().galley(r.min + egui::vec2(6.0, 6.0), galley, Color32::WHITE);
            y = r.bottom() + 6.0;
        }
    }

    /// Keeps the screen-reader mirror at `text`, at most twice a second; a change held back by
    /// that limit is announced on a repaint scheduled for when the limit ends.
    pub(super) fn announce(&mut self, host: &mut dyn Host, ctx: &egui::Context, text: String, now: f64) {
        if text == self.announced.0 {
            return;
        }
        let wait = 0.5 - (now - self.announced.1);
        if wait <= 0.0 {
            host.announce(&text);
            self.announced = (text, now);
        } else if !host.is_offscreen() {
            // Out of sight it waits for the next frame (when the embed is back in view): a
            // scheduled repaint would wake an embed that should draw nothing.
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait.min(0.5) + 0.01));
        }
    }
}
