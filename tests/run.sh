#!/usr/bin/env bash
# The rotlab test command:  bash tests/run.sh
#
# Installs what is missing, then runs these suites in order and prints one summary line each,
# ending with exactly "N passed, N failed" (suites); exits non-zero if any suite failed.
#
#   fmt      cargo fmt --check
#   clippy   cargo clippy --all-targets -- -D warnings
#   test     cargo test --no-fail-fast (math, naga shader validation, lavapipe golden renders),
#            with ROTLAB_REQUIRE_GPU=1: no GPU adapter fails the golden tests instead of skipping
#   wasm     bash web/build.sh (dist/), beside clippy, test, desktop and fuzz (its log printed
#            after them)
#   desktop  xvfb-run: target/debug/rotlab must keep its window up for 8 s; screenshot; with no
#            GPU adapter it must exit 1 with a clear message
#   fuzz     bash tests/fuzz.sh: libFuzzer, each target ROTLAB_FUZZ_SECONDS (30) s; any crash fails
#   e2e      tests/e2e: first the loader's policy (web/policy.js) as table tests, no browser
#            (policy.test.mjs); then against dist/: headless Chromium, WebGPU and WebGL2 (e2e.test.mjs,
#            embeds.test.mjs), touch at phone and tablet sizes (touch.test.mjs), exercises answered through the page
#            (guided.test.mjs); then the core set (core.mjs) in Firefox ESR, WebGPU headless and
#            WebGL2 headed under Xvfb (firefox.test.mjs), and in WebKitGTK's MiniBrowser, WebGL2
#            under Xvfb (webkit.test.mjs); prints each engine's version, backend and test count,
#            and each file's wall time
#   actions  actionlint on .github/workflows (go-installs actionlint v1.7.12 if missing)
#
# ROTLAB_SKIP=e2e,desktop skips suites (comma or space separated) for quick local runs.
# Screenshots and per-suite logs go to tests/artifacts/ (gitignored).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

ARTIFACTS="$ROOT/tests/artifacts"
LOGS="$ARTIFACTS/logs"
mkdir -p "$LOGS"

ALL_SUITES=(fmt clippy test wasm e2e desktop fuzz actions)
APT_PACKAGES_TEST=(mesa-vulkan-drivers libvulkan1)
APT_PACKAGES_E2E=(chromium mesa-vulkan-drivers libvulkan1 firefox-esr webkit2gtk-driver libwebkit2gtk-4.1-0 libgl1-mesa-dri xvfb xauth)
APT_PACKAGES_DESKTOP=(xvfb xauth imagemagick mesa-vulkan-drivers libvulkan1)
# web/build.sh renders the embeds' posters on lavapipe and encodes them as WebP (cwebp).
APT_PACKAGES_WASM=(webp mesa-vulkan-drivers libvulkan1)

if [[ -t 1 ]]; then
  say() { printf '\n\033[1m[tests/run] %s\033[0m\n' "$*"; }
else
  say() { printf '\n[tests/run] %s\n' "$*"; }
fi

[[ -d "$HOME/.cargo/bin" ]] && export PATH="$HOME/.cargo/bin:$PATH"

# --- which suites -------------------------------------------------------------------------------
declare -A SKIP=()
skip_list="${ROTLAB_SKIP:-}"
for s in ${skip_list//,/ }; do
  known=0
  for a in "${ALL_SUITES[@]}"; do [[ "$s" == "$a" ]] && known=1; done
  if [[ $known -eq 0 ]]; then
    echo "[tests/run] ROTLAB_SKIP: unknown suite '$s' (suites: ${ALL_SUITES[*]})" >&2
    exit 2
  fi
  SKIP[$s]=1
done
wanted() { [[ -z "${SKIP[$1]:-}" ]]; }

declare -A RESULT=() NOTE=() SECS=()
ORDER=()
record() { # suite, PASS|FAIL|SKIP, seconds, note
  ORDER+=("$1")
  RESULT[$1]="$2"
  SECS[$1]="$3"
  NOTE[$1]="${4:-}"
}

# Runs one suite: its output goes to the terminal and to tests/artifacts/logs/<suite>.log.
run_suite() { # name, command...
  local name="$1" t0=$SECONDS rc
  shift
  say "$name: $*"
  set +e
  (set -euo pipefail; "$@") 2>&1 | tee "$LOGS/$name.log"
  rc=${PIPESTATUS[0]}
  set -e
  if [[ $rc -eq 0 ]]; then
    record "$name" PASS $((SECONDS - t0))
  else
    record "$name" FAIL $((SECONDS - t0)) "exit $rc; log: ${LOGS#"$ROOT"/}/$name.log"
  fi
  return 0
}

T_START=$SECONDS

# --- install what is missing --------------------------------------------------------------------
setup() {
  local -a need=() missing=()
  wanted test && need+=("${APT_PACKAGES_TEST[@]}")
  wanted e2e && need+=("${APT_PACKAGES_E2E[@]}")
  wanted desktop && need+=("${APT_PACKAGES_DESKTOP[@]}")
  wanted wasm && need+=("${APT_PACKAGES_WASM[@]}")
  local p
  for p in $(printf '%s\n' "${need[@]}" | sort -u); do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if [[ ${#missing[@]} -gt 0 ]]; then
    local sudo=()
    if [[ $EUID -ne 0 ]]; then
      command -v sudo >/dev/null || { echo "need root or sudo to install: ${missing[*]}" >&2; return 1; }
      sudo=(sudo -n)
    fi
    echo "installing: ${missing[*]}"
    "${sudo[@]}" apt-get update
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y "${missing[@]}"
  fi

  command -v cargo >/dev/null || { echo "cargo not found: install Rust with rustup" >&2; return 1; }
  local comps=()
  wanted fmt && ! cargo fmt --version >/dev/null 2>&1 && comps+=(rustfmt)
  wanted clippy && ! cargo clippy --version >/dev/null 2>&1 && comps+=(clippy)
  if [[ ${#comps[@]} -gt 0 ]]; then
    echo "installing rustup components: ${comps[*]}"
    rustup component add "${comps[@]}"
  fi

  if wanted e2e; then
    command -v node >/dev/null || { echo "node (>= 20) not found: the e2e suite needs it" >&2; return 1; }
    local major
    major="$(node -p 'process.versions.node.split(".")[0]')"
    [[ "$major" -ge 20 ]] || { echo "node $(node --version) is too old: the e2e suite needs node >= 20" >&2; return 1; }
    local stamp_file="tests/e2e/node_modules/.rotlab-lock.sha256" stamp
    stamp="$(cat tests/e2e/package.json tests/e2e/package-lock.json | sha256sum | cut -d' ' -f1)"
    if [[ ! -f "$stamp_file" || "$(cat "$stamp_file")" != "$stamp" ]]; then
      echo "npm ci in tests/e2e"
      # puppeteer-core drives Debian's firefox-esr: it must not download a browser.
      (cd tests/e2e && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund)
      printf '%s\n' "$stamp" >"$stamp_file"
    fi
  fi
  # The wasm target and wasm-bindgen-cli are installed by web/build.sh (the wasm suite).

  # scipy is the reference of tests/math/scipy_live.rs (numbers compared live on random inputs).
  if wanted test && ! python3 -c 'import scipy.spatial.transform' >/dev/null 2>&1; then
    echo "installing scipy (pip) for the scipy comparison tests"
    if ! command -v python3 >/dev/null || ! python3 -m pip --version >/dev/null 2>&1; then
      local as_root=()
      [[ $EUID -ne 0 ]] && as_root=(sudo -n)
      DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y python3 python3-pip
    fi
    python3 -m pip install --quiet scipy 2>/dev/null || python3 -m pip install --quiet --break-system-packages scipy
  fi
}

say "setup: installing what is missing"
t0=$SECONDS
set +e
(set -euo pipefail; setup) 2>&1 | tee "$LOGS/setup.log"
setup_rc=${PIPESTATUS[0]}
set -e
if [[ $setup_rc -ne 0 ]]; then
  record setup FAIL $((SECONDS - t0)) "exit $setup_rc; log: tests/artifacts/logs/setup.log"
fi

# Software GPUs and X want a private runtime dir (else "XDG_RUNTIME_DIR is invalid").
XDG_RUNTIME_DIR="$(mktemp -d "${TMPDIR:-/tmp}/rotlab-xdg.XXXXXX")"
chmod 0700 "$XDG_RUNTIME_DIR"
export XDG_RUNTIME_DIR
trap 'rm -rf "$XDG_RUNTIME_DIR"' EXIT

TARGET_DIR="$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null |
  sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p' || true)"
TARGET_DIR="${TARGET_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}}"

# --- suites -------------------------------------------------------------------------------------
skip_note() { record "$1" SKIP 0 "ROTLAB_SKIP"; }

if wanted fmt; then run_suite fmt cargo fmt --all --check; else skip_note fmt; fi
# The wasm build runs beside clippy, test, desktop and fuzz: its crates build one codegen unit
# each and its links are long LTOs, so a core is often idle there, and cargo locks each
# profile's directory on its own (target/debug vs the wasm32 target's), so neither waits for the
# other except web/build.sh's native `rotlab scenes --json` at its end. Its output is printed
# after fuzz's.
wasm_pid=""
if wanted wasm; then
  wasm_t0=$SECONDS
  (set -euo pipefail; bash web/build.sh) >"$LOGS/wasm.log" 2>&1 &
  wasm_pid=$!
fi
# clippy and test share the dev profile and the one target dir.
if wanted clippy; then run_suite clippy cargo clippy --all-targets -- -D warnings; else skip_note clippy; fi
# Lavapipe is installed above, so a missing adapter is a failure here, not a skip.
if wanted test; then run_suite test env ROTLAB_REQUIRE_GPU=1 cargo test --no-fail-fast; else skip_note test; fi
desktop_suite() {
  local bin="$TARGET_DIR/debug/rotlab" shot="$ARTIFACTS/desktop.png" rc colours
  cargo build --bin rotlab
  rm -f "$shot"
  # Exit 124 from timeout = the window was still up at 20 s and got killed: that is a pass.
  set +e
  # shellcheck disable=SC2016 # expanded by the inner bash
  xvfb-run -a -s "-screen 0 1280x800x24" bash -c '
    timeout -k 5 20 "$1" &
    pid=$!
    sleep 8
    if kill -0 "$pid" 2>/dev/null; then
      echo "rotlab is up after 8 s; screenshot"
      import -window root "$2" || echo "screenshot failed"
    else
      echo "rotlab exited within 8 s"
    fi
    wait "$pid"
  ' desktop-smoke "$bin" "$shot"
  rc=$?
  set -e
  if [[ $rc -ne 124 ]]; then
    echo "FAIL: rotlab exited with status $rc (timeout's 124 = window stayed up was expected)"
    return 1
  fi
  [[ -f "$shot" ]] || { echo "FAIL: no screenshot"; return 1; }
  colours="$(convert "$shot" -format '%k' info:)"
  echo "screenshot ${shot#"$ROOT"/}: $colours distinct colours"
  if [[ "$colours" -lt 16 ]]; then
    echo "FAIL: the screen looks blank ($colours colours)"
    return 1
  fi

  # Fault: no GPU adapter (a backend this build lacks, and Vulkan with no driver). The app must
  # exit 1 with a message that says what to install, within seconds, and never panic.
  local out
  for env_case in "WGPU_BACKEND=dx12" "WGPU_BACKEND=vulkan VK_ICD_FILENAMES=/nonexistent/icd.json"; do
    set +e
    # shellcheck disable=SC2086 # env_case is a list of VAR=value words
    out="$(env $env_case xvfb-run -a -s "-screen 0 640x480x24" timeout -k 5 30 "$bin" 2>&1)"
    rc=$?
    set -e
    echo "no adapter ($env_case): exit $rc; $(grep '^rotlab:' <<<"$out" | head -1)"
    if [[ $rc -ne 1 ]] || grep -q 'panicked' <<<"$out" || ! grep -q 'apt-get install mesa-vulkan-drivers' <<<"$out"; then
      echo "FAIL: with no adapter ($env_case) rotlab should say what to install and exit 1:"
      echo "$out" | tail -20
      return 1
    fi
  done
}

# desktop and fuzz next, while the wasm build ends: after test its last minutes are LTO links,
# one core each, and posters; these two need only the dev build that test made. The e2e suite
# waits for all of them (its browsers want both cores).
if wanted desktop; then run_suite desktop desktop_suite; else skip_note desktop; fi
# Stable, into target/ beside the suites above, whose dependencies it reuses (see tests/fuzz.sh).
if wanted fuzz; then run_suite fuzz bash tests/fuzz.sh; else skip_note fuzz; fi
if [[ -n "$wasm_pid" ]]; then
  say "wasm: bash web/build.sh (ran beside clippy, test, desktop and fuzz; its log follows)"
  set +e
  wait "$wasm_pid"
  wasm_rc=$?
  set -e
  cat "$LOGS/wasm.log"
  if [[ $wasm_rc -eq 0 ]]; then
    record wasm PASS $((SECONDS - wasm_t0)) "beside clippy, test, desktop and fuzz"
  else
    record wasm FAIL $((SECONDS - wasm_t0)) "exit $wasm_rc; log: ${LOGS#"$ROOT"/}/wasm.log"
  fi
else
  skip_note wasm
fi

e2e_suite() {
  cd tests/e2e
  # The CLI (its answer key is the page checker's): where this run's cargo put it.
  export ROTLAB_BIN="${ROTLAB_BIN:-$TARGET_DIR/debug/rotlab}"
  local rc=0 f t0 engines art="${ROTLAB_ARTIFACTS:-$ARTIFACTS}"
  # web/policy.js (the loader's bundle and backend choice): table tests, no browser, ~1 s.
  # web/slots.js (the live-slot agreement of many embeds): documents on Node's BroadcastChannel
  # with a fake of Web Locks, ~2 s. web/deck.js (the page's deck reader) against the CLI's links.
  node --test policy.test.mjs slots.test.mjs deck.test.mjs | tee "$LOGS/e2e-policy.tap" || rc=1
  echo "[tests/run] e2e: policy, slots and decks (web/policy.js, web/slots.js, web/deck.js): $(grep -m1 '^# pass ' "$LOGS/e2e-policy.tap" | cut -c8-)/$(grep -m1 '^# tests ' "$LOGS/e2e-policy.tap" | cut -c9-) tests passed"
  # One node run per file, so that each file's wall time is said (e2e-files.txt, printed below).
  engines="$LOGS/e2e-files.txt"
  : >"$engines"
  : >"$LOGS/e2e-chromium.tap"
  for f in e2e.test.mjs embeds.test.mjs touch.test.mjs guided.test.mjs; do
    t0=$SECONDS
    node --test --test-concurrency=1 "$f" | tee -a "$LOGS/e2e-chromium.tap" || rc=1
    echo "$f: $((SECONDS - t0)) s" >>"$engines"
  done
  echo "[tests/run] e2e: chromium $(chromium --version 2>/dev/null | sed 's/^Chromium //; s/ .*//'): webgpu and webgl2," \
    "$(awk '/^# pass /{s+=$3} END{print s+0}' "$LOGS/e2e-chromium.tap")/$(awk '/^# tests /{s+=$3} END{print s+0}' "$LOGS/e2e-chromium.tap") tests passed" \
    "(e2e.test.mjs, embeds.test.mjs, touch.test.mjs, guided.test.mjs)"
  # Firefox and WebKitGTK: the core set (core.mjs); each run writes <label>-report.json.
  rm -f "$art"/{firefox-webgpu,firefox-webgl2,firefox-touch,firefox-headless-default,webkit}-report.json
  for f in firefox.test.mjs webkit.test.mjs; do
    t0=$SECONDS
    node --test --test-concurrency=1 "$f" || rc=1
    echo "$f: $((SECONDS - t0)) s" >>"$engines"
  done
  local label
  for label in firefox-webgpu firefox-webgl2 firefox-touch firefox-headless-default webkit; do
    node -e '
      const fs = require("fs");
      const [file, label] = process.argv.slice(1);
      if (!fs.existsSync(file)) { console.log(`[tests/run] e2e: ${label}: no report (did not run)`); process.exit(0); }
      const r = JSON.parse(fs.readFileSync(file, "utf8"));
      console.log(`[tests/run] e2e: ${label}: ${r.version ?? "?"}, backend ${r.backendTaken ?? "none"} (${r.backendWhy ?? "-"}), ` +
        `first frame ${r.firstFrameMs ?? "?"} ms, ${r.passed}/${r.tests} tests passed, ${Math.round(r.wallMs / 1000)} s`);
    ' "$art/$label-report.json" "$label"
  done
  sed 's/^/[tests\/run] e2e: wall time /' "$engines"
  return $rc
}
if wanted e2e; then
  if [[ "${RESULT[wasm]}" == FAIL ]]; then
    record e2e FAIL 0 "not run: the wasm build failed (dist/ would be stale)"
  else
    [[ "${RESULT[wasm]}" == SKIP ]] && echo "[tests/run] e2e: wasm suite skipped, testing the existing dist/"
    run_suite e2e e2e_suite
  fi
else
  skip_note e2e
fi

# GitHub workflow lint. actionlint is a Go module: `go install` it (go from PATH or /usr/local/go)
# into $(go env GOPATH)/bin when no actionlint of that version is found. shellcheck/pyflakes
# checks of run: blocks only if those tools are installed.
ACTIONLINT_VERSION=1.7.12
actions_suite() {
  local lint="" go_bin="" c
  for c in "$(command -v actionlint || true)" "$HOME/go/bin/actionlint"; do
    if [[ -n "$c" && -x "$c" ]] && "$c" -version 2>/dev/null | head -1 | grep -qx "v$ACTIONLINT_VERSION"; then
      lint="$c"
      break
    fi
  done
  if [[ -z "$lint" ]]; then
    for c in "$(command -v go || true)" /usr/local/go/bin/go; do
      if [[ -n "$c" && -x "$c" ]]; then go_bin="$c"; break; fi
    done
    [[ -n "$go_bin" ]] || { echo "FAIL: actionlint is missing and so is Go (https://go.dev/dl/) to install it"; return 1; }
    echo "installing actionlint v$ACTIONLINT_VERSION with $go_bin"
    "$go_bin" install "github.com/rhysd/actionlint/cmd/actionlint@v$ACTIONLINT_VERSION"
    lint="$("$go_bin" env GOPATH)/bin/actionlint"
  fi
  local -a opts=()
  command -v shellcheck >/dev/null || opts+=(-shellcheck=)
  command -v pyflakes >/dev/null || opts+=(-pyflakes=)
  echo "$lint ${opts[*]}"
  "$lint" "${opts[@]}" .github/workflows/*.yml
  echo "actionlint: $(ls .github/workflows/*.yml | wc -l) workflows clean"
}
if wanted actions; then run_suite actions actions_suite; else skip_note actions; fi

# --- summary ------------------------------------------------------------------------------------
passed=0
failed=0
say "summary ($((SECONDS - T_START)) s)"
for s in "${ORDER[@]}"; do
  case "${RESULT[$s]}" in
    PASS) passed=$((passed + 1)) ;;
    FAIL) failed=$((failed + 1)) ;;
  esac
  printf '%-4s  %-8s %5ss  %s\n' "${RESULT[$s]}" "$s" "${SECS[$s]}" "${NOTE[$s]}"
done
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
