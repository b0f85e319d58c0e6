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

#[test]
fn export_matches_rotlab_render() {
    let state = "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10";
    let Some(gpu) = crate::common::or_skip(HeadlessGpu::new()) else { return };
    let renderer = egui_wgpu::Renderer::new(&gpu.device, TARGET_FORMAT, Default::default());
    let rs = egui_wgpu::RenderState {
        adapter: gpu.adapter.clone(),
        available_adapters: vec![gpu.adapter.clone()],
        instance: gpu.instance.clone(),
        device: gpu.device.clone(),
        queue: gpu.queue.clone(),
        target_format: TARGET_FORMAT,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    };
    let saved = Arc::new(Mutex::new(Vec::new()));
    let ctx = egui::Context::default();
    ctx.set_theme(egui::Theme::Light);
    let backend = format!("{:?}", gpu.adapter.get_info().backend).to_lowercase();
    let mut app =
        RotlabApp::with_host(&ctx, Box::new(Capture(state.into(), saved.clone())), Some(backend), Orbit::Fixed);
    app.set_render_state(rs);
    app.request_export([400, 300], false).expect("export starts");
    for _ in 0..20 {
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        harness::run(&ctx, &mut app, Default::default());
        if !saved.lock().unwrap_or_else(|p| p.into_inner()).is_empty() {
            break;
        }
    }
    let saved = saved.lock().unwrap_or_else(|p| p.into_inner());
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
