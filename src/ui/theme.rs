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
        Color32::from_rgba_unmultiplied(r, g, b, 200)
    }
}

/// A renderer colour as an egui colour (same sRGB bytes).
pub fn to_egui(c: Color) -> Color32 {
    let [r, g, b, a] = c.to_srgba_u8();
    Color32::from_rgba_unmultiplied(r, g, b, a)
}
