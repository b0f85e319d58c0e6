//! Export PNG from inside the app has the same pixels as `rotlab render` for the same state
//! and size (both go through `ui::offscreen::OffscreenRenderer`).

use rotlab::app::harness;
use rotlab::app::{Host, RotlabApp};
use rotlab::render::RenderError;
use rotlab::render::offscreen::HeadlessGpu;
use rotlab::ui::offscreen::TARGET_FORMAT;
use rotlab::ui::viewport::Orbit;
use std::sync::{Arc, Mutex};

/// Files the app saved: (name, bytes).
type Saved = Arc<Mutex<Vec<(String, Vec<u8>)>>>;

/// A host that keeps what the app saves.
struct Capture(String, Saved);

impl Host for Capture {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
    fn save_file(&mut self, name: &str, bytes: &[u8]) -> Result<String, RenderError> {
        self.1.lock().unwrap_or_else(|p| p.into_inner()).push((name.to_owned(), bytes.to_vec()));
        Ok(name.to_owned())
    }
}

/// eframe's render state over the headless GPU: what the app's own GPU is in a window.
fn render_state(gpu: &HeadlessGpu) -> egui_wgpu::RenderState {
    let renderer = egui_wgpu::Renderer::new(&gpu.device, TARGET_FORMAT, Default::default());
    egui_wgpu::RenderState {
        adapter: gpu.adapter.clone(),
        available_adapters: vec![gpu.adapter.clone()],
        instance: gpu.instance.clone(),
        device: gpu.device.clone(),
        queue: gpu.queue.clone(),
        target_format: TARGET_FORMAT,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    }
}

/// Draws `frame` (the GPU polled between frames) until the app has handed something to the
/// host's list `got` (a read-back takes a few frames), at most 20 frames; returns the list.
fn until_handed<'a, T>(
    gpu: &HeadlessGpu,
    got: &'a Arc<Mutex<Vec<T>>>,
    mut frame: impl FnMut(),
) -> std::sync::MutexGuard<'a, Vec<T>> {
    for _ in 0..20 {
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        frame();
        if !got.lock().unwrap_or_else(|p| p.into_inner()).is_empty() {
            break;
        }
    }
    got.lock().unwrap_or_else(|p| p.into_inner())
}

#[test]
fn export_matches_rotlab_render() {
    let state = "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10";
    let Some(gpu) = crate::common::or_skip(HeadlessGpu::new()) else { return };
    let rs = render_state(&gpu);
    let saved = Arc::new(Mutex::new(Vec::new()));
    let ctx = egui::Context::default();
    ctx.set_theme(egui::Theme::Light);
    let backend = format!("{:?}", gpu.adapter.get_info().backend).to_lowercase();
    let mut app =
        RotlabApp::with_host(&ctx, Box::new(Capture(state.into(), saved.clone())), Some(backend), Orbit::Fixed);
    app.set_render_state(rs);
    app.request_export([400, 300], 1.0, false).expect("export starts");
    let saved = until_handed(&gpu, &saved, || {
        harness::run(&ctx, &mut app, Default::default());
    });
    let (name, png) = saved.first().expect("the export was saved");
    assert_eq!(name, "rotlab-gimbal-400x300.png");
    let path = std::env::temp_dir().join("rotlab-export-test.png");
    std::fs::write(&path, png).expect("write");
    let (w, h, exported) = rotlab::render::offscreen::read_png(&path).expect("a valid PNG");
    assert_eq!((w, h), (400, 300));
    let rendered = crate::common::render(&format!("{state}&embed=1"), 400, 300, false);
    let d = crate::common::diff(&exported, &rendered);
    assert_eq!(d.differing, 0, "export and `rotlab render` differ in {} pixels", d.differing);
}

/// Posters the app handed over: (width, height, rgba).
type Posters = Arc<Mutex<Vec<(u32, u32, Vec<u8>)>>>;

/// A page that asks for one poster and keeps it.
struct PosterPage(String, Posters, bool);

impl Host for PosterPage {
    fn initial_state(&mut self) -> String {
        std::mem::take(&mut self.0)
    }
    fn take_poster_request(&mut self) -> bool {
        std::mem::take(&mut self.2)
    }
    fn poster(&mut self, width: u32, height: u32, rgba: &[u8]) {
        self.1.lock().unwrap_or_else(|p| p.into_inner()).push((width, height, rgba.to_vec()));
    }
}

/// The poster a released embed shows is its view as `rotlab posters` draws it at the canvas's
/// size and scale (here a 400×300 embed on a 2× screen: 800×600 pixels): with the live embed's
/// step bar and "open in rotlab", which an exported image (`rotlab render`) leaves out.
#[test]
fn a_poster_is_the_embed_view_at_the_canvas_size_and_scale() {
    let state = "scene=slerp&t=0.5&embed=1";
    let Some(gpu) = crate::common::or_skip(HeadlessGpu::new()) else { return };
    let posters: Posters = Arc::new(Mutex::new(Vec::new()));
    let backend = format!("{:?}", gpu.adapter.get_info().backend).to_lowercase();
    let host = PosterPage(state.into(), posters.clone(), true);
    let mut h = harness::Harness::with_host(Box::new(host), Some(&backend), Orbit::Fixed).sized(400.0, 300.0);
    h.pixels_per_point = 2.0;
    h.ctx.set_theme(egui::Theme::Light);
    h.app.set_render_state(render_state(&gpu));
    let posters = until_handed(&gpu, &posters, || {
        h.frame();
    });
    assert_eq!(posters.len(), 1, "one poster asked for, {} handed over", posters.len());
    let (w, h, rgba) = &posters[0];
    assert_eq!((*w, *h), (800, 600));
    let opts = rotlab::headless::RenderOptions { width: 800, height: 600, pixels_per_point: 2.0, dark: false };
    let rendered =
        rotlab::headless::HeadlessRenderer::new().expect("a GPU").render_poster(state, opts).expect("render");
    let d = crate::common::diff(rgba, &rendered);
    assert_eq!(d.differing, 0, "the page's poster and `rotlab posters`' at 2x differ in {} pixels", d.differing);
    let exported = rotlab::headless::HeadlessRenderer::new().expect("a GPU").render(state, opts).expect("render");
    assert!(crate::common::diff(rgba, &exported).differing > 0, "the poster lacks the embed's live chrome");
}

/// Where the text `label` was drawn in `out` (its galley's rect), if it was.
fn text_at(out: &egui::FullOutput, label: &str) -> Option<egui::Pos2> {
    out.shapes.iter().find_map(|s| match &s.shape {
        egui::Shape::Text(t) if t.galley.text() == label => Some(t.galley.rect.translate(t.pos.to_vec2()).center()),
        _ => None,
    })
}

/// A click at `at`; returns the frame after it.
fn click(h: &mut harness::Harness, at: egui::Pos2) -> egui::FullOutput {
    h.click(at);
    h.frames(2)
}

/// Embed's window offers the lecturer a poster image of the view: the embed's picture at the
/// snippet's size (640×400) at 2×, saved as a PNG, the same pixels as `rotlab render`.
#[test]
fn the_embed_window_saves_a_poster_image_of_the_view() {
    let state = "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10";
    let Some(gpu) = crate::common::or_skip(HeadlessGpu::new()) else { return };
    let saved: Saved = Arc::new(Mutex::new(Vec::new()));
    let backend = format!("{:?}", gpu.adapter.get_info().backend).to_lowercase();
    let mut h =
        harness::Harness::with_host(Box::new(Capture(state.into(), saved.clone())), Some(&backend), Orbit::Fixed);
    h.ctx.set_theme(egui::Theme::Light);
    h.app.set_render_state(render_state(&gpu));
    let out = h.frames(3);
    // Where the top bar is narrow, its actions are in its Menu.
    let out = match text_at(&out, "Menu") {
        Some(menu) if text_at(&out, "Embed").is_none() => click(&mut h, menu),
        _ => out,
    };
    let embed = text_at(&out, "Embed").expect("the top bar has Embed");
    let out = click(&mut h, embed);
    let poster = text_at(&out, "Poster image").expect("the Embed window offers a poster image");
    click(&mut h, poster);
    let saved = until_handed(&gpu, &saved, || {
        h.frame();
    });
    let (name, png) = saved.first().expect("the poster image was saved");
    assert_eq!(name, "rotlab-gimbal-1280x800.png");
    let path = std::env::temp_dir().join("rotlab-snippet-poster-test.png");
    std::fs::write(&path, png).expect("write");
    let (w, h, pixels) = rotlab::render::offscreen::read_png(&path).expect("a valid PNG");
    assert_eq!((w, h), (1280, 800));
    let opts = rotlab::headless::RenderOptions { width: 1280, height: 800, pixels_per_point: 2.0, dark: false };
    let rendered = rotlab::headless::HeadlessRenderer::new()
        .expect("a GPU")
        .render(&format!("{state}&embed=1"), opts)
        .expect("render");
    let d = crate::common::diff(&pixels, &rendered);
    assert_eq!(d.differing, 0, "the poster image and `rotlab render` differ in {} pixels", d.differing);
}
