//! The side panel as a list of its controls. Every scene's panel repeats the same few rows: a
//! heading, a note in small print, a labelled slider, a row of buttons or choices, a monospace
//! readout, a warning, an Euler-convention picker. [`Panel`] draws each of them one way, so a
//! scene's `panel` reads as the list of what it offers, and the rows look alike everywhere.

use super::Theme;
use super::widgets::{fmt_num, slider};
use crate::math::EulerSeq;
use egui::{RichText, Ui, WidgetText};

/// A side panel being laid out: the `ui` it draws into and the theme its inks come from.
pub struct Panel<'a> {
    /// For the rare widget that is a scene's own (a grid, a progress bar, a shared readout).
    pub ui: &'a mut Ui,
    pub theme: &'a Theme,
}

/// A button of a [`Panel::buttons`] row: its text and what hovering it explains.
#[derive(Clone, Copy, Debug)]
pub struct Button<'a> {
    pub text: &'a str,
    pub hover: Option<&'a str>,
}

impl<'a> Button<'a> {
    pub const fn new(text: &'a str) -> Self {
        Self { text, hover: None }
    }

    pub const fn hover(self, hover: &'a str) -> Self {
        Self { hover: Some(hover), ..self }
    }
}

/// How a convention picker words the 24 conventions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeqWording {
    /// "zxy (Tait–Bryan, extrinsic: about fixed axes)", in a row labelled "Sequence".
    Full,
    /// "xyz (extrinsic)" when closed, "xyz  extrinsic, fixed axes" in the list, under a heading.
    Frame,
}

impl<'a> Panel<'a> {
    pub fn new(ui: &'a mut Ui, theme: &'a Theme) -> Self {
        Self { ui, theme }
    }

    /// A section's large heading.
    pub fn heading(&mut self, text: &str) {
        self.ui.heading(text);
    }

    /// A bold line that names the rows under it.
    pub fn title(&mut self, text: &str) {
        self.ui.label(RichText::new(text).strong());
    }

    /// A plain paragraph.
    pub fn text(&mut self, text: impl Into<WidgetText>) {
        self.ui.label(text);
    }

    /// Small print: the why of the rows above.
    pub fn note(&mut self, text: &str) {
        self.ui.label(RichText::new(text).small());
    }

    /// A monospace readout line (numbers that line up).
    pub fn mono(&mut self, text: impl Into<String>) {
        self.ui.label(RichText::new(text).monospace());
    }

    /// A monospace readout line in the warning ink (a result that is wrong on purpose).
    pub fn mono_warning(&mut self, text: impl Into<String>) {
        let warn = self.warning_ink();
        self.ui.label(RichText::new(text).monospace().color(warn));
    }

    /// A line in the warning ink.
    pub fn warning(&mut self, text: impl Into<String>) {
        let warn = self.warning_ink();
        self.ui.label(RichText::new(text).color(warn));
    }

    /// A bold line in the warning ink (the state the lesson is about has been reached).
    pub fn alarm(&mut self, text: impl Into<String>) {
        let warn = self.warning_ink();
        self.ui.label(RichText::new(text).color(warn).strong());
    }

    /// The line between two sections.
    pub fn section(&mut self) {
        self.ui.separator();
    }

    pub fn space(&mut self, points: f32) {
        self.ui.add_space(points);
    }

    /// A button on a line of its own; true when clicked.
    pub fn button(&mut self, button: Button<'_>) -> bool {
        let mut r = self.ui.button(button.text);
        if let Some(h) = button.hover {
            r = r.on_hover_text(h);
        }
        r.clicked()
    }

    /// A row of buttons; the index of the one clicked.
    pub fn buttons(&mut self, buttons: &[Button<'_>]) -> Option<usize> {
        self.ui
            .horizontal(|ui| {
                let mut clicked = None;
                for (i, b) in buttons.iter().enumerate() {
                    if Panel::new(ui, self.theme).button(*b) {
                        clicked = Some(i);
                    }
                }
                clicked
            })
            .inner
    }

    /// A row of exclusive choices for `value`; true when the choice changed.
    pub fn choice<T: PartialEq + Copy>(&mut self, value: &mut T, options: Vec<(T, WidgetText)>) -> bool {
        self.ui
            .horizontal(|ui| {
                let mut changed = false;
                for (v, text) in options {
                    changed |= ui.selectable_value(value, v, text).changed();
                }
                changed
            })
            .inner
    }

    /// An axis name ("x", "y", "z") in bold, in that axis' ink.
    pub fn axis_name(&self, axis: usize) -> RichText {
        RichText::new(["x", "y", "z"][axis]).color(self.theme.ink(self.theme.axis(axis))).strong()
    }

    /// A slider over `range` of degrees, after a bold `label` in `axis`' ink; true on change.
    pub fn angle_slider(
        &mut self,
        label: &str,
        axis: usize,
        value: &mut f64,
        range: std::ops::RangeInclusive<f64>,
    ) -> bool {
        let color = self.theme.ink(self.theme.axis(axis));
        self.ui
            .horizontal(|ui| {
                ui.label(RichText::new(label).color(color).strong());
                slider(ui, value, range, false, |s| s.suffix("°").fixed_decimals(1)).changed()
            })
            .inner
    }

    /// A slider named by the `name` beside it (`t`, `δ`), with `unit` after the number.
    pub fn named_slider(
        &mut self,
        name: &str,
        value: &mut f64,
        range: std::ops::RangeInclusive<f64>,
        unit: Unit,
    ) -> bool {
        slider(self.ui, value, range, false, |s| match unit {
            Unit::Degrees => s.text(name).suffix("°"),
            Unit::Fraction => s.text(name).fixed_decimals(3),
        })
        .changed()
    }

    /// The Play / Pause button; true when clicked (the caller toggles and resets its clock).
    pub fn play_button(&mut self, playing: bool) -> bool {
        self.button(Button::new(play_text(playing)))
    }

    /// Three Euler angles in `seq`, each after its axis' name; true on change.
    pub fn euler_angles(&mut self, seq: EulerSeq, angles: &mut [f64; 3]) -> bool {
        let names = seq.axes().map(|a| self.axis_name(a));
        self.ui
            .horizontal(|ui| {
                let mut changed = false;
                for (a, name) in angles.iter_mut().zip(names) {
                    ui.label(name);
                    changed |= super::widgets::value_box(ui, a, |d| {
                        d.speed(0.5).range(-360.0..=360.0).suffix("°").max_decimals(2)
                    })
                    .changed();
                }
                changed
            })
            .inner
    }

    /// A picker of all 24 conventions, worded as `wording` says; the one chosen (or `seq`).
    pub fn euler_seq(&mut self, id: &str, seq: EulerSeq, wording: SeqWording) -> EulerSeq {
        let mut chosen = seq;
        let combo = |ui: &mut Ui, chosen: &mut EulerSeq| {
            egui::ComboBox::from_id_salt(id).selected_text(closed_name(seq, wording)).show_ui(ui, |ui| {
                for s in EulerSeq::ALL {
                    ui.selectable_value(chosen, s, listed_name(s, wording));
                }
            });
        };
        match wording {
            SeqWording::Full => {
                self.ui.horizontal_wrapped(|ui| {
                    ui.label("Sequence");
                    combo(ui, &mut chosen);
                });
            }
            SeqWording::Frame => combo(self.ui, &mut chosen),
        }
        chosen
    }

    /// A one-line monospace text field across the panel; true when Enter was pressed in it.
    pub fn text_entry(&mut self, text: &mut String) -> bool {
        let field = egui::TextEdit::singleline(text).font(egui::TextStyle::Monospace).desired_width(f32::INFINITY);
        let resp = self.ui.add(field);
        resp.lost_focus() && self.ui.input(|i| i.key_pressed(egui::Key::Enter))
    }

    fn warning_ink(&self) -> egui::Color32 {
        self.theme.ink(self.theme.warning())
    }
}

/// What a [`Panel::named_slider`]'s number is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Degrees, as egui prints them.
    Degrees,
    /// A parameter in `[0, 1]`, three decimals.
    Fraction,
}

/// The Play / Pause button's text.
pub const fn play_text(playing: bool) -> &'static str {
    if playing { "Pause" } else { "Play" }
}

/// Three angles in degrees, `(a°, b°, c°)` with `decimals` places.
pub fn degrees3(k: [f64; 3], decimals: usize) -> String {
    format!("({}°, {}°, {}°)", fmt_num(k[0], decimals), fmt_num(k[1], decimals), fmt_num(k[2], decimals))
}

/// A convention's name on a closed picker.
fn closed_name(s: EulerSeq, wording: SeqWording) -> String {
    match wording {
        SeqWording::Full => listed_name(s, wording),
        SeqWording::Frame => format!("{} ({})", s.name(), if s.is_intrinsic() { "intrinsic" } else { "extrinsic" }),
    }
}

/// A convention's name in a picker's list.
fn listed_name(s: EulerSeq, wording: SeqWording) -> String {
    match wording {
        SeqWording::Full => {
            let kind = if s.is_tait_bryan() { "Tait–Bryan" } else { "proper Euler" };
            let frame =
                if s.is_intrinsic() { "intrinsic: about the turning axes" } else { "extrinsic: about fixed axes" };
            format!("{} ({kind}, {frame})", s.name())
        }
        SeqWording::Frame => {
            let kind = if s.is_intrinsic() { "intrinsic, moving axes" } else { "extrinsic, fixed axes" };
            format!("{}  {kind}", s.name())
        }
    }
}
