// End-to-end tests of the rotlab web build (dist/) in Debian's headless Chromium.
//
//   cd tests/e2e && npm ci && node --test --test-concurrency=1 e2e.test.mjs
//   (or `bash tests/run.sh`, which builds dist/ first)
//
// Serves dist/ on 127.0.0.1 (a secure context, else WebGPU is refused) under a deep sub-path and
// with the page's Content-Security-Policy, then drives two browsers: one with WebGPU on
// SwiftShader and one without those flags (WebGL2 on ANGLE/SwiftShader). A missing dist/ fails
// the run: nothing here skips.
//
// Environment: ROTLAB_DIST (default <repo>/dist), ROTLAB_ARTIFACTS (default <repo>/tests/artifacts),
// CHROMIUM (default /usr/bin/chromium), ROTLAB_E2E_READY_TIMEOUT_MS (default 120000),
// ROTLAB_E2E_CSP=0 to serve without the CSP header.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { readScenes } from './scenes.mjs';
// From shared/notes/platform.md.
import { BASE_ARGS, settle as settleFrames } from './pagekit.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..', '..');
const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(ROOT, 'dist'));
const ARTIFACTS = path.resolve(process.env.ROTLAB_ARTIFACTS || path.join(ROOT, 'tests', 'artifacts'));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const READY_TIMEOUT_MS = Number(process.env.ROTLAB_E2E_READY_TIMEOUT_MS || 120_000);
const CSP = process.env.ROTLAB_E2E_CSP === '0' ? null : "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
const SUBPATH = '/course/week-3/rotlab/'; // the page must work from any sub-path
const VIEWPORT = { width: 1024, height: 700 };

const WEBGPU_ARGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'];
const IGNORED_CONSOLE = [/GPU stall due to ReadPixels/];
// Chromium reports WebGPU validation errors and WebGL errors as console *warnings*; they mean
// frames are dropped (a blank canvas), so they count like errors.
const GPU_ERROR_WARNINGS = [
  /\n - While (calling|encoding|finishing|validating|processing|creating)\b/,
  /is invalid due to a previous error/,
  /\bWebGL: INVALID_|\bGL_INVALID_|\bGL ERROR\b/,
  /\bDevice was lost\b|\bCONTEXT_LOST_WEBGL\b/,
];

// web/build.sh writes three bundles; web/loader.js downloads the WebGPU-only one when
// navigator.gpu gives an adapter, else the WebGL2-capable one, and that one's no-SIMD build when
// the browser lacks WebAssembly SIMD (see web/loader.js).
const BUNDLES = {
  webgpu: { js: 'rotlab.js', wasm: 'rotlab_bg.wasm' },
  webgl2: { js: 'rotlab-webgl.js', wasm: 'rotlab-webgl_bg.wasm' },
  nosimd: { js: 'rotlab-webgl-nosimd.js', wasm: 'rotlab-webgl-nosimd_bg.wasm' },
};

// The rotlab*.js / *.wasm files the server sent since `from` (an index into server.served).
function bundleFilesServed(from) {
  return server.served
    .slice(from)
    .map((r) => r.path.slice(r.path.lastIndexOf('/') + 1))
    .filter((f) => /^rotlab.*\.(js|wasm)$/.test(f))
    .sort();
}

const HASH_STATE = 'scene=representations&rot=euler:XYZ:30,40,50';

const timings = {};

const GIMBAL_LOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10';
const GIMBAL_UNLOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10';
// Deep links to a few scenes (checked against dist/scenes.json: real scenes, keys they read);
// each must open on its scene and keep every key it names.
const SCENE_LINKS = [
  { name: 'representations', state: 'scene=representations&rot=euler:xyz:20,30,40' },
  { name: 'euler', state: 'scene=euler&part=paths&t=0.6' },
  { name: 'gimbal', state: GIMBAL_LOCKED },
  { name: 'slerp', state: 'scene=slerp&proj=ortho&t=0.5&shells=1&fibres=4&pole=axis-angle:0,1,0,40' },
  // S³'s keys: the multiplication step, seen from a pole, with a dozen fibres and no shells.
  { name: 'hypersphere', state: 'scene=hypersphere&step=5&act=right&fibres=12&shells=0&pole=axis-angle:1,0,0,30&t=0.4' },
];
// Keys the app reads for every scene (src/app.rs), beside each scene's own (scenes.json `keys`).
const APP_KEYS = ['scene', 'cam', 'embed', 'controls'];
const WARNING_RGB = [0xcc, 0x79, 0xa7]; // palette::WARNING, the gimbal-lock highlight
const WARNING_TOLERANCE = 24;

// --- helpers ------------------------------------------------------------------------------------

function log(...args) {
  console.log('[e2e]', ...args);
}

function requireDist() {
  const needed = ['index.html', 'web/loader.js', 'web/style.css', 'scenes.json'];
  for (const b of Object.values(BUNDLES)) needed.push(b.js, b.wasm);
  const missing = needed.filter((f) => !fs.existsSync(path.join(DIST, f)));
  if (missing.length) {
    throw new Error(`${DIST} is missing ${missing.join(', ')}: build it first with \`bash web/build.sh\``);
  }
  for (const { js: name } of Object.values(BUNDLES)) {
    const js = fs.readFileSync(path.join(DIST, name), 'utf8');
    if (!/export\s+(async\s+)?function\s+start\b|export\s*\{[^}]*\bstart\b/.test(js)) {
      throw new Error(`${DIST}/${name} does not export start(): the wasm build has no web entry point (src/web.rs)`);
    }
  }
  // The deep links name scenes of the registry and only keys their scene reads (or the app's).
  const scenes = new Map(readScenes(DIST).map((s) => [s.name, s]));
  for (const { name, state } of SCENE_LINKS) {
    const scene = scenes.get(name);
    if (!scene) throw new Error(`SCENE_LINKS: ${name} is not in ${DIST}/scenes.json (${[...scenes.keys()].join(', ')})`);
    const unread = [...parseState(state).keys()].filter((k) => !APP_KEYS.includes(k) && !scene.keys.includes(k));
    if (unread.length) throw new Error(`SCENE_LINKS: the ${name} link has keys ${name} does not read: ${unread.join(', ')}`);
  }
  if (!fs.existsSync(CHROMIUM)) {
    throw new Error(`${CHROMIUM} not found: install Debian's chromium (apt-get install chromium) or set CHROMIUM`);
  }
}

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.txt': 'text/plain; charset=utf-8',
};

function startServer(root, prefix) {
  const served = [];
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = null;
    if (url.pathname.startsWith(prefix)) {
      try {
        rel = decodeURIComponent(url.pathname.slice(prefix.length));
      } catch {
        rel = null;
      }
    }
    if (rel !== null && (rel === '' || rel.endsWith('/'))) rel += 'index.html';
    const file = rel === null ? null : path.resolve(root, rel);
    const inside = file && (file === root || file.startsWith(root + path.sep));
    if (!inside || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      served.push({ path: url.pathname, status: 404 });
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
      res.end('not found\n');
      return;
    }
    const body = fs.readFileSync(file);
    const headers = {
      'Content-Type': MIME[path.extname(file)] || 'application/octet-stream',
      'Content-Length': body.length,
      'X-Content-Type-Options': 'nosniff',
    };
    if (CSP) headers['Content-Security-Policy'] = CSP;
    served.push({ path: url.pathname, status: 200 });
    res.writeHead(200, headers);
    res.end(req.method === 'HEAD' ? undefined : body);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      resolve({
        url: `http://127.0.0.1:${port}${prefix}`,
        served,
        close: () => new Promise((r) => server.close(r)),
      });
    });
  });
}

async function launch(extraArgs) {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [...BASE_ARGS, ...extraArgs],
    timeout: 60_000,
  });
}

// Collects what the page says; `problems` are what fails a test.
function watch(page) {
  const problems = [];
  const lines = [];
  page.on('console', (msg) => {
    const type = msg.type();
    const text = msg.text();
    lines.push(`[${type}] ${text}`);
    if (IGNORED_CONSOLE.some((re) => re.test(text))) return;
    if (
      type === 'error' ||
      (type === 'warning' && (text.startsWith('ERROR') || GPU_ERROR_WARNINGS.some((re) => re.test(text))))
    ) {
      problems.push(`console.${type === 'warning' ? 'warn' : type}: ${text}`);
    }
  });
  page.on('pageerror', (err) => {
    lines.push(`[pageerror] ${err.stack || err.message}`);
    problems.push(`uncaught: ${err.message}`);
  });
  page.on('requestfailed', (req) => {
    lines.push(`[requestfailed] ${req.url()} ${req.failure()?.errorText ?? ''}`);
    problems.push(`request failed: ${req.url()} ${req.failure()?.errorText ?? ''}`);
  });
  page.on('response', (resp) => {
    if (resp.status() >= 400) {
      lines.push(`[http ${resp.status()}] ${resp.url()}`);
      problems.push(`HTTP ${resp.status()}: ${resp.url()}`);
    }
  });
  return { problems, lines };
}

function saveText(name, text) {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), text);
}

async function screenshot(page, name) {
  const buf = await page.screenshot({ type: 'png', animations: 'allow', caret: 'initial' });
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), buf);
  return PNG.sync.read(buf);
}

function cropBox(png, box) {
  const x0 = Math.max(0, Math.floor(box.x));
  const y0 = Math.max(0, Math.floor(box.y));
  const x1 = Math.min(png.width, Math.ceil(box.x + box.width));
  const y1 = Math.min(png.height, Math.ceil(box.y + box.height));
  return { x0, y0, x1, y1 };
}

// Colour statistics of the canvas area of a screenshot.
function colourStats(png, box) {
  const { x0, y0, x1, y1 } = cropBox(png, box);
  const counts = new Map();
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      const key = (png.data[i] << 16) | (png.data[i + 1] << 8) | png.data[i + 2];
      counts.set(key, (counts.get(key) || 0) + 1);
    }
  }
  const total = (x1 - x0) * (y1 - y0);
  let dominant = 0;
  for (const c of counts.values()) dominant = Math.max(dominant, c);
  return { distinct: counts.size, dominantFraction: total ? dominant / total : 1, total };
}

function diffFraction(a, b, box) {
  assert.equal(a.width, b.width);
  assert.equal(a.height, b.height);
  const { x0, y0, x1, y1 } = cropBox(a, box);
  let changed = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      const d =
        Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
      if (d > 24) changed++;
    }
  }
  return changed / ((x1 - x0) * (y1 - y0));
}

// Pixels of the canvas area within ±tol per channel of rgb.
function countNear(png, box, rgb, tol) {
  const { x0, y0, x1, y1 } = cropBox(png, box);
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      if (
        Math.abs(png.data[i] - rgb[0]) <= tol &&
        Math.abs(png.data[i + 1] - rgb[1]) <= tol &&
        Math.abs(png.data[i + 2] - rgb[2]) <= tol
      ) {
        n++;
      }
    }
  }
  return n;
}

function assertNotBlank(png, box, what) {
  const stats = colourStats(png, box);
  assert.ok(stats.distinct >= 32, `${what}: only ${stats.distinct} distinct colours in the canvas area: blank?`);
  assert.ok(stats.dominantFraction < 0.98, `${what}: one colour covers ${(100 * stats.dominantFraction).toFixed(1)} % of the canvas`);
  return stats;
}

// Does the state's value for `key` say what the link gave (values may be re-printed)?
function sameValue(key, given, seen) {
  if (seen === undefined) return false;
  if (given === seen) return true;
  if (['rot', 'from', 'to', 'cam', 'pole'].includes(key)) return sameRotation(given, seen);
  const a = Number(given);
  const b = Number(seen);
  return given.trim() !== '' && Number.isFinite(a) && Number.isFinite(b) && Math.abs(a - b) <= 1e-6;
}

// A few frames plus a little time, so eframe repaints after the last change.
const settle = (page, ms = 600) => settleFrames(page, ms);

// --- rotation specs (shared/spec/rotations.md), to compare the app's state with what was set ----

const DEG = Math.PI / 180;

function numbers(text, count, what) {
  const parts = text.split(',').map((s) => s.trim());
  const values = parts.map(Number);
  if (parts.length !== count || values.some((v, i) => parts[i] === '' || !Number.isFinite(v))) {
    throw new Error(`${what}: expected ${count} numbers, got "${text}"`);
  }
  return values;
}

function matMul(a, b) {
  const r = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}

function axisAngleMatrix([x, y, z], angle) {
  const n = Math.hypot(x, y, z);
  if (!(n > 1e-12)) throw new Error('zero axis');
  [x, y, z] = [x / n, y / n, z / n];
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const t = 1 - c;
  return [
    t * x * x + c, t * x * y - s * z, t * x * z + s * y,
    t * x * y + s * z, t * y * y + c, t * y * z - s * x,
    t * x * z - s * y, t * y * z + s * x, t * z * z + c,
  ];
}

function quatMatrix(w, x, y, z) {
  const n = Math.hypot(w, x, y, z);
  if (!(n > 1e-12)) throw new Error('zero quaternion');
  [w, x, y, z] = [w / n, x / n, y / n, z / n];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ];
}

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

export function specMatrix(spec) {
  const [kind, ...rest] = spec.trim().split(':');
  switch (kind) {
    case 'wxyz': {
      const [w, x, y, z] = numbers(rest.join(':'), 4, spec);
      return quatMatrix(w, x, y, z);
    }
    case 'xyzw': {
      const [x, y, z, w] = numbers(rest.join(':'), 4, spec);
      return quatMatrix(w, x, y, z);
    }
    case 'euler':
    case 'euler-rad': {
      const [seq, args] = rest;
      if (!/^([xyz]{3}|[XYZ]{3})$/.test(seq ?? '')) throw new Error(`bad sequence in ${spec}`);
      const k = kind === 'euler' ? DEG : 1;
      const angles = numbers(args ?? '', 3, spec).map((a) => a * k);
      const rs = [...seq].map((axis, i) => axisAngleMatrix(AXES[axis.toLowerCase()], angles[i]));
      // intrinsic (UPPER): R = R1 R2 R3; extrinsic (lower): R = R3 R2 R1
      return seq === seq.toUpperCase() ? matMul(matMul(rs[0], rs[1]), rs[2]) : matMul(matMul(rs[2], rs[1]), rs[0]);
    }
    case 'axis-angle': {
      const [x, y, z, deg] = numbers(rest.join(':'), 4, spec);
      return axisAngleMatrix([x, y, z], deg * DEG);
    }
    case 'rotvec': {
      const v = numbers(rest.join(':'), 3, spec);
      const angle = Math.hypot(...v);
      return angle < 1e-12 ? [1, 0, 0, 0, 1, 0, 0, 0, 1] : axisAngleMatrix(v, angle);
    }
    case 'matrix':
      return numbers(rest.join(':'), 9, spec);
    default:
      throw new Error(`unknown rotation spec "${spec}"`);
  }
}

function parseState(state) {
  const map = new Map();
  for (const part of state.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const key = eq < 0 ? part : part.slice(0, eq);
    const value = eq < 0 ? '' : part.slice(eq + 1);
    try {
      map.set(decodeURIComponent(key), decodeURIComponent(value));
    } catch {
      map.set(key, value);
    }
  }
  return map;
}

function sameRotation(specA, specB, tol = 2e-3) {
  try {
    const a = specMatrix(specA);
    const b = specMatrix(specB);
    return a.every((v, i) => Math.abs(v - b[i]) <= tol);
  } catch {
    return false;
  }
}

async function pollUntil(fn, timeoutMs, what) {
  const t0 = Date.now();
  let last;
  for (;;) {
    last = await fn();
    if (last.ok) return last;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}; last: ${JSON.stringify(last)}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

// Resolves once the app in `page` has started (or panicked: callers check appPanic).
function appStarted(page) {
  return page.waitForFunction(() => document.body.dataset.appReady || document.body.dataset.appPanic !== undefined, null, {
    timeout: READY_TIMEOUT_MS,
    polling: 100,
  });
}

function bodySignals(page) {
  return page.evaluate(() => {
    const status = document.getElementById('rotlab-status');
    return {
      ...document.body.dataset,
      hash: location.hash,
      statusHidden: !status || status.hidden || getComputedStyle(status).display === 'none',
      statusText: status ? status.innerText : null,
    };
  });
}

// --- the suite ----------------------------------------------------------------------------------

let server;
let distError = null;
try {
  requireDist();
} catch (err) {
  distError = err;
}

// Fails (never skips) when there is nothing to test.
test('dist/ is built and has the web entry point', () => {
  if (distError) throw distError;
});

before(async () => {
  if (distError) throw distError;
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  server = await startServer(DIST, SUBPATH);
  log(`serving ${DIST} at ${server.url}${CSP ? ` with CSP "${CSP}"` : ''}`);
});

after(async () => {
  if (server) await server.close();
  saveText('e2e-timings.json', `${JSON.stringify(timings, null, 2)}\n`);
});

for (const { backend, args, colorScheme } of [
  { backend: 'webgpu', args: WEBGPU_ARGS, colorScheme: 'light' },
  { backend: 'webgl2', args: [], colorScheme: 'dark' },
]) {
  describe(`${backend} (${colorScheme} theme)`, () => {
    let browser;
    let page;
    let watcher;
    let box;
    let scenePage; // a second tab, reloaded for every deep link below
    let sceneWatcher;
    const sceneStates = {}; // scene name -> data-rotlab-state after loading its link
    const sceneShots = {}; // scene name -> decoded screenshot

    before(async () => {
      browser = await launch(args);
      const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, colorScheme });
      page = await context.newPage();
      watcher = watch(page);
    });

    after(async () => {
      if (sceneWatcher) saveText(`e2e-${backend}-scenes-console.txt`, `${sceneWatcher.lines.join('\n')}\n`);
      if (scenePage) await scenePage.close().catch(() => {});
      if (watcher) saveText(`e2e-${backend}-console.txt`, `${watcher.lines.join('\n')}\n`);
      if (page) await page.screenshot({ path: path.join(ARTIFACTS, `e2e-${backend}-final.png`) }).catch(() => {});
      if (browser) await browser.close();
    });

    test(`starts on ${backend} and reports first-frame time`, async () => {
      const t0 = Date.now();
      const servedBefore = server.served.length;
      await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
      try {
        await page.waitForFunction(
          () => {
            const d = document.body.dataset;
            return d.appReady || d.appPanic !== undefined || d.appError;
          },
          null,
          { timeout: READY_TIMEOUT_MS, polling: 100 },
        );
      } catch (err) {
        await screenshot(page, `e2e-${backend}-timeout.png`).catch(() => {});
        const sig = await bodySignals(page).catch(() => ({}));
        throw new Error(
          `no appReady within ${READY_TIMEOUT_MS} ms (${err.message}); page signals: ${JSON.stringify(sig)}\n` +
            `console:\n${watcher.lines.slice(-40).join('\n')}`,
        );
      }
      const sig = await bodySignals(page);
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `loader reported ${sig.appError}: ${sig.statusText}`);
      assert.equal(sig.appReady, backend, `expected backend ${backend}, app reports ${sig.appReady}`);
      // Only this backend's bundle came down, no other.
      const fetched = bundleFilesServed(servedBefore);
      assert.deepEqual(fetched, [BUNDLES[backend].js, BUNDLES[backend].wasm].sort(), `${backend} downloaded ${fetched}`);

      const firstFrame = await page.evaluate(() => {
        const mark = performance.getEntriesByName('rotlab:first-frame', 'mark')[0];
        return mark ? mark.startTime : null;
      });
      assert.ok(typeof firstFrame === 'number', 'no performance mark "rotlab:first-frame"');
      timings[backend] = { firstFrameMs: Math.round(firstFrame), readySeenAfterMs: Date.now() - t0 };
      log(`${backend}: first frame ${Math.round(firstFrame)} ms after navigation start`);

      // The loader hides its status card once start() resolves.
      await page.waitForFunction(
        () => {
          const s = document.getElementById('rotlab-status');
          return s && (s.hidden || getComputedStyle(s).display === 'none');
        },
        null,
        { timeout: 15_000 },
      );

      const geometry = await page.evaluate(() => {
        const c = document.getElementById('rotlab-canvas');
        const r = c.getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height, bufW: c.width, bufH: c.height };
      });
      box = geometry;
      assert.ok(
        geometry.width >= VIEWPORT.width * 0.98 && geometry.height >= VIEWPORT.height * 0.98,
        `canvas does not fill the page: ${JSON.stringify(geometry)}`,
      );
      assert.ok(geometry.bufW > 0 && geometry.bufH > 0, `canvas has no drawing buffer: ${JSON.stringify(geometry)}`);
    });

    test('with no hash, opens on the slerp scene', async () => {
      assert.ok(box, 'the app did not start');
      const sig = await bodySignals(page);
      log(`${backend}: state with no hash: ${sig.rotlabState}`);
      assert.ok(sig.rotlabState, `no data-rotlab-state after start: ${JSON.stringify(sig)}`);
      assert.ok(sig.rotlabState.startsWith('scene=slerp'), `default state does not start with scene=slerp: ${sig.rotlabState}`);
    });

    test('canvas is not blank', async () => {
      assert.ok(box, 'the app did not start');
      await settle(page);
      const png = await screenshot(page, `e2e-${backend}-initial.png`);
      const stats = colourStats(png, box);
      log(`${backend}: ${stats.distinct} distinct colours, dominant colour covers ${(100 * stats.dominantFraction).toFixed(1)} %`);
      assert.ok(stats.distinct >= 32, `only ${stats.distinct} distinct colours in the canvas area: blank?`);
      assert.ok(stats.dominantFraction < 0.98, `one colour covers ${(100 * stats.dominantFraction).toFixed(1)} % of the canvas`);
    });

    test('follows a hash change', async () => {
      assert.ok(box, 'the app did not start');
      const initial = await bodySignals(page);
      assert.ok(initial.rotlabState, `no data-rotlab-state after start: ${JSON.stringify(initial)}`);
      const target = parseState(HASH_STATE).get('rot');
      assert.ok(
        !sameRotation(parseState(initial.rotlabState).get('rot') ?? 'wxyz:1,0,0,0', target),
        `the initial state already has the target rotation: ${initial.rotlabState}`,
      );
      await settle(page, 300);
      const before = await screenshot(page, `e2e-${backend}-before-hash.png`);

      await page.evaluate((h) => {
        location.hash = h;
      }, `#${HASH_STATE}`);

      const seen = await pollUntil(
        async () => {
          const sig = await bodySignals(page);
          const state = parseState(sig.rotlabState ?? '');
          return { ok: state.has('rot') && sameRotation(state.get('rot'), target), state: sig.rotlabState, hash: sig.hash };
        },
        15_000,
        `data-rotlab-state with rot = ${target}`,
      );
      log(`${backend}: state after hash change: ${seen.state}`);
      const scene = parseState(seen.state).get('scene');
      if (scene !== 'slerp') log(`${backend}: note: the app shows scene=${scene}, not the requested slerp`);

      // location.hash stays in step with the state.
      await pollUntil(
        async () => {
          const sig = await bodySignals(page);
          let hash = sig.hash.replace(/^#/, '');
          let state = sig.rotlabState ?? '';
          try {
            hash = decodeURIComponent(hash);
            state = decodeURIComponent(state);
          } catch {}
          return { ok: hash === state, hash: sig.hash, state: sig.rotlabState };
        },
        5_000,
        'location.hash to equal data-rotlab-state',
      );

      await settle(page);
      const afterPng = await screenshot(page, `e2e-${backend}-after-hash.png`);
      const changed = diffFraction(before, afterPng, box);
      log(`${backend}: ${(100 * changed).toFixed(2)} % of canvas pixels changed after the hash change`);
      assert.ok(changed > 0.002, `the picture did not change after the hash change (${(100 * changed).toFixed(3)} % of pixels)`);
    });

    if (backend === 'webgl2') {
      test('opens a deep link (state in the hash at load)', async () => {
        assert.ok(box, 'the app did not start');
        const rot = 'axis-angle:0,0,1,90';
        const deep = await page.context().newPage();
        const deepWatcher = watch(deep);
        try {
          await deep.goto(`${server.url}index.html#scene=gimbal&rot=${rot}`, { waitUntil: 'load' });
          await appStarted(deep);
          const seen = await pollUntil(
            async () => {
              const sig = await bodySignals(deep);
              const state = parseState(sig.rotlabState ?? '');
              return { ok: state.has('rot') && sameRotation(state.get('rot'), rot), state: sig.rotlabState, panic: sig.appPanic };
            },
            10_000,
            `data-rotlab-state with rot = ${rot}`,
          );
          log(`${backend}: deep link #rot=${rot} gives state ${seen.state}`);
          await screenshot(deep, `e2e-${backend}-deep-link.png`);
          assert.deepEqual(deepWatcher.problems, [], `deep-link page reported problems:\n${deepWatcher.problems.join('\n')}`);
        } finally {
          saveText(`e2e-${backend}-deep-link-console.txt`, `${deepWatcher.lines.join('\n')}\n`);
          await deep.close();
        }
      });
    }

    test('no console errors, no panic', async () => {
      const sig = await bodySignals(page);
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.deepEqual(watcher.problems, [], `page reported problems:\n${watcher.problems.join('\n')}`);
    });

    // Loads index.html#state as a fresh document in the scene tab; resolves once the app is
    // ready and has published its state. Returns the state, the canvas box and the problems
    // (console errors etc.) reported during this load.
    async function openState(state) {
      if (!scenePage) {
        scenePage = await page.context().newPage();
        sceneWatcher = watch(scenePage);
      }
      const p = scenePage;
      await p.goto('about:blank');
      const firstProblem = sceneWatcher.problems.length;
      const t0 = Date.now();
      await p.goto(`${server.url}index.html#${state}`, { waitUntil: 'load' });
      try {
        await p.waitForFunction(
          () => {
            const d = document.body.dataset;
            return d.appReady || d.appPanic !== undefined || d.appError;
          },
          null,
          { timeout: READY_TIMEOUT_MS, polling: 100 },
        );
      } catch (err) {
        const sig = await bodySignals(p).catch(() => ({}));
        throw new Error(`#${state}: no appReady within ${READY_TIMEOUT_MS} ms (${err.message}); page signals: ${JSON.stringify(sig)}`);
      }
      let sig = await bodySignals(p);
      assert.equal(sig.appPanic, undefined, `#${state}: app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `#${state}: loader reported ${sig.appError}: ${sig.statusText}`);
      assert.equal(sig.appReady, backend, `#${state}: expected backend ${backend}, app reports ${sig.appReady}`);
      await pollUntil(async () => ({ ok: !!(await bodySignals(p)).rotlabState }), 10_000, `data-rotlab-state after #${state}`);
      await settle(p);
      sig = await bodySignals(p);
      const geometry = await p.evaluate(() => {
        const r = document.getElementById('rotlab-canvas').getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height };
      });
      return { state: sig.rotlabState, box: geometry, loadMs: Date.now() - t0, problems: sceneWatcher.problems.slice(firstProblem) };
    }

    for (const { name, state } of SCENE_LINKS) {
      test(`scene ${name}: opens from its deep link and renders`, async () => {
        assert.ok(box, 'the app did not start');
        const seen = await openState(state);
        log(`${backend}: #${state} -> ${seen.state} (${seen.loadMs} ms)`);
        sceneStates[name] = seen.state;
        const png = await screenshot(scenePage, `scene-${name}-${backend}.png`);
        sceneShots[name] = png;
        assert.ok(seen.state.startsWith(`scene=${name}`), `state does not start with scene=${name}: ${seen.state}`);
        const given = parseState(state);
        const got = parseState(seen.state);
        for (const [key, value] of given) {
          assert.ok(got.has(key), `key ${key} of #${state} is missing from the state ${seen.state}`);
          assert.ok(sameValue(key, value, got.get(key)), `${key}=${value} became ${key}=${got.get(key)} (state ${seen.state})`);
        }
        const stats = assertNotBlank(png, seen.box, `scene ${name}`);
        log(`${backend}: scene ${name}: ${stats.distinct} distinct colours, dominant ${(100 * stats.dominantFraction).toFixed(1)} %`);
        assert.deepEqual(seen.problems, [], `#${state} reported problems:\n${seen.problems.join('\n')}`);
      });

      test(`scene ${name}: deep link round-trips`, async () => {
        const first = sceneStates[name];
        assert.ok(first, `scene ${name} did not load`);
        const again = await openState(first);
        log(`${backend}: round trip #${first} -> ${again.state}`);
        assert.equal(again.state, first, 'reloading the page from its own state gives another state');
        assert.deepEqual(again.problems, [], `#${first} reported problems:\n${again.problems.join('\n')}`);
      });
    }

    test('gimbal lock is highlighted in the warning colour', async () => {
      const locked = sceneShots.gimbal;
      assert.ok(locked && sceneStates.gimbal, 'the gimbal scene did not load');
      assert.equal(SCENE_LINKS.find((l) => l.name === 'gimbal').state, GIMBAL_LOCKED, 'the gimbal screenshot is not of the locked link');
      const unlockedLoad = await openState(GIMBAL_UNLOCKED);
      const unlocked = await screenshot(scenePage, `scene-gimbal-unlocked-${backend}.png`);
      assert.deepEqual(unlockedLoad.problems, [], `#${GIMBAL_UNLOCKED} reported problems:\n${unlockedLoad.problems.join('\n')}`);
      assertNotBlank(unlocked, unlockedLoad.box, 'unlocked gimbal');
      const nLocked = countNear(locked, unlockedLoad.box, WARNING_RGB, WARNING_TOLERANCE);
      const nUnlocked = countNear(unlocked, unlockedLoad.box, WARNING_RGB, WARNING_TOLERANCE);
      timings[`${backend}-gimbal-warning-pixels`] = { locked: nLocked, unlocked: nUnlocked };
      log(`${backend}: warning-coloured pixels: locked ${nLocked}, unlocked ${nUnlocked}`);
      assert.ok(nLocked > 300, `only ${nLocked} warning-coloured pixels in the locked gimbal (#${GIMBAL_LOCKED})`);
      assert.ok(
        nLocked > 5 * nUnlocked,
        `locked gimbal has ${nLocked} warning-coloured pixels, not > 5x the unlocked ${nUnlocked} (#${GIMBAL_UNLOCKED})`,
      );
    });

    // Faults: the canvas squeezed to 0×0 and 1×1, and hidden and shown (as an iframe or a
    // minimised window is): no panic, no GPU validation error, and the scene draws again after.
    test('canvas 0x0, 1x1, hidden and shown: no panic, still draws', async () => {
      assert.ok(box, 'the app did not start');
      // The scene tab opened since is in front; a background tab gets no frames (nor screenshots).
      await page.bringToFront();
      const firstProblem = watcher.problems.length;
      const framesBefore = Number((await bodySignals(page)).frames ?? 0);
      for (const css of ['width: 0px; height: 0px', 'display: none', 'width: 1px; height: 1px', '']) {
        await page.evaluate((c) => {
          document.getElementById('rotlab-canvas').style.cssText = c;
        }, css);
        await settle(page, 300);
        const sig = await bodySignals(page);
        assert.equal(sig.appPanic, undefined, `app panicked with canvas style "${css}": ${sig.appPanic}`);
      }
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await settle(page);
      const sig = await bodySignals(page);
      assert.ok(Number(sig.frames ?? 0) > framesBefore, `no frame drawn after the resizes (frames ${sig.frames})`);
      const png = await screenshot(page, `e2e-${backend}-after-resizes.png`);
      assertNotBlank(png, box, 'after 0x0, 1x1 and hide/show');
      const problems = watcher.problems.slice(firstProblem);
      assert.deepEqual(problems, [], `problems during the resizes:\n${problems.join('\n')}`);
    });

    // A high-DPI screen: the drawing buffer is 2x the CSS size and the scene draws. The browser
    // runs at a real scale factor (--force-device-scale-factor, no viewport emulation): CDP's
    // emulated DPR reports devicePixelContentBoxSize in CSS px, and its DPR changes do not fire
    // the `(resolution)` media query that eframe listens to, so a DPR *change* is left to the
    // egui-side test in tests/app/state.rs.
    test('device pixel ratio 2: a 2x drawing buffer, and the scene draws', async () => {
      assert.ok(box, 'the app did not start');
      const hiBrowser = await launch([...args, '--force-device-scale-factor=2', `--window-size=${VIEWPORT.width},${VIEWPORT.height}`]);
      try {
        const hi = await (await hiBrowser.newContext({ viewport: null, colorScheme })).newPage();
        const hiWatcher = watch(hi);
        await hi.goto(`${server.url}index.html#${GIMBAL_LOCKED}`, { waitUntil: 'load' });
        await appStarted(hi);
        const g = await pollUntil(
          async () => {
            const r = await hi.evaluate(() => {
              const c = document.getElementById('rotlab-canvas');
              const b = c.getBoundingClientRect();
              return {
                x: b.x,
                y: b.y,
                width: b.width,
                height: b.height,
                bufW: c.width,
                bufH: c.height,
                dpr: devicePixelRatio,
                panic: document.body.dataset.appPanic,
              };
            });
            return { ok: r.panic !== undefined || (r.dpr === 2 && Math.abs(r.bufW - 2 * r.width) <= 2), ...r };
          },
          10_000,
          'a drawing buffer of twice the canvas CSS width',
        );
        assert.equal(g.panic, undefined, `app panicked at DPR 2: ${g.panic}`);
        await settle(hi);
        const png = await screenshot(hi, `e2e-${backend}-dpr2.png`);
        const k = png.width / VIEWPORT.width; // screenshot pixels per CSS px
        assertNotBlank(png, { x: k * g.x, y: k * g.y, width: k * g.width, height: k * g.height }, 'DPR 2');
        log(`${backend}: DPR 2: buffer ${g.bufW}x${g.bufH} for a ${g.width}x${g.height} CSS px canvas`);
        assert.deepEqual(hiWatcher.problems, [], `DPR 2 page reported problems:\n${hiWatcher.problems.join('\n')}`);
      } finally {
        await hiBrowser.close().catch(() => {});
      }
    });

    if (backend === 'webgpu') {
      // Fault: the GPU process dies (CDP Browser.crashGpuProcess, as chrome://gpucrash does), so
      // the page's WebGPU device is lost. The page must say so in words (and never panic), not
      // leave a dead canvas.
      test('GPU device lost: the page says so', async () => {
        assert.ok(box, 'the app did not start');
        const cdp = await browser.newBrowserCDPSession();
        await cdp.send('Browser.crashGpuProcess');
        await cdp.detach().catch(() => {});
        const seen = await pollUntil(
          async () => {
            const sig = await bodySignals(page);
            const lost = sig.gpuLost !== undefined;
            return { ok: lost && !sig.statusHidden, lost, status: sig.statusText, panic: sig.appPanic };
          },
          20_000,
          'the device-lost message in #rotlab-status',
        );
        log(`${backend}: after a GPU process crash the page says: ${seen.status}`);
        assert.match(seen.status ?? '', /graphics device was lost/i);
        assert.equal(seen.panic, undefined, 'the app panicked on device loss');
      });
    }
  });
}

// The loader's messages when something is missing (never a blank canvas).
describe('loader messages', () => {
  let browser;

  before(async () => {
    browser = await launch([]);
  });

  after(async () => {
    if (browser) await browser.close();
  });

  async function pageWith(initScript) {
    const context = await browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 1 });
    await context.addInitScript(initScript);
    const page = await context.newPage();
    const watcher = watch(page);
    return { context, page, watcher };
  }

  async function expectMessage(name, initScript, code, pattern) {
    const { context, page, watcher } = await pageWith(initScript);
    try {
      await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
      await page.waitForFunction(
        () => document.body.dataset.appError || document.body.dataset.appReady || document.body.dataset.appPanic !== undefined,
        null,
        { timeout: READY_TIMEOUT_MS, polling: 100 },
      );
      const sig = await bodySignals(page);
      await screenshot(page, `e2e-message-${name}.png`);
      saveText(`e2e-message-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appReady, undefined, `app started although it should not: ${JSON.stringify(sig)}`);
      assert.equal(sig.appError, code, `loader error code: ${JSON.stringify(sig)}`);
      assert.equal(sig.statusHidden, false, 'the status message is hidden');
      assert.match(sig.statusText, pattern);
      const uncaught = watcher.lines.filter((l) => l.startsWith('[pageerror]'));
      assert.deepEqual(uncaught, [], 'uncaught errors');
      return { sig, watcher };
    } finally {
      await context.close();
    }
  }

  test('no WebAssembly', async () => {
    await expectMessage(
      'no-wasm',
      () => {
        delete globalThis.WebAssembly;
      },
      'no-wasm',
      /WebAssembly/,
    );
  });

  test('neither WebGPU nor WebGL2 (preflight: nothing downloaded)', async () => {
    const before = server.served.length;
    await expectMessage(
      'no-gpu',
      () => {
        Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return /^(webgl|webgl2|experimental-webgl|webgpu)$/.test(type) ? null : getContext.call(this, type, ...rest);
        };
      },
      'no-gpu',
      /WebGPU or WebGL2/,
    );
    const wasmFetched = server.served.slice(before).some((r) => r.path.endsWith('.wasm'));
    assert.equal(wasmFetched, false, 'the wasm was downloaded although nothing could draw it');
  });

  test('without WebAssembly SIMD: the no-SIMD bundle starts on WebGL2', async () => {
    const context = await browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 1 });
    await context.addInitScript(() => {
      WebAssembly.validate = () => false; // the loader's SIMD probe fails
    });
    const page = await context.newPage();
    const watcher = watch(page);
    const before = server.served.length;
    try {
      await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
      await page.waitForFunction(
        () => document.body.dataset.appError || document.body.dataset.appReady || document.body.dataset.appPanic !== undefined,
        null,
        { timeout: READY_TIMEOUT_MS, polling: 100 },
      );
      const sig = await bodySignals(page);
      saveText('e2e-nosimd-console.txt', `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `loader reported ${sig.appError}: ${sig.statusText}`);
      assert.equal(sig.appReady, 'webgl2');
      const fetched = bundleFilesServed(before);
      assert.deepEqual(fetched, [BUNDLES.nosimd.js, BUNDLES.nosimd.wasm].sort(), `downloaded ${fetched}`);
      assert.deepEqual([...watcher.problems], [], 'console errors');
    } finally {
      await context.close();
    }
  });

  test('start() rejects when no adapter and no WebGL2 context', async () => {
    const { sig } = await expectMessage(
      'start-rejects',
      () => {
        if (navigator.gpu) {
          GPU.prototype.requestAdapter = async () => null;
        } else {
          Object.defineProperty(Navigator.prototype, 'gpu', {
            get: () => ({ requestAdapter: async () => null, getPreferredCanvasFormat: () => 'bgra8unorm' }),
            configurable: true,
          });
        }
        // Keep the loader's preflight passing (its probe canvas gets WebGL2, so it loads the
        // WebGL2-capable bundle), so that start() itself has to fail on the app's canvas.
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          const refused = this.id === 'rotlab-canvas' && /^(webgl|webgl2|experimental-webgl|webgpu)$/.test(type);
          return refused ? null : getContext.call(this, type, ...rest);
        };
      },
      'start',
      /could not start/,
    );
    assert.equal(sig.appPanic, undefined, `start() should reject, not panic: ${sig.appPanic}`);
  });
});

// The loader's backend choice ("never a black screen", web/loader.js): it takes what has been
// shown to work, not navigator.gpu alone. In the WebGPU-capable browser: a failing adapter or
// device request, or a device lost in the first frames, must end on a drawing WebGL2 page (a
// reload with the WebGL2-capable bundle, said in one quiet line); a Safari user agent gets
// WebGL2; `backend=webgpu|webgl2` in the hash forces either.
describe('backend choice', () => {
  const SAFARI_UA =
    'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/26.0 Safari/605.1.15';
  let browser;

  before(async () => {
    browser = await launch(WEBGPU_ARGS);
  });

  after(async () => {
    if (browser) await browser.close();
  });

  // Opens the page (after `initScript`, with `userAgent`), waits until `done(dataset)` holds on a
  // page that has drawn (across the loader's own reload), and checks that it draws.
  async function openChoice(name, { initScript, userAgent, hash = '', done = (d) => !!d.appReady } = {}) {
    const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...(userAgent ? { userAgent } : {}) });
    if (initScript) await context.addInitScript(initScript);
    const page = await context.newPage();
    const watcher = watch(page);
    let loads = 0;
    let problemsFrom = 0;
    // One per document (the loader's reload makes a second); history changes do not count.
    page.on('domcontentloaded', () => {
      loads++;
      problemsFrom = watcher.problems.length;
    });
    const servedFrom = server.served.length;
    const t0 = Date.now();
    try {
      await page.goto(`${server.url}index.html${hash}`, { waitUntil: 'load' });
      const seen = await pollUntil(
        async () => {
          const d = await page
            .evaluate(() => ({ ...document.body.dataset }))
            .catch((err) => ({ evalError: err.message })); // the page is reloading
          const failed = (d.appPanic !== undefined || d.appError) && d.backendSwitch === undefined;
          return { ok: !!(d.appReady && done(d)) || !!failed, done: !!(d.appReady && done(d)), ...d };
        },
        READY_TIMEOUT_MS,
        `${name}: a drawing page`,
      );
      await settle(page);
      const sig = await bodySignals(page);
      const box = await page.locator('#rotlab-canvas').boundingBox();
      const png = await screenshot(page, `e2e-backend-${name}.png`);
      saveText(`e2e-backend-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appPanic, undefined, `${name}: app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `${name}: loader reported ${sig.appError}: ${sig.statusText}`);
      assert.ok(seen.done, `${name}: ${JSON.stringify(seen)}`);
      assert.equal(sig.statusHidden, true, `${name}: the status card is showing: ${sig.statusText}`);
      assertNotBlank(png, box, name);
      assert.deepEqual(watcher.problems.slice(problemsFrom), [], `${name}: problems on the final page`);
      const note = await page.evaluate(() => document.getElementById('rotlab-note')?.textContent ?? null);
      timings[`backend-${name}`] = { readyMs: Date.now() - t0, loads };
      log(`backend ${name}: ${sig.appReady} (${sig.backendWhy}) after ${Date.now() - t0} ms, ${loads} load(s); note: ${note}`);
      return { context, page, sig, note, loads, fetched: bundleFilesServed(servedFrom), servedFrom };
    } catch (err) {
      saveText(`e2e-backend-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      await context.close();
      throw err;
    }
  }

  const webgl2Pair = [BUNDLES.webgl2.js, BUNDLES.webgl2.wasm].sort();
  const webgpuPair = [BUNDLES.webgpu.js, BUNDLES.webgpu.wasm].sort();

  test('requestAdapter gives null: WebGL2 at once, said in a quiet line', async () => {
    const r = await openChoice('no-adapter', {
      initScript: () => {
        GPU.prototype.requestAdapter = async () => null;
      },
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'no-adapter');
      assert.equal(r.loads, 1, 'no reload needed');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.match(r.note ?? '', /WebGL2.*no adapter/);
    } finally {
      await r.context.close();
    }
  });

  test('requestDevice fails: the page switches itself to WebGL2', async () => {
    const r = await openChoice('no-device', {
      initScript: () => {
        GPUAdapter.prototype.requestDevice = async () => {
          throw new DOMException('refused for the test', 'OperationError');
        };
      },
      done: (d) => d.backendWhy === 'switched',
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.loads, 2, 'one reload');
      assert.deepEqual(r.fetched, [...webgpuPair, ...webgl2Pair].sort());
      assert.match(r.note ?? '', /^Drawing with WebGL2: WebGPU did not work here \(WebGPU did not start: .*refused for the test/);
    } finally {
      await r.context.close();
    }
  });

  test('device lost in the first frames: WebGL2, remembered for the session', async () => {
    const r = await openChoice('device-lost', {
      initScript: () => {
        const requestDevice = GPUAdapter.prototype.requestDevice;
        GPUAdapter.prototype.requestDevice = async function (...args) {
          const device = await requestDevice.apply(this, args);
          const lost = new Promise((resolve) => {
            setTimeout(() => {
              const info = Object.create(GPUDeviceLostInfo.prototype);
              Object.defineProperties(info, { reason: { value: 'unknown' }, message: { value: 'lost for the test' } });
              resolve(info);
            }, 1500);
          });
          Object.defineProperty(device, 'lost', { get: () => lost, configurable: true });
          return device;
        };
      },
      done: (d) => d.backendWhy === 'switched',
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.loads, 2, 'one reload');
      assert.ok(r.fetched.includes(BUNDLES.webgpu.wasm) && r.fetched.includes(BUNDLES.webgl2.wasm), `downloaded ${r.fetched}`);
      assert.match(r.note ?? '', /graphics device was lost: lost for the test/);
      // A reload in the same tab stays on WebGL2 without trying WebGPU again.
      const from = server.served.length;
      await r.page.reload({ waitUntil: 'load' });
      await appStarted(r.page);
      const again = await bodySignals(r.page);
      assert.equal(again.appReady, 'webgl2');
      assert.equal(again.backendWhy, 'switched');
      assert.deepEqual(bundleFilesServed(from), webgl2Pair);
    } finally {
      await r.context.close();
    }
  });

  test('a Safari user agent gets WebGL2', async () => {
    const r = await openChoice('safari', { userAgent: SAFARI_UA });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'webkit');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.equal(r.note, null, 'no note for the usual choice');
    } finally {
      await r.context.close();
    }
  });

  test('backend=webgpu on a Safari user agent takes WebGPU', async () => {
    const r = await openChoice('safari-forced-webgpu', { userAgent: SAFARI_UA, hash: '#scene=gimbal&backend=webgpu' });
    try {
      assert.equal(r.sig.appReady, 'webgpu');
      assert.equal(r.sig.backendWhy, 'forced');
      assert.deepEqual(r.fetched, webgpuPair);
      assert.match(r.sig.rotlabState ?? '', /scene=gimbal/);
    } finally {
      await r.context.close();
    }
  });

  test('backend=webgl2 forces WebGL2 where WebGPU works', async () => {
    const r = await openChoice('forced-webgl2', { hash: '#backend=webgl2&scene=quaternion' });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'forced');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.match(r.sig.rotlabState ?? '', /scene=quaternion/);
    } finally {
      await r.context.close();
    }
  });
});
