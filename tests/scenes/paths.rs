//! Golden renders of the `paths` scene (Figure 15.25: quaternion white vs Euler black).

use crate::common::*;

#[test]
fn golden_paths_light() {
    check_golden("paths-light", "scene=paths", 640, 360, false);
}

#[test]
fn golden_paths_dark() {
    check_golden("paths-dark", "scene=paths&t=0.7", 640, 360, true);
}

#[test]
fn golden_paths_iframe_size() {
    check_golden(
        "paths-zyx-400x300",
        "scene=paths&seq=zyx&keys=euler:zyx:0,0,0;euler:zyx:100,40,30;euler:zyx:-90,-30,150&t=0.4",
        400,
        300,
        false,
    );
}

fn count(px: &[u8], rgb: [u8; 3], tol: u8) -> usize {
    px.chunks_exact(4).filter(|p| p.iter().zip(rgb).all(|(a, b)| a.abs_diff(b) <= tol)).count()
}

#[test]
fn mid_grey_backdrop_with_white_and_black_paths_in_both_themes() {
    if no_gpu() {
        return;
    }
    for dark in [false, true] {
        let px = render("scene=paths", 640, 360, dark);
        let grey = count(&px, [0x80, 0x80, 0x80], 2);
        assert!(grey > 640 * 360 / 2, "dark={dark}: only {grey} mid-grey pixels");
        let white = count(&px, [0xFF, 0xFF, 0xFF], 40);
        let black = count(&px, [0x00, 0x00, 0x00], 40);
        assert!(white > 600 && black > 600, "dark={dark}: {white} white, {black} black pixels");
    }
}

#[test]
fn hostile_states_render_with_defaults() {
    if no_gpu() {
        return;
    }
    for s in [
        "scene=paths&keys=euler:xyz:1,2,3",
        "scene=paths&seq=qqq&keys=wxyz:0,0,0,0&t=2&play=x",
        "scene=paths&keys=euler:xyz:0,90,0;euler:xyz:0,90,0;euler:xyz:0,90,0",
    ] {
        let px = render(s, 200, 150, false);
        assert_eq!(px.len(), 200 * 150 * 4, "{s}");
    }
}
