//! Colours by role (see `spec/visual.md`), for the light and the dark theme.

use crate::render::{Color, color::palette};
use egui::Color32;

/// The active theme's colours. Built each frame from egui's visuals (cheap: a few constants).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Theme {
    pub dark: bool,
}

impl Theme {
    pub fn from_ctx(ctx: &egui::Context) -> Self {
        Self { dark: ctx.theme() == egui::Theme::Dark }
    }

    /// 3-D viewport background.
    pub fn background(&self) -> Color {
        Color::from_srgb_hex(if self.dark { 0x1C1E22 } else { 0xF6F6F3 })
    }

    /// The current rotation: a strong neutral (near-black on light, near-white on dark).
    pub fn foreground(&self) -> Color {
        Color::from_srgb_hex(if self.dark { 0xE8E8E6 } else { 0x2B2E34 })
    }

    /// Secondary neutral: the airplane's canopy and fin, reference circles.
    pub fn accent(&self) -> Color {
        Color::from_srgb_hex(if self.dark { 0x7E8893 } else { 0x9AA4AE })
    }

    /// Faint structure (grids, reference shells).
    pub fn faint(&self) -> Color {
        Color::from_srgb_hex(if self.dark { 0x5A5F68 } else { 0xB9BDC3 })
    }

    pub fn axis(&self, i: usize) -> Color {
        Color::from_srgb_hex(palette::AXES[i.min(2)])
    }

    pub fn warning(&self) -> Color {
        Color::from_srgb_hex(palette::WARNING)
    }

    pub fn key_start(&self) -> Color {
        Color::from_srgb_hex(palette::KEY_START)
    }

    pub fn key_end(&self) -> Color {
        Color::from_srgb_hex(palette::KEY_END)
    }

    /// Text on the viewport background.
    pub fn text(&self) -> Color32 {
        if self.dark { Color32::from_rgb(0xEE, 0xEE, 0xEC) } else { Color32::from_rgb(0x1E, 0x20, 0x24) }
    }

    /// Halo behind viewport labels so they read over geometry.
    pub fn halo(&self) -> Color32 {
        let [r, g, b, _] = self.background().to_srgba_u8();
        Color32::from_rgba_unmultiplied(r, g, b, HALO_ALPHA)
    }

    /// What text can have behind it: the view background, a label's halo over black or white
    /// geometry, and egui's panel fill (for readouts in the side panel).
    pub fn text_backdrops(&self) -> [Color32; 4] {
        let bg = to_egui(self.background());
        let over = |under: Color32| blend(under, bg, f32::from(HALO_ALPHA) / 255.0);
        let panel = if self.dark { Color32::from_gray(27) } else { Color32::from_gray(248) };
        [bg, over(Color32::BLACK), over(Color32::WHITE), panel]
    }

    /// `c` as a text colour: the same hue, darkened (light theme) or lightened (dark theme) just
    /// enough for WCAG AA text contrast (4.5:1) against every [`Self::text_backdrops`]. Lines and
    /// markers keep the palette colour itself; labels and readouts in that role use this shade.
    pub fn ink(&self, c: Color) -> Color32 {
        let c = to_egui(c);
        let toward = if self.dark { Color32::WHITE } else { Color32::BLACK };
        let backdrops = self.text_backdrops();
        let passes = |x: Color32| backdrops.iter().all(|b| contrast_ratio(x, *b) >= TEXT_CONTRAST);
        (0..=50).map(|k| blend(c, toward, k as f32 / 50.0)).find(|x| passes(*x)).unwrap_or(toward)
    }
}

/// Opacity of the halo behind viewport labels.
const HALO_ALPHA: u8 = 230;

/// WCAG 2.2 AA contrast for normal text.
pub const TEXT_CONTRAST: f64 = 4.5;

/// `a` mixed toward `b` by `t` (0: a, 1: b), per sRGB channel, opaque (as egui blends).
fn blend(a: Color32, b: Color32, t: f32) -> Color32 {
    let m = |x: u8, y: u8| (f32::from(x) + (f32::from(y) - f32::from(x)) * t).round().clamp(0.0, 255.0) as u8;
    Color32::from_rgb(m(a.r(), b.r()), m(a.g(), b.g()), m(a.b(), b.b()))
}

/// WCAG relative luminance of an sRGB colour (alpha ignored), in `[0, 1]`.
pub fn relative_luminance(c: Color32) -> f64 {
    let lin = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
    };
    0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
}

/// WCAG contrast ratio of two colours, in `[1, 21]`.
pub fn contrast_ratio(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// A renderer colour as an egui colour (same sRGB bytes).
pub fn to_egui(c: Color) -> Color32 {
    let [r, g, b, a] = c.to_srgba_u8();
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn themes() -> [Theme; 2] {
        [Theme { dark: false }, Theme { dark: true }]
    }

    #[test]
    fn contrast_of_known_pairs() {
        assert!((contrast_ratio(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((contrast_ratio(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-12);
        // The spec's point: Okabe–Ito orange on a light background fails as text (~2:1).
        let orange = to_egui(Color::from_srgb_hex(palette::KEY_START));
        let c = contrast_ratio(orange, Color32::from_rgb(0xF6, 0xF6, 0xF3));
        assert!((1.8..2.3).contains(&c), "{c}");
    }

    /// Every text colour the themes use reads at 4.5:1 on everything it can sit on.
    #[test]
    fn every_text_colour_passes_aa_on_every_backdrop() {
        for t in themes() {
            let roles = [
                ("foreground", t.foreground()),
                ("accent", t.accent()),
                ("faint", t.faint()),
                ("x", t.axis(0)),
                ("y", t.axis(1)),
                ("z", t.axis(2)),
                ("warning", t.warning()),
                ("start key", t.key_start()),
                ("end key", t.key_end()),
                ("yellow", Color::from_srgb_hex(palette::YELLOW)),
            ];
            for (name, c) in roles {
                let ink = t.ink(c);
                for b in t.text_backdrops() {
                    let r = contrast_ratio(ink, b);
                    assert!(r >= TEXT_CONTRAST, "{name} (dark {}): {r:.2}:1 on {b:?}", t.dark);
                }
                // The same hue family: a shade of the colour, not another colour.
                let (o, i) = (to_egui(c), ink);
                let order = |x: Color32| {
                    let mut v = [(x.r(), 0), (x.g(), 1), (x.b(), 2)];
                    v.sort();
                    v[2].1
                };
                if o.r().max(o.g()).max(o.b()) - o.r().min(o.g()).min(o.b()) > 40 {
                    assert_eq!(order(o), order(i), "{name}: the strongest channel changed ({o:?} -> {i:?})");
                }
            }
            for b in t.text_backdrops() {
                assert!(contrast_ratio(t.text(), b) >= TEXT_CONTRAST, "theme text (dark {})", t.dark);
            }
        }
    }

    #[test]
    fn ink_leaves_colours_that_already_pass() {
        for t in themes() {
            let strong = if t.dark { Color::from_srgb_hex(0xFFFFFF) } else { Color::from_srgb_hex(0x000000) };
            assert_eq!(t.ink(strong), to_egui(strong));
        }
    }
}
