//! What the app-driving tests share: a host that records what the app publishes, and the box a
//! drawn text's glyphs take.

use egui::{Rect, Vec2};
use std::cell::RefCell;
use std::rc::Rc;

/// Every publish: the address (the view's state, or a deck's link and step) and whether it
/// asked for a new history entry.
pub type Log = Rc<RefCell<Vec<(String, bool)>>>;

/// A host that starts on its state and records every change it is told to publish.
pub struct Recorder(pub String, pub Log);

impl rotlab::app::Host for Recorder {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
    fn publish(&mut self, p: &rotlab::app::Published<'_>) {
        let mut log = self.1.borrow_mut();
        if log.last().is_none_or(|(s, _)| s != p.address) {
            log.push((p.address.to_owned(), p.new_entry));
        }
    }
}

/// The glyphs' own box of a drawn text (a wrapped label's galley starts at the row's left
/// edge, before the space the widgets before it take); not positive for blank text.
pub fn glyph_box(t: &egui::epaint::TextShape) -> Rect {
    let mut rect = Rect::NOTHING;
    for row in &t.galley.rows {
        for g in row.row.glyphs.iter().filter(|g| !g.chr.is_whitespace()) {
            let min = t.pos + row.pos.to_vec2() + g.pos.to_vec2() - Vec2::new(0.0, g.font_ascent);
            rect = rect.union(Rect::from_min_size(min, Vec2::new(g.advance_width, g.font_height)));
        }
    }
    rect
}
