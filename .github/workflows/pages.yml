# Publish the web page (dist/) to GitHub Pages on every push to main.
# One-time setup in a fork: Settings → Pages → Source: "GitHub Actions" (and, in a fork, allow
# workflows on the Actions tab). The site is then at https://<user>.github.io/<repo>/.
name: pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read

# One deployment at a time; a newer push waits instead of cancelling a deployment under way.
concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v6

      # The toolchain the page-weight budgets in web/build.sh were measured with: another
      # rustc can move the wasm size by a few kB.
      - name: Rust toolchain with the wasm target
        run: |
          rustup toolchain install 1.95.0 --profile minimal --target wasm32-unknown-unknown
          rustup default 1.95.0

      # wasm-bindgen-cli takes ~5 min to build, the three bundles ~10 min from clean: keep both
      # (all of target/: the host-side build scripts and proc-macros are part of the wasm build).
      - uses: actions/cache@v5
        with:
          path: |
            ~/.cargo/bin/wasm-bindgen
            ~/.cargo/registry/index
            ~/.cargo/registry/cache
            target
          key: pages-${{ runner.os }}-${{ hashFiles('Cargo.lock') }}
          restore-keys: pages-${{ runner.os }}-

      # web/build.sh writes *.br beside each file with the brotli CLI (or Python's brotli).
      - name: brotli
        run: sudo apt-get update && sudo apt-get install -y --no-install-recommends brotli

      # Installs whatever else it needs (wasm target, wasm-bindgen-cli at the Cargo.lock version),
      # runs the native `rotlab scenes --json` for dist/scenes.json (a native debug build, kept
      # in target/ by the cache above) and fails when a page-weight budget is exceeded.
      - name: Build dist/
        run: bash web/build.sh

      - uses: actions/configure-pages@v6

      - uses: actions/upload-pages-artifact@v5
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-24.04
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v5
