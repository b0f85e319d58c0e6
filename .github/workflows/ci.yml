# The README's test command, `bash tests/run.sh`, on a fresh Debian 12 (what it is written for:
# it apt-installs Chromium, lavapipe and Xvfb itself, and installs the wasm and fuzz tooling).
name: ci

on:
  push:
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: ci-${{ github.ref }}
  cancel-in-progress: true

jobs:
  test:
    runs-on: ubuntu-24.04
    # Docker's default 64 MB /dev/shm is too small for Chromium (the e2e suite).
    container:
      image: debian:12
      options: --shm-size=2g
    timeout-minutes: 120
    env:
      CARGO_TERM_COLOR: always
    steps:
      # What a bare debian:12 image lacks before tests/run.sh can take over (git for checkout,
      # a C toolchain for linking, curl for rustup).
      - name: Base packages
        run: |
          apt-get update
          DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
            ca-certificates curl git build-essential pkg-config python3 python3-pip python3-venv

      - uses: actions/checkout@v6

      # 1.95.0: what the page-weight budgets (web/build.sh) and clippy's lint set were checked with.
      - name: Rust 1.95.0 with rustfmt and clippy
        run: |
          curl -sSf https://sh.rustup.rs |
            sh -s -- -y --profile minimal --default-toolchain 1.95.0 --component rustfmt,clippy
          echo "$HOME/.cargo/bin" >>"$GITHUB_PATH"

      # Debian 12's node is 18; the e2e suite needs >= 20. Go builds actionlint (the lint suite).
      - uses: actions/setup-node@v6
        with:
          node-version: 22
      - uses: actions/setup-go@v6
        with:
          go-version: stable
          cache: false

      - uses: actions/cache@v5
        with:
          path: |
            ~/.cargo/bin/wasm-bindgen
            ~/.cargo/registry/index
            ~/.cargo/registry/cache
            ~/go/bin/actionlint
            target
          key: ci-${{ runner.os }}-${{ hashFiles('Cargo.lock') }}
          restore-keys: ci-${{ runner.os }}-

      - name: bash tests/run.sh
        run: bash tests/run.sh

      - name: Test artifacts (logs, screenshots)
        if: always()
        uses: actions/upload-artifact@v6
        with:
          name: test-artifacts
          path: tests/artifacts
          if-no-files-found: ignore
