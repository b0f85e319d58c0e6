#!/usr/bin/env bash
# Build the rotlab web page into a self-contained dist/ (relative paths: serve it from any
# sub-path).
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
      sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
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

# --- cargo build ------------------------------------------------------------------------------
TARGET_DIR="$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null |
  sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p' || true)"
TARGET_DIR="${TARGET_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}}"
CRATE="$(awk -F'"' '/^name = / { print $2; exit }' Cargo.toml)"
WASM_IN="$TARGET_DIR/$TARGET/$PROFILE/${CRATE//-/_}.wasm"

log "cargo build --lib --target $TARGET --profile $PROFILE"
t0=$SECONDS
cargo build --lib --target "$TARGET" --profile "$PROFILE"
log "cargo build took $((SECONDS - t0)) s"
[[ -f "$WASM_IN" ]] || die "cargo did not produce $WASM_IN"

# --- wasm-bindgen (skipped when its input and version are unchanged) --------------------------
BG_OUT="$TARGET_DIR/rotlab-web/bindgen"
STAMP="$BG_OUT/.stamp"
BG_FLAGS=(--target web --out-name rotlab --remove-name-section --no-typescript)
stamp="$(sha256sum "$WASM_IN" | cut -d' ' -f1) $WB_VERSION ${BG_FLAGS[*]}"
if [[ -f "$STAMP" && "$(cat "$STAMP")" == "$stamp" && -f "$BG_OUT/rotlab.js" && -f "$BG_OUT/rotlab_bg.wasm" ]]; then
  log "wasm-bindgen: up to date"
else
  log "wasm-bindgen ${BG_FLAGS[*]}"
  rm -rf "$BG_OUT"
  mkdir -p "$BG_OUT"
  "$WASM_BINDGEN" "${BG_FLAGS[@]}" --out-dir "$BG_OUT" "$WASM_IN"
  printf '%s' "$stamp" >"$STAMP"
fi

# --- assemble dist/ ---------------------------------------------------------------------------
# Staged in the target dir and swapped in, so a failed build never leaves a half-written dist/.
NEW="$TARGET_DIR/rotlab-web/dist.new.$$"
trap 'rm -rf "$NEW"' EXIT
rm -rf "$NEW"
mkdir -p "$NEW/web"
cp index.html "$NEW/"
cp "$BG_OUT/rotlab.js" "$BG_OUT/rotlab_bg.wasm" "$NEW/"
[[ -d "$BG_OUT/snippets" ]] && cp -R "$BG_OUT/snippets" "$NEW/"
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
    'BEGIN { printf "[web/build] %-16s %10d bytes raw (%5.2f MB)  %10d bytes gzip (%5.2f MB)\n", l, r, r / 1e6, g, g / 1e6 }'
}
mapfile -t all_files < <(find "$DIST" -type f | sort)
size_line "rotlab_bg.wasm" "$DIST/rotlab_bg.wasm"
size_line "dist/ total" "${all_files[@]}"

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
