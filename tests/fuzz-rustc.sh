#!/usr/bin/env bash
# RUSTC_WRAPPER of tests/fuzz.sh's default build: adds libFuzzer's coverage instrumentation
# (cargo-fuzz's own flags) to the crates being fuzzed, and only to them: rotlab as the fuzz crate
# asks for it (with its `fuzzing` feature, so it is an artefact of its own) and the fuzz targets.
# Every other crate compiles exactly as `cargo test` and `cargo build` compile it, so the fuzz
# build reuses their dependencies in the one target/ instead of building ~220 crates again.
# (Cargo does not hash what a wrapper adds; the `fuzzing` feature is what keeps the instrumented
# rotlab apart from the plain one.)
set -euo pipefail
rustc="$1"
shift
SANCOV=(-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4
  -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table
  -Cllvm-args=-sanitizer-coverage-trace-compares -Cllvm-args=-sanitizer-coverage-stack-depth
  -Cllvm-args=-simplifycfg-branch-fold-threshold=0 --cfg fuzzing)
# A build script (src/build.rs) is a program cargo runs, not fuzzed code: it links without
# libFuzzer's runtime, so it stays plain even with rotlab's `fuzzing` feature.
for a in "$@"; do
  [[ "$a" == build_script_build ]] && exec "$rustc" "$@"
done
for a in "$@"; do
  case "$a" in
    'feature="fuzzing"' | *fuzz_targets/*.rs) exec "$rustc" "$@" "${SANCOV[@]}" ;;
  esac
done
exec "$rustc" "$@"
