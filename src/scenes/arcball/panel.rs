//! The arcball scene's side panel, a list of its controls: the closed loop and reset (with the
//! loop's result), the constraint axis, then the readouts of both objects.

use super::{ARCBALL, Arcball, GLTB};
use crate::math;
use crate::ui::Theme;
use crate::ui::panel::{Button, Panel};
use crate::ui::widgets::{fmt_num, number_row};
use egui::{Ui, WidgetText};

const INTRO: &str = "Drag in either view: the same pointer motion goes to both trackballs. Orange ghosts: \
    where the drag (or loop) began; the dark arc joins its first and last points on the ball.";

pub(super) fn panel(s: &mut Arcball, ui: &mut Ui, theme: &Theme) {
    let mut p = Panel::new(ui, theme);
    p.text(INTRO);
    p.section();
    loop_and_reset(s, &mut p);
    if let Some(res) = s.loop_result() {
        loop_result(&mut p, res);
    }
    p.section();
    constraint(s, &mut p);
    p.section();
    readouts(s, &mut p);
}

fn loop_and_reset(s: &mut Arcball, p: &mut Panel<'_>) {
    let run = Button::new("Run closed loop").hover("Feed a scripted circular drag through both trackballs");
    let reset = Button::new("Reset").hover("Both objects back to the same start orientation");
    match p.buttons(&[run, reset]) {
        Some(0) => s.start_loop(),
        Some(_) => s.reset(),
        None => {}
    }
}

/// How far each trackball ended from where the loop began, and why.
fn loop_result(p: &mut Panel<'_>, res: [f64; 2]) {
    p.mono(format!("arcball: {}° from the start", fmt_num(res[ARCBALL].to_degrees(), 9)));
    p.mono_warning(format!("gltb:    {}° from the start", fmt_num(res[GLTB].to_degrees(), 3)));
    p.note(
        "The arcball's steps telescope: (p1 p0*)(p2 p1*)… = pn p0*, the identity when pn = p0. \
         gltb's do not.",
    );
}

/// Free drags, or drags that turn about one world axis.
fn constraint(s: &mut Arcball, p: &mut Panel<'_>) {
    p.title("Constrain drags to turn about");
    let mut options: Vec<(Option<usize>, WidgetText)> = vec![(None, "free".into())];
    options.extend((0..3).map(|i| (Some(i), p.axis_name(i).into())));
    if p.choice(&mut s.axis, options) {
        s.constraint_changed();
    }
    p.note(
        "Shoemake's constraint: each sphere point is projected onto the plane ⟂ the axis (the \
         coloured circle), so the turn is about that axis only.",
    );
}

/// The arcball's arc and turn, both objects as quaternions, and how far apart they are.
fn readouts(s: &Arcball, p: &mut Panel<'_>) {
    if let Some((arc, rot)) = s.arc_and_rotation(ARCBALL).filter(|_| s.trace.len() > 1) {
        p.mono(format!(
            "arcball: arc {}°, turn {}° (ratio {})",
            fmt_num(arc.to_degrees(), 2),
            fmt_num(rot.to_degrees(), 2),
            if arc > 1e-6 { fmt_num(rot / arc, 4) } else { "–".to_owned() }
        ));
    }
    egui::Grid::new("arcball readout").num_columns(2).spacing([8.0, 4.0]).show(p.ui, |ui| {
        for (i, name) in [(ARCBALL, "arcball"), (GLTB, "gltb")] {
            ui.label(name);
            number_row(ui, &math::to_wxyz(math::to_canonical(s.rot[i])), 4, "");
            ui.end_row();
        }
    });
    p.text(format!(
        "The two objects are {}° apart.",
        fmt_num(math::quat_angle_between(s.rot[0], s.rot[1]).to_degrees(), 2)
    ));
}
