//! The hypersphere scene's words: each step's title and caption, and the caption shown at the
//! foot of the view.

use super::{Act, Hypersphere, STEPS};
use crate::ui::Theme;
use crate::ui::viewport::Overlay;
use egui::{Align2, FontId, Pos2, Rect, Ui};

/// Each step's title and what it shows, in one or two sentences.
pub(super) fn step_text(step: u8, act: Act) -> (&'static str, &'static str) {
    let title = STEP_TITLES[usize::from(step.clamp(1, STEPS)) - 1];
    let body = match step {
        1 => {
            "Project each sphere from its bottom point −1: the circle of 2-D rotations onto a line, the \
             sphere onto a plane, and S³ (unit quaternions) into space. The same rule each time: 1 at \
             the centre, −1 at infinity."
        }
        2 => {
            "Each point is a unit quaternion (a rotation). The identity is at the centre, 180° turns on \
             the unit sphere, −1 at infinity. q and −q are the same rotation: they sit on opposite \
             sides."
        }
        3 => {
            "Shells hold rotations by one angle. Each coloured circle is a great circle of S³: all the \
             rotations that point the nose at the dot of its colour on the right. Any two circles \
             are linked."
        }
        4 => {
            "Turn the object 720°: its quaternion goes once round a great circle. At 360° it reaches −q: \
             the same orientation with the other sign; at 720° it is back at q."
        }
        5 if act == Act::Right => {
            "q(t) multiplies every point from the right: each slides along its own circle of the other \
             fibre family. q v q* combines a left and a right turn; together they keep w and turn the \
             3-D part."
        }
        5 => {
            "q(t) multiplies every point from the left: each slides along its own circle of one Hopf \
             family, all at the same speed, as a 4-D rotation of S³ with no fixed point."
        }
        _ => {
            "Drag the object on the right, or drag its point on S³: q and −q move together, always \
             on opposite sides. Shift + drag turns the whole picture in 4-D."
        }
    };
    (title, body)
}

/// The presenter's steps, by title.
pub(super) const STEP_TITLES: [&str; STEPS as usize] = [
    "One dimension down, twice",
    "S³ in space",
    "Shells and Hopf fibres",
    "The double cover",
    "Multiplying is rotating S³",
    "Your rotation in 4-D",
];

impl Hypersphere {
    /// The step's title and explanation at the foot of the view (the title bar holds the
    /// scene's name in embeds).
    pub(super) fn step_text_overlay(&self, ui: &Ui, rect: Rect, theme: &Theme) -> Overlay {
        let painter = ui.painter_at(rect);
        let narrow = rect.width() < 560.0;
        let (title, body) = step_text(self.step, self.act);
        let size = if narrow { 12.0 } else { 15.0 };
        let wrap = (rect.width() - 24.0).min(760.0);
        let text = theme.text();
        let mut job = egui::text::LayoutJob::default();
        job.append(
            &format!("{}/{STEPS} · {title}. ", self.step),
            0.0,
            egui::TextFormat { font_id: FontId::proportional(size + 1.0), color: text, ..Default::default() },
        );
        if !narrow && rect.height() >= 420.0 {
            job.append(
                body,
                0.0,
                egui::TextFormat { font_id: FontId::proportional(size), color: text, ..Default::default() },
            );
        }
        job.wrap.max_width = wrap;
        let g = painter.layout_job(job);
        let r = Align2::CENTER_BOTTOM.anchor_size(Pos2::new(rect.center().x, rect.bottom() - 6.0), g.size());
        Overlay::at(ui, r, g, theme)
    }
}
