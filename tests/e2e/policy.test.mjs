// Table tests of web/policy.js (the loader's bundle and backend choice), no browser:
//   node --test tests/e2e/policy.test.mjs
// Every user agent family (Chrome, Edge, Firefox, Safari/WebKit, iOS browsers, Android), every
// adapter answer, forced and remembered backends, SIMD and the bundles a build has; and that
// each probe is asked only when the choice needs it.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  ALL_BUNDLES,
  BUNDLE_NAMES,
  builtBundles,
  bundleFiles,
  chooseBundle,
  hashBackend,
  isWebKit,
  rememberText,
  rememberedReason,
  startErrorDetail,
} from '../../web/policy.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

const UA = {
  chrome:
    'Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/131.0.0.0 Safari/537.36',
  headlessChrome:
    'Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) HeadlessChrome/131.0.0.0 Safari/537.36',
  edge:
    'Mozilla/5.0 (Windows NT 10.0; Win64; x64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/131.0.0.0 Safari/537.36 Edg/131.0.0.0',
  firefox: 'Mozilla/5.0 (X11; Linux x86_64; rv:128.0) Gecko/20100101 Firefox/128.0',
  safari:
    'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/26.0 Safari/605.1.15',
  webkitgtk:
    'Mozilla/5.0 (X11; Ubuntu; Linux x86_64) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/17.0 Safari/605.1.15',
  iosSafari:
    'Mozilla/5.0 (iPhone; CPU iPhone OS 18_1 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/18.1 Mobile/15E148 Safari/604.1',
  iosChrome:
    'Mozilla/5.0 (iPhone; CPU iPhone OS 18_1 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) CriOS/131.0.6778.73 Mobile/15E148 Safari/604.1',
  iosFirefox:
    'Mozilla/5.0 (iPhone; CPU iPhone OS 18_1 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) FxiOS/133.0 Mobile/15E148 Safari/605.1.15',
  ipadDesktop:
    'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/18.1 Safari/605.1.15',
  androidChrome:
    'Mozilla/5.0 (Linux; Android 14; Pixel 8) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/131.0.6778.81 Mobile Safari/537.36',
  androidFirefox: 'Mozilla/5.0 (Android 14; Mobile; rv:133.0) Gecko/133.0 Firefox/133.0',
};
const WEBKIT = new Set(['safari', 'webkitgtk', 'iosSafari', 'iosChrome', 'iosFirefox', 'ipadDesktop']);

describe('isWebKit', () => {
  for (const [name, ua] of Object.entries(UA)) {
    test(`${name}: ${WEBKIT.has(name) ? 'WebKit' : 'not WebKit'}`, () => assert.equal(isWebKit(ua), WEBKIT.has(name)));
  }
  test('no user agent is not WebKit', () => assert.equal(isWebKit(undefined), false));
});

describe('hashBackend', () => {
  const cases = [
    ['', null],
    ['#', null],
    ['#backend=webgpu', 'webgpu'],
    ['#scene=gimbal&backend=webgl2', 'webgl2'],
    ['backend=WebGL2', 'webgl2'],
    ['#backend=%20webgpu%20', 'webgpu'],
    ['#backend=%E0%A4%A', null],
    ['#backend=vulkan', null],
    ['#xbackend=webgpu', null],
    ['#backend', null],
    ['#backend=webgl&backend=webgpu', 'webgpu'],
  ];
  for (const [hash, want] of cases) test(JSON.stringify(hash), () => assert.equal(hashBackend(hash), want));
});

describe('remembered switch (sessionStorage text)', () => {
  test('round trip', () => assert.equal(rememberedReason(rememberText('no picture within 40 s')), 'no picture within 40 s'));
  test('nothing stored', () => assert.equal(rememberedReason(null), null));
  test('not JSON', () => assert.equal(rememberedReason('{'), null));
  test('another backend', () => assert.equal(rememberedReason('{"backend":"webgpu"}'), null));
  test('no reason', () => assert.equal(rememberedReason('{"backend":"webgl2"}'), 'WebGPU failed'));
});

describe('builtBundles', () => {
  test('no tag: every bundle', () => assert.deepEqual(builtBundles(null), ALL_BUNDLES));
  test('an empty tag: every bundle', () => assert.deepEqual(builtBundles(' '), ALL_BUNDLES));
  test('--serve', () => assert.deepEqual(builtBundles('rotlab-webgl'), ['rotlab-webgl']));
  test('spaces and commas', () => assert.deepEqual(builtBundles('rotlab, rotlab-webgl  rotlab-webgl-nosimd'), ALL_BUNDLES));
  test('file names', () => assert.deepEqual(bundleFiles('rotlab-webgl'), { js: 'rotlab-webgl.js', wasm: 'rotlab-webgl_bg.wasm' }));
});

// One run of the policy with stubbed probes: the choice, and which probes were asked.
async function choose({ ua = UA.chrome, forced = null, remembered = null, simd = true, built = ALL_BUNDLES, webgl2 = true, adapter = 'yes' }) {
  const asked = { webgl2: 0, adapter: 0 };
  const r = await chooseBundle({
    userAgent: ua,
    forced,
    remembered,
    simd,
    built,
    webgl2: () => {
      asked.webgl2++;
      return webgl2;
    },
    adapter: async () => {
      asked.adapter++;
      return adapter;
    },
  });
  return { ...r, asked };
}

const { webgpu: GPU, webgl: GL, webglNoSimd: NOSIMD } = BUNDLE_NAMES;
const ADAPTER_NOTE = 'Drawing with WebGL2: WebGPU gave no adapter here.';

// [name, inputs, expected subset of the answer]
const TABLE = [
  // Chrome / Edge / Android Chrome / Firefox: by the adapter.
  ['chrome, adapter', { ua: UA.chrome }, { backend: 'webgpu', why: 'adapter', bundle: GPU, startWith: true, armFallback: true, note: null, asked: { webgl2: 0, adapter: 1 } }],
  ['headless chrome, adapter', { ua: UA.headlessChrome }, { backend: 'webgpu', why: 'adapter', bundle: GPU }],
  ['edge, adapter', { ua: UA.edge }, { backend: 'webgpu', why: 'adapter', bundle: GPU }],
  ['android chrome, adapter', { ua: UA.androidChrome }, { backend: 'webgpu', why: 'adapter', bundle: GPU }],
  ['firefox, adapter', { ua: UA.firefox }, { backend: 'webgpu', why: 'adapter', bundle: GPU }],
  ['chrome, no adapter', { adapter: 'no adapter' }, { backend: 'webgl2', why: 'no-adapter', bundle: GL, startWith: false, armFallback: false, note: ADAPTER_NOTE, asked: { webgl2: 1, adapter: 1 } }],
  ['chrome, adapter timed out', { adapter: 'timed out' }, { backend: 'webgl2', why: 'no-adapter', bundle: GL, startWith: undefined, armFallback: true, note: 'Drawing with WebGL2: WebGPU gave no adapter here (timed out).' }],
  ['firefox without navigator.gpu', { ua: UA.firefox, adapter: 'no' }, { backend: 'webgl2', why: 'no-adapter', bundle: GL, startWith: false, note: null }],
  ['android firefox without navigator.gpu', { ua: UA.androidFirefox, adapter: 'no' }, { backend: 'webgl2', why: 'no-adapter', bundle: GL, note: null }],
  ['chrome, no adapter, no WebGL2', { adapter: 'no adapter', webgl2: false }, { ok: false, error: 'no-gpu', reason: 'neither' }],
  ['chrome, nothing at all', { adapter: 'no', webgl2: false }, { ok: false, error: 'no-gpu', reason: 'neither' }],
  // WebKit: WebGL2 without asking for an adapter.
  ['safari', { ua: UA.safari }, { backend: 'webgl2', why: 'webkit', bundle: GL, startWith: false, armFallback: false, note: null, asked: { webgl2: 1, adapter: 0 } }],
  ['webkitgtk', { ua: UA.webkitgtk }, { backend: 'webgl2', why: 'webkit', bundle: GL }],
  ['ios safari', { ua: UA.iosSafari }, { backend: 'webgl2', why: 'webkit', bundle: GL }],
  ['ios chrome (WebKit)', { ua: UA.iosChrome }, { backend: 'webgl2', why: 'webkit', bundle: GL }],
  ['ios firefox (WebKit)', { ua: UA.iosFirefox }, { backend: 'webgl2', why: 'webkit', bundle: GL }],
  ['ipad desktop mode', { ua: UA.ipadDesktop }, { backend: 'webgl2', why: 'webkit', bundle: GL }],
  ['safari without WebGL2: WebGPU after all', { ua: UA.safari, webgl2: false }, { backend: 'webgpu', why: 'adapter', bundle: GPU, startWith: true, asked: { webgl2: 1, adapter: 1 } }],
  ['safari without WebGL2 or an adapter', { ua: UA.safari, webgl2: false, adapter: 'no adapter' }, { ok: false, error: 'no-gpu', reason: 'neither' }],
  ['old safari without SIMD', { ua: UA.safari, simd: false }, { backend: 'webgl2', why: 'webkit', bundle: NOSIMD }],
  // Forced by the link.
  ['forced webgpu on safari', { ua: UA.safari, forced: 'webgpu' }, { backend: 'webgpu', why: 'forced', bundle: GPU, startWith: true, armFallback: false, asked: { webgl2: 0, adapter: 1 } }],
  ['forced webgpu, no adapter', { forced: 'webgpu', adapter: 'no adapter' }, { ok: false, error: 'no-gpu', reason: 'forced-webgpu' }],
  ['forced webgpu, timed out', { forced: 'webgpu', adapter: 'timed out' }, { ok: false, error: 'no-gpu', reason: 'forced-webgpu', webgpu: 'timed out' }],
  ['forced webgl2 where WebGPU works', { forced: 'webgl2' }, { backend: 'webgl2', why: 'forced', bundle: GL, startWith: false, armFallback: false, note: null, asked: { webgl2: 1, adapter: 0 } }],
  ['forced webgl2 on safari', { ua: UA.safari, forced: 'webgl2' }, { backend: 'webgl2', why: 'forced', bundle: GL }],
  ['forced webgl2 without WebGL2', { forced: 'webgl2', webgl2: false }, { ok: false, error: 'no-gpu', reason: 'forced-webgl2', asked: { webgl2: 1, adapter: 0 } }],
  ['forced webgl2 beats a remembered switch', { forced: 'webgl2', remembered: 'lost' }, { why: 'forced', note: null }],
  ['forced webgpu beats a remembered switch', { forced: 'webgpu', remembered: 'lost' }, { backend: 'webgpu', why: 'forced', note: null }],
  // Remembered switch to WebGL2 (this session).
  ['remembered switch on chrome', { remembered: 'no picture within 40 s' }, { backend: 'webgl2', why: 'switched', bundle: GL, startWith: false, armFallback: false, note: 'Drawing with WebGL2: WebGPU did not work here (no picture within 40 s).', asked: { webgl2: 1, adapter: 0 } }],
  ['remembered switch on android', { ua: UA.androidChrome, remembered: 'lost' }, { backend: 'webgl2', why: 'switched', bundle: GL }],
  ['remembered switch on safari', { ua: UA.safari, remembered: 'lost' }, { backend: 'webgl2', why: 'switched' }],
  ['remembered switch without WebGL2: WebGPU after all', { remembered: 'lost', webgl2: false }, { backend: 'webgpu', why: 'adapter', bundle: GPU, note: null }],
  // SIMD and the bundles a build has.
  ['no SIMD, adapter: the no-SIMD bundle on WebGPU', { simd: false }, { backend: 'webgpu', bundle: NOSIMD, startWith: true }],
  ['no SIMD, no adapter', { simd: false, adapter: 'no adapter' }, { backend: 'webgl2', bundle: NOSIMD }],
  ['--serve build, adapter: the WebGL2-capable bundle on WebGPU', { built: [GL] }, { backend: 'webgpu', bundle: GL, startWith: true }],
  ['--serve build, safari', { ua: UA.safari, built: [GL] }, { backend: 'webgl2', bundle: GL }],
  ['--serve build, no SIMD', { simd: false, built: [GL] }, { ok: false, error: 'no-wasm', reason: 'no-bundle' }],
  ['WebGPU-only build, no adapter', { built: [GPU], adapter: 'no adapter' }, { ok: false, error: 'no-wasm', reason: 'no-bundle' }],
];

describe('chooseBundle', () => {
  for (const [name, inputs, want] of TABLE) {
    test(name, async () => {
      const got = await choose(inputs);
      const expected = { ok: true, ...want };
      const seen = Object.fromEntries(Object.keys(expected).map((k) => [k, got[k]]));
      assert.deepEqual(seen, expected, `${name}: ${JSON.stringify(got)}`);
    });
  }

  // Every combination answers something coherent: a bundle the build has, a known reason.
  test('every combination', async () => {
    let n = 0;
    for (const ua of Object.values(UA)) {
      for (const forced of [null, 'webgpu', 'webgl2']) {
        for (const remembered of [null, 'lost']) {
          for (const adapter of ['yes', 'no', 'no adapter', 'timed out']) {
            for (const webgl2 of [true, false]) {
              for (const simd of [true, false]) {
                for (const built of [ALL_BUNDLES, [GL]]) {
                  const r = await choose({ ua, forced, remembered, adapter, webgl2, simd, built });
                  n++;
                  const what = JSON.stringify({ ua, forced, remembered, adapter, webgl2, simd, built, r });
                  assert.ok(r.asked.adapter <= 1 && r.asked.webgl2 <= 1, `a probe asked twice: ${what}`);
                  if (!r.ok) {
                    assert.ok(['no-gpu', 'no-wasm'].includes(r.error), what);
                    continue;
                  }
                  assert.ok(built.includes(r.bundle), what);
                  if (r.backend === 'webgpu') assert.equal(r.webgpu, 'yes', what);
                  else assert.equal(r.webgl2, true, what);
                  if (forced) assert.equal(r.backend, forced, what);
                  if (!simd) assert.equal(r.bundle, NOSIMD, what);
                  assert.equal(r.armFallback, r.startWith !== false && forced !== 'webgpu', what);
                }
              }
            }
          }
        }
      }
    }
    assert.ok(n > 1000, `${n} combinations`);
  });
});

describe('startErrorDetail', () => {
  test("the app's structured detail", () => assert.equal(startErrorDetail('OperationError: refused\nmore', 'whatever'), 'OperationError: refused'));
  test('no detail: the error text', () => assert.equal(startErrorDetail(undefined, 'Error: boom\nstack'), 'Error: boom'));
  test('a JsValue wrapper', () => assert.equal(startErrorDetail('', 'JsValue(OperationError: x)'), 'OperationError: x'));
  test("the app's detail as wasm-bindgen prints a JsValue, with its stack", () =>
    assert.equal(startErrorDetail('JsValue(OperationError: refused for the test\nOperationError: refused\n    at f (x.js:1))', 'Error: prose'), 'OperationError: refused for the test'));
});

// The bundle names are in web/policy.js only: web/build.sh reads them from there, and the e2e
// helpers import them.
describe('bundle names in one place', () => {
  test('web/build.sh reads BUNDLE_NAMES from web/policy.js', () => {
    const build = fs.readFileSync(path.join(ROOT, 'web', 'build.sh'), 'utf8');
    assert.match(build, /web\/policy\.js/);
    for (const name of ALL_BUNDLES) {
      assert.ok(!new RegExp(`["'\\[(]${name}["'\\])]`).test(build.replace(/^\s*#.*$/gm, '')), `web/build.sh names ${name} itself`);
    }
  });
  test('web/loader.js names no bundle itself', () => {
    const loader = fs.readFileSync(path.join(ROOT, 'web', 'loader.js'), 'utf8').replace(/^\s*\/\/.*$/gm, '');
    for (const name of ALL_BUNDLES) assert.ok(!loader.includes(`'${name}'`), `web/loader.js names '${name}'`);
  });
});
