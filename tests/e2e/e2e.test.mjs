// End-to-end tests of the rotlab web build (dist/) in Debian's headless Chromium.
//
//   cd tests/e2e && npm ci && node --test --test-concurrency=1 e2e.test.mjs
//   (or `bash tests/run.sh`, which builds dist/ first)
//
// Serves dist/ on 127.0.0.1 (a secure context, else WebGPU is refused) under a deep sub-path and
// with the page's Content-Security-Policy, then drives two browsers: one with WebGPU on
// SwiftShader and one without those flags (WebGL2 on ANGLE/SwiftShader). A missing dist/ fails
// the run: nothing here skips.
//
// Environment: ROTLAB_DIST (default <repo>/dist), ROTLAB_ARTIFACTS (default <repo>/tests/artifacts),
// CHROMIUM (default /usr/bin/chromium), ROTLAB_E2E_READY_TIMEOUT_MS (default 120000),
// ROTLAB_E2E_CSP=0 to serve without the CSP header.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {
  ARTIFACTS,
  BUNDLES,
  CSP,
  DIST,
  READY_TIMEOUT_MS,
  SUBPATH,
  VIEWPORT,
  assertNotBlank,
  bundleFilesServed,
  colourStats,
  countNear,
  diffFraction,
  parseState,
  pollUntil,
  sameRotation,
  sameValue,
  saveText,
  settle,
  startServer,
  CHROMIUM,
  WEBGPU_ARGS,
  launch,
  screenshot,
  waitReady,
  watch,
} from './kit.mjs';
import { readScenes } from './scenes.mjs';

const HASH_STATE = 'scene=representations&rot=euler:XYZ:30,40,50';

const timings = {};

const GIMBAL_LOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,90,10';
const GIMBAL_UNLOCKED = 'scene=gimbal&seq=XYZ&rot=euler:XYZ:30,20,10';
// Deep links to a few scenes (checked against dist/scenes.json: real scenes, keys they read);
// each must open on its scene and keep every key it names.
const SCENE_LINKS = [
  { name: 'representations', state: 'scene=representations&rot=euler:xyz:20,30,40' },
  { name: 'euler', state: 'scene=euler&part=paths&t=0.6' },
  { name: 'gimbal', state: GIMBAL_LOCKED },
  { name: 'slerp', state: 'scene=slerp&proj=ortho&t=0.5&shells=1&fibres=4&pole=axis-angle:0,1,0,40' },
  // S³'s keys: the multiplication step, seen from a pole, with a dozen fibres and no shells.
  { name: 'hypersphere', state: 'scene=hypersphere&step=5&act=right&fibres=12&shells=0&pole=axis-angle:1,0,0,30&t=0.4' },
];
// Keys the app reads for every scene, beside each scene's own: both from dist/scenes.json
// (`app_keys` is the app's one table, spec::hash::APP_KEYS; `keys` the scene's own).
const WARNING_RGB = [0xcc, 0x79, 0xa7]; // palette::WARNING, the gimbal-lock highlight
const WARNING_TOLERANCE = 24;

// --- helpers ------------------------------------------------------------------------------------

function log(...args) {
  console.log('[e2e]', ...args);
}

function requireDist() {
  const needed = ['index.html', 'web/loader.js', 'web/style.css', 'scenes.json'];
  for (const b of Object.values(BUNDLES)) needed.push(b.js, b.wasm);
  const missing = needed.filter((f) => !fs.existsSync(path.join(DIST, f)));
  if (missing.length) {
    throw new Error(`${DIST} is missing ${missing.join(', ')}: build it first with \`bash web/build.sh\``);
  }
  for (const { js: name } of Object.values(BUNDLES)) {
    const js = fs.readFileSync(path.join(DIST, name), 'utf8');
    if (!/export\s+(async\s+)?function\s+start\b|export\s*\{[^}]*\bstart\b/.test(js)) {
      throw new Error(`${DIST}/${name} does not export start(): the wasm build has no web entry point (src/web.rs)`);
    }
  }
  // The deep links name scenes of the registry and only keys their scene reads (or the app's).
  const scenes = new Map(readScenes(DIST).map((s) => [s.name, s]));
  for (const { name, state } of SCENE_LINKS) {
    const scene = scenes.get(name);
    if (!scene) throw new Error(`SCENE_LINKS: ${name} is not in ${DIST}/scenes.json (${[...scenes.keys()].join(', ')})`);
    const unread = [...parseState(state).keys()].filter((k) => !scene.app_keys.includes(k) && !scene.keys.includes(k));
    if (unread.length) throw new Error(`SCENE_LINKS: the ${name} link has keys ${name} does not read: ${unread.join(', ')}`);
  }
  if (!fs.existsSync(CHROMIUM)) {
    throw new Error(`${CHROMIUM} not found: install Debian's chromium (apt-get install chromium) or set CHROMIUM`);
  }
}

function bodySignals(page) {
  return page.evaluate(() => {
    const status = document.getElementById('rotlab-status');
    return {
      ...document.body.dataset,
      hash: location.hash,
      statusHidden: !status || status.hidden || getComputedStyle(status).display === 'none',
      statusText: status ? status.innerText : null,
    };
  });
}

// --- the suite ----------------------------------------------------------------------------------

let server;
let distError = null;
try {
  requireDist();
} catch (err) {
  distError = err;
}

// Fails (never skips) when there is nothing to test.
test('dist/ is built and has the web entry point', () => {
  if (distError) throw distError;
});

before(async () => {
  if (distError) throw distError;
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  server = await startServer(DIST, SUBPATH);
  log(`serving ${DIST} at ${server.url}${CSP ? ` with CSP "${CSP}"` : ''}`);
});

after(async () => {
  if (server) await server.close();
  saveText('e2e-timings.json', `${JSON.stringify(timings, null, 2)}\n`);
});

for (const { backend, args, colorScheme } of [
  { backend: 'webgpu', args: WEBGPU_ARGS, colorScheme: 'light' },
  { backend: 'webgl2', args: [], colorScheme: 'dark' },
]) {
  describe(`${backend} (${colorScheme} theme)`, () => {
    let browser;
    let page;
    let watcher;
    let scenePage; // a second tab, reloaded for every deep link below
    let sceneWatcher;
    const sceneStates = {}; // scene name -> data-rotlab-state after loading its link
    const sceneShots = {}; // scene name -> decoded screenshot

    before(async () => {
      browser = await launch(args);
      const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, colorScheme });
      page = await context.newPage();
      watcher = watch(page);
    });

    // Every test stands alone (any one runs by itself, `--test-name-pattern`), without a page
    // load per test: the first load of the page, with no hash, is made once, by whichever test
    // asks first; a test that needs the page as it starts (no hash) gets a fresh load only when
    // a test before it has changed the state (`dirty`). Resolves to the load's signals and the
    // canvas geometry; rejects (every test that asks) when the app does not start.
    let firstLoad = null;
    let dirty = false;
    const startApp = () =>
      (firstLoad ??= (async () => {
        const t0 = Date.now();
        const servedBefore = server.served.length;
        await page.bringToFront();
        await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
        try {
          await waitReady(page, backend, { state: false, fails: true });
        } catch (err) {
          await screenshot(page, `e2e-${backend}-timeout.png`).catch(() => {});
          const sig = await bodySignals(page).catch(() => ({}));
          throw new Error(`${err.message}; page signals: ${JSON.stringify(sig)}\nconsole:\n${watcher.lines.slice(-40).join('\n')}`);
        }
        const sig = await bodySignals(page);
        assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
        assert.equal(sig.appError, undefined, `loader reported ${sig.appError}: ${sig.statusText}`);
        const fetched = bundleFilesServed(server, servedBefore);
        const firstFrame = await page.evaluate(() => {
          const mark = performance.getEntriesByName('rotlab:first-frame', 'mark')[0];
          return mark ? mark.startTime : null;
        });
        const readySeenAfterMs = Date.now() - t0;
        // The loader hides its status card once start() resolves.
        await page.waitForFunction(
          () => {
            const s = document.getElementById('rotlab-status');
            return s && (s.hidden || getComputedStyle(s).display === 'none');
          },
          null,
          { timeout: 15_000 },
        );
        const geometry = await page.evaluate(() => {
          const c = document.getElementById('rotlab-canvas');
          const r = c.getBoundingClientRect();
          return { x: r.x, y: r.y, width: r.width, height: r.height, bufW: c.width, bufH: c.height };
        });
        return { sig, fetched, firstFrame, readySeenAfterMs, geometry };
      })());
    // The canvas box of the started page.
    const started = async () => (await startApp()).geometry;
    // The page as it starts (no hash): reloaded only if a test before changed its state.
    const atStart = async () => {
      if (dirty) {
        dirty = false;
        firstLoad = null;
      }
      return started();
    };

    after(async () => {
      if (sceneWatcher) saveText(`e2e-${backend}-scenes-console.txt`, `${sceneWatcher.lines.join('\n')}\n`);
      if (scenePage) await scenePage.close().catch(() => {});
      if (watcher) saveText(`e2e-${backend}-console.txt`, `${watcher.lines.join('\n')}\n`);
      if (page) await page.screenshot({ path: path.join(ARTIFACTS, `e2e-${backend}-final.png`) }).catch(() => {});
      if (browser) await browser.close();
    });

    test(`starts on ${backend} and reports first-frame time`, async () => {
      const { sig, fetched, firstFrame, readySeenAfterMs, geometry } = await startApp();
      assert.equal(sig.appReady, backend, `expected backend ${backend}, app reports ${sig.appReady}`);
      // Only this backend's bundle came down, no other.
      assert.deepEqual(fetched, [BUNDLES[backend].js, BUNDLES[backend].wasm].sort(), `${backend} downloaded ${fetched}`);
      assert.ok(typeof firstFrame === 'number', 'no performance mark "rotlab:first-frame"');
      timings[backend] = { firstFrameMs: Math.round(firstFrame), readySeenAfterMs };
      log(`${backend}: first frame ${Math.round(firstFrame)} ms after navigation start`);
      assert.ok(
        geometry.width >= VIEWPORT.width * 0.98 && geometry.height >= VIEWPORT.height * 0.98,
        `canvas does not fill the page: ${JSON.stringify(geometry)}`,
      );
      assert.ok(geometry.bufW > 0 && geometry.bufH > 0, `canvas has no drawing buffer: ${JSON.stringify(geometry)}`);
    });

    test('with no hash, opens on the slerp scene', async () => {
      await atStart();
      const sig = await bodySignals(page);
      log(`${backend}: state with no hash: ${sig.rotlabState}`);
      assert.ok(sig.rotlabState, `no data-rotlab-state after start: ${JSON.stringify(sig)}`);
      assert.ok(sig.rotlabState.startsWith('scene=slerp'), `default state does not start with scene=slerp: ${sig.rotlabState}`);
    });

    test('canvas is not blank', async () => {
      const box = await atStart();
      await settle(page);
      const png = await screenshot(page, `e2e-${backend}-initial.png`);
      const stats = colourStats(png, box);
      log(`${backend}: ${stats.distinct} distinct colours, dominant colour covers ${(100 * stats.dominantFraction).toFixed(1)} %`);
      assert.ok(stats.distinct >= 32, `only ${stats.distinct} distinct colours in the canvas area: blank?`);
      assert.ok(stats.dominantFraction < 0.98, `one colour covers ${(100 * stats.dominantFraction).toFixed(1)} % of the canvas`);
    });

    test('follows a hash change', async () => {
      const box = await atStart();
      const initial = await bodySignals(page);
      assert.ok(initial.rotlabState, `no data-rotlab-state after start: ${JSON.stringify(initial)}`);
      const target = parseState(HASH_STATE).get('rot');
      assert.ok(
        !sameRotation(parseState(initial.rotlabState).get('rot') ?? 'wxyz:1,0,0,0', target),
        `the initial state already has the target rotation: ${initial.rotlabState}`,
      );
      await settle(page, 300);
      const before = await screenshot(page, `e2e-${backend}-before-hash.png`);

      dirty = true;
      await page.evaluate((h) => {
        location.hash = h;
      }, `#${HASH_STATE}`);

      const seen = await pollUntil(
        async () => {
          const sig = await bodySignals(page);
          const state = parseState(sig.rotlabState ?? '');
          return { ok: state.has('rot') && sameRotation(state.get('rot'), target), state: sig.rotlabState, hash: sig.hash };
        },
        15_000,
        `data-rotlab-state with rot = ${target}`,
      );
      log(`${backend}: state after hash change: ${seen.state}`);
      const scene = parseState(seen.state).get('scene');
      if (scene !== 'slerp') log(`${backend}: note: the app shows scene=${scene}, not the requested slerp`);

      // location.hash stays in step with the state.
      await pollUntil(
        async () => {
          const sig = await bodySignals(page);
          let hash = sig.hash.replace(/^#/, '');
          let state = sig.rotlabState ?? '';
          try {
            hash = decodeURIComponent(hash);
            state = decodeURIComponent(state);
          } catch {}
          return { ok: hash === state, hash: sig.hash, state: sig.rotlabState };
        },
        5_000,
        'location.hash to equal data-rotlab-state',
      );

      await settle(page);
      const afterPng = await screenshot(page, `e2e-${backend}-after-hash.png`);
      const changed = diffFraction(before, afterPng, box);
      log(`${backend}: ${(100 * changed).toFixed(2)} % of canvas pixels changed after the hash change`);
      assert.ok(changed > 0.002, `the picture did not change after the hash change (${(100 * changed).toFixed(3)} % of pixels)`);
    });

    if (backend === 'webgl2') {
      test('opens a deep link (state in the hash at load)', async () => {
        await started();
        const rot = 'axis-angle:0,0,1,90';
        const deep = await page.context().newPage();
        const deepWatcher = watch(deep);
        try {
          await deep.goto(`${server.url}index.html#scene=gimbal&rot=${rot}`, { waitUntil: 'load' });
          await waitReady(deep, 'deep link', { state: false, fails: true });
          const seen = await pollUntil(
            async () => {
              const sig = await bodySignals(deep);
              const state = parseState(sig.rotlabState ?? '');
              return { ok: state.has('rot') && sameRotation(state.get('rot'), rot), state: sig.rotlabState, panic: sig.appPanic };
            },
            10_000,
            `data-rotlab-state with rot = ${rot}`,
          );
          log(`${backend}: deep link #rot=${rot} gives state ${seen.state}`);
          await screenshot(deep, `e2e-${backend}-deep-link.png`);
          assert.deepEqual(deepWatcher.problems, [], `deep-link page reported problems:\n${deepWatcher.problems.join('\n')}`);
        } finally {
          saveText(`e2e-${backend}-deep-link-console.txt`, `${deepWatcher.lines.join('\n')}\n`);
          await deep.close();
        }
      });
    }

    test('no console errors, no panic', async () => {
      const sig = await bodySignals(page);
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.deepEqual(watcher.problems, [], `page reported problems:\n${watcher.problems.join('\n')}`);
    });

    // Loads index.html#state as a fresh document in the scene tab; resolves once the app is
    // ready and has published its state. Returns the state, the canvas box and the problems
    // (console errors etc.) reported during this load.
    async function openState(state) {
      if (!scenePage) {
        scenePage = await page.context().newPage();
        sceneWatcher = watch(scenePage);
      }
      const p = scenePage;
      await p.goto('about:blank');
      const firstProblem = sceneWatcher.problems.length;
      const t0 = Date.now();
      await p.goto(`${server.url}index.html#${state}`, { waitUntil: 'load' });
      try {
        await waitReady(p, `#${state}`, { state: false, fails: true });
      } catch (err) {
        const sig = await bodySignals(p).catch(() => ({}));
        throw new Error(`${err.message}; page signals: ${JSON.stringify(sig)}`);
      }
      let sig = await bodySignals(p);
      assert.equal(sig.appPanic, undefined, `#${state}: app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `#${state}: loader reported ${sig.appError}: ${sig.statusText}`);
      assert.equal(sig.appReady, backend, `#${state}: expected backend ${backend}, app reports ${sig.appReady}`);
      await pollUntil(async () => ({ ok: !!(await bodySignals(p)).rotlabState }), 10_000, `data-rotlab-state after #${state}`);
      await settle(p);
      sig = await bodySignals(p);
      const geometry = await p.evaluate(() => {
        const r = document.getElementById('rotlab-canvas').getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height };
      });
      return { state: sig.rotlabState, box: geometry, loadMs: Date.now() - t0, problems: sceneWatcher.problems.slice(firstProblem) };
    }

    for (const { name, state } of SCENE_LINKS) {
      test(`scene ${name}: opens from its deep link and renders`, async () => {
        await started();
        const seen = await openState(state);
        log(`${backend}: #${state} -> ${seen.state} (${seen.loadMs} ms)`);
        sceneStates[name] = seen.state;
        const png = await screenshot(scenePage, `scene-${name}-${backend}.png`);
        sceneShots[name] = png;
        assert.ok(seen.state.startsWith(`scene=${name}`), `state does not start with scene=${name}: ${seen.state}`);
        const given = parseState(state);
        const got = parseState(seen.state);
        for (const [key, value] of given) {
          assert.ok(got.has(key), `key ${key} of #${state} is missing from the state ${seen.state}`);
          assert.ok(sameValue(key, value, got.get(key)), `${key}=${value} became ${key}=${got.get(key)} (state ${seen.state})`);
        }
        const stats = assertNotBlank(png, seen.box, `scene ${name}`);
        log(`${backend}: scene ${name}: ${stats.distinct} distinct colours, dominant ${(100 * stats.dominantFraction).toFixed(1)} %`);
        assert.deepEqual(seen.problems, [], `#${state} reported problems:\n${seen.problems.join('\n')}`);
      });

      test(`scene ${name}: deep link round-trips`, async () => {
        // The state the link gave (the test above saw it; loaded here when that one did not run).
        const first = sceneStates[name] ?? (await openState(state)).state;
        assert.ok(first, `scene ${name} did not load`);
        const again = await openState(first);
        log(`${backend}: round trip #${first} -> ${again.state}`);
        assert.equal(again.state, first, 'reloading the page from its own state gives another state');
        assert.deepEqual(again.problems, [], `#${first} reported problems:\n${again.problems.join('\n')}`);
      });
    }

    test('gimbal lock is highlighted in the warning colour', async () => {
      // The locked gimbal's picture from its deep-link test, or loaded here when that did not run.
      let locked = sceneShots.gimbal;
      if (!locked) {
        const seen = await openState(GIMBAL_LOCKED);
        assert.deepEqual(seen.problems, [], `#${GIMBAL_LOCKED} reported problems:\n${seen.problems.join('\n')}`);
        locked = await screenshot(scenePage, `scene-gimbal-${backend}.png`);
      }
      assert.equal(SCENE_LINKS.find((l) => l.name === 'gimbal').state, GIMBAL_LOCKED, 'the gimbal screenshot is not of the locked link');
      const unlockedLoad = await openState(GIMBAL_UNLOCKED);
      const unlocked = await screenshot(scenePage, `scene-gimbal-unlocked-${backend}.png`);
      assert.deepEqual(unlockedLoad.problems, [], `#${GIMBAL_UNLOCKED} reported problems:\n${unlockedLoad.problems.join('\n')}`);
      assertNotBlank(unlocked, unlockedLoad.box, 'unlocked gimbal');
      const nLocked = countNear(locked, unlockedLoad.box, WARNING_RGB, WARNING_TOLERANCE);
      const nUnlocked = countNear(unlocked, unlockedLoad.box, WARNING_RGB, WARNING_TOLERANCE);
      timings[`${backend}-gimbal-warning-pixels`] = { locked: nLocked, unlocked: nUnlocked };
      log(`${backend}: warning-coloured pixels: locked ${nLocked}, unlocked ${nUnlocked}`);
      assert.ok(nLocked > 300, `only ${nLocked} warning-coloured pixels in the locked gimbal (#${GIMBAL_LOCKED})`);
      assert.ok(
        nLocked > 5 * nUnlocked,
        `locked gimbal has ${nLocked} warning-coloured pixels, not > 5x the unlocked ${nUnlocked} (#${GIMBAL_UNLOCKED})`,
      );
    });

    // Faults: the canvas squeezed to 0×0 and 1×1, and hidden and shown (as an iframe or a
    // minimised window is): no panic, no GPU validation error, and the scene draws again after.
    test('canvas 0x0, 1x1, hidden and shown: no panic, still draws', async () => {
      const box = await started();
      // The scene tab opened since is in front; a background tab gets no frames (nor screenshots).
      await page.bringToFront();
      const firstProblem = watcher.problems.length;
      const framesBefore = Number((await bodySignals(page)).frames ?? 0);
      for (const css of ['width: 0px; height: 0px', 'display: none', 'width: 1px; height: 1px', '']) {
        await page.evaluate((c) => {
          document.getElementById('rotlab-canvas').style.cssText = c;
        }, css);
        await settle(page, 300);
        const sig = await bodySignals(page);
        assert.equal(sig.appPanic, undefined, `app panicked with canvas style "${css}": ${sig.appPanic}`);
      }
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await settle(page);
      const sig = await bodySignals(page);
      assert.ok(Number(sig.frames ?? 0) > framesBefore, `no frame drawn after the resizes (frames ${sig.frames})`);
      const png = await screenshot(page, `e2e-${backend}-after-resizes.png`);
      assertNotBlank(png, box, 'after 0x0, 1x1 and hide/show');
      const problems = watcher.problems.slice(firstProblem);
      assert.deepEqual(problems, [], `problems during the resizes:\n${problems.join('\n')}`);
    });

    // A high-DPI screen: the drawing buffer is 2x the CSS size and the scene draws. The browser
    // runs at a real scale factor (--force-device-scale-factor, no viewport emulation): CDP's
    // emulated DPR reports devicePixelContentBoxSize in CSS px, and its DPR changes do not fire
    // the `(resolution)` media query that eframe listens to, so a DPR *change* is left to the
    // egui-side test in tests/app/state.rs.
    test('device pixel ratio 2: a 2x drawing buffer, and the scene draws', async () => {
      await started();
      const hiBrowser = await launch([...args, '--force-device-scale-factor=2', `--window-size=${VIEWPORT.width},${VIEWPORT.height}`]);
      try {
        const hi = await (await hiBrowser.newContext({ viewport: null, colorScheme })).newPage();
        const hiWatcher = watch(hi);
        await hi.goto(`${server.url}index.html#${GIMBAL_LOCKED}`, { waitUntil: 'load' });
        await waitReady(hi, 'device pixel ratio 2', { state: false, fails: true });
        const g = await pollUntil(
          async () => {
            const r = await hi.evaluate(() => {
              const c = document.getElementById('rotlab-canvas');
              const b = c.getBoundingClientRect();
              return {
                x: b.x,
                y: b.y,
                width: b.width,
                height: b.height,
                bufW: c.width,
                bufH: c.height,
                dpr: devicePixelRatio,
                panic: document.body.dataset.appPanic,
              };
            });
            return { ok: r.panic !== undefined || (r.dpr === 2 && Math.abs(r.bufW - 2 * r.width) <= 2), ...r };
          },
          10_000,
          'a drawing buffer of twice the canvas CSS width',
        );
        assert.equal(g.panic, undefined, `app panicked at DPR 2: ${g.panic}`);
        await settle(hi);
        const png = await screenshot(hi, `e2e-${backend}-dpr2.png`);
        const k = png.width / VIEWPORT.width; // screenshot pixels per CSS px
        assertNotBlank(png, { x: k * g.x, y: k * g.y, width: k * g.width, height: k * g.height }, 'DPR 2');
        log(`${backend}: DPR 2: buffer ${g.bufW}x${g.bufH} for a ${g.width}x${g.height} CSS px canvas`);
        assert.deepEqual(hiWatcher.problems, [], `DPR 2 page reported problems:\n${hiWatcher.problems.join('\n')}`);
      } finally {
        await hiBrowser.close().catch(() => {});
      }
    });

    if (backend === 'webgpu') {
      // Fault: the GPU process dies (CDP Browser.crashGpuProcess, as chrome://gpucrash does), so
      // the page's WebGPU device is lost. The page must say so in words (and never panic), not
      // leave a dead canvas.
      test('GPU device lost: the page says so', async () => {
        await started();
        const cdp = await browser.newBrowserCDPSession();
        await cdp.send('Browser.crashGpuProcess');
        await cdp.detach().catch(() => {});
        const seen = await pollUntil(
          async () => {
            const sig = await bodySignals(page);
            const lost = sig.gpuLost !== undefined;
            return { ok: lost && !sig.statusHidden, lost, status: sig.statusText, panic: sig.appPanic };
          },
          20_000,
          'the device-lost message in #rotlab-status',
        );
        log(`${backend}: after a GPU process crash the page says: ${seen.status}`);
        assert.match(seen.status ?? '', /graphics device was lost/i);
        assert.equal(seen.panic, undefined, 'the app panicked on device loss');
      });
    }
  });
}

// The loader's messages when something is missing (never a blank canvas).
describe('loader messages', () => {
  let browser;

  before(async () => {
    browser = await launch([]);
  });

  after(async () => {
    if (browser) await browser.close();
  });

  async function pageWith(initScript) {
    const context = await browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 1 });
    await context.addInitScript(initScript);
    const page = await context.newPage();
    const watcher = watch(page);
    return { context, page, watcher };
  }

  async function expectMessage(name, initScript, code, pattern) {
    const { context, page, watcher } = await pageWith(initScript);
    try {
      await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
      await waitReady(page, `loader message ${name}`, { state: false, fails: true });
      const sig = await bodySignals(page);
      await screenshot(page, `e2e-message-${name}.png`);
      saveText(`e2e-message-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appReady, undefined, `app started although it should not: ${JSON.stringify(sig)}`);
      assert.equal(sig.appError, code, `loader error code: ${JSON.stringify(sig)}`);
      assert.equal(sig.statusHidden, false, 'the status message is hidden');
      assert.match(sig.statusText, pattern);
      const uncaught = watcher.lines.filter((l) => l.startsWith('[pageerror]'));
      assert.deepEqual(uncaught, [], 'uncaught errors');
      return { sig, watcher };
    } finally {
      await context.close();
    }
  }

  test('no WebAssembly', async () => {
    await expectMessage(
      'no-wasm',
      () => {
        delete globalThis.WebAssembly;
      },
      'no-wasm',
      /WebAssembly/,
    );
  });

  test('neither WebGPU nor WebGL2 (preflight: nothing downloaded)', async () => {
    const before = server.served.length;
    await expectMessage(
      'no-gpu',
      () => {
        Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return /^(webgl|webgl2|experimental-webgl|webgpu)$/.test(type) ? null : getContext.call(this, type, ...rest);
        };
      },
      'no-gpu',
      /WebGPU or WebGL2/,
    );
    const wasmFetched = server.served.slice(before).some((r) => r.path.endsWith('.wasm'));
    assert.equal(wasmFetched, false, 'the wasm was downloaded although nothing could draw it');
  });

  test('without WebAssembly SIMD: the no-SIMD bundle starts on WebGL2', async () => {
    const context = await browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 1 });
    await context.addInitScript(() => {
      WebAssembly.validate = () => false; // the loader's SIMD probe fails
    });
    const page = await context.newPage();
    const watcher = watch(page);
    const before = server.served.length;
    try {
      await page.goto(`${server.url}index.html`, { waitUntil: 'load' });
      await waitReady(page, 'no SIMD', { state: false, fails: true });
      const sig = await bodySignals(page);
      saveText('e2e-nosimd-console.txt', `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appPanic, undefined, `app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `loader reported ${sig.appError}: ${sig.statusText}`);
      assert.equal(sig.appReady, 'webgl2');
      const fetched = bundleFilesServed(server, before);
      assert.deepEqual(fetched, [BUNDLES.nosimd.js, BUNDLES.nosimd.wasm].sort(), `downloaded ${fetched}`);
      assert.deepEqual([...watcher.problems], [], 'console errors');
    } finally {
      await context.close();
    }
  });

  test('start() rejects when no adapter and no WebGL2 context', async () => {
    const { sig } = await expectMessage(
      'start-rejects',
      () => {
        if (navigator.gpu) {
          GPU.prototype.requestAdapter = async () => null;
        } else {
          Object.defineProperty(Navigator.prototype, 'gpu', {
            get: () => ({ requestAdapter: async () => null, getPreferredCanvasFormat: () => 'bgra8unorm' }),
            configurable: true,
          });
        }
        // Keep the loader's preflight passing (its probe canvas gets WebGL2, so it loads the
        // WebGL2-capable bundle), so that start() itself has to fail on the app's canvas.
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          const refused = this.id === 'rotlab-canvas' && /^(webgl|webgl2|experimental-webgl|webgpu)$/.test(type);
          return refused ? null : getContext.call(this, type, ...rest);
        };
      },
      'start',
      /could not start/,
    );
    assert.equal(sig.appPanic, undefined, `start() should reject, not panic: ${sig.appPanic}`);
  });
});

// The loader's backend choice ("never a black screen", web/loader.js): it takes what has been
// shown to work, not navigator.gpu alone. In the WebGPU-capable browser: a failing adapter or
// device request, or a device lost in the first frames, must end on a drawing WebGL2 page (a
// reload with the WebGL2-capable bundle, said in one quiet line); a Safari user agent gets
// WebGL2; `backend=webgpu|webgl2` in the hash forces either.
describe('backend choice', () => {
  const SAFARI_UA =
    'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/26.0 Safari/605.1.15';
  let browser;

  before(async () => {
    browser = await launch(WEBGPU_ARGS);
  });

  after(async () => {
    if (browser) await browser.close();
  });

  // Opens the page (after `initScript`, with `userAgent`), waits until `done(dataset)` holds on a
  // page that has drawn (across the loader's own reload), and checks that it draws.
  async function openChoice(name, { initScript, userAgent, hash = '', done = (d) => !!d.appReady } = {}) {
    const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...(userAgent ? { userAgent } : {}) });
    if (initScript) await context.addInitScript(initScript);
    const page = await context.newPage();
    const watcher = watch(page);
    let loads = 0;
    let problemsFrom = 0;
    // One per document (the loader's reload makes a second); history changes do not count.
    page.on('domcontentloaded', () => {
      loads++;
      problemsFrom = watcher.problems.length;
    });
    const servedFrom = server.served.length;
    const t0 = Date.now();
    try {
      await page.goto(`${server.url}index.html${hash}`, { waitUntil: 'load' });
      const seen = await pollUntil(
        async () => {
          const d = await page
            .evaluate(() => ({ ...document.body.dataset }))
            .catch((err) => ({ evalError: err.message })); // the page is reloading
          const failed = (d.appPanic !== undefined || d.appError) && d.backendSwitch === undefined;
          return { ok: !!(d.appReady && done(d)) || !!failed, done: !!(d.appReady && done(d)), ...d };
        },
        READY_TIMEOUT_MS,
        `${name}: a drawing page`,
      );
      await settle(page);
      const sig = await bodySignals(page);
      const box = await page.locator('#rotlab-canvas').boundingBox();
      const png = await screenshot(page, `e2e-backend-${name}.png`);
      saveText(`e2e-backend-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      assert.equal(sig.appPanic, undefined, `${name}: app panicked: ${sig.appPanic}`);
      assert.equal(sig.appError, undefined, `${name}: loader reported ${sig.appError}: ${sig.statusText}`);
      assert.ok(seen.done, `${name}: ${JSON.stringify(seen)}`);
      assert.equal(sig.statusHidden, true, `${name}: the status card is showing: ${sig.statusText}`);
      assertNotBlank(png, box, name);
      assert.deepEqual(watcher.problems.slice(problemsFrom), [], `${name}: problems on the final page`);
      const note = await page.evaluate(() => document.getElementById('rotlab-note')?.textContent ?? null);
      timings[`backend-${name}`] = { readyMs: Date.now() - t0, loads };
      log(`backend ${name}: ${sig.appReady} (${sig.backendWhy}) after ${Date.now() - t0} ms, ${loads} load(s); note: ${note}`);
      return { context, page, sig, note, loads, fetched: bundleFilesServed(server, servedFrom), servedFrom };
    } catch (err) {
      saveText(`e2e-backend-${name}-console.txt`, `${watcher.lines.join('\n')}\n`);
      await context.close();
      throw err;
    }
  }

  const webgl2Pair = [BUNDLES.webgl2.js, BUNDLES.webgl2.wasm].sort();
  const webgpuPair = [BUNDLES.webgpu.js, BUNDLES.webgpu.wasm].sort();

  test('requestAdapter gives null: WebGL2 at once, said in a quiet line', async () => {
    const r = await openChoice('no-adapter', {
      initScript: () => {
        GPU.prototype.requestAdapter = async () => null;
      },
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'no-adapter');
      assert.equal(r.loads, 1, 'no reload needed');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.match(r.note ?? '', /WebGL2.*no adapter/);
    } finally {
      await r.context.close();
    }
  });

  test('requestDevice fails: the page switches itself to WebGL2', async () => {
    const r = await openChoice('no-device', {
      initScript: () => {
        GPUAdapter.prototype.requestDevice = async () => {
          throw new DOMException('refused for the test', 'OperationError');
        };
      },
      done: (d) => d.backendWhy === 'switched',
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.loads, 2, 'one reload');
      assert.deepEqual(r.fetched, [...webgpuPair, ...webgl2Pair].sort());
      assert.match(r.note ?? '', /^Drawing with WebGL2: WebGPU did not work here \(WebGPU did not start: .*refused for the test/);
    } finally {
      await r.context.close();
    }
  });

  test('device lost in the first frames: WebGL2, remembered for the session', async () => {
    const r = await openChoice('device-lost', {
      initScript: () => {
        const requestDevice = GPUAdapter.prototype.requestDevice;
        GPUAdapter.prototype.requestDevice = async function (...args) {
          const device = await requestDevice.apply(this, args);
          const lost = new Promise((resolve) => {
            setTimeout(() => {
              const info = Object.create(GPUDeviceLostInfo.prototype);
              Object.defineProperties(info, { reason: { value: 'unknown' }, message: { value: 'lost for the test' } });
              resolve(info);
            }, 1500);
          });
          Object.defineProperty(device, 'lost', { get: () => lost, configurable: true });
          return device;
        };
      },
      done: (d) => d.backendWhy === 'switched',
    });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.loads, 2, 'one reload');
      assert.ok(r.fetched.includes(BUNDLES.webgpu.wasm) && r.fetched.includes(BUNDLES.webgl2.wasm), `downloaded ${r.fetched}`);
      assert.match(r.note ?? '', /graphics device was lost: lost for the test/);
      // A reload in the same tab stays on WebGL2 without trying WebGPU again.
      const from = server.served.length;
      await r.page.reload({ waitUntil: 'load' });
      await waitReady(r.page, 'device-lost after a reload', { state: false, fails: true });
      const again = await bodySignals(r.page);
      assert.equal(again.appReady, 'webgl2');
      assert.equal(again.backendWhy, 'switched');
      assert.deepEqual(bundleFilesServed(server, from), webgl2Pair);
    } finally {
      await r.context.close();
    }
  });

  test('a Safari user agent gets WebGL2', async () => {
    const r = await openChoice('safari', { userAgent: SAFARI_UA });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'webkit');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.equal(r.note, null, 'no note for the usual choice');
    } finally {
      await r.context.close();
    }
  });

  test('backend=webgpu on a Safari user agent takes WebGPU', async () => {
    const r = await openChoice('safari-forced-webgpu', { userAgent: SAFARI_UA, hash: '#scene=gimbal&backend=webgpu' });
    try {
      assert.equal(r.sig.appReady, 'webgpu');
      assert.equal(r.sig.backendWhy, 'forced');
      assert.deepEqual(r.fetched, webgpuPair);
      assert.match(r.sig.rotlabState ?? '', /scene=gimbal/);
    } finally {
      await r.context.close();
    }
  });

  test('backend=webgl2 forces WebGL2 where WebGPU works', async () => {
    const r = await openChoice('forced-webgl2', { hash: '#backend=webgl2&scene=quaternion' });
    try {
      assert.equal(r.sig.appReady, 'webgl2');
      assert.equal(r.sig.backendWhy, 'forced');
      assert.deepEqual(r.fetched, webgl2Pair);
      assert.match(r.sig.rotlabState ?? '', /scene=quaternion/);
    } finally {
      await r.context.close();
    }
  });
});
