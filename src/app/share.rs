//! Sharing and embedding: the link to this exact view, the `<iframe>` snippet and its window,
//! and what an embed draws over its view (its title and "open in rotlab").

use egui::{RichText, Ui};

use crate::spec::hash::HashState;
use crate::ui::Theme;

pub(super) struct Share {
    /// The `<iframe>` snippet window, when open.
    pub snippet: Option<String>,
    /// Embed mode draws the "open in rotlab" link and the step bar (not in exported images,
    /// where they are dead).
    pub open_link: bool,
}

impl Default for Share {
    fn default() -> Self {
        Self { snippet: None, open_link: true }
    }
}

/// The link to `state` on the page at `page` (Share); relative when the host has no URL.
pub(super) fn share_url(page: Option<String>, state: &str) -> String {
    format!("{}#{state}", page.unwrap_or_default())
}

/// The address of `state` without embed mode: what an embed's "open in rotlab" opens.
pub(super) fn full_view_url(page: Option<String>, state: &str) -> String {
    let mut state = HashState::parse(state);
    state.remove("embed");
    share_url(page, &state.to_hash_string())
}

/// The snippet's iframe size (CSS pixels): a course page's column.
pub(super) const SNIPPET_SIZE: [u32; 2] = [640, 400];

/// An `<iframe>` that shows `state` in embed mode, titled after the view's `title`.
pub(super) fn embed_snippet(page: Option<String>, state: &str, title: &str) -> String {
    let mut state = HashState::parse(state);
    state.set("embed", "1");
    let title = title.replace('"', "&quot;");
    let [w, h] = SNIPPET_SIZE;
    format!(
        "<iframe src=\"{}#{}\" width=\"{w}\" height=\"{h}\" title=\"rotlab: {title}\" \
         style=\"border:0\" loading=\"lazy\" allow=\"fullscreen; clipboard-write\"></iframe>",
        page.unwrap_or_else(|| "index.html".to_owned()),
        state.to_hash_string().replace('&', "&amp;")
    )
}

impl Share {
    /// The snippet's window, while open: the text to copy, a Copy button and, where the app
    /// can render offscreen (`can_render`), a poster image of the view at the snippet's size.
    /// Returns whether the poster was asked for.
    pub(super) fn snippet_window(&mut self, ui: &mut Ui, can_render: bool) -> bool {
        let Some(snippet) = self.snippet.as_mut() else { return false };
        let mut open = true;
        let mut copy = false;
        let mut poster = false;
        egui::Window::new("Embed this view").open(&mut open).collapsible(false).default_width(420.0).show(
            ui.ctx(),
            |ui| {
                ui.label("Paste this into a course page (plain HTML, Moodle, Canvas, a slide deck):");
                ui.add(egui::TextEdit::multiline(snippet).font(egui::TextStyle::Monospace).desired_rows(4));
                ui.horizontal(|ui| {
                    copy = ui.button("Copy snippet").clicked();
                    poster = can_render
                        && ui
                            .button("Poster image")
                            .on_hover_text("This view as the embed shows it, a PNG at 2× its size")
                            .clicked();
                });
            },
        );
        if copy {
            ui.ctx().copy_text(snippet.clone());
        }
        if !open {
            self.snippet = None;
        }
        poster
    }

    /// Where an embed's `title` and "open in rotlab" go, top left over the view `rect`; laid
    /// out before the scene so its labels keep out of them.
    pub(super) fn embed_title(&self, ui: &Ui, rect: egui::Rect, title: String, theme: &Theme) -> EmbedTitle {
        let galley = ui.painter().layout_no_wrap(title, egui::FontId::proportional(15.0), theme.text());
        let title = egui::Rect::from_min_size(rect.left_top() + egui::vec2(10.0, 8.0), galley.size());
        let link_size = ui
            .painter()
            .layout_no_wrap("open in rotlab".to_owned(), egui::FontId::proportional(13.0), theme.text())
            .size();
        let link = egui::Rect::from_min_size(title.left_bottom() + egui::vec2(0.0, 4.0), link_size);
        crate::ui::viewport::keep_clear(ui.ctx(), title);
        if self.open_link {
            crate::ui::viewport::keep_clear(ui.ctx(), link);
        }
        EmbedTitle { galley, title, link }
    }

    /// The embed's title and link (to `url`), each on its own backplate: in a narrow embed they
    /// may run over a split line or a curve. Scenes keep the other corners for their readouts.
    pub(super) fn paint_embed_title(&self, ui: &mut Ui, t: EmbedTitle, url: String, theme: &Theme) {
        ui.painter().rect_filled(t.title.expand(3.0), 3.0, theme.halo());
        ui.painter().galley(t.title.min, t.galley, theme.text());
        if !self.open_link {
            return;
        }
        ui.painter().rect_filled(t.link.expand(3.0), 3.0, theme.halo());
        // The link in the accent's legible shade (egui's own blue is too light on the views'
        // backdrops).
        let link_text = RichText::new("open in rotlab").size(13.0).color(theme.ink(theme.accent()));
        let link = egui::Hyperlink::from_label_and_url(link_text, url).open_in_new_tab(true);
        // A little room to spare, so the link never wraps.
        let room = egui::Rect::from_min_size(t.link.min, t.link.size() + egui::vec2(24.0, 4.0));
        ui.scope_builder(egui::UiBuilder::new().max_rect(room), |ui| ui.add(link));
    }
}

/// An embed's title galley and where it and its link go (points).
pub(super) struct EmbedTitle {
    galley: std::sync::Arc<egui::Galley>,
    title: egui::Rect,
    link: egui::Rect,
}
