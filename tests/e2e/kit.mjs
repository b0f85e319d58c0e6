// The one helper module of the Chromium tests (e2e.test.mjs, embeds.test.mjs, touch.test.mjs,
// guided.test.mjs): everything of common.mjs and chromium.mjs they use (re-exported), and the
// page helpers on top: the app's data attributes, one `waitReady` (appReady, or a panic or a
// loader error, and a first state), a key that waits for egui's frames, the canvas box, the
// and a page in a fresh
// context whose console is saved. The pixel diff, the quaternions, framesQuiet and the layout's view
// rectangles (viewRects, from `data-rotlab-layout`) are common.mjs's (the Firefox/WebKit core
// set uses them too).
// Environment: ROTLAB_BIN (the CLI, whose answer key the page's checker shares), and those of
// common.mjs and chromium.mjs.

import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { READY_TIMEOUT_MS, saveText, sleep } from './common.mjs';
import { watch } from './chromium.mjs';

export * from './common.mjs';
export * from './chromium.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const ROTLAB_BIN = process.env.ROTLAB_BIN || path.join(HERE, '..', '..', 'target', 'debug', 'rotlab');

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

// Waits until the app in `target` (a page or an iframe's frame) has started: `appReady`, or a
// panic or a loader error (which fail here unless `fails` is true: then the caller checks), and,
// unless `state` is false, a first `rotlabState`. Returns the page's signals.
export async function waitReady(target, what, { state = true, fails = false, timeout = READY_TIMEOUT_MS } = {}) {
  try {
    await target.waitForFunction(
      (needState) => {
        const d = document.body?.dataset;
        // Ready means drawn and seen: the poster over the canvas has faded out (web/figure.js).
        const poster = document.getElementById('rotlab-poster');
        const shown = !d?.appReady || !poster || poster.hidden;
        return d && (d.appReady || d.appPanic !== undefined || d.appError) && (!needState || d.rotlabState) && shown;
      },
      state,
      { timeout, polling: 100 },
    );
  } catch (err) {
    throw new Error(`${what}: no appReady within ${timeout} ms (${err.message}); ${JSON.stringify(await dataset(target).catch(() => ({})))}`);
  }
  const d = await dataset(target);
  if (!fails) {
    assert.equal(d.appPanic, undefined, `${what}: app panicked: ${d.appPanic}`);
    assert.equal(d.appError, undefined, `${what}: loader error ${d.appError}`);
  }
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
