// A student works exercises through the page itself, in Debian's headless Chromium: the card's own
// answer box (clicked, typed into, Enter), a drag in the live view and the card's "Check my view"
// button; at the top level and in a 640×400 iframe on a course page, which must hear every
// attempt as a `rotlab:exercise` message. Then screenshots of three exercises at a
// phone's, an embed's and a laptop's size for a person to look at (tests/artifacts/guided/).
//
//   cd tests/e2e && node --test --test-concurrency=1 guided.test.mjs
//
// Finding the card's widgets without a test hook: the app draws into one canvas, so the test uses
// what a keyboard user has. Tab walks egui's widgets in order; eframe's text agent (the hidden
// <input> that takes the canvas's keys) moves to the text cursor when a text field has focus, so
// the first Tab that moves it has reached the answer box, and where it went is where to click.
// A button's focus ring is all that shows it has focus: "Check my view" is the second widget of
// the card that lights up in the card's part of the screen (the first is "Close").
// Environment as in kit.mjs; ROTLAB_BIN is the CLI (the answer key the page's checker shares).

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import {
  CHROMIUM,
  DEG,
  DIST,
  ROTLAB_BIN,
  SUBPATH,
  WEBGPU_ARGS,
  dataset,
  diffPixels,
  launch,
  openPage,
  parseState,
  pollUntil,
  pressAndSettle,
  qangle,
  qaxis,
  qconj,
  qmul,
  qrotate,
  qunit,
  quatIn,
  screenshot,
  settle,
  startServer,
  waitReady,
} from './kit.mjs';

const log = (...args) => console.log('[guided]', ...args);
const missing = ['index.html', 'web/loader.js'].filter((f) => !fs.existsSync(path.join(DIST, f)));

/** The answer key of exercise `id` with seed `seed`, from the CLI. */
function answerKey(id, seed) {
  return JSON.parse(execFileSync(ROTLAB_BIN, ['exercise', 'show', id, '--seed', String(seed), '--json']).toString());
}

// --- the arcball, as src/scenes/arcball.rs models it ---------------------------------------------
// A drag from screen point s0 to s1 lifts both onto the ball (centre, radius in CSS pixels; y up)
// and turns the object by d = p1 p0* in the camera's frame: world D = C d C*, with C the default
// camera (Camera::default_orientation). Where the ball is on screen the test does not assume: it
// fits the centre and radius to the turns its own drags made.

const CAMERA = qmul(qaxis([0, 1, 0], 30 * DEG), qaxis([1, 0, 0], -22 * DEG));

function lift(x, y) {
  const r2 = x * x + y * y;
  return r2 > 1 ? [x / Math.sqrt(r2), y / Math.sqrt(r2), 0] : [x, y, Math.sqrt(1 - r2)];
}

function arcballTurn(ball, s0, s1) {
  const p = (s) => lift((s.x - ball.cx) / ball.r, -(s.y - ball.cy) / ball.r);
  const [a, b] = [p(s0), p(s1)];
  const d = qunit([
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ]);
  return qmul(qmul(CAMERA, d), qconj(CAMERA));
}

/** The ball (centre, radius) that best explains the measured drags, searched near `guess`. */
function fitBall(drags, guess) {
  const cost = (b) => drags.reduce((sum, d) => sum + qangle(arcballTurn(b, d.s0, d.s1), d.turn) ** 2, 0);
  let best = { ...guess, cost: cost(guess) };
  const scan = (around, span, step, rspan, rstep) => {
    for (let cx = around.cx - span; cx <= around.cx + span; cx += step) {
      for (let cy = around.cy - span; cy <= around.cy + span; cy += step) {
        for (let r = Math.max(20, around.r - rspan); r <= around.r + rspan; r += rstep) {
          const c = cost({ cx, cy, r });
          if (c < best.cost) best = { cx, cy, r, cost: c };
        }
      }
    }
  };
  scan(guess, 160, 8, guess.r - 20, 8);
  scan({ ...best }, 10, 1, 10, 1);
  scan({ ...best }, 1, 0.25, 1, 0.25);
  return best;
}

/** One drag (screen points) on `ball` that turns the object by the world rotation `turn`. */
function planDrag(ball, turn) {
  let e = qmul(qmul(qconj(CAMERA), turn), CAMERA);
  if (e[0] < 0) e = e.map((v) => -v);
  const s = Math.hypot(e[1], e[2], e[3]);
  const angle = 2 * Math.atan2(s, e[0]);
  const axis = s > 1e-9 ? [e[1] / s, e[2] / s, e[3] / s] : [0, 1, 0];
  // Both points on the great circle ⟂ axis, either side of its point nearest the viewer, a
  // quarter of the angle each way: the arc between them is half the turn, as arcball wants.
  let m = [-axis[2] * axis[0], -axis[2] * axis[1], 1 - axis[2] * axis[2]];
  m = Math.hypot(...m) > 1e-6 ? m.map((v) => v / Math.hypot(...m)) : [1, 0, 0];
  const screen = (p) => ({ x: ball.cx + ball.r * p[0], y: ball.cy - ball.r * p[1] });
  return [screen(qrotate(qaxis(axis, -angle / 4), m)), screen(qrotate(qaxis(axis, angle / 4), m))];
}

// --- the app in a page or an iframe --------------------------------------------------------------

/**
 * Opens `hash` at `viewport`: at the top level, or (`embed`) in a 640×400 iframe of a course page
 * that records every message it hears in `window.heard`. Returns the page, the
 * app's frame and the frame's offset on the page.
 */
async function openApp(browser, name, hash, { viewport, embed = false }) {
  const opened = await openPage(browser, `guided/${name}`, null, { viewport });
  const { page } = opened;
  const src = `${server.url}index.html#${hash}${embed ? '&embed=1' : ''}`;
  if (!embed) {
    try {
      await page.goto(src, { waitUntil: 'load' });
      await waitReady(page, name);
    } catch (err) {
      await opened.done();
      throw err;
    }
    return { ...opened, frame: page.mainFrame(), offset: { x: 0, y: 0 }, size: viewport };
  }
  // The course page, made up by the test, beside the app's folder on the same host (a page on
  // another loopback origin may not frame it: Chromium's local-network access checks).
  const course = `${server.url.replace(SUBPATH, '/')}week-3.html`;
  await page.route(course, (route) =>
    route.fulfill({
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><meta charset="utf-8"><title>Week 3</title>
<body style="margin:0;font:16px sans-serif"><p style="margin:8px">Week 3: try this one.</p>
<iframe src="${src}" width="640" height="400" style="border:0;display:block;margin-left:20px"></iframe>
<script>window.heard = []; addEventListener('message', (e) => { if (e.data && e.data.type === 'rotlab:exercise') window.heard.push(e.data); });</script>`,
    }),
  );
  try {
    await page.goto(course, { waitUntil: 'load' });
    const el = await page.$('iframe');
    const frame = await el.contentFrame();
    await waitReady(frame, `${name} (iframe)`);
    const r = await el.boundingBox();
    return { ...opened, frame, offset: { x: r.x, y: r.y }, size: { width: 640, height: 400 } };
  } catch (err) {
    await opened.done();
    throw err;
  }
}

const lastReport = async (frame) => JSON.parse((await dataset(frame)).rotlabExercise || 'null');
const spoken = (frame) => frame.evaluate(() => document.getElementById('rotlab-live')?.textContent || '');

/** Waits for the app's report of attempt `attempts`. */
function reportOf(frame, attempts, what) {
  return pollUntil(
    async () => {
      const r = await lastReport(frame);
      return { ok: r?.attempts === attempts, r };
    },
    15_000,
    what,
  ).then((x) => x.r);
}

/** Where eframe's text agent is (frame coordinates). */
const textAgent = (frame) =>
  frame.evaluate(() => {
    const input = document.getElementById('rotlab-canvas').parentElement.querySelector('input');
    return { x: parseFloat(input.style.left), y: parseFloat(input.style.top) };
  });

/** Gives the app the keyboard: a click on `at` (page coordinates, a spot of the view that a click leaves alone). */
async function focusApp(app, at) {
  await app.page.mouse.click(at.x, at.y);
  await settle(app.frame, 200);
  assert.ok(await app.frame.evaluate(() => document.hasFocus()), 'the click did not give the app the keyboard');
}

/** Tabs until a text field has focus (the text agent moves to its cursor); returns that point on the page. */
async function tabToAnswerBox(app) {
  const start = await textAgent(app.frame);
  for (let tabs = 1; tabs <= 60; tabs++) {
    await pressAndSettle(app.page, 'Tab', app.frame);
    const a = await textAgent(app.frame);
    if (a.x !== start.x || a.y !== start.y) return { x: app.offset.x + a.x, y: app.offset.y + a.y, tabs };
  }
  throw new Error('60 Tabs never reached a text field');
}

/** Clicks the answer box at `box`, types `answer` over what is there and presses Enter. */
async function answerInBox(app, box, answer) {
  await app.page.mouse.click(box.x, box.y);
  await settle(app.frame, 150);
  await app.page.keyboard.press('Control+A');
  await app.page.keyboard.type(answer, { delay: 5 });
  await pressAndSettle(app.page, 'Enter', app.frame);
}

/** The card's part of the screen (page coordinates): the panel under the view in an embed or on a phone, else the side panel. */
function cardRegion(app, embed) {
  const { width: w, height: h } = app.size;
  const r = embed || w < 700 ? { x: 0, y: Math.round(h * 0.56), width: w, height: Math.round(h * 0.44) } : { x: 0, y: 32, width: Math.round(w * 0.27), height: h - 32 };
  return { ...r, x: r.x + app.offset.x, y: r.y + app.offset.y };
}

/** Pixels that differ noticeably between two PNGs of one size (common.mjs's diff, threshold 40). */
const changedPixels = (a, b) => diffPixels(a, b, undefined, undefined, 40).changed;

/** Tabs until the `nth` widget in `region` shows its focus ring; that widget then has the focus. */
async function tabToCardWidget(app, region, nth) {
  let shot = await screenshot(app.page, null, region);
  for (let tabs = 1, seen = 0; tabs <= 60; tabs++) {
    await pressAndSettle(app.page, 'Tab', app.frame);
    const next = await screenshot(app.page, null, region);
    if (changedPixels(shot, next) > 30 && ++seen === nth) return tabs;
    shot = next;
  }
  throw new Error(`60 Tabs never lit up widget ${nth} of the card`);
}

const rotOf = async (frame) => quatIn((parseState((await dataset(frame)).rotlabState).get('rot') || '').split(';')[0]);

/** Drags the arcball (in the view left of `guess`) until the object is within 1.5° of `target`. */
async function dragOntoGhost(app, guess, target) {
  const drags = [];
  const drag = async (s0, s1) => {
    const before = await rotOf(app.frame);
    const { mouse } = app.page;
    await mouse.move(s0.x, s0.y);
    await mouse.down();
    // A drag shorter than egui's click distance would be a click and turn nothing; the arcball
    // is path independent (the slide's point), so a short drag goes out and back to its end.
    const [dx, dy] = [s1.x - s0.x, s1.y - s0.y];
    const len = Math.hypot(dx, dy);
    if (len < 16) {
      const [nx, ny] = len > 1e-6 ? [-dy / len, dx / len] : [0, 1];
      await mouse.move((s0.x + s1.x) / 2 + 20 * nx, (s0.y + s1.y) / 2 + 20 * ny, { steps: 6 });
    }
    await mouse.move(s1.x, s1.y, { steps: 12 });
    await mouse.up();
    await settle(app.frame, 250);
    const after = await rotOf(app.frame);
    drags.push({ s0, s1, turn: qmul(after, qconj(before)) });
    return after;
  };
  // Two short drags near the guess measure where the ball is.
  await drag({ x: guess.cx, y: guess.cy }, { x: guess.cx + 0.3 * guess.r, y: guess.cy + 0.2 * guess.r });
  let q = await drag({ x: guess.cx - 0.2 * guess.r, y: guess.cy - 0.25 * guess.r }, { x: guess.cx + 0.1 * guess.r, y: guess.cy + 0.15 * guess.r });
  for (let i = 0; i < 5 && qangle(q, target) > 1.5 * DEG; i++) {
    const ball = fitBall(drags, guess);
    log(`ball at (${ball.cx}, ${ball.cy}) r ${ball.r} (fit ${(Math.sqrt(ball.cost / drags.length) / DEG).toFixed(2)}° rms); ${(qangle(q, target) / DEG).toFixed(1)}° to go`);
    q = await drag(...planDrag(ball, qmul(target, qconj(q))));
  }
  return { q, drags: drags.length, off: qangle(q, target) / DEG };
}

// --- tests ---------------------------------------------------------------------------------------

let server;
let browser;

before(async () => {
  if (missing.length) throw new Error(`${DIST} lacks ${missing.join(', ')}: run \`bash web/build.sh\``);
  assert.ok(fs.existsSync(CHROMIUM), `${CHROMIUM} not found`);
  assert.ok(fs.existsSync(ROTLAB_BIN), `${ROTLAB_BIN} not found: cargo build`);
  server = await startServer(DIST, SUBPATH);
  browser = await launch(WEBGPU_ARGS);
});

after(async () => {
  await browser?.close();
  await server?.close();
});

describe('guided: exercises answered through the page itself', () => {
  const COMPUTE = { id: 'quat-product', seed: 3, scene: 'quaternion' };
  for (const embed of [false, true]) {
    const where = embed ? 'in a 640×400 iframe' : 'at the top level';
    test(`compute ${where}: the card's own answer box, a wrong answer says how far off, the right one solves it, and the ✓ survives a reload`, async () => {
      const key = answerKey(COMPUTE.id, COMPUTE.seed);
      const name = `compute-${embed ? 'embed' : 'page'}`;
      const app = await openApp(browser, name, `scene=${COMPUTE.scene}&ex=${COMPUTE.id}&seed=${COMPUTE.seed}`, {
        viewport: { width: 1280, height: 720 },
        embed,
      });
      try {
        // A spot of the view (top middle of the scene) that a click leaves alone.
        await focusApp(app, embed ? { x: app.offset.x + 320, y: app.offset.y + 120 } : { x: 800, y: 150 });
        // While the question is open nothing says the answer, the screen reader's text included.
        const angle = `${Number(key.solution.split(',').pop()).toFixed(1)}°`;
        const before = await spoken(app.frame);
        assert.ok(!before.includes(angle), `the live region gives the answer (${angle}) away: ${before}`);
        const box = await tabToAnswerBox(app);
        log(`${where}: the answer box after ${box.tabs} Tabs, at (${box.x}, ${box.y})`);
        // Off it again, so that it is the click that gives the box the keyboard.
        await pressAndSettle(app.page, 'Escape', app.frame);

        await answerInBox(app, box, 'wxyz:1,0,0,0');
        const wrong = await reportOf(app.frame, 1, 'the wrong answer reported');
        assert.equal(wrong.answer, 'wxyz:1,0,0,0', 'what was typed in the box is not what was checked');
        assert.equal(wrong.solved, false);
        assert.ok(wrong.score > 0 && wrong.score < 1, `a wrong answer's score should say how close: ${wrong.score}`);
        const said = await pollUntil(async () => {
          const text = await spoken(app.frame);
          return { ok: /Last answer:/.test(text), text };
        }, 5_000, 'the live region to say how the answer went');
        log(`${where}: wrong answer: ${said.text.replace(/^.*Last answer:/, 'Last answer:')}`);
        await screenshot(app.page, `guided/${name}-wrong.png`);

        await answerInBox(app, box, key.solution);
        const right = await reportOf(app.frame, 2, 'the right answer reported');
        assert.deepEqual([right.solved, right.score, right.answer], [true, 1, key.solution]);
        if (embed) {
          const heard = await app.page.evaluate(() => window.heard);
          assert.deepEqual(
            heard.map((m) => [m.id, m.seed, m.attempts, m.solved]),
            [
              [COMPUTE.id, COMPUTE.seed, 1, false],
              [COMPUTE.id, COMPUTE.seed, 2, true],
            ],
            `the course page heard ${JSON.stringify(heard)}`,
          );
        }
        await screenshot(app.page, `guided/${name}-solved.png`);

        await app.page.reload({ waitUntil: 'load' });
        const frame = embed ? await (await app.page.$('iframe')).contentFrame() : app.page.mainFrame();
        await waitReady(frame, `${name} after a reload`);
        const stored = JSON.parse((await frame.evaluate(() => localStorage.getItem('rotlab-progress'))) || '{}');
        const record = stored.exercises?.[`${COMPUTE.id}@${COMPUTE.seed}`];
        assert.equal(record?.solved, true, `the ✓ did not survive a reload: ${JSON.stringify(stored)}`);
        assert.equal(record?.attempts, 2);
        // The reopened card says so too (its title's ✓; the screen reader hears it).
        await pollUntil(async () => {
          const text = await spoken(frame);
          return { ok: /Solved before in this browser/.test(text), text };
        }, 10_000, 'the reopened card to say it was solved before');
        await screenshot(app.page, `guided/${name}-reloaded.png`);
        assert.deepEqual(app.watcher.problems, [], `console errors:\n${app.watcher.problems.join('\n')}`);
      } finally {
        await app.done();
      }
    });
  }

  const MAKE = { id: 'arcball-ghost', seed: 1, scene: 'arcball' };
  for (const embed of [false, true]) {
    const where = embed ? 'in a 640×400 iframe' : 'at the top level';
    test(`make ${where}: drag the arcball onto the ghost, then "Check my view" solves it${embed ? ' and the course page hears it' : ''}`, async () => {
      const target = quatIn(answerKey(MAKE.id, MAKE.seed).solution);
      const name = `make-${embed ? 'embed' : 'page'}`;
      const app = await openApp(browser, name, `scene=${MAKE.scene}&ex=${MAKE.id}&seed=${MAKE.seed}`, {
        viewport: { width: 1280, height: 720 },
        embed,
      });
      try {
        // Roughly the middle of the left view; the drags find the ball itself.
        const guess = embed ? { cx: app.offset.x + 160, cy: app.offset.y + 95, r: 70 } : { cx: 590, cy: 300, r: 190 };
        const done = await dragOntoGhost(app, guess, target);
        log(`${where}: ${done.drags} drags, ${done.off.toFixed(2)}° from the ghost`);
        assert.ok(done.off < 3, `after ${done.drags} drags the object is ${done.off.toFixed(1)}° from the ghost`);
        await settle(app.frame, 300);
        assert.equal(await lastReport(app.frame), null, 'a drag alone counted as an attempt');

        const tabs = await tabToCardWidget(app, cardRegion(app, embed), 2);
        await pressAndSettle(app.page, 'Space', app.frame);
        const r = await reportOf(app.frame, 1, '"Check my view" reported');
        log(`${where}: "Check my view" after ${tabs} Tabs: ${JSON.stringify(r)}`);
        assert.deepEqual([r.id, r.seed, r.solved, r.score], [MAKE.id, MAKE.seed, true, 1]);
        if (embed) {
          const heard = await pollUntil(async () => {
            const h = await app.page.evaluate(() => window.heard);
            return { ok: h.length > 0, h };
          }, 5_000, 'the course page to hear the attempt');
          assert.deepEqual(heard.h.map((m) => [m.type, m.id, m.solved, m.attempts]), [['rotlab:exercise', MAKE.id, true, 1]]);
        }
        await screenshot(app.page, `guided/${name}-solved.png`);
        assert.deepEqual(app.watcher.problems, [], `console errors:\n${app.watcher.problems.join('\n')}`);
      } finally {
        await app.done();
      }
    });
  }
});

// A course page that grades (web/exercise-example.html, each embed's seed locked with `lock=1`):
// the student shows the solution of the graded quat-product, practises on other numbers, goes
// back and answers the graded one. The page hears `revealed: true` and score 0 for it and
// `practice: true` for the others, its table keeps the graded row apart, and the embed stays an
// embed throughout. The card's buttons are reached by Tab, as a keyboard user would.
describe('guided: grades a course can trust', () => {
  const GRADED = { id: 'quat-product', seed: 3 };
  test('exercise-example: show the solution, practise another, back to the graded one: no credit after the reveal, practice apart', async () => {
    const key = answerKey(GRADED.id, GRADED.seed);
    const opened = await openPage(browser, 'guided/grading', null, { viewport: { width: 900, height: 1400 } });
    const { page } = opened;
    try {
      await page.goto(`${server.url}web/exercise-example.html`, { waitUntil: 'load' });
      const el = await page.$(`.problem[data-ex="${GRADED.id}"] iframe`);
      const frame = await el.contentFrame();
      await waitReady(frame, 'the graded quat-product embed');
      await el.scrollIntoViewIfNeeded();
      const box = await el.boundingBox();
      const app = { ...opened, frame, offset: { x: box.x, y: box.y }, size: { width: box.width, height: box.height } };
      const state = async () => parseState((await dataset(frame)).rotlabState);
      const results = async () => JSON.parse((await page.evaluate(() => document.body.dataset.results)) || '{}');
      // The course page's own answer box under the embed (rotlab:answer), as a student would use it.
      const submit = async (answer) => {
        const form = page.locator(`.problem[data-ex="${GRADED.id}"] form`);
        await form.locator('input').fill(answer);
        await form.locator('button').click();
      };
      const reported = (seed, attempts, what) => pollUntil(async () => {
        const r = JSON.parse((await dataset(frame)).rotlabExercise || 'null');
        return { ok: r?.seed === seed && r?.attempts === attempts, r };
      }, 15_000, what).then((x) => x.r);
      // Presses the card's button `nth` (in Tab order) and waits until `ok(state)` holds.
      const press = async (nth, ok, what) => {
        await focusApp(app, { x: box.x + box.width / 2, y: box.y + 100 });
        const tabs = await tabToCardWidget(app, cardRegion(app, true), nth);
        await pressAndSettle(page, 'Space', frame);
        const r = await pollUntil(async () => {
          const st = await state();
          return { ok: ok(st), st: [...st].join('&') };
        }, 10_000, what);
        log(`grading: ${what} after ${tabs} Tabs: ${r.st}`);
      };
      const progress = async () => JSON.parse((await dataset(frame)).rotlabProgress || '{}');

      // Close, the answer box, Check, Hint, Show the solution.
      await press(5, () => true, '"Show the solution"');
      await pollUntil(async () => {
        const p = await progress();
        return { ok: p.exercises?.[`${GRADED.id}@${GRADED.seed}`]?.revealed === true, p };
      }, 10_000, 'the reveal recorded for the graded seed');
      let st = await state();
      assert.deepEqual([st.get('embed'), st.get('lock'), st.get('seed')], ['1', '1', String(GRADED.seed)], [...st].join('&'));
      await submit(key.solution);
      const afterReveal = await reported(GRADED.seed, 1, 'the answer after the reveal');
      assert.deepEqual(
        [afterReveal.seed, afterReveal.solved, afterReveal.revealed, afterReveal.score, afterReveal.practice],
        [GRADED.seed, true, true, 0, undefined],
        JSON.stringify(afterReveal),
      );

      // Close, the answer box, Check, Hint, Practise another (the solution's button is gone).
      await press(5, (s) => s.get('graded') === String(GRADED.seed), '"Practise another"');
      st = await state();
      const practiceSeed = Number(st.get('seed'));
      assert.ok(practiceSeed !== GRADED.seed && st.get('embed') === '1', [...st].join('&'));
      await submit(answerKey(GRADED.id, practiceSeed).solution);
      const practice = await reported(practiceSeed, 1, 'the practice answer');
      assert.deepEqual([practice.seed, practice.practice, practice.solved, practice.score], [practiceSeed, true, true, 1]);
      const duringPractice = (await results())[GRADED.id];
      assert.deepEqual([duringPractice.attempts, duringPractice.practice], [1, 1], JSON.stringify(duringPractice));

      // Close, the answer box, Check, Hint, Show the solution, Practise another, Back to the graded one.
      await press(7, (s) => s.get('seed') === String(GRADED.seed) && !s.has('graded'), '"Back to the graded one"');
      await submit(key.solution);
      const graded = await reported(GRADED.seed, 2, 'the graded answer');
      assert.deepEqual([graded.seed, graded.revealed, graded.score, graded.practice], [GRADED.seed, true, 0, undefined]);
      const row = (await results())[GRADED.id];
      assert.deepEqual([row.seed, row.attempts, row.solved, row.revealed, row.credit, row.practice], [GRADED.seed, 2, true, true, 0, 1], JSON.stringify(row));
      const p = await progress();
      assert.equal(p.exercises[`${GRADED.id}@${GRADED.seed}`].solved, false, 'a shown solution earned a ✓');
      assert.equal(p.exercises[`${GRADED.id}@${practiceSeed}`].practice, true);
      const table = await page.locator('#results').innerText();
      log(`grading: the course page's table:\n${table}`);
      await page.locator('#results').scrollIntoViewIfNeeded();
      await screenshot(page, 'guided/grading-exercise-example.png');
      assert.deepEqual(opened.watcher.problems, [], `console errors:\n${opened.watcher.problems.join('\n')}`);
    } finally {
      await opened.done();
    }
  });
});

// One rule for keys: what a student types into a number box or the answer box is the field's,
// never a shortcut (a minus sign used to zoom the view out, "?" to open the help).
describe('guided: typing into a field is never a shortcut', () => {
  for (const { name, hash, text } of [
    { name: 'number-box', hash: 'scene=gimbal&ex=gimbal-lock&seed=5', text: '-60' },
    { name: 'answer-box', hash: 'scene=quaternion&ex=quat-product&seed=3', text: '-x?phf-' },
  ]) {
    test(`${name}: clicked and typed "${text}", then Enter: no zoom, no help, no presenter`, async () => {
      const app = await openApp(browser, `keys-${name}`, hash, { viewport: { width: 1280, height: 720 } });
      try {
        await focusApp(app, { x: 800, y: 150 });
        const box = await tabToAnswerBox(app);
        await pressAndSettle(app.page, 'Escape', app.frame);
        const before = parseState((await dataset(app.frame)).rotlabState);
        await answerInBox(app, box, text);
        await settle(app.frame, 300);
        const after = parseState((await dataset(app.frame)).rotlabState);
        log(`keys ${name}: ${[...before].join('&')} → ${[...after].join('&')}`);
        assert.equal(after.get('zoom'), undefined, `typing "${text}" zoomed the view: ${[...after].join('&')}`);
        assert.equal(after.get('scene'), before.get('scene'));
        if (name === 'number-box') {
          assert.notEqual(after.get('rot'), before.get('rot'), 'the typed value did not reach the number box');
        }
        await screenshot(app.page, `guided/keys-${name}.png`);
        assert.deepEqual(app.watcher.problems, [], `console errors:\n${app.watcher.problems.join('\n')}`);
      } finally {
        await app.done();
      }
    });
  }
});

describe("guided: a student's look at three exercises", () => {
  const SIZES = [
    { label: 'phone-360x640', viewport: { width: 360, height: 640 }, embed: false, spot: { x: 180, y: 150 } },
    { label: 'embed-640x400', viewport: { width: 700, height: 460 }, embed: true, spot: { x: 320, y: 110 } },
    { label: 'laptop-1280x720', viewport: { width: 1280, height: 720 }, embed: false, spot: { x: 800, y: 150 } },
  ];
  const EXERCISES = [
    { id: 'quat-product', seed: 3, scene: 'quaternion', kind: 'compute' },
    { id: 'quat-order', seed: 2, scene: 'quaternion', kind: 'predict' },
    { id: 'arcball-ghost', seed: 1, scene: 'arcball', kind: 'make' },
  ];
  for (const size of SIZES) {
    test(`${size.label}: open each, answer the compute one wrong and then right`, async () => {
      for (const ex of EXERCISES) {
        const name = `look-${size.label}-${ex.kind}`;
        const app = await openApp(browser, name, `scene=${ex.scene}&ex=${ex.id}&seed=${ex.seed}`, size);
        try {
          await settle(app.frame, 500);
          await screenshot(app.page, `guided/${name}-1-open.png`);
          if (ex.kind !== 'compute') continue;
          const spot = size.embed ? { x: app.offset.x + size.spot.x, y: app.offset.y + size.spot.y } : size.spot;
          await focusApp(app, spot);
          const box = await tabToAnswerBox(app);
          await answerInBox(app, box, 'wxyz:0.5,0,0.866,0');
          const wrong = await reportOf(app.frame, 1, 'the wrong answer reported');
          assert.equal(wrong.solved, false);
          await settle(app.frame, 300);
          await screenshot(app.page, `guided/${name}-2-wrong.png`);
          await answerInBox(app, box, answerKey(ex.id, ex.seed).solution);
          assert.equal((await reportOf(app.frame, 2, 'the right answer reported')).solved, true);
          await settle(app.frame, 300);
          await screenshot(app.page, `guided/${name}-3-solved.png`);
          assert.deepEqual(app.watcher.problems, [], `console errors:\n${app.watcher.problems.join('\n')}`);
        } finally {
          await app.done();
        }
      }
    });
  }
});
