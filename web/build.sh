#!/usr/bin/env bash
# Build the rotlab web page into a self-contained dist/ (relative paths: serve it from any
# sub-path). Two bundles, as wgpu's own run-wasm does; web/loader.js downloads only one:
#   rotlab.js / rotlab_bg.wasm                WebGPU only (`--no-default-features`: no wgpu-core,
#                                             naga, glow), for browsers whose navigator.gpu
#                                             gives an adapter
#   rotlab-webgl.js / rotlab-webgl_bg.wasm    WebGPU + WebGL2 fallback (`--features webgl`)
# Both build into the one target dir (the feature change rebuilds wgpu, egui-wgpu, eframe and
# rotlab; each keeps its own artifacts, so a rebuild of an unchanged bundle is a no-op).
#
#   bash web/build.sh                 build dist/
#   bash web/build.sh --serve [PORT]  build, then serve dist/ on http://127.0.0.1:PORT/ (default 8080)
#
# Installs what is missing: the wasm32-unknown-unknown target, and wasm-bindgen-cli at exactly
# the version of the `wasm-bindgen` crate in Cargo.lock (the two must match). No wasm-opt:
# Debian's binaryen breaks the output (see shared/notes/platform.md).
# Idempotent; quick when nothing changed (cargo's no-op build, wasm-bindgen skipped by a stamp).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

TARGET=wasm32-unknown-unknown
PROFILE=wasm-release
DIST="$ROOT/dist"

log() { printf '[web/build] %s\n' "$*" >&2; }
die() { printf '[web/build] error: %s\n' "$*" >&2; exit 1; }

serve=0
port=8080
while [[ $# -gt 0 ]]; do
  case "$1" in
    --serve)
      serve=1
      if [[ $# -gt 1 && "$2" =~ ^[0-9]+$ ]]; then port="$2"; shift; fi
      ;;
    -h|--help)
      sed -n '2,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *) die "unknown argument: $1 (try --help)" ;;
  esac
  shift
done

command -v cargo >/dev/null || die "cargo not found (install Rust with rustup)"

# --- wasm32 target ----------------------------------------------------------------------------
sysroot="$(rustc --print sysroot)"
if [[ ! -d "$sysroot/lib/rustlib/$TARGET" ]]; then
  command -v rustup >/dev/null || die "the $TARGET target is missing and rustup is not available"
  log "installing the $TARGET target"
  rustup target add "$TARGET"
fi

# --- wasm-bindgen-cli, same version as the wasm-bindgen crate in Cargo.lock -------------------
# The lockfile is the source of truth; parse it without network access.
[[ -f Cargo.lock ]] || cargo generate-lockfile
mapfile -t wb_versions < <(awk '
  /^\[\[package\]\]/ { name = "" }
  /^name = /         { name = $3; gsub(/"/, "", name) }
  /^version = / && name == "wasm-bindgen" { v = $3; gsub(/"/, "", v); print v }
' Cargo.lock | sort -u)
if [[ ${#wb_versions[@]} -ne 1 ]]; then
  die "expected exactly one wasm-bindgen version in Cargo.lock, found: ${wb_versions[*]:-none}"
fi
WB_VERSION="${wb_versions[0]}"

CARGO_BIN="${CARGO_HOME:-$HOME/.cargo}/bin"
wasm_bindgen_version() { # prints the version of the given wasm-bindgen binary, or nothing
  "$1" --version 2>/dev/null | awk '{ print $2 }' || true
}
WASM_BINDGEN=""
for candidate in "$(command -v wasm-bindgen || true)" "$CARGO_BIN/wasm-bindgen"; do
  if [[ -n "$candidate" && -x "$candidate" && "$(wasm_bindgen_version "$candidate")" == "$WB_VERSION" ]]; then
    WASM_BINDGEN="$candidate"
    break
  fi
done
if [[ -z "$WASM_BINDGEN" ]]; then
  have=""
  if command -v wasm-bindgen >/dev/null; then have="$(wasm_bindgen_version "$(command -v wasm-bindgen)")"; fi
  log "installing wasm-bindgen-cli $WB_VERSION (found: ${have:-none}); this takes ~5 min"
  # Not --locked: a version pinned in its lockfile is not served by every registry mirror.
  cargo install wasm-bindgen-cli --version "$WB_VERSION"
  WASM_BINDGEN="$CARGO_BIN/wasm-bindgen"
  [[ "$(wasm_bindgen_version "$WASM_BINDGEN")" == "$WB_VERSION" ]] ||
    die "$WASM_BINDGEN is not version $WB_VERSION after cargo install"
fi

# --- cargo build + wasm-bindgen, once per bundle ----------------------------------------------
TARGET_DIR="$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null |
  sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p' || true)"
TARGET_DIR="${TARGET_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}}"
CRATE="$(awk -F'"' '/^name = / { print $2; exit }' Cargo.toml)"
WASM_IN="$TARGET_DIR/$TARGET/$PROFILE/${CRATE//-/_}.wasm"

# name (wasm-bindgen --out-name) and cargo feature flags of each bundle.
BUNDLES=(rotlab rotlab-webgl)
declare -A BUNDLE_FEATURES=(
  [rotlab]="--no-default-features"
  [rotlab-webgl]="--no-default-features --features webgl"
)

build_bundle() { # name: cargo build, then wasm-bindgen into $TARGET_DIR/rotlab-web/bindgen-<name>/
  local name="$1" t0=$SECONDS
  local -a features
  read -r -a features <<<"${BUNDLE_FEATURES[$name]}"
  log "$name: cargo build --lib --target $TARGET --profile $PROFILE ${features[*]}"
  cargo build --lib --target "$TARGET" --profile "$PROFILE" "${features[@]}"
  log "$name: cargo build took $((SECONDS - t0)) s"
  # Both bundles share the uplifted $WASM_IN (cargo re-links it on every build, fresh or not):
  # take it now, before the next bundle's build overwrites it.
  [[ -f "$WASM_IN" ]] || die "cargo did not produce $WASM_IN"

  # wasm-bindgen, skipped when its input, version and flags are unchanged.
  local out="$TARGET_DIR/rotlab-web/bindgen-$name" stamp
  local -a flags=(--target web --out-name "$name" --remove-name-section --no-typescript)
  stamp="$(sha256sum "$WASM_IN" | cut -d' ' -f1) $WB_VERSION ${flags[*]}"
  if [[ -f "$out/.stamp" && "$(cat "$out/.stamp")" == "$stamp" && -f "$out/$name.js" && -f "$out/${name}_bg.wasm" ]]; then
    log "$name: wasm-bindgen up to date"
  else
    log "$name: wasm-bindgen ${flags[*]}"
    rm -rf "$out"
    mkdir -p "$out"
    "$WASM_BINDGEN" "${flags[@]}" --out-dir "$out" "$WASM_IN"
    printf '%s' "$stamp" >"$out/.stamp"
  fi
}

t_all=$SECONDS
for b in "${BUNDLES[@]}"; do build_bundle "$b"; done
log "both bundles built in $((SECONDS - t_all)) s"

# --- assemble dist/ ---------------------------------------------------------------------------
# Staged in the target dir and swapped in, so a failed build never leaves a half-written dist/.
NEW="$TARGET_DIR/rotlab-web/dist.new.$$"
trap 'rm -rf "$NEW"' EXIT
rm -rf "$NEW"
mkdir -p "$NEW/web"
cp index.html "$NEW/"
for b in "${BUNDLES[@]}"; do
  out="$TARGET_DIR/rotlab-web/bindgen-$b"
  cp "$out/$b.js" "$out/${b}_bg.wasm" "$NEW/"
  # Inline-JS snippets are named by content hash: the two bundles' trees merge without clashes.
  if [[ -d "$out/snippets" ]]; then cp -R "$out/snippets" "$NEW/"; fi
done
# Page assets: everything in web/ except build tooling and docs.
find web -maxdepth 1 -type f ! -name '*.sh' ! -name '*.md' ! -name '.*' -exec cp {} "$NEW/web/" \;

# Every URL in index.html must be relative and exist in dist/ (catches a renamed or missing asset).
bad=()
while IFS= read -r ref; do
  case "$ref" in
    data:* | \#*) continue ;;
    /* | *://*) bad+=("$ref (not relative)") ;;
    *) [[ -f "$NEW/${ref%%[?#]*}" ]] || bad+=("$ref (missing)") ;;
  esac
done < <(grep -oE '(src|href)="[^"]*"' index.html | sed -E 's/^(src|href)="//; s/"$//')
[[ ${#bad[@]} -eq 0 ]] || die "index.html refers to: ${bad[*]}"

if [[ -d "$DIST" ]] && diff -rq "$NEW" "$DIST" >/dev/null 2>&1; then
  rm -rf "$NEW"
  log "dist/ unchanged"
else
  OLD="$TARGET_DIR/rotlab-web/dist.old.$$"
  rm -rf "$OLD"
  [[ -d "$DIST" ]] && mv "$DIST" "$OLD"
  mv "$NEW" "$DIST"
  rm -rf "$OLD"
  log "dist/ updated"
fi
trap - EXIT

# --- sizes ------------------------------------------------------------------------------------
size_line() { # label, files...
  local label="$1" raw=0 gz=0 f
  shift
  for f in "$@"; do
    raw=$((raw + $(stat -c %s "$f")))
    gz=$((gz + $(gzip -9 -c "$f" | wc -c)))
  done
  awk -v l="$label" -v r="$raw" -v g="$gz" \
    'BEGIN { printf "[web/build] %-22s %10d bytes raw (%5.2f MB)  %10d bytes gzip (%5.2f MB)\n", l, r, r / 1e6, g, g / 1e6 }'
}
budget_line() { # label, budget in MB (gzip), files...: what one browser path downloads
  local label="$1" budget="$2" gz=0 f
  shift 2
  for f in "$@"; do gz=$((gz + $(gzip -9 -c "$f" | wc -c))); done
  awk -v l="$label" -v g="$gz" -v b="$budget" 'BEGIN {
    printf "[web/build] %-22s %5.2f MB gzip, budget %.1f MB: %s\n", l, g / 1e6, b, (g <= b * 1e6 ? "ok" : "OVER")
  }'
}
mapfile -t all_files < <(find "$DIST" -type f | sort)
for b in "${BUNDLES[@]}"; do
  size_line "${b}_bg.wasm" "$DIST/${b}_bg.wasm"
  size_line "$b.js" "$DIST/$b.js"
  size_line "$b (js+wasm)" "$DIST/$b.js" "$DIST/${b}_bg.wasm"
done
size_line "dist/ total" "${all_files[@]}"
budget_line "WebGPU path (js+wasm)" 1.2 "$DIST/rotlab.js" "$DIST/rotlab_bg.wasm"
budget_line "WebGL2 path (js+wasm)" 1.8 "$DIST/rotlab-webgl.js" "$DIST/rotlab-webgl_bg.wasm"

if [[ $serve -eq 1 ]]; then
  command -v python3 >/dev/null || die "python3 is needed for --serve"
  python3 -m http.server "$port" --bind 127.0.0.1 --directory "$DIST" &
  server_pid=$!
  trap 'kill "$server_pid" 2>/dev/null || true' INT TERM EXIT
  # Streaming compile needs .wasm served as application/wasm (python's mimetypes knows it, but
  # a local mime.types could differ): check what the server actually sends.
  ctype=""
  for _ in $(seq 50); do
    kill -0 "$server_pid" 2>/dev/null || die "the server did not start (is port $port in use?)"
    ctype="$(python3 - "$port" <<'PY' 2>/dev/null || true
import sys, urllib.request
req = urllib.request.Request(f"http://127.0.0.1:{sys.argv[1]}/rotlab_bg.wasm", method="HEAD")
print(urllib.request.urlopen(req, timeout=1).headers.get("Content-Type", ""))
PY
)"
    [[ -n "$ctype" ]] && break
    sleep 0.2
  done
  if [[ "$ctype" == application/wasm* ]]; then
    log "rotlab_bg.wasm is served as $ctype"
  else
    log "warning: rotlab_bg.wasm is served as '${ctype:-?}', not application/wasm (slower, non-streaming load)"
  fi
  echo "[web/build] serving dist/ at http://127.0.0.1:$port/ (Ctrl-C to stop)"
  wait "$server_pid"
fi
