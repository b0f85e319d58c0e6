// Small adapters that drive one page in Firefox (puppeteer-core over WebDriver BiDi) or in
// WebKitGTK (selenium-webdriver against WebKitWebDriver and MiniBrowser), behind one interface,
// so that the test bodies in core.mjs read the same for every engine:
//
//   const tab = await openFirefox({ webgpu: true }) | await openWebKit()
//   tab.engine, tab.version, tab.headed
//   await tab.goto(url)                       navigate, resolves after the load event
//   await tab.evaluate(fn, arg)               run fn(arg) in the page (a returned promise is awaited)
//   await tab.screenshot()                    the viewport as a PNG Buffer
//   await tab.drag(x0, y0, x1, y1)            left-button drag in viewport CSS px, in steps
//   await tab.click(x, y)
//   await tab.wheel(x, y, dy, { ctrl })       one wheel notch series at (x, y); ctrl: pinch-zoom
//   await tab.press(key)  / tab.type(text)    key names as puppeteer spells them ('PageDown', …)
//   await tab.selectAll()                     Ctrl+A in the focused field
//   tab.problems, tab.lines                   console errors / everything the page said (after
//   await tab.collect()                       collect(), which WebKit needs: see CONSOLE_HOOK)
//   await tab.close()
//
// Headed browsers need an X display: without $DISPLAY, one Xvfb is started for the process
// (apt xvfb) and stopped when the last headed browser closes.
//
// Environment: FIREFOX (default /usr/bin/firefox-esr), MINIBROWSER (default
// /usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser), WEBKIT_WEBDRIVER (default WebKitWebDriver).

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { VIEWPORT, pollUntil, sleep } from './common.mjs';

export const FIREFOX = process.env.FIREFOX || '/usr/bin/firefox-esr';
export const MINIBROWSER = process.env.MINIBROWSER || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
export const WEBKIT_WEBDRIVER = process.env.WEBKIT_WEBDRIVER || 'WebKitWebDriver';

// Firefox's prefs for WebGPU on this machine (shared/notes/platform.md).
export const FIREFOX_WEBGPU_PREFS = { 'dom.webgpu.enabled': true, 'gfx.webgpu.ignore-blocklist': true };

const IGNORED_CONSOLE = [/GPU stall due to ReadPixels/];

// eframe sends log::error! to console.warn("ERROR: …"); WebGL/WebGPU errors come as warnings.
export function isProblem(type, text) {
  if (IGNORED_CONSOLE.some((re) => re.test(text))) return false;
  return type === 'error' || ((type === 'warn' || type === 'warning') && /^ERROR|\bWebGL: INVALID_|GL_INVALID_|CONTEXT_LOST_WEBGL|Device was lost/.test(text));
}

// --- an X display for headed browsers ------------------------------------------------------------

let xvfb = null;
let xvfbUsers = 0;

async function display() {
  if (process.env.DISPLAY) return process.env.DISPLAY;
  if (!xvfb) {
    const proc = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1280x1024x24', '-nolisten', 'tcp'], {
      stdio: ['ignore', 'ignore', 'pipe', 'pipe'],
    });
    const number = await new Promise((resolve, reject) => {
      let out = '';
      let err = '';
      proc.stderr.on('data', (d) => (err += d));
      proc.stdio[3].on('data', (d) => {
        out += d;
        if (out.includes('\n')) resolve(out.trim());
      });
      proc.once('error', (e) => reject(new Error(`Xvfb did not start (apt-get install xvfb): ${e.message}`)));
      proc.once('exit', (code) => reject(new Error(`Xvfb exited with ${code}: ${err.slice(-400)}`)));
    });
    xvfb = { proc, name: `:${number}` };
  }
  return xvfb.name;
}

async function holdDisplay() {
  const name = await display();
  xvfbUsers++;
  return {
    name,
    release: () => {
      if (--xvfbUsers === 0 && xvfb) {
        xvfb.proc.kill();
        xvfb = null;
      }
    },
  };
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

// --- Firefox: puppeteer-core over WebDriver BiDi ------------------------------------------------

// Firefox ESR, headless with the WebGPU prefs (`webgpu: true`), or headed with default prefs
// (headless Firefox has no WebGL here); `headless` overrides.
export async function openFirefox({ webgpu = false, headless = webgpu, prefs = {} } = {}) {
  if (!fs.existsSync(FIREFOX)) throw new Error(`${FIREFOX} not found: apt-get install firefox-esr (or set FIREFOX)`);
  const { default: puppeteer } = await import('puppeteer-core');
  const x = headless ? null : await holdDisplay();
  let browser;
  try {
    browser = await puppeteer.launch({
      browser: 'firefox',
      protocol: 'webDriverBiDi',
      executablePath: FIREFOX,
      headless,
      extraPrefsFirefox: { ...(webgpu ? FIREFOX_WEBGPU_PREFS : {}), ...prefs },
      defaultViewport: VIEWPORT,
      env: { ...process.env, ...(x ? { DISPLAY: x.name } : {}) },
      timeout: 120_000,
      protocolTimeout: 180_000,
    });
  } catch (err) {
    x?.release();
    throw err;
  }
  const page = (await browser.pages())[0] ?? (await browser.newPage());
  await page.setViewport(VIEWPORT);
  const problems = [];
  const lines = [];
  page.on('console', (msg) => {
    const text = msg.text();
    lines.push(`[${msg.type()}] ${text}`);
    if (isProblem(msg.type(), text)) problems.push(`console.${msg.type()}: ${text}`);
  });
  page.on('pageerror', (err) => {
    lines.push(`[pageerror] ${err.message}`);
    problems.push(`uncaught: ${err.message}`);
  });
  const version = (await browser.version()).replace(/^firefox\//i, '');
  const keyboard = page.keyboard;
  return {
    engine: 'firefox',
    version: `Firefox ${version}`,
    headed: !headless,
    problems,
    lines,
    collect: async () => {},
    goto: (url) => page.goto(url, { waitUntil: 'load', timeout: 120_000 }),
    evaluate: (fn, arg) => page.evaluate(fn, arg),
    screenshot: async () => Buffer.from(await page.screenshot({ type: 'png' })),
    click: (x, y) => page.mouse.click(x, y),
    // Pauses after the press and before the release: egui must see the button down over more
    // than one frame, or the drag is a click (software frames take 100+ ms here).
    async drag(x0, y0, x1, y1, steps = 8) {
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await sleep(250);
      for (let i = 1; i <= steps; i++) {
        await page.mouse.move(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps);
        await sleep(60);
      }
      await sleep(250);
      await page.mouse.up();
    },
    async wheel(x, y, dy, { ctrl = false } = {}) {
      await page.mouse.move(x, y);
      if (ctrl) await keyboard.down('Control');
      for (let i = 0; i < 3; i++) {
        await page.mouse.wheel({ deltaY: dy / 3 });
        await sleep(60);
      }
      if (ctrl) await keyboard.up('Control');
    },
    // Two fingers at (x ± gap/2, y) moving apart by `spread` px each (touch events need
    // the pref dom.w3c_touch_events.enabled = 1).
    async pinch(x, y, gap, spread) {
      const a = await page.touchscreen.touchStart(x - gap / 2, y);
      const b = await page.touchscreen.touchStart(x + gap / 2, y);
      await sleep(200);
      for (let i = 1; i <= 6; i++) {
        await a.move(x - gap / 2 - (spread * i) / 6, y);
        await b.move(x + gap / 2 + (spread * i) / 6, y);
        await sleep(80);
      }
      await sleep(200);
      await a.end();
      await b.end();
    },
    press: (key) => keyboard.press(key),
    type: (text) => keyboard.type(text, { delay: 20 }),
    async selectAll() {
      await keyboard.down('Control');
      await keyboard.press('a');
      await keyboard.up('Control');
    },
    async close() {
      await browser.close().catch(() => {});
      x?.release();
    },
  };
}

// --- WebKitGTK: selenium-webdriver, WebKitWebDriver, MiniBrowser --------------------------------

// Records what the page says from its first script on (WebKitWebDriver has no BiDi, so no console
// events): index.html?inject=console (common.mjs startServer) runs this before the loader.
export const CONSOLE_HOOK = `(() => {
  const said = (window.__rotlabConsole = []);
  for (const type of ['error', 'warn', 'info', 'log']) {
    const orig = console[type].bind(console);
    console[type] = (...args) => {
      said.push([type, args.map((a) => (a instanceof Error ? a.message : String(a))).join(' ')]);
      orig(...args);
    };
  }
  addEventListener('error', (e) => said.push(['pageerror', String(e.message)]));
  addEventListener('unhandledrejection', (e) => said.push(['pageerror', String(e.reason && e.reason.message || e.reason)]));
})();
`;

export async function openWebKit() {
  if (!fs.existsSync(MINIBROWSER)) throw new Error(`${MINIBROWSER} not found: apt-get install libwebkit2gtk-4.1-0 (or set MINIBROWSER)`);
  const { Builder, Capabilities, Key, Origin } = await import('selenium-webdriver');
  const x = await holdDisplay();
  const port = await freePort();
  const home = fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-webkit-'));
  let driverProc;
  let driver;
  try {
    driverProc = spawn(WEBKIT_WEBDRIVER, [`--port=${port}`, '--host=127.0.0.1'], {
      stdio: ['ignore', 'ignore', 'pipe'],
      env: { ...process.env, DISPLAY: x.name, HOME: home, XDG_CACHE_HOME: path.join(home, 'cache'), XDG_DATA_HOME: path.join(home, 'data') },
    });
    driverProc.once('error', () => {});
    await pollUntil(
      () =>
        new Promise((resolve) => {
          const s = net.connect(port, '127.0.0.1', () => {
            s.destroy();
            resolve({ ok: true });
          });
          s.once('error', () => resolve({ ok: false, exit: driverProc.exitCode }));
        }),
      30_000,
      `${WEBKIT_WEBDRIVER} on port ${port} (apt-get install webkit2gtk-driver)`,
    );
    const caps = new Capabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    });
    driver = await new Builder().usingServer(`http://127.0.0.1:${port}`).withCapabilities(caps).build();
  } catch (err) {
    driverProc?.kill();
    x.release();
    throw err;
  }
  await driver.manage().setTimeouts({ script: 120_000, pageLoad: 120_000 });
  // Size the window so that the viewport is VIEWPORT (the window frame differs per toolkit).
  const win = driver.manage().window();
  await win.setRect({ x: 0, y: 0, width: VIEWPORT.width, height: VIEWPORT.height });
  const inner = await driver.executeScript('return [innerWidth, innerHeight]');
  await win.setRect({ width: 2 * VIEWPORT.width - inner[0], height: 2 * VIEWPORT.height - inner[1] });
  const caps = await driver.getCapabilities();
  const actions = () => driver.actions({ async: true });
  const KEYS = { PageDown: Key.PAGE_DOWN, PageUp: Key.PAGE_UP, Enter: Key.ENTER, Escape: Key.ESCAPE, Tab: Key.TAB, Control: Key.CONTROL };
  const lines = [];
  const problems = [];
  // The page's console, as the hook recorded it (read after each load and before close).
  async function drain() {
    const said = await driver.executeScript('return (window.__rotlabConsole || []).splice(0)').catch(() => []);
    for (const [type, text] of said) {
      lines.push(`[${type}] ${text}`);
      if (type === 'pageerror' || isProblem(type, text)) problems.push(`console.${type}: ${text}`);
    }
  }
  return {
    engine: 'webkit',
    version: `WebKitGTK ${caps.get('browserVersion')} (MiniBrowser)`,
    headed: true,
    problems,
    lines,
    collect: drain,
    async goto(url) {
      await drain();
      // Only index.html gets the hook; other pages' own errors are not seen.
      const u = new URL(url);
      if (u.pathname.endsWith('/index.html')) u.searchParams.set('inject', [u.searchParams.get('inject'), 'console'].filter(Boolean).join(','));
      // A load that WebKitWebDriver reports done but that never commits was seen once (the tab
      // stayed on about:blank): check the document's URL, and ask once more.
      for (let attempt = 1; ; attempt++) {
        await driver.get(u.href);
        const at = await driver.getCurrentUrl();
        if (at.split('#')[0] === u.href.split('#')[0]) return;
        if (attempt === 2) throw new Error(`WebKit: asked for ${u.href}, the tab shows ${at}`);
        console.log(`[webkit] asked for ${u.href}, the tab shows ${at}: loading again`);
      }
    },
    async evaluate(fn, arg) {
      return driver.executeScript(`return (${fn.toString()})(arguments[0]);`, arg ?? null);
    },
    screenshot: async () => Buffer.from(await driver.takeScreenshot(), 'base64'),
    click: (px, py) => actions().move({ x: Math.round(px), y: Math.round(py), origin: Origin.VIEWPORT }).click().perform(),
    async drag(x0, y0, x1, y1, steps = 8) {
      // As in Firefox's drag: the button stays down over several frames.
      let a = actions().move({ x: Math.round(x0), y: Math.round(y0), origin: Origin.VIEWPORT }).press().pause(250);
      for (let i = 1; i <= steps; i++) {
        a = a.move({ x: Math.round(x0 + ((x1 - x0) * i) / steps), y: Math.round(y0 + ((y1 - y0) * i) / steps), origin: Origin.VIEWPORT, duration: 60 });
      }
      await a.pause(250).release().perform();
    },
    // WebKitWebDriver's wheel action sends each delta and then its opposite (measured: deltaY
    // -100 then +100, 10-90 ms apart), so a wheel nets nothing. The pointer goes there for real;
    // the wheel events are dispatched in the page, as the browser would send them.
    wheelNote: 'WheelEvents dispatched in the page (WebKitWebDriver undoes its own wheel actions)',
    async wheel(px, py, dy, { ctrl = false } = {}) {
      await actions().move({ x: Math.round(px), y: Math.round(py), origin: Origin.VIEWPORT }).perform();
      await sleep(100);
      for (let i = 0; i < 3; i++) {
        await driver.executeScript(
          `const [x, y, dy, ctrl] = arguments;
           document.elementFromPoint(x, y).dispatchEvent(new WheelEvent('wheel', {
             deltaY: dy, deltaMode: 0, clientX: x, clientY: y, ctrlKey: ctrl, bubbles: true, cancelable: true, composed: true }));`,
          px,
          py,
          dy / 3,
          ctrl,
        );
        await sleep(60);
      }
    },
    press: (key) => actions().sendKeys(KEYS[key] ?? key).perform(),
    type: (text) => actions().sendKeys(text).perform(),
    selectAll: () => actions().keyDown(Key.CONTROL).sendKeys('a').keyUp(Key.CONTROL).perform(),
    async close() {
      await drain().catch(() => {});
      await driver.quit().catch(() => {});
      driverProc.kill();
      x.release();
      fs.rmSync(home, { recursive: true, force: true });
    },
  };
}
