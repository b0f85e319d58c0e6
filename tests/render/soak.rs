//! Soak tests. The render soak is `#[ignore]`d (minutes on lavapipe); `tests/bench.sh` runs it:
//!
//!   cargo test --release --test render -- --ignored soak:: --nocapture
//!   ROTLAB_SOAK_FRAMES=100000 (default) sets the number of offscreen frames.
//!
//! It renders an animating scene offscreen at 96×64 with `HeadlessRenderer::bench`, in 20
//! chunks, sampling the process RSS after each chunk, and fails when RSS grows by more than
//! 8 MB after the warm-up (the first 2 chunks). Each chunk is a fresh app session on the same
//! renderer, so a leak per session (textures, buffers, egui state) shows as well as one per
//! frame. The numerical soak (10⁶ composed rotations) is not ignored: it lives in
//! `tests/app/bad_input.rs`.

use rotlab::headless::{HeadlessRenderer, RenderOptions};

const STATE: &str = "scene=euler&part=paths&play=1";
const CHUNKS: usize = 20;
const WARMUP_CHUNKS: usize = 2;
const MAX_GROWTH_MB: f64 = 8.0;

/// Resident set size of this process in MB (`VmRSS` in /proc/self/status).
fn rss_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

#[test]
#[ignore = "minutes of offscreen rendering; run by tests/bench.sh"]
fn render_soak_memory_stays_flat() {
    let frames: usize =
        std::env::var("ROTLAB_SOAK_FRAMES").ok().and_then(|s| s.trim().parse().ok()).unwrap_or(100_000).max(CHUNKS);
    let per_chunk = frames / CHUNKS;
    let mut r = HeadlessRenderer::new().unwrap_or_else(|e| panic!("the soak needs a GPU adapter (lavapipe): {e}"));
    let opts = RenderOptions { width: 96, height: 64, pixels_per_point: 1.0, dark: false };
    println!(
        "soak: {STATE} at 96x64, {} frames in {CHUNKS} chunks of {per_chunk}; adapter {}",
        per_chunk * CHUNKS,
        r.gpu.describe()
    );
    println!("soak: start RSS {:.1} MB", rss_mb());
    let t0 = std::time::Instant::now();
    let mut samples = Vec::with_capacity(CHUNKS);
    for chunk in 1..=CHUNKS {
        let times = r.bench(STATE, opts, per_chunk).unwrap_or_else(|e| panic!("chunk {chunk}: {e}"));
        let cpu = median(times.iter().map(|t| t.0).collect());
        let gpu = median(times.iter().map(|t| t.1).collect());
        let rss = rss_mb();
        samples.push(rss);
        println!(
            "soak: {:>7} frames  RSS {rss:7.1} MB  median cpu {cpu:.3} ms + gpu wait {gpu:.3} ms/frame",
            chunk * per_chunk
        );
    }
    let base = samples[WARMUP_CHUNKS - 1];
    let last = samples[CHUNKS - 1];
    let peak = samples[WARMUP_CHUNKS..].iter().copied().fold(f64::MIN, f64::max);
    let growth = last - base;
    println!(
        "soak: RSS after warm-up {base:.1} MB, end {last:.1} MB (growth {growth:+.1} MB, peak {:+.1} MB), {:.1} s, {:.0} frames/s",
        peak - base,
        t0.elapsed().as_secs_f64(),
        (per_chunk * CHUNKS) as f64 / t0.elapsed().as_secs_f64()
    );
    assert!(base.is_finite() && last.is_finite(), "could not read VmRSS from /proc/self/status");
    assert!(growth < MAX_GROWTH_MB, "RSS grew {growth:.1} MB after warm-up (limit {MAX_GROWTH_MB} MB): {samples:?}");
    assert!(peak - base < 2.0 * MAX_GROWTH_MB, "RSS peaked {:.1} MB above the warm-up level: {samples:?}", peak - base);
}
