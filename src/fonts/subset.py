#!/usr/bin/env python3
"""Regenerates the subset fonts in this directory (src/fonts/), which src/fonts.rs embeds.

    pip install fonttools && python3 src/fonts/subset.py

Inputs: egui's own copies of Ubuntu-Light and Hack (the epaint_default_fonts 0.37.0 crate in
~/.cargo/registry: the fonts rotlab showed before the cut, so looks stay identical) and Debian's
DejaVu Sans (fonts-dejavu-core) as the fallback for the symbols Ubuntu Light lacks (← → ∈ ‖ ᵀ ⊥ …).

Glyphs and the TrueType hinting instructions are dropped (about 58 KB gzip of the page's
1.2 MB budget: Hack and Ubuntu carry heavy bytecode); outlines, metrics and OpenType layout
features stay as they are. Without bytecode egui's rasterizer (skrifa) falls back to its
autohinter, which rendered the scenes' text as legibly in the golden images.
Every non-ASCII character in src/ is checked against the result (the script fails on a gap), and
src/fonts.rs has a test that lays all of them out with MissingGlyphPolicy::Panic.

Names and licences: each font's name table keeps its copyright notice (ID 0) and, as its licence
(ID 13), one line naming the licence and where its full text is: web/build.sh puts the texts of
src/fonts/*.txt in dist/licenses/, beside the page that ships the fonts (UFL 1.0 allows stand-alone
text files; the full texts in the three name tables were ~10 KB gzip of the page).
  * Ubuntu Font Licence 1.0 (UFL.txt), clause 2(c): a modified version that is not substantially
    changed keeps the original name with "derivative X" appended, so the family is
    "Ubuntu Light derivative rotlab".
  * Hack (Hack-LICENSE.txt: MIT + Bitstream Vera licence): modified versions must not be named
    "Bitstream" or "Vera"; the family stays "Hack", the file says "subset-rotlab".
  * DejaVu (DejaVu-LICENSE.txt: Bitstream Vera + Arev licences, DejaVu changes public domain): same
    naming rule; the family stays "DejaVu Sans", the file says "subset-rotlab".
"""
import glob
import os
import re
import subprocess
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
EGUI_FONTS = sorted(glob.glob(os.path.expanduser(
    os.path.join(os.environ.get("CARGO_HOME", "~/.cargo"), "registry/src/*/epaint_default_fonts-0.37.0/fonts"))))
if not EGUI_FONTS:
    sys.exit("epaint_default_fonts-0.37.0 not in the cargo registry: run `cargo fetch` first")
EGUI_FONTS = EGUI_FONTS[0]
DEJAVU = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"  # apt-get install fonts-dejavu-core

# The safety margin besides every non-ASCII character in src/ (which covers every symbol the
# app prints): Latin-1, the Greek alphabet, the everyday punctuation and math symbols, for what
# students type into the spec fields and see echoed back. Anything else shows as a box. (Whole
# Coptic, superscript, arrow and math-operator blocks were in the margin once: ~15 KB gzip of the
# page for glyphs no screen shows.)
RANGES = [
    (0x0020, 0x007E),  # Basic Latin
    (0x00A0, 0x00FF),  # Latin-1 Supplement
    (0x0391, 0x03A9), (0x03B1, 0x03C9),  # the Greek alphabet
    (0x2010, 0x2027), (0x2032, 0x2033),  # dashes, quotes, bullets, dots (– — ‘ ’ “ ” • …), ′ ″
    (0x2080, 0x2083),  # ₀ ₁ ₂ ₃
]
# The everyday math symbols (src/fonts.rs tests this margin as well).
MARGIN_SYMBOLS = "←↑→↓↔⇒∈∉∞∑∏√∫≈≠≤≥±×÷·°²³‖"
EXTRA = "\u1e6b\u2102\u2115\u211a\u211d\u2124\u25cb\u25cf\u25a0\u25a1\u25b2\u25bc\u25b6\u25c0\u23f5\u23f7\ufffd"
# ṫ  ℂ ℕ ℚ ℝ ℤ  ○ ● ■ □ ▲ ▼ ▶ ◀  ⏵ ⏷ (egui's menu and key glyphs)  � (replacement)


def app_chars():
    """Every non-ASCII character anywhere in src/ (string literals, comments: a safe superset)."""
    chars = set()
    for root, _, files in os.walk(SRC):
        for name in files:
            if name.endswith((".rs", ".wgsl", ".txt", ".md")) and not root.startswith(HERE):
                with open(os.path.join(root, name), encoding="utf-8") as f:
                    chars |= {c for c in f.read() if ord(c) > 0x7F}
    return chars


# Hack, the monospace face (numbers, matrices, code, spec fields: ASCII text), keeps only Basic
# Latin, Latin-1's symbols (no accented letters: they are rare in a spec field, and fall back to
# Ubuntu's) and what the app prints; anything else falls back to Ubuntu / DejaVu glyphs
# (src/fonts.rs lists all three in both families). About 9 KB gzip less than the full margin,
# and the accented letters ~4 KB more.
MONO_RANGES = [(0x0020, 0x007E), (0x00A0, 0x00BF)]
# Beyond those, the symbols monospace text shows (readouts, matrices, specs: their widths keep
# columns aligned); other symbols there are drawn with the proportional fonts' glyphs. Hack
# also keeps what neither of the other two fonts has (⟂). ~2 KB gzip less than every app symbol.
MONO_SYMBOLS = "×÷–—‖…′″⁻←→↔⇒−√∞≈≠≤≥°±·²³θφψωαΔπ∠"



def wanted(ranges=RANGES):
    """The code points of `ranges`, EXTRA, and every non-ASCII character in src/."""
    cps = set()
    for lo, hi in ranges:
        cps.update(range(lo, hi + 1))
    cps.update(ord(c) for c in EXTRA + MARGIN_SYMBOLS)
    cps.update(ord(c) for c in app_chars())
    return cps


def cut(src, dst, unicodes, names):
    opts = subset.Options()
    # fonttools' default feature list: every feature a shaper applies by default (kern, liga,
    # calt, ccmp, locl, mark, …), so shaped text looks the same; opt-in ones (smcp, salt, …) go.
    opts.name_IDs = ["*"]
    opts.name_languages = [0x0409]
    opts.notdef_outline = True  # a missing glyph stays a visible box, not a gap
    # No bytecode: skrifa autohints instead (see the top). hdmx, VDMX (hinted advances, GDI),
    # TTFA, DSIG go too.
    opts.hinting = False
    opts.drop_tables += ["TTFA", "DSIG", "VDMX", "FFTM", "hdmx"]
    font = subset.load_font(src, opts)
    s = subset.Subsetter(opts)
    s.populate(unicodes=unicodes)
    s.subset(font)
    name = font["name"]
    for nid, text in names.items():
        name.removeNames(nameID=nid)
        if text is not None:
            name.setName(text, nid, 3, 1, 0x409)
    # Only the Windows-platform names: egui reads none of them, they are for people and tools.
    name.names = [n for n in name.names if n.platformID == 3]
    font.save(dst)
    return set(TTFont(dst).getBestCmap())


def licence_line(name, file, url):
    """Name ID 13: the licence by name, where its full text is beside the page, and online."""
    return f"{name}. Full text: licenses/{file} beside the page that ships this font (rotlab's dist/), and {url}"


def main():
    cps = wanted()
    note = "Subset for rotlab (glyphs the app can show, no hinting bytecode; outlines and metrics unchanged)."
    out = {}
    ubuntu = "Ubuntu Light derivative rotlab"
    out["ubuntu"] = cut(os.path.join(EGUI_FONTS, "Ubuntu-Light.ttf"),
                        os.path.join(HERE, "Ubuntu-Light-derivative-rotlab.ttf"), cps, {
        1: ubuntu, 4: ubuntu, 6: "UbuntuLight-derivative-rotlab",
        3: "0.83;DAMA;Ubuntu-Light;derivative rotlab",
        10: "Ubuntu Light 0.83 (Canonical Ltd.), modified: " + note,
        13: licence_line("Ubuntu Font Licence 1.0", "UFL.txt", "https://ubuntu.com/legal/font-licence"),
        14: "https://ubuntu.com/legal/font-licence", 16: None, 17: None,
    })
    # DejaVu fills in what Ubuntu Light lacks: last in both families (proportional text must not
    # fall back to monospaced Hack glyphs).
    rest = cps - out["ubuntu"]
    out["dejavu"] = cut(DEJAVU, os.path.join(HERE, "DejaVuSans-subset-rotlab.ttf"), rest, {
        10: "DejaVu Sans, modified: " + note + " Only the symbols Ubuntu Light lacks.",
        13: licence_line("Bitstream Vera and Arev licences (DejaVu changes: public domain)", "DejaVu-LICENSE.txt",
                         "https://dejavu-fonts.github.io/License.html"),
    })
    mono = {cp for lo, hi in MONO_RANGES for cp in range(lo, hi + 1)}
    mono |= {ord(c) for c in MONO_SYMBOLS} | (cps - out["ubuntu"] - out["dejavu"])
    out["hack"] = cut(os.path.join(EGUI_FONTS, "Hack-Regular.ttf"),
                      os.path.join(HERE, "Hack-Regular-subset-rotlab.ttf"), mono, {
        10: "Hack 3.003, modified: " + note,
        13: licence_line("MIT licence (Hack) and Bitstream Vera licence", "Hack-LICENSE.txt",
                         "https://github.com/source-foundry/Hack/blob/master/LICENSE.md"),
    })

    # src/fonts.rs puts all three fonts in both families, so together they must cover everything.
    covered = out["ubuntu"] | out["hack"] | out["dejavu"]
    missing = sorted(c for c in app_chars() if ord(c) not in covered and not c.isspace())
    for label, cmap in out.items():
        print(f"{label:7} {len(cmap):4} code points")
    if missing:
        sys.exit("no font has: " + " ".join(f"{c} U+{ord(c):04X}" for c in missing))
    print("every non-ASCII character in src/ is covered")


if __name__ == "__main__":
    main()
