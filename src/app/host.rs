//! What the app knows of where it lives: the page, the desktop window or a headless render.

use crate::render::RenderError;
use crate::spec::deck::DeckError;
use crate::spec::json::Json;

/// What reading a deck link (`deck=` without `step=`) came to.
#[derive(Clone, Debug, PartialEq)]
pub enum DeckFetch {
    /// Still being read (the page inflates and fetches asynchronously); ask again next frame.
    Pending,
    /// The deck's JSON, or why there is none.
    Ready(Result<Json, DeckError>),
}

/// What the app publishes after every frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Published<'a> {
    /// The address bar's hash (without `#`): the view's state, or while a deck plays
    /// `deck=…&step=ID` (a reload resumes the deck there).
    pub address: &'a str,
    /// The view's state: the page's `data-rotlab-state`, `rotlab:state`'s `state`.
    pub state: &'a str,
    /// The deck step shown, while a deck plays: `data-rotlab-step`, `rotlab:state`'s `step`.
    pub step: Option<&'a str>,
    /// The change is a navigation (a scene, a preset or step) that Back should return from;
    /// otherwise (drags, slider runs) it replaces the current entry.
    pub new_entry: bool,
}

/// Where the app lives: the page, the desktop or a headless render.
pub trait Host {
    /// The state to start from (URL-hash grammar, without `#`).
    fn initial_state(&mut self) -> String;
    /// Called once with the egui context (so listeners can request repaints).
    fn attach(&mut self, _ctx: &egui::Context) {}
    /// A new state from outside (hash edit, parent message), if any arrived.
    fn take_incoming(&mut self) -> Option<String> {
        None
    }
    /// The current state, after every frame (the host skips unchanged values).
    fn publish(&mut self, _p: &Published<'_>) {}
    /// The JSON of the deck behind a `deck=` value: `1.DATA` decoded, `@URL` fetched (the page,
    /// relative to itself) or read from disk (the desktop, relative to the working directory).
    fn read_deck(&mut self, link: &str) -> DeckFetch {
        DeckFetch::Ready(read_deck_here(link))
    }
    /// Parses JSON text (a deck file opened or dropped): `None` where it is none. The page's
    /// host has the browser parse it (the wasm carries no JSON reader).
    fn parse_json(&self, text: &str) -> Option<Json> {
        #[cfg(not(target_arch = "wasm32"))]
        return Json::from_text(text);
        #[cfg(target_arch = "wasm32")]
        {
            let _ = text;
            None
        }
    }
    /// The `deck=` value of a deck's compact JSON (`1.` and base64url of its raw DEFLATE), or
    /// `None` while the host is still making it (the page has the browser's CompressionStream
    /// deflate it: ask again next frame).
    fn deck_link(&mut self, json: &str) -> Option<String> {
        #[cfg(not(target_arch = "wasm32"))]
        return Some(crate::spec::deck::link_value_of(json));
        #[cfg(target_arch = "wasm32")]
        {
            let _ = json;
            None
        }
    }
    /// The deck editor's draft as this host kept it (its JSON, parsed), if any.
    fn load_deck_draft(&mut self) -> Option<Json> {
        None
    }
    /// Keeps the deck editor's draft (a deck file's text) over a reload or a crash.
    fn save_deck_draft(&mut self, _json: &str) {}
    /// Opens the system's file picker for a deck file, where this host has one (the page,
    /// [`Host::can_pick_file`]). The file arrives later through [`Host::take_picked_file`].
    fn pick_file(&mut self) {}
    /// Whether [`Host::pick_file`] shows a picker here.
    fn can_pick_file(&self) -> bool {
        false
    }
    /// A file the picker gave: its name and text.
    fn take_picked_file(&mut self) -> Option<(String, String)> {
        None
    }
    /// A parent page's `rotlab:goto` step (an id or a 1-based index), if one arrived.
    fn take_goto(&mut self) -> Option<String> {
        None
    }
    /// A warning for whoever reads the log (the spec's "unknown keys are ignored with a console
    /// warning"). The web host writes it to the browser's console itself: its wasm build keeps
    /// only `log::error!` (Cargo.toml, `release_max_level_error`).
    fn warn(&mut self, text: &str) {
        log::warn!("{text}");
    }
    /// The layout of the frame just drawn (`Layout::to_json`), every frame: the host writes it
    /// where tests and course pages read it (the page's `data-rotlab-layout`) when it changed.
    fn publish_layout(&mut self, _json: &str) {}
    /// The student's exercise progress saved by this host (its JSON, parsed), if any.
    fn load_progress(&mut self) -> Option<Json> {
        None
    }
    /// Saves the exercise progress (the web: the browser's localStorage).
    fn save_progress(&mut self, _json: &str) {}
    /// An answer a course page sent for the open exercise (`rotlab:answer`), if one arrived.
    fn take_answer(&mut self) -> Option<String> {
        None
    }
    /// Tells a course page about an attempt (`rotlab:exercise`, the JSON object).
    fn report_exercise(&mut self, _json: &str) {}
    /// The first frame has been drawn with `backend` (`webgpu`, `webgl2`, `vulkan`, …).
    fn first_frame(&mut self, _backend: &str) {}
    /// Frame `n` (counting from 1) has been laid out; lets benchmarks count repaints.
    fn frame_done(&mut self, _n: u64) {}
    /// The address of the page without its hash (for Share and Embed), where there is one.
    fn page_url(&self) -> Option<String> {
        None
    }
    /// Mirrors the scene's key values as text for screen readers (a DOM live region on the web).
    fn announce(&mut self, _text: &str) {}
    /// True while the view is scrolled out of sight (an embed below the fold): animation pauses,
    /// and the host must request a repaint when this turns false again.
    fn is_offscreen(&self) -> bool {
        false
    }
    /// Enters or leaves full screen (the page's element on the web, the window on the desktop).
    fn toggle_fullscreen(&mut self, ctx: &egui::Context) {
        // The page's host has its own (the document's element); a picture made in the page
        // (Export PNG's offscreen app) has no screen to fill, so the wasm carries no default.
        #[cfg(not(target_arch = "wasm32"))]
        {
            let on = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
        }
        #[cfg(target_arch = "wasm32")]
        let _ = ctx;
    }
    /// True once after the page asked for a poster of this view (web: web/figure.js's
    /// `rotlab:capture`, before it may release the embed): the app renders one offscreen.
    fn take_poster_request(&mut self) -> bool {
        false
    }
    /// The poster asked for: `rgba` is `width`×`height` sRGB RGBA8, tightly packed (the
    /// canvas's size in physical pixels, at most 2×).
    fn poster(&mut self, _width: u32, _height: u32, _rgba: &[u8]) {}
    /// What this figure kept beyond its state string (JSON from [`Host::save_extra`]) before it
    /// was released or restarted, if anything.
    fn load_extra(&mut self) -> Option<String> {
        None
    }
    /// Keeps what the state string does not hold (the answer being typed), so that a released
    /// or restarted embed comes back as the student left it.
    fn save_extra(&mut self, _json: &str) {}
    /// Watches the GPU device for loss (driver reset, tab in the background too long) so the
    /// user is told instead of left with a dead canvas.
    fn watch_device(&mut self, _device: &wgpu::Device) {}
    /// Saves an exported file (the web downloads it; the desktop writes it to the working
    /// directory). Returns where it went, in words.
    fn save_file(&mut self, name: &str, _bytes: &[u8]) -> Result<String, RenderError> {
        Err(RenderError::io(format_args!("save {name}"), std::io::ErrorKind::Unsupported.into()))
    }
    /// Saves an exported image (`rgba`: `width`×`height` sRGB RGBA8, tightly packed) as PNG:
    /// by default encoded here and given to [`Host::save_file`]. The web host has the browser
    /// encode it, so the wasm carries no PNG encoder (about 25 KB gzip).
    fn save_png(&mut self, name: &str, width: u32, height: u32, rgba: &[u8]) -> Result<String, RenderError> {
        #[cfg(not(target_arch = "wasm32"))]
        return self.save_file(name, &crate::render::readback::encode_png(width, height, rgba)?);
        #[cfg(target_arch = "wasm32")]
        {
            let _ = (width, height, rgba);
            Err(RenderError::io(format_args!("save {name}"), std::io::ErrorKind::Unsupported.into()))
        }
    }
}

/// A host with a fixed start state and no outside world (headless renders, tests).
pub struct StaticHost(pub String);

impl Host for StaticHost {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
}

/// A deck read in this process: a `1.` link decoded, an `@FILE` read from disk (the page's host
/// has the browser do both instead).
#[cfg(not(target_arch = "wasm32"))]
fn read_deck_here(link: &str) -> Result<Json, DeckError> {
    use crate::spec::deck::{MAX_DECK_BYTES, json_from_link_value, json_from_text};
    let Some(path) = link.strip_prefix('@') else { return json_from_link_value(link) };
    if path.contains("://") {
        return Err(DeckError::Page(format!(
            "deck=@{path}: the desktop app reads deck files from disk (deck=@FILE); save it and give its path"
        )));
    }
    let unread = |e: std::io::Error| DeckError::Page(format!("deck=@{path}: {e}"));
    let size = std::fs::metadata(path).map_err(unread)?.len();
    if size > MAX_DECK_BYTES as u64 {
        return Err(DeckError::TooLarge(usize::try_from(size).unwrap_or(usize::MAX)));
    }
    json_from_text(&std::fs::read_to_string(path).map_err(unread)?)
}

#[cfg(target_arch = "wasm32")]
fn read_deck_here(_link: &str) -> Result<Json, DeckError> {
    Err(DeckError::Page("this host reads no decks".to_owned()))
}
