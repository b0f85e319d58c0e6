//! The floor app: what any eframe + wgpu page costs before it shows anything of its own.
//! It keeps rotlab's start-up contract for `tests/bench/bench.mjs first-frame-pair`: after its
//! first painted frame, `performance.mark("rotlab:first-frame")` and `body.dataset.appReady`.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::prelude::*;

struct Floor {
    value: f32,
    frames: u32,
}

impl eframe::App for Floor {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default_margins().show(ui, |ui| {
            ui.label("floor");
            ui.add(egui::Slider::new(&mut self.value, 0.0..=1.0));
        });
        // As rotlab does: the second frame's layout comes after the first one's paint.
        self.frames += 1;
        if self.frames == 1 {
            ui.ctx().request_repaint();
        } else if self.frames == 2
            && let Some(window) = web_sys::window()
        {
            if let Some(p) = window.performance() {
                let _ = p.mark("rotlab:first-frame");
            }
            if let Some(body) = window.document().and_then(|d| d.body()) {
                let _ = body.dataset().set("appReady", "webgpu");
            }
        }
    }
}

#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let runner = eframe::WebRunner::new();
    let result = runner
        .start(canvas, eframe::WebOptions::default(), Box::new(|_cc| Ok(Box::new(Floor { value: 0.5, frames: 0 }))))
        .await;
    // The page keeps its one runner for its lifetime.
    std::mem::forget(runner);
    result
}
