//! The floor app: what any eframe + wgpu page costs before it shows anything of its own.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::prelude::*;

struct Floor {
    value: f32,
}

impl eframe::App for Floor {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default_margins().show(ui, |ui| {
            ui.label("floor");
            ui.add(egui::Slider::new(&mut self.value, 0.0..=1.0));
        });
    }
}

#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let runner = eframe::WebRunner::new();
    let result =
        runner.start(canvas, eframe::WebOptions::default(), Box::new(|_cc| Ok(Box::new(Floor { value: 0.5 })))).await;
    // The page keeps its one runner for its lifetime.
    std::mem::forget(runner);
    result
}
