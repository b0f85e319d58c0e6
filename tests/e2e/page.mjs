// What the browser tests share: the environment, a static server for dist/ with the page's
// Content-Security-Policy, Chromium's launch flags, console watching, screenshots decoded with
// pngjs, and the app's readiness and state signals. Imported by the *.test.mjs files (a test file
// cannot be imported without running its tests).
//
// Environment: ROTLAB_DIST (default <repo>/dist), ROTLAB_ARTIFACTS (default <repo>/tests/artifacts),
// CHROMIUM (default /usr/bin/chromium), ROTLAB_E2E_READY_TIMEOUT_MS (default 120000),
// ROTLAB_E2E_CSP=0 to serve without the CSP header.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..', '..');
export const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(ROOT, 'dist'));
export const ARTIFACTS = path.resolve(process.env.ROTLAB_ARTIFACTS || path.join(ROOT, 'tests', 'artifacts'));
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
export const READY_TIMEOUT_MS = Number(process.env.ROTLAB_E2E_READY_TIMEOUT_MS || 120_000);
export const CSP = process.env.ROTLAB_E2E_CSP === '0' ? null : "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
export const SUBPATH = '/course/week-3/rotlab/'; // the page must work from any sub-path

// From shared/notes/platform.md.
export const BASE_ARGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];
export const WEBGPU_ARGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'];
export const IGNORED_CONSOLE = [/GPU stall due to ReadPixels/];
// Chromium reports WebGPU validation errors and WebGL errors as console *warnings*; they mean
// frames are dropped (a blank canvas), so they count like errors.
export const GPU_ERROR_WARNINGS = [
  /\n - While (calling|encoding|finishing|validating|processing|creating)\b/,
  /is invalid due to a previous error/,
  /\bWebGL: INVALID_|\bGL_INVALID_|\bGL ERROR\b/,
  /\bDevice was lost\b|\bCONTEXT_LOST_WEBGL\b/,
];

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

export function startServer(root, prefix) {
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

export async function launch(extraArgs) {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [...BASE_ARGS, ...extraArgs],
    timeout: 60_000,
  });
}

// Collects what the page says; `problems` are what fails a test.
export function watch(page) {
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

export function saveText(name, text) {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), text);
}

export async function screenshot(page, name) {
  const buf = await page.screenshot({ type: 'png', animations: 'allow', caret: 'initial' });
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), buf);
  return PNG.sync.read(buf);
}

export function cropBox(png, box) {
  const x0 = Math.max(0, Math.floor(box.x));
  const y0 = Math.max(0, Math.floor(box.y));
  const x1 = Math.min(png.width, Math.ceil(box.x + box.width));
  const y1 = Math.min(png.height, Math.ceil(box.y + box.height));
  return { x0, y0, x1, y1 };
}

export function diffFraction(a, b, box) {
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

// A few frames plus `ms`, so eframe repaints after the last change; `target` is a page or a frame.
export async function settle(target, ms = 600) {
  await target.evaluate(
    (wait) =>
      new Promise((resolve) => {
        let n = 0;
        const tick = () => (++n >= 4 ? setTimeout(resolve, wait) : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    ms,
  );
}

export function parseState(state) {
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

// Resolves once the app in `page` has started (or panicked: callers check appPanic).
export function appStarted(page) {
  return page.waitForFunction(() => document.body.dataset.appReady || document.body.dataset.appPanic !== undefined, null, {
    timeout: READY_TIMEOUT_MS,
    polling: 100,
  });
}
