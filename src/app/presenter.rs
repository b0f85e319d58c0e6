//! Presenter mode and the app's keys: PageDown / PageUp walk the lecture (or the deck playing),
//! Home / End go to a deck's ends, P turns presenter mode on (then → / ←, Space and N walk too;
//! P stays presenter mode's own key, not "previous" as in some clickers' layouts), F2 large
//! type, H hides the panel, F full screen, ? / F1 help, Esc closes what is open. One rule for all of them: while a field takes the keys, none is a
//! shortcut.

use egui::Ui;

use super::Command;

#[derive(Default)]
pub(super) struct Presenter {
    /// Presenter mode: the arrow keys (with no widget focused) step like PageUp/PageDown.
    pub on: bool,
    /// The side panel is hidden (H), leaving the view the whole width for a projector.
    pub panel_hidden: bool,
    /// A widget had keyboard focus as this frame began (see [`Presenter::typing`]).
    focus_at_start: bool,
}

/// The keys read this frame.
struct Pressed {
    next: bool,
    prev: bool,
    first: bool,
    last: bool,
    big: bool,
    toggle: bool,
    help: bool,
    hide: bool,
    full: bool,
}

impl Presenter {
    /// Notes at the start of a frame whether a widget has the keys.
    pub(super) fn begin_frame(&mut self, ctx: &egui::Context) {
        self.focus_at_start = ctx.memory(|m| m.focused().is_some());
    }

    /// The one rule for keys: while a text or number field (or any focused control) takes the
    /// keys, none is a shortcut. A field may gain focus and be typed into within one frame, or
    /// lose it to Enter in the frame that also brought the keys, so both ends of the frame count.
    pub(super) fn typing(&self, ctx: &egui::Context) -> bool {
        self.focus_at_start || ctx.memory(|m| m.focused().is_some())
    }

    /// Reads this frame's keys (after every widget has had them: a field clicked and typed into
    /// within one frame has focus by now) and sends what they ask. `embed`: the panel cannot be
    /// hidden (an embed has none).
    pub(super) fn keys(&mut self, ui: &Ui, embed: bool, commands: &mut Vec<Command>) {
        let free = !self.typing(ui.ctx());
        let escape = ui.input(|i| i.key_pressed(egui::Key::Escape));
        if escape {
            commands.push(Command::CloseOverlays);
        }
        let p = self.pressed(ui, free);
        if p.toggle {
            self.on = !self.on;
        }
        if p.help {
            commands.push(Command::ToggleHelp);
        }
        if p.hide && !embed {
            self.panel_hidden = !self.panel_hidden;
        }
        if p.full {
            commands.push(Command::ToggleFullscreen);
        }
        if p.big {
            super::style::toggle_large_type(ui.ctx());
        }
        if [p.toggle, p.help, p.hide, p.full, p.big, escape].contains(&true) {
            ui.ctx().request_repaint(); // this frame was drawn before the keys were read
        }
        if p.next {
            commands.push(Command::Walk(1));
        } else if p.prev {
            commands.push(Command::Walk(-1));
        } else if p.first {
            commands.push(Command::Deck(super::deck::Go::First));
        } else if p.last {
            commands.push(Command::Deck(super::deck::Go::Last));
        }
    }

    fn pressed(&self, ui: &Ui, free: bool) -> Pressed {
        let arrows = free && self.on;
        ui.input(|i| {
            // Letter keys only while no widget has focus (a text field takes them) and bare.
            let bare = |k| free && i.key_pressed(k) && !i.modifiers.ctrl && !i.modifiers.alt && !i.modifiers.command;
            Pressed {
                next: i.key_pressed(egui::Key::PageDown)
                    || (arrows && (i.key_pressed(egui::Key::ArrowRight) || i.key_pressed(egui::Key::Space)))
                    || (self.on && bare(egui::Key::N)),
                prev: i.key_pressed(egui::Key::PageUp) || (arrows && i.key_pressed(egui::Key::ArrowLeft)),
                // A deck's ends (a field's Home and End are its own).
                first: free && i.key_pressed(egui::Key::Home),
                last: free && i.key_pressed(egui::Key::End),
                big: i.key_pressed(egui::Key::F2),
                toggle: bare(egui::Key::P),
                help: i.key_pressed(egui::Key::F1) || bare(egui::Key::Questionmark),
                hide: bare(egui::Key::H),
                full: bare(egui::Key::F),
            }
        })
    }
}
