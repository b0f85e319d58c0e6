// End-to-end tests of rotlab as an embed and of its page contract, in Debian's headless Chromium:
// many iframes on one page (lazy start, offscreen signal), the iframe message API, the
// screen-reader live region, a phone-sized viewport, keyboard use of the egui UI, and embed mode.
//
//   cd tests/e2e && node --test --test-concurrency=1 embeds.test.mjs
//   (or `bash tests/run.sh`, which builds dist/ first)
//
// The setup (serving dist/, launching Chromium, watching the console, readiness) is kit.mjs's,
// shared with guided.test.mjs; WebGL2 for the ten-embed page. Environment: ROTLAB_DIST,
// ROTLAB_ARTIFACTS, CHROMIUM, ROTLAB_E2E_READY_TIMEOUT_MS as in e2e.test.mjs.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { knownScenes, sceneNames } from './scenes.mjs';
import * as kit from './kit.mjs';
import {
  BUNDLES,
  assertNotBlank,
  colourStats,
  cropBox,
  diffFraction,
  framesQuiet,
  ARTIFACTS,
  CHROMIUM,
  DIST,
  READY_TIMEOUT_MS,
  ROTLAB_BIN,
  SUBPATH,
  WEBGPU_ARGS,
  canvasBox,
  dataset,
  launch,
  parseState,
  pollUntil,
  pressAndSettle,
  saveText,
  screenshot,
  settle,
  sleep,
  startServer,
  viewRects,
  waitReady,
} from './kit.mjs';

const timings = {};
const log = (...args) => console.log('[embeds]', ...args);

// --- screenshot statistics ---------------------------------------------------------------------

// The column x (in 40..width-40) where the most rows y0..y1 have a sharp step from x-2 to x+1:
// a panel border runs the full height; scene drawings do not.
function panelEdge(png, y0, y1) {
  let best = { x: -1, fraction: 0 };
  for (let x = 40; x < png.width - 40; x++) {
    let n = 0;
    for (let y = y0; y < y1; y++) {
      const i = (y * png.width + x - 2) * 4;
      const k = (y * png.width + x + 1) * 4;
      const d = Math.abs(png.data[i] - png.data[k]) + Math.abs(png.data[i + 1] - png.data[k + 1]) + Math.abs(png.data[i + 2] - png.data[k + 2]);
      if (d > 12) n++;
    }
    if (n / (y1 - y0) > best.fraction) best = { x, fraction: n / (y1 - y0) };
  }
  return best;
}

// --- suite --------------------------------------------------------------------------------------

let server;
const distMissing = ['index.html', BUNDLES.webgpu.js, BUNDLES.webgpu.wasm, 'web/loader.js', 'web/policy.js', 'web/embed-example.html', 'web/many-embeds.html', 'web/exercise-example.html', 'scenes.json'].filter(
  (f) => !fs.existsSync(path.join(DIST, f)),
);

test('dist/ has the app and the embed example pages', () => {
  assert.deepEqual(distMissing, [], `${DIST} lacks ${distMissing.join(', ')}: run \`bash web/build.sh\``);
  assert.ok(fs.existsSync(CHROMIUM), `${CHROMIUM} not found`);
});

before(async () => {
  if (distMissing.length) throw new Error(`dist/ incomplete: ${distMissing.join(', ')}`);
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  server = await startServer(DIST, SUBPATH);
});

after(async () => {
  if (server) await server.close();
  saveText('embeds-timings.json', `${JSON.stringify(timings, null, 2)}\n`);
});

// A fresh context whose console is saved as embeds-<name>-console.txt.
const openPage = (browser, name, ...rest) => kit.openPage(browser, `embeds-${name}`, ...rest);

// Test 1: ten embeds on one page. Scrolls through them one by one; each must start, say
// embed=1 and draw something; then, back at the top, the first must still draw and those out of
// sight must say data-offscreen="1".
async function tenEmbeds(browser, backend) {
  const t0 = Date.now();
  const { page, watcher, done } = await openPage(browser, `ten-${backend}`, `${server.url}web/many-embeds.html`, {
    viewport: { width: 1000, height: 800 },
  });
  try {
    const iframes = await page.$$('iframe');
    assert.equal(iframes.length, 10, 'many-embeds.html should have 10 iframes');
    const VIEW_H = 800;
    const MARGIN = 150; // the loader's IntersectionObserver rootMargin
    const readyMs = [];
    const phases = [];
    const firstShots = [];

    // The embed documents that have loaded: index, rect in the viewport, dataset.
    async function embedSignals() {
      const rects = await page.evaluate(() =>
        [...document.querySelectorAll('iframe')].map((e) => {
          const r = e.getBoundingClientRect();
          return { top: r.top, bottom: r.bottom };
        }),
      );
      return Promise.all(
        iframes.map(async (el, j) => {
          const f = await el.contentFrame();
          const d = f && f.url().includes('index.html') ? await dataset(f).catch(() => null) : null;
          return { j, rect: rects[j], d };
        }),
      );
    }
    // Every started embed well outside viewport + margin says offscreen; every one in view does not.
    async function checkOffscreen(when) {
      const t = Date.now();
      const result = await pollUntil(
        async () => {
          const wrong = [];
          let far = 0;
          for (const { j, rect, d } of await embedSignals()) {
            if (!d?.appReady) continue;
            const outside = rect.bottom < -MARGIN - 20 || rect.top > VIEW_H + MARGIN + 20;
            const inside = rect.bottom > 20 && rect.top < VIEW_H - 20;
            if (outside) far++;
            if (outside && d.offscreen !== '1') wrong.push(`#${j + 1} out of view but offscreen=${d.offscreen}`);
            if (inside && d.offscreen === '1') wrong.push(`#${j + 1} in view but offscreen=1`);
          }
          return { ok: wrong.length === 0, wrong, far };
        },
        // Generous: ten software-GPU embeds on two cores take a while to report a scroll.
        25_000,
        `data-offscreen to follow visibility (${when})`,
      );
      log(`${backend}: data-offscreen right for all started embeds ${Date.now() - t} ms after ${when} (${result.far} far out of view)`);
      return result;
    }

    for (let i = 0; i < iframes.length; i++) {
      const el = iframes[i];
      const ts = Date.now();
      await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      const d = (
        await pollUntil(
          async () => {
            const f = await el.contentFrame();
            if (!f || !f.url().includes('index.html')) return { ok: false, url: f?.url() };
            const ds = await dataset(f).catch(() => null);
            return { ok: !!(ds && (ds.appReady || ds.appPanic !== undefined || ds.appError) && ds.rotlabState), d: ds };
          },
          READY_TIMEOUT_MS,
          `embed #${i + 1} to start`,
        )
      ).d;
      readyMs.push(Date.now() - ts);
      const tReady = Date.now();
      const src = await el.getAttribute('src');
      assert.equal(d.appPanic, undefined, `embed #${i + 1} (${src}) panicked: ${d.appPanic}`);
      assert.equal(d.appError, undefined, `embed #${i + 1} (${src}): loader error ${d.appError}`);
      assert.equal(d.appReady, backend, `embed #${i + 1} (${src}) runs on ${d.appReady}`);
      assert.equal(parseState(d.rotlabState).get('embed'), '1', `embed #${i + 1} (${src}): state without embed=1: ${d.rotlabState}`);
      // appReady comes after the second frame has been laid out and painted: capture right away.
      await sleep(100);
      const box = await el.boundingBox();
      const tSettled = Date.now();
      // Only the iframe's area (whole-page captures of ten GPU iframes are slow on SwiftShader).
      const png = await screenshot(page, `ten-${backend}-${String(i + 1).padStart(2, '0')}.png`, box);
      const whole = { x: 0, y: 0, width: png.width, height: png.height };
      const stats = assertNotBlank(png, whole, `embed #${i + 1} (${d.rotlabState})`);
      firstShots.push({ png, box: whole });
      log(`${backend}: embed #${i + 1} ready ${readyMs[i]} ms after scrolling to it, ${stats.distinct} colours, state ${d.rotlabState}`);
      const tShot = Date.now();
      if (i === 0) {
        // Lazy start: embeds already loaded but far below the fold have not started their app.
        const early = (await embedSignals()).filter(({ rect, d }) => d && rect.top > VIEW_H + MARGIN + 20);
        const started = early.filter(({ d }) => d.appReady).map(({ j }) => `#${j + 1}`);
        log(`${backend}: at the top, ${early.length} embeds below the fold have loaded, started: ${started.join(', ') || 'none'}`);
        assert.deepEqual(started, [], 'embeds below the fold started before they came near the viewport');
      }
      if (i === iframes.length - 1) {
        const c = await checkOffscreen(`scrolling to embed #${i + 1}`);
        assert.ok(c.far >= 3, `at embed #${i + 1}: only ${c.far} embeds far out of view`);
      }
      phases.push({ ready: readyMs[i], settle: tSettled - tReady, shot: tShot - tSettled, check: Date.now() - tShot });
    }

    await page.evaluate(() => window.scrollTo(0, 0));
    const back = await checkOffscreen('scrolling back to the top');
    assert.ok(back.far >= 5, `only ${back.far} embeds far out of view at the top`);
    const first = iframes[0];
    await settle(await first.contentFrame(), 500);
    const box = await first.boundingBox();
    const png = await screenshot(page, `ten-${backend}-top-again.png`, box);
    const whole = { x: 0, y: 0, width: png.width, height: png.height };
    const stats = assertNotBlank(png, whole, 'embed #1 after scrolling back');
    const drift = diffFraction(firstShots[0].png, png, firstShots[0].box, whole);
    log(`${backend}: embed #1 after scrolling back: ${stats.distinct} colours, ${(100 * drift).toFixed(1)} % of pixels differ from its first picture`);
    // Still the same scene (a lost or frozen-blank canvas would differ almost everywhere).
    assert.ok(drift < 0.2, `embed #1 looks different after scrolling back (${(100 * drift).toFixed(1)} % of pixels differ)`);
    const problems = [...watcher.problems];
    const fromEmbeds = watcher.lines.filter((l) => /\((index\.html|loader\.js|rotlab\.js)/.test(l)).length;
    timings[`ten-embeds-${backend}`] = { totalMs: Date.now() - t0, phasesMs: phases, consoleLinesFromEmbeds: fromEmbeds };
    log(`${backend}: ten embeds took ${Date.now() - t0} ms in all; ${watcher.lines.length} console lines (${fromEmbeds} from the embeds), ${problems.length} problems`);
    assert.deepEqual(problems, [], `console errors on the ten-embed page:\n${problems.join('\n')}`);
  } finally {
    await done();
  }
}

describe('webgpu', () => {
  let browser;
  before(async () => {
    browser = await launch(WEBGPU_ARGS);
  });
  after(async () => {
    if (browser) await browser.close();
  });

  test('ten embeds: each starts when scrolled to, draws, and goes offscreen when out of view', async () => {
    await tenEmbeds(browser, 'webgpu');
  });

  test('message API: the example page drives the embed and sees its reports', async () => {
    const t0 = Date.now();
    const { context, page, watcher, done } = await openPage(browser, 'message-api', null);
    try {
      // Counts the embed's messages in the parent from the start (the init script runs in frames too).
      await context.addInitScript(() => {
        if (window !== window.top) return;
        window.__rotlabMessages = [];
        window.addEventListener('message', (e) => {
          const frame = document.getElementById('scene');
          if (frame && e.source === frame.contentWindow) window.__rotlabMessages.push(e.data);
        });
      });
      await page.goto(`${server.url}web/embed-example.html`, { waitUntil: 'load' });
      const frame = await (await page.$('#scene')).contentFrame();
      const initial = await waitReady(frame, 'embed-example iframe');
      const reportedOf = () => page.evaluate(() => document.body.dataset.reported);
      const messages = () => page.evaluate(() => window.__rotlabMessages.slice());
      const inStep = async (what) =>
        pollUntil(
          async () => {
            const state = (await dataset(frame)).rotlabState;
            const reported = await reportedOf();
            const shown = await page.locator('#reported').textContent();
            return { ok: state === reported && shown === state, state, reported, shown };
          },
          10_000,
          `parent's reported state to equal the iframe's (${what})`,
        );
      await inStep('initial');
      assert.equal(parseState(initial.rotlabState).get('rot'), 'euler:xyz:30,40,20', `initial state ${initial.rotlabState}`);

      const expectRot = async (rot, what) => {
        const seen = await pollUntil(
          async () => {
            const s = parseState((await dataset(frame)).rotlabState);
            return { ok: s.get('rot') === rot, state: (await dataset(frame)).rotlabState };
          },
          10_000,
          `iframe state rot=${rot} (${what})`,
        );
        const s = parseState(seen.state);
        assert.equal(s.get('scene'), 'gimbal', seen.state);
        assert.equal(s.get('embed'), '1', seen.state);
        await inStep(what);
        return seen.state;
      };
      const next = page.getByRole('button', { name: 'Next step' });
      const prev = page.getByRole('button', { name: 'Previous step' });
      await next.click();
      await expectRot('euler:xyz:30,60,20', 'Next ×1');
      await next.click();
      await expectRot('euler:xyz:30,85,20', 'Next ×2');
      await next.click();
      const third = await expectRot('euler:xyz:30,90,20', 'Next ×3');
      await prev.click();
      await expectRot('euler:xyz:30,85,20', 'Previous');
      await next.click();
      const state = await expectRot('euler:xyz:30,90,20', 'Next again');
      assert.equal(state, third);
      await page.screenshot({ path: path.join(ARTIFACTS, 'embeds-message-api.png') });

      // Messages of any other shape are ignored: no change, no answer, no error. They go first,
      // then a well-formed one with the same state, which gets an answer: once it is there (and
      // the app has drawn what it had to), an answer to any of the others would have come too.
      const before = (await messages()).length;
      const problemsBefore = watcher.problems.length;
      await page.evaluate((s) => {
        const w = document.getElementById('scene').contentWindow;
        for (const m of [
          { type: 'other', state: 'scene=slerp' },
          'scene=slerp',
          '{"type":"rotlab:set","state":"scene=slerp"}',
          { type: 'rotlab:set' },
          { type: 'rotlab:set', state: 42 },
          { state: 'scene=slerp' },
          null,
          [1, 2],
        ]) {
          w.postMessage(m, '*');
        }
        // The same state again still gets an answer.
        w.postMessage({ type: 'rotlab:set', state: s }, '*');
      }, state);
      const answer = await pollUntil(
        async () => {
          const m = (await messages()).slice(before);
          return { ok: m.length > 0, m };
        },
        5_000,
        'an answer to rotlab:set with the unchanged state',
      );
      await framesQuiet(frame, 300, 5_000);
      await settle(frame, 200);
      const after = await dataset(frame);
      assert.equal(after.rotlabState, state, 'a malformed message changed the state');
      assert.equal(after.appPanic, undefined, `panic after malformed messages: ${after.appPanic}`);
      const answers = (await messages()).slice(before);
      assert.deepEqual(answers, [{ type: 'rotlab:state', state }], `malformed messages were answered (or the well-formed one was not): ${JSON.stringify(answers)}`);
      assert.deepEqual(answer.m[answer.m.length - 1], { type: 'rotlab:state', state });
      assert.deepEqual(watcher.problems.slice(problemsBefore), [], 'malformed messages caused console errors');
      const all = await messages();
      assert.ok(all.every((m) => m && m.type === 'rotlab:state' && typeof m.state === 'string'), JSON.stringify(all));
      timings['message-api'] = { totalMs: Date.now() - t0, messagesSeen: all.length };
      log(`message API: ${all.length} rotlab:state messages seen by the parent; ${Date.now() - t0} ms`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  test('exercises: a course page hears every attempt, answers for the student, and progress survives a reload', async () => {
    const { context, page, watcher, done } = await openPage(browser, 'exercises', null, { viewport: { width: 900, height: 1400 } });
    try {
      await page.goto(`${server.url}web/exercise-example.html`, { waitUntil: 'load' });
      const frames = [];
      for (const h of await page.$$('.problem iframe')) frames.push(await h.contentFrame());
      for (const [i, f] of frames.entries()) {
        const d = await waitReady(f, `exercise iframe ${i + 1}`);
        assert.ok(parseState(d.rotlabState).get('ex'), `iframe ${i + 1} opened no exercise: ${d.rotlabState}`);
      }
      const quat = frames[1];
      const results = async () => JSON.parse((await page.evaluate(() => document.body.dataset.results)) || '{}');
      const submit = async (answer) => {
        const form = page.locator('.problem[data-ex="quat-product"] form');
        await form.locator('input').fill(answer);
        await form.locator('button').click();
      };
      // An answer that does not parse: said, not counted.
      await submit('wxyz:1,2');
      await pollUntil(async () => {
        const text = await page.locator('#last-report').textContent();
        return { ok: /not read/.test(text), text };
      }, 10_000, 'the page hears an unreadable answer');
      assert.equal((await results())['quat-product'], undefined, 'an unreadable answer was counted');
      // A wrong answer, then the right one (the answer key from the CLI, the same checker).
      await submit('wxyz:1,0,0,0');
      const wrong = await pollUntil(async () => {
        const r = (await results())['quat-product'];
        return { ok: r && r.attempts === 1, r };
      }, 10_000, 'a wrong attempt recorded');
      assert.equal(wrong.r.solved, false);
      const key = JSON.parse(execFileSync(ROTLAB_BIN, ['exercise', 'show', 'quat-product', '--seed', '3', '--json']).toString());
      await submit(key.solution);
      const right = await pollUntil(async () => {
        const r = (await results())['quat-product'];
        return { ok: r && r.solved === true, r };
      }, 10_000, 'the right answer recorded as solved');
      assert.equal(right.r.attempts, 2);
      assert.equal(right.r.credit, 1);
      assert.deepEqual([right.r.hints, right.r.revealed], [0, false]);
      const progress = JSON.parse((await dataset(quat)).rotlabProgress || '{}');
      assert.equal(progress.exercises?.['quat-product@3']?.solved, true, JSON.stringify(progress));
      await page.screenshot({ path: path.join(ARTIFACTS, 'embeds-exercises.png'), fullPage: true });
      // Reload: the course page's table and the embed's own progress are still there.
      await page.reload({ waitUntil: 'load' });
      const again = await (await page.$('.problem[data-ex="quat-product"] iframe')).contentFrame();
      await waitReady(again, 'exercise iframe after reload');
      assert.equal((await results())['quat-product']?.solved, true, 'the course page lost its record');
      const stored = await again.evaluate(() => localStorage.getItem('rotlab-progress'));
      assert.ok(JSON.parse(stored || '{}').exercises?.['quat-product@3']?.solved, `progress not kept: ${stored}`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  test('live region: #rotlab-live says gimbal lock and the angles, and follows a hash change', async () => {
    const { page, watcher, done } = await openPage(browser, 'live', `${server.url}index.html#scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10`);
    try {
      await waitReady(page, 'gimbal lock link');
      const live = page.locator('#rotlab-live');
      // The scene's title ("A gimbal, and gimbal lock.") always says it; this part only at lock.
      const LOCKED = /gimbal lock, one degree of freedom lost/i;
      assert.equal(await live.getAttribute('aria-live'), 'polite');
      const first = await pollUntil(
        async () => {
          const text = (await live.textContent()) || '';
          return { ok: LOCKED.test(text) && /\b30(\.0+)?°/.test(text) && /\b90(\.0+)?°/.test(text), text };
        },
        10_000,
        '#rotlab-live to mention gimbal lock and 30°, 90°',
      );
      log(`live region at lock: "${first.text}"`);
      const hidden = await live.evaluate((e) => {
        const r = e.getBoundingClientRect();
        return r.width <= 1 && r.height <= 1;
      });
      assert.ok(hidden, '#rotlab-live is visible on the page (should be visually hidden)');

      // Change the hash right away (a quick second change is what a user does with the keyboard).
      await page.evaluate(() => {
        location.hash = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10';
      });
      const t0 = Date.now();
      const second = await pollUntil(
        async () => {
          const text = (await live.textContent()) || '';
          return { ok: text !== first.text && /\b20(\.0+)?°/.test(text), text, state: (await dataset(page)).rotlabState };
        },
        5_000,
        '#rotlab-live to change after the hash change',
      );
      log(`live region after the hash change (${Date.now() - t0} ms): "${second.text}"`);
      assert.ok(!LOCKED.test(second.text), `still says gimbal lock at 30,20,10: ${second.text}`);

      // Two more edits 200 ms apart (a user stepping a value): the region must end on the last
      // one (the app announces at most twice a second; a dropped update must come later).
      await page.evaluate(async () => {
        location.hash = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,25,10';
        await new Promise((r) => setTimeout(r, 200));
        location.hash = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,35,10';
      });
      const t1 = Date.now();
      const third = await pollUntil(
        async () => {
          const text = (await live.textContent()) || '';
          return { ok: /\b35(\.0+)?°/.test(text), text, state: (await dataset(page)).rotlabState };
        },
        4_000,
        '#rotlab-live to follow the last of two quick hash edits',
      );
      log(`live region after a quick second change (${Date.now() - t1} ms): "${third.text}"`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  test('mobile 360×640: the page renders (view on top, controls below)', async () => {
    // Its own browser: with only Playwright's deviceScaleFactor emulation, headless Chromium
    // reports ResizeObserver devicePixelContentBoxSize in CSS pixels while devicePixelRatio is 2,
    // so eframe gets a 1× drawing buffer and lays out at half the width (a test artefact).
    // --force-device-scale-factor=2 makes both agree, as on a real phone.
    const phone = await launch([...WEBGPU_ARGS, '--force-device-scale-factor=2']);
    const { page, watcher, done } = await openPage(phone, 'mobile', null, {
      viewport: { width: 360, height: 640 },
      deviceScaleFactor: 2,
      hasTouch: true,
      isMobile: true,
    });
    try {
      await page.goto(`${server.url}index.html#scene=gimbal`, { waitUntil: 'load' });
      await waitReady(page, 'mobile');
      await settle(page, 600);
      const png = await screenshot(page, 'mobile-360x640.png');
      const box = await canvasBox(page);
      const buffer = await page.evaluate(() => {
        const c = document.getElementById('rotlab-canvas');
        return { width: c.width, height: c.height, dpr: devicePixelRatio, innerWidth };
      });
      log(`mobile: canvas ${JSON.stringify(box)}, buffer ${JSON.stringify(buffer)}, screenshot ${png.width}×${png.height}`);
      assert.ok(box.width >= 355 && box.width <= 365, `canvas is ${box.width} CSS px wide in a 360 px viewport`);
      assert.equal(buffer.width, Math.round(box.width * buffer.dpr), 'the drawing buffer is not at device pixels');
      const scale = png.width / 360;
      const s = assertNotBlank(png, { x: 0, y: 0, width: png.width, height: png.height }, 'mobile page');
      // The view (upper part) and the controls (lower part) are both drawn: where the page's
      // layout (`data-rotlab-layout`) puts them, else where they were measured (CSS px).
      const layout = await viewRects(page);
      const viewArea = layout?.views[0] ?? { x: 0, y: 80, width: 360, height: 200 };
      const panelArea = layout?.panel ?? { x: 0, y: 420, width: 360, height: 200 };
      log(`mobile: layout ${layout ? JSON.stringify(layout) : 'not said by the page: measured boxes'}`);
      if (layout) assert.ok(viewArea.y + viewArea.height <= panelArea.y + 1, `the view is not above the controls: ${JSON.stringify(layout)}`);
      const dev = (r) => ({ x: r.x * scale, y: r.y * scale, width: r.width * scale, height: r.height * scale });
      assertNotBlank(png, dev(viewArea), 'mobile: upper part (view)');
      assertNotBlank(png, dev(panelArea), 'mobile: lower part (controls)');
      log(`mobile: ${s.distinct} colours`);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(overflow <= 361, `the page scrolls sideways (${overflow} px wide)`);

      // Controls above the fold: the θ1 number field is on screen without scrolling. Find it by
      // tapping its column and typing; the first row that takes the text is θ1's. The taps start
      // where it was measured (y 512) and go outward, 8 px at a time, over the lower 240 px.
      const cdp = await page.context().newCDPSession(page);
      const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }] });
      const state0 = (await dataset(page)).rotlabState;
      let typedAt = null;
      const rows = [];
      for (let d = 0; 512 - d >= 400 || 512 + d <= 630; d += 8) rows.push(...new Set([512 - d, 512 + d].filter((y) => y >= 400 && y <= 630)));
      for (const y of rows) {
        if (typedAt !== null) break;
        await touch('touchStart', 262, y);
        await touch('touchEnd');
        await settle(page, 150);
        await page.keyboard.press('Control+A');
        await page.keyboard.type('55');
        await pressAndSettle(page, 'Enter');
        const rot = parseState((await dataset(page)).rotlabState).get('rot') || '';
        if (/euler:xyz:55,40,20/.test(rot)) typedAt = y;
        else assert.equal((await dataset(page)).rotlabState, state0, `a tap at (262, ${y}) changed the state`);
      }
      assert.ok(typedAt !== null, 'no θ1 number field in the lower 240 px of a 360×640 phone (controls below the fold?)');
      log(`mobile: θ1 typed at y=${typedAt} of 640`);

      // Touch: a vertical swipe that starts on a slider's rail (off its handle) or on its number
      // field scrolls the panel and never changes a value (it used to jump θ1 to 180°).
      const state1 = (await dataset(page)).rotlabState;
      const swipe = async (x, y, dy) => {
        await touch('touchStart', x, y);
        for (let k = 1; k <= 6; k++) {
          await touch('touchMove', x, y + (dy * k) / 6);
          await sleep(30);
        }
        await touch('touchEnd');
        await settle(page, 150);
      };
      // Only the panel's part of the screen is captured (a third of the phone's pixels): what
      // the swipes are checked against, until one has scrolled it (each capture costs a frame).
      // Every 20 px row of the panel gets a swipe, starting on the slider's rail (x 100) and on
      // the number field (x 262) by turns.
      const panelClip = { x: 0, y: 420, width: 360, height: 200 };
      let scrolled = 0;
      let swipes = 0;
      for (let y = 420; y <= 620; y += 20) {
        const x = (y / 20) % 2 ? 262 : 100;
        const before = scrolled ? null : await screenshot(page, 'mobile-swipe.png', panelClip);
        await swipe(x, y, -60);
        if (before) {
          const after = await screenshot(page, 'mobile-swipe.png', panelClip);
          if (diffFraction(before, after, { x: 0, y: 0, width: before.width, height: before.height }) > 0.01) scrolled++;
        }
        await swipe(x, y, 60);
        swipes += 2;
        const now = (await dataset(page)).rotlabState;
        assert.equal(now, state1, `a vertical swipe at (${x}, ${y}) changed the state`);
      }
      log(`mobile: ${swipes} swipes over the panel, ${scrolled ? 'the panel scrolled' : 'none scrolled it'}, state kept`);
      assert.ok(scrolled > 0, 'no swipe scrolled the panel');
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
      await phone.close();
    }
  });

  test('embeds at 640×400 and 400×300 show each scene with its essential readout', async () => {
    const names = sceneNames(DIST); // every scene (dist/scenes.json, from the registry)
    // The scenes that have a strip of essentials under the view (the rest draw their readout
    // in the view itself).
    const withStrip = knownScenes(DIST, ['representations', 'matrix-drift', 'gimbal', 'slerp', 'squad', 'paths', 'axis-angle', 'hypersphere'], 'essentials strip');
    const report = [];
    for (const [w, h] of [[640, 400], [400, 300]]) {
      const { page, watcher, done } = await openPage(browser, `essentials-${w}x${h}`, null, { viewport: { width: w, height: h } });
      try {
        for (const name of names) {
          const shot = async (controls) => {
            await page.goto(`${server.url}index.html#scene=${name}&embed=1&controls=${controls}`, { waitUntil: 'load' });
            await waitReady(page, `${name} ${w}×${h}`);
            await settle(page, 500);
            return screenshot(page, `essentials-${name}-${w}x${h}-${controls}.png`);
          };
          const min = await shot('min');
          const none = await shot('none');
          assertNotBlank(min, { x: 0, y: 0, width: min.width, height: min.height }, `${name} at ${w}×${h}`);
          // The strip (or the readout drawn in the view) is in the lower part: with controls=min
          // the embed's lower third shows more than the bare view does, or the view carries it.
          const lower = { x: 0, y: Math.round(min.height * 0.66), width: min.width, height: Math.round(min.height * 0.34) };
          const stats = colourStats(min, lower);
          const diff = diffFraction(min, none, lower);
          report.push(`${name} ${w}×${h}: lower third ${stats.distinct} colours, differs from controls=none by ${(diff * 100).toFixed(1)} %`);
          assert.ok(stats.distinct > 8, `${name} at ${w}×${h}: the lower third is empty`);
          if (withStrip.includes(name)) {
            assert.ok(diff > 0.02, `${name} at ${w}×${h}: controls=min shows no strip of essentials (${(diff * 100).toFixed(1)} % differs)`);
          }
        }
        assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
      } finally {
        await done();
      }
    }
    log(`essentials:\n  ${report.join('\n  ')}`);
    saveText('essentials-report.txt', `${report.join('\n')}\n`);
  });

  test('keyboard: Tab reaches the scene picker and a slider; Enter/Space and arrows act', async () => {
    const t0 = Date.now();
    const start = 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20';
    const { page, watcher, done } = await openPage(browser, 'keyboard', `${server.url}index.html#${start}`);
    try {
      await waitReady(page, 'keyboard');
      const press = (key) => pressAndSettle(page, key);
      const report = [];

      // Scene picker: Tab until Enter on the focused widget switches scenes.
      let tabs = 0;
      let scene = 'gimbal';
      for (; tabs < 40 && scene === 'gimbal'; ) {
        await press('Tab');
        tabs++;
        scene = parseState(await press('Enter')).get('scene');
      }
      report.push(`Tab ×${tabs} then Enter: scene=${scene}`);
      assert.notEqual(scene, 'gimbal', `40 Tabs + Enter never changed the scene (${report.join('; ')})`);
      const focusedTag = await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
      // Space on the next scene button.
      await press('Tab');
      const spaceScene = parseState(await press('Space')).get('scene');
      report.push(`Tab then Space: scene=${spaceScene}`);
      assert.notEqual(spaceScene, scene, `Space on the next widget after "${scene}" did not switch scenes`);
      assert.equal(parseState((await dataset(page)).hash).get('scene'), spaceScene, 'location.hash does not follow the keyboard');

      // A slider: back to the gimbal, Tab on; Shift+ArrowRight probes each focused widget without
      // moving egui's focus (plain arrows move focus between widgets that do not take them).
      await page.evaluate((s) => {
        location.hash = s;
      }, start);
      await pollUntil(async () => ({ ok: (await dataset(page)).rotlabState === start }), 5_000, 'back to the gimbal');
      let sliderTabs = 0;
      let rot = parseState(start).get('rot');
      let changed = null;
      for (; sliderTabs < 40 && !changed; ) {
        await press('Tab');
        sliderTabs++;
        const now = parseState(await press('Shift+ArrowRight')).get('rot');
        if (now !== rot) changed = now;
      }
      report.push(`back on the gimbal, Tab ×${sliderTabs} then Shift+ArrowRight: rot ${rot} -> ${changed}`);
      assert.ok(changed, `no slider reacted within 40 Tabs (${report.join('; ')})`);
      rot = changed;
      const right = parseState(await press('ArrowRight')).get('rot');
      report.push(`ArrowRight: rot ${rot} -> ${right}`);
      assert.notEqual(right, rot, 'ArrowRight on the focused slider did not change the value');
      const left = parseState(await press('ArrowLeft')).get('rot');
      report.push(`ArrowLeft: rot -> ${left}`);
      assert.equal(left, rot, 'ArrowLeft did not undo ArrowRight');
      await page.screenshot({ path: path.join(ARTIFACTS, 'embeds-keyboard.png') });
      timings.keyboard = { totalMs: Date.now() - t0, tabsToSceneButton: tabs, tabsToSlider: sliderTabs };
      log(`keyboard (browser focus on ${focusedTag}): ${report.join('; ')}; ${Date.now() - t0} ms`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  test('work is never lost: arrows belong to widgets, steps are history entries, scenes keep their state', async () => {
    const start = 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20';
    const { page, watcher, done } = await openPage(browser, 'history', `${server.url}index.html#${start}`);
    try {
      await waitReady(page, 'history');
      await settle(page, 300);
      const press = (key) => pressAndSettle(page, key);
      const s0 = (await dataset(page)).rotlabState;
      const len0 = await page.evaluate(() => history.length);
      // Presenter mode is off: a bare arrow key steps nothing (it used to walk the presets away).
      assert.equal(await press('ArrowRight'), s0, 'ArrowRight outside presenter mode changed the state');
      // PageDown steps, as a new history entry; Back returns to exactly the state before.
      const s1 = await press('PageDown');
      assert.notEqual(s1, s0, 'PageDown did not step');
      assert.equal(await page.evaluate(() => history.length), len0 + 1, 'a step is a new history entry');
      await page.goBack();
      const back = await pollUntil(async () => {
        const d = await dataset(page);
        return { ok: d.rotlabState === s0 && d.hash === `#${s0}`, state: d.rotlabState, hash: d.hash };
      }, 10_000, 'Back to the state before the step');
      assert.equal(back.state, s0);
      // A scene tab (Tab to it, then Enter: what a click does) is a new entry too; Back returns.
      let tabbed = s0;
      for (let i = 0; i < 40 && parseState(tabbed).get('scene') === 'gimbal'; i++) {
        await press('Tab');
        tabbed = await press('Enter');
      }
      assert.notEqual(parseState(tabbed).get('scene'), 'gimbal', 'no scene tab reached with Tab + Enter');
      await page.goBack();
      await pollUntil(async () => {
        const d = await dataset(page);
        return { ok: d.rotlabState === s0, state: d.rotlabState };
      }, 10_000, `Back after the ${parseState(tabbed).get('scene')} tab`);
      // Escape leaves the focused tab, so the arrows below are the presenter's again.
      await press('Escape');
      // Presenter mode (P): now the arrows step; walk on until the scene changes.
      await press('p');
      let state = s0;
      let before = s0;
      for (let i = 0; i < 12 && parseState(state).get('scene') === 'gimbal'; i++) {
        before = state;
        state = await press('ArrowRight');
      }
      const next = parseState(state).get('scene');
      assert.notEqual(next, 'gimbal', `12 presenter steps never left the gimbal scene (${state})`);
      // Step back (through the next scene's own steps) into the gimbal: as it was left, not reset.
      let returned = state;
      for (let i = 0; i < 8 && parseState(returned).get('scene') !== 'gimbal'; i++) returned = await press('ArrowLeft');
      assert.equal(returned, before, `coming back to the gimbal did not restore its state`);
      log(`history: ${s0} -> PageDown ${s1} -> Back; presenter steps to ${next} and back: ${returned}`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  test('embed mode: no side panel, an "open in rotlab" link to the full view', async () => {
    const { context, page, watcher, done } = await openPage(browser, 'embed-mode', `${server.url}index.html#scene=gimbal&embed=1`);
    try {
      const d = await waitReady(page, 'embed mode');
      assert.equal(parseState(d.rotlabState).get('embed'), '1', d.rotlabState);
      await settle(page, 500);
      const embedPng = await screenshot(page, 'embeds-gimbal-embed.png');
      const box = await canvasBox(page);
      assertNotBlank(embedPng, box, 'embed mode');

      // The link (under the title, top left) opens the same state without embed=1 in a new tab.
      const popupPromise = context.waitForEvent('page', { timeout: 10_000 }).catch(() => null);
      await page.mouse.click(box.x + 40, box.y + 36);
      const popup = await popupPromise;
      assert.ok(popup, 'clicking "open in rotlab" (under the title) opened no new tab');
      await popup.waitForURL(/index\.html#/, { timeout: 10_000 }).catch(() => {});
      const popupUrl = popup.url();
      await popup.close();
      await page.bringToFront(); // the new tab hid this one (no animation frames while hidden)
      log(`embed mode: "open in rotlab" opened ${popupUrl}`);
      const linked = parseState(new URL(popupUrl).hash);
      assert.ok(popupUrl.startsWith(`${server.url}index.html#`), `link goes to ${popupUrl}`);
      assert.equal(linked.get('scene'), 'gimbal', popupUrl);
      assert.equal(linked.get('embed'), undefined, `the full-view link keeps embed: ${popupUrl}`);
      assert.equal(linked.get('rot'), parseState(d.rotlabState).get('rot'), popupUrl);

      // The full view, as a fresh document (a same-document hash edit can be lost: see the
      // hash-edit test below).
      await page.goto('about:blank');
      await page.goto(`${server.url}index.html#scene=gimbal`, { waitUntil: 'load' });
      const full = await waitReady(page, 'full mode');
      assert.ok(!parseState(full.rotlabState).has('embed'), full.rotlabState);
      await settle(page, 500);
      const fullPng = await screenshot(page, 'embeds-gimbal-full.png');
      const leftColumn = { x: 0, y: 40, width: 300, height: box.height - 80 };
      const left = diffFraction(embedPng, fullPng, leftColumn);
      const fullEdge = panelEdge(fullPng, 40, box.height - 120);
      const embedEdge = panelEdge(embedPng, 40, box.height - 120);
      log(
        `embed vs full: ${(100 * left).toFixed(1)} % of the left 300 px differ; longest vertical edge: ` +
          `full ${(100 * fullEdge.fraction).toFixed(0)} % of the height at x=${fullEdge.x}, embed ${(100 * embedEdge.fraction).toFixed(0)} % at x=${embedEdge.x}`,
      );
      // With a panel in embed mode the left column would be nearly the same picture.
      assert.ok(left > 0.05, `the left 300 px of embed and full mode are alike (${(100 * left).toFixed(1)} % differ): a side panel in embed mode?`);
      assert.ok(fullEdge.fraction > 0.9, `full mode: no panel border found (${JSON.stringify(fullEdge)})`);
      assert.ok(embedEdge.fraction < 0.5, `embed mode: a full-height vertical edge at x=${embedEdge.x}: a panel? (${JSON.stringify(embedEdge)})`);

      // The link box (egui: under the 15 px title, 10 px from the left) holds the link alone:
      // no dark text of the scene drawn under it. (Light theme: the link is blue, labels are dark.)
      const linkBox = { x: box.x + 10, y: box.y + 29, width: 84, height: 15 };
      const { x0, y0, x1, y1 } = cropBox(embedPng, linkBox);
      let dark = 0;
      for (let y = y0; y < y1; y++) {
        for (let x = x0; x < x1; x++) {
          const i = (y * embedPng.width + x) * 4;
          const [r, g, bl] = [embedPng.data[i], embedPng.data[i + 1], embedPng.data[i + 2]];
          if (Math.max(r, g, bl) < 110 && bl - r < 40) dark++;
        }
      }
      log(`embed mode: ${dark} dark (non-link) pixels under "open in rotlab"`);
      assert.ok(dark < 20, `embed mode: "open in rotlab" is drawn over other text (${dark} dark pixels in its box; see embeds-gimbal-embed.png)`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });
  test('a hash edit survives a frame drawn before its hashchange event', async () => {
    // Browsers fire `hashchange` in a task after the URL has changed, and a frame can run in
    // between (seen here after switching tabs: replaceState by the app, then the event). This
    // replays that order deterministically: the URL changes, egui draws a frame, then the event.
    const { page, watcher, done } = await openPage(browser, 'hash-edit', `${server.url}index.html#scene=gimbal`);
    try {
      const d0 = await waitReady(page, 'hash edit');
      await settle(page, 300);
      const target = 'scene=gimbal&seq=xyz&rot=euler:xyz:10,20,0';
      const oldURL = await page.evaluate((t) => {
        const old = location.href;
        history.pushState(null, '', `#${t}`);
        return old;
      }, target);
      const f0 = Number((await dataset(page)).frames);
      await page.mouse.move(600, 300, { steps: 3 }); // egui repaints on pointer moves
      await pollUntil(async () => ({ ok: Number((await dataset(page)).frames) > f0 }), 3_000, 'a frame after the URL change');
      const between = await dataset(page);
      await page.evaluate(
        ([o, t]) => window.dispatchEvent(new HashChangeEvent('hashchange', { oldURL: o, newURL: `${o.split('#')[0]}#${t}` })),
        [oldURL, target],
      );
      const seen = await pollUntil(
        async () => {
          const d = await dataset(page);
          return { ok: d.rotlabState === target, state: d.rotlabState, hash: d.hash };
        },
        3_000,
        'the edited state',
      ).catch((err) => err);
      log(`hash edit: before ${d0.rotlabState}; after the in-between frame the hash read ${between.hash}; then ${JSON.stringify(seen.state ?? seen.message)}`);
      assert.ok(
        !(seen instanceof Error),
        `the hash edit to ${target} was lost: the frame drawn before the hashchange event wrote the old state back ` +
          `(location.hash became ${between.hash}), and the listener then read that old hash (${seen.message})`,
      );
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });
  test('an embed out of sight draws no frames, and draws again when scrolled back', async () => {
    // Embed #3 plays (Euler paths, play=1): on screen it draws every frame; scrolled far away it
    // must draw none at all (no slow polling), and coming back must wake it.
    const { page, watcher, done } = await openPage(browser, 'offscreen-frames', `${server.url}web/many-embeds.html`, {
      viewport: { width: 1000, height: 800 },
    });
    try {
      const el = (await page.$$('iframe'))[2];
      await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      await pollUntil(async () => ({ ok: !!(await el.contentFrame())?.url().includes('index.html') }), READY_TIMEOUT_MS, 'embed #3 to load');
      const frame = await el.contentFrame();
      await waitReady(frame, 'embed #3');
      const frames = async () => Number((await dataset(frame)).frames);
      const f0 = await frames();
      await pollUntil(async () => ({ ok: (await frames()) > f0 + 3, frames: await frames() }), 10_000, 'embed #3 to animate in view');

      await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
      await pollUntil(async () => ({ ok: (await dataset(frame)).offscreen === '1' }), 10_000, 'embed #3 to say offscreen');
      // A repaint already scheduled when it left (at most 0.5 s away) may still come: the window
      // starts once no frame has come for 700 ms.
      await framesQuiet(frame, 700, 5_000);
      const f1 = await frames();
      const t1 = Date.now();
      const drawnAt = []; // ms after the start of the window, for the failure message
      let last = f1;
      while (Date.now() - t1 < 5_000) {
        await sleep(250);
        const f = await frames();
        if (f !== last) drawnAt.push(`${Date.now() - t1} ms: +${f - last}`);
        last = f;
      }
      const f2 = await frames();
      log(`offscreen: embed #3 drew ${f2 - f1} frames in 5 s out of sight ${drawnAt.join(', ')}`);
      assert.equal(f2 - f1, 0, `embed #3 drew ${f2 - f1} frames in 5 s while out of sight (${drawnAt.join(', ')})`);

      await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      const back = await pollUntil(
        async () => {
          const d = await dataset(frame);
          return { ok: d.offscreen === undefined && Number(d.frames) > f2 + 3, frames: Number(d.frames), offscreen: d.offscreen };
        },
        10_000,
        'embed #3 to animate again after scrolling back',
      );
      log(`offscreen: embed #3 drew ${back.frames - f2} frames soon after scrolling back`);
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });
});

describe('webgl2', () => {
  let browser;
  before(async () => {
    browser = await launch([]);
  });
  after(async () => {
    if (browser) await browser.close();
  });

  test('ten embeds on WebGL2: each starts, draws, and the first still draws at the end', async () => {
    await tenEmbeds(browser, 'webgl2');
  });
});
