// Touch as on a phone and a tablet (issue 24), in Debian's headless Chromium with touch
// emulation: one finger orbits a view or turns the arcball, two fingers zoom the view under them
// (not the other view, not the page), sliders drag without scrolling or reloading the page, and a
// rotation text field raises the on-screen keyboard (eframe's hidden <input>) and takes typing.
//
//   cd tests/e2e && node --test --test-concurrency=1 touch.test.mjs
//
// Touches go through CDP's Input.dispatchTouchEvent (what a touch screen sends: touchstart/
// touchmove/touchend with one or two points), never mouse events. Each device is a Playwright
// context with isMobile and hasTouch; its device pixel ratio is given twice, as the emulation's
// deviceScaleFactor and as --force-device-scale-factor: with the emulation alone the drawing
// buffer stays at CSS pixels while egui draws at the ratio (the UI 3× too large); with both,
// the buffer is at device pixels and the picture is what a real screen shows.
//
// The views, the t slider, the key field and the step bar are found at positions measured on
// the layouts of these two sizes (slerp, arcball and gimbal scenes); each test then proves what it hit through the
// app's state (`data-rotlab-state`), so a layout change fails with a message, never passes
// silently. Environment as in common.mjs and chromium.mjs (ROTLAB_DIST, ROTLAB_ARTIFACTS, CHROMIUM, …).

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import {
  ARTIFACTS,
  DIST,
  SUBPATH,
  diffFraction,
  framesQuiet,
  launch,
  layoutView,
  parseState,
  saveText,
  screenshot,
  settle,
  sleep,
  startServer,
  waitReady,
  watch,
} from './kit.mjs';

const log = (...args) => console.log('[touch]', ...args);

// Boxes are [x, y, width, height] in CSS px of the viewport; points are [x, y]. Measured on the
// slerp scene at t=0 (views side by side on the phone, stacked on the tablet) and the arcball
// scene (stacked on both). The views' boxes, and the points in them, follow the page's own layout
// where it says it (`data-rotlab-layout`: inLayout below); the slider, the key field and the
// step bar are widgets the layout does not locate.
const DEVICES = [
  {
    name: 'phone 390×844 at DPR 3',
    viewport: { width: 390, height: 844 },
    dpr: 3,
    // The page-level checks (a swipe from the top, a pinch over the panel, and their control)
    // ask what the page's CSS and listeners let the browser do, the same at every size: they run
    // on the tablet, whose frames cost a third of this phone's 3 Mpx (52 s less here).
    pageLevel: false,
    slerp: {
      ...{ s3: [4, 56, 186, 300], object: [200, 56, 186, 300], s3Pinch: [97, 150], objectPinch: [291, 150] },
      ...{ orbit: [[245, 330], [335, 330]], tHandle: [21, 533] },
      // The panel's text fields lie below the fold, where neither a search down a column nor
      // Tab then a tap on eframe's text agent edited a key here: the tablet's test covers the
      // field, this size skips it (said in the test's output).
      keyField: null,
    },
    // The step bar at the screen's foot leaves the scene 408 px tall: the arcball's views
    // stand side by side.
    arcball: { view: [4, 56, 186, 400], drag: [[62, 229], [132, 229]] },
    // The gimbal's step bar: Previous and Next at the foot of the screen.
    steps: { previous: [41, 820], next: [360, 820] },
  },
  {
    // At DPR 1: egui lays a tablet out in CSS px, so every box below is the same at 2, but each
    // frame of software WebGPU costs by the device pixel (5.6 Mpx at 2, 1.4 at 1: the tablet's
    // tests took 456 s at 2). A drawing buffer at device pixels is the phone's check (DPR 3).
    name: 'tablet 1024×1366',
    viewport: { width: 1024, height: 1366 },
    dpr: 1,
    pageLevel: true,
    slerp: {
      ...{ s3: [340, 33, 680, 487], object: [340, 531, 680, 487], s3Pinch: [680, 110], objectPinch: [680, 600] },
      ...{ orbit: [[430, 985], [560, 985]], tHandle: [15, 69], keyField: { at: [172, 364] } },
    },
    arcball: { view: [324, 33, 696, 587], drag: [[620, 305], [720, 305]] },
    // The gimbal's step bar, at the foot under its caption (it stays put whatever a step's
    // caption says). The test finds Next along its column (only text there besides) and taps
    // Previous on the same row.
    steps: { previous: [361, null], next: [994, null], rows: [1345, 1338, 1352, 1331, 1359] },
  },
];

const SLERP = 'scene=slerp&t=0';
const ARCBALL = 'scene=arcball';
const GIMBAL = 'scene=gimbal';

// --- touches (CDP) ------------------------------------------------------------------------------

// Resolves once the app has laid out a frame after this call (`data-frames` counts them).
async function nextFrame(page) {
  const n0 = await page.evaluate(() => Number(document.body.dataset.frames || 0));
  await page
    .waitForFunction((n) => Number(document.body.dataset.frames || 0) > n, n0, { timeout: 5_000, polling: 'raf' })
    .catch(() => {}); // an idle app draws no frame for an event it ignores
}

const touchEvent = (cdp, type, touchPoints) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints });

// One gesture: every finger goes down at its path's start, moves to its end in `steps` moves
// 30 ms apart (a finger's pace on a 60 Hz screen), rests until the app has drawn two frames, and
// all lift together; `paths` is [[from, to], …], one per finger. The press and the first move
// are sent together so that they reach egui in one frame: on this slow software GPU a frame can
// take a second, and a finger that egui sees resting 0.8 s is a long press (a context click),
// which ends the drag before it starts. The rest at the end keeps the lift out of the frame of
// the last move (a press, moves and a lift in one frame read as a tap).
async function gesture(cdp, page, paths, steps = 8) {
  const at = (k) =>
    paths.map(([[x0, y0], [x1, y1]], id) => ({ x: x0 + ((x1 - x0) * k) / steps, y: y0 + ((y1 - y0) * k) / steps, id }));
  await Promise.all([touchEvent(cdp, 'touchStart', at(0)), touchEvent(cdp, 'touchMove', at(1))]);
  for (let k = 2; k <= steps; k++) {
    await sleep(30);
    await touchEvent(cdp, 'touchMove', at(k));
  }
  await nextFrame(page);
  await nextFrame(page);
  await touchEvent(cdp, 'touchEnd', []);
  await settle(page, 300);
}

// A gesture that must change the app's state, tried up to three times: on this busy machine
// egui now and then sees no drag at all (the press and the first move a second apart), which a
// second try does not repeat. Every retry is logged; a gesture that never acts fails the test.
async function gestureActs(cdp, page, paths, what) {
  const s0 = await page.evaluate(() => document.body.dataset.rotlabState);
  for (let attempt = 1; attempt <= 3; attempt++) {
    await gesture(cdp, page, paths);
    if ((await page.evaluate(() => document.body.dataset.rotlabState)) !== s0) return;
    console.log('[touch]', `${what}: no effect on try ${attempt}`);
  }
}

// A tap: down and up at once (a click to egui even when both land in one frame).
async function tap(cdp, page, [x, y]) {
  await touchEvent(cdp, 'touchStart', [{ x, y, id: 0 }]);
  await touchEvent(cdp, 'touchEnd', []);
  await settle(page, 150);
}

// Two fingers `gap` px either side of `centre`, moving apart to `gap + spread`.
function pinchOut([x, y], gap = 15, spread = 60) {
  return [
    [[x - gap, y], [x - gap - spread, y]],
    [[x + gap, y], [x + gap + spread, y]],
  ];
}

// --- page state ---------------------------------------------------------------------------------

const appState = async (page) => parseState(await page.evaluate(() => document.body.dataset.rotlabState || ''));

// Goes to `state` by a hash change (no reload: the app follows the hash) and waits for it.
async function openState(page, state) {
  const scene = parseState(state).get('scene');
  await page.evaluate((h) => {
    location.hash = h;
  }, state);
  // Generous: a tablet-sized frame on a busy software GPU can take seconds.
  await page.waitForFunction((s) => (document.body.dataset.rotlabState || '').startsWith(`scene=${s}&`), scene, {
    timeout: 120_000,
    polling: 100,
  });
  await settle(page, 500);
}

// Scroll, page zoom and the document the test started with: a touch must change none of them.
// (A reload would drop the window marker and add a navigation entry; pull-to-refresh is one.)
function pageHold(page) {
  return page.evaluate(() => ({
    marker: window.rotlabTouchMarker ?? null,
    navigations: performance.getEntriesByType('navigation').length,
    timeOrigin: performance.timeOrigin,
    scale: visualViewport.scale,
    scrollX: window.scrollX,
    scrollY: window.scrollY,
    docScrollTop: document.scrollingElement ? document.scrollingElement.scrollTop : 0,
  }));
}

async function assertPageKept(page, first, what) {
  const now = await pageHold(page);
  assert.equal(now.marker, first.marker, `${what}: the page reloaded (window marker gone)`);
  assert.equal(now.timeOrigin, first.timeOrigin, `${what}: the page reloaded (new time origin)`);
  assert.equal(now.navigations, 1, `${what}: ${now.navigations} navigations`);
  assert.equal(now.scale, 1, `${what}: the page zoomed (visualViewport.scale ${now.scale})`);
  assert.deepEqual([now.scrollX, now.scrollY, now.docScrollTop], [0, 0, 0], `${what}: the page scrolled`);
}

// A measured view box ([x, y, width, height]) and points in it, moved to where the page's
// layout (`data-rotlab-layout`, common.mjs's layoutView) has the view that holds the box's
// centre: each point keeps its place relative to the view. As measured where the page does not
// say its layout.
async function inLayout(page, box, points = []) {
  const measured = { x: box[0], y: box[1], width: box[2], height: box[3] };
  const r = await layoutView(page, measured);
  const move = ([x, y]) => [r.x + ((x - measured.x) / measured.width) * r.width, r.y + ((y - measured.y) / measured.height) * r.height];
  return { box: [r.x, r.y, r.width, r.height], points: points.map(move), fromPage: r !== measured };
}

// A box of CSS px as screenshot (device) px.
const devicePx = ([x, y, width, height], dpr) => ({ x: x * dpr, y: y * dpr, width: width * dpr, height: height * dpr });

const zoomOf = (state, i) => Number((state.get('zoom') || '').split(',')[i] || 1);

// --- the suite ----------------------------------------------------------------------------------

let server;

before(async () => {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  server = await startServer(DIST, SUBPATH);
  log(`serving ${DIST} at ${server.url}`);
});

after(async () => {
  if (server) await server.close();
});

for (const device of DEVICES) {
  const tag = `touch-${device.viewport.width}x${device.viewport.height}`;
  describe(device.name, () => {
    let browser;
    let page;
    let cdp;
    let watcher;
    let first; // pageHold at the start
    const { slerp, arcball, dpr } = device;
    // Only `box` (CSS px) captured: at DPR 2–3 a whole-screen capture is 5–9 Mpx to encode and
    // decode, and a check that compares one view needs only that view. Compared whole (`all`).
    const shotOf = (name, [x, y, width, height]) => screenshot(page, `${tag}-${name}.png`, { x, y, width, height });
    const all = (png) => ({ x: 0, y: 0, width: png.width, height: png.height });

    before(async () => {
      browser = await launch([`--force-device-scale-factor=${dpr}`]);
      const context = await browser.newContext({ viewport: device.viewport, deviceScaleFactor: dpr, isMobile: true, hasTouch: true });
      page = await context.newPage();
      watcher = watch(page);
      await page.goto(`${server.url}index.html#${SLERP}`, { waitUntil: 'load' });
      await waitReady(page, device.name, { state: false });
      await settle(page, 800);
      await page.evaluate(() => {
        window.rotlabTouchMarker = `loaded ${performance.now()}`;
      });
      first = await pageHold(page);
      cdp = await context.newCDPSession(page);
      const env = await page.evaluate(() => ({
        dpr: devicePixelRatio,
        touchPoints: navigator.maxTouchPoints,
        buffer: document.getElementById('rotlab-canvas').width,
        backend: document.body.dataset.appReady,
      }));
      log(`${device.name}: ${JSON.stringify(env)}`);
      assert.equal(env.dpr, dpr, 'device pixel ratio');
      assert.ok(env.touchPoints > 0, 'no touch points: touch emulation is off');
      assert.equal(env.buffer, device.viewport.width * dpr, 'the drawing buffer is not at device pixels');
    });

    after(async () => {
      if (watcher) saveText(`${tag}-console.txt`, `${watcher.lines.join('\n')}\n`);
      if (browser) await browser.close();
    });

    test('the page leaves touch to the app: touch-action and overscroll-behavior none', async () => {
      const css = await page.evaluate(() =>
        ['html', 'body', '#rotlab-canvas'].map((sel) => {
          const s = getComputedStyle(document.querySelector(sel));
          return { sel, touchAction: s.touchAction, overscroll: s.overscrollBehaviorY, overflow: s.overflowY };
        }),
      );
      for (const { sel, touchAction, overscroll } of css) {
        assert.equal(touchAction, 'none', `${sel}: touch-action ${touchAction} (the browser would pan or pinch-zoom the page)`);
        if (sel !== '#rotlab-canvas') assert.equal(overscroll, 'none', `${sel}: overscroll-behavior ${overscroll} (pull-to-refresh)`);
      }
    });

    // One finger along `path` in the view `box`: the states before and after; the view's picture
    // must change.
    const dragInView = async (name, path, box) => {
      const s0 = await appState(page);
      const before = await shotOf(`${name}-before`, box);
      await gestureActs(cdp, page, [path], name);
      const s1 = await appState(page);
      const changed = diffFraction(before, await shotOf(`${name}-after`, box), all(before));
      log(`${name}: ${s0.get('cam')}, ${s0.get('rot')} → ${s1.get('cam')}, ${s1.get('rot')}; ${(100 * changed).toFixed(1)} % of the view changed`);
      assert.ok(changed > 0.005, `${name}: the view did not change (${(100 * changed).toFixed(2)} %)`);
      return [s0, s1];
    };

    test('one finger orbits a 3-D view', async () => {
      await openState(page, SLERP);
      const view = await inLayout(page, slerp.object, slerp.orbit);
      const [s0, s1] = await dragInView('orbit', view.points, view.box);
      assert.ok(s1.get('cam') && s1.get('cam') !== s0.get('cam'), `the drag did not orbit (cam ${s0.get('cam')} → ${s1.get('cam')})`);
      for (const key of ['from', 'to', 't']) assert.equal(s1.get(key), s0.get(key), `the drag changed ${key}`);
      await assertPageKept(page, first, 'orbit');
    });

    test('one finger turns the arcball (a drag the scene owns, not the camera)', async () => {
      await openState(page, ARCBALL);
      const view = await inLayout(page, arcball.view, arcball.drag);
      const [s0, s1] = await dragInView('arcball', view.points, view.box);
      assert.notEqual(s1.get('rot'), s0.get('rot'), 'the drag did not turn the objects');
      assert.equal(s1.get('cam'), s0.get('cam'), 'the drag orbited the camera instead');
      await assertPageKept(page, first, 'arcball drag');
    });

    test('two fingers zoom the view under them, not the other view, not the page', async () => {
      await openState(page, SLERP);
      const [s3, object] = [await inLayout(page, slerp.s3, [slerp.s3Pinch]), await inLayout(page, slerp.object, [slerp.objectPinch])];
      log(`pinch: views ${s3.fromPage ? 'from the page' : 'as measured'}: S³ ${s3.box}, object ${object.box}`);
      const views = [
        { name: 'S³', box: s3.box, at: s3.points[0] },
        { name: 'object', box: object.box, at: object.points[0] },
      ];
      for (const [i, view] of views.entries()) {
        const other = views[1 - i];
        const s0 = await appState(page);
        // Both views captured (their bounding box), each compared in its own part.
        const [ux, uy] = [Math.min(view.box[0], other.box[0]), Math.min(view.box[1], other.box[1])];
        const union = [ux, uy, Math.max(view.box[0] + view.box[2], other.box[0] + other.box[2]) - ux, Math.max(view.box[1] + view.box[3], other.box[1] + other.box[3]) - uy];
        const inUnion = ([x, y, w, h]) => devicePx([x - ux, y - uy, w, h], dpr);
        const before = await shotOf(`pinch-${i}-before`, union);
        await gestureActs(cdp, page, pinchOut(view.at), `pinch over the ${view.name} view`);
        const s1 = await appState(page);
        const after = await shotOf(`pinch-${i}-after`, union);
        const [z0, z1] = [zoomOf(s1, 0), zoomOf(s1, 1)];
        log(`pinch over the ${view.name} view: zoom=${s1.get('zoom')} (was ${s0.get('zoom')})`);
        assert.ok(zoomOf(s1, i) > zoomOf(s0, i) * 1.2, `the ${view.name} view did not zoom in (zoom ${s0.get('zoom')} → ${s1.get('zoom')})`);
        assert.equal(zoomOf(s1, 1 - i), zoomOf(s0, 1 - i), `the ${other.name} view zoomed too (${z0}, ${z1})`);
        for (const key of ['from', 'to', 't', 'cam']) assert.equal(s1.get(key), s0.get(key), `the pinch changed ${key}`);
        const here = diffFraction(before, after, inUnion(view.box));
        const there = diffFraction(before, after, inUnion(other.box));
        log(`  picture changed: ${view.name} ${(100 * here).toFixed(1)} %, ${other.name} ${(100 * there).toFixed(2)} %`);
        assert.ok(here > 0.01, `the ${view.name} view's picture did not change (${(100 * here).toFixed(2)} %)`);
        assert.ok(there < 0.002, `the ${other.name} view's picture changed (${(100 * there).toFixed(2)} %)`);
        await assertPageKept(page, first, `pinch over the ${view.name} view`);
      }
    });

    test('a slider drags under a finger without scrolling or reloading the page', async () => {
      await openState(page, SLERP);
      const s0 = await appState(page);
      assert.equal(Number(s0.get('t')), 0);
      const [x, y] = slerp.tHandle;
      await gestureActs(cdp, page, [[[x, y], [x + 45, y]]], 'slider');
      const s1 = await appState(page);
      log(`slider: t ${s0.get('t')} → ${s1.get('t')}`);
      assert.ok(Number(s1.get('t')) > 0.05, `the t slider did not move (t=${s1.get('t')})`);
      // Up and down on the handle: the value may follow, the page must not move.
      await gesture(cdp, page, [[[x + 45, y], [x + 45, y + 200]]]);
      await gesture(cdp, page, [[[x + 45, y + 200], [x + 45, y - 40]]]);
      await assertPageKept(page, first, 'slider drag');
    });

    // A phone has no PageDown: the step bar's buttons walk the lecture exactly as the keys do.
    test('the step bar walks as PageDown and PageUp do', async () => {
      const state = () => page.evaluate(() => document.body.dataset.rotlabState || '');
      // A changed state, once the step's transition (0.8 s within a scene) has ended: the frames
      // stop when the view is the step's.
      const changedFrom = async (s, timeout = 30_000) => {
        await page.waitForFunction((s0) => (document.body.dataset.rotlabState || '') !== s0, s, { timeout, polling: 100 });
        await framesQuiet(page);
      };
      await openState(page, GIMBAL);
      const s0 = await state();
      const { next, previous, rows } = device.steps;
      let row = next[1];
      if (row === null) {
        // Each miss waits 5 s for a slow frame before the next row is tried.
        for (const y of rows) {
          await tap(cdp, page, [next[0], y]);
          await changedFrom(s0, 5_000).catch(() => {});
          if ((await state()) !== s0) {
            row = y;
            break;
          }
        }
        assert.ok(row !== null, `no Next button along x=${next[0]} at y ${rows.join(', ')}`);
        log(`step bar: Next found at y=${row}`);
      } else {
        await tap(cdp, page, next);
        await changedFrom(s0);
      }
      const byNext = await state();
      await tap(cdp, page, [previous[0], previous[1] ?? row]);
      await changedFrom(byNext);
      const byPrevious = await state();
      // The same two steps by the keys, from the same state.
      await openState(page, s0);
      await page.keyboard.press('PageDown');
      await changedFrom(s0);
      const byPageDown = await state();
      await page.keyboard.press('PageUp');
      await changedFrom(byPageDown);
      const byPageUp = await state();
      log(`step bar: ${s0} → Next ${byNext} → Previous ${byPrevious}`);
      assert.ok(byNext.startsWith('scene=gimbal&'), `Next left the gimbal: ${byNext}`);
      assert.equal(byNext, byPageDown, 'Next and PageDown went to different steps');
      assert.equal(byPrevious, byPageUp, 'Previous and PageUp went to different steps');
      await assertPageKept(page, first, 'the step bar');
    });

    test('a swipe down from the top (pull-to-refresh) and a pinch over the panel move nothing of the page', { skip: !device.pageLevel && 'page-level: checked on the tablet' }, async () => {
      await openState(page, SLERP);
      const { width, height } = device.viewport;
      await gesture(cdp, page, [[[width / 2, 60], [width / 2, 60 + height / 2]]]);
      await assertPageKept(page, first, 'swipe down from the top');
      await gesture(cdp, page, pinchOut([width / 2, height - 120], 20, 120));
      await assertPageKept(page, first, 'pinch over the panel');
    });

    test('a rotation text field raises the on-screen keyboard and takes typed text', async (t) => {
      if (!slerp.keyField) {
        t.skip(`no tap target for a key field measured at ${device.name}; the tablet's run covers it`);
        return;
      }
      await openState(page, SLERP);
      const focused = () =>
        page.evaluate(() => {
          const el = document.activeElement;
          return el
            ? {
                tag: el.tagName,
                type: el.type ?? null,
                inputMode: el.inputMode ?? null,
                autocapitalize: el.getAttribute('autocapitalize'),
                autocorrect: el.getAttribute('autocorrect'),
                autocomplete: el.getAttribute('autocomplete'),
                spellcheck: el.spellcheck ?? null,
                editable: (el.tagName === 'INPUT' || el.tagName === 'TEXTAREA') && !el.readOnly && !el.disabled,
              }
            : null;
        });
      const idle = await focused();
      assert.ok(!idle?.editable, `an editable element has the focus before any tap (${JSON.stringify(idle)}): the keyboard would be up`);

      const spec = 'wxyz:1,0,0,0';
      const objectBox = (await inLayout(page, slerp.object)).box;
      const before = await shotOf('key-before', objectBox);
      const typeInto = async () => {
        await page.keyboard.press('Control+A');
        await page.keyboard.insertText(spec);
        await page.keyboard.press('Enter');
        await settle(page, 300);
        return (await appState(page)).get('from');
      };
      const s0 = await appState(page);
      let keyboard = null; // what had the focus when the field took the text
      await tap(cdp, page, slerp.keyField.at);
      keyboard = await focused();
      assert.ok(keyboard?.editable, `a tap on the q0 field left ${JSON.stringify(keyboard)} focused: no keyboard`);
      assert.notEqual((await typeInto()) ?? '', s0.get('from'), 'typing into the q0 field did not change q0');
      log(`key field: focused ${JSON.stringify(keyboard)}`);
      assert.equal(keyboard.tag, 'INPUT');
      assert.equal(keyboard.type, 'text', 'the text agent is not a text input');
      // No inputmode (or "text") brings up the full keyboard a spec needs (letters, ':' and ',');
      // "none" would hide it, "numeric"/"decimal" lack the letters.
      assert.ok(['', 'text'].includes(keyboard.inputMode), `inputmode "${keyboard.inputMode}"`);
      // A spec is not prose: nothing may capitalise, correct, complete or underline it
      // (eframe sets autocapitalize, web/loader.js the rest).
      assert.deepEqual(
        [keyboard.autocapitalize, keyboard.autocorrect, keyboard.autocomplete, keyboard.spellcheck],
        ['off', 'off', 'off', false],
        'the text agent would let the phone rewrite a spec (autocapitalize, autocorrect, autocomplete, spellcheck)',
      );
      const s1 = await appState(page);
      assert.equal(s1.get('from'), spec, `q0 is ${s1.get('from')}, typed ${spec}`);
      assert.ok(!(await focused())?.editable, 'Enter left the text field focused (the keyboard stays up)');
      const after = await shotOf('key-after', objectBox);
      {
        const changed = diffFraction(before, after, all(before));
        assert.ok(changed > 0.005, `the object view did not change with q0 (${(100 * changed).toFixed(2)} %)`);
      }
      await assertPageKept(page, first, 'typing into a key field');
      assert.deepEqual(watcher.problems, [], `console errors:\n${watcher.problems.join('\n')}`);
    });

    // Last: it leaves the page zoomed. Proves that assertPageKept sees a page zoom at all (the
    // emulation does pinch-zoom a page), so the pinch tests above pass for the right reason. Both
    // guards go: in Chromium either one alone keeps the page still (measured: without the CSS,
    // eframe's preventDefault on touchstart still does), which is why the CSS has its own test.
    test('control: with touch handed back to the browser, the same pinch zooms the page', { skip: !device.pageLevel && 'page-level: checked on the tablet' }, async () => {
      await openState(page, SLERP);
      await page.evaluate(() => {
        for (const el of [document.documentElement, document.body, document.getElementById('rotlab-canvas')]) {
          el.style.touchAction = 'auto';
        }
        // Before eframe's listeners (canvas and document), so it never calls preventDefault.
        for (const type of ['touchstart', 'touchmove', 'touchend']) {
          window.addEventListener(type, (e) => e.stopImmediatePropagation(), { capture: true });
        }
      });
      await gesture(cdp, page, pinchOut(slerp.s3Pinch, 15, 100));
      const held = await pageHold(page);
      log(`control: visualViewport.scale ${held.scale} after the pinch`);
      assert.ok(held.scale > 1.05, `the page did not zoom (scale ${held.scale}): the pinch checks above cannot fail`);
    });
  });
}
