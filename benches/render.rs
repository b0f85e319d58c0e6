//! Offscreen frame cost on the headless GPU (lavapipe here): `cargo bench --bench render`.
//! Prints median ms/frame of CPU work (UI, tessellation, recording, submit) and GPU wait for
//! each scene at 1280×720. Not a test: machines here are shared and noisy.

use rotlab::headless::{HeadlessRenderer, RenderOptions};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let frames: usize = std::env::var("ROTLAB_BENCH_FRAMES").ok().and_then(|s| s.parse().ok()).unwrap_or(60);
    let mut r = match HeadlessRenderer::new() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("render bench: {e}");
            std::process::exit(1);
        }
    };
    println!("adapter: {}", r.gpu.describe());
    println!("{:<58} {:>10} {:>10}", "scene (1280x720, median of frames)", "cpu ms", "gpu ms");
    for state in [
        "scene=gimbal&seq=xyz&rot=euler:xyz:20,90,0&demo=1&play=1",
        "scene=gimbal&seq=XYZ&rot=euler:XYZ:30,40,10",
        "scene=euler&part=paths&play=1",
        "scene=representations",
        // S³ with 24 fibres and the shells, animating (dots sliding along the fibres).
        "scene=hypersphere&step=5&act=left&fibres=24&play=1",
        "scene=hypersphere&step=3&fibres=24&play=1",
        "scene=slerp&shells=1&fibres=24&play=1",
    ] {
        match r.bench(state, RenderOptions { width: 1280, height: 720, pixels_per_point: 1.0, dark: false }, frames) {
            Ok(t) => {
                let cpu = median(t.iter().map(|x| x.0).collect());
                let gpu = median(t.iter().map(|x| x.1).collect());
                println!("{state:<58} {cpu:>10.2} {gpu:>10.2}");
            }
            Err(e) => println!("{state:<58} error: {e}"),
        }
    }
}
