// Where the time to the first frame goes (not a test): N (2) loads per mode, each printed as the
// page's resource timings (start-end) and performance marks (web/loader.js and src/web.rs set
// them on the way to `rotlab:first-frame`), in time order, ms since navigation start.
//   ROTLAB_DIST=dist node tests/bench/ffprobe.mjs
//   ROTLAB_JS_FLAGS=--no-wasm-lazy-compilation …   V8 flags, e.g. to see what lazy compilation costs
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const { chromium } = createRequire(path.join(ROOT, 'tests', 'e2e', 'package.json'))('playwright-core');
const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(ROOT, 'dist'));
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };
const BASE = [...(process.env.ROTLAB_JS_FLAGS ? [`--js-flags=${process.env.ROTLAB_JS_FLAGS}`] : []), '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const MODES = { webgpu: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'], webgl2: [] };

const server = http.createServer((req, res) => {
  let rel = decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\/+/, '') || 'index.html';
  const file = path.resolve(DIST, rel);
  if (!file.startsWith(DIST + path.sep) || !fs.existsSync(file)) return res.writeHead(404).end();
  const body = fs.readFileSync(file);
  res.writeHead(200, { 'Content-Type': MIME[path.extname(file)] || 'application/octet-stream', 'Content-Security-Policy': CSP, 'Cache-Control': 'no-store' });
  res.end(body);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const url = `http://127.0.0.1:${server.address().port}/index.html`;
for (const [mode, args] of Object.entries(MODES)) {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: [...BASE, ...args] });
  for (let i = 0; i < Number(process.env.N || 2); i++) {
    const context = await browser.newContext({ viewport: { width: 1024, height: 700 } });
    const page = await context.newPage();
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => document.body.dataset.appReady || document.body.dataset.appError, null, { timeout: 120000 });
    const t = await page.evaluate(() =>
      [
        ...performance.getEntriesByType('resource').map((e) => [e.startTime, `${e.name.split('/').pop()} ${e.startTime.toFixed(0)}-${e.responseEnd.toFixed(0)}`]),
        ...performance.getEntriesByType('mark').map((e) => [e.startTime, `${e.name} ${e.startTime.toFixed(0)}`]),
        [performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd, `domContentLoaded ${performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd.toFixed(0)}`],
      ]
        .sort((a, b) => a[0] - b[0])
        .map((e) => e[1]),
    );
    console.log(mode, i, t.join(' | '));
    await context.close();
  }
  await browser.close();
}
server.close();
