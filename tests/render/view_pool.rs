//! GPU view targets have a lifetime: a tour of every scene (twice, in the full app UI, at two
//! window sizes and scales) leaves only the targets of the views on screen, and none piles up
//! on the way (each target is a 4×MSAA colour + depth + resolve: 132 MB at 2560×1440).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers: a failed unwrap is a failed test

use crate::common::or_skip;
use rotlab::app::{RotlabApp, StaticHost};
use rotlab::render::offscreen::HeadlessGpu;
use rotlab::ui::offscreen::{OffscreenRenderer, OffscreenTarget, RenderOptions};
use rotlab::ui::viewport::{KEEP_FRAMES, Orbit};

fn live(off: &OffscreenRenderer) -> usize {
    off.views().expect("the 3-D resources are installed").live_targets()
}

#[test]
fn a_scene_tour_keeps_only_the_views_on_screen() {
    let Some(gpu) = or_skip(HeadlessGpu::new()) else { return };
    let mut off = OffscreenRenderer::new(&gpu.device);
    let ctx = egui::Context::default();
    ctx.set_theme(egui::Theme::Light);
    let mut app =
        RotlabApp::with_host(&ctx, Box::new(StaticHost(String::new())), Some("vulkan".into()), Orbit::Interactive);
    let names: Vec<&str> = rotlab::scenes::names().collect();
    let windows = [
        OffscreenTarget::new(
            &gpu.device,
            &RenderOptions { width: 800, height: 450, pixels_per_point: 1.0, dark: false },
        ),
        OffscreenTarget::new(
            &gpu.device,
            &RenderOptions { width: 1200, height: 900, pixels_per_point: 1.5, dark: false },
        ),
    ]
    .map(|t| t.expect("a valid size"));

    let mut time = 0.0;
    // Views drawn in each frame so far: the pool may hold at most those of the last frames it keeps.
    let mut drawn: Vec<usize> = Vec::new();
    let mut views_seen = 0;
    let tour = names.iter().chain(&names).chain(&names[..1]);
    for (i, name) in tour.enumerate() {
        let window = &windows[(i / names.len()).min(1)];
        app.apply_state(&format!("scene={name}"), time);
        for k in 0..=KEEP_FRAMES {
            time += 0.1;
            drawn.push(off.frame(&gpu.device, &gpu.queue, &ctx, window, time, 1, |ui| app.ui_root(ui)));
            gpu.wait().expect("the GPU finishes");
            let recent: usize = drawn.iter().rev().take(KEEP_FRAMES as usize + 1).sum();
            assert!(live(&off) <= recent, "{name}: {} targets alive, {recent} views drawn lately", live(&off));
            if k == 0 && i > 0 {
                // A new scene's first frame frees the old scene's targets before it makes its
                // own, so the two scenes' targets are never alive together.
                let (now, before) = (drawn[drawn.len() - 1], drawn[drawn.len() - 2]);
                assert!(
                    live(&off) <= now.max(before),
                    "{name}: {} targets alive in its first frame ({now} views now, {before} before)",
                    live(&off)
                );
            }
        }
        let on_screen = drawn.last().copied().unwrap_or(0);
        assert!(on_screen >= 1, "{name} drew no 3-D view");
        assert_eq!(live(&off), on_screen, "{name}: targets alive after {} frames on it", KEEP_FRAMES + 1);
        views_seen += on_screen;
    }
    // The tour drew many more views than it keeps (so a pool that never frees would fail above).
    assert!(views_seen > 3 * live(&off), "{views_seen} views drawn, {} kept", live(&off));
}

#[test]
fn one_off_frames_can_free_their_targets() {
    let Some(gpu) = or_skip(HeadlessGpu::new()) else { return };
    let mut off = OffscreenRenderer::new(&gpu.device);
    let (ctx, mut app) = RotlabApp::offscreen("scene=euler", "vulkan", false);
    let target = OffscreenTarget::new(
        &gpu.device,
        &RenderOptions { width: 640, height: 360, pixels_per_point: 1.0, dark: false },
    )
    .expect("a valid size");
    let drawn = off.frame(&gpu.device, &gpu.queue, &ctx, &target, 0.0, 2, |ui| app.ui_root(ui));
    let views = off.views().expect("installed");
    assert_eq!(views.live_targets(), drawn);
    assert!(drawn >= 2, "the euler scene shows two views, drew {drawn}");
    // The views share the 640×360 window (36 bytes a pixel: 4×MSAA colour and depth, resolve).
    let bytes = views.target_bytes();
    assert!(bytes > 640 * 360 * 36 / 2 && bytes <= 640 * 360 * 36, "{bytes} bytes for {drawn} views");
    off.free_view_targets();
    assert_eq!(live(&off), 0);
}

/// A view whose picture has not changed is not drawn again (a frame that repaints only the
/// panel leaves the views' MSAA passes out), and any change to what it shows draws it anew.
#[test]
fn an_unchanged_view_is_not_drawn_again() {
    use glam::{DMat4, DVec3};
    use rotlab::render::draw::Stroke;
    use rotlab::render::{Camera, Color, DrawData, MeshId, Renderer, ViewTarget};
    let Some(gpu) = or_skip(HeadlessGpu::new()) else { return };
    let renderer = Renderer::new(&gpu.device);
    let mut target = ViewTarget::new(&gpu.device, &renderer, [96, 64]);
    let mut draw = DrawData::new(Camera::default(), Color::from_srgb_hex(0x202020));
    draw.mesh(MeshId::CUBE, DMat4::from_scale(DVec3::splat(0.5)), Color::from_srgb_hex(0xD55E00));
    draw.polyline(&[DVec3::ZERO, DVec3::X], Stroke::new(Color::from_srgb_hex(0x0072B2), 2.0));
    let pass = |draw: &DrawData, ppp: f32, target: &mut ViewTarget| {
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let drawn = renderer.render(&gpu.device, &gpu.queue, &mut encoder, target, draw, ppp);
        gpu.queue.submit([encoder.finish()]);
        let pixels = gpu.read_rgba8(target.texture()).expect("read back");
        (drawn, pixels)
    };
    let (drawn, first) = pass(&draw, 1.0, &mut target);
    assert!(drawn, "a new target is drawn");
    let (drawn, again) = pass(&draw, 1.0, &mut target);
    assert!(!drawn, "the same draw data was drawn again");
    assert!(first == again, "the kept picture is not the one drawn");

    // Each part of what the view shows draws it anew.
    let mut turned = draw.clone();
    turned.camera.distance *= 1.5;
    let mut recoloured = draw.clone();
    recoloured.meshes[0].color = Color::from_srgb_hex(0x009E73);
    let mut moved = draw.clone();
    moved.segments[0].b = DVec3::Y;
    let mut cleared = draw.clone();
    cleared.clear = None;
    let mut more = draw.clone();
    more.sphere(DVec3::new(0.0, 0.9, 0.0), 0.3, Color::from_srgb_hex(0xF0E442));
    for (what, changed, ppp) in [
        ("camera", &turned, 1.0),
        ("colour", &recoloured, 1.0),
        ("segment", &moved, 1.0),
        ("clear", &cleared, 1.0),
        ("a mesh", &more, 1.0),
        ("scale", &draw, 2.0),
    ] {
        let (drawn, pixels) = pass(changed, ppp, &mut target);
        assert!(drawn, "{what}: a changed view was not drawn");
        assert!(pixels != first, "{what}: the picture did not change");
        let (drawn, back) = pass(&draw, 1.0, &mut target);
        assert!(drawn, "{what}: back to the first draw data, not drawn");
        assert!(back == first, "{what}: back to the first draw data, another picture");
    }
}
