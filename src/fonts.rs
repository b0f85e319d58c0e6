//! The app's fonts: subsets of the fonts egui shipped by default, cut to the glyphs rotlab can
//! show, without hinting bytecode (see `src/fonts/subset.py`), instead of egui's `default_fonts`
//! (~0.7 MB of TTF in the wasm bundle).
//!
//! Same families as egui's defaults, so text looks the same: proportional text in Ubuntu Light,
//! monospace in Hack with Ubuntu Light behind it. DejaVu Sans comes next in both and only holds
//! the symbols Ubuntu Light lacks (`← → ∈ ‖ ᵀ ⊥ …`), which egui used to draw as boxes natively
//! and left to the browser's fonts on the web; proportional text ends with Hack (for `⟂`).
//! Licences: `src/fonts/*.txt` (also in each font's name table).

use egui::{FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

/// Ubuntu Light 0.83, cut to rotlab's glyphs (Ubuntu Font Licence 1.0: renamed "derivative rotlab").
pub const UBUNTU_LIGHT: &[u8] = include_bytes!("fonts/Ubuntu-Light-derivative-rotlab.ttf");
/// Hack 3.003 Regular, cut to ASCII, Latin-1 and the app's own characters (MIT + Bitstream Vera
/// licence); other symbols in monospace text come from the two fonts behind it.
pub const HACK: &[u8] = include_bytes!("fonts/Hack-Regular-subset-rotlab.ttf");
/// DejaVu Sans 2.37, only the symbols Ubuntu Light lacks (Bitstream Vera + Arev licences).
pub const DEJAVU_SANS: &[u8] = include_bytes!("fonts/DejaVuSans-subset-rotlab.ttf");

/// The font definitions [`install`] sets.
pub fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    for (name, bytes) in [("Ubuntu-Light", UBUNTU_LIGHT), ("Hack", HACK), ("DejaVuSans", DEJAVU_SANS)] {
        defs.font_data.insert(name.to_owned(), Arc::new(FontData::from_static(bytes)));
    }
    let family = |names: &[&str]| names.iter().map(|n| (*n).to_owned()).collect::<Vec<_>>();
    // Hack last: it alone has a few symbols (⟂).
    defs.families.insert(FontFamily::Proportional, family(&["Ubuntu-Light", "DejaVuSans", "Hack"]));
    defs.families.insert(FontFamily::Monospace, family(&["Hack", "Ubuntu-Light", "DejaVuSans"]));
    defs
}

/// Installs rotlab's fonts into `ctx` (they apply from the next pass on).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::epaint::text::{Fonts, MissingGlyphPolicy, TextOptions};
    use egui::{Color32, FontId};
    use std::collections::BTreeSet;
    use std::path::Path;

    /// Every non-ASCII character in `src/` (string literals and comments alike: a superset).
    fn source_chars(dir: &Path, out: &mut BTreeSet<char>) {
        for entry in std::fs::read_dir(dir).expect("read src/") {
            let path = entry.expect("dir entry").path();
            if path.is_dir() {
                source_chars(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs" || e == "wgsl") {
                let text = std::fs::read_to_string(&path).expect("read source");
                out.extend(text.chars().filter(|c| !c.is_ascii() && !c.is_whitespace()));
            }
        }
    }

    #[test]
    fn every_character_in_the_sources_has_a_glyph() {
        let mut chars = BTreeSet::new();
        source_chars(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut chars);
        assert!(chars.contains(&'θ') && chars.contains(&'−'), "the scan found too little: {chars:?}");
        // The margin promised in src/fonts/subset.py: Latin-1 and the Greek alphabet, at least.
        chars.extend((0xA1..=0xFF).filter_map(char::from_u32).filter(|c| *c != '\u{AD}'));
        chars.extend(('Α'..='Ω').chain('α'..='ω').filter(|c| *c != '\u{3A2}'));
        chars.extend("←↑→↓↔⇒∈∉∞∑∏√∫≈≠≤≥±×÷·°²³‖…–—′″₀₁₂₃".chars());

        let mut fonts =
            Fonts::new(TextOptions::default(), definitions()).with_missing_glyph_policy(MissingGlyphPolicy::Panic);
        let mut view = fonts.with_pixels_per_point(1.0);
        for family in [FontFamily::Proportional, FontFamily::Monospace] {
            let font_id = FontId::new(14.0, family.clone());
            let missing: String = chars.iter().filter(|c| !view.has_glyph(&font_id, **c)).collect();
            assert!(missing.is_empty(), "{family:?} has no glyph for {missing:?}: add them to src/fonts/subset.py");
            // And lay them out: shaping too must find every glyph (the policy panics on a box).
            let text: String = chars.iter().collect();
            let galley = view.layout_no_wrap(text, font_id, Color32::WHITE);
            assert!(galley.size().x > 0.0);
        }
    }

    #[test]
    fn the_main_fonts_draw_all_of_ascii() {
        // The same faces as egui's defaults: no ASCII character may fall through to a fallback.
        let mut fonts = Fonts::new(TextOptions::default(), definitions());
        let mut view = fonts.with_pixels_per_point(1.0);
        for (family, primary) in [(FontFamily::Proportional, "Ubuntu-Light"), (FontFamily::Monospace, "Hack")] {
            let chars = view.characters(&family);
            for c in ' '..='~' {
                assert_eq!(chars.get(&c).map(|f| f[0].as_str()), Some(primary), "{family:?} {c:?}");
            }
        }
    }
}
