#!/usr/bin/env bash
# rotlab benchmarks (not tests: tests/run.sh does not run this):  bash tests/bench.sh
#
# Prints one table: every figure with the command that produced it, and a summary last line.
#   1 page weight   dist/ wasm + js of each bundle, raw, gzip -9 and brotli, against the budgets
#                   (the enforced ones, read from web/build.sh: WebGPU path, WebGL2 fallback,
#                   no-SIMD; a single bundle serving both paths is held to both)
#   2 first frame   headless Chromium, median of 5 loads, navigation start → rotlab:first-frame
#   3 idle cost     repaints and page CPU over 5 s idle; frames/s of an animating link
#   4 frame cost    cargo bench --bench render (lavapipe) and rAF deltas in Chromium
#   5 math          cargo bench --bench math vs python3 benches/scipy_compare.py (ns/op)
#   6 soak          cargo test --release --test render -- --ignored soak:: (offscreen RSS) and 60 s in
#                   Chromium (JS heap, wasm memory)
#   7 many embeds   web/many-embeds.html (30 embeds) scrolled twice in Chromium, WebGPU and WebGL2:
#                   ms from in view to the first picture and to live, most live at once, peak
#                   browser memory against 6 embeds, GPU memory per live embed; a phone's scroll
#
#   ROTLAB_BENCH_ONLY="1 5"   run only some sections
#   ROTLAB_SOAK_FRAMES=N      offscreen soak frames (here default 10000; the test's own default
#                             is 100000, ~10x longer)
#   ROTLAB_BENCH_SOAK_S=60    browser soak seconds;  ROTLAB_BENCH_LOADS=5  loads per first-frame
#   ROTLAB_BENCH_BASE_DIST=DIR   first frame also for another build (e.g. main's dist/) in the same
#                             run, alternating baseline / this dist/ twice, with the ratio
#   ROTLAB_BENCH_FRAMES=60    frames per scene in the render bench
# Needs dist/ (bash web/build.sh; built here if missing), chromium, tests/e2e/node_modules
# (npm ci in tests/e2e), lavapipe, python3 with scipy (pip-installed if missing).
# Raw outputs: tests/artifacts/bench/.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
[[ -d "$HOME/.cargo/bin" ]] && export PATH="$HOME/.cargo/bin:$PATH"
OUT="$ROOT/tests/artifacts/bench"
mkdir -p "$OUT"
if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -d "${XDG_RUNTIME_DIR:-}" ]]; then
  XDG_RUNTIME_DIR="$(mktemp -d "${TMPDIR:-/tmp}/rotlab-xdg.XXXXXX")"
  chmod 0700 "$XDG_RUNTIME_DIR"
  export XDG_RUNTIME_DIR
fi
export ROTLAB_SOAK_FRAMES="${ROTLAB_SOAK_FRAMES:-10000}"
ONLY="${ROTLAB_BENCH_ONLY:-1 2 3 4 5 6 7}"
want() { [[ " $ONLY " == *" $1 "* ]]; }

ROWS=()    # section \t metric \t value \t command
NOTES=()
add() { ROWS+=("$1"$'\t'"$2"$'\t'"$3"$'\t'"$4"); }
say() { printf '[bench] %s\n' "$*" >&2; }
T0=$SECONDS

# --- 1 page weight --------------------------------------------------------------------------------
# The enforced budgets live in web/build.sh (it fails above them): read them from there.
budget_of() { sed -n "s/^$1=\([0-9]*\)$/\1/p" web/build.sh | head -1; }
BUDGET_WEBGPU="$(budget_of BUDGET_WEBGPU)"
BUDGET_FALLBACK="$(budget_of BUDGET_WEBGL)"
BUDGET_NOSIMD="$(budget_of BUDGET_NOSIMD)"
BUDGET_WEBGPU="${BUDGET_WEBGPU:-1200000}"
BUDGET_FALLBACK="${BUDGET_FALLBACK:-1800000}"
BUDGET_NOSIMD="${BUDGET_NOSIMD:-$BUDGET_FALLBACK}"
if want 1 || want 2 || want 3 || want 4 || want 6 || want 7; then
  if [[ ! -f dist/index.html ]] || ! compgen -G 'dist/*_bg.wasm' >/dev/null; then
    say "dist/ is missing: bash web/build.sh"
    bash web/build.sh >"$OUT/web-build.log" 2>&1 || say "web/build.sh failed (see $OUT/web-build.log)"
  fi
fi
mb() { awk -v b="$1" 'BEGIN { printf "%.3f MB", b / 1e6 }'; }
verdict() { # gzip bytes, budget bytes
  local d=$(($1 - $2))
  if [[ $d -gt 0 ]]; then
    echo "MISS by $(mb "$d") ($(awk -v g="$1" -v b="$2" 'BEGIN { printf "%+.0f %%", 100 * (g - b) / b }'))"
  else
    echo "ok, $(mb $((-d))) under"
  fi
}
if want 1; then
  say "1 page weight"
  # Every bundle in dist/: NAME_bg.wasm + NAME.js (web/loader.js downloads one of them).
  mapfile -t wasms < <(find dist -maxdepth 1 -name '*_bg.wasm' | sort)
  [[ ${#wasms[@]} -gt 0 ]] || add "1 page weight" "dist/*_bg.wasm" "missing" "bash web/build.sh"
  for w in "${wasms[@]}"; do
    name="$(basename "$w" _bg.wasm)"
    js="dist/$name.js"
    raw=$(stat -c %s "$w")
    gz=$(gzip -9 -c "$w" | wc -c)
    if [[ -f "$js" ]]; then
      raw=$((raw + $(stat -c %s "$js")))
      gz=$((gz + $(gzip -9 -c "$js" | wc -c)))
    fi
    add "1 page weight" "$name: wasm + js raw / gzip" "$(mb "$raw") / $(mb "$gz")" "stat -c %s $w $js; gzip -9 -c FILE | wc -c"
    if [[ -f "$w.br" && -f "$js.br" ]]; then
      add "1 page weight" "$name: wasm + js brotli -q 11 (dist/*.br)" "$(mb $(($(stat -c %s "$w.br") + $(stat -c %s "$js.br"))))" "stat -c %s $w.br $js.br"
    fi
    if [[ ${#wasms[@]} -eq 1 ]]; then
      # One bundle serves both paths: it has to meet both budgets.
      v1="$(verdict "$gz" $BUDGET_WEBGPU)"
      v2="$(verdict "$gz" $BUDGET_FALLBACK)"
      add "1 page weight" "$name vs WebGPU-path budget $(mb "$BUDGET_WEBGPU") gzip" "$v1" "same"
      add "1 page weight" "$name vs fallback-path budget $(mb "$BUDGET_FALLBACK") gzip" "$v2" "same"
      NOTES+=("page $(mb "$gz") gzip (one bundle): WebGPU budget ${v1%% (*}, fallback budget ${v2%% (*}")
    elif [[ "$name" == *nosimd* ]]; then
      v="$(verdict "$gz" "$BUDGET_NOSIMD")"
      add "1 page weight" "$name vs no-SIMD budget $(mb "$BUDGET_NOSIMD") gzip" "$v" "same"
      NOTES+=("$name $(mb "$gz") gzip: ${v%% (*}")
    elif [[ "$name" == *webgl* ]]; then
      v="$(verdict "$gz" $BUDGET_FALLBACK)"
      add "1 page weight" "$name vs fallback-path budget $(mb "$BUDGET_FALLBACK") gzip" "$v" "same"
      NOTES+=("$name $(mb "$gz") gzip: ${v%% (*}")
    else
      v="$(verdict "$gz" $BUDGET_WEBGPU)"
      add "1 page weight" "$name vs WebGPU-path budget $(mb "$BUDGET_WEBGPU") gzip" "$v" "same"
      NOTES+=("$name $(mb "$gz") gzip: ${v%% (*}")
    fi
  done
  if [[ -f dist/web/loader.js ]]; then
    add "1 page weight" "dist/web/loader.js (always loaded) raw / gzip" "$(mb "$(stat -c %s dist/web/loader.js)") / $(mb "$(gzip -9 -c dist/web/loader.js | wc -c)")" "stat -c %s dist/web/loader.js; gzip -9 -c dist/web/loader.js | wc -c"
  fi
fi

# --- 2, 3, 4 (browser part), 6 (browser part): the Node script -------------------------------------
node_sections=()
want 2 && node_sections+=(first-frame)
want 3 && node_sections+=(idle)
want 4 && node_sections+=(frame)
want 6 && node_sections+=(soak gpu-memory)
want 7 && node_sections+=(many-embeds)
if [[ ${#node_sections[@]} -gt 0 ]]; then
  say "browser: node tests/bench/bench.mjs ${node_sections[*]} (~$((2 * ${#node_sections[@]} * 25 + ${ROTLAB_BENCH_SOAK_S:-60})) s)"
  if [[ ! -d tests/e2e/node_modules/playwright-core ]]; then
    say "npm ci in tests/e2e"
    (cd tests/e2e && npm ci --no-audit --no-fund) >"$OUT/npm.log" 2>&1
  fi
  node tests/bench/bench.mjs "${node_sections[@]}" >"$OUT/browser.tsv" 2>"$OUT/browser.log"
  rc=$?
  while IFS=$'\t' read -r tag sec metric value cmd; do
    [[ "$tag" == ROW ]] && add "$sec" "$metric" "$value" "$cmd"
  done <"$OUT/browser.tsv"
  [[ $rc -eq 0 ]] || add "browser" "node tests/bench/bench.mjs" "FAILED (exit $rc; $OUT/browser.log)" "node tests/bench/bench.mjs"
  ff="$(awk -F'\t' '$2 == "2 first frame" && $3 ~ /^webgpu/ { split($4, a, " "); print a[1] " ms" }' "$OUT/browser.tsv")"
  [[ -n "$ff" ]] && NOTES+=("first frame (WebGPU) $ff")
  idle="$(awk -F'\t' '$2 == "3 idle" && $3 ~ /^webgpu.*repaints/ { print $4 }' "$OUT/browser.tsv")"
  [[ -n "$idle" ]] && NOTES+=("idle repaints $idle/5 s")
fi

# --- 2 first frame against a baseline build, same run ------------------------------------------------
# Alternates baseline and this dist/ (B A B A) so load from other work on the machine hits both;
# each round is ROTLAB_BENCH_LOADS loads; the figure is the median over both rounds' medians.
if want 2 && [[ -n "${ROTLAB_BENCH_BASE_DIST:-}" ]]; then
  base_dist="$(cd "$ROTLAB_BENCH_BASE_DIST" && pwd)"
  say "2 first frame: baseline $base_dist vs dist/ (B A B A)"
  : >"$OUT/ff-pair.tsv"
  for round in 1 2; do
    for which in base this; do
      d="$ROOT/dist"
      [[ $which == base ]] && d="$base_dist"
      ROTLAB_DIST="$d" node tests/bench/bench.mjs first-frame 2>>"$OUT/ff-pair.log" |
        awk -v w="$which" -F'\t' '$1 == "ROW" { split($4, a, " "); print w "\t" $3 "\t" a[1] }' >>"$OUT/ff-pair.tsv"
    done
  done
  while IFS=$'\t' read -r mode b a; do
    add "2 first frame" "$mode: baseline / this dist/ (B A B A, median)" "$b ms / $a ms = $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2fx", a / b }')" "ROTLAB_BENCH_BASE_DIST=$ROTLAB_BENCH_BASE_DIST ROTLAB_BENCH_ONLY=2 bash tests/bench.sh"
    NOTES+=("first frame ${mode%% *} $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2fx", a / b }') of baseline")
  done < <(awk -F'\t' '
    { k = $2; sub(/: median.*/, "", k); v[$1 SUBSEP k] = v[$1 SUBSEP k] " " $3; keys[k] = 1 }
    function med(s,   n, a, i, j, t) { n = split(s, a, " "); for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }; return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    END { for (k in keys) printf "%s\t%.0f\t%.0f\n", k, med(v["base" SUBSEP k]), med(v["this" SUBSEP k]) }' "$OUT/ff-pair.tsv")
fi

# --- 4 frame cost (offscreen) ----------------------------------------------------------------------
if want 4; then
  say "4 cargo bench --bench render"
  cargo bench --bench render >"$OUT/render.txt" 2>"$OUT/render.log"
  rc=$?
  adapter="$(sed -n 's/^adapter: //p' "$OUT/render.txt")"
  while read -r state cpu gpu; do
    [[ "$state" == scene=* ]] || continue
    add "4 frame cost" "lavapipe 1280x720 $state: cpu + gpu wait" "$cpu + $gpu ms/frame" "cargo bench --bench render"
    [[ "$state" == "scene=euler&part=paths&play=1" ]] && NOTES+=("euler paths frame $cpu+$gpu ms offscreen")
  done <"$OUT/render.txt"
  [[ $rc -eq 0 ]] || add "4 frame cost" "cargo bench --bench render" "FAILED (exit $rc; $OUT/render.log)" "cargo bench --bench render"
  [[ -n "$adapter" ]] && add "4 frame cost" "render bench adapter" "$adapter" "cargo bench --bench render"
fi

# --- 5 math throughput ---------------------------------------------------------------------------
# criterion's "time: [lo mid hi] unit" per batch of 1 M inputs → ns/op.
crit_ns() { # bench name → ns/op (mid estimate)
  awk -v name="math_1M/$1" '
    $1 == name { found = 1 }
    found && /time:/ {
      sub(/.*time: *\[/, ""); split($0, a, " ")
      v = a[3]; u = a[4]
      f = (u == "s") ? 1e9 : (u == "ms") ? 1e6 : (u == "µs" || u == "us") ? 1e3 : 1
      printf "%.2f", v * f / 1e6; exit
    }' "$OUT/math.txt"
}
if want 5; then
  say "5 cargo bench --bench math -- --warm-up-time 1 --measurement-time 2"
  cargo bench --bench math -- --warm-up-time 1 --measurement-time 2 >"$OUT/math.txt" 2>"$OUT/math.log"
  rc=$?
  [[ $rc -eq 0 ]] || add "5 math" "cargo bench --bench math" "FAILED (exit $rc; $OUT/math.log)" "cargo bench --bench math"
  if ! python3 -c 'import scipy' 2>/dev/null; then
    say "pip install scipy"
    python3 -m pip install --quiet scipy >"$OUT/pip.log" 2>&1 || say "pip install scipy failed ($OUT/pip.log)"
  fi
  python3 benches/scipy_compare.py >"$OUT/scipy.txt" 2>"$OUT/scipy.log" ||
    add "5 math" "python3 benches/scipy_compare.py" "FAILED ($OUT/scipy.log)" "python3 benches/scipy_compare.py"
  scipy_ver="$(head -1 "$OUT/scipy.txt" | cut -d, -f1)"
  scipy_ns() { awk -v k="$1" '$1 == k { print $2; exit }' "$OUT/scipy.txt"; }
  for pair in "euler_to_quat_xyz:from_euler(xyz).as_quat" "matrix_to_euler_xyz:from_matrix().as_euler(xyz)"; do
    ours="$(crit_ns "${pair%%:*}")"
    theirs="$(scipy_ns "${pair#*:}")"
    ratio="$(awk -v a="$ours" -v b="$theirs" 'BEGIN { if (a > 0 && b > 0) printf "%.1fx", b / a; else print "n/a" }')"
    add "5 math" "rotlab ${pair%%:*}" "${ours:-n/a} ns/op" "cargo bench --bench math -- --warm-up-time 1 --measurement-time 2"
    add "5 math" "${scipy_ver:-scipy} ${pair#*:}" "${theirs:-n/a} ns/op" "python3 benches/scipy_compare.py"
    add "5 math" "ratio scipy / rotlab (${pair%%:*})" "$ratio" "the two rows above"
    [[ "${pair%%:*}" == euler_to_quat_xyz ]] && NOTES+=("euler→quat ${ours:-?} ns/op, $ratio faster than scipy")
  done
  for b in slerp squad_sample_64_keys; do
    add "5 math" "rotlab $b" "$(crit_ns "$b") ns/op" "cargo bench --bench math -- --warm-up-time 1 --measurement-time 2"
  done
fi

# --- 6 soak (offscreen) ----------------------------------------------------------------------------
if want 6; then
  say "6 cargo test --release --test render -- --ignored soak:: --nocapture (ROTLAB_SOAK_FRAMES=$ROTLAB_SOAK_FRAMES)"
  cargo test --release --test render -- --ignored soak:: --nocapture >"$OUT/soak.txt" 2>"$OUT/soak.log"
  rc=$?
  line="$(grep -E '^soak: RSS after warm-up' "$OUT/soak.txt" | sed 's/^soak: //')"
  cmd="ROTLAB_SOAK_FRAMES=$ROTLAB_SOAK_FRAMES cargo test --release --test render -- --ignored soak:: --nocapture"
  if [[ $rc -eq 0 ]]; then
    add "6 soak" "offscreen $ROTLAB_SOAK_FRAMES frames 96x64 euler paths: PASS" "${line:-?}" "$cmd"
    NOTES+=("offscreen soak PASS ($(grep -oE 'growth [+-][0-9.]+ MB' <<<"$line"))")
  else
    add "6 soak" "offscreen $ROTLAB_SOAK_FRAMES frames 96x64 euler paths: FAIL (exit $rc)" "${line:-see $OUT/soak.txt}" "$cmd"
    NOTES+=("offscreen soak FAIL")
  fi
  js="$(awk -F'\t' '$2 == "6 soak" && $3 ~ /JS heap/ { print $4 }' "$OUT/browser.tsv" 2>/dev/null | grep -oE '\([+-][0-9.]+ MB' | tr -d '(')"
  [[ -n "$js" ]] && NOTES+=("browser soak JS heap $js")
fi

# --- the table -----------------------------------------------------------------------------------
# Sections in order (stable: rows keep their order inside a section).
mapfile -t ROWS < <(printf '%s\n' "${ROWS[@]}" | LC_ALL=C sort -s -t$'\t' -k1,1)
w1=0
w2=0
w3=0
for r in "${ROWS[@]}"; do
  IFS=$'\t' read -r s m v c <<<"$r"
  ((${#s} > w1)) && w1=${#s}
  ((${#m} > w2)) && w2=${#m}
  ((${#v} > w3)) && w3=${#v}
done
echo
printf '%-*s | %-*s | %-*s | %s\n' "$w1" "section" "$w2" "figure" "$w3" "value" "command"
printf '%s\n' "$(printf '%*s' $((w1 + w2 + w3 + 40)) '' | tr ' ' '-')"
for r in "${ROWS[@]}"; do
  IFS=$'\t' read -r s m v c <<<"$r"
  printf '%-*s | %-*s | %-*s | %s\n' "$w1" "$s" "$w2" "$m" "$w3" "$v" "$c"
done
echo
summary="$(IFS=';'; echo "${NOTES[*]:-}")"
echo "summary ($((SECONDS - T0)) s): ${summary//;/; }"
