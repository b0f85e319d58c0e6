//! The desktop app (eframe on wgpu: Vulkan, Metal or DX12; lavapipe works under Xvfb).

use crate::app::{Host, RotlabApp};
use crate::render::RenderError;

/// Desktop host: the state starts from `ROTLAB_STATE` (URL-hash grammar) when set.
struct NativeHost;

impl Host for NativeHost {
    fn initial_state(&mut self) -> String {
        std::env::var("ROTLAB_STATE").unwrap_or_default()
    }

    fn watch_device(&mut self, device: &wgpu::Device) {
        device.set_device_lost_callback(|reason, message| {
            eprintln!("rotlab: the GPU device was lost ({reason:?}): {message}. Restart rotlab to continue.");
        });
    }

    fn save_file(&mut self, name: &str, bytes: &[u8]) -> Result<String, RenderError> {
        let path = std::env::current_dir().map_err(|e| RenderError::io(format_args!("save {name}"), e))?.join(name);
        std::fs::write(&path, bytes).map_err(|e| RenderError::io(format_args!("write {}", path.display()), e))?;
        Ok(path.display().to_string())
    }

    fn load_deck_draft(&mut self) -> Option<crate::spec::json::Json> {
        self.parse_json(&std::fs::read_to_string(deck_draft_path()?).ok()?)
    }

    fn save_deck_draft(&mut self, json: &str) {
        let Some(path) = deck_draft_path() else { return };
        // Written beside and renamed: a crash mid-write never leaves half a deck.
        let tmp = path.with_extension("tmp");
        let saved = path.parent().map_or(Ok(()), std::fs::create_dir_all).and_then(|()| std::fs::write(&tmp, json));
        if let Err(e) = saved.and_then(|()| std::fs::rename(&tmp, &path)) {
            eprintln!("rotlab: the deck draft was not kept ({}): {e}", path.display());
        }
    }
}

/// Where the desktop keeps the deck editor's draft: `$XDG_DATA_HOME/rotlab/` (else
/// `~/.local/share/rotlab/`), `deck-draft.rotlab.json`; `ROTLAB_DATA_DIR` overrides the folder.
fn deck_draft_path() -> Option<std::path::PathBuf> {
    let var = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty()).map(std::path::PathBuf::from);
    let dir = var("ROTLAB_DATA_DIR")
        .or_else(|| var("XDG_DATA_HOME").map(|d| d.join("rotlab")))
        .or_else(|| var("HOME").map(|h| h.join(".local/share/rotlab")))?;
    Some(dir.join("deck-draft.rotlab.json"))
}

/// Opens the desktop window; returns the process exit code.
pub fn run_desktop() -> i32 {
    let _ = env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).try_init();
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_title("rotlab — representing rotations")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([360.0, 300.0]),
        ..Default::default()
    };
    match eframe::run_native("rotlab", options, Box::new(|cc| Ok(Box::new(RotlabApp::new(cc, Box::new(NativeHost)))))) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!(
                "rotlab: could not open the window: {e}\n\
                 A GPU or a software renderer is needed (Debian: apt-get install mesa-vulkan-drivers libvulkan1)."
            );
            1
        }
    }
}
