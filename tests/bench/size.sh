#!/usr/bin/env bash
# What of the page's WebGPU bundle is rotlab's own (issue 32), measured in one run:
#   bash tests/bench/size.sh
# Builds the floor app (tests/bench/floor: an empty eframe + wgpu app, a label and a slider, no
# fonts) and rotlab's WebGPU bundle with the same profile (wasm-release), SIMD, size flags and log level, runs
# wasm-bindgen on both, and prints js + wasm raw / gzip -9 / brotli -q 11 for each and rotlab's
# share over the floor; then rotlab's own largest items (twiggy, on a build that keeps the name
# section), by crate (tests/bench/wasm_crates.py) and by rotlab module.
# Not a test (tests/run.sh does not run it): sizes are reported, the budgets live in web/build.sh.
# Needs what web/build.sh installs (wasm32 target, wasm-bindgen-cli, brotli) and twiggy
# (`cargo install twiggy --locked`). Output also in tests/artifacts/bench/size.txt.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
[[ -d "$HOME/.cargo/bin" ]] && export PATH="$HOME/.cargo/bin:$PATH"
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
OUT="$TARGET/rotlab-size"
ART="$ROOT/tests/artifacts/bench"
mkdir -p "$OUT" "$ART"
# The published bundles' flags (web/size-flags.sh), for the floor too: both built alike.
# shellcheck source=web/size-flags.sh
source "$ROOT/web/size-flags.sh"
wasm_size_flags_check
export RUSTC_BOOTSTRAP=1
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-Ctarget-feature=+simd128 ${WASM_SIZE_RUSTFLAGS[*]}"
FLAGS=(--lib --target wasm32-unknown-unknown --profile wasm-release --no-default-features)
WASM_DIR="$TARGET/wasm32-unknown-unknown/wasm-release"

for tool in wasm-bindgen brotli twiggy; do
  command -v "$tool" >/dev/null || { echo "size.sh: $tool is missing (web/build.sh installs wasm-bindgen and brotli; cargo install twiggy --locked)" >&2; exit 2; }
done

# The floor resolves exactly rotlab's versions: its lockfile is rotlab's (cargo drops the rest).
cp Cargo.lock tests/bench/floor/Cargo.lock
echo "[size] floor: cargo build ${FLAGS[*]}"
CARGO_TARGET_DIR="$TARGET" cargo build --manifest-path tests/bench/floor/Cargo.toml "${FLAGS[@]}"
echo "[size] rotlab: cargo rustc ${FLAGS[*]} --crate-type cdylib"
cargo rustc "${FLAGS[@]}" --crate-type cdylib

bindgen() { # wasm, name, dir, extra flags
  rm -rf "$3"
  wasm-bindgen "$1" --target web --out-name "$2" --no-typescript --out-dir "$3" "${@:4}"
}
bindgen "$WASM_DIR/rotlab_floor.wasm" floor "$OUT/floor" --remove-name-section
bindgen "$WASM_DIR/rotlab.wasm" rotlab "$OUT/rotlab" --remove-name-section
# The floor's page, for the first-frame comparison (issue 32 item 5; printed at the end): a canvas
# filling the window and a module that starts the app, as index.html + web/loader.js do for rotlab.
cat >"$OUT/floor/index.html" <<'HTML'
<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>floor</title>
<style>html, body { margin: 0; height: 100%; overflow: hidden } canvas { width: 100%; height: 100%; display: block }</style>
<script type="module" src="start.js"></script></head>
<body><canvas id="floor-canvas"></canvas></body></html>
HTML
cat >"$OUT/floor/start.js" <<'JS'
import init, { start } from './floor.js';
await init({ module_or_path: new URL('floor_bg.wasm', import.meta.url) });
await start(document.getElementById('floor-canvas'));
JS
bindgen "$WASM_DIR/rotlab.wasm" rotlab "$OUT/rotlab-names"

sizes() { # dir, name → "raw gz br" of js + wasm
  local raw=0 gz=0 br=0 f
  for f in "$1/$2.js" "$1/$2_bg.wasm"; do
    raw=$((raw + $(stat -c %s "$f")))
    gz=$((gz + $(gzip -9 -c "$f" | wc -c)))
    br=$((br + $(brotli -q 11 -c -- "$f" | wc -c)))
  done
  echo "$raw $gz $br"
}
NAMES_WASM="$OUT/rotlab-names/rotlab_bg.wasm"
twiggy top -n 100000 --format csv "$NAMES_WASM" >"$OUT/twiggy-top.csv"
read -r f_raw f_gz f_br < <(sizes "$OUT/floor" floor)
read -r r_raw r_gz r_br < <(sizes "$OUT/rotlab" rotlab)
{
  echo "| WebGPU bundle (js + wasm) | raw | gzip -9 | brotli -q 11 |"
  echo "|---|---|---|---|"
  printf '| floor (eframe + wgpu, a label and a slider) | %d | %d | %d |\n' "$f_raw" "$f_gz" "$f_br"
  printf '| rotlab | %d | %d | %d |\n' "$r_raw" "$r_gz" "$r_br"
  printf "| rotlab's own (rotlab − floor) | %d | %d | %d |\n" $((r_raw - f_raw)) $((r_gz - f_gz)) $((r_br - f_br))
  echo
  python3 - "$OUT/twiggy-top.csv" <<'PY'
import collections, csv, re, sys
# v0 symbol names (the size flags' RUSTC_BOOTSTRAP makes them rustc's default) carry crate
# disambiguators, `rotlab[0123456789abcdef]::`: left out here.
rows = [(re.sub(r"\[[0-9a-f]{16}\]", "", r["Name"]), int(r["ShallowSize"])) for r in csv.DictReader(open(sys.argv[1]))]
own = [(n, size) for n, size in rows if n.lstrip("<").startswith("rotlab::")]
print("rotlab's largest own items (twiggy top, shallow bytes of the wasm, name section kept):")
for n, size in own[:15]:
    print(f"  {size:>8}  {n[:110]}")
print()
print("rotlab's code by module (shallow bytes, twiggy top):")
by = collections.Counter()
for n, size in own:
    m = re.search(r"rotlab::(\w+)(::(\w+))?", n)
    if m:
        by["rotlab::" + m.group(1) + ("::" + m.group(3) if m.group(3) else "")] += size
for k, v in by.most_common(15):
    print(f"  {v:>8}  {k}")
PY
  echo
  python3 tests/bench/wasm_crates.py "$NAMES_WASM" >"$OUT/crates.md"
  sed -n 1,25p "$OUT/crates.md"
} | tee "$ART/size.txt"
echo
echo "First frame, rotlab against this floor (five interleaved loads each, WebGPU; the floor has no WebGL2):"
echo "  ROTLAB_DIST_BASE=${OUT#"$ROOT"/}/floor ROTLAB_BENCH_MODES=webgpu node tests/bench/bench.mjs first-frame-pair"
