//! Where the last frame put things, for layout tests and the page's `data-rotlab-layout`: the
//! scene's area, the views, the side panel, and controls marked by name.

/// Where the last frame put the scene, its views and the side panel (points): for layout tests
/// and the page's `data-rotlab-layout`.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The scene's area: its views, plots and readouts.
    pub scene: egui::Rect,
    /// The 3-D views, in view order.
    pub views: Vec<egui::Rect>,
    /// The side panel beside it (an embed's strip of controls under it), where there is one.
    pub side_panel: Option<egui::Rect>,
    /// Named controls drawn this frame ([`mark`]: the top bar's menu and deck toggle, the deck
    /// editor's), where they can be pressed.
    pub controls: Controls,
}

impl Default for Layout {
    fn default() -> Self {
        Self { scene: egui::Rect::NOTHING, views: Vec::new(), side_panel: None, controls: Vec::new() }
    }
}

/// Named controls and where they can be pressed (see [`Layout::controls`]).
pub(crate) type Controls = Vec<(&'static str, egui::Rect)>;

/// Publishes `r` as the control `name` in `data-rotlab-layout` (its rectangle as clipped), so
/// tests and course pages find it by name, not by guessing where.
pub(crate) fn mark(controls: &mut Controls, r: egui::Response, name: &'static str) -> egui::Response {
    if r.interact_rect.is_positive() {
        controls.push((name, r.interact_rect));
    }
    r
}

impl Layout {
    /// The spec's `data-rotlab-layout`: `{"views": [[x, y, w, h], …], "panel": [x, y, w, h] |
    /// null}`, in CSS pixels (points times the page's zoom factor), rounded to tenths; with
    /// `"controls": {"NAME": [x, y, w, h], …}` beside them where controls were marked.
    pub fn to_json(&self, zoom: f32) -> String {
        let r = |r: &egui::Rect| {
            let v = [r.min.x, r.min.y, r.width(), r.height()].map(|x| (f64::from(x * zoom) * 10.0).round() / 10.0);
            format!("[{},{},{},{}]", v[0], v[1], v[2], v[3])
        };
        let views: Vec<String> = self.views.iter().map(r).collect();
        let panel = self.side_panel.as_ref().map_or_else(|| "null".to_owned(), r);
        let mut out = format!("{{\"views\":[{}],\"panel\":{panel}", views.join(","));
        for (i, (name, c)) in self.controls.iter().enumerate() {
            out += if i == 0 { ",\"controls\":{\"" } else { ",\"" };
            out += name;
            out += "\":";
            out += &r(c);
        }
        out += if self.controls.is_empty() { "}" } else { "}}" };
        out
    }
}
