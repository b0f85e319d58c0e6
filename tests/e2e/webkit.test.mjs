// The core browser tests (core.mjs) in WebKitGTK (Debian libwebkit2gtk-4.1-0's MiniBrowser),
// driven by selenium-webdriver against WebKitWebDriver (webkit2gtk-driver), headed under Xvfb.
// The loader sends WebKit to WebGL2 (data-backend-why="webkit"), so that is the one run.
//
//   cd tests/e2e && node --test --test-concurrency=1 webkit.test.mjs   (or bash tests/run.sh)
//
// WebKitWebDriver has no BiDi: the page's console is recorded by a hook the test server puts
// first in index.html (engines.mjs CONSOLE_HOOK). Environment: MINIBROWSER, WEBKIT_WEBDRIVER,
// plus common.mjs's ROTLAB_DIST, ROTLAB_ARTIFACTS, ….

import { coreSuite } from './core.mjs';
import { openWebKit } from './engines.mjs';

// No touch pinch (selenium's actions here have no touch pointer for WebKitGTK): the pinch is a
// ctrl-wheel.
// WebKitGTK's JavaScriptCore now and then traps in wasm that runs clean in Chromium and Firefox
// (the same bundle, the same steps): seen 2 in about 12 runs of this file, at different steps,
// never reproduced on demand; others see it too on WebKit for Linux (tauri-apps/tauri#7154,
// bugs.webkit.org 259441, oven-sh/bun#17146). Such a test runs once more; the report counts it.
const engineFault = {
  pattern: /RuntimeError: Out of bounds memory access/,
  why: 'a JavaScriptCore wasm fault on WebKitGTK, known upstream',
};
coreSuite({ label: 'webkit', backend: 'webgl2', why: 'webkit', open: () => openWebKit(), pinch: true, engineFault });
