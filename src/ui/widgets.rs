//! Small shared widgets: aligned monospace number readouts, sliders that are safe to scroll
//! past on a touch screen.

use std::ops::RangeInclusive;

use egui::{RichText, Ui, emath::Numeric};

/// Half the width (points) of the zone around a slider's handle that a finger may grab:
/// 44 px targets, as `spec/visual.md` asks for touch.
const TOUCH_HANDLE_HALF_WIDTH: f32 = 22.0;

/// An `egui::Slider` over `range` (linear or `log`arithmic), styled by `style` (text, suffix,
/// decimals), that a touch screen cannot change by accident (see [`touch_guard`]): a finger
/// that moves mostly up or down scrolls the panel and leaves the value as it was, wherever it
/// landed; one that moves along the rail moves the slider only from the handle or the number
/// field (a finger landing elsewhere on the rail does not make the value jump). A mouse still
/// jumps to where it clicks, and keyboard arrows on the focused slider still step it.
pub fn slider<T: Numeric>(
    ui: &mut Ui,
    value: &mut T,
    range: RangeInclusive<T>,
    log: bool,
    style: impl FnOnce(egui::Slider<'_>) -> egui::Slider<'_>,
) -> egui::Response {
    let before = *value;
    let (lo, hi) = (range.start().to_f64(), range.end().to_f64());
    let gesture = ui.next_auto_id().with("touch scroll");
    let rail_width = ui.spacing().slider_width;
    let thickness = ui.text_style_height(&egui::TextStyle::Body).max(ui.spacing().interact_size.y);
    let mut response = ui.add(style(egui::Slider::new(value, range).logarithmic(log)));
    // The rail is the first thing the slider lays out: `slider_width` wide, at the left; the
    // number field follows it.
    let left = response.rect.left();
    let grabs = |origin: egui::Pos2| {
        let radius = thickness / 2.5;
        let frac = slider_fraction(before.to_f64(), lo, hi, log) as f32;
        let handle_x = egui::lerp(left + radius..=left + rail_width - radius, frac);
        origin.x > left + rail_width || (origin.x - handle_x).abs() <= TOUCH_HANDLE_HALF_WIDTH.max(radius)
    };
    touch_guard(ui, &mut response, value, before, gesture, grabs);
    response
}

/// An `egui::DragValue` (a value box) styled by `style`, that a touch swipe scrolls past as
/// [`slider`] does: a finger moving mostly up or down scrolls the panel (egui's box would
/// count that as a drag of the value), one moving sideways drags the value.
pub fn value_box<T: Numeric>(
    ui: &mut Ui,
    value: &mut T,
    style: impl FnOnce(egui::DragValue<'_>) -> egui::DragValue<'_>,
) -> egui::Response {
    let before = *value;
    let gesture = ui.next_auto_id().with("touch scroll");
    let mut response = ui.add(style(egui::DragValue::new(value)));
    touch_guard(ui, &mut response, value, before, gesture, |_| true);
    response
}

/// How far (points) a finger moves on a value control before its direction decides what it
/// does: far enough to tell a swipe from a slide, short of a visible lag.
const DECIDE_AFTER: f32 = 8.0;

/// What a touch on a value control turned out to be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Claim {
    /// Not moved [`DECIDE_AFTER`] yet: the value waits at where it was.
    Undecided,
    /// A swipe (mostly vertical, or sideways from where the control does not grab): the
    /// panel scrolls with the finger, the value stays.
    Scroll,
    /// A slide along the control from where it `grabs`: the control has it.
    Control,
}

/// A press on a value control, remembered while it is held.
#[derive(Clone, Copy)]
struct Gesture {
    claim: Claim,
    /// A finger (a browser reports the press, pointerdown, a frame before the touch itself).
    touch: bool,
    /// Landed where a sideways slide moves the control (the handle, a value box).
    grabs: bool,
    /// The value when it landed.
    press_value: f64,
}

/// The touch rule of every value control (its `response`, `value` after it drew, `before` it):
/// a finger's gesture is decided by its first [`DECIDE_AFTER`] points. Until then the value
/// waits; mostly vertical, the panel's scroll area scrolls (the whole way moved so far, then
/// with the finger) and the value goes back to where it was; mostly horizontal from where
/// `grabs` says the control takes a slide, the control has the rest of it. A tap leaves the
/// value as it was. A mouse is never guarded.
fn touch_guard<T: Numeric>(
    ui: &Ui,
    response: &mut egui::Response,
    value: &mut T,
    before: T,
    id: egui::Id,
    grabs: impl FnOnce(egui::Pos2) -> bool,
) {
    let (touch, origin, pos, delta) = ui.input(|i| {
        let touch = i.any_touches() || i.events.iter().any(|e| matches!(e, egui::Event::Touch { .. }));
        (touch, i.pointer.press_origin(), i.pointer.latest_pos(), i.pointer.delta())
    });
    let held = response.dragged() || response.is_pointer_button_down_on();
    let known = ui.data(|d| d.get_temp::<Gesture>(id));
    let (put_back, scroll) = match (held, origin) {
        // The release frame still sets the value where the finger left: undo that too.
        (false, _) | (_, None) => {
            ui.data_mut(|d| d.remove::<Gesture>(id));
            (known.filter(|g| g.touch && g.claim != Claim::Control).map(|g| g.press_value), 0.0)
        }
        (true, Some(origin)) => {
            let mut g = known.unwrap_or_else(|| Gesture {
                claim: Claim::Undecided,
                touch: false,
                grabs: grabs(origin),
                press_value: before.to_f64(),
            });
            g.touch |= touch;
            let mut scroll = delta.y;
            if g.touch && g.claim == Claim::Undecided {
                let moved = pos.unwrap_or(origin) - origin;
                if moved.length() >= DECIDE_AFTER {
                    let sideways = moved.x.abs() >= moved.y.abs();
                    g.claim = if sideways && g.grabs { Claim::Control } else { Claim::Scroll };
                    // The content catches up with the finger.
                    scroll = moved.y;
                }
            }
            ui.data_mut(|d| d.insert_temp(id, g));
            match g.claim {
                _ if !g.touch => (None, 0.0),
                Claim::Undecided => (Some(g.press_value), 0.0),
                Claim::Scroll => (Some(g.press_value), scroll),
                Claim::Control => (None, 0.0),
            }
        }
    };
    if let Some(v) = put_back {
        *value = T::from_f64(v);
        // The press may have moved it a frame ago (see above): then this is a change back.
        if value.to_f64() != before.to_f64() {
            response.mark_changed();
        }
    }
    if scroll != 0.0 {
        // The content follows the finger exactly, as a swipe on the panel's background does.
        ui.scroll_with_delta_animation(egui::vec2(0.0, scroll), egui::style::ScrollAnimation::none());
    }
}

/// Where `v` sits along a slider over `lo..=hi`, 0 to 1 (log: in log10, for positive ranges,
/// as egui draws it).
fn slider_fraction(v: f64, lo: f64, hi: f64, log: bool) -> f64 {
    let f = if log && lo > 0.0 && hi > lo && v > 0.0 {
        (v.log10() - lo.log10()) / (hi.log10() - lo.log10())
    } else if hi != lo {
        (v - lo) / (hi - lo)
    } else {
        0.5
    };
    if f.is_finite() { f.clamp(0.0, 1.0) } else { 0.5 }
}

/// Four sliders for the components w, x, y, z of a unit quaternion; after each change the
/// quaternion is normalised again, so the others follow (all four zero keeps the old one).
/// True when it changed.
pub fn unit_quat_sliders(ui: &mut Ui, q: &mut glam::DQuat) -> bool {
    use crate::math;
    let mut c = math::to_wxyz(*q);
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        for (v, name) in c.iter_mut().zip(["w", "x", "y", "z"]) {
            changed |= slider(ui, v, -1.0..=1.0, false, |s| s.text(name).fixed_decimals(3)).changed();
        }
    });
    if changed && let Some(n) = math::quat_normalize(math::quat_from_wxyz(c)) {
        *q = n;
        return true;
    }
    false
}

/// One text field of a [`key_editor`]: the key's name and, where the views draw the key in a
/// colour of its own, that colour (the name is drawn in its legible shade).
pub struct KeyField<'a> {
    pub name: &'a str,
    pub color: Option<crate::render::Color>,
    pub text: &'a mut String,
}

/// Keys typed as text under a bold `title`: one row per key (its name, then the field), all
/// applied together when Enter is pressed in any of them. Returns every key parsed by `parse`
/// when Enter was pressed and all parse; otherwise `None`, and on Enter the first failure goes
/// into `error` as "name: why", which is shown (in `warning`) under the fields until an apply
/// succeeds.
pub fn key_editor<T, E: std::fmt::Display, const N: usize>(
    ui: &mut Ui,
    theme: &crate::ui::Theme,
    title: &str,
    fields: [KeyField<'_>; N],
    parse: impl Fn(&str) -> Result<T, E>,
    error: &mut Option<String>,
) -> Option<[T; N]> {
    ui.label(RichText::new(title).strong());
    let mut apply = false;
    let mut fields = fields;
    for field in &mut fields {
        ui.horizontal(|ui| {
            let name = RichText::new(field.name).strong();
            ui.label(match field.color {
                Some(c) => name.color(theme.ink(c)),
                None => name.monospace(),
            });
            let edit = egui::TextEdit::singleline(field.text).font(egui::TextStyle::Monospace);
            let r = ui.add(edit.desired_width(f32::INFINITY));
            apply |= r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        });
    }
    let parsed = if apply {
        let mut keys = Vec::with_capacity(N);
        let mut failed = None;
        for field in &fields {
            match parse(field.text.trim()) {
                Ok(k) => keys.push(k),
                Err(e) => {
                    failed = Some(format!("{}: {e}", field.name));
                    break;
                }
            }
        }
        *error = failed;
        keys.try_into().ok()
    } else {
        None
    };
    if let Some(e) = error {
        ui.label(RichText::new(e.as_str()).color(theme.ink(theme.warning())));
    }
    parsed
}

/// Formats `x` with `decimals` places, never printing `-0`.
pub fn fmt_num(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') { s[1..].to_owned() } else { s }
}

/// The smallest text drawn over or beside a view (points): small print's floor, so a shrunk
/// readout stays legible in a 400×300 embed and, with large type, on a projector.
pub const MIN_VIEW_TEXT: f32 = 12.0;

/// The font size (points) at which `chars` characters of about `per_char` ems each fill
/// `width` points, between [`MIN_VIEW_TEXT`] and `max`: how every scene shrinks its in-view
/// readouts and titles to fit, the same way.
pub fn fit_size(width: f32, chars: usize, per_char: f32, max: f32) -> f32 {
    (width / (chars.max(1) as f32 * per_char)).clamp(MIN_VIEW_TEXT, max.max(MIN_VIEW_TEXT))
}

/// A row of right-aligned monospace numbers, e.g. a quaternion or a matrix row.
///
/// A tuple never wraps in the middle (a quaternion's four numbers broken 3 + 1 read like a
/// matrix row): where the padded row does not fit, the numbers close up; where even that does
/// not fit, they stand one under another.
pub fn number_row(ui: &mut Ui, values: &[f64], decimals: usize, unit: &str) {
    let numbers: Vec<String> = values.iter().map(|v| fmt_num(*v, decimals) + unit).collect();
    let padded: Vec<String> = numbers.iter().map(|n| format!("{n:>9}")).collect();
    monospace_fit(ui, &[padded.join(" "), numbers.join("  ")], &numbers);
}

/// The first of `lines` that fits the available width on one monospace line, or else the
/// `stacked` lines one under another (each unwrapped): a readout never wraps mid-tuple.
pub fn monospace_fit(ui: &mut Ui, lines: &[String], stacked: &[String]) {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let room = ui.available_width();
    let fits =
        |s: &&String| ui.painter().layout_no_wrap((*s).clone(), font.clone(), egui::Color32::WHITE).size().x <= room;
    let one_line = |ui: &mut Ui, s: &str| ui.add(egui::Label::new(RichText::new(s).monospace()).extend());
    if let Some(line) = lines.iter().find(fits) {
        one_line(ui, line);
    } else {
        ui.vertical(|ui| {
            for s in stacked {
                one_line(ui, s);
            }
        });
    }
}

/// Every representation of `q`, read-only: quaternion (wxyz), matrix (column-vector form,
/// row by row), axis-angle, rotation vector, and Euler angles in `seq` with the lock flag.
/// The quaternion is shown with the canonical sign (w ≥ 0), so it agrees with the axis and
/// angle beside it (q and −q are the same rotation). Labels sit beside the numbers, or above them where the panel is phone-narrow.
pub fn representation_readout(ui: &mut Ui, q: glam::DQuat, seq: crate::math::EulerSeq, warning: egui::Color32) {
    use crate::math;
    let aa = math::axis_angle_from_quat(q);
    let e = math::euler_from_quat_deg(seq, q);
    let m = math::to_rows(math::matrix_from_quat(q));
    let axis = format!("({}, {}, {})", fmt_num(aa.axis.x, 3), fmt_num(aa.axis.y, 3), fmt_num(aa.axis.z, 3));
    let angle = format!("{}°", fmt_num(aa.angle.to_degrees(), 2));
    let axis_angle = |ui: &mut Ui| monospace_fit(ui, &[format!("{axis}, {angle}")], &[axis.clone(), angle.clone()]);
    let euler = format!("Euler {}", seq.name());
    let lock = e.lock_distance < math::DISPLAY_LOCK_TOL;
    let euler_row = |ui: &mut Ui| {
        ui.horizontal(|ui| {
            number_row(ui, &e.angles, 2, "°");
            if lock {
                ui.label(RichText::new("gimbal lock").color(warning).strong());
            }
        });
    };
    if ui.available_width() < 370.0 {
        let head = |ui: &mut Ui, s: &str| ui.label(RichText::new(s).strong());
        head(ui, "quaternion w x y z");
        number_row(ui, &math::to_wxyz(math::to_canonical(q)), 4, "");
        head(ui, "matrix R");
        for row in &m {
            number_row(ui, row, 4, "");
        }
        head(ui, "axis, angle");
        axis_angle(ui);
        head(ui, "rotation vector");
        number_row(ui, &math::rotvec_from_quat(q).to_array(), 4, "");
        head(ui, &euler);
        euler_row(ui);
        return;
    }
    egui::Grid::new(ui.next_auto_id()).num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
        ui.label("quaternion wxyz");
        number_row(ui, &math::to_wxyz(math::to_canonical(q)), 4, "");
        ui.end_row();
        for (i, row) in m.iter().enumerate() {
            ui.label(if i == 0 { "matrix R" } else { "" });
            number_row(ui, row, 4, "");
            ui.end_row();
        }
        ui.label("axis, angle");
        axis_angle(ui);
        ui.end_row();
        ui.label("rotation vector");
        number_row(ui, &math::rotvec_from_quat(q).to_array(), 4, "");
        ui.end_row();
        ui.label(euler);
        euler_row(ui);
        ui.end_row();
    });
}

/// The four forms of `q` in three short monospace rows, for small embeds: the quaternion, the
/// axis and angle and the Euler angles in `seq` (with the lock flag) on the left, the matrix rows
/// (column-vector form) on the right.
pub fn compact_representation_readout(ui: &mut Ui, q: glam::DQuat, seq: crate::math::EulerSeq, warning: egui::Color32) {
    use crate::math;
    let mono = |s: String| RichText::new(s).monospace().size(12.0);
    let join = |v: &[f64], d: usize| v.iter().map(|x| fmt_num(*x, d)).collect::<Vec<_>>().join(" ");
    let aa = math::axis_angle_from_quat(q);
    let e = math::euler_from_quat_deg(seq, q);
    let m = math::to_rows(math::matrix_from_quat(q));
    ui.columns(2, |c| {
        c[0].spacing_mut().item_spacing.y = 1.0;
        c[1].spacing_mut().item_spacing.y = 1.0;
        c[0].label(mono(format!("q {}", join(&math::to_wxyz(q), 3))));
        c[0].label(mono(format!("{}° ({})", fmt_num(aa.angle.to_degrees(), 1), join(&aa.axis.to_array(), 2))));
        c[0].horizontal(|ui| {
            ui.label(mono(format!("{} {}°", seq.name(), join(&e.angles, 1))));
            if e.lock_distance < math::DISPLAY_LOCK_TOL {
                ui.label(RichText::new("lock").color(warning).strong().size(12.0));
            }
        });
        for row in &m {
            c[1].label(mono(format!("R {}", join(row, 3))));
        }
    });
}

/// The `t` slider (0..1) and Play/Pause button of an animated scene (slerp, squad), with `extra`
/// (the method choice) on the button's row. Play restarts the animation clock (`last_time`).
pub fn t_and_play(
    ui: &mut Ui,
    t: &mut f64,
    playing: &mut bool,
    last_time: &mut Option<f64>,
    extra: impl FnOnce(&mut Ui),
) {
    slider(ui, t, 0.0..=1.0, false, |s| s.text("t").fixed_decimals(3));
    ui.horizontal_wrapped(|ui| {
        if ui.button(if *playing { "Pause" } else { "Play" }).clicked() {
            *playing = !*playing;
            *last_time = None;
        }
        extra(ui);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every text a readout drew at panel width `width`, with how many rows each took.
    fn readout_rows(width: f32) -> Vec<(String, usize)> {
        let ctx = egui::Context::default();
        let q = glam::DQuat::from_xyzw(-0.2345, 0.5678, -0.3456, 0.7123).normalize();
        let seq = crate::math::EulerSeq::ALL[0];
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            egui::Panel::left("narrow").exact_size(width).resizable(false).show(ui, |ui| {
                representation_readout(ui, q, seq, egui::Color32::RED);
            });
        });
        out.textures_delta.clear();
        let mut texts = Vec::new();
        for s in &out.shapes {
            if let egui::Shape::Text(t) = &s.shape {
                texts.push((t.galley.text().to_owned(), t.galley.rows.len()));
            }
        }
        texts
    }

    #[test]
    fn readout_tuples_never_wrap_mid_tuple() {
        for width in [140.0, 190.0, 240.0, 300.0, 380.0, 520.0] {
            let texts = readout_rows(width);
            assert!(texts.iter().any(|(t, _)| t.contains("0.")), "{width}: no numbers drawn: {texts:?}");
            for (t, rows) in &texts {
                assert_eq!(*rows, 1, "at {width} points {t:?} wrapped onto {rows} rows");
            }
        }
    }

    /// Draws a two-key editor for `texts` over four frames: Tab (focus on the first field),
    /// then Enter in it; returns what the editor gave back and its error.
    fn type_enter(texts: [&str; 2], error: &mut Option<String>) -> Option<[f64; 2]> {
        let ctx = egui::Context::default();
        let theme = crate::ui::Theme::from_ctx(&ctx);
        let [mut a, mut b] = texts.map(str::to_owned);
        let key = |key| egui::Event::Key {
            key,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Default::default(),
        };
        let mut got = None;
        for events in [vec![], vec![key(egui::Key::Tab)], vec![key(egui::Key::Enter)], vec![]] {
            let input = egui::RawInput { events, ..Default::default() };
            let mut out = ctx.run_ui(input, |ui| {
                let fields = [
                    KeyField { name: "a", color: Some(theme.key_start()), text: &mut a },
                    KeyField { name: "b", color: None, text: &mut b },
                ];
                let parse = |t: &str| t.parse::<f64>().map_err(|e| e.to_string());
                if let Some(k) = key_editor(ui, &theme, "keys", fields, parse, error) {
                    got = Some(k);
                }
            });
            out.textures_delta.clear();
        }
        got
    }

    #[test]
    fn key_editor_applies_all_keys_on_enter_or_names_the_bad_one() {
        let mut error = None;
        assert_eq!(type_enter(["1.5", "-2"], &mut error), Some([1.5, -2.0]));
        assert_eq!(error, None);
        assert_eq!(type_enter(["1.5", "two"], &mut error), None);
        assert_eq!(error.as_deref(), Some("b: invalid float literal"));
        // A good apply clears the old error.
        assert_eq!(type_enter(["3", "4"], &mut error), Some([3.0, 4.0]));
        assert_eq!(error, None);
    }

    /// A tall scrolling panel with one slider at the top; returns the value and the scroll
    /// offset after a gesture from `from` to `to` (points), by touch or by mouse.
    fn gesture(from: egui::Pos2, to: egui::Pos2, touch: bool) -> (f64, f32, egui::Rect) {
        gesture_with(from, to, touch, false)
    }

    /// As [`gesture`]; `late`: the press comes a frame before its touch, as in a browser
    /// (pointerdown runs a frame before touchstart).
    fn gesture_with(from: egui::Pos2, to: egui::Pos2, touch: bool, late: bool) -> (f64, f32, egui::Rect) {
        let a_slider = |ui: &mut Ui, v: &mut f64| slider(ui, v, -180.0..=180.0, false, |s| s.suffix("°"));
        gesture_on(a_slider, from, to, touch, late)
    }

    /// As [`gesture_with`], on the value control that `widget` draws.
    fn gesture_on(
        mut widget: impl FnMut(&mut Ui, &mut f64) -> egui::Response,
        from: egui::Pos2,
        to: egui::Pos2,
        touch: bool,
        late: bool,
    ) -> (f64, f32, egui::Rect) {
        let ctx = egui::Context::default();
        let mut value = 30.0_f64;
        let mut offset = 0.0;
        let mut rail = egui::Rect::NOTHING;
        let steps = 8;
        let at = |k: usize| from + (to - from) * (k as f32 / steps as f32);
        for frame in 0..steps + 4 {
            let mut events = Vec::new();
            let phase = match frame {
                0 | 1 => None,
                2 => Some((egui::TouchPhase::Start, at(0))),
                f if f < 3 + steps => Some((egui::TouchPhase::Move, at(f - 2))),
                f if f == 3 + steps => Some((egui::TouchPhase::End, to)),
                _ => None,
            };
            if let Some((phase, pos)) = phase {
                let touch_now = touch && !(late && frame == 2);
                let touch_phase = if late && frame == 3 { egui::TouchPhase::Start } else { phase };
                if touch_now {
                    events.push(egui::Event::Touch {
                        device_id: egui::TouchDeviceId(1),
                        id: egui::TouchId(0),
                        phase: touch_phase,
                        pos,
                        force: None,
                    });
                }
                events.push(egui::Event::PointerMoved(pos));
                let pressed = match phase {
                    egui::TouchPhase::Start => Some(true),
                    egui::TouchPhase::End => Some(false),
                    _ => None,
                };
                if let Some(pressed) = pressed {
                    events.push(egui::Event::PointerButton {
                        pos,
                        button: egui::PointerButton::Primary,
                        pressed,
                        modifiers: Default::default(),
                    });
                }
            }
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(360.0, 300.0))),
                time: Some(frame as f64 / 60.0),
                events,
                ..Default::default()
            };
            let mut out = ctx.run_ui(input, |ui| {
                let out = egui::ScrollArea::vertical().show(ui, |ui| {
                    // As the scenes use it: a copy of the model, written back only on `changed`.
                    let mut v = value;
                    let r = widget(ui, &mut v);
                    if r.changed() {
                        value = v;
                    }
                    rail = r.rect;
                    ui.add_space(2000.0);
                });
                offset = out.state.clamped_offset().y;
            });
            out.textures_delta.clear();
        }
        (value, offset, rail)
    }

    #[test]
    fn a_touch_swipe_from_the_rail_scrolls_and_keeps_the_value() {
        let (_, _, rail) = gesture(egui::Pos2::ZERO, egui::Pos2::ZERO, false);
        // 30° on -180..180 sits at 58 % of the rail; start near its left end instead.
        let start = egui::pos2(rail.left() + 10.0, rail.center().y);
        let up = start - egui::vec2(0.0, 150.0);
        let (value, offset, _) = gesture(start, up, true);
        assert_eq!(value, 30.0, "a swipe that starts off the handle moved the slider");
        assert!(offset > 50.0, "the panel did not scroll with the finger (offset {offset})");
        // The same movement with a mouse is a slider drag, as it always was.
        let (value, _, _) = gesture(start, up, false);
        assert_ne!(value, 30.0, "a mouse press on the rail should jump the slider");
        // The number field also takes no swipe.
        let field = egui::pos2(rail.left() + egui::Spacing::default().slider_width + 25.0, rail.center().y);
        let (value, _, _) = gesture(field, field - egui::vec2(0.0, 150.0), true);
        assert_eq!(value, 30.0, "a swipe over the number field changed the value");
        // A finger just above the rail still belongs to the slider (egui's margin): a scroll.
        let edge = egui::pos2(rail.left() + 10.0, rail.top() - 1.5);
        let (value, _, _) = gesture(edge, edge - egui::vec2(0.0, 150.0), true);
        assert_eq!(value, 30.0, "a swipe from the rail's top edge moved the slider");
        // In a browser the press comes a frame before the touch: still a scroll.
        let (value, offset, _) = gesture_with(start, up, true, true);
        assert_eq!(value, 30.0, "a browser-ordered swipe moved the slider");
        assert!(offset > 50.0, "a browser-ordered swipe did not scroll (offset {offset})");
    }

    #[test]
    fn a_touch_drag_that_starts_on_the_handle_moves_it() {
        let (_, _, rail) = gesture(egui::Pos2::ZERO, egui::Pos2::ZERO, false);
        let width = egui::Spacing::default().slider_width;
        let radius = rail.height().max(18.0) / 2.5;
        let frac = slider_fraction(30.0, -180.0, 180.0, false) as f32;
        let handle = egui::pos2(rail.left() + radius + frac * (width - 2.0 * radius), rail.center().y);
        let (value, _, _) = gesture(handle, handle + egui::vec2(40.0, 0.0), true);
        assert!(value > 40.0, "dragging the handle right by 40 points left it at {value}");
    }

    #[test]
    fn a_touch_swipe_from_the_handle_scrolls_and_a_slide_along_it_moves_it() {
        let (_, _, rail) = gesture(egui::Pos2::ZERO, egui::Pos2::ZERO, false);
        let width = egui::Spacing::default().slider_width;
        let radius = rail.height().max(18.0) / 2.5;
        let frac = slider_fraction(30.0, -180.0, 180.0, false) as f32;
        let handle = egui::pos2(rail.left() + radius + frac * (width - 2.0 * radius), rail.center().y);
        // Mostly up (a little sideways, as a thumb swipes): the panel scrolls, the value stays.
        let (value, offset, _) = gesture(handle, handle + egui::vec2(12.0, -150.0), true);
        assert_eq!(value, 30.0, "a swipe up from the handle moved the slider");
        assert!(offset > 100.0, "a swipe up from the handle did not scroll the panel (offset {offset})");
        // Mostly along the rail, with some wobble: the slider moves, the panel does not.
        let (value, offset, _) = gesture(handle, handle + egui::vec2(40.0, -8.0), true);
        assert!(value > 40.0, "a slide along the rail from the handle left it at {value}");
        assert_eq!(offset, 0.0, "a slide along the rail scrolled the panel");
        // Along the rail but from away from the handle: no jump.
        let start = egui::pos2(rail.left() + 10.0, rail.center().y);
        let (value, _, _) = gesture(start, start + egui::vec2(60.0, 0.0), true);
        assert_eq!(value, 30.0, "a slide that starts off the handle moved the slider");
        // A tap on the rail leaves the value too.
        let (value, _, _) = gesture(start, start, true);
        assert_eq!(value, 30.0, "a tap on the rail moved the slider");
    }

    #[test]
    fn a_touch_swipe_on_a_value_box_scrolls_and_a_sideways_drag_changes_it() {
        let a_box = |ui: &mut Ui, v: &mut f64| value_box(ui, v, |d| d.speed(0.5).suffix("°"));
        let (_, _, field) = gesture_on(a_box, egui::Pos2::ZERO, egui::Pos2::ZERO, false, false);
        let at = field.center();
        let (value, offset, _) = gesture_on(a_box, at, at - egui::vec2(0.0, 150.0), true, false);
        assert_eq!(value, 30.0, "a swipe up over a value box changed it");
        assert!(offset > 100.0, "a swipe up over a value box did not scroll (offset {offset})");
        let (value, offset, _) = gesture_on(a_box, at, at + egui::vec2(60.0, 4.0), true, false);
        assert!(value > 40.0, "a sideways drag on a value box left it at {value}");
        assert_eq!(offset, 0.0, "a sideways drag on a value box scrolled the panel");
        // A mouse drags it as egui does (up is more).
        let (value, _, _) = gesture_on(a_box, at, at - egui::vec2(0.0, 40.0), false, false);
        assert!(value > 30.0, "a mouse drag up on a value box left it at {value}");
    }

    #[test]
    fn slider_fraction_matches_linear_and_log_rails() {
        assert_eq!(slider_fraction(0.0, -1.0, 1.0, false), 0.5);
        assert!((slider_fraction(0.01, 0.001, 0.1, true) - 0.5).abs() < 1e-12);
        assert_eq!(slider_fraction(f64::NAN, 0.0, 1.0, false), 0.5);
        assert_eq!(slider_fraction(5.0, 0.0, 1.0, false), 1.0);
    }
}
