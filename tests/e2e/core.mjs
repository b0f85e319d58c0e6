// The core browser tests, the same for every engine and backend (firefox.test.mjs,
// webkit.test.mjs): what may differ between engines. Load and the first frame on the expected
// backend (and only that bundle downloaded), every scene of dist/scenes.json draws, a deep link
// opens its view, a rotation typed into a text field, an orbit drag and wheel zoom change the
// picture, PageDown steps and Back returns, a deck link plays (the browser inflates it), an
// embed's rotlab:set / rotlab:state round trip, and
// the "cannot draw" card. "Draws" is checked on pixels of a screenshot (common.mjs), as in
// e2e.test.mjs.
//
// coreSuite({ label, backend, why, open, pinch, touch, only, cannotDrawQuery }) declares one
// describe() of node:test; `open()` gives a tab from engines.mjs; `why` is the data-backend-why
// the loader must give; `pinch` adds a ctrl-wheel pinch to the wheel test, `touch` a two-finger
// touch pinch test (tab.pinch); `only` picks tests by a part of their name; `cannotDrawQuery` is
// how the "cannot draw" test takes WebGPU and WebGL2 away ('' where the browser offers neither).

import { after, before, describe, test as nodeTest } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { PNG } from 'pngjs';
import {
  ARTIFACTS,
  BUNDLES,
  DIST,
  READY_TIMEOUT_MS,
  VIEWPORT,
  assertNotBlank,
  bundleFilesServed,
  colourStats,
  countNear,
  diffFraction,
  framesQuiet,
  layoutView,
  parseState,
  pollUntil,
  sameRotation,
  saveText,
  settle,
  startServer,
  viewRects,
} from './common.mjs';
import { CONSOLE_HOOK } from './engines.mjs';
import { sceneNames } from './scenes.mjs';

// Loader faults forced before the page's own scripts (index.html?inject=NAME, common.mjs):
// neither WebGPU nor WebGL2, as in e2e.test.mjs's "loader messages".
const INJECT = {
  console: CONSOLE_HOOK, // engines.mjs: how WebKit's console is seen
  'no-gpu': `Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
const getContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
  return /^(webgl|webgl2|experimental-webgl|webgpu)$/.test(type) ? null : getContext.call(this, type, ...rest);
};
`,
};

const GIMBAL_LOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10';
const GIMBAL_UNLOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10';
const GIMBAL_FREE = 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20';
const WARNING_RGB = [0xcc, 0x79, 0xa7]; // palette::WARNING, the gimbal-lock highlight
// The default scene's state (slerp) and where its widgets are in a 1024×700 viewport (the egui
// layout is the same in every engine: shared/notes/platform.md): the q0 text field in the side
// panel, and the gimbal view on the right (a drag there turns the camera: "Drag in the gimbal
// view turns: camera").
const SLERP = 'scene=slerp&from=wxyz:0.5,0,0.866025,0&to=wxyz:0.34202,0.886937,0,0.310428&t=0.35&method=slerp&proj=stereo&seq=xyz';
// The boxes are the fallbacks: where the page says its layout (`data-rotlab-layout`, read by
// common.mjs's viewRects), the view and the panel come from there. The q0 field is a widget in
// the panel, which the layout does not locate.
const Q0_FIELD = { x: 178, ys: [364, 358, 370] };
const GIMBAL_VIEW_MEASURED = { x: 690, y: 40, width: 334, height: 380 };
const SIDE_PANEL_WIDTH_MEASURED = 340;
const TYPED = 'axis-angle:0,0,1,90';

// Median of numbers (the reports print it per engine and backend).
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
}

const signals = (tab) =>
  tab.evaluate(() => {
    const status = document.getElementById('rotlab-status');
    const mark = performance.getEntriesByName('rotlab:first-frame', 'mark')[0];
    return {
      ...document.body.dataset,
      url: location.href,
      hash: location.hash,
      historyLength: history.length,
      firstFrame: mark ? mark.startTime : null,
      statusHidden: !status || status.hidden || getComputedStyle(status).display === 'none',
      statusText: status ? status.innerText : null,
      posterGone: !document.getElementById('rotlab-poster') || document.getElementById('rotlab-poster').hidden,
    };
  });

// `engineFault`: a page error that is the engine's, not the app's (a pattern). A test whose page
// reports it runs once more on a fresh load, and the report counts it; any other failure, or the
// fault twice, fails the test.
export function coreSuite({ label, backend, why, open, pinch = false, touch = false, only = null, cannotDrawQuery = '?inject=no-gpu', engineFault = null }) {
  describe(`${label}: core set${backend ? ` on ${backend}` : ''}${only ? ` (${only.join(', ')})` : ''}`, () => {
    let server;
    let tab;
    let box;
    let started = false;
    const report = { label, backend };
    let t0 = Date.now();
    const log = (...args) => console.log(`[${label}]`, ...args);
    report.tests = 0;
    report.passed = 0;
    // `only`: the tests (by a part of their name) this run declares; all by default.
    const test = (name, fn) =>
      (!only || only.some((part) => name.includes(part))) &&
      nodeTest(name, async () => {
        report.tests++;
        try {
          await fn();
        } catch (err) {
          const fault = engineFault && (await faultSeen());
          if (!fault) throw err;
          log(`${name}: the page said "${fault}" (${engineFault.why}); this test runs once more on a fresh load`);
          (report.engineFaults ??= []).push({ test: name, fault, failure: String(err.message).split('\n')[0] });
          // What the crashed document said is that fault's, not the retry's.
          tab.problems.length = 0;
          await load();
          await fn();
        }
        report.passed++;
      });
    async function faultSeen() {
      await tab.collect().catch(() => {});
      return tab.problems.find((p) => engineFault.pattern.test(p));
    }

    before(async () => {
      t0 = Date.now();
      const missing = ['index.html', 'web/loader.js', 'web/embed-example.html', 'scenes.json', ...Object.values(BUNDLES).flatMap((b) => [b.js, b.wasm])].filter(
        (f) => !fs.existsSync(path.join(DIST, f)),
      );
      if (missing.length) throw new Error(`${DIST} lacks ${missing.join(', ')}: build it with \`bash web/build.sh\` (or set ROTLAB_DIST)`);
      fs.mkdirSync(ARTIFACTS, { recursive: true });
      server = await startServer(DIST, '/course/week-3/rotlab/', { inject: INJECT });
      const t = Date.now();
      tab = await open();
      report.version = tab.version;
      report.launchMs = Date.now() - t;
      log(`${tab.version}${tab.headed ? ' (headed, Xvfb)' : ' (headless)'} launched in ${report.launchMs} ms`);
    });

    after(async () => {
      if (tab) {
        await tab.collect().catch(() => {});
        saveText(`${label}-console.txt`, `${tab.lines.join('\n')}\n`);
        await tab.close();
      }
      if (server) await server.close();
      report.wallMs = Date.now() - t0;
      saveText(`${label}-report.json`, `${JSON.stringify(report, null, 2)}\n`);
      log(
        `summary: ${report.version}, backend ${report.backendTaken ?? '(none)'}, first frame ${report.firstFrameMs ?? '?'} ms, ` +
          `${report.passed}/${report.tests} tests passed${report.engineFaults ? ` (${report.engineFaults.length} after an engine fault, run again)` : ''}, ${(report.wallMs / 1000).toFixed(0)} s`,
      );
    });

    async function shot(name) {
      const buf = await tab.screenshot();
      if (name) fs.writeFileSync(path.join(ARTIFACTS, `${label}-${name}.png`), buf);
      return PNG.sync.read(buf);
    }

    // Loads index.html#state as a new document and waits for the app (or a loader error).
    async function load(state = '', query = '') {
      await tab.goto('about:blank');
      await tab.goto(`${server.url}index.html${query}${state ? `#${state}` : ''}`);
      try {
        await pollUntil(
          async () => {
            const d = await signals(tab);
            return { ok: !!(d.appReady && d.rotlabState && d.posterGone) || d.appPanic !== undefined || !!d.appError, ...d };
          },
          READY_TIMEOUT_MS,
          `${label}: the app to start`,
        );
      } catch (err) {
        await tab.collect().catch(() => {});
        await shot('no-start').catch(() => {});
        const served = server.served.slice(-8).map((r) => `${r.status} ${r.path}`);
        throw new Error(`${err.message}\nserved last: ${served.join(', ')}\npage said:\n${tab.lines.slice(-20).join('\n')}`);
      }
      return signals(tab);
    }

    // Sets location.hash (no reload) and waits until the state says `done(state map)`.
    async function setHash(state, done, what) {
      await tab.evaluate((s) => {
        location.hash = s;
      }, state);
      const seen = await pollUntil(async () => {
        const d = await signals(tab);
        return { ok: done(parseState(d.rotlabState ?? '')), state: d.rotlabState };
      }, 15_000, what);
      await settle(tab, 400);
      return seen.state;
    }

    const stateNow = async () => (await signals(tab)).rotlabState;

    // Waits until the state differs from `from` (by `key` if given), or times out and says so.
    async function changed(from, what, key) {
      const seen = await pollUntil(async () => {
        const s = await stateNow();
        const ok = key ? parseState(s).get(key) !== parseState(from).get(key) : s !== from;
        return { ok, state: s };
      }, 10_000, what);
      await settle(tab, 400);
      return seen.state;
    }

    async function noProblems(what) {
      await tab.collect();
      assert.deepEqual(tab.problems, [], `${what}: the page reported problems:\n${tab.problems.join('\n')}`);
    }

    test(`loads on ${backend} (only that bundle) and draws the first frame`, async () => {
      const from = server.served.length;
      const sig = await load();
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `loader reported ${sig.appError}: ${sig.statusText}`);
      report.backendTaken = sig.appReady;
      report.backendWhy = sig.backendWhy;
      assert.equal(sig.appReady, backend, `expected ${backend}, the app took ${sig.appReady} (${sig.backendWhy}; note: ${sig.backendNote})`);
      assert.equal(sig.backendWhy, why, `data-backend-why ${sig.backendWhy}, expected ${why}`);
      const pair = backend === 'webgpu' ? [BUNDLES.webgpu.js, BUNDLES.webgpu.wasm] : [BUNDLES.webgl2.js, BUNDLES.webgl2.wasm];
      assert.deepEqual(bundleFilesServed(server, from), pair.sort(), 'the bundle files downloaded');
      assert.equal(typeof sig.firstFrame, 'number', 'no performance mark rotlab:first-frame');
      report.firstFrameMs = Math.round(sig.firstFrame);
      log(`took ${sig.appReady} (${sig.backendWhy}); first frame ${report.firstFrameMs} ms after navigation start`);
      await pollUntil(async () => ({ ok: (await signals(tab)).statusHidden }), 15_000, 'the loading card to go');
      box = await tab.evaluate(() => {
        const r = document.getElementById('rotlab-canvas').getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height };
      });
      assert.ok(box.width >= VIEWPORT.width * 0.98 && box.height >= VIEWPORT.height * 0.9, `canvas does not fill the page: ${JSON.stringify(box)}`);
      await settle(tab, 600);
      const png = await shot('first-frame');
      const stats = assertNotBlank(png, box, 'first frame');
      log(`first frame: ${stats.distinct} colours, dominant ${(100 * stats.dominantFraction).toFixed(1)} %`);
      started = true;
      await noProblems('first load');
    });

    test('every scene of dist/scenes.json draws, each its own picture', async () => {
      assert.ok(started, 'the app did not start');
      const names = sceneNames(DIST);
      let previous = null;
      const lines = [];
      for (const name of names) {
        await setHash(`scene=${name}`, (s) => s.get('scene') === name, `scene=${name}`);
        const png = await shot(`scene-${name}`);
        const stats = assertNotBlank(png, box, `scene ${name}`);
        // Compared in the view (right of the side panel), so that a new panel alone does not count.
        const layout = await viewRects(tab);
        const panelWidth = layout?.panel ? layout.panel.x + layout.panel.width - box.x : SIDE_PANEL_WIDTH_MEASURED;
        const view = { x: box.x + panelWidth, y: box.y + 30, width: box.width - panelWidth, height: box.height * 0.75 };
        const inView = colourStats(png, view).distinct; // mostly background: no dominance check
        assert.ok(inView >= 32, `scene ${name}: only ${inView} colours in the view: nothing drawn?`);
        const diff = previous ? diffFraction(previous.png, png, view) : 1;
        lines.push(`${name}: ${stats.distinct} colours, ${(100 * diff).toFixed(1)} % of the view differs from ${previous?.name ?? '-'}`);
        assert.ok(diff > 0.01, `scene ${name} looks like ${previous?.name} (${(100 * diff).toFixed(2)} % of pixels differ)`);
        previous = { name, png };
      }
      report.scenes = names.length;
      log(`scenes:\n  ${lines.join('\n  ')}`);
      await noProblems('scenes');
    });

    test('a deep link opens its view: the locked gimbal in the warning colour', async () => {
      assert.ok(started, 'the app did not start');
      const sig = await load(GIMBAL_LOCKED);
      assert.equal(sig.appReady, backend);
      const state = parseState(sig.rotlabState);
      assert.equal(state.get('scene'), 'gimbal', sig.rotlabState);
      assert.ok(sameRotation(state.get('rot'), parseState(GIMBAL_LOCKED).get('rot')), `rot of ${sig.rotlabState}`);
      await settle(tab, 600);
      const locked = await shot('deep-link-locked');
      assertNotBlank(locked, box, 'locked gimbal');
      await setHash(GIMBAL_UNLOCKED, (s) => sameRotation(s.get('rot') ?? '', parseState(GIMBAL_UNLOCKED).get('rot')), 'the unlocked gimbal');
      const unlocked = await shot('deep-link-unlocked');
      const nLocked = countNear(locked, box, WARNING_RGB, 24);
      const nUnlocked = countNear(unlocked, box, WARNING_RGB, 24);
      log(`warning-coloured pixels: locked ${nLocked}, unlocked ${nUnlocked}`);
      assert.ok(nLocked > 300 && nLocked > 5 * nUnlocked, `locked ${nLocked} vs unlocked ${nUnlocked} warning-coloured pixels`);
      await noProblems('deep link');
    });

    test('typing a rotation into the q0 field sets it', async () => {
      assert.ok(started, 'the app did not start');
      await setHash(SLERP, (s) => s.get('scene') === 'slerp' && s.get('t') === '0.35', 'the slerp scene');
      const before = await shot();
      let typedAt = null;
      let state = await stateNow();
      for (const y of Q0_FIELD.ys) {
        await tab.click(Q0_FIELD.x, y);
        await settle(tab, 200);
        await tab.selectAll();
        await tab.type(TYPED);
        await tab.press('Enter');
        const seen = await pollUntil(async () => {
          const s = await stateNow();
          return { ok: sameRotation(parseState(s).get('from') ?? '', TYPED), state: s };
        }, 4_000, 'from = the typed rotation').catch(() => null);
        if (seen) {
          typedAt = y;
          state = seen.state;
          break;
        }
        await tab.press('Escape');
      }
      assert.ok(typedAt !== null, `typing "${TYPED}" into the q0 field (x ${Q0_FIELD.x}, y ${Q0_FIELD.ys}) did not set from=; state ${await stateNow()}`);
      await tab.press('Escape');
      await settle(tab, 400);
      const after = await shot('typed');
      const diff = diffFraction(before, after, box);
      log(`typed "${TYPED}" at y=${typedAt}: ${state}; ${(100 * diff).toFixed(2)} % of pixels changed`);
      assert.ok(diff > 0.005, `the picture did not change after typing (${(100 * diff).toFixed(3)} %)`);
      await noProblems('typing');
    });

    test('a drag in the gimbal view turns the camera (cam=) and the picture', async () => {
      assert.ok(started, 'the app did not start');
      await setHash(SLERP, (s) => s.get('scene') === 'slerp' && !s.has('cam'), 'the slerp scene, default camera');
      const GIMBAL_VIEW = await layoutView(tab, GIMBAL_VIEW_MEASURED);
      const s0 = await stateNow();
      const before = await shot();
      const cx = GIMBAL_VIEW.x + GIMBAL_VIEW.width / 2;
      const cy = GIMBAL_VIEW.y + GIMBAL_VIEW.height - 40; // below the gimbal, on the view's background
      await tab.drag(cx, cy, cx + 90, cy - 30);
      const s1 = await changed(s0, 'cam= after the drag', 'cam');
      const after = await shot('drag');
      const diff = diffFraction(before, after, GIMBAL_VIEW);
      log(`drag: cam=${parseState(s1).get('cam')}; ${(100 * diff).toFixed(2)} % of the view changed`);
      assert.ok(diff > 0.01, `the gimbal view did not change after the drag (${(100 * diff).toFixed(3)} %)`);
      await noProblems('drag');
    });

    // Zoom animates: the state is read once the app has stopped drawing (no frame for 400 ms)
    // and has not changed since the last such read.
    async function zoomSettled(what) {
      let last = null;
      const seen = await pollUntil(async () => {
        await framesQuiet(tab, 400, 5_000);
        const z = parseState(await stateNow()).get('zoom') ?? '1';
        const ok = z === last;
        last = z;
        return { ok, zoom: z };
      }, 15_000, what);
      await settle(tab, 300);
      return seen.zoom;
    }
    const gimbalZoom = (z) => Number(z.split(',').pop());

    test(`wheel zooms the view (zoom=)${pinch ? '; a ctrl-wheel (pinch) reaches the page and zooms' : ''}`, async () => {
      assert.ok(started, 'the app did not start');
      await setHash(SLERP, (s) => s.get('scene') === 'slerp' && !s.has('zoom') && !s.has('cam'), 'the slerp scene, no zoom');
      const GIMBAL_VIEW = await layoutView(tab, GIMBAL_VIEW_MEASURED);
      await tab.evaluate(() => {
        window.__wheels = [];
        addEventListener('wheel', (e) => window.__wheels.push({ dy: e.deltaY, mode: e.deltaMode, ctrl: e.ctrlKey }), { capture: true });
      });
      const before = await shot();
      const cx = GIMBAL_VIEW.x + GIMBAL_VIEW.width / 2;
      const cy = GIMBAL_VIEW.y + GIMBAL_VIEW.height / 2;
      let zoom = '1';
      for (let i = 0; i < 6 && gimbalZoom(zoom) < 1.3; i++) {
        await tab.wheel(cx, cy, -300);
        zoom = await zoomSettled('the zoom to settle after the wheel');
      }
      const wheels = await tab.evaluate(() => window.__wheels.splice(0));
      const after = await shot('wheel');
      const diff = diffFraction(before, after, GIMBAL_VIEW);
      report.wheel = { zoom, events: wheels.length, first: wheels[0] };
      if (tab.wheelNote) log(`wheel: ${tab.wheelNote}`);
      log(`wheel: ${wheels.length} wheel events (first ${JSON.stringify(wheels[0])}), zoom=${zoom}; ${(100 * diff).toFixed(2)} % of the view changed`);
      assert.ok(gimbalZoom(zoom) >= 1.3, `wheel up over the gimbal view: zoom=${zoom}, expected the gimbal view's zoom >= 1.3`);
      assert.ok(diff > 0.01, `the view did not change after the wheel (${(100 * diff).toFixed(3)} %)`);
      if (pinch) {
        // A trackpad pinch reaches a page as wheel events with ctrlKey (egui: zoom_delta); no
        // touch here, see the README's Browsers table.
        await tab.wheel(cx, cy, 300, { ctrl: true });
        const pinched = await zoomSettled('the zoom to settle after the pinch');
        const ctrlWheels = (await tab.evaluate(() => window.__wheels.splice(0))).filter((w) => w.ctrl);
        report.pinch = { zoom: pinched, ctrlWheelEvents: ctrlWheels.length };
        log(`ctrl-wheel pinch: ${ctrlWheels.length} ctrl wheel events, zoom ${zoom} -> ${pinched}`);
        assert.ok(ctrlWheels.length > 0, 'no wheel event with ctrlKey reached the page');
        assert.ok(gimbalZoom(pinched) < gimbalZoom(zoom), `a pinch out did not zoom out: ${zoom} -> ${pinched}`);
      }
      await noProblems('wheel');
    });

    if (touch) test('a two-finger touch pinch zooms the view', async () => {
      assert.ok(started, 'the app did not start');
      assert.ok(tab.pinch, `${tab.engine}: no touch pinch in this adapter`);
      await setHash(SLERP, (s) => s.get('scene') === 'slerp' && !s.has('zoom') && !s.has('cam'), 'the slerp scene, no zoom');
      const GIMBAL_VIEW = await layoutView(tab, GIMBAL_VIEW_MEASURED);
      await tab.evaluate(() => {
        window.__touches = 0;
        addEventListener('touchmove', (e) => (window.__touches = Math.max(window.__touches, e.touches.length)), { capture: true });
      });
      await tab.pinch(GIMBAL_VIEW.x + GIMBAL_VIEW.width / 2, GIMBAL_VIEW.y + GIMBAL_VIEW.height / 2, 80, 60);
      const zoom = await zoomSettled('the zoom to settle after the pinch');
      const fingers = await tab.evaluate(() => window.__touches);
      log(`touch pinch: ${fingers} fingers seen by the page, zoom=${zoom}`);
      assert.equal(fingers, 2, 'the page did not see two touches at once');
      assert.ok(gimbalZoom(zoom) > 1.05, `spreading two fingers did not zoom in: zoom=${zoom}`);
      await noProblems('touch pinch');
    });

    test('PageDown walks a step (a history entry) and Back returns', async () => {
      assert.ok(started, 'the app did not start');
      await setHash(GIMBAL_FREE, (s) => s.get('scene') === 'gimbal' && s.get('rot') === 'euler:xyz:30,40,20', 'the free gimbal');
      await tab.press('Escape'); // no widget keeps the keys
      await settle(tab, 200);
      const s0 = await stateNow();
      const len0 = (await signals(tab)).historyLength;
      await tab.press('PageDown');
      const s1 = await changed(s0, 'a step after PageDown');
      const len1 = (await signals(tab)).historyLength;
      assert.equal(len1, len0 + 1, 'the step is not a new history entry');
      await tab.evaluate(() => history.back());
      const back = await pollUntil(async () => {
        const d = await signals(tab);
        return { ok: d.rotlabState === s0 && d.hash === `#${s0}`, state: d.rotlabState, hash: d.hash };
      }, 10_000, 'Back to the state before the step');
      log(`PageDown: ${s0} -> ${s1}; Back: ${back.state}`);
      await noProblems('PageDown and Back');
    });

    // The page's deck reader is the browser's own (DecompressionStream('deflate-raw'),
    // JSON.parse): a link made from the spec alone plays, PageDown moves on, PageUp comes back.
    test('a deck link plays: the browser reads it, PageDown and PageUp walk its steps', async () => {
      assert.ok(started, 'the app did not start');
      const deck = {
        rotlab_deck: 1,
        title: 'Two views',
        steps: [
          { id: 'rings', state: GIMBAL_FREE, caption: 'Three rings.' },
          { id: 'slerp', state: 'scene=slerp' },
        ],
      };
      const value = `1.${zlib.deflateRawSync(Buffer.from(JSON.stringify(deck))).toString('base64url')}`;
      const atStep = (id, scene, what) =>
        pollUntil(async () => {
          const d = await signals(tab);
          return { ok: d.rotlabStep === id && parseState(d.rotlabState ?? '').get('scene') === scene, step: d.rotlabStep, state: d.rotlabState, hash: d.hash };
        }, 15_000, what);
      await tab.evaluate((v) => {
        location.hash = `deck=${v}&step=rings`;
      }, value);
      const first = await atStep('rings', 'gimbal', 'the deck at its first step');
      assert.equal(parseState(first.hash.slice(1)).get('deck'), value, `the address bar carries the deck: ${first.hash}`);
      await tab.press('Escape');
      await tab.press('PageDown');
      await atStep('slerp', 'slerp', 'PageDown to the second step');
      await tab.press('PageUp');
      const back = await atStep('rings', 'gimbal', 'PageUp to the first step');
      log(`deck link (${value.length} characters): rings -> slerp -> ${back.state}`);
      await noProblems('a deck link');
    });

    test('an embed answers rotlab:set with rotlab:state, and its parent page sees it', async () => {
      assert.ok(started, 'the app did not start');
      await tab.goto('about:blank');
      await tab.goto(`${server.url}web/embed-example.html`);
      const frameReady = () =>
        tab.evaluate(() => {
          const f = document.getElementById('scene');
          const d = f?.contentDocument?.body?.dataset;
          const r = f?.getBoundingClientRect();
          return { ok: !!(d && d.appReady && d.rotlabState), ready: d?.appReady, state: d?.rotlabState, reported: document.body.dataset.reported, box: r && { x: r.x, y: r.y, width: r.width, height: r.height } };
        });
      const first = await pollUntil(frameReady, READY_TIMEOUT_MS, 'the embed to start');
      assert.equal(first.ready, backend, `the embed took ${first.ready}`);
      await pollUntil(async () => {
        const f = await frameReady();
        return { ...f, ok: f.reported === f.state };
      }, 10_000, 'the parent to hear the first rotlab:state');
      await settle(tab, 600);
      const before = await shot();
      const target = 'scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20&embed=1';
      await tab.evaluate((state) => {
        window.__heard = [];
        const frame = document.getElementById('scene');
        addEventListener('message', (e) => {
          if (e.source === frame.contentWindow) window.__heard.push(e.data);
        });
        frame.contentWindow.postMessage({ type: 'rotlab:set', state }, '*');
      }, target);
      const heard = await pollUntil(async () => {
        const h = await tab.evaluate(() => ({ heard: window.__heard, reported: document.body.dataset.reported }));
        const last = h.heard[h.heard.length - 1];
        const rot = last && parseState(last.state).get('rot');
        return { ok: !!(last && last.type === 'rotlab:state' && rot === 'euler:xyz:30,90,20' && h.reported === last.state), ...h };
      }, 10_000, 'rotlab:state with the state that was set');
      const f = await frameReady();
      assert.equal(f.state, heard.reported, 'the embed and its parent disagree on the state');
      await settle(tab, 600);
      const after = await shot('embed');
      const diff = diffFraction(before, after, f.box);
      assertNotBlank(after, f.box, 'the embed');
      log(`embed: rotlab:set -> ${heard.heard.length} rotlab:state message(s), last ${heard.reported}; ${(100 * diff).toFixed(2)} % of the embed changed`);
      assert.ok(diff > 0.005, `the embed's picture did not change (${(100 * diff).toFixed(3)} %)`);
    });

    test(`cannot draw (${cannotDrawQuery ? 'WebGPU and WebGL2 taken away' : 'as this browser is'}): the card says so, nothing downloaded`, async () => {
      const from = server.served.length;
      const sig = await load('', cannotDrawQuery);
      await tab.collect();
      assert.equal(sig.appReady, undefined, `the app started although nothing can draw: ${JSON.stringify(sig)}`);
      assert.equal(sig.appError, 'no-gpu', `loader error: ${JSON.stringify(sig)}`);
      assert.equal(sig.statusHidden, false, 'the card is hidden');
      assert.match(sig.statusText ?? '', /WebGPU or WebGL2/);
      const png = await shot('cannot-draw');
      const stats = colourStats(png, { x: 0, y: 0, width: png.width, height: png.height });
      assert.ok(stats.distinct > 8, 'the card is not drawn (a blank page)');
      assert.ok(!server.served.slice(from).some((r) => r.path.endsWith('.wasm')), 'a wasm was downloaded although nothing can draw it');
      log(`cannot draw: "${sig.statusText.replace(/\s+/g, ' ').slice(0, 120)}"`);
      // Only uncaught errors count here: the loader may log why it gave up.
      const uncaught = tab.problems.filter((p) => p.startsWith('uncaught') || p.startsWith('console.pageerror'));
      assert.deepEqual(uncaught, [], 'uncaught errors');
      tab.problems.length = 0;
    });
  });
}

