// The core browser tests (core.mjs) in Firefox ESR (Debian firefox-esr), driven by puppeteer-core
// over WebDriver BiDi, in four runs:
//   webgpu  headless, prefs dom.webgpu.enabled + gfx.webgpu.ignore-blocklist: the WebGPU bundle
//   webgl2  default prefs, headed under Xvfb (headless Firefox has no WebGL here): WebGL2, as
//           the loader gives it when navigator.gpu is missing
// then a touch run (headless, WebGPU, touch events on) for a two-finger pinch; and headless
// with default prefs, only the "cannot draw" test: that browser really offers
// neither WebGPU nor WebGL2 here, and the page must say so.
//
//   cd tests/e2e && node --test --test-concurrency=1 firefox.test.mjs   (or bash tests/run.sh)
//
// Needs apt firefox-esr, libgl1-mesa-dri (llvmpipe for WebGL), xvfb (started here when there is
// no $DISPLAY). Environment: FIREFOX, plus common.mjs's ROTLAB_DIST, ROTLAB_ARTIFACTS, ….

import { coreSuite } from './core.mjs';
import { openFirefox } from './engines.mjs';

coreSuite({ label: 'firefox-webgpu', backend: 'webgpu', why: 'adapter', open: () => openFirefox({ webgpu: true }), pinch: true });
coreSuite({ label: 'firefox-webgl2', backend: 'webgl2', why: 'no-adapter', open: () => openFirefox({ webgpu: false }), pinch: true });
// Touch events need the pref dom.w3c_touch_events.enabled, which also tells the page that it is
// on a touch device; the two-finger pinch has a run of its own, so that the others stay what a
// desktop Firefox is.
coreSuite({
  label: 'firefox-touch',
  backend: 'webgpu',
  why: 'adapter',
  open: () => openFirefox({ webgpu: true, prefs: { 'dom.w3c_touch_events.enabled': 1 } }),
  touch: true,
  only: ['loads on', 'touch pinch'],
});
coreSuite({
  label: 'firefox-headless-default',
  backend: null,
  why: null,
  open: () => openFirefox({ webgpu: false, headless: true }),
  only: ['cannot draw'],
  cannotDrawQuery: '',
});
