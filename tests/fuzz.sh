#!/usr/bin/env bash
# Fuzz rotlab's text entry points with cargo-fuzz (libFuzzer):  bash tests/fuzz.sh
#
# Targets (fuzz/fuzz_targets/): spec_rotation (the rotation-spec parser), hash_state (URL-hash
# getters, round trip, the app's state application), jsonl_batch (the batch CLI in-process:
# JSON Lines with every form, `--to wxyz`, and CSV; the first input byte picks which), deck (the
# deck reader: a file's text and a link's `deck=` value, then the round trips through both).
# Each runs for ROTLAB_FUZZ_SECONDS (default 30) and prints one result line; any crash, panic,
# timeout or OOM fails the script (exit 1) and names the input that caused it.
#
#   ROTLAB_FUZZ_SECONDS=3600 bash tests/fuzz.sh          long run: an hour per target
#   ROTLAB_FUZZ_TARGETS="spec_rotation" bash tests/fuzz.sh   only some targets
#   ROTLAB_FUZZ_SANITIZER=address bash tests/fuzz.sh     ASan build (default: none; see below)
#   ROTLAB_FUZZ_JOBS=2 ...                               libFuzzer -fork=N workers per target
#
# The default build is not cargo-fuzz's: stable cargo builds fuzz/ (a workspace of its own) in
# the dev profile into the main target/, through tests/fuzz-rustc.sh, which adds cargo-fuzz's
# coverage flags to rotlab and the fuzz targets only. Every dependency is then the very artefact
# `cargo test` and `cargo build` made (fuzz/Cargo.toml has the same profile and features), so
# after them the build is rotlab, libFuzzer and four links: ~1-2 min, where cargo-fuzz's
# own tree of ~220 instrumented crates took 7-14 min from cold on 2 cores. What that costs: no
# coverage feedback from inside dependencies (serde_json's parser, egui), and rotlab at
# opt-level 2 with debug assertions and overflow checks (as the tests see it).
# Reproduce a failure:  target/debug/TARGET fuzz/artifacts/TARGET/crash-…  (after this script's
# build; TARGET's binary sits beside rotlab's).
#
# ROTLAB_FUZZ_SANITIZER=address (or any sanitizer but none) builds with cargo-fuzz instead: the
# nightly toolchain and cargo-fuzz at a pinned version (installed if missing), release, into
# fuzz/target; reproduce with  cargo +nightly fuzz run -O -a -s address --codegen-units 16 TARGET …
# Seeds are committed in fuzz/corpus/<target>/seed-*, and fuzz/dict/rotlab.dict lists the
# formats' tokens (prefixes, keys, 1e155, nan, …); what libFuzzer adds next to the seeds is
# gitignored and kept between runs, so a warm machine starts from a better corpus.
# Per-target libFuzzer logs: tests/artifacts/fuzz/<target>.log.
#
# The sanitizer defaults to none: the fuzzed code is safe Rust (panics are what we hunt). Measured
# on this project's 2-core machines: ASan made the cold build 23 min instead of 14 (both under
# load), each input 3-10x slower (hash_state 440/s vs 4400/s) and the fuzzer's RSS 500 MB vs 80.
# Warm (deps built, rotlab changed) the build takes ~30 s; with nothing changed, ~1 s.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

CARGO_FUZZ_VERSION=0.13.2
TOOLCHAIN=nightly
SECONDS_PER_TARGET="${ROTLAB_FUZZ_SECONDS:-30}"
SANITIZER="${ROTLAB_FUZZ_SANITIZER:-none}"
JOBS="${ROTLAB_FUZZ_JOBS:-1}"
ALL_TARGETS=(spec_rotation hash_state jsonl_batch deck)
read -r -a TARGETS <<<"${ROTLAB_FUZZ_TARGETS:-${ALL_TARGETS[*]}}"
LOG_DIR="$ROOT/tests/artifacts/fuzz"

log() { printf '[fuzz] %s\n' "$*"; }
die() { printf '[fuzz] error: %s\n' "$*" >&2; exit 2; }

[[ "$SECONDS_PER_TARGET" =~ ^[0-9]+$ && "$SECONDS_PER_TARGET" -ge 1 ]] ||
  die "ROTLAB_FUZZ_SECONDS must be a whole number of seconds >= 1, got '$SECONDS_PER_TARGET'"
[[ "$JOBS" =~ ^[0-9]+$ && "$JOBS" -ge 1 ]] || die "ROTLAB_FUZZ_JOBS must be >= 1, got '$JOBS'"
for t in "${TARGETS[@]}"; do
  [[ -f "fuzz/fuzz_targets/$t.rs" ]] || die "unknown target '$t' (targets: ${ALL_TARGETS[*]})"
done

[[ -d "$HOME/.cargo/bin" ]] && export PATH="$HOME/.cargo/bin:$PATH"
command -v cargo >/dev/null || die "cargo not found: install Rust with rustup"

# --- install what is missing (cargo-fuzz's build only) ------------------------------------------
CARGO_FUZZ=0
[[ "$SANITIZER" != none ]] && CARGO_FUZZ=1
if [[ $CARGO_FUZZ -eq 1 ]] && ! cargo "+$TOOLCHAIN" --version >/dev/null 2>&1; then
  command -v rustup >/dev/null || die "the $TOOLCHAIN toolchain is missing and rustup is not available"
  log "installing the $TOOLCHAIN toolchain (minimal profile)"
  rustup toolchain install "$TOOLCHAIN" --profile minimal
fi
have="$(cargo fuzz --version 2>/dev/null | awk '{ print $2 }' || true)"
if [[ $CARGO_FUZZ -eq 1 && "$have" != "$CARGO_FUZZ_VERSION" ]]; then
  log "installing cargo-fuzz $CARGO_FUZZ_VERSION (found: ${have:-none}); ~1 min"
  cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked ||
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION"
fi

# --- build ----------------------------------------------------------------------------------------
# cargo-fuzz's build (a sanitizer): release (-O) with debug assertions and overflow checks (-a), as the debug-build tests see them;
# 16 codegen units instead of cargo-fuzz's release default of 1 make a cold build of the
# eframe/wgpu tree much faster on 2 cores, at some cost per input (less cross-crate inlining).
# fuzz/Cargo.toml builds the dependencies at opt-level 1 without debug info, and rotlab and the
# small crates the targets run most (glam, serde_json, zmij) at 3. Measured 2026-12-24 on 2 cores
# shared with other builds (so CPU seconds, user + sys; wall time said little under a load of
# ~9): a cold build took 1007 CPU s with everything at opt-level 3 and 915 with every dependency
# at 1 (-9 %); most of what is left is rotlab itself at opt-level 3 (~85 CPU s) and instrumenting
# ~220 crates. Inputs per CPU second, same seeds, 15 s each (±25 % noise under that load):
# everything at 3: spec_rotation 23.5k, hash_state 3.0k, jsonl_batch 28.6k; dependencies at 1
# but those three at 3: 15.7k, 2.5k, 23.6k (hash_state runs egui, left at 1: a large crate).
FUZZ_FLAGS=(-O -a -s "$SANITIZER" --codegen-units 16)
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/rotlab-xdg.XXXXXX")}"
mkdir -p "$LOG_DIR"
t0=$SECONDS
if [[ $CARGO_FUZZ -eq 1 ]]; then
  log "cargo +$TOOLCHAIN fuzz build ${FUZZ_FLAGS[*]}"
  cargo "+$TOOLCHAIN" fuzz build "${FUZZ_FLAGS[@]}" || die "the fuzz build failed"
else
  TARGET_DIR="$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null |
    sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p' || true)"
  TARGET_DIR="${TARGET_DIR:-${CARGO_TARGET_DIR:-$ROOT/target}}"
  # The wrapper's flags are invisible to cargo: a build of fuzz/ without it would leave a plain
  # rotlab[fuzzing] that cargo thinks fresh. Each target then refuses to start (its init calls
  # rotlab::check_fuzzing_build) and says how to rebuild.
  log "cargo build --manifest-path fuzz/Cargo.toml --bins (RUSTC_WRAPPER=tests/fuzz-rustc.sh, into ${TARGET_DIR#"$ROOT"/})"
  RUSTC_WRAPPER="$ROOT/tests/fuzz-rustc.sh" CARGO_TARGET_DIR="$TARGET_DIR" \
    cargo build --manifest-path fuzz/Cargo.toml --bins || die "the fuzz build failed"
fi
log "build took $((SECONDS - t0)) s"

# --- run ------------------------------------------------------------------------------------------
# libFuzzer runs on one core, so the targets run ROTLAB_FUZZ_PARALLEL at a time (default: one
# per core): each still gets its full ROTLAB_FUZZ_SECONDS of a core, in half the wall time on 2.
PARALLEL="${ROTLAB_FUZZ_PARALLEL:-$(nproc 2>/dev/null || echo 1)}"
[[ "$PARALLEL" =~ ^[0-9]+$ && "$PARALLEL" -ge 1 ]] || die "ROTLAB_FUZZ_PARALLEL must be >= 1, got '$PARALLEL'"
[[ "$JOBS" -gt 1 ]] && PARALLEL=1 # -fork already spreads one target over JOBS cores

# One target: runs it, then writes its PASS/FAIL line to $LOG_DIR/.<target>.result (what went
# wrong, if anything, is printed with it: the runs in parallel print in turn at the end).
fuzz_one() {
  local t="$1" corpus artifacts before_corpus before_art tlog stamp t1 rc secs runs cov after_corpus after_art rate summary crash why pat f
  local -a lf_args run new_art
  corpus="fuzz/corpus/$t"
  artifacts="fuzz/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  before_corpus=$(find "$corpus" -type f | wc -l)
  before_art=$(find "$artifacts" -type f | wc -l)
  tlog="$LOG_DIR/$t.log"
  stamp="$LOG_DIR/.$t.start"
  touch "$stamp"
  lf_args=(-max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
    -dict="$ROOT/fuzz/dict/rotlab.dict")
  [[ "$JOBS" -gt 1 ]] && lf_args+=(-fork="$JOBS" -ignore_crashes=0)
  log "$t: ${SECONDS_PER_TARGET} s (libFuzzer log: ${tlog#"$ROOT"/})"
  t1=$SECONDS
  set +e
  # A hard stop well past -max_total_time, in case the harness itself hangs.
  if [[ $CARGO_FUZZ -eq 1 ]]; then
    run=(cargo "+$TOOLCHAIN" fuzz run "${FUZZ_FLAGS[@]}" "$t" -- "${lf_args[@]}")
  else
    run=("$TARGET_DIR/debug/$t" -artifact_prefix="$ROOT/$artifacts/" "${lf_args[@]}" "$ROOT/$corpus")
  fi
  timeout -k 10 $((SECONDS_PER_TARGET + 300)) "${run[@]}" >"$tlog" 2>&1
  rc=$?
  set -e
  secs=$((SECONDS - t1))
  runs="$(sed -n 's/^Done \([0-9]*\) runs in.*/\1/p' "$tlog" | tail -1)"
  [[ -n "$runs" ]] || runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$tlog" | tail -1)"
  cov="$(grep -oE 'cov: [0-9]+' "$tlog" | tail -1 | awk '{ print $2 }')"
  after_corpus=$(find "$corpus" -type f | wc -l)
  new_art=()
  while IFS= read -r f; do new_art+=("$f"); done < <(find "$artifacts" -type f -newer "$stamp" 2>/dev/null; true)
  after_art=$(find "$artifacts" -type f | wc -l)
  rate="?"
  [[ -n "$runs" && $secs -gt 0 ]] && rate=$((runs / secs))
  summary="runs ${runs:-?} in ${secs} s (${rate}/s), cov ${cov:-?}, corpus $after_corpus (+$((after_corpus - before_corpus)))"
  if [[ $rc -eq 0 && $after_art -eq $before_art ]]; then
    echo "PASS  $t: $summary" >"$LOG_DIR/.$t.result"
  else
    crash="$(grep -oE "Test unit written to [^ ]+" "$tlog" | tail -1 | sed 's/Test unit written to //')"
    [[ -n "$crash" ]] || crash="${new_art[0]:-none}"
    why=""
    for pat in "panicked at" "==ERROR: libFuzzer" "^SUMMARY:" "^ERROR:|^error:"; do
      why="$(grep -m1 -E -A1 "$pat" "$tlog" | tr '\n' ' ' || true)"
      [[ -n "$why" ]] && break
    done
    [[ -n "$why" ]] || why="exit $rc"
    why="${why:0:400}"
    echo "FAIL  $t: exit $rc; $summary; input: $crash" >"$LOG_DIR/.$t.result"
    echo "----- $t: last lines of ${tlog#"$ROOT"/} -----"
    grep -v -E '^#[0-9]+\s+(NEW|REDUCE|pulse|INITED)' "$tlog" | tail -40
    echo "-----"
    log "$t: $why"
    if [[ $CARGO_FUZZ -eq 1 ]]; then
      log "reproduce: cargo +$TOOLCHAIN fuzz run ${FUZZ_FLAGS[*]} $t ${crash#"$ROOT"/}"
    else
      log "reproduce: ${TARGET_DIR#"$ROOT"/}/debug/$t ${crash#"$ROOT"/}"
    fi
  fi
}

for t in "${TARGETS[@]}"; do rm -f "$LOG_DIR/.$t.result"; done
running=0
for t in "${TARGETS[@]}"; do
  fuzz_one "$t" >"$LOG_DIR/.$t.out" 2>&1 &
  running=$((running + 1))
  if [[ $running -ge $PARALLEL ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
failed=0
results=()
for t in "${TARGETS[@]}"; do
  cat "$LOG_DIR/.$t.out"
  if [[ -f "$LOG_DIR/.$t.result" ]]; then results+=("$(cat "$LOG_DIR/.$t.result")"); else results+=("FAIL  $t: no result (the run itself failed)"); fi
  [[ "${results[-1]}" == PASS* ]] || failed=1
done

echo
for r in "${results[@]}"; do echo "[fuzz] $r"; done
if [[ $failed -ne 0 ]]; then
  echo "[fuzz] FAILED: a target crashed (inputs in fuzz/artifacts/; logs in tests/artifacts/fuzz/)"
  exit 1
fi
echo "[fuzz] all ${#TARGETS[@]} targets ran ${SECONDS_PER_TARGET} s each without a crash"
