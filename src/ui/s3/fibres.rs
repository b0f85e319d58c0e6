//! Hopf fibres in the S³ picture: which fibres are drawn for an axis (their labels on the base
//! sphere and colours), and a cache so they are projected only when what they depend on changes.

use super::{CIRCLE_SAMPLES, S3Picture};
use crate::math::{self, S3Side};
use crate::render::draw::Stroke;
use crate::render::{Color, DrawData};
use crate::ui::Theme;
use glam::{DQuat, DVec3};

/// The labels of the `n` fibres drawn for `axis`, with their colours: on one to three circles
/// of latitude in the half of the base sphere opposite `axis`, so the fibres form nested tori
/// (the fibres over one latitude circle fill a torus). The fibre over `axis` itself runs through
/// 1 and −1, a line to infinity; those near `−axis` stay near the 180° shell, so this half keeps
/// the picture in view. Hue from the longitude, lighter on the outer rings.
pub fn fibre_labels(n: usize, axis: DVec3, theme: &Theme) -> Vec<(DVec3, Color)> {
    let to_axis = math::quat_from_arc(DVec3::Z, axis).unwrap_or(DQuat::IDENTITY);
    let rings = n.div_ceil(8).max(1);
    let mut out = Vec::with_capacity(n);
    for ring in 0..rings {
        let count = n / rings + usize::from(ring < n % rings);
        let z = -0.3 - 0.55 * ring as f64 / (rings as f64 - 1.0).max(1.0);
        let r = (1.0 - z * z).sqrt();
        for k in 0..count {
            let lon = (k as f64 + 0.5 * ring as f64) / count as f64 * std::f64::consts::TAU;
            let b = DVec3::new(r * lon.cos(), r * lon.sin(), z);
            let light = if theme.dark { 0.66 - 0.06 * ring as f64 } else { 0.44 - 0.05 * ring as f64 };
            let color = Color::from_srgb(hsl_to_srgb(lon.to_degrees().rem_euclid(360.0), 0.72, light));
            out.push((math::quat_rotate_vector(to_axis, b), color));
        }
    }
    out
}

/// HSL (hue in degrees, saturation and lightness in `[0, 1]`) to sRGB bytes.
fn hsl_to_srgb(hue: f64, s: f64, l: f64) -> [u8; 3] {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let h = hue / 60.0;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    [r, g, b].map(|v| ((v + m).clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// What a set of drawn fibres depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FibreKey {
    picture: S3Picture,
    n: usize,
    side: S3Side,
    axis: DVec3,
    dark: bool,
}

/// Hopf fibres projected once and redrawn from the cache until what they depend on changes
/// (the projection, the pole, their number, family, axis or the theme): 24 fibres are ~4000
/// projected points, and an animation that moves points along them leaves them as they are.
#[derive(Default)]
pub struct FibreCache {
    key: Option<FibreKey>,
    labels: Vec<(DVec3, Color)>,
    runs: Vec<(Vec<Vec<DVec3>>, Color)>,
    /// How many times the fibres were projected (for tests).
    builds: usize,
}

impl FibreCache {
    /// Draws `n` Hopf fibres of `side`'s family for `axis`, one over each of [`fibre_labels`],
    /// each a coloured great circle (its colour as its label's dot on the base sphere). Returns
    /// the labels and colours.
    pub fn draw(
        &mut self,
        pic: &S3Picture,
        d: &mut DrawData,
        theme: &Theme,
        n: usize,
        side: S3Side,
        axis: DVec3,
    ) -> &[(DVec3, Color)] {
        let key = FibreKey { picture: *pic, n, side, axis, dark: theme.dark };
        if self.key != Some(key) {
            self.labels = fibre_labels(n, axis, theme);
            self.runs = self
                .labels
                .iter()
                .filter_map(|(base, color)| {
                    let seed = math::s3_fibre_seed(side, axis, *base)?;
                    let pts = (0..=CIRCLE_SAMPLES).filter_map(|k| {
                        math::s3_fibre_point(side, axis, seed, k as f64 / CIRCLE_SAMPLES as f64 * std::f64::consts::TAU)
                    });
                    Some((pic.runs(pts), *color))
                })
                .collect();
            self.key = Some(key);
            self.builds += 1;
        }
        for (runs, color) in &self.runs {
            for run in runs {
                d.polyline(run, Stroke::new(*color, 2.0));
            }
        }
        &self.labels
    }

    /// The labels and colours of the fibres last drawn.
    pub fn labels(&self) -> &[(DVec3, Color)] {
        &self.labels
    }

    /// How many times the fibres were projected since this cache was made.
    pub fn builds(&self) -> usize {
        self.builds
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Camera;

    #[test]
    fn hsl_known_values() {
        assert_eq!(hsl_to_srgb(0.0, 1.0, 0.5), [255, 0, 0]);
        assert_eq!(hsl_to_srgb(120.0, 1.0, 0.5), [0, 255, 0]);
        assert_eq!(hsl_to_srgb(240.0, 1.0, 0.5), [0, 0, 255]);
        assert_eq!(hsl_to_srgb(55.0, 0.0, 0.5), [128, 128, 128]);
    }

    #[test]
    fn fibres_are_projected_again_only_when_their_inputs_change() {
        let mut cache = FibreCache::default();
        let theme = Theme { dark: false };
        let mut pic = S3Picture::default();
        let frame = |cache: &mut FibreCache, pic: &S3Picture, n: usize| {
            let mut d = DrawData::new(Camera::default(), theme.background());
            let drawn = cache.draw(pic, &mut d, &theme, n, S3Side::Left, DVec3::Y).len();
            (drawn, d.segments.len())
        };
        let (n, segments) = frame(&mut cache, &pic, 24);
        assert_eq!(n, 24);
        assert!(segments > 24 * 100, "{segments} segments");
        for _ in 0..10 {
            assert_eq!(frame(&mut cache, &pic, 24), (24, segments), "the same lines every frame");
        }
        assert_eq!(cache.builds(), 1);
        pic.ortho = 0.5;
        frame(&mut cache, &pic, 24);
        frame(&mut cache, &pic, 12);
        assert_eq!(cache.builds(), 3);
    }
}
