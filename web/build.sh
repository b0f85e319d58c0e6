#!/usr/bin/env bash
# Build the rotlab web page into a self-contained dist/ (relative paths: serve it from any
# sub-path), for publishing. Three size-optimised bundles (the first two as wgpu's own run-wasm
# does); web/loader.js downloads only one:
#   rotlab.js / rotlab_bg.wasm          WebGPU only (`--no-default-features`: no wgpu-core, naga,
#                                       glow) with WebAssembly SIMD: navigator.gpu gives an adapter
#   rotlab-webgl.js / …_bg.wasm         WebGPU + WebGL2 (`--features webgl`) with SIMD: the rest
#   rotlab-webgl-nosimd.js / …_bg.wasm  the same without SIMD, for browsers without it (Safari <
#                                       16.4): every browser that ran the page before still does
# SIMD (`-Ctarget-feature=+simd128`) matters for size: without it epaint's glyph rasterizer
# (vello_cpu on fearless_simd) compiles its wide-vector code as scalar fallbacks, ~2 MB of wasm.
# All build into the one target dir: each feature/flag combination keeps its own dependency
# artifacts, but the rotlab cdylib itself (one file name for all) is recompiled and re-linked
# whenever the previous build was another bundle, so even a no-change run takes ~30 s.
#
#   bash web/build.sh                 build dist/ (what Pages publishes and the tests load)
#   bash web/build.sh --serve [PORT]  the quick local loop: build one bundle and serve it on
#                                     http://127.0.0.1:PORT/ (default 8080)
#
# Publishing (no --serve): beside every file in dist/ it writes NAME.gz (gzip -9) and NAME.br
# (brotli -q 11) for hosts that serve precompressed files, and dist/scenes.json (`rotlab scenes
# --json`, from a native build: the list of scenes the web tests read). It FAILS (exit 1, after
# writing dist/) when one browser path's js + wasm exceeds its gzip budget (BUDGET_* below), so
# no change grows the page unnoticed.
# --serve: only rotlab-webgl (WebGPU + WebGL2 with SIMD, which every current browser runs), with
# the fast profile `wasm-dev` (Cargo.toml: no LTO, parallel and incremental codegen), written to
# $CARGO_TARGET_DIR/rotlab-web/serve/ (dist/ is left as it is); no .gz/.br, no scenes.json, no
# budget check (the sizes are not the published ones). index.html's <meta name="rotlab-bundles">
# tells the loader which bundles a build has.
# CARGO_TARGET_DIR is honoured (e.g. a wasm-only target dir beside the native one).
# ROTLAB_WASM_NAMES=1 also keeps, per bundle, a wasm-bindgen output with the name section in
# $CARGO_TARGET_DIR/rotlab-web/names-<bundle>/ for `twiggy top` / `twiggy dominators`.
#
# Installs what is missing: the wasm32-unknown-unknown target, wasm-bindgen-cli at exactly
# the version of the `wasm-bindgen` crate in Cargo.lock (the two must match), and for publishing
# brotli (the Debian package with root/sudo, else Python's `brotli` from PyPI). No wasm-opt:
# Debian's binaryen breaks the output (see shared/notes/platform.md), and npm's binaryen 132
# (-Oz, -Os) cuts raw size ~11 % but makes the gzip ~3 % larger (measured on the WebGPU bundle).
# Idempotent (wasm-bindgen is skipped by a stamp when its input is unchanged).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

TARGET=wasm32-unknown-unknown

log() { printf '[web/build] %s\n' "$*" >&2; }
warn() { printf '[web/build] warning: %s\n' "$*" >&2; }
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
      sed -n '2,39p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *) die "unknown argument: $1 (try --help)" ;;
  esac
  shift
done

command -v cargo >/dev/null || die "cargo not found (install Rust with rustup)"

# The bundle names are web/policy.js's BUNDLE_NAMES (one `role: 'name',` per line there), the
# one place the loader, this script and the tests take them from.
policy_name() { sed -n "s/^  $1: '\([a-z0-9_-]*\)',\$/\1/p" web/policy.js; }
B_WEBGPU="$(policy_name webgpu)"
B_WEBGL="$(policy_name webgl)"
B_NOSIMD="$(policy_name webglNoSimd)"
[[ -n "$B_WEBGPU" && -n "$B_WEBGL" && -n "$B_NOSIMD" ]] ||
  die "web/policy.js: BUNDLE_NAMES not found (webgpu='$B_WEBGPU' webgl='$B_WEBGL' webglNoSimd='$B_NOSIMD')"

# Publishing builds all three bundles size-first; --serve one bundle, fast to build.
if [[ $serve -eq 1 ]]; then
  PROFILE=wasm-dev
  BUNDLES=("$B_WEBGL")
else
  PROFILE=wasm-release
  BUNDLES=("$B_WEBGPU" "$B_WEBGL" "$B_NOSIMD")
fi
t_start=$SECONDS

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

# --- brotli (publishing only): the CLI, else Python's module; installed if neither --------------
have_py_brotli() { python3 -c 'import brotli' 2>/dev/null; }
if [[ $serve -eq 0 ]] && ! command -v brotli >/dev/null && ! have_py_brotli; then
  sudo_cmd=()
  [[ $EUID -eq 0 ]] || { command -v sudo >/dev/null && sudo -n true 2>/dev/null && sudo_cmd=(sudo -n); }
  if command -v apt-get >/dev/null && { [[ $EUID -eq 0 ]] || [[ ${#sudo_cmd[@]} -gt 0 ]]; }; then
    log "installing brotli (apt)"
    "${sudo_cmd[@]}" apt-get update -qq || true
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq brotli || true
  fi
  if ! command -v brotli >/dev/null && command -v python3 >/dev/null; then
    log "installing brotli (pip)"
    python3 -m pip install -q --user brotli 2>/dev/null ||
      python3 -m pip install -q --user --break-system-packages brotli || true
  fi
  command -v brotli >/dev/null || have_py_brotli ||
    die "brotli is missing: apt-get install brotli (or pip install brotli)"
fi
brotli_file() { # src dst: brotli -q 11 (default window), deterministic
  if command -v brotli >/dev/null; then
    brotli -q 11 -c -- "$1" >"$2"
  else
    python3 -c 'import brotli, sys; sys.stdout.buffer.write(brotli.compress(open(sys.argv[1], "rb").read(), quality=11))' "$1" >"$2"
  fi
}
unbrotli_file() { # src: decompressed to stdout
  if command -v brotli >/dev/null; then
    brotli -d -c -- "$1"
  else
    python3 -c 'import brotli, sys; sys.stdout.buffer.write(brotli.decompress(open(sys.argv[1], "rb").read()))' "$1"
  fi
}

# --- cargo build + wasm-bindgen, once per bundle ----------------------------------------------
TARGET_DIR="$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null |
  sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p' || true)"
TARGET_DIR="${TARGET_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}}"
CRATE="$(awk -F'"' '/^name = / { print $2; exit }' Cargo.toml)"
WASM_IN="$TARGET_DIR/$TARGET/$PROFILE/${CRATE//-/_}.wasm"
if [[ $serve -eq 1 ]]; then
  DIST="$TARGET_DIR/rotlab-web/serve"
  BINDGEN_DIR="$TARGET_DIR/rotlab-web/bindgen-dev"
else
  DIST="$ROOT/dist"
  BINDGEN_DIR="$TARGET_DIR/rotlab-web/bindgen"
fi

# Each bundle (BUNDLES, above): name (wasm-bindgen --out-name), cargo feature flags, WebAssembly
# SIMD or not.
declare -A BUNDLE_FEATURES=(
  ["$B_WEBGPU"]="--no-default-features"
  ["$B_WEBGL"]="--no-default-features --features webgl"
  ["$B_NOSIMD"]="--no-default-features --features webgl"
)
declare -A BUNDLE_SIMD=(["$B_WEBGPU"]=1 ["$B_WEBGL"]=1 ["$B_NOSIMD"]=0)
# The SIMD flag goes in through the wasm target's rustflags; RUSTFLAGS would override those.
WASM_RUSTFLAGS_VAR=CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS
[[ -z "${RUSTFLAGS:-}${CARGO_ENCODED_RUSTFLAGS:-}" ]] ||
  die "unset RUSTFLAGS / CARGO_ENCODED_RUSTFLAGS (they would drop the per-bundle SIMD flag); use $WASM_RUSTFLAGS_VAR"
# The published bundles' size flags (unstable rustc options, taken on stable with RUSTC_BOOTSTRAP=1
# for these builds alone): web/size-flags.sh says what each saves and why it is safe.
# shellcheck source=web/size-flags.sh
source "$ROOT/web/size-flags.sh"
size_env=() size_flags=""
if [[ $serve -eq 0 ]]; then
  wasm_size_flags_check || die "the published bundles need the size flags (web/size-flags.sh)"
  size_env=(RUSTC_BOOTSTRAP=1)
  size_flags="${WASM_SIZE_RUSTFLAGS[*]}"
fi
has_simd() { # wasm file: does its target_features section list +simd128?
  LC_ALL=C grep -qaP '\+\x07simd128' "$1"
}

build_bundle() { # name: cargo build, then wasm-bindgen into $BINDGEN_DIR-<name>/
  local name="$1" t0=$SECONDS rustflags="${!WASM_RUSTFLAGS_VAR:-}"
  local -a features
  read -r -a features <<<"${BUNDLE_FEATURES[$name]}"
  if [[ ${BUNDLE_SIMD[$name]} -eq 1 ]]; then rustflags="${rustflags:+$rustflags }-Ctarget-feature=+simd128"; fi
  [[ -z $size_flags ]] || rustflags="${rustflags:+$rustflags }$size_flags"
  # The cdylib only here (Cargo.toml's [lib] is an rlib): native builds link no shared library.
  log "$name: ${size_env[*]}${size_env:+ }$WASM_RUSTFLAGS_VAR='$rustflags' cargo rustc --lib --crate-type cdylib --target $TARGET --profile $PROFILE ${features[*]}"
  env "${size_env[@]}" "$WASM_RUSTFLAGS_VAR=$rustflags" cargo rustc --lib --crate-type cdylib --target "$TARGET" --profile "$PROFILE" "${features[@]}"
  log "$name: cargo build took $((SECONDS - t0)) s"
  # All bundles share the uplifted $WASM_IN: take it now, before the next build overwrites it.
  [[ -f "$WASM_IN" ]] || die "cargo did not produce $WASM_IN"
  if [[ ${BUNDLE_SIMD[$name]} -eq 1 ]] && ! has_simd "$WASM_IN"; then
    die "$name: built without simd128 (are rustflags overridden in a .cargo/config?)"
  fi
  if [[ ${BUNDLE_SIMD[$name]} -eq 0 ]] && has_simd "$WASM_IN"; then
    die "$name: built with simd128, but it is the bundle for browsers without SIMD ($WASM_RUSTFLAGS_VAR?)"
  fi

  # wasm-bindgen, skipped when its input, version and flags are unchanged.
  local out="$BINDGEN_DIR-$name" stamp
  local -a flags=(--target web --out-name "$name" --no-typescript)
  # Published bundles drop the name section (size); the local one keeps it for readable stacks.
  [[ $serve -eq 1 ]] || flags+=(--remove-name-section)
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
  if [[ "${ROTLAB_WASM_NAMES:-0}" == 1 ]]; then # for twiggy: same output, names kept
    local names="$TARGET_DIR/rotlab-web/names-$name"
    rm -rf "$names"
    "$WASM_BINDGEN" --target web --out-name "$name" --no-typescript --out-dir "$names" "$WASM_IN"
    log "$name: name section kept in ${names}/${name}_bg.wasm"
  fi
}

t_all=$SECONDS
for b in "${BUNDLES[@]}"; do build_bundle "$b"; done
log "${#BUNDLES[@]} bundles built in $((SECONDS - t_all)) s"

# --- reveal.js (web/reveal-example.html) ------------------------------------------------------
REVEAL_VERSION=6.0.2
REVEAL_INTEGRITY='sha512-JYIg5D9aoxoaLeb84O+OvAwsKWdIavVgEDScxtYEXFCT6t6TQrhNtSgogcjdCpdLsWglhJn3zyE3fUOwiH5KEg=='
reveal_js() { # dest dir: reveal.js's player, styles and licence, from the npm tarball (kept in the target dir)
  local cache="$TARGET_DIR/rotlab-web/npm" tgz got tmp
  tgz="$cache/reveal.js-$REVEAL_VERSION.tgz"
  if [[ ! -f "$tgz" ]]; then
    command -v npm >/dev/null || return 1
    mkdir -p "$cache"
    (cd "$cache" && npm pack --silent "reveal.js@$REVEAL_VERSION" >/dev/null) || return 1
  fi
  got="sha512-$(openssl dgst -sha512 -binary "$tgz" | base64 -w0)"
  if [[ "$got" != "$REVEAL_INTEGRITY" ]]; then
    rm -f "$tgz"
    warn "reveal.js-$REVEAL_VERSION.tgz: integrity $got, expected $REVEAL_INTEGRITY"
    return 1
  fi
  tmp="$(mktemp -d)"
  tar -xzf "$tgz" -C "$tmp" || { rm -rf "$tmp"; return 1; }
  # The white theme and the notes plugin too: what `rotlab deck export --to revealjs` links.
  mkdir -p "$1/dist/theme" "$1/dist/plugin"
  cp "$tmp/package/dist/reveal.js" "$tmp/package/dist/reveal.css" "$tmp/package/dist/reset.css" "$1/dist/" &&
    cp "$tmp/package/dist/theme/white.css" "$1/dist/theme/" &&
    cp "$tmp/package/dist/plugin/notes.js" "$1/dist/plugin/" &&
    cp "$tmp/package/LICENSE" "$1/"
  local rc=$?
  rm -rf "$tmp"
  return $rc
}

# --- assemble dist/ ---------------------------------------------------------------------------
# Staged in the target dir and swapped in, so a failed build never leaves a half-written dist/.
NEW="$TARGET_DIR/rotlab-web/dist.new.$$"
trap 'rm -rf "$NEW"' EXIT
rm -rf "$NEW"
mkdir -p "$NEW/web"
cp index.html "$NEW/"
for b in "${BUNDLES[@]}"; do
  out="$BINDGEN_DIR-$b"
  cp "$out/$b.js" "$out/${b}_bg.wasm" "$NEW/"
  # Inline-JS snippets are named by content hash: the bundles' trees merge without clashes.
  if [[ -d "$out/snippets" ]]; then cp -R "$out/snippets" "$NEW/"; fi
done
# Page assets: everything in web/ except build tooling and docs.
find web -maxdepth 1 -type f ! -name '*.sh' ! -name '*.md' ! -name '.*' -exec cp {} "$NEW/web/" \;
# The example decks and the lecture as a deck (docs/decks/, the latter generated): a short
# `#deck=@decks/NAME.rotlab.json` link plays one.
mkdir -p "$NEW/decks"
cp docs/decks/*.rotlab.json "$NEW/decks/"
# The licences of the fonts inside the wasm (their name tables only name them and point here).
mkdir -p "$NEW/licenses"
cp src/fonts/*.txt "$NEW/licenses/"
# Which bundles this build has, for the loader (web/loader.js reads the tag).
bundles_meta="<meta name=\"rotlab-bundles\" content=\"${BUNDLES[*]}\">"
grep -q '<meta name="rotlab-bundles" content="[^"]*">' "$NEW/index.html" ||
  die 'index.html has no <meta name="rotlab-bundles" content="…"> (web/loader.js needs it)'
sed -i "s|<meta name=\"rotlab-bundles\" content=\"[^\"]*\">|$bundles_meta|" "$NEW/index.html"

if [[ $serve -eq 0 ]]; then
  # The list of scenes, from the registry itself (the web tests and tools read it from here).
  log "scenes.json: cargo run --bin rotlab -- scenes --json (native; a full build the first time)"
  cargo run --bin rotlab -- scenes --json >"$NEW/scenes.json" || die "rotlab scenes --json failed"
  # The posters an embed shows before its first frame (web/figure.js): each scene's default embed
  # and every embed of the example pages, light and dark, 1× and 2×, by the headless renderer.
  # WebP where cwebp is installed (tests/run.sh installs it), else PNG. Without a GPU adapter
  # (no lavapipe) the embeds show their skeletons instead: a warning, not a failure.
  t_posters=$SECONDS
  if cargo run --quiet --bin rotlab -- posters --out "$NEW/posters" web/*.html; then
    if command -v cwebp >/dev/null; then
      for f in "$NEW"/posters/*.png; do
        cwebp -quiet -q 80 -m 4 "$f" -o "${f%.png}.webp" && rm "$f" || die "cwebp $f failed"
      done
      sed -i 's/\.png"/.webp"/' "$NEW/posters/index.json"
    else
      warn "cwebp not found (Debian: apt-get install webp): the posters stay PNG"
    fi
    log "posters: $(find "$NEW/posters" -type f ! -name index.json | wc -l) files, $(du -sk "$NEW/posters" | cut -f1) KB, in $((SECONDS - t_posters)) s"
  else
    rm -rf "$NEW/posters"
    warn "rotlab posters failed (no GPU adapter? Debian: apt-get install mesa-vulkan-drivers): embeds show their skeletons until live"
  fi
  # reveal.js for web/reveal-example.html, from npm, pinned by version and integrity: it lives
  # beside the page (dist/web/reveal.js/, with its MIT licence), so nothing is fetched from
  # elsewhere at run time. Without npm the example page is left out.
  if reveal_js "$NEW/web/reveal.js"; then
    log "reveal.js $REVEAL_VERSION: $(du -sk "$NEW/web/reveal.js" | cut -f1) KB in web/reveal.js/"
  else
    rm -rf "$NEW/web/reveal.js" "$NEW/web/reveal-example.html" "$NEW/web/reveal-example.js" "$NEW/web/reveal-example.css"
    warn "no reveal.js (npm pack reveal.js@$REVEAL_VERSION failed): web/reveal-example.html left out"
  fi
fi

# Precompressed copies beside every file (publishing only: python's http.server, which --serve
# uses, does not send them). Reused from the current dist/ when the file there is
# byte-identical (brotli -q 11 takes ~5-10 s per MB of wasm here); new ones are made one job per
# core, each checked by decompressing it back.
precompress() { # file: writes file.gz and file.br, or fails
  gzip -9 -n -c -- "$1" >"$1.gz"
  brotli_file "$1" "$1.br"
  gzip -d -c -- "$1.gz" | cmp -s - "$1" || { printf '%s.gz does not decompress to it\n' "$1" >&2; return 1; }
  unbrotli_file "$1.br" | cmp -s - "$1" || { printf '%s.br does not decompress to it\n' "$1" >&2; return 1; }
}
precompress_all() {
  local f rel t_zip=$SECONDS zip_jobs made=0
  local -a plain_files zip_pids=()
  # Not the posters: WebP and PNG are compressed already.
  mapfile -t plain_files < <(find "$NEW" -type f ! -name '*.webp' ! -name '*.png' | sort)
  zip_jobs="$(nproc 2>/dev/null || echo 2)"
  for f in "${plain_files[@]}"; do
    rel="${f#"$NEW"/}"
    if [[ -f "$DIST/$rel.gz" && -f "$DIST/$rel.br" ]] && cmp -s "$f" "$DIST/$rel"; then
      cp "$DIST/$rel.gz" "$DIST/$rel.br" "$(dirname "$f")/"
      continue
    fi
    precompress "$f" &
    zip_pids+=($!)
    made=$((made + 1))
    if [[ ${#zip_pids[@]} -ge $zip_jobs ]]; then
      wait "${zip_pids[0]}" || die "precompressing failed (see above)"
      zip_pids=("${zip_pids[@]:1}")
    fi
  done
  for f in "${zip_pids[@]}"; do wait "$f" || die "precompressing failed (see above)"; done
  log "precompressed $made of ${#plain_files[@]} files (.gz, .br; the rest reused) in $((SECONDS - t_zip)) s"
}
[[ $serve -eq 1 ]] || precompress_all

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
  log "${DIST#"$ROOT"/}/ unchanged"
else
  OLD="$TARGET_DIR/rotlab-web/dist.old.$$"
  rm -rf "$OLD"
  [[ -d "$DIST" ]] && mv "$DIST" "$OLD"
  mv "$NEW" "$DIST"
  rm -rf "$OLD"
  log "${DIST#"$ROOT"/}/ updated"
fi
trap - EXIT

# --- --serve: sizes (not the published ones: no budget), then the server --------------------------
if [[ $serve -eq 1 ]]; then
  for b in "${BUNDLES[@]}"; do
    log "$b (js+wasm, profile $PROFILE): $(($(stat -c %s "$DIST/$b.js") + $(stat -c %s "$DIST/${b}_bg.wasm"))) bytes raw"
  done
  log "built in $((SECONDS - t_start)) s (for publishing, with the page-weight budget: bash web/build.sh)"
  command -v python3 >/dev/null || die "python3 is needed for --serve"
  python3 -m http.server "$port" --bind 127.0.0.1 --directory "$DIST" &
  server_pid=$!
  trap 'kill "$server_pid" 2>/dev/null || true' INT TERM EXIT
  # Streaming compile needs .wasm served as application/wasm (python's mimetypes knows it, but
  # a local mime.types could differ): check what the server actually sends.
  ctype=""
  for _ in $(seq 50); do
    kill -0 "$server_pid" 2>/dev/null || die "the server did not start (is port $port in use?)"
    ctype="$(python3 - "$port" "${BUNDLES[0]}_bg.wasm" <<'PY' 2>/dev/null || true
import sys, urllib.request
req = urllib.request.Request(f"http://127.0.0.1:{sys.argv[1]}/{sys.argv[2]}", method="HEAD")
print(urllib.request.urlopen(req, timeout=1).headers.get("Content-Type", ""))
PY
)"
    [[ -n "$ctype" ]] && break
    sleep 0.2
  done
  if [[ "$ctype" == application/wasm* ]]; then
    log "${BUNDLES[0]}_bg.wasm is served as $ctype"
  else
    log "warning: ${BUNDLES[0]}_bg.wasm is served as '${ctype:-?}', not application/wasm (slower, non-streaming load)"
  fi
  echo "[web/build] serving ${DIST#"$ROOT"/}/ at http://127.0.0.1:$port/ (Ctrl-C to stop)"
  wait "$server_pid"
  exit 0
fi


# --- sizes and budgets -------------------------------------------------------------------------
# What one browser path downloads (js + wasm), gzip -9 as a host compresses on the fly (the .gz
# beside it is the same bytes). Budgets are the enforced limits (bytes, gzip): the sizes reached
# on 2026-12-16 (1.217 / 1.862 / 2.118 MB) plus ~2 % room; issue 16's goals are 1.0 / 1.5 /
# 1.8 MB. Lower them as the page shrinks, never raise them to let a change through unnoticed.
# Raised once, on 2026-12-21, for the guided layer (issue 25: the exercise engine with its 29
# exercises and checker, the route, the glossary and their texts in the page), measured at
# +74 KB gzip on every path: 1.313 / 1.960 / 2.218 MB, plus ~1 % room.
# Raised on 2026-12-24 by the measured cost of issue 34 (grades a course can trust, the step
# bar, touch scrolling, per-step captions, every wrong answer's reason), +14.4 KB gzip on the
# WebGPU path after a cut of 3.1 KB (progress in one map): 1.334 MB, with 3 KB room on each path.
# Issue 32 takes them down to its goals (1.150 MB on WebGPU); nothing else raises them.
# Lowered on 2026-12-24 to what was left after the page's build kept only log::error! (-5.3 KB
# gzip on WebGPU) paid for views that are not drawn again when unchanged (+0.5 KB): 1.332 /
# 1.978 / 2.236 MB, plus ~1 KB room.
# Lowered on 2026-12-24 when the wasm became a cdylib alone (Cargo.toml's [lib] an rlib, this
# script asking `cargo rustc --crate-type cdylib`): built beside an rlib, rotlab's public items
# stayed exported and fat LTO kept them, -80.0 KB gzip (-16.7 % raw) on WebGPU: 1.252 / 1.886 /
# 2.112 MB, plus ~1 KB room.
# Held on 2026-12-25 while decks came to the page: the player (+7.4 KB gzip on WebGPU; the
# browser inflates and parses a deck, web/deck.js) and the editor (+5.8 KB; the browser deflates
# its links) were paid for by the exercises' JSON leaving serde_json for the deck's small tree
# (-13.1 KB; the browser parses the saved progress) and one copy of egui's menu code (-0.8 KB).
# Lowered on 2026-12-25 by the published bundles' size flags (web/size-flags.sh: no panic
# locations, derived Debug shallow; -48.8 KB gzip on WebGPU, ~-100 KB on the two WebGL2 paths)
# and three small sorts without std's sort code (-1.5 KB): 1.203 / 1.784 / 2.021 MB, plus ~1 KB
# room. Issue 32's goals are printed beside them (GOAL_*: gzip and brotli, 0 = none): the two
# WebGL2 paths are inside theirs, the WebGPU path not yet.
BUDGET_WEBGPU=1203700
BUDGET_WEBGL=1785000
BUDGET_NOSIMD=2022200
GOAL_WEBGPU_GZ=1150000 GOAL_WEBGPU_BR=900000
GOAL_WEBGL_GZ=0 GOAL_WEBGL_BR=1450000
GOAL_NOSIMD_GZ=0 GOAL_NOSIMD_BR=1550000
# Files without precompressed copies (the WebP/PNG posters) are served as they are.
gz_size() { if [[ -f "$1.gz" ]]; then stat -c %s "$1.gz"; else stat -c %s "$1"; fi; }
br_size() { if [[ -f "$1.br" ]]; then stat -c %s "$1.br"; else stat -c %s "$1"; fi; }
size_line() { # label, files...
  local label="$1" raw=0 gz=0 br=0 f
  shift
  for f in "$@"; do
    raw=$((raw + $(stat -c %s "$f")))
    gz=$((gz + $(gz_size "$f")))
    br=$((br + $(br_size "$f")))
  done
  awk -v l="$label" -v r="$raw" -v g="$gz" -v b="$br" 'BEGIN {
    printf "[web/build] %-30s %9d raw (%5.2f MB)  %8d gzip (%5.3f MB)  %8d brotli (%5.3f MB)\n", l, r, r / 1e6, g, g / 1e6, b, b / 1e6
  }'
}
over=()
budget_line() { # label, budget bytes (gzip), goal gzip, goal brotli (0: none), files...
  local label="$1" budget="$2" goal_gz="$3" goal_br="$4" gz=0 br=0 f verdict
  shift 4
  for f in "$@"; do
    gz=$((gz + $(gz_size "$f")))
    br=$((br + $(br_size "$f")))
  done
  if [[ $gz -le $budget ]]; then verdict="ok, $((budget - gz)) bytes to spare"; else verdict="OVER by $((gz - budget)) bytes"; over+=("$label"); fi
  awk -v l="$label" -v g="$gz" -v b="$budget" -v br="$br" -v v="$verdict" -v gg="$goal_gz" -v gb="$goal_br" '
    function goal(size, at, unit) {
      if (at <= 0) return ""
      return sprintf("%s %.3f MB", unit, at / 1e6) (size <= at ? " met" : sprintf(": %d bytes to go", size - at))
    }
    BEGIN {
      a = goal(g, gg, "gzip"); c = goal(br, gb, "brotli")
      printf "[web/build] %-30s %5.3f MB gzip (brotli %5.3f MB), budget %5.3f MB: %s; goal %s\n", l, g / 1e6, br / 1e6, b / 1e6, v, a (a != "" && c != "" ? "; " : "") c
    }'
}
mapfile -t all_files < <(find "$DIST" -type f ! -name '*.gz' ! -name '*.br' | sort)
for b in "${BUNDLES[@]}"; do
  size_line "${b}_bg.wasm" "$DIST/${b}_bg.wasm"
  size_line "$b.js" "$DIST/$b.js"
  size_line "$b (js+wasm)" "$DIST/$b.js" "$DIST/${b}_bg.wasm"
done
size_line "dist/ total (without .gz/.br)" "${all_files[@]}"
log "dist/ with .gz/.br: $(du -sb "$DIST" | cut -f1) bytes"
budget_line "WebGPU path (js+wasm)" "$BUDGET_WEBGPU" "$GOAL_WEBGPU_GZ" "$GOAL_WEBGPU_BR" "$DIST/$B_WEBGPU.js" "$DIST/${B_WEBGPU}_bg.wasm"
budget_line "WebGL2 path (js+wasm)" "$BUDGET_WEBGL" "$GOAL_WEBGL_GZ" "$GOAL_WEBGL_BR" "$DIST/$B_WEBGL.js" "$DIST/${B_WEBGL}_bg.wasm"
budget_line "no-SIMD path (js+wasm)" "$BUDGET_NOSIMD" "$GOAL_NOSIMD_GZ" "$GOAL_NOSIMD_BR" "$DIST/$B_NOSIMD.js" "$DIST/${B_NOSIMD}_bg.wasm"
[[ ${#over[@]} -eq 0 ]] || die "page-weight budget exceeded: ${over[*]} (see above; the budgets are in web/build.sh)"
log "built in $((SECONDS - t_start)) s"
