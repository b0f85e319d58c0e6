// What the browser tests share: dist/ served on 127.0.0.1 under a sub-path with the page's CSP,
// Chromium launched with the flags of shared/notes/platform.md (WebGPU on SwiftShader), the
// console watched for errors, and the page's readiness and state read from its data attributes.
// Environment: ROTLAB_DIST, ROTLAB_ARTIFACTS, CHROMIUM, ROTLAB_BIN, ROTLAB_E2E_READY_TIMEOUT_MS
// (as in e2e.test.mjs).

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
// The CLI (built by the test suite's cargo test) gives the answer key the page's checker shares.
export const ROTLAB_BIN = process.env.ROTLAB_BIN || path.join(ROOT, 'target', 'debug', 'rotlab');
export const READY_TIMEOUT_MS = Number(process.env.ROTLAB_E2E_READY_TIMEOUT_MS || 120_000);
export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
export const SUBPATH = '/course/week-3/rotlab/';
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
// WebGPU validation and WebGL errors come as console warnings; they mean dropped frames.
export const GPU_ERROR_WARNINGS = [
  /\n - While (calling|encoding|finishing|validating|processing|creating)\b/,
  /is invalid due to a previous error/,
  /\bWebGL: INVALID_|\bGL_INVALID_|\bGL ERROR\b/,
  /\bDevice was lost\b|\bCONTEXT_LOST_WEBGL\b|Too many active WebGL contexts/,
];

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

export function startServer(root, prefix) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = url.pathname.startsWith(prefix) ? decodeURIComponent(url.pathname.slice(prefix.length)) : null;
    if (rel !== null && (rel === '' || rel.endsWith('/'))) rel += 'index.html';
    const file = rel === null ? null : path.resolve(root, rel);
    if (!file || !file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
      res.end('not found\n');
      return;
    }
    const body = fs.readFileSync(file);
    res.writeHead(200, {
      'Content-Type': MIME[path.extname(file)] || 'application/octet-stream',
      'Content-Length': body.length,
      'X-Content-Type-Options': 'nosniff',
      'Content-Security-Policy': CSP,
    });
    res.end(body);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () =>
      resolve({ url: `http://127.0.0.1:${server.address().port}${prefix}`, close: () => new Promise((r) => server.close(r)) }),
    );
  });
}

export function launch(extraArgs) {
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...BASE_ARGS, ...extraArgs], timeout: 60_000 });
}

// Console output of the page and all its frames; `problems` fail a test.
export function watch(page) {
  const problems = [];
  const lines = [];
  page.on('console', (msg) => {
    const type = msg.type();
    const text = msg.text();
    const where = (msg.location()?.url || '').replace(/^.*\//, '');
    lines.push(`[${type}] (${where}) ${text}`);
    if (IGNORED_CONSOLE.some((re) => re.test(text))) return;
    if (type === 'error' || (type === 'warning' && (text.startsWith('ERROR') || GPU_ERROR_WARNINGS.some((re) => re.test(text))))) {
      problems.push(`console.${type === 'warning' ? 'warn' : type} (${where}): ${text}`);
    }
  });
  page.on('pageerror', (err) => {
    lines.push(`[pageerror] ${err.stack || err.message}`);
    problems.push(`uncaught: ${err.message}`);
  });
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()} ${req.failure()?.errorText ?? ''}`));
  page.on('response', (resp) => {
    if (resp.status() >= 400) problems.push(`HTTP ${resp.status()}: ${resp.url()}`);
  });
  return { problems, lines };
}

// `name` is relative to ARTIFACTS and may name a subfolder (`guided/…`).
export function saveText(name, text) {
  fs.mkdirSync(path.dirname(path.join(ARTIFACTS, name)), { recursive: true });
  fs.writeFileSync(path.join(ARTIFACTS, name), text);
}

export async function screenshot(page, name, clip) {
  const buf = await page.screenshot({ type: 'png', animations: 'allow', caret: 'initial', ...(clip ? { clip } : {}) });
  if (name) {
    fs.mkdirSync(path.dirname(path.join(ARTIFACTS, name)), { recursive: true });
    fs.writeFileSync(path.join(ARTIFACTS, name), buf);
  }
  return PNG.sync.read(buf);
}

export function parseState(state) {
  const map = new Map();
  for (const part of (state || '').replace(/^#/, '').split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const [k, v] = eq < 0 ? [part, ''] : [part.slice(0, eq), part.slice(eq + 1)];
    try {
      map.set(decodeURIComponent(k), decodeURIComponent(v));
    } catch {
      map.set(k, v);
    }
  }
  return map;
}

export async function pollUntil(fn, timeoutMs, what) {
  const t0 = Date.now();
  for (;;) {
    const last = await fn();
    if (last.ok) return last;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}; last: ${JSON.stringify(last)}`);
    await sleep(100);
  }
}

// Four animation frames plus `ms`, in the given page or frame.
export function settle(target, ms = 400) {
  return target.evaluate(
    (wait) =>
      new Promise((resolve) => {
        let n = 0;
        const tick = () => (++n >= 4 ? setTimeout(resolve, wait) : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    ms,
  );
}

export const dataset = (target) => target.evaluate(() => ({ ...document.body.dataset, hash: location.hash }));

// One key, then wait until egui has laid out the frames for it: the first new frame (up to 3 s:
// software WebGPU in headless Chromium takes 0.2–0.7 s to show a frame after a key), then until
// no frame has come for 250 ms. A key that needs no repaint costs the 3 s. Returns the state.
// `target` is the frame the app runs in (an iframe's; the page's own by default): the keys go to
// the page's focused element, the frame counter is the app's.
export async function pressAndSettle(page, key, target = page) {
  const frames = async () => Number((await dataset(target)).frames || 0);
  const before = await frames();
  await page.keyboard.press(key);
  const t = Date.now();
  let n = before;
  while (Date.now() - t < 3_000 && (n = await frames()) === before) await sleep(20);
  for (let quiet = Date.now(); n > before && Date.now() - quiet < 250 && Date.now() - t < 6_000; ) {
    await sleep(25);
    const m = await frames();
    if (m !== n) [n, quiet] = [m, Date.now()];
  }
  return (await dataset(target)).rotlabState;
}

export async function waitReady(target, what) {
  try {
    await target.waitForFunction(
      () => {
        const d = document.body?.dataset;
        return d && (d.appReady || d.appPanic !== undefined || d.appError) && d.rotlabState;
      },
      null,
      { timeout: READY_TIMEOUT_MS, polling: 100 },
    );
  } catch (err) {
    throw new Error(`${what}: no appReady within ${READY_TIMEOUT_MS} ms (${err.message}); ${JSON.stringify(await dataset(target).catch(() => ({})))}`);
  }
  const d = await dataset(target);
  assert.equal(d.appPanic, undefined, `${what}: app panicked: ${d.appPanic}`);
  assert.equal(d.appError, undefined, `${what}: loader error ${d.appError}`);
  return d;
}

export async function canvasBox(page) {
  return page.evaluate(() => {
    const r = document.getElementById('rotlab-canvas').getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height };
  });
}

// Opens `url` in a fresh context; the context is closed by `done()`, which also saves the console
// as `<name>-console.txt`.
export async function openPage(browser, name, url, contextOptions = {}) {
  const context = await browser.newContext({ viewport: { width: 1024, height: 700 }, deviceScaleFactor: 1, ...contextOptions });
  const page = await context.newPage();
  const watcher = watch(page);
  if (url) await page.goto(url, { waitUntil: 'load' });
  const done = async () => {
    saveText(`${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
    await context.close().catch(() => {});
  };
  return { context, page, watcher, done };
}
