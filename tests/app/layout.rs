//! Embeds read cleanly: every scene at the iframe sizes a course page uses, with each
//! `controls=` value, draws no text over other text and cuts no text off at the side.
//! Measured on the text the UI actually drew (every galley egui painted, with its clip), not
//! on a screenshot: the same text layout the page runs, without a GPU.

use egui::{Pos2, Rect, Vec2};
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::ui::viewport::Orbit;

/// One drawn text: what it says, where it is, and the part of it its clip leaves visible.
#[derive(Debug)]
struct Drawn {
    text: String,
    rect: Rect,
    visible: Rect,
    /// Set in monospace (a readout of numbers).
    mono: bool,
    /// Where its clip allows it: a scroll area's, a text field's own.
    clip: Rect,
}

/// Lays `state` out at `w`×`h` points (a few passes, as the page settles) and returns the texts
/// of the last pass.
fn texts(state: &str, w: f32, h: f32) -> Vec<Drawn> {
    drawn(state, w, h).0
}

/// As [`texts`], with the filled rectangles of that pass (buttons' frames among them).
fn drawn(state: &str, w: f32, h: f32) -> (Vec<Drawn>, Vec<Rect>) {
    let ctx = egui::Context::default();
    let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some("test".into()), Orbit::Fixed);
    let mut shapes = Vec::new();
    for i in 0..4 {
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, Vec2::new(w, h))),
            time: Some(f64::from(i) * 0.1),
            ..Default::default()
        };
        let mut out = ctx.run_ui(input, |ui| app.ui_root(ui));
        out.textures_delta.clear();
        shapes = out.shapes;
    }
    let mut drawn = Vec::new();
    let mut frames = Vec::new();
    for s in shapes {
        if let egui::Shape::Rect(r) = &s.shape
            && r.fill.a() > 0
        {
            frames.push(r.rect.intersect(s.clip_rect));
        }
        let egui::Shape::Text(t) = &s.shape else { continue };
        if t.galley.text().trim().is_empty() {
            continue;
        }
        let rect = crate::host::glyph_box(t);
        if !rect.is_positive() {
            continue;
        }
        drawn.push(Drawn {
            text: t.galley.text().to_owned(),
            rect,
            visible: rect.intersect(s.clip_rect),
            mono: false,
            clip: s.clip_rect,
        });
    }
    (drawn, frames)
}

/// What is wrong with a layout: texts over texts, texts cut at the side, texts off screen.
fn problems(state: &str, w: f32, h: f32) -> Vec<String> {
    let drawn = texts(state, w, h);
    let screen = Rect::from_min_size(Pos2::ZERO, Vec2::new(w, h));
    let mut out = Vec::new();
    let shown: Vec<&Drawn> = drawn.iter().filter(|d| d.visible.is_positive()).collect();
    for d in &shown {
        // Cut at the side: part of a line hidden by its clip (a row cut at a scroll area's
        // top or bottom edge is how scrolling looks, and is left alone).
        if d.visible.width() + 1.0 < d.rect.width() {
            out.push(format!(
                "{:?} is cut at the side ({:.0} of {:.0} points shown)",
                d.text,
                d.visible.width(),
                d.rect.width()
            ));
        }
        if std::env::var_os("LAYOUT_DEBUG").is_some() && d.visible.height() + 1.0 < d.rect.height() {
            out.push(format!("{:?} cut top/bottom ({:.0} of {:.0})", d.text, d.visible.height(), d.rect.height()));
        }
        if !screen.expand(0.5).contains_rect(d.visible) {
            out.push(format!("{:?} runs off the screen", d.text));
        }
    }
    for (i, a) in shown.iter().enumerate() {
        for b in &shown[i + 1..] {
            let o = a.visible.shrink(1.0).intersect(b.visible.shrink(1.0));
            if o.is_positive() && o.area() > 4.0 {
                out.push(format!("{:?} and {:?} overlap ({:.0}×{:.0} points)", a.text, b.text, o.width(), o.height()));
            }
        }
    }
    out
}

const SIZES: [(f32, f32); 3] = [(400.0, 300.0), (640.0, 400.0), (800.0, 450.0)];
const CONTROLS: [&str; 3] = ["none", "min", "full"];

#[test]
fn every_embed_size_and_controls_value_draws_no_text_over_text() {
    let mut all = Vec::new();
    for name in rotlab::scenes::names() {
        for (w, h) in SIZES {
            for c in CONTROLS {
                let state = format!("scene={name}&embed=1&controls={c}");
                for p in problems(&state, w, h) {
                    all.push(format!("{name} {w}x{h} controls={c}: {p}"));
                }
            }
        }
    }
    assert!(all.is_empty(), "{} layout problems:\n{}", all.len(), all.join("\n"));
}

/// An open exercise card reads cleanly where a student opens one: on a phone (the full app, the
/// card in the panel under the view), in the embed sizes and on a laptop: no text over text, its
/// buttons in sight, and on the phone's touch layout 44 px targets (spec/visual.md). One exercise
/// of each kind: compute (answer box), predict (options), make (the view).
#[test]
fn an_open_exercise_card_draws_no_text_over_text_and_keeps_its_targets() {
    const CARDS: [(&str, &[&str]); 3] = [
        ("scene=quaternion&ex=quat-product&seed=3", &["Close", "Check", "Hint"]),
        ("scene=quaternion&ex=quat-order&seed=2", &["Close", "+x", "-z", "Hint"]),
        ("scene=arcball&ex=arcball-ghost&seed=1", &["Close", "Check my view", "Hint"]),
    ];
    const AT: [(f32, f32, bool); 4] =
        [(360.0, 640.0, false), (400.0, 300.0, true), (640.0, 400.0, true), (1280.0, 720.0, false)];
    let mut all = Vec::new();
    for (card, buttons) in CARDS {
        for (w, h, embed) in AT {
            let state = if embed { format!("{card}&embed=1") } else { card.to_owned() };
            for p in problems(&state, w, h) {
                all.push(format!("{state} {w}x{h}: {p}"));
            }
            // A 400×300 embed shows the card's first rows and scrolls for its buttons.
            if h < 400.0 {
                continue;
            }
            let (texts, frames) = drawn(&state, w, h);
            // The 24 px target elsewhere is the whole app's (egui's button height), not the card's.
            let target = if w < 700.0 && !embed { 44.0 } else { 0.0 };
            for b in buttons {
                let Some(label) = texts.iter().find(|d| d.text == *b && d.visible.is_positive()) else {
                    all.push(format!("{state} {w}x{h}: no {b:?} button in sight"));
                    continue;
                };
                // The button's frame: the smallest filled rectangle around its label.
                let frame = frames
                    .iter()
                    .filter(|f| f.expand(0.5).contains_rect(label.rect))
                    .min_by(|a, b| a.area().total_cmp(&b.area()));
                match frame {
                    Some(f) if f.height() + 0.5 >= target && f.width() + 0.5 >= target => {}
                    Some(f) => all.push(format!(
                        "{state} {w}x{h}: {b:?} is {:.0}×{:.0} points, under the {target} point target",
                        f.width(),
                        f.height()
                    )),
                    None => all.push(format!("{state} {w}x{h}: no frame around {b:?}")),
                }
            }
        }
    }
    assert!(all.is_empty(), "{} card problems:\n{}", all.len(), all.join("\n"));
}

/// One frame of the full app (not an embed) at `w`×`h` pixels on a screen of DPR 1 after
/// pressing `keys`; returns the texts drawn with their font size in pixels, and the app.
fn full_app(
    state: &str,
    w: f32,
    h: f32,
    keys: &[egui::Key],
) -> (Vec<(Drawn, f32)>, egui::Context, rotlab::app::Layout) {
    let ctx = egui::Context::default();
    let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(state.to_owned())), Some("test".into()), Orbit::Fixed);
    let mut shapes = Vec::new();
    for i in 0..5 {
        let events = if i == 0 {
            keys.iter()
                .map(|&key| egui::Event::Key {
                    key,
                    physical_key: None,
                    pressed: true,
                    repeat: false,
                    modifiers: Default::default(),
                })
                .collect()
        } else {
            Vec::new()
        };
        // The zoom factor changes the screen's size in points.
        let ppp = ctx.zoom_factor();
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, Vec2::new(w, h) / ppp)),
            time: Some(f64::from(i) * 0.1),
            events,
            ..Default::default()
        };
        let mut out = ctx.run_ui(input, |ui| app.ui_root(ui));
        out.textures_delta.clear();
        shapes = out.shapes;
    }
    let ppp = ctx.pixels_per_point();
    let mut drawn = Vec::new();
    for s in shapes {
        let egui::Shape::Text(t) = &s.shape else { continue };
        let Some(size) = t.galley.job.sections.first().map(|sec| sec.format.font_id.size) else { continue };
        let rect = t.galley.rect.translate(t.pos.to_vec2());
        let mono = t.galley.job.sections.iter().all(|sec| sec.format.font_id.family == egui::FontFamily::Monospace);
        let text = t.galley.text().to_owned();
        if !text.trim().is_empty() {
            drawn.push((
                Drawn { text, rect, visible: rect.intersect(s.clip_rect), mono, clip: s.clip_rect },
                size * ppp,
            ));
        }
    }
    let layout = app.layout().clone();
    (drawn, ctx, layout)
}

#[test]
fn large_type_on_a_1080p_projector_is_legible_and_the_top_bar_stays_one_row() {
    for name in rotlab::scenes::names() {
        let state = format!("scene={name}");
        let (plain, _, _) = full_app(&state, 1920.0, 1080.0, &[]);
        let (large, ctx, layout) = full_app(&state, 1920.0, 1080.0, &[egui::Key::F2]);
        assert!(ctx.zoom_factor() > 2.0, "F2 did not turn large type on");
        for (drawn, label) in [(&plain, "plain"), (&large, "F2")] {
            // The top bar: every text of its row (the "rotlab" name's row) on that one row.
            let (bar, _) = drawn.iter().find(|(d, _)| d.text == "rotlab").expect("the top bar");
            let row = bar.rect.y_range();
            let in_bar: Vec<&Drawn> = drawn
                .iter()
                .map(|(d, _)| d)
                .filter(|d| d.rect.top() < row.max + 4.0 && d.visible.is_positive())
                .collect();
            for d in &in_bar {
                assert!(
                    d.rect.center().y < row.max + 2.0,
                    "{name} ({label}): the top bar wraps: {:?} on a second row",
                    d.text
                );
            }
        }
        // The caption (the long text in the panel at the foot of the screen) and the
        // monospace readouts at least 28 pixels with F2.
        let screen_h = 1080.0 / ctx.pixels_per_point();
        let caption = large
            .iter()
            .filter(|(d, _)| d.visible.is_positive() && d.rect.top() > screen_h * 0.6 && d.text.len() > 60)
            .max_by(|a, b| a.0.rect.area().total_cmp(&b.0.rect.area()));
        let (caption, px) = caption.unwrap_or_else(|| panic!("{name}: no caption at the foot of the screen with F2"));
        assert!(*px >= 28.0, "{name}: the caption {:?} is {px} px with F2", caption.text);
        for (d, px) in large.iter().filter(|(d, _)| d.mono && d.visible.is_positive()) {
            assert!(*px >= 28.0, "{name}: the readout {:?} is {px} px with F2", d.text);
        }
        // The scene (views and plots) keeps the largest part of the screen: more than the side
        // panel beside it.
        let (scene, side) = (layout.scene, layout.side_panel.expect("the side panel"));
        assert!(
            scene.area() > side.area(),
            "{name}: with F2 the scene ({scene:?}) is smaller than the panel ({side:?})"
        );
    }
}

/// On a 1080p screen without large type the caption reads from the back of a room: at least
/// 20 pixels, in every scene.
#[test]
fn the_caption_on_a_1080p_screen_is_at_least_20_px_without_large_type() {
    for name in rotlab::scenes::names() {
        let (drawn, ctx, _) = full_app(&format!("scene={name}"), 1920.0, 1080.0, &[]);
        assert!((ctx.zoom_factor() - 1.0).abs() < 1e-6, "{name}: large type is on without F2");
        let caption = drawn
            .iter()
            .filter(|(d, _)| d.visible.is_positive() && d.rect.top() > 1080.0 * 0.6 && d.text.len() > 60)
            .max_by(|a, b| a.0.rect.area().total_cmp(&b.0.rect.area()));
        let (caption, px) = caption.unwrap_or_else(|| panic!("{name}: no caption at the foot of the screen"));
        assert!(*px >= 20.0, "{name}: the caption {:?} is {px} px at 1920×1080", caption.text);
    }
}

/// The help (F1) on a 1080p screen shows every key row whole, without scrolling.
#[test]
fn the_help_on_a_1080p_screen_shows_every_key_without_scrolling() {
    let (drawn, ctx, _) = full_app("scene=gimbal", 1920.0, 1080.0, &[egui::Key::F1]);
    let window = ctx.memory(|m| m.area_rect(egui::Id::unique(rotlab::app::HELP_WINDOW_ID)));
    let window = window.expect("F1 opened the help");
    for (key, what) in rotlab::app::HELP_KEYS {
        for text in [*key, *what] {
            let shown = drawn.iter().find(|(d, _)| d.text == text);
            let Some((d, px)) = shown else { panic!("the help does not show {text:?} ({window:?})") };
            assert!(
                d.visible.is_positive() && d.visible.height() + 0.5 >= d.rect.height(),
                "the help's {text:?} is cut ({:?} of {:?}) in a {:.0}×{:.0} window",
                d.visible,
                d.rect,
                window.width(),
                window.height()
            );
            assert!(*px >= 18.0, "the help's {text:?} is {px} px");
        }
    }
    eprintln!("help at 1920×1080: {:.0}×{:.0} px", window.width(), window.height());
}

/// Texts cut at the right at `w` points wide: past the screen's edge or past their clip's
/// right side (the panel's scroll area, the card under the views). A text field's own contents
/// (clipped to the one-line field) scroll inside it and are left alone. Laid out `h` points
/// tall: a tall layout draws every row of the panel at once.
fn cut_at_the_right(state: &str, w: f32, h: f32) -> Vec<String> {
    let (drawn, _, _) = full_app(state, w, h, &[]);
    drawn
        .iter()
        .map(|(d, _)| d)
        .filter(|d| d.visible.height() > 0.0 && d.clip.height() > 60.0)
        .filter(|d| d.rect.right() > w.min(d.clip.right()) + 0.5)
        .map(|d| format!("{:?} runs {:.0} points past the right edge", d.text, d.rect.right() - w.min(d.clip.right())))
        .collect()
}

/// On a 360-point phone nothing is cut at the right edge: every scene's panel and the card
/// under its views, and an open compute card. Laid out both at the phone's height and tall
/// enough that every row of the panel is drawn at once.
#[test]
fn nothing_is_cut_at_the_right_edge_of_a_360_px_phone() {
    let mut all = Vec::new();
    let mut states: Vec<String> = rotlab::scenes::names().map(|n| format!("scene={n}")).collect();
    states.push("scene=quaternion&ex=quat-product&seed=3".to_owned());
    states.push("scene=representations&ex=rep-matrix-axis-angle&seed=4".to_owned());
    for state in &states {
        for h in [640.0, 6000.0] {
            for p in cut_at_the_right(state, 360.0, h) {
                all.push(format!("{state} 360x{h}: {p}"));
            }
        }
    }
    // The compute card with both hints and the solution shown: its longest lines.
    for (state, buttons) in [
        ("scene=quaternion&ex=quat-product&seed=3", ["Hint", "Another hint", "Show the solution"]),
        ("scene=representations&ex=rep-matrix-axis-angle&seed=4", ["Hint", "Another hint", "Show the solution"]),
    ] {
        let mut rig = crate::touch::Rig::new(state, 360.0, 6000.0, rotlab::ui::viewport::Orbit::Fixed);
        for b in buttons {
            match rig.find(b).first().cloned() {
                Some(t) => rig.click(t.rect.center()),
                None => all.push(format!("{state}: no {b:?} on the card")),
            }
        }
        for t in rig.texts().iter().filter(|t| t.visible.height() > 0.0 && t.clip.height() > 60.0) {
            if t.rect.right() > 360.0f32.min(t.clip.right()) + 0.5 {
                all.push(format!("{state} with hints and solution: {:?} is cut at the right", t.text));
            }
        }
    }
    assert!(all.is_empty(), "{} texts cut at the right:\n{}", all.len(), all.join("\n"));
}

#[test]
fn the_page_is_told_where_each_view_is() {
    // `data-rotlab-layout`: the views' rectangles in view order, and the panel, in CSS pixels.
    let ctx = egui::Context::default();
    let start = "scene=slerp&embed=1&controls=min";
    let mut app = RotlabApp::with_host(&ctx, Box::new(StaticHost(start.to_owned())), Some("test".into()), Orbit::Fixed);
    for i in 0..3 {
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, Vec2::new(640.0, 400.0))),
            time: Some(f64::from(i) * 0.1),
            ..Default::default()
        };
        ctx.run_ui(input, |ui| app.ui_root(ui)).textures_delta.clear();
    }
    let layout = app.layout();
    let json: serde_json::Value = serde_json::from_str(&layout.to_json(1.0)).expect("layout JSON");
    let views = json["views"].as_array().expect("views");
    assert_eq!(views.len(), 2, "slerp shows S³ beside the gimbal: {json}");
    let panel = &json["panel"];
    let [px, py, pw, ph] = [0, 1, 2, 3].map(|i| panel[i].as_f64().expect("the embed's strip of controls"));
    for v in views {
        let [x, y, w, h] = [0, 1, 2, 3].map(|i| v[i].as_f64().expect("a number"));
        assert!(w > 100.0 && h > 100.0, "{v}");
        assert!(x >= 0.0 && x + w <= 640.0 + 0.1 && y >= 0.0, "{v} is off the canvas");
        assert!(y + h <= py + 0.1, "view {v} runs into the controls {panel}");
    }
    assert!(px >= 0.0 && pw > 600.0 && py + ph <= 400.1, "{panel}");
    // Large type doubles every CSS size.
    let twice: serde_json::Value = serde_json::from_str(&layout.to_json(2.0)).expect("layout JSON");
    assert_eq!(twice["views"][0][2].as_f64().map(|w| w / 2.0), views[0][2].as_f64());
}
