//! The quaternion scene's side panel, a list of its controls: the slide's examples, q1 and q2
//! as specs and as sliders, what the card explains, then the readouts.

use super::{Order, Part, Preset, Quaternion, Which, degrees, num, order_relation, signed_quat};
use crate::math;
use crate::spec::rotation::parse_rotation;
use crate::ui::Theme;
use egui::{RichText, Ui};

pub(super) fn panel(s: &mut Quaternion, ui: &mut Ui, theme: &Theme) {
    presets(s, ui);
    ui.separator();
    key_texts(s, ui, theme);
    if let Some(e) = &s.text_error {
        ui.label(RichText::new(e).color(theme.ink(theme.warning())));
    }
    key_sliders(s, ui, theme);
    ui.separator();
    part_choice(ui, &mut s.part);
    ui.separator();
    products(s, ui);
    ui.separator();
    ui.heading("The object's rotation, every way");
    crate::ui::widgets::representation_readout(
        ui,
        s.applied(),
        math::EulerSeq::from_name("xyz").unwrap_or(math::EulerSeq::ALL[0]),
        theme.ink(theme.warning()),
    );
}

/// The slide's examples, the current one selected.
fn presets(s: &mut Quaternion, ui: &mut Ui) {
    ui.heading("The slide's examples");
    let current = s.current_preset();
    for p in Preset::ALL {
        if ui.selectable_label(current == Some(p), p.label()).clicked() {
            s.apply_preset(p);
        }
    }
}

/// q1 and q2 as specs (Enter applies one), each with a −q button.
fn key_texts(s: &mut Quaternion, ui: &mut Ui, theme: &Theme) {
    ui.label("q1 and q2 as specs (wxyz:, xyzw:, axis-angle:, euler:…), then Enter:");
    let mut entered = None;
    for (which, name, color) in [(Which::Q1, "q1", theme.key_start()), (Which::Q2, "q2", theme.key_end())] {
        ui.horizontal(|ui| {
            ui.label(RichText::new(name).color(theme.ink(color)).strong());
            let text = if which == Which::Q1 { &mut s.text1 } else { &mut s.text2 };
            let resp = ui.add(egui::TextEdit::singleline(text).font(egui::TextStyle::Monospace).desired_width(200.0));
            if resp.lost_focus() && ui.input(|inp| inp.key_pressed(egui::Key::Enter)) {
                entered = Some((which, text.trim().to_owned()));
            }
            let negate = ui
                .button("−q")
                .on_hover_text("Negate: the same rotation (θ + 360°), the other sheet of the double cover");
            if negate.clicked() {
                s.set_key(which, -s.key(which), None);
            }
        });
    }
    if let Some((which, text)) = entered {
        apply_text(s, which, &text);
    }
}

/// A key's text after Enter: the key (q1 keeps the norm as typed), or the error.
fn apply_text(s: &mut Quaternion, which: Which, text: &str) {
    match parse_rotation(text) {
        Ok(r) => {
            let (q, n) = signed_quat(&r);
            s.set_key(which, q, (which == Which::Q1).then_some(n));
            s.text_error = r.warnings.first().cloned();
        }
        Err(e) => s.text_error = Some(e.to_string()),
    }
}

/// q1 and q2 as w, x, y, z sliders, kept unit.
fn key_sliders(s: &mut Quaternion, ui: &mut Ui, theme: &Theme) {
    egui::CollapsingHeader::new("q1 and q2 as w, x, y, z (kept unit as you slide)").show(ui, |ui| {
        let (mut a, mut b) = (s.q1, s.q2);
        let mut changed = false;
        for (name, color, key) in [("q1", theme.key_start(), &mut a), ("q2", theme.key_end(), &mut b)] {
            ui.label(RichText::new(name).color(theme.ink(color)).strong());
            changed |= crate::ui::widgets::unit_quat_sliders(ui, key);
        }
        if changed {
            s.set_keys(a, b);
        }
    });
}

/// What the card under the views explains.
fn part_choice(ui: &mut Ui, part: &mut Part) {
    ui.label(RichText::new("The card under the views explains:").strong());
    ui.horizontal_wrapped(|ui| {
        for p in Part::ALL {
            ui.selectable_value(part, p, p.label());
        }
    });
}

/// Both keys and both products as [x y z w], and whether the order mattered.
fn products(s: &Quaternion, ui: &mut Ui) {
    egui::Grid::new("quaternion readout").num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
        for (name, q) in
            [("q1", s.q1), ("q2", s.q2), ("q1 * q2 (slide)", s.slide_product()), ("q2 * q1 (q1 then q2)", s.applied())]
        {
            ui.label(name);
            ui.label(RichText::new(format!("[x y z w] = [{}]", math::to_xyzw(q).map(num).join(", "))).monospace());
            ui.end_row();
        }
    });
    ui.label(match order_relation(s.slide_product(), s.applied()) {
        Order::Equal => "Here q1 and q2 commute: both orders give the same quaternion.".to_owned(),
        Order::Negated => "Here the two orders give q and −q: opposite points of the 4-D sphere, one \
                           rotation (the views: q one way round, −q the other, to the same place)."
            .to_owned(),
        Order::Different(a) => {
            format!("Order matters: the two products are different rotations, {} apart.", degrees(a))
        }
    });
}
