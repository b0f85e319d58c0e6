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
import zlib from 'node:zlib';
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
  ROOT,
  READY_TIMEOUT_MS,
  ROTLAB_BIN,
  SUBPATH,
  WEBGPU_ARGS,
  canvasBox,
  dataset,
  launch,
  parseState,
  pictureOf,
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

// Test 1: the whole lecture on one page (web/many-embeds.html, 30 embeds), scrolled through
// twice (on WebGL2 the second time over the first 12, see `revisit`). Every embed must show a
// picture each time it is in view (its skeleton or a poster at once, then live), go live, and on
// the second pass show the poster it kept and come back live in the state it had; no more than the cap may be live at once (sampled by the page every 50 ms:
// the embeds are same-origin, so the parent reads their `data-rotlab-live`); the browser must
// never lose a WebGL context ("Too many active WebGL contexts" is a console problem, see
// chromium.mjs). The time from scrolling to the first picture goes to embeds-timings.json (the
// benchmark's, never an assert).
const CAP = { webgpu: 8, webgl2: 6 };
// The second pass on WebGL2 goes back over the first 12 embeds, in order (all released by then):
// release and restore are the same code as on WebGPU, whose test goes over all 30, and what is
// WebGL2's own (its kept posters, its contexts given back and never lost) shows on 12 as on 30,
// in half a minute less of the test command (issue 33). In order, because a jump past embeds
// waits for slots that those out of sight have not yet given back (7 s a visit, measured).
const revisit = (backend, i) => backend === 'webgpu' || i < 12;


// Mean luminance (0..255, Rec. 709 weights) of box `box` of a screenshot.
function meanLuminance(png, box) {
  const { x0, y0, x1, y1 } = cropBox(png, box);
  let sum = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      sum += 0.2126 * png.data[i] + 0.7152 * png.data[i + 1] + 0.0722 * png.data[i + 2];
    }
  }
  return sum / Math.max(1, (x1 - x0) * (y1 - y0));
}

async function manyEmbeds(browser, backend) {
  const t0 = Date.now();
  const { page, watcher, done } = await openPage(browser, `many-${backend}`, `${server.url}web/many-embeds.html`, {
    viewport: { width: 1000, height: 800 },
  });
  try {
    const iframes = await page.$$('iframe');
    assert.equal(iframes.length, 30, 'many-embeds.html should have 30 iframes');
    await page.evaluate(() => {
      const live = { max: 0, over: [] };
      window.__rotlabLive = live;
      setInterval(() => {
        const on = [];
        document.querySelectorAll('iframe').forEach((f, i) => {
          try {
            if (f.contentDocument?.body?.dataset.rotlabLive === '1') on.push(i + 1);
          } catch {
            // not loaded yet
          }
        });
        live.max = Math.max(live.max, on.length);
        if (on.length > live.cap && live.over.length < 5) live.over.push(on.join(','));
      }, 50);
    });
    await page.evaluate((cap) => {
      window.__rotlabLive.cap = cap;
    }, CAP[backend]);
    const frameOf = async (i) => {
      const f = await iframes[i].contentFrame();
      return f && f.url().includes('index.html') ? f : null;
    };
    const states = [];
    const passes = [];
    let lightLuminance = null;
    for (const pass of [1, 2]) {
      const seen = [];
      for (let i = 0; i < iframes.length; i++) {
        if (pass === 2 && !revisit(backend, i)) continue;
        const el = iframes[i];
        const ts = Date.now();
        await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
        const first = await pollUntil(
          async () => {
            const f = await frameOf(i);
            const pic = f ? await f.evaluate(pictureOf).catch(() => null) : null;
            return { ok: !!pic, pic };
          },
          READY_TIMEOUT_MS,
          `embed #${i + 1} (pass ${pass}) to show a picture`,
        );
        const pictureMs = Date.now() - ts;
        const d = (
          await pollUntil(
            async () => {
              const f = await frameOf(i);
              const ds = f ? await dataset(f).catch(() => null) : null;
              const pic = f ? await f.evaluate(pictureOf).catch(() => null) : null;
              return { ok: !!(ds && (ds.appPanic !== undefined || ds.appError || (ds.appReady && ds.rotlabState && pic === 'live'))), d: ds };
            },
            READY_TIMEOUT_MS,
            `embed #${i + 1} (pass ${pass}) to go live`,
          )
        ).d;
        const liveMs = Date.now() - ts;
        const src = await el.getAttribute('src');
        assert.equal(d.appPanic, undefined, `embed #${i + 1} (${src}) panicked: ${d.appPanic}`);
        assert.equal(d.appError, undefined, `embed #${i + 1} (${src}): loader error ${d.appError}`);
        assert.equal(d.appReady, backend, `embed #${i + 1} (${src}) runs on ${d.appReady}`);
        assert.equal(d.rotlabLive, '1', `embed #${i + 1} is live without data-rotlab-live="1"`);
        if (pass === 1) {
          states.push(d.rotlabState);
        } else {
          // Restored exactly: the state it had when it let go (the embeds here are not touched).
          // A playing one has moved on since pass 1's reading: all but its clock must match,
          // and a drift's step count goes on from there (it did not restart at its link's).
          const [now, then] = [d.rotlabState, states[i]].map((x) => Object.fromEntries(parseState(x)));
          if (then.play === '1') {
            for (const k of ['t', 'steps']) {
              if (k === 'steps' && then.steps !== undefined) assert.ok(Number(now.steps) >= Number(then.steps), `embed #${i + 1} restarted its drift: steps ${now.steps} < ${then.steps}`);
              delete now[k];
              delete then[k];
            }
            assert.deepEqual(now, then, `embed #${i + 1} (playing) came back in another state`);
          } else {
            assert.equal(d.rotlabState, states[i], `embed #${i + 1} came back in another state`);
          }
          // A released embed shows the poster it kept, not its skeleton.
          assert.ok(first.pic !== 'skeleton', `embed #${i + 1} showed its skeleton on the second pass (no kept poster)`);
        }
        seen.push({ embed: i + 1, first: first.pic, pictureMs, liveMs });
        if (pass === 1 && i === 0) {
          await sleep(400); // the poster's fade
          lightLuminance = meanLuminance(await screenshot(page), await el.boundingBox());
        }
        if (i === 14 || (pass === 2 && !revisit(backend, 14) && i === 11)) {
          await screenshot(page, `many-${backend}-pass${pass}-mid.png`);
        }
      }
      passes.push(seen);
      await page.evaluate(() => window.scrollTo(0, 0));
    }
    // Released for real: every embed not live now has reloaded (a document that let go of its
    // context reloads into poster mode), and all but the cap were released at least once.
    const ends = [];
    for (let i = 0; i < iframes.length; i++) {
      const end = await pollUntil(
        async () => {
          const f = await frameOf(i);
          const e = f ? await f.evaluate(() => ({ live: document.body.dataset.rotlabLive, nav: performance.getEntriesByType('navigation')[0]?.type })).catch(() => null) : null;
          return { ok: !!e?.nav, e };
        },
        10_000,
        `embed #${i + 1}'s document`,
      );
      ends.push(end.e);
    }
    const reloaded = ends.filter((e) => e.nav === 'reload').length;
    const idle = ends.map((e, i) => (e.live !== '1' && e.nav !== 'reload' ? i + 1 : 0)).filter(Boolean);
    assert.deepEqual(idle, [], 'embeds without a slot that never let one go (never started?)');
    assert.ok(reloaded >= 30 - CAP[backend], `only ${reloaded} embeds were released (reloaded) at least once`);
    // Both themes: the reader switches to dark; the first embed, back in view, is drawn dark
    // (a live one follows at once, a released one comes back dark).
    await page.emulateMedia({ colorScheme: 'dark' });
    await iframes[0].evaluate((e) => e.scrollIntoView({ block: 'center' }));
    await pollUntil(
      async () => {
        const f = await frameOf(0);
        const pic = f ? await f.evaluate(pictureOf).catch(() => null) : null;
        return { ok: pic === 'live', pic };
      },
      READY_TIMEOUT_MS,
      'embed #1 live after the Dark switch',
    );
    await sleep(600);
    const darkLuminance = meanLuminance(await screenshot(page, `many-${backend}-dark.png`), await iframes[0].boundingBox());
    log(`${backend}: embed #1's mean luminance light ${lightLuminance?.toFixed(0)}, dark ${darkLuminance.toFixed(0)}`);
    assert.ok(lightLuminance > 150 && darkLuminance < 100, `embed #1 is not light then dark: luminance ${lightLuminance} then ${darkLuminance}`);
    const live = await page.evaluate(() => window.__rotlabLive);
    const released = passes[1].filter((e) => e.first !== 'live').length;
    const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
    const second = passes[1];
    const posterMs = second.filter((e) => e.first !== 'live').map((e) => e.pictureMs);
    timings[`many-embeds-${backend}`] = {
      totalMs: Date.now() - t0,
      cap: CAP[backend],
      maxLive: live.max,
      releasedByPass2: released,
      reloaded,
      medianPictureMsPass1: median(passes[0].map((e) => e.pictureMs)),
      medianPictureMsPass2Poster: posterMs.length ? median(posterMs) : null,
      medianLiveMsPass2: median(second.map((e) => e.liveMs)),
      passes,
    };
    log(
      `${backend}: 30 embeds twice in ${Date.now() - t0} ms; at most ${live.max} live (cap ${CAP[backend]}); ` +
        `${reloaded} released at least once, ${released} showed a kept poster on the second pass; median first picture ${timings[`many-embeds-${backend}`].medianPictureMsPass2Poster} ms (poster), ` +
        `live ${timings[`many-embeds-${backend}`].medianLiveMsPass2} ms`,
    );
    assert.deepEqual(live.over, [], `more than ${CAP[backend]} embeds live at once: ${live.over.join(' | ')}`);
    assert.ok(live.max >= Math.min(3, CAP[backend]), `only ${live.max} embeds were ever live at once`);

    const problems = [...watcher.problems];
    assert.deepEqual(problems, [], `console problems on the 30-embed page:\n${problems.join('\n')}`);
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

  test('30 embeds, scrolled through twice: a picture each time, at most 8 live, each restored as it was', async () => {
    await manyEmbeds(browser, 'webgpu');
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

  // A deck link made here from the spec alone (raw DEFLATE, base64url), as a lecturer's tool would.
  // The page reads it (web/deck.js: the browser inflates and parses), plays it with PageDown (a
  // transition within the scene, seen mid-way), PageUp, End (a cut into another scene) and Home;
  // Back and Forward walk the steps; a bad step is named and skipped; a parent page moves an
  // embed of it with rotlab:goto.
  test('a deck link plays on the page: PageDown moves there, Back returns, a bad step is named, rotlab:goto moves an embed', async () => {
    const deck = {
      rotlab_deck: 1,
      title: 'Gimbal lock',
      steps: [
        { id: 'rings', state: 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20', caption: 'Three rings, three angles.' },
        { id: 'Bad Id', state: 'scene=gimbal' },
        // Long enough that software WebGPU draws frames on the way.
        { id: 'lock', state: 'scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20', transition: { ms: 3000 } },
        { id: 'far', state: 'scene=slerp' },
      ],
    };
    const value = `1.${zlib.deflateRawSync(Buffer.from(JSON.stringify(deck))).toString('base64url')}`;
    const { page, watcher, done } = await openPage(browser, 'deck', `${server.url}index.html#deck=${value}&step=rings`);
    const atStep = async (target, id, rot, what) =>
      pollUntil(
        async () => {
          const d = await dataset(target);
          const s = parseState(d.rotlabState);
          return { ok: d.rotlabStep === id && (!rot || s.get('rot') === rot), step: d.rotlabStep, state: d.rotlabState, hash: d.hash };
        },
        15_000,
        `${what}: step ${id}${rot ? ` at ${rot}` : ''}`,
      );
    try {
      await waitReady(page, 'deck');
      let d = await atStep(page, 'rings', 'euler:xyz:30,40,20', 'the link');
      assert.equal(parseState(d.state).get('scene'), 'gimbal', d.state);
      assert.equal(parseState(d.hash).get('deck'), value, `the address bar carries the deck: ${d.hash}`);
      assert.equal(parseState(d.hash).get('step'), 'rings', d.hash);
      const said = watcher.lines.filter((l) => /step 2 \(Bad Id\): the id must be/.test(l));
      assert.ok(said.length > 0, `the bad step is not named:\n${watcher.lines.join('\n')}`);

      // PageDown: the rings turn there over 3 s; the view is seen between the two steps.
      await page.keyboard.press('PageDown');
      const middles = new Set();
      await pollUntil(
        async () => {
          const dd = await dataset(page);
          const m = /euler:xyz:30,([-\d.]+),20/.exec(parseState(dd.rotlabState).get('rot') || '');
          if (m && Number(m[1]) > 41 && Number(m[1]) < 89) middles.add(m[1]);
          return { ok: dd.rotlabStep === 'lock' && parseState(dd.rotlabState).get('rot') === 'euler:xyz:30,90,20', middles: [...middles] };
        },
        15_000,
        'the move to the lock',
      );
      assert.ok(middles.size >= 1, 'no view between the steps: a cut, not a transition');
      d = await atStep(page, 'lock', 'euler:xyz:30,90,20', 'PageDown');
      assert.equal(parseState(d.hash).get('step'), 'lock', d.hash);
      // End: a cut across scenes; Home: back to the first.
      await page.keyboard.press('End');
      d = await atStep(page, 'far', null, 'End');
      assert.equal(parseState(d.state).get('scene'), 'slerp', d.state);
      // Back and Forward walk the steps.
      await page.goBack();
      await atStep(page, 'lock', 'euler:xyz:30,90,20', 'Back');
      await page.goForward();
      await atStep(page, 'far', null, 'Forward');
      await page.keyboard.press('Home');
      await atStep(page, 'rings', 'euler:xyz:30,40,20', 'Home');
      // A student's detour, then PageDown: on along the authored path from where they are.
      await page.keyboard.press('PageDown');
      await atStep(page, 'lock', 'euler:xyz:30,90,20', 'PageDown again');
      await page.keyboard.press('PageUp');
      await atStep(page, 'rings', 'euler:xyz:30,40,20', 'PageUp');
      await page.screenshot({ path: path.join(ARTIFACTS, 'deck-page.png') });

      // An embed of the deck in a course page, moved by the parent.
      await page.goto(`${server.url}web/embed-example.html`, { waitUntil: 'load' });
      await page.evaluate((v) => {
        document.getElementById('scene').src = `../index.html#deck=${v}&step=1&embed=1`;
      }, value);
      const frame = await (await page.$('#scene')).contentFrame();
      await pollUntil(async () => ({ ok: /deck=/.test(frame.url()) }), 10_000, 'the embed loads the deck');
      await waitReady(frame, 'deck embed');
      await atStep(frame, 'rings', 'euler:xyz:30,40,20', 'the embed');
      await page.evaluate(() => document.getElementById('scene').contentWindow.postMessage({ type: 'rotlab:goto', step: 'far' }, '*'));
      d = await atStep(frame, 'far', null, 'rotlab:goto "far"');
      assert.equal(parseState(d.state).get('embed'), '1', `an embed stays an embed: ${d.state}`);
      await page.evaluate(() => document.getElementById('scene').contentWindow.postMessage({ type: 'rotlab:goto', step: 2 }, '*'));
      await atStep(frame, 'lock', 'euler:xyz:30,90,20', 'rotlab:goto 2 (the second step that plays)');
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  // The editor driven through the page's own controls, found by name in data-rotlab-layout's
  // `controls` (no coordinates in the test): three views added, a caption typed, a step moved
  // up, the deck link copied, and that link opened in a fresh page plays the same deck.
  test('a lecturer authors a three-step deck with the page\'s controls, and its copied link plays it in a fresh page', async () => {
    const start = 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20';
    const { page, watcher, done } = await openPage(browser, 'deck-author', `${server.url}index.html#${start}`, {
      viewport: { width: 1280, height: 720 },
      permissions: ['clipboard-read', 'clipboard-write'],
    });
    const controls = async () => JSON.parse((await dataset(page)).rotlabLayout || '{}').controls || {};
    // Clicks the control named `name` once the page shows it.
    const press = async (name) => {
      const r = await pollUntil(async () => {
        const c = (await controls())[name];
        return { ok: !!c, at: c, shown: Object.keys(await controls()) };
      }, 10_000, `the control ${JSON.stringify(name)}`);
      const [x, y, w, h] = r.at;
      const box = await canvasBox(page);
      await page.mouse.click(box.x + x + w / 2, box.y + y + h / 2);
      await settle(page, 150);
    };
    const view = async (state) => {
      await page.evaluate((s) => { location.hash = s; }, state);
      const want = parseState(state);
      await pollUntil(async () => {
        const seen = parseState((await dataset(page)).rotlabState || '');
        return { ok: ['scene', 'rot'].every((k) => !want.get(k) || seen.get(k) === want.get(k)) };
      }, 10_000, `the view ${state}`);
    };
    let second = null;
    try {
      await waitReady(page, 'deck author');
      // The bar's "Deck", or "Menu" then "Deck" where the bar folds.
      if (!(await controls()).Deck) await press('Menu');
      await press('Deck');
      await press('Add this view as a step');
      await view('scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20');
      await press('Add this view as a step');
      await view('scene=slerp');
      await press('Add this view as a step');
      // A caption for the step just added (the third, selected), then it moves up one place.
      await press('Caption');
      await page.keyboard.type('Quaternions have no such pose.');
      await settle(page, 150);
      await press('Up');
      await page.evaluate(() => navigator.clipboard.writeText(''));
      await press('Copy deck link');
      const copied = await pollUntil(async () => {
        const text = await page.evaluate(() => navigator.clipboard.readText());
        return { ok: /#deck=1\./.test(text), text };
      }, 10_000, 'the deck link on the clipboard');
      const value = copied.text.split('#deck=')[1];
      const deck = JSON.parse(zlib.inflateRawSync(Buffer.from(value.slice(2), 'base64url')).toString('utf8'));
      log(`authored deck: ${copied.text.length} characters; ${JSON.stringify(deck.steps.map((s) => [s.id, s.state, s.caption ?? null]))}`);
      assert.deepEqual(deck.steps.map((s) => s.id), ['gimbal', 'slerp', 'gimbal-2'], JSON.stringify(deck));
      assert.equal(deck.steps[1].caption, 'Quaternions have no such pose.');
      assert.match(deck.steps[0].state, /rot=euler:xyz:30,40,20/);
      assert.match(deck.steps[2].state, /rot=euler:xyz:30,90,20/);
      const draft = await page.evaluate(() => localStorage.getItem('rotlab-deck-draft'));
      assert.ok(draft && JSON.parse(draft).steps.length === 3, `the draft is not kept: ${draft}`);
      await page.screenshot({ path: path.join(ARTIFACTS, 'deck-author.png') });

      // The link in a fresh page (another context: nothing shared but the link).
      second = await openPage(browser, 'deck-author-fresh', copied.text.replace(/^[^#]*/, `${server.url}index.html`));
      await waitReady(second.page, 'the authored deck');
      const at = (id) => pollUntil(async () => {
        const d = await dataset(second.page);
        return { ok: d.rotlabStep === id, step: d.rotlabStep, state: d.rotlabState };
      }, 15_000, `the fresh page at step ${id}`);
      let d = await at('gimbal');
      assert.match(d.state, /^scene=gimbal/);
      await second.page.keyboard.press('PageDown');
      d = await at('slerp');
      assert.match(d.state, /^scene=slerp/);
      await second.page.keyboard.press('PageDown');
      d = await at('gimbal-2');
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
      assert.deepEqual(second.watcher.problems, [], `console errors:\n${second.watcher.problems.join('\n')}`);
    } finally {
      if (second) await second.done();
      await done();
    }
  });

  // `rotlab deck export --to revealjs` of the example deck, beside the build's reveal.js: its own
  // keys walk the slides (each an embed of the deck at its step), and a clicker's PageDown
  // pressed while an embed has focus reaches reveal.js (web/figure.js forwards it). The export
  // starts reveal.js with one inline script (as a lecturer's page would), so this server sends
  // no CSP.
  test('the exported reveal.js page: its keys walk the deck, and PageDown inside an embed reaches reveal.js', async (t) => {
    if (!fs.existsSync(path.join(DIST, 'web/reveal.js/dist/reveal.js'))) {
      t.skip('the build has no reveal.js (npm pack failed: web/build.sh said so)');
      return;
    }
    const file = path.join(DIST, 'web', 'deck-export-e2e.html');
    const html = execFileSync(
      kit.ROTLAB_BIN,
      ['deck', 'export', path.join(ROOT, 'docs/decks/gimbal-lock.rotlab.json'), '--to', 'revealjs', '--base', '../index.html'],
      { encoding: 'utf8' },
    );
    fs.writeFileSync(file, html);
    const plain = await startServer(DIST, SUBPATH, { csp: null });
    const { page, watcher, done } = await openPage(browser, 'deck-reveal', null, { viewport: { width: 1280, height: 800 } });
    const ids = JSON.parse(fs.readFileSync(path.join(ROOT, 'docs/decks/gimbal-lock.rotlab.json'), 'utf8')).steps.map((s) => s.id);
    const slide = () => page.evaluate(() => window.Reveal?.getIndices?.().h);
    const embedAt = async (i) => {
      await pollUntil(async () => ({ ok: (await slide()) === i, at: await slide() }), 10_000, `reveal.js at slide ${i + 1}`);
      const frame = await (await page.$(`section:nth-of-type(${i + 1}) iframe`)).contentFrame();
      await pollUntil(async () => ({ ok: /deck=/.test(frame?.url() || '') }), 10_000, `slide ${i + 1}'s embed loads`);
      await waitReady(frame, `slide ${i + 1}'s embed`);
      const d = await pollUntil(
        async () => {
          const dd = await dataset(frame);
          return { ok: dd.rotlabStep === ids[i], step: dd.rotlabStep };
        },
        10_000,
        `slide ${i + 1}'s embed at step ${ids[i]}`,
      );
      return { frame, d };
    };
    try {
      await page.goto(`${plain.url}web/deck-export-e2e.html`, { waitUntil: 'load' });
      await embedAt(0);
      // reveal.js's own key, pressed on the presentation.
      await page.keyboard.press('PageDown');
      const { frame } = await embedAt(1);
      // The embed takes focus (a click into it), then a clicker's PageDown.
      const box = await (await page.$('section:nth-of-type(2) iframe')).boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await pollUntil(async () => ({ ok: await frame.evaluate(() => document.hasFocus()) }), 5_000, 'the embed has focus');
      await page.keyboard.press('PageDown');
      await embedAt(2);
      // The next press reaches the presentation again (the export's page takes the focus back).
      await page.keyboard.press('PageUp');
      await embedAt(1);
      await page.screenshot({ path: path.join(ARTIFACTS, 'deck-reveal-export.png') });
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
      await plain.close();
      fs.rmSync(file, { force: true });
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
    // The Euler paths embed plays (play=1): on screen it draws every frame; scrolled far away it
    // must draw none at all (no slow polling), and coming back must wake it.
    const { page, watcher, done } = await openPage(browser, 'offscreen-frames', `${server.url}web/many-embeds.html`, {
      viewport: { width: 1000, height: 800 },
    });
    try {
      const el = await page.$('iframe[src*="part=paths"][src*="play=1"]');
      assert.ok(el, 'many-embeds.html has no playing Euler paths embed');
      await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      await pollUntil(async () => ({ ok: !!(await el.contentFrame())?.url().includes('index.html') }), READY_TIMEOUT_MS, 'the paths embed to load');
      const frame = await el.contentFrame();
      await waitReady(frame, 'the paths embed');
      const frames = async () => Number((await dataset(frame)).frames);
      const f0 = await frames();
      await pollUntil(async () => ({ ok: (await frames()) > f0 + 3, frames: await frames() }), 10_000, 'the paths embed to animate in view');

      await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
      await pollUntil(async () => ({ ok: (await dataset(frame)).offscreen === '1' }), 10_000, 'the paths embed to say offscreen');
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
      log(`offscreen: the paths embed drew ${f2 - f1} frames in 5 s out of sight ${drawnAt.join(', ')}`);
      assert.equal(f2 - f1, 0, `the paths embed drew ${f2 - f1} frames in 5 s while out of sight (${drawnAt.join(', ')})`);

      await el.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      const back = await pollUntil(
        async () => {
          const d = await dataset(frame);
          return { ok: d.offscreen === undefined && Number(d.frames) > f2 + 3, frames: Number(d.frames), offscreen: d.offscreen };
        },
        10_000,
        'the paths embed to animate again after scrolling back',
      );
      log(`offscreen: the paths embed drew ${back.frames - f2} frames soon after scrolling back`);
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

  test('30 embeds on WebGL2, scrolled through, then back over 12: a picture each time, at most 6 live, no context lost', async () => {
    await manyEmbeds(browser, 'webgl2');
  });

  // Fault: the embed's WebGL context is lost (WEBGL_lose_context on the app's own context, as a
  // GPU reset or the browser's eviction does). The embed must show its poster with a quiet
  // line, never a blank box, and come back live in the state it had.
  test('a lost WebGL context: the embed shows its poster, says so, and restarts as it was', async () => {
    const { page, watcher, done } = await openPage(browser, 'context-lost', `${server.url}web/embed-example.html`);
    try {
      const frame = await (await page.$('#scene')).contentFrame();
      const before = await waitReady(frame, 'embed-example iframe');
      // Its first poster is taken a moment after the first frame.
      await pollUntil(async () => ({ ok: (await dataset(frame)).rotlabPoster === 'kept' }), 15_000, 'a kept poster');
      await frame.evaluate(() => {
        const gl = document.getElementById('rotlab-canvas').getContext('webgl2');
        gl.getExtension('WEBGL_lose_context').loseContext();
      });
      const lost = await pollUntil(
        async () =>
          frame
            .evaluate(() => {
              const p = document.getElementById('rotlab-poster');
              const note = document.getElementById('rotlab-figure-note');
              return { ok: !!(p && !p.hidden && note?.textContent), note: note?.textContent, fault: document.body.dataset.rotlabFault };
            })
            .catch(() => ({ ok: false })),
        10_000,
        'the poster and a quiet line after the context was lost',
      );
      log(`context lost: the embed says "${lost.note}" (${lost.fault})`);
      const again = await pollUntil(
        async () => {
          const d = await dataset(frame).catch(() => null);
          return { ok: !!(d?.appReady && d.rotlabLive === '1' && !d.rotlabFault), d };
        },
        READY_TIMEOUT_MS,
        'the embed to restart',
      );
      assert.equal(again.d.rotlabState, before.rotlabState, 'the embed restarted in another state');
      const problems = watcher.problems.filter((p) => !/CONTEXT_LOST_WEBGL|context lost|Device was lost/i.test(p));
      assert.deepEqual(problems, [], `console problems:\n${problems.join('\n')}`);
    } finally {
      await done();
    }
  });

  // reveal.js posts slide:start / slide:stop to a slide's iframes (web/reveal-example.html,
  // twelve embeds): the slide shown goes live, the one left goes out of sight, the cap holds,
  // and going back finds the first slide's embed as it was.
  test('reveal.js deck: the slide shown is live, slides left are out of sight, back finds it as left', async () => {
    const { page, watcher, done } = await openPage(browser, 'reveal', `${server.url}web/reveal-example.html`, {
      viewport: { width: 1280, height: 800 },
    });
    try {
      const iframes = await page.$$('.reveal .slides iframe');
      assert.equal(iframes.length, 12, 'reveal-example.html should have 12 embeds');
      const frameOf = async (i) => {
        const f = await iframes[i].contentFrame();
        return f && f.url().includes('index.html') ? f : null;
      };
      const liveCount = () =>
        page.evaluate(() =>
          [...document.querySelectorAll('iframe')].filter((f) => {
            try {
              return f.contentDocument?.body?.dataset.rotlabLive === '1';
            } catch {
              return false;
            }
          }).length,
        );
      const states = [];
      let maxLive = 0;
      const SHOWN = 8;
      for (let i = 0; i < SHOWN; i++) {
        const d = (
          await pollUntil(
            async () => {
              const f = await frameOf(i);
              const ds = f ? await dataset(f).catch(() => null) : null;
              return { ok: !!(ds?.appReady && ds.rotlabLive === '1' && ds.offscreen === undefined), d: ds };
            },
            READY_TIMEOUT_MS,
            `slide ${i + 1}'s embed to be live and in sight`,
          )
        ).d;
        assert.equal(d.appPanic, undefined, `slide ${i + 1}: panicked: ${d.appPanic}`);
        states.push(d.rotlabState);
        if (i > 0) {
          const prev = await frameOf(i - 1);
          await pollUntil(
            async () => ({ ok: (await dataset(prev)).offscreen === '1' }),
            10_000,
            `slide ${i}'s embed to be out of sight once left (slide:stop)`,
          );
        }
        maxLive = Math.max(maxLive, await liveCount());
        assert.ok(maxLive <= 6, `${maxLive} embeds live at once on WebGL2 (cap 6)`);
        if (i === 3) await screenshot(page, 'reveal-slide-4.png');
        if (i < SHOWN - 1) await page.keyboard.press('ArrowRight');
      }
      // Home: back to the first slide; its embed (released by now) shows its kept poster and
      // comes back live in the state it had.
      await page.keyboard.press('Home');
      const first = await frameOf(0);
      const back = (
        await pollUntil(
          async () => {
            const ds = await dataset(first).catch(() => null);
            return { ok: !!(ds?.appReady && ds.rotlabLive === '1' && ds.offscreen === undefined), d: ds };
          },
          READY_TIMEOUT_MS,
          "the first slide's embed to be live again",
        )
      ).d;
      assert.equal(back.rotlabState, states[0], 'the first slide came back in another state');
      log(`reveal: ${SHOWN} slides shown, at most ${maxLive} live; back at slide 1 its embed showed ${back.rotlabPoster} first`);
      assert.deepEqual(watcher.problems, [], `console problems:\n${watcher.problems.join('\n')}`);
    } finally {
      await done();
    }
  });
});
