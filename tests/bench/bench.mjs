// Browser benchmarks of the rotlab web build (dist/) in Debian's headless Chromium.
// Run by tests/bench.sh (which prints the whole table); alone:
//
//   node tests/bench/bench.mjs [first-frame|idle|frame|soak|gpu-memory ...]   (default: all)
//   ROTLAB_DIST_BASE=/tmp/dist-base node tests/bench/bench.mjs first-frame-pair
//
// Prints one row per figure on stdout as `ROW<TAB>section<TAB>metric<TAB>value<TAB>command`;
// everything else goes to stderr. Reuses playwright-core from tests/e2e/node_modules.
//
//   first-frame  median of ROTLAB_BENCH_LOADS (5) fresh loads: navigation start -> the
//                `rotlab:first-frame` mark, WebGPU (SwiftShader) and WebGL2
//   first-frame-pair  the same for two builds side by side in one browser per backend:
//                ROTLAB_DIST_BASE (the baseline, required) and ROTLAB_DIST, loads interleaved
//                base, new, base, new … (ROTLAB_BENCH_LOADS each), after ROTLAB_BENCH_WARMUP (1)
//                discarded load of each; prints both medians (min, max) and new / base. Not in
//                the default set (it needs the baseline). The baseline may be tests/bench/size.sh's
//                floor app (its command is printed there), with ROTLAB_BENCH_MODES=webgpu.
//   idle         appReady + 1 s, then 5 s with nothing moving: repaints (dataset.frames) and
//                the page's CPU time (CDP Performance.getMetrics TaskDuration); then the same
//                for an animating link: frames/s
//   frame        requestAnimationFrame deltas (median) while `scene=euler&part=paths&play=1` plays
//   soak         ROTLAB_BENCH_SOAK_S (60) s animating: JS heap (performance.memory) and wasm
//                memory growth
//   many-embeds  web/many-embeds.html (30 embeds) scrolled through twice, WebGPU and WebGL2: per
//                pass the median ms from scrolling an embed to the middle to its first picture
//                (poster) and to live; the most live at once; the browser's peak RSS against the
//                page cut to its first 6 embeds; the GPU process's RSS per live embed; then a
//                phone (360×640, touch, WebGL2) scrolling it: most live, in-view embeds blank
//   gpu-memory   the full app, WebGPU and WebGL2, at device-pixel-ratio 1 and 2: every scene
//                twice, then back to the first; the GPU process's RSS (SwiftShader's GPU memory,
//                see shared/notes/platform.md) at the start, its peak, 3 s after the tour, at the
//                end (15 s of quiet) and after a JS GC; on WebGPU also the bytes of the page's
//                textures and buffers not destroyed
//
// Environment: ROTLAB_DIST (default <repo>/dist), CHROMIUM (default /usr/bin/chromium).

import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..', '..');
import { sceneNames } from '../e2e/scenes.mjs';
import { BASE_ARGS as E2E_ARGS, WEBGPU_ARGS } from '../e2e/chromium.mjs';
import { MIME, pictureOf } from '../e2e/common.mjs';

const require = createRequire(path.join(ROOT, 'tests', 'e2e', 'package.json'));
const { chromium } = require('playwright-core');

const DIST = path.resolve(process.env.ROTLAB_DIST || path.join(ROOT, 'dist'));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const DIST_BASE = process.env.ROTLAB_DIST_BASE ? path.resolve(process.env.ROTLAB_DIST_BASE) : null;
const LOADS = Number(process.env.ROTLAB_BENCH_LOADS || 5);
const WARMUP = Number(process.env.ROTLAB_BENCH_WARMUP ?? 1);
const SOAK_S = Number(process.env.ROTLAB_BENCH_SOAK_S || 60);
const READY_TIMEOUT_MS = 120_000;
const VIEWPORT = { width: 1024, height: 700 };
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'";
const ANIMATING = 'scene=euler&part=paths&play=1';
const SELF = 'node tests/bench/bench.mjs';

// The e2e flags (shared/notes/platform.md), and performance.memory with real numbers.
const BASE_ARGS = [...E2E_ARGS, '--enable-precise-memory-info'];
const ALL_MODES = {
  webgpu: WEBGPU_ARGS,
  webgl2: [],
};
// ROTLAB_BENCH_MODES=webgpu (comma-separated) runs only those backends: the floor app of
// tests/bench/size.sh, a first-frame-pair baseline, has no WebGL2.
const MODES = Object.fromEntries(
  Object.entries(ALL_MODES).filter(([m]) => (process.env.ROTLAB_BENCH_MODES || 'webgpu,webgl2').split(',').includes(m)),
);

const err = (...a) => console.error('[bench]', ...a);
const row = (section, metric, value, command) => console.log(['ROW', section, metric, value, command].join('\t'));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (v) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
};
const fmt = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : 'n/a');

// Serves `root`; `pages` maps a path (e.g. `web/six.html`) to a page made in memory.
function serve(root, pages = {}) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = decodeURIComponent(url.pathname).replace(/^\/+/, '');
    if (rel === '' || rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(root, rel);
    const made = pages[rel];
    if (made === undefined && (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile())) {
      res.writeHead(404).end();
      return;
    }
    const body = made === undefined ? fs.readFileSync(file) : Buffer.from(made);
    res.writeHead(200, {
      'Content-Type': MIME[path.extname(file)] || 'application/octet-stream',
      'Content-Length': body.length,
      'Content-Security-Policy': CSP,
      'Cache-Control': 'no-store',
    });
    res.end(body);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Captures the wasm instance's memory (wasm-bindgen's `--target web` does not expose it).
function captureWasmMemory() {
  const keep = (result) => {
    const exports = result?.instance?.exports ?? result?.exports;
    if (exports?.memory instanceof WebAssembly.Memory) window.__rotlabWasmMemory = exports.memory;
    return result;
  };
  const is = WebAssembly.instantiateStreaming;
  const i = WebAssembly.instantiate;
  if (is) WebAssembly.instantiateStreaming = (...a) => is.apply(WebAssembly, a).then(keep);
  WebAssembly.instantiate = (...a) => i.apply(WebAssembly, a).then(keep);
}

async function openPage(browser, base, hash, context_ = null) {
  const context = context_ ?? (await browser.newContext({ viewport: VIEWPORT }));
  const page = await context.newPage();
  await page.addInitScript(captureWasmMemory);
  page.on('pageerror', (e) => err('pageerror:', e.message));
  await page.goto(`${base}index.html${hash ? `#${hash}` : ''}`, { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.dataset.appReady || document.body.dataset.appError, null, {
    timeout: READY_TIMEOUT_MS,
  });
  const ready = await page.evaluate(() => document.body.dataset.appReady || `error:${document.body.dataset.appError}`);
  return { context, page, ready };
}

async function metrics(cdp) {
  const { metrics: m } = await cdp.send('Performance.getMetrics');
  return Object.fromEntries(m.map((x) => [x.name, x.value]));
}

const frames = (page) => page.evaluate(() => Number(document.body.dataset.frames || 0));

// --- sections ------------------------------------------------------------------------------------

// One fresh load: ms from navigation start to the `rotlab:first-frame` mark, and the backend.
async function firstFrameOnce(browser, base) {
  const { context, page, ready } = await openPage(browser, base, '');
  try {
    const t = await page.evaluate(() => performance.getEntriesByName('rotlab:first-frame')[0]?.startTime ?? NaN);
    return { t, backend: ready };
  } finally {
    await context.close();
  }
}

const spread = (times) => `${fmt(median(times), 0)} ms (min ${fmt(Math.min(...times), 0)}, max ${fmt(Math.max(...times), 0)})`;

async function firstFrame(browser, base, mode) {
  const times = [];
  let backend = '?';
  for (let i = 0; i < LOADS; i++) {
    const r = await firstFrameOnce(browser, base);
    backend = r.backend;
    times.push(r.t);
  }
  err(`first frame ${mode} (${backend}): ${times.map((t) => fmt(t, 0)).join(', ')} ms`);
  row('2 first frame', `${mode} (${backend}): median of ${LOADS} loads`, spread(times), `${SELF} first-frame`);
}

// Baseline and new build in the same browser, loads interleaved (base, new, base, new, …) so
// that whatever else the machine does hits both alike.
async function firstFramePair(browser, bases, mode) {
  const runs = [
    { label: 'base', url: bases.base, times: [], backend: '?' },
    { label: 'new', url: bases.new, times: [], backend: '?' },
  ];
  for (let w = 0; w < WARMUP; w++) for (const r of runs) await firstFrameOnce(browser, r.url);
  for (let i = 0; i < LOADS; i++) {
    for (const r of runs) {
      const { t, backend } = await firstFrameOnce(browser, r.url);
      r.backend = backend;
      r.times.push(t);
    }
  }
  const cmd = `ROTLAB_DIST_BASE=${DIST_BASE} ROTLAB_DIST=${DIST} ${SELF} first-frame-pair`;
  for (const r of runs) {
    err(`first frame pair ${mode} ${r.label} (${r.backend}): ${r.times.map((t) => fmt(t, 0)).join(', ')} ms`);
    row('2 first frame', `${mode} (${r.backend}) ${r.label}: median of ${LOADS} interleaved loads`, spread(r.times), cmd);
  }
  const ratio = median(runs[1].times) / median(runs[0].times);
  row('2 first frame', `${mode}: new / base (medians)`, `${fmt(ratio, 3)}x`, cmd);
}

// Frames and CPU over `ms` with the page as it is.
async function window5s(page, cdp, ms = 5000) {
  const f0 = await frames(page);
  const m0 = await metrics(cdp);
  const t0 = Date.now();
  await sleep(ms);
  const f1 = await frames(page);
  const m1 = await metrics(cdp);
  const secs = (Date.now() - t0) / 1000;
  return {
    frames: f1 - f0,
    secs,
    taskMs: (m1.TaskDuration - m0.TaskDuration) * 1000,
    scriptMs: (m1.ScriptDuration - m0.ScriptDuration) * 1000,
  };
}

async function idle(browser, base, mode) {
  for (const [label, hash] of [
    ['idle (default link)', ''],
    [`animating (#${ANIMATING})`, ANIMATING],
  ]) {
    const { context, page, ready } = await openPage(browser, base, hash);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable', { timeMode: 'threadTicks' });
    await sleep(1000);
    const w = await window5s(page, cdp);
    const cpu = `${fmt(w.taskMs, 0)} ms CPU in ${fmt(w.secs, 1)} s (${fmt((100 * w.taskMs) / (w.secs * 1000), 1)} % of a core; script ${fmt(w.scriptMs, 0)} ms)`;
    if (hash === '') {
      row('3 idle', `${mode} (${ready}) ${label}: repaints in 5 s (target 0)`, `${w.frames}`, `${SELF} idle`);
      row('3 idle', `${mode} (${ready}) ${label}: page CPU (TaskDuration)`, cpu, `${SELF} idle`);
    } else {
      row('3 idle', `${mode} (${ready}) ${label}: frames/s`, fmt(w.frames / w.secs, 1), `${SELF} idle`);
      row('3 idle', `${mode} (${ready}) ${label}: page CPU (TaskDuration)`, cpu, `${SELF} idle`);
    }
    await context.close();
  }
}

async function frameCost(browser, base, mode) {
  const { context, page, ready } = await openPage(browser, base, ANIMATING);
  await sleep(1000);
  const deltas = await page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const out = [];
        let last = null;
        const end = performance.now() + ms;
        const tick = (t) => {
          if (last !== null) out.push(t - last);
          last = t;
          if (t < end) requestAnimationFrame(tick);
          else resolve(out);
        };
        requestAnimationFrame(tick);
      }),
    4000,
  );
  const f = await frames(page);
  row('4 frame cost', `${mode} (${ready}) ${ANIMATING}: rAF delta, median of ${deltas.length}`, `${fmt(median(deltas), 2)} ms (p90 ${fmt(deltas.sort((a, b) => a - b)[Math.floor(deltas.length * 0.9)], 2)} ms)`, `${SELF} frame`);
  err(`frame ${mode}: ${deltas.length} rAF callbacks, dataset.frames = ${f}`);
  await context.close();
}

async function soak(browser, base, mode) {
  const { context, page, ready } = await openPage(browser, base, ANIMATING);
  const sample = () =>
    page.evaluate(() => ({
      js: performance.memory?.usedJSHeapSize ?? NaN,
      wasm: window.__rotlabWasmMemory?.buffer.byteLength ?? NaN,
      frames: Number(document.body.dataset.frames || 0),
    }));
  await sleep(2000); // warm-up
  const cdp = await context.newCDPSession(page);
  const gc = async () => {
    await cdp.send('HeapProfiler.collectGarbage').catch(() => {});
  };
  await gc();
  const first = await sample();
  const samples = [first];
  const t0 = Date.now();
  while (Date.now() - t0 < SOAK_S * 1000) {
    await sleep(Math.min(10_000, SOAK_S * 100));
    samples.push(await sample());
  }
  await gc();
  const last = await sample();
  const secs = (Date.now() - t0) / 1000;
  const mb = (b) => b / 1e6;
  const peakJs = Math.max(...samples.map((s) => s.js));
  err(`soak ${mode}: ${samples.map((s) => `${fmt(mb(s.js), 2)}/${fmt(mb(s.wasm), 1)}`).join(' ')} MB (js/wasm)`);
  row('6 soak', `browser ${mode} (${ready}) ${fmt(secs, 0)} s animating: JS heap (after GC)`, `${fmt(mb(first.js), 2)} -> ${fmt(mb(last.js), 2)} MB (${last.js >= first.js ? '+' : ''}${fmt(mb(last.js - first.js), 2)} MB; peak ${fmt(mb(peakJs), 2)} MB)`, `ROTLAB_BENCH_SOAK_S=${SOAK_S} ${SELF} soak`);
  row('6 soak', `browser ${mode} (${ready}) ${fmt(secs, 0)} s animating: wasm memory`, Number.isFinite(first.wasm) ? `${fmt(mb(first.wasm), 1)} -> ${fmt(mb(last.wasm), 1)} MB (+${fmt(mb(last.wasm - first.wasm), 1)} MB), ${last.frames - first.frames} frames` : 'not reachable', `ROTLAB_BENCH_SOAK_S=${SOAK_S} ${SELF} soak`);
  await context.close();
}

// RSS (bytes) of the GPU process of the browser launched with `--rotlab-bench=<marker>` (with
// `all`, of the browser and every process of it: its peak memory as the system sees it).
function gpuProcessRss(marker, all = false) {
  const procs = execFileSync('ps', ['-eo', 'pid=,ppid=,rss=,args='], { encoding: 'utf8' })
    .split('\n')
    .map((l) => l.trim().match(/^(\d+)\s+(\d+)\s+(\d+)\s+(.*)$/))
    .filter(Boolean)
    .map(([, pid, ppid, rss, args]) => ({ pid, ppid, rss: Number(rss) * 1024, args }));
  const browsers = new Set(procs.filter((p) => p.args.includes(`--rotlab-bench=${marker}`)).map((p) => p.pid));
  // The GPU process is the browser's grandchild (through a zygote): walk up a few parents.
  const parent = new Map(procs.map((p) => [p.pid, p.ppid]));
  const ours = (pid) => {
    for (let i = 0; i < 4 && pid; i++, pid = parent.get(pid)) if (browsers.has(pid)) return true;
    return false;
  };
  const gpu = procs.filter((p) => (all ? browsers.has(p.pid) || ours(p.ppid) : p.args.includes('--type=gpu-process') && ours(p.ppid)));
  return gpu.reduce((sum, p) => sum + p.rss, 0) || NaN;
}


// Counts the WebGPU textures and buffers the page makes and has not destroyed (live, or garbage
// the JS collector has not taken yet): what the app holds, apart from what the browser's GPU
// process keeps for itself (pools, caches, the canvas's own textures).
function countWebGpuObjects() {
  if (typeof GPUDevice === 'undefined') return;
  const live = new Map();
  window.__rotlabGpuObjects = live;
  let n = 0;
  const gone = new FinalizationRegistry((k) => live.delete(k));
  const key = Symbol('rotlab bench');
  const texelBytes = (f) => (/32float|rgba16/.test(f) ? 8 : 4);
  const wrap = (make, bytes) => {
    const orig = GPUDevice.prototype[make];
    GPUDevice.prototype[make] = function (d) {
      const o = orig.call(this, d);
      o[key] = ++n;
      live.set(n, bytes(d));
      gone.register(o, n);
      return o;
    };
  };
  wrap('createTexture', (d) => {
    const [w, h] = Array.isArray(d.size) ? d.size : [d.size.width, d.size.height ?? 1];
    return w * h * texelBytes(d.format) * (d.sampleCount || 1);
  });
  wrap('createBuffer', (d) => d.size);
  for (const P of [GPUTexture, GPUBuffer]) {
    const destroy = P.prototype.destroy;
    P.prototype.destroy = function () {
      live.delete(this[key]);
      return destroy.call(this);
    };
  }
}

// Bytes counted by countWebGpuObjects, or null without WebGPU.
const webGpuObjectBytes = (page) =>
  page.evaluate(() => (window.__rotlabGpuObjects ? [...window.__rotlabGpuObjects.values()].reduce((a, b) => a + b, 0) : null));

async function gpuMemory(base, mode, dpr) {
  const SCENES = sceneNames(DIST); // every scene, in lecture order (dist/scenes.json)
  const marker = `${process.pid}-${mode}-${dpr}`;
  const args = [...BASE_ARGS, ...MODES[mode], `--force-device-scale-factor=${dpr}`, `--rotlab-bench=${marker}`];
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args });
  try {
    const context = await browser.newContext({ viewport: VIEWPORT });
    await context.addInitScript(countWebGpuObjects);
    const { page, ready } = await openPage(browser, base, `scene=${SCENES[0]}`, context);
    const show = async (scene) => {
      await page.evaluate((s) => {
        location.hash = `scene=${s}`;
      }, scene);
      await page.waitForFunction((s) => (document.body.dataset.rotlabState || '').startsWith(`scene=${s}`), scene, {
        timeout: 30_000,
      });
      await sleep(1500); // the scene's frames (and the pool's few frames after a switch) are drawn
    };
    await sleep(2000);
    const start = gpuProcessRss(marker);
    const objStart = await webGpuObjectBytes(page);
    let peak = start;
    const afterRound = [];
    for (const [i, scene] of [...SCENES, ...SCENES, SCENES[0]].entries()) {
      await show(scene);
      peak = Math.max(peak, gpuProcessRss(marker));
      if (i % SCENES.length === SCENES.length - 1) afterRound.push(gpuProcessRss(marker));
    }
    const mb = (b) => fmt(b / 1e6, 0);
    err(`gpu-memory ${mode} DPR ${dpr}: after each round of ${SCENES.length} scenes ${afterRound.map(mb).join(', ')} MB`);
    await sleep(3000);
    const soon = gpuProcessRss(marker);
    // The end figure after 15 s of quiet: the page's idle-time garbage collection hands back
    // what the browser keeps only while JS wrappers live (measured: DPR 2 +64 MB at 3 s, +36
    // MB at 15 and at 30 s).
    await sleep(12000);
    const end = gpuProcessRss(marker);
    // What only the JS garbage collector would free (GPU objects dropped but not destroyed).
    const cdp = await context.newCDPSession(page);
    await cdp.send('HeapProfiler.collectGarbage').catch(() => {});
    await sleep(3000);
    const gc = gpuProcessRss(marker);
    const objEnd = await webGpuObjectBytes(page);
    const objects = ready !== 'webgpu' || objStart === null || objEnd === null ? '' : `; the page's WebGPU textures and buffers not destroyed ${fmt(objStart / 1e6, 1)} -> ${fmt(objEnd / 1e6, 1)} MB`;
    const sign = (b) => `${b >= 0 ? '+' : ''}${mb(b)}`;
    err(`gpu-memory ${mode} DPR ${dpr}: start ${mb(start)} MB, peak ${mb(peak)} MB, 3 s after ${mb(soon)} MB, end (15 s) ${mb(end)} MB, after a JS GC ${mb(gc)} MB${objects}`);
    row(
      '6 soak',
      `browser ${mode} (${ready}) DPR ${dpr}, every scene twice and back: GPU process RSS start / peak / end after 15 s quiet (after a JS GC)`,
      `${mb(start)} / ${mb(peak)} / ${mb(end)} (${mb(gc)}) MB (end ${sign(end - start)} MB, 3 s after the tour ${sign(soon - start)} MB, after GC ${sign(gc - start)} MB)${objects}`,
      `${SELF} gpu-memory`,
    );
  } finally {
    await browser.close();
  }
}

// web/many-embeds.html cut to its first `n` embeds (the same figures, for the memory ratio).
function manyEmbedsPage(n) {
  let kept = 0;
  const page = fs.readFileSync(path.join(DIST, 'web', 'many-embeds.html'), 'utf8');
  return page.replace(/<h2>[^<]*<\/h2>\s*<p>[\s\S]*?<\/p>\s*<iframe[^>]*><\/iframe>/g, (m) => (++kept <= n ? m : ''));
}


// A course page of embeds scrolled through twice, one embed at a time brought to the middle:
// per embed the ms from scrolling to its first picture (poster or live) and to live; the
// browser's peak memory (all its processes' RSS, sampled every 250 ms) against the same page
// cut to 6 embeds; the GPU process's RSS over its start per live embed.
async function manyEmbeds(base, mode) {
  const one = async (page_, n) => {
    const marker = `${process.pid}-many-${mode}-${n}`;
    const args = [...BASE_ARGS, ...MODES[mode], `--rotlab-bench=${marker}`];
    const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args });
    let peak = 0;
    let gpuPeak = 0;
    const sample = setInterval(() => {
      peak = Math.max(peak, gpuProcessRss(marker, true) || 0);
      gpuPeak = Math.max(gpuPeak, gpuProcessRss(marker) || 0);
    }, 250);
    try {
      const context = await browser.newContext({ viewport: { width: 1000, height: 800 } });
      const page = await context.newPage();
      await page.goto(`${base}${page_}`, { waitUntil: 'load' });
      await sleep(1000);
      const gpuStart = gpuProcessRss(marker);
      const iframes = await page.$$('iframe');
      let maxLive = 0;
      const passes = [];
      for (const pass of [1, 2]) {
        const seen = [];
        for (const el of iframes) {
          const t0 = Date.now();
          await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
          let first = null;
          let firstMs = NaN;
          let liveMs = NaN;
          while (Date.now() - t0 < READY_TIMEOUT_MS) {
            const f = await el.contentFrame();
            const pic = f && f.url().includes('index.html') ? await f.evaluate(pictureOf).catch(() => null) : null;
            if (pic && first === null) {
              first = pic;
              firstMs = Date.now() - t0;
            }
            if (pic === 'live') {
              liveMs = Date.now() - t0;
              break;
            }
            await sleep(20);
          }
          const live = await page.evaluate(
            () => [...document.querySelectorAll('iframe')].filter((f) => f.contentDocument?.body?.dataset.rotlabLive === '1').length,
          );
          maxLive = Math.max(maxLive, live);
          seen.push({ first, firstMs, liveMs });
        }
        passes.push(seen);
        await page.evaluate(() => window.scrollTo(0, 0));
      }
      await sleep(500);
      return { passes, peak, gpuStart, gpuPeak, maxLive, n: iframes.length };
    } finally {
      clearInterval(sample);
      await browser.close();
    }
  };
  const all = await one('web/many-embeds.html', 30);
  const six = await one('web/six-embeds.html', 6);
  const mb = (b) => fmt(b / 1e6, 0);
  const cmd = `${SELF} many-embeds`;
  const label = `${mode}, web/many-embeds.html (${all.n} embeds, 1000×800)`;
  for (const [k, pass] of all.passes.entries()) {
    const posters = pass.filter((e) => e.first !== 'live');
    row('7 many embeds', `${label} pass ${k + 1}: median ms in view → first picture (poster; ${posters.length} of ${pass.length})`, posters.length ? fmt(median(posters.map((e) => e.firstMs)), 0) : 'n/a', cmd);
    row('7 many embeds', `${label} pass ${k + 1}: median ms in view → live (max ${fmt(Math.max(...pass.map((e) => e.liveMs)), 0)})`, fmt(median(pass.map((e) => e.liveMs)), 0), cmd);
  }
  row('7 many embeds', `${label}: most live at once`, String(all.maxLive), cmd);
  row('7 many embeds', `${mode}: browser peak RSS, 30 embeds / 6 embeds (the first 6)`, `${mb(all.peak)} / ${mb(six.peak)} MB = ${fmt(all.peak / six.peak, 2)}×`, cmd);
  row('7 many embeds', `${mode}: GPU process RSS over its start, per live embed (6-embed page, all live)`, `${fmt((six.gpuPeak - six.gpuStart) / 1e6 / Math.max(1, six.maxLive), 1)} MB (${mb(six.gpuPeak - six.gpuStart)} MB / ${six.maxLive})`, cmd);
}

// The same page on a phone (360×640, touch, DPR 2, WebGL2 as iOS gets it), scrolled by a thumb:
// 60 scrolls of 350 px, 0.7 s apart; after each, how many embeds are live and how many of those
// in view show no picture (poster or live) yet.
async function phoneWalk(base) {
  // The ratio twice, as touch.test.mjs gives it: with the emulation alone the drawing buffer
  // stays at CSS pixels while egui draws at the ratio.
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...BASE_ARGS, '--force-device-scale-factor=2'] });
  try {
    const context = await browser.newContext({ viewport: { width: 360, height: 640 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    const page = await context.newPage();
    await page.goto(`${base}web/many-embeds.html`, { waitUntil: 'load' });
    let maxLive = 0;
    let seen = 0;
    let blank = 0;
    for (let step = 0; step < 60; step++) {
      await page.mouse.wheel(0, 350);
      await sleep(700);
      let live = 0;
      for (const el of await page.$$('iframe')) {
        const f = await el.contentFrame();
        const box = await el.boundingBox();
        const state = f ? await f.evaluate(pictureOf).catch(() => null) : null;
        if ((await f?.evaluate(() => document.body?.dataset.rotlabLive).catch(() => null)) === '1') live++;
        if (box && box.y + box.height > 0 && box.y < 640) {
          seen++;
          if (!state) blank++;
        }
      }
      maxLive = Math.max(maxLive, live);
    }
    row('7 many embeds', 'phone 360×640 (touch, DPR 2, WebGL2), 60 thumb scrolls: most live at once (cap 4) / in-view samples without a picture', `${maxLive} / ${blank} of ${seen}`, `${SELF} many-embeds`);
  } finally {
    await browser.close();
  }
}

// --- main -------------------------------------------------------------------------------------------

async function main() {
  const wanted = process.argv.slice(2);
  const all = ['first-frame', 'idle', 'frame', 'soak', 'gpu-memory', 'many-embeds'];
  const known = [...all, 'first-frame-pair'];
  const sections = wanted.length ? wanted : all;
  for (const s of sections) if (!known.includes(s)) throw new Error(`unknown section ${s} (${known.join(', ')})`);
  const pair = sections.includes('first-frame-pair');
  if (pair && !DIST_BASE) throw new Error('first-frame-pair needs ROTLAB_DIST_BASE (the baseline dist/)');
  if (!Object.keys(MODES).length) throw new Error(`ROTLAB_BENCH_MODES names no backend of ${Object.keys(ALL_MODES).join(', ')}`);
  for (const f of ['index.html', 'rotlab.js', 'rotlab_bg.wasm']) {
    if (!fs.existsSync(path.join(DIST, f))) throw new Error(`${DIST}/${f} is missing: build with bash web/build.sh`);
  }
  // The baseline is any page keeping the start-up contract (an older dist/, or size.sh's floor).
  if (pair && !fs.existsSync(path.join(DIST_BASE, 'index.html'))) throw new Error(`${DIST_BASE}/index.html is missing`);
  const server = await serve(DIST, sections.includes('many-embeds') ? { 'web/six-embeds.html': manyEmbedsPage(6) } : {});
  const base = `http://127.0.0.1:${server.address().port}/`;
  const baseServer = pair ? await serve(DIST_BASE) : null;
  const bases = pair ? { base: `http://127.0.0.1:${baseServer.address().port}/`, new: base } : null;
  try {
    if (sections.includes('gpu-memory')) {
      for (const mode of Object.keys(MODES)) {
        for (const dpr of [1, 2]) {
          try {
            await gpuMemory(base, mode, dpr);
          } catch (e) {
            row('6 soak', `gpu-memory ${mode} DPR ${dpr}: FAILED`, String(e.message || e).split('\n')[0], `${SELF} gpu-memory`);
          }
        }
      }
    }
    if (sections.includes('many-embeds')) {
      for (const mode of Object.keys(MODES)) {
        try {
          await manyEmbeds(base, mode);
        } catch (e) {
          row('7 many embeds', `${mode}: FAILED`, String(e.message || e).split('\n')[0], `${SELF} many-embeds`);
        }
      }
      try {
        await phoneWalk(base);
      } catch (e) {
        row('7 many embeds', 'phone: FAILED', String(e.message || e).split('\n')[0], `${SELF} many-embeds`);
      }
    }
    for (const [mode, args] of Object.entries(MODES)) {
      if (sections.every((s) => s === 'gpu-memory' || s === 'many-embeds')) break;
      const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...BASE_ARGS, ...args] });
      try {
        for (const s of sections) {
          const t0 = Date.now();
          try {
            if (s === 'first-frame') await firstFrame(browser, base, mode);
            if (s === 'first-frame-pair') await firstFramePair(browser, bases, mode);
            if (s === 'idle') await idle(browser, base, mode);
            if (s === 'frame') await frameCost(browser, base, mode);
            if (s === 'soak' && mode === 'webgpu') await soak(browser, base, mode);
          } catch (e) {
            row(s, `${mode}: FAILED`, String(e.message || e).split('\n')[0], `${SELF} ${s}`);
          }
          err(`${s} ${mode}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
        }
      } finally {
        await browser.close();
      }
    }
  } finally {
    server.close();
    if (baseServer) baseServer.close();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
