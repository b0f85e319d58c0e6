//! Colours for the renderer: linear RGB with straight alpha, built from sRGB hex codes.

/// A linear-light RGBA colour, straight (not premultiplied) alpha, each channel in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}

fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

impl Color {
    /// From an sRGB hex code such as `0xD55E00`, opaque.
    pub fn from_srgb_hex(hex: u32) -> Self {
        Self::from_srgb([(hex >> 16) as u8, (hex >> 8) as u8, hex as u8])
    }

    /// From sRGB bytes, opaque.
    pub fn from_srgb(rgb: [u8; 3]) -> Self {
        Self { r: srgb_to_linear(rgb[0]), g: srgb_to_linear(rgb[1]), b: srgb_to_linear(rgb[2]), a: 1.0 }
    }

    /// The same colour with alpha `a` in `[0, 1]`.
    pub fn with_alpha(self, a: f32) -> Self {
        Self { a: a.clamp(0.0, 1.0), ..self }
    }

    /// Linear interpolation in linear light; `t` in `[0, 1]`.
    pub fn lerp(self, other: Self, t: f32) -> Self {
        let m = |a: f32, b: f32| a + (b - a) * t;
        Self { r: m(self.r, other.r), g: m(self.g, other.g), b: m(self.b, other.b), a: m(self.a, other.a) }
    }

    pub fn to_array(self) -> [f32; 4] {
        [self.r, self.g, self.b, self.a]
    }

    /// Back to sRGB bytes with alpha (for egui overlays that share the palette).
    pub fn to_srgba_u8(self) -> [u8; 4] {
        let enc = |c: f32| {
            let c = c.clamp(0.0, 1.0);
            let s = if c <= 0.003_130_8 { c * 12.92 } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 };
            (s * 255.0 + 0.5) as u8
        };
        [enc(self.r), enc(self.g), enc(self.b), (self.a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8]
    }
}

/// The project palette (see `spec/visual.md`): Okabe–Ito, safe for common colour-vision
/// deficiencies.
pub mod palette {
    /// x axis, and anything that turns about x: vermillion.
    pub const AXIS_X: u32 = 0xD55E00;
    /// y axis: bluish green.
    pub const AXIS_Y: u32 = 0x009E73;
    /// z axis: blue.
    pub const AXIS_Z: u32 = 0x0072B2;
    /// Start key and its ghost: orange.
    pub const KEY_START: u32 = 0xE69F00;
    /// End key and its ghost: sky blue.
    pub const KEY_END: u32 = 0x56B4E9;
    /// Warnings (gimbal lock, broken constraint): reddish purple, always with a text label.
    pub const WARNING: u32 = 0xCC79A7;
    /// Yellow, the remaining Okabe–Ito hue.
    pub const YELLOW: u32 = 0xF0E442;

    /// Axis colour by index 0 = x, 1 = y, 2 = z.
    pub const AXES: [u32; 3] = [AXIS_X, AXIS_Y, AXIS_Z];
}
