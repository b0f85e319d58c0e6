// What the Chromium tests share (playwright-core driving Debian's chromium): the launch flags
// (shared/notes/platform.md), console watching that fails a test on errors and GPU warnings,
// screenshots decoded with pngjs. Waiting for the app is kit.mjs's waitReady. Engine-neutral helpers (the
// server, pixel checks, state) are in common.mjs; Firefox and WebKit drive pages in engines.mjs.
//
// Environment: CHROMIUM (default /usr/bin/chromium), and common.mjs's.

import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { ARTIFACTS } from './common.mjs';

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

// From shared/notes/platform.md.
export const BASE_ARGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];
export const WEBGPU_ARGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'];
export const IGNORED_CONSOLE = [/GPU stall due to ReadPixels/];
// Chromium reports WebGPU validation errors and WebGL errors as console *warnings*; they mean
// frames are dropped (a blank canvas), so they count like errors.
export const GPU_ERROR_WARNINGS = [
  /\n - While (calling|encoding|finishing|validating|processing|creating)\b/,
  /is invalid due to a previous error/,
  /\bWebGL: INVALID_|\bGL_INVALID_|\bGL ERROR\b/,
  /\bDevice was lost\b|\bCONTEXT_LOST_WEBGL\b|Too many active WebGL contexts/,
];

export async function launch(extraArgs) {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [...BASE_ARGS, ...extraArgs],
    timeout: 60_000,
  });
}

// Collects what the page says; `problems` are what fails a test.
export function watch(page) {
  const problems = [];
  const lines = [];
  page.on('console', (msg) => {
    const type = msg.type();
    const text = msg.text();
    // Which file said it: a page of iframes has many frames.
    const where = (msg.location()?.url || '').replace(/^.*\//, '');
    lines.push(`[${type}] (${where}) ${text}`);
    if (IGNORED_CONSOLE.some((re) => re.test(text))) return;
    if (
      type === 'error' ||
      (type === 'warning' && (text.startsWith('ERROR') || GPU_ERROR_WARNINGS.some((re) => re.test(text))))
    ) {
      problems.push(`console.${type === 'warning' ? 'warn' : type} (${where}): ${text}`);
    }
  });
  page.on('pageerror', (err) => {
    lines.push(`[pageerror] ${err.stack || err.message}`);
    problems.push(`uncaught: ${err.message}`);
  });
  page.on('requestfailed', (req) => {
    lines.push(`[requestfailed] ${req.url()} ${req.failure()?.errorText ?? ''}`);
    problems.push(`request failed: ${req.url()} ${req.failure()?.errorText ?? ''}`);
  });
  page.on('response', (resp) => {
    if (resp.status() >= 400) {
      lines.push(`[http ${resp.status()}] ${resp.url()}`);
      problems.push(`HTTP ${resp.status()}: ${resp.url()}`);
    }
  });
  return { problems, lines };
}

// The page (or `clip` of it) decoded; saved as `name` under ARTIFACTS when one is given.
export async function screenshot(page, name, clip) {
  const buf = await page.screenshot({ type: 'png', animations: 'allow', caret: 'initial', ...(clip ? { clip } : {}) });
  if (name) {
    fs.mkdirSync(path.dirname(path.join(ARTIFACTS, name)), { recursive: true });
    fs.writeFileSync(path.join(ARTIFACTS, name), buf);
  }
  return PNG.sync.read(buf);
}
