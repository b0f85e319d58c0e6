// What the browser tests share, whichever engine drives the page (Chromium through playwright-core
// in e2e.test.mjs; Firefox and WebKitGTK through engines.mjs): where dist/ and the artifacts are,
// the static server with the page's CSP, the bundles, pixel checks on decoded screenshots
// (pngjs), the URL-hash state and rotation specs (shared/spec/rotations.md), and polling.
//
// Environment: ROTLAB_DIST (default <repo>/dist), ROTLAB_ARTIFACTS (default <repo>/tests/artifacts),
// ROTLAB_E2E_READY_TIMEOUT_MS (default 120000), ROTLAB_E2E_CSP=0 to serve without the CSP header.

import assert from 'node:assert/strict';
import crypto from 'node:crypto';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { BUNDLE_NAMES, bundleFiles } from '../../web/policy.js';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const ROOT = path.resolve(HERE, '..', '..');
export const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(ROOT, 'dist'));
export const ARTIFACTS = path.resolve(process.env.ROTLAB_ARTIFACTS || path.join(ROOT, 'tests', 'artifacts'));
export const READY_TIMEOUT_MS = Number(process.env.ROTLAB_E2E_READY_TIMEOUT_MS || 120_000);
export const CSP = process.env.ROTLAB_E2E_CSP === '0' ? null : "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
export const SUBPATH = '/course/week-3/rotlab/'; // the page must work from any sub-path
export const VIEWPORT = { width: 1024, height: 700 };

// web/build.sh writes three bundles; web/loader.js downloads the WebGPU-only one when
// navigator.gpu gives an adapter, else the WebGL2-capable one, and that one's no-SIMD build when
// the browser lacks WebAssembly SIMD (the policy and the names: web/policy.js).
export const BUNDLES = {
  webgpu: bundleFiles(BUNDLE_NAMES.webgpu),
  webgl2: bundleFiles(BUNDLE_NAMES.webgl),
  nosimd: bundleFiles(BUNDLE_NAMES.webglNoSimd),
};

// The rotlab*.js / *.wasm files `server` sent since `from` (an index into server.served).
export function bundleFilesServed(server, from) {
  return server.served
    .slice(from)
    .map((r) => r.path.slice(r.path.lastIndexOf('/') + 1))
    .filter((f) => /^rotlab.*\.(js|wasm)$/.test(f))
    .sort();
}

export const MIME = {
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

// Serves `root` under `prefix`. `inject` ({name: script source}) is for engines whose driver
// cannot run a script before the page's own (WebKitGTK's WebDriver has no preload scripts):
// `index.html?inject=a,b` gets <script src="__inject/a.js"> etc. first in its <head>, served
// from `inject` (same origin, so the page's CSP allows them).
export function startServer(root, prefix, { inject = {}, csp = CSP } = {}) {
  const served = [];
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    const injected = url.pathname.startsWith(`${prefix}__inject/`) ? url.pathname.slice(prefix.length + 9).replace(/\.js$/, '') : null;
    if (injected !== null && Object.hasOwn(inject, injected)) {
      served.push({ path: url.pathname, status: 200 });
      res.writeHead(200, { 'Content-Type': MIME['.js'], 'Cache-Control': 'no-store' });
      res.end(inject[injected]);
      return;
    }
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
    let body = fs.readFileSync(file);
    const wanted = (url.searchParams.get('inject') || '').split(',').filter((n) => Object.hasOwn(inject, n));
    if (wanted.length && path.extname(file) === '.html') {
      const tags = wanted.map((n) => `<script src="__inject/${n}.js"></script>`).join('');
      body = Buffer.from(body.toString('utf8').replace(/<head>/i, (h) => `${h}${tags}`));
    }
    // Revalidated on every use, as a static host with validators serves: the browser asks each
    // time (so `served` sees every load) and a 304 lets it reuse what it cached, the compiled
    // wasm included (V8 keeps a module's code beside its HTTP cache entry), as a course page of
    // many embeds gets on a real host.
    const etag = `"${crypto.createHash('sha1').update(body).digest('base64url')}"`;
    const headers = {
      'Content-Type': MIME[path.extname(file)] || 'application/octet-stream',
      'X-Content-Type-Options': 'nosniff',
      'Cache-Control': 'no-cache',
      ETag: etag,
    };
    if (csp) headers['Content-Security-Policy'] = csp;
    if (req.headers['if-none-match'] === etag) {
      served.push({ path: url.pathname, status: 304 });
      res.writeHead(304, headers);
      res.end();
      return;
    }
    headers['Content-Length'] = body.length;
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

// `name` is relative to ARTIFACTS and may name a subfolder (`guided/…`).
export function saveText(name, text) {
  fs.mkdirSync(path.dirname(path.join(ARTIFACTS, name)), { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), text);
}

export function cropBox(png, box) {
  const x0 = Math.max(0, Math.floor(box.x));
  const y0 = Math.max(0, Math.floor(box.y));
  const x1 = Math.min(png.width, Math.ceil(box.x + box.width));
  const y1 = Math.min(png.height, Math.ceil(box.y + box.height));
  return { x0, y0, x1, y1 };
}

// Colour statistics of the canvas area of a screenshot.
export function colourStats(png, box) {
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

// The one pixel diff: pixels whose RGB differ by more than `threshold` (sum of the three
// channels) between box `boxA` of `a` and box `boxB` of `b` (the same box by default; a
// different one compares a region that moved), over the smaller of the two sizes. Returns
// { changed, total, fraction } (fraction 1 for an empty box).
export function diffPixels(a, b, boxA = { x: 0, y: 0, width: a.width, height: a.height }, boxB = boxA, threshold = 24) {
  if (boxB === boxA) {
    assert.equal(a.width, b.width);
    assert.equal(a.height, b.height);
  }
  const A = cropBox(a, boxA);
  const B = cropBox(b, boxB);
  const w = Math.min(A.x1 - A.x0, B.x1 - B.x0);
  const h = Math.min(A.y1 - A.y0, B.y1 - B.y0);
  let changed = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = ((A.y0 + y) * a.width + A.x0 + x) * 4;
      const k = ((B.y0 + y) * b.width + B.x0 + x) * 4;
      const d = Math.abs(a.data[i] - b.data[k]) + Math.abs(a.data[i + 1] - b.data[k + 1]) + Math.abs(a.data[i + 2] - b.data[k + 2]);
      if (d > threshold) changed++;
    }
  }
  const total = Math.max(0, w) * Math.max(0, h);
  return { changed, total, fraction: total > 0 ? changed / total : 1 };
}

// The fraction of `box` that changed between two screenshots of one size (diffPixels).
export function diffFraction(a, b, box, boxB = box) {
  return diffPixels(a, b, box, boxB).fraction;
}

// Pixels of the canvas area within ±tol per channel of rgb.
export function countNear(png, box, rgb, tol) {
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

export function assertNotBlank(png, box, what) {
  const stats = colourStats(png, box);
  assert.ok(stats.total > 0, `${what}: empty box ${JSON.stringify(box)}`);
  assert.ok(stats.distinct >= 32, `${what}: only ${stats.distinct} distinct colours in the canvas area: blank?`);
  assert.ok(stats.dominantFraction < 0.98, `${what}: one colour covers ${(100 * stats.dominantFraction).toFixed(1)} % of the canvas`);
  return stats;
}

// Does the state's value for `key` say what the link gave (values may be re-printed)?
export function sameValue(key, given, seen) {
  if (seen === undefined) return false;
  if (given === seen) return true;
  if (['rot', 'from', 'to', 'cam', 'pole'].includes(key)) return sameRotation(given, seen);
  const a = Number(given);
  const b = Number(seen);
  return given.trim() !== '' && Number.isFinite(a) && Number.isFinite(b) && Math.abs(a - b) <= 1e-6;
}

export async function settle(page, ms = 600) {
  // A few frames plus a little time, so eframe repaints after the last change.
  await page.evaluate(
    (wait) =>
      new Promise((resolve) => {
        let n = 0;
        const tick = () => (++n >= 4 ? setTimeout(resolve, wait) : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    ms,
  );
}

// --- rotation specs (shared/spec/rotations.md), to compare the app's state with what was set ----

export const DEG = Math.PI / 180;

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

export function parseState(state) {
  const map = new Map();
  for (const part of (state || '').replace(/^#/, '').split('&')) {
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

export function sameRotation(specA, specB, tol = 2e-3) {
  try {
    const a = specMatrix(specA);
    const b = specMatrix(specB);
    return a.every((v, i) => Math.abs(v - b[i]) <= tol);
  } catch {
    return false;
  }
}

// A fixed wait: only for pacing input (a finger's moves), never to wait for the app (wait on a
// signal: pollUntil, kit.mjs's waitReady, framesQuiet, pressAndSettle).
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Waits until the app's frames counter (`data-frames`) has not moved for `quietMs` (no repaint
// pending: an animation or a scheduled repaint is over), at most `timeoutMs`; returns the counter.
// `target`: anything with evaluate(fn) (a Playwright page or frame, an engines.mjs tab).
export async function framesQuiet(target, quietMs = 600, timeoutMs = 10_000) {
  const frames = async () => Number(await target.evaluate(() => document.body.dataset.frames || 0));
  const t0 = Date.now();
  let n = await frames();
  let since = Date.now();
  while (Date.now() - since < quietMs && Date.now() - t0 < timeoutMs) {
    await sleep(50);
    const m = await frames();
    if (m !== n) [n, since] = [m, Date.now()];
  }
  return n;
}

// --- the layout (`data-rotlab-layout` on <body>) ---------------------------------------------

// The current layout's view rectangles and panel, in CSS px of the viewport (the attribute is in
// CSS px of the canvas: the canvas's offset is added here), each { x, y, width, height }:
// { views: […] in view order, panel: … | null, canvas }. Null when the page does not say (a build
// before the attribute): callers then use their measured fallback (see layoutView).
// `target`: anything with evaluate(fn) (a Playwright page or frame, an engines.mjs tab).
export async function viewRects(target) {
  const raw = await target.evaluate(() => {
    const c = document.getElementById('rotlab-canvas');
    const r = c ? c.getBoundingClientRect() : { x: 0, y: 0, width: 0, height: 0 };
    return { layout: document.body.dataset.rotlabLayout ?? null, canvas: { x: r.x, y: r.y, width: r.width, height: r.height } };
  });
  if (!raw.layout) return null;
  const parsed = JSON.parse(raw.layout);
  const rect = (a) => (Array.isArray(a) && a.length === 4 ? { x: raw.canvas.x + a[0], y: raw.canvas.y + a[1], width: a[2], height: a[3] } : null);
  return { views: (parsed.views || []).map(rect), panel: rect(parsed.panel), canvas: raw.canvas };
}

// A point `fx`, `fy` of the way across rectangle `r` (its centre by default), as [x, y].
export const rectPoint = (r, fx = 0.5, fy = 0.5) => [r.x + fx * r.width, r.y + fy * r.height];

const inRect = (r, [x, y]) => !!r && x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;

// The page's view rectangle that holds the centre of `measured` (a box measured by hand for
// this layout, { x, y, width, height }); `measured` itself where the page does not say
// (no `data-rotlab-layout`) or no view holds it. `layout`: viewRects(…), or a target to read it
// from.
export async function layoutView(layout, measured) {
  const l = layout && typeof layout.evaluate === 'function' ? await viewRects(layout) : layout;
  return l?.views.find((v) => inRect(v, rectPoint(measured))) ?? measured;
}

// --- quaternions [w, x, y, z] (the one quaternion helper of the tests) ---------------------------

export const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz,
  aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx,
  aw * bz + ax * by - ay * bx + az * bw,
];
export const qconj = ([w, x, y, z]) => [w, -x, -y, -z];
export const qunit = (q) => q.map((v) => v / Math.hypot(...q));
export const qaxis = (axis, angle) => [Math.cos(angle / 2), ...axis.map((v) => v * Math.sin(angle / 2))];
export const qrotate = (q, v) => qmul(qmul(q, [0, ...v]), qconj(q)).slice(1);
/** Angle between the rotations of two unit quaternions (radians; q and −q alike). */
export const qangle = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])));
/** The first `wxyz:` spec in `text`, as a unit quaternion. */
export function quatIn(text) {
  const m = /wxyz:([-+\d.e]+),([-+\d.e]+),([-+\d.e]+),([-+\d.e]+)/.exec(text || '');
  assert.ok(m, `no wxyz: rotation in ${text}`);
  return qunit(m.slice(1, 5).map(Number));
}

export async function pollUntil(fn, timeoutMs, what) {
  const t0 = Date.now();
  let last;
  for (;;) {
    last = await fn();
    if (last.ok) return last;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}; last: ${JSON.stringify(last)}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

// In an embed's frame (run with frame.evaluate): what it shows now, 'live' or its poster's kind
// ('kept', 'built', 'skeleton'), or null while it shows nothing yet (web/figure.js).
export const pictureOf = () => {
  const d = document.body?.dataset;
  if (!d) return null;
  const p = document.getElementById('rotlab-poster');
  if (d.appReady && (!p || p.hidden)) return 'live';
  if (!p || p.hidden || p.dataset.ready !== '1') return null;
  return p.dataset.kind === 'skeleton' && !p.textContent.trim() ? null : p.dataset.kind || null;
};
