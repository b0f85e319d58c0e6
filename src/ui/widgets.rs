//! Small shared widgets: aligned monospace number readouts.

use egui::{RichText, Ui};

/// Formats `x` with `decimals` places, never printing `-0`.
pub fn fmt_num(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') { s[1..].to_owned() } else { s }
}

/// A row of right-aligned monospace numbers, e.g. a quaternion or a matrix row.
pub fn number_row(ui: &mut Ui, values: &[f64], decimals: usize, unit: &str) {
    let text: Vec<String> = values.iter().map(|v| format!("{:>9}", fmt_num(*v, decimals) + unit)).collect();
    ui.label(RichText::new(text.join(" ")).monospace());
}
