//! The browser entry point (wasm). `web/loader.js` calls [`start`] with the page's canvas.
//!
//! Page contract (tests rely on it): after the first rendered frame `body.dataset.appReady`
//! is `webgpu` or `webgl2` and `performance.mark("rotlab:first-frame")` is set;
//! `body.dataset.rotlabState` and `location.hash` always hold the current state; a
//! `hashchange` or a `rotlab:set` message from the parent applies a new state;
//! `body.dataset.rotlabLayout` holds the views' rectangles (JSON, CSS pixels; spec "Many embeds on
//! one page"); `body.dataset.frames` counts frames laid out (idle benchmarks); a panic sets
//! `body.dataset.appPanic` and shows a message in `#rotlab-status`; a failed [`start`] sets
//! `body.dataset.startError` (what failed) before it rejects.
//!
//! Start-up marks before that one, for `tests/bench/ffprobe.mjs` (after the loader's own, see
//! `web/loader.js`): `rotlab:start` ([`start`] called), `rotlab:gpu` (adapter and device ready,
//! the app not yet made), `rotlab:app` (app made), `rotlab:frame-1` (first frame laid out, not
//! yet painted).

use crate::app::{Host, RotlabApp};
use crate::render::RenderError;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

thread_local! {
    // The runner must outlive `start`; the page has exactly one app.
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
}

/// Starts the app on `canvas`. Rejects with a readable message when neither WebGPU nor
/// WebGL2 can be used.
// `webgpu_adapter`: what the loader's adapter request found (`false`: none, or no
// `navigator.gpu`; nothing: it timed out). See `wgpu_setup`.
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement, webgpu_adapter: Option<bool>) -> Result<(), JsValue> {
    mark("rotlab:start");
    install_panic_hook();
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let runner = eframe::WebRunner::new();
    let host = WebHost::new();
    let mut options = eframe::WebOptions::default();
    options.wgpu_options.wgpu_setup = wgpu_setup(webgpu_adapter);
    let result = runner
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                mark("rotlab:gpu");
                let app = RotlabApp::new(cc, Box::new(host));
                mark("rotlab:app");
                Ok(Box::new(app))
            }),
        )
        .await;
    RUNNER.with(|r| *r.borrow_mut() = Some(runner));
    result.map_err(|e| {
        let detail = e.as_string().unwrap_or_else(|| format!("{e:?}"));
        // What failed, for web/loader.js's switch to WebGL2 (structured: not parsed from prose).
        if let Some(body) = body() {
            let _ = body.dataset().set("startError", &detail);
        }
        JsValue::from_str(&format!("rotlab needs WebGPU or WebGL2, and this browser offered neither ({detail})."))
    })
}

/// egui-wgpu's default setup. Its instance comes from `new_instance_with_webgpu_detection`: a
/// `requestAdapter()` only to find out whether WebGPU works, before it falls back to WebGL2.
/// When `web/loader.js` has already found no adapter (it then picked a bundle with WebGL2),
/// WebGPU is left out of the instance, so that probe is not made again before the first frame.
/// With an adapter (or when the loader's request timed out) the default stays: skipping the
/// probe there too would take making the adapter and device here instead of in egui-wgpu,
/// ~0.7 KB of gzip on the WebGPU bundle for one round trip.
fn wgpu_setup(webgpu_adapter: Option<bool>) -> egui_wgpu::WgpuSetup {
    let mut create_new = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    // Only where WebGL2 is built in: without it there would be no backend left.
    if webgpu_adapter == Some(false) && cfg!(feature = "webgl") {
        create_new.instance_descriptor.backends.remove(wgpu::Backends::BROWSER_WEBGPU);
    }
    create_new.into()
}

/// `performance.mark(name)`.
fn mark(name: &str) {
    if let Some(perf) = web_sys::window().and_then(|w| w.performance()) {
        let _ = perf.mark(name);
    }
}

fn body() -> Option<web_sys::HtmlElement> {
    web_sys::window()?.document()?.body()
}

/// Shows `text` as an error in `#rotlab-status` (the page's message area).
fn show_status_error(text: &str) {
    if let Some(el) = web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id("rotlab-status")) {
        el.set_text_content(Some(text));
        let _ = el.set_attribute("data-kind", "error");
        let _ = el.remove_attribute("hidden");
    }
}

fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string();
        web_sys::console::error_1(&JsValue::from_str(&msg));
        if let Some(body) = body() {
            let _ = body.dataset().set("appPanic", &msg);
        }
        if let Some(el) =
            web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id("rotlab-status"))
        {
            el.set_text_content(Some(&format!("rotlab stopped with an error: {msg}. Reload the page to try again.")));
            let _ = el.set_attribute("data-kind", "error");
            let _ = el.remove_attribute("hidden");
        }
    }));
}

/// Incoming state changes (hash edits, parent messages), shared with the JS listeners.
/// localStorage key of the student's exercise progress.
const PROGRESS_KEY: &str = "rotlab-progress";
/// localStorage: the deck editor's draft (a deck file's text), kept after every edit.
const DECK_DRAFT_KEY: &str = "rotlab-deck-draft";

#[derive(Default)]
struct Inbox {
    pending: Option<String>,
    /// An answer from the parent page (`rotlab:answer`) for the open exercise.
    answer: Option<String>,
    ctx: Option<egui::Context>,
    force_publish: bool,
    /// The loader asked for a poster (`rotlab:capture`).
    poster_request: bool,
    /// A parent page's `rotlab:goto` step.
    goto: Option<String>,
}

struct WebHost {
    inbox: Rc<RefCell<Inbox>>,
    /// What was last published: the address, the view's state and the deck step (each frame
    /// compares against it, so it is kept as it was given rather than formatted anew).
    published: (String, String, Option<String>),
    /// The address bar's hash as the app last left it (written by it, or applied from it). A
    /// different hash is the user's (an edit, or Back/Forward) that the app has not applied yet.
    seen: String,
    in_iframe: bool,
    /// The `data-rotlab-layout` last written (written again only when it changes).
    layout: String,
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

fn location_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .map(|h| h.trim_start_matches('#').to_owned())
        .unwrap_or_default()
}

impl WebHost {
    fn new() -> Self {
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let mut listeners = Vec::new();
        let window = web_sys::window();
        let in_iframe = window.as_ref().is_some_and(|w| w.parent().ok().flatten().is_some_and(|p| p != *w));
        if let Some(w) = &window {
            // The page's simple signals, one listener: an edited hash (or Back/Forward); the
            // loader's `rotlab:visibility` when the embed comes back into view (out of sight it
            // draws no frames, see `is_offscreen`, so it needs a repaint); web/figure.js's
            // `rotlab:capture`, a poster of this view before it may release the embed.
            let ib = inbox.clone();
            let on_signal = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
                let mut ib = ib.borrow_mut();
                match e.type_().as_str() {
                    "hashchange" => ib.pending = Some(location_hash()),
                    "rotlab:capture" => ib.poster_request = true,
                    _ => {}
                }
                if let Some(ctx) = &ib.ctx {
                    ctx.request_repaint();
                }
            });
            // web/deck.js's `rotlab:deck`: a deck link it was asked for has been read.
            for signal in ["hashchange", "rotlab:visibility", "rotlab:capture", "rotlab:deck"] {
                let _ = w.add_event_listener_with_callback(signal, on_signal.as_ref().unchecked_ref());
            }
            listeners.push(on_signal);

            let ib = inbox.clone();
            let on_message = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
                let Some(e) = e.dyn_ref::<web_sys::MessageEvent>() else { return };
                let data = e.data();
                // Only {"type": "rotlab:set", "state": "…"}, {"type": "rotlab:answer", "answer":
                // "…"} and {"type": "rotlab:goto", "step": "ID" | K} are ours; anything else is
                // ignored.
                let field = |k: &str| js_sys::Reflect::get(&data, &JsValue::from_str(k)).ok();
                let get = |k: &str| field(k).and_then(|v| v.as_string());
                let mut ib = ib.borrow_mut();
                if get("type").as_deref() == Some("rotlab:goto") {
                    // `"step": "ID"` or a 1-based index.
                    let step = field("step");
                    match step.as_ref().and_then(|v| v.as_string().or_else(|| v.as_f64().map(|n| n.to_string()))) {
                        Some(s) => ib.goto = Some(s),
                        None => return,
                    }
                    if let Some(ctx) = &ib.ctx {
                        ctx.request_repaint();
                    }
                    return;
                }
                match (get("type").as_deref(), get("state"), get("answer")) {
                    (Some("rotlab:set"), Some(state), _) => {
                        ib.pending = Some(state);
                        // Answer every `rotlab:set`, even one that changes nothing.
                        ib.force_publish = true;
                    }
                    (Some("rotlab:answer"), _, Some(answer)) => ib.answer = Some(answer),
                    _ => return,
                }
                if let Some(ctx) = &ib.ctx {
                    ctx.request_repaint();
                }
            });
            let _ = w.add_event_listener_with_callback("message", on_message.as_ref().unchecked_ref());
            listeners.push(on_message);
        }
        Self {
            inbox,
            published: Default::default(),
            seen: String::new(),
            in_iframe,
            layout: String::new(),
            _listeners: listeners,
        }
    }
}

impl Host for WebHost {
    fn warn(&mut self, text: &str) {
        web_sys::console::warn_1(&text.into());
    }

    fn initial_state(&mut self) -> String {
        self.seen = location_hash();
        self.seen.clone()
    }

    fn attach(&mut self, ctx: &egui::Context) {
        self.inbox.borrow_mut().ctx = Some(ctx.clone());
    }

    fn take_incoming(&mut self) -> Option<String> {
        let incoming = self.inbox.borrow_mut().pending.take();
        if incoming.is_some() {
            self.seen = location_hash();
        }
        incoming
    }

    fn publish(&mut self, p: &crate::app::Published<'_>) {
        let forced = std::mem::take(&mut self.inbox.borrow_mut().force_publish);
        let hash = location_hash();
        let address = p.address;
        // A hash the user edited, or went Back or Forward to, that the app has not applied yet
        // (its `hashchange` is still queued): take it as incoming instead of writing the old
        // state over it.
        if hash != address && hash != self.seen {
            let mut ib = self.inbox.borrow_mut();
            ib.pending = Some(hash);
            if let Some(ctx) = &ib.ctx {
                ctx.request_repaint();
            }
            return;
        }
        // A hash edit that the app rewrote (unknown keys dropped, values re-printed) must be
        // written back too, so the address bar stays a true deep link.
        let (a, st, sp) = &self.published;
        let same = a == address && st == p.state && sp.as_deref() == p.step;
        if same && !forced && hash == address {
            self.seen = hash;
            return;
        }
        self.published = (address.to_owned(), p.state.to_owned(), p.step.map(str::to_owned));
        let Some(window) = web_sys::window() else { return };
        if hash != address
            && let Ok(history) = window.history()
        {
            // Neither call fires `hashchange`, so this never loops back. A navigation (scene,
            // preset, step) is a new entry that Back returns from; inside an iframe every
            // change replaces, as an entry there would hijack the course page's Back button.
            let url = format!("#{address}");
            let _ = if p.new_entry && !self.in_iframe {
                history.push_state_with_url(&JsValue::NULL, "", Some(&url))
            } else {
                history.replace_state_with_url(&JsValue::NULL, "", Some(&url))
            };
        }
        self.seen = location_hash();
        if let Some(body) = body() {
            let data = body.dataset();
            let _ = data.set("rotlabState", p.state);
            let _ = match p.step {
                Some(step) => data.set("rotlabStep", step),
                None => {
                    data.delete("rotlabStep");
                    Ok(())
                }
            };
        }
        if self.in_iframe
            && let Ok(Some(parent)) = window.parent()
        {
            let msg = js_sys::Object::new();
            let _ = js_sys::Reflect::set(&msg, &"type".into(), &"rotlab:state".into());
            let _ = js_sys::Reflect::set(&msg, &"state".into(), &p.state.into());
            if let Some(step) = p.step {
                let _ = js_sys::Reflect::set(&msg, &"step".into(), &step.into());
            }
            let _ = parent.post_message(&msg, "*");
        }
    }

    /// web/deck.js reads it (the browser inflates, fetches and parses); this walks its answer.
    fn read_deck(&mut self, link: &str) -> crate::app::DeckFetch {
        use crate::app::DeckFetch;
        use crate::spec::deck::DeckError;
        let answer = match page_deck(link) {
            Ok(a) => a,
            Err(e) => return DeckFetch::Ready(Err(DeckError::Page(format!("the page's deck reader failed: {e:?}")))),
        };
        let field = |k: &str| js_sys::Reflect::get(&answer, &JsValue::from_str(k)).ok().filter(|v| !v.is_undefined());
        if let Some(error) = field("error") {
            return DeckFetch::Ready(Err(DeckError::Page(error.as_string().unwrap_or_default())));
        }
        match field("deck") {
            Some(deck) => DeckFetch::Ready(Ok(json_from_js(&deck, 0))),
            None => DeckFetch::Pending,
        }
    }

    fn parse_json(&self, text: &str) -> Option<crate::spec::json::Json> {
        js_sys::JSON::parse(text).ok().map(|v| json_from_js(&v, 0))
    }

    /// web/deck.js deflates it (CompressionStream): the wasm carries no deflate of its own.
    fn deck_link(&mut self, json: &str) -> Option<String> {
        page_deck_link(json).ok()?.as_string()
    }

    fn load_deck_draft(&mut self) -> Option<crate::spec::json::Json> {
        let text = web_sys::window()?.local_storage().ok()??.get_item(DECK_DRAFT_KEY).ok()??;
        self.parse_json(&text)
    }

    fn save_deck_draft(&mut self, json: &str) {
        // Private browsing or a full quota: the draft lives as long as the page.
        if let Some(Ok(Some(store))) = web_sys::window().map(|w| w.local_storage()) {
            let _ = store.set_item(DECK_DRAFT_KEY, json);
        }
    }

    fn can_pick_file(&self) -> bool {
        true
    }

    fn pick_file(&mut self) {
        if let Err(e) = page_pick_deck() {
            web_sys::console::warn_1(&format!("rotlab: no file picker: {e:?}").into());
        }
    }

    fn take_picked_file(&mut self) -> Option<(String, String)> {
        let file = page_take_deck_file().ok()?;
        let field = |k: &str| js_sys::Reflect::get(&file, &JsValue::from_str(k)).ok()?.as_string();
        Some((field("name")?, field("text")?))
    }

    fn save_file(&mut self, name: &str, bytes: &[u8]) -> Result<String, RenderError> {
        page_download(name, bytes)
            .map_err(|e| RenderError::io(format_args!("download {name}"), std::io::Error::other(format!("{e:?}"))))?;
        Ok(format!("{name} (downloaded)"))
    }

    fn take_goto(&mut self) -> Option<String> {
        self.inbox.borrow_mut().goto.take()
    }

    fn take_answer(&mut self) -> Option<String> {
        self.inbox.borrow_mut().answer.take()
    }

    fn report_exercise(&mut self, json: &str) {
        let Some(window) = web_sys::window() else { return };
        if let Ok(msg) = js_sys::JSON::parse(json) {
            // The page keeps the last report too (`data-rotlab-exercise`), for tests and for
            // pages that show rotlab without an iframe.
            if let Some(body) = body() {
                let _ = body.dataset().set("rotlabExercise", json);
            }
            if self.in_iframe
                && let Ok(Some(parent)) = window.parent()
            {
                let _ = parent.post_message(&msg, "*");
            }
        }
    }

    /// The browser parses it (the wasm carries no JSON reader).
    fn load_progress(&mut self) -> Option<crate::spec::json::Json> {
        let text = web_sys::window()?.local_storage().ok()??.get_item(PROGRESS_KEY).ok()??;
        js_sys::JSON::parse(&text).ok().map(|v| json_from_js(&v, 0))
    }

    fn save_progress(&mut self, json: &str) {
        if let Some(body) = body() {
            let _ = body.dataset().set("rotlabProgress", json);
        }
        // Private browsing or a full quota: progress stays for this visit only.
        if let Some(Ok(Some(store))) = web_sys::window().map(|w| w.local_storage()) {
            let _ = store.set_item(PROGRESS_KEY, json);
        }
    }

    fn toggle_fullscreen(&mut self, _ctx: &egui::Context) {
        // The whole page (canvas and live region); an iframe needs `allow="fullscreen"`, which
        // the Embed snippet has. Refusals (no user gesture, not allowed) change nothing.
        let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
        if doc.fullscreen_element().is_some() {
            doc.exit_fullscreen();
        } else if let Some(root) = doc.document_element() {
            let _ = root.request_fullscreen();
        }
    }

    fn page_url(&self) -> Option<String> {
        let href = web_sys::window()?.location().href().ok()?;
        Some(href.split('#').next().unwrap_or_default().to_owned())
    }

    fn announce(&mut self, text: &str) {
        if let Some(el) = web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id("rotlab-live"))
        {
            el.set_text_content(Some(text));
        }
    }

    fn watch_device(&mut self, device: &wgpu::Device) {
        device.set_device_lost_callback(|reason, message| {
            if reason == wgpu::DeviceLostReason::Destroyed {
                return; // The page is going away.
            }
            if let Some(body) = body() {
                let _ = body.dataset().set("gpuLost", &message);
            }
            show_status_error(&format!(
                "The graphics device was lost ({message}). Reload the page to continue; the address keeps your view."
            ));
        });
    }

    /// The page encodes the PNG and downloads it (web/figure.js, `rotlabImage`).
    fn save_png(&mut self, name: &str, width: u32, height: u32, rgba: &[u8]) -> Result<String, RenderError> {
        page_image("png", name, width, height, rgba)
            .map_err(|e| RenderError::io(format_args!("download {name}"), std::io::Error::other(format!("{e:?}"))))?;
        Ok(format!("{name} (downloaded)"))
    }

    fn take_poster_request(&mut self) -> bool {
        std::mem::take(&mut self.inbox.borrow_mut().poster_request)
    }

    /// Hands the poster to web/figure.js, which encodes and keeps it.
    fn poster(&mut self, w: u32, h: u32, rgba: &[u8]) {
        if let Err(e) = page_image("poster", "", w, h, rgba) {
            web_sys::console::warn_1(&format!("rotlab: no poster: {e:?}").into());
        }
    }

    fn load_extra(&mut self) -> Option<String> {
        session_storage()?.get_item(&extra_key()?).ok().flatten()
    }

    fn save_extra(&mut self, json: &str) {
        if let (Some(storage), Some(key)) = (session_storage(), extra_key()) {
            let _ = storage.set_item(&key, json);
        }
    }

    fn publish_layout(&mut self, json: &str) {
        if json != self.layout
            && let Some(body) = body()
        {
            let _ = body.dataset().set("rotlabLayout", json);
            json.clone_into(&mut self.layout);
        }
    }

    fn is_offscreen(&self) -> bool {
        body().is_some_and(|b| b.dataset().get("offscreen").as_deref() == Some("1"))
    }

    fn frame_done(&mut self, n: u64) {
        if n == 1 {
            mark("rotlab:frame-1");
        }
        if let Some(body) = body() {
            let _ = body.dataset().set("frames", &n.to_string());
        }
    }

    fn first_frame(&mut self, backend: &str) {
        if let Some(body) = body() {
            let _ = body.dataset().set("appReady", backend);
        }
        mark("rotlab:first-frame");
        if let Some(el) =
            web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id("rotlab-status"))
            && el.get_attribute("data-kind").as_deref() != Some("error")
        {
            let _ = el.set_attribute("hidden", "");
        }
    }
}

#[wasm_bindgen]
extern "C" {
    /// web/figure.js's `window.rotlabImage`: the browser encodes `rgba` (`w`×`h` sRGB RGBA8,
    /// read at once) and, for `"png"`, downloads it as `name`; for `"poster"` keeps it as this
    /// figure's poster. One import for both keeps canvas and download glue out of the wasm.
    #[wasm_bindgen(js_namespace = window, js_name = rotlabImage, catch)]
    fn page_image(purpose: &str, name: &str, w: u32, h: u32, rgba: &[u8]) -> Result<(), JsValue>;

    /// web/deck.js's `window.rotlabDeck`: `{deck}` (the parsed JSON), `{error}` (a sentence),
    /// or `{}` while it is still being read (then it fires `rotlab:deck` on the window).
    #[wasm_bindgen(js_namespace = window, js_name = rotlabDeck, catch)]
    fn page_deck(link: &str) -> Result<JsValue, JsValue>;

    /// web/deck.js: the `deck=` value of a deck's JSON, or null while the browser deflates it
    /// (then it fires `rotlab:deck`).
    #[wasm_bindgen(js_namespace = window, js_name = rotlabDeckLink, catch)]
    fn page_deck_link(json: &str) -> Result<JsValue, JsValue>;

    /// web/deck.js: the browser's file picker for a deck file (its text arrives later).
    #[wasm_bindgen(js_namespace = window, js_name = rotlabPickDeck, catch)]
    fn page_pick_deck() -> Result<(), JsValue>;

    /// web/deck.js: a deck file picked or dropped since the last ask, `{name, text}`, or null.
    #[wasm_bindgen(js_namespace = window, js_name = rotlabTakeDeckFile, catch)]
    fn page_take_deck_file() -> Result<JsValue, JsValue>;

    /// web/deck.js: downloads `bytes` as a file `name`.
    #[wasm_bindgen(js_namespace = window, js_name = rotlabDownload, catch)]
    fn page_download(name: &str, bytes: &[u8]) -> Result<(), JsValue>;
}

/// `JSON.parse`'s result as a [`Json`](crate::spec::json::Json) tree, `depth` levels down.
fn json_from_js(v: &JsValue, depth: usize) -> crate::spec::json::Json {
    use crate::spec::json::{Json, MAX_DEPTH};
    if depth > MAX_DEPTH {
        return Json::Null;
    }
    if let Some(s) = v.as_string() {
        Json::Text(s)
    } else if let Some(n) = v.as_f64() {
        Json::Number(n)
    } else if let Some(b) = v.as_bool() {
        Json::Bool(b)
    } else if js_sys::Array::is_array(v) {
        Json::List(js_sys::Array::from(v).iter().map(|x| json_from_js(&x, depth + 1)).collect())
    } else if v.is_object() {
        let entries = js_sys::Object::entries(v.unchecked_ref());
        let field = |e: JsValue| {
            let pair = js_sys::Array::from(&e);
            (pair.get(0).as_string().unwrap_or_default(), json_from_js(&pair.get(1), depth + 1))
        };
        Json::Object(entries.iter().map(field).collect())
    } else {
        Json::Null
    }
}

fn session_storage() -> Option<web_sys::Storage> {
    web_sys::window()?.session_storage().ok().flatten()
}

/// Where this figure's extra state is kept: the key web/figure.js gives the frame
/// (`data-rotlab-figure`, the same over a reload of the frame), plus `:extra`.
fn extra_key() -> Option<String> {
    body()?.dataset().get("rotlabFigure").map(|k| format!("{k}:extra"))
}
