# Sourced by web/build.sh and tests/bench/size.sh: the rustc flags of the published wasm bundles
# (profile wasm-release), beyond SIMD. Measured on the WebGPU bundle (js + wasm, gzip -9), each
# against the build without it, on 2026-12-25 (issue 32):
#   -Zlocation-detail=none  a panic carries no file, line or column: -29.6 KB. A panic aborts the
#                           page either way (panic = "abort"), and its message still says what
#                           went wrong; the native builds, where a location helps, keep theirs.
#   -Zfmt-debug=shallow     `#[derive(Debug)]` output is the type or variant name alone: -19.1 KB.
#                           Only diagnostics print a derived Debug; numbers and strings print as
#                           before (their Debug is core's own, not derived, and core is not
#                           rebuilt). `-Zfmt-debug=none` (-24.0 KB) is not taken: it empties
#                           every `{:?}`, and the page's error messages quote what was typed
#                           with one (spec::rotation::excerpt).
# Both are unstable rustc options. The stable toolchain takes them with RUSTC_BOOTSTRAP=1, set
# for these builds' cargo alone (the native builds and the tests never see it); the versions in
# Cargo.lock build the same with it (their build scripts' probes included). A rustc that no longer
# knows an option fails wasm_size_flags_check with what to do, before any build.
WASM_SIZE_RUSTFLAGS=(-Zlocation-detail=none -Zfmt-debug=shallow)

wasm_size_flags_check() { # exits the sourcing script's subshell with a message if rustc refuses
  local dir
  dir="$(mktemp -d)"
  printf 'pub fn at(x: &[u8]) -> u8 { x[1] }\n' >"$dir/probe.rs"
  if ! RUSTC_BOOTSTRAP=1 rustc --target wasm32-unknown-unknown "${WASM_SIZE_RUSTFLAGS[@]}" \
    --crate-type lib --emit metadata -o "$dir/probe.rmeta" "$dir/probe.rs" 2>"$dir/err"; then
    printf 'error: %s does not take the size flags %s:\n' "$(rustc --version)" "${WASM_SIZE_RUSTFLAGS[*]}" >&2
    sed 's/^/  /' "$dir/err" >&2
    printf '  (web/size-flags.sh says what each saves; drop the one refused there, and expect the page-weight budget to fail by that much)\n' >&2
    rm -rf "$dir"
    return 1
  fi
  rm -rf "$dir"
}
