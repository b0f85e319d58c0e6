// rotlab web loader (ES module, no inline code: the page runs under
// CSP `default-src 'self'; script-src 'self' 'wasm-unsafe-eval'`).
//
// Owns #rotlab-status until the app has started: shows "Loading rotlab…" with download progress,
// fetches the wasm and imports the JS of one of three bundles (next to index.html, resolved
// relative to this file, so the page works from any sub-path), then
// `await init(); await start(canvas)`:
//   rotlab.js / rotlab_bg.wasm                 WebGPU only (smallest), when `navigator.gpu` gives
//                                              an adapter: the test wgpu itself makes before it
//                                              picks WebGPU over WebGL2, so this is the choice the
//                                              WebGL2-capable bundle would make by itself
//   rotlab-webgl.js / rotlab-webgl_bg.wasm     WebGPU + WebGL2, for everything else
//   rotlab-webgl-nosimd.js / …_bg.wasm         the same, built without WebAssembly SIMD, for
//                                              browsers without it (the other two need it)
// Which of them a build has is in index.html's <meta name="rotlab-bundles" content="…">, written
// by web/build.sh: all three for publishing, only rotlab-webgl for `--serve` (which then serves
// every browser with SIMD, WebGPU or not). Without the tag, all three.
// Whatever fails (no WebAssembly, neither WebGPU nor WebGL2, a failed download, `start`
// rejecting, a crash later on), the page says so in words: never a blank canvas.
//
// Page signals (besides the app's own `data-app-ready` / `data-app-panic` / `data-rotlab-state`):
//   document.body.dataset.appError = "no-wasm" | "no-gpu" | "download" | "start" | "crash"
// Start-up marks (performance.mark; tests/bench/ffprobe.mjs prints them): `rotlab:loader` (this
// starts), `rotlab:bundle` (bundle picked, its downloads start), `rotlab:compiled` (the wasm is
// compiled), `rotlab:init` (instantiated); then the app's (src/web.rs) up to `rotlab:first-frame`.
//
// Backend choice ("never a black screen"; the policy itself, with the bundle names, is
// web/policy.js, a module without DOM that tests/e2e/policy.test.mjs covers case by case): by what
// has been shown to work, not by navigator.gpu alone. `backend=webgpu|webgl2` in the URL hash forces one (no automatic switch then). Else
// WebKit/Safari (every iOS browser too) gets WebGL2: Safari 26's WebGPU draws black with
// wgpu/egui. Else WebGPU when navigator.gpu gives an adapter; and when the WebGPU device request
// fails, the device is lost or the app stops in its first frames, or no frame comes at all, the
// page reloads itself with the WebGL2-capable bundle (WebGPU left out of wgpu's instance),
// remembered for the session (sessionStorage `rotlab-backend`), and says so in one quiet line
// (`#rotlab-note`, gone after a few seconds). Page signals: `data-backend-choice` (webgpu |
// webgl2: what the loader asked for), `data-backend-why` (adapter | no-adapter | forced |
// webkit | switched), `data-backend-note` (the quiet line's text, when there is one).
//
// Time to first frame: only the one bundle is downloaded, so nothing can start before the
// adapter request has answered; from then on the wasm compiles while it streams in, beside the
// JS glue, and `start` is told what the adapter request found (src/web.rs: without an adapter,
// wgpu need not ask for one again before it falls back to WebGL2).

import {
  FALLBACK_KEY,
  builtBundles,
  bundleFiles,
  chooseBundle,
  hashBackend,
  rememberText,
  rememberedReason,
  startErrorDetail,
} from './policy.js';
import { Figure } from './figure.js';
import { installDeckReader } from './deck.js';

// The bundle's files, next to index.html (this file is in web/).
function bundleUrls(name) {
  const files = bundleFiles(name);
  return { name, js: new URL(`../${files.js}`, import.meta.url), wasm: new URL(`../${files.wasm}`, import.meta.url) };
}

// The bundle names this build has (see above).
function pageBundles() {
  const meta = document.querySelector('meta[name="rotlab-bundles"]');
  return builtBundles(meta ? meta.getAttribute('content') || '' : null);
}
const SLOW_START_MS = 20000;
// A browser whose adapter request never settles gets the WebGL2-capable bundle (which still tries
// WebGPU first) rather than a page stuck before the download.
const ADAPTER_TIMEOUT_MS = 5000;

// How long the app may take, in visible time after `start` is called, to draw its first frame on
// WebGPU before the page switches to WebGL2; and how long after it a loss or crash still counts
// as "WebGPU does not work here" (later, a lost device is reported as before).
const FIRST_FRAME_TIMEOUT_MS = 40000;
const FIRST_FRAMES_MS = 10000;
const NOTE_MS = 10000;

const statusEl = document.getElementById('rotlab-status');
const canvas = document.getElementById('rotlab-canvas');

let started = false;

function el(tag, className, text) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function showStatus(kind, children) {
  if (!statusEl) return;
  statusEl.dataset.kind = kind;
  statusEl.replaceChildren(...children);
  statusEl.hidden = false;
}

let progressBar = null;
let progressText = null;

function showLoading(text, fraction) {
  if (!statusEl || started || document.body.dataset.appError) return;
  // An embed shows its poster (or its scene's skeleton) while it loads: no card over it.
  if (figure && figure.embed) {
    statusEl.hidden = true;
    return;
  }
  if (!progressText || !statusEl.contains(progressText)) {
    progressText = el('p', 'rotlab-message rotlab-loading');
    progressBar = el('progress');
    progressBar.setAttribute('aria-label', 'Download progress');
    showStatus('loading', [progressText, progressBar]);
  }
  progressText.textContent = text;
  if (typeof fraction === 'number' && Number.isFinite(fraction)) {
    progressBar.max = 1;
    progressBar.value = Math.min(1, Math.max(0, fraction));
  } else {
    progressBar.removeAttribute('value'); // indeterminate
  }
}

// `message`: one paragraph, or an array of paragraphs.
function showError(code, title, message, detail) {
  document.body.dataset.appError = code;
  const paragraphs = Array.isArray(message) ? message : [message];
  const children = [el('p', 'rotlab-title', title)];
  for (const text of paragraphs) children.push(el('p', 'rotlab-message', text));
  if (detail) children.push(el('p', 'rotlab-detail', detail));
  showStatus('error', children);
  console.error(`rotlab: ${title}: ${paragraphs.join(' ')}${detail ? `\n${detail}` : ''}`);
}

function mark(name) {
  try {
    performance.mark(name);
  } catch {
    // No User Timing: nothing to record.
  }
}

function hideStatus() {
  if (!statusEl) return;
  statusEl.hidden = true;
  statusEl.replaceChildren();
  delete statusEl.dataset.kind;
}

// eframe's text agent: the hidden <input> it puts right after the canvas and focuses while an
// egui text field is edited, so that a phone shows its keyboard (egui #4500). eframe sets only
// autocapitalize=off; a phone's autocorrect, spell check and autofill could still replace what is
// typed (eframe applies the replacement) and turn a rotation spec such as "euler:xyz:30,40,50"
// into words, so they go off too.
function quietTextAgent(canvas) {
  const input = canvas.nextElementSibling;
  if (!(input instanceof HTMLInputElement)) return;
  input.setAttribute('autocorrect', 'off');
  input.setAttribute('autocomplete', 'off');
  input.spellcheck = false;
}

function describe(err) {
  if (err === undefined || err === null) return 'unknown error';
  if (typeof err === 'string') return err;
  if (err instanceof Error) return err.message ? `${err.name}: ${err.message}` : err.name;
  if (typeof err === 'object' && typeof err.message === 'string') return err.message;
  try {
    return JSON.stringify(err);
  } catch {
    return String(err);
  }
}

function formatMB(bytes) {
  return `${(bytes / 1e6).toFixed(1)} MB`;
}

// --- capability checks ---------------------------------------------------------------------

function wasmSupport() {
  if (typeof WebAssembly !== 'object' || typeof WebAssembly.instantiate !== 'function') {
    return 'missing';
  }
  try {
    // The smallest valid module: "\0asm", version 1. Compiling it fails when a CSP forbids wasm.
    new WebAssembly.Module(Uint8Array.of(0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00));
    return 'ok';
  } catch {
    return 'blocked';
  }
}

// WebAssembly SIMD (128-bit): a module whose one function uses i8x16.splat and i8x16.popcnt.
const SIMD_PROBE = Uint8Array.of(
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, // "\0asm", version 1
  0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7b, // type section: () -> v128
  0x03, 0x02, 0x01, 0x00, // function section: one function of type 0
  0x0a, 0x0a, 0x01, 0x08, 0x00, 0x41, 0x00, 0xfd, 0x0f, 0xfd, 0x62, 0x0b, // code: i32.const 0, i8x16.splat, i8x16.popcnt
);
function hasWasmSimd() {
  try {
    return WebAssembly.validate(SIMD_PROBE);
  } catch {
    return false;
  }
}

function hasWebGPU() {
  return typeof navigator !== 'undefined' && 'gpu' in navigator && !!navigator.gpu;
}

// 'yes' when navigator.gpu hands out an adapter, else 'no', 'no adapter' or 'timed out'. Like
// wgpu (and egui-wgpu, which also skips WebGPU outside a secure context): requestAdapter()
// without options.
async function webgpuAdapter() {
  if (!hasWebGPU() || window.isSecureContext === false) return 'no';
  let timer;
  try {
    const adapter = await Promise.race([
      navigator.gpu.requestAdapter(),
      new Promise((resolve) => {
        timer = setTimeout(() => resolve('timed out'), ADAPTER_TIMEOUT_MS);
      }),
    ]);
    if (adapter === 'timed out') return adapter;
    return adapter ? 'yes' : 'no adapter';
  } catch {
    return 'no adapter';
  } finally {
    clearTimeout(timer);
  }
}

function hasWebGL2() {
  try {
    const probe = document.createElement('canvas');
    const gl = window.WebGL2RenderingContext ? probe.getContext('webgl2') : null;
    // The probe would count against the site's few live contexts until collected (many-embed
    // pages): let it go at once.
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    return !!gl;
  } catch {
    return false;
  }
}

// The switch to WebGL2 made earlier in this session (its reason), else null.
function rememberedFallback() {
  try {
    return rememberedReason(sessionStorage.getItem(FALLBACK_KEY));
  } catch {
    return null;
  }
}

function rememberFallback(reason) {
  try {
    sessionStorage.setItem(FALLBACK_KEY, rememberText(reason));
    return rememberedFallback() !== null;
  } catch {
    return false; // No storage (sandboxed frame): reloading would only loop.
  }
}

let noteEl = null;
// One quiet line (not the status card): which backend, and why. Not over an embed: a course
// page of many would show it on each, again at every restart; the body and console keep it.
function showNote(text) {
  document.body.dataset.backendNote = text;
  console.info(`rotlab: ${text}`);
  if (figure?.embed) return;
  if (!noteEl) {
    noteEl = el('p');
    noteEl.id = 'rotlab-note';
    noteEl.setAttribute('role', 'status');
    document.body.append(noteEl);
  }
  noteEl.textContent = text;
  noteEl.hidden = false;
}

function hideNoteLater() {
  if (noteEl) {
    setTimeout(() => {
      noteEl.hidden = true;
    }, NOTE_MS);
  }
}

function shorten(text, max = 140) {
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

function capabilitySummary(webgpu, webgl2, bundle) {
  const yn = (v) => (v === undefined ? 'not checked' : typeof v === 'string' ? v : v ? 'yes' : 'no');
  const b = bundle ? ` · bundle: ${bundle}` : '';
  return `WebGPU: ${yn(webgpu)} · WebGL2: ${yn(webgl2)}${b} · ${navigator.userAgent}`;
}

// --- download with progress ------------------------------------------------------------------

class DownloadError extends Error {}

async function fetchWasm(url, onProgress) {
  let response;
  try {
    response = await fetch(url);
  } catch (err) {
    throw new DownloadError(`${url.pathname}: ${describe(err)}`);
  }
  if (!response.ok) {
    throw new DownloadError(`${url.pathname}: HTTP ${response.status} ${response.statusText}`.trim());
  }
  // Content-Length counts encoded bytes; with Content-Encoding the body we read is larger.
  const length = Number(response.headers.get('Content-Length')) || 0;
  const total = response.headers.get('Content-Encoding') ? 0 : length;
  const streamingOk =
    typeof WebAssembly.instantiateStreaming === 'function' &&
    (response.headers.get('Content-Type') || '').split(';')[0].trim() === 'application/wasm';

  if (!response.body || typeof response.body.getReader !== 'function') {
    return streamingOk ? response : await response.arrayBuffer();
  }

  const reader = response.body.getReader();
  let loaded = 0;
  const count = (chunk) => {
    loaded += chunk.byteLength;
    onProgress(loaded, total);
  };

  if (!streamingOk) {
    // Wrong MIME type (or no streaming compile): buffer it ourselves, then hand over bytes.
    const chunks = [];
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      count(value);
    }
    const bytes = new Uint8Array(loaded);
    let offset = 0;
    for (const chunk of chunks) {
      bytes.set(chunk, offset);
      offset += chunk.byteLength;
    }
    return bytes;
  }

  // Pass the bytes through a counting stream so the browser still compiles while downloading.
  const counted = new ReadableStream({
    async pull(controller) {
      const { done, value } = await reader.read();
      if (done) {
        controller.close();
        return;
      }
      count(value);
      controller.enqueue(value);
    },
    cancel(reason) {
      return reader.cancel(reason);
    },
  });
  return new Response(counted, {
    status: response.status,
    statusText: response.statusText,
    headers: response.headers,
  });
}

// A Response (served as application/wasm) compiles while it downloads; bytes compile at once.
function compileWasm(source) {
  return source instanceof Response ? WebAssembly.compileStreaming(source) : WebAssembly.compile(source);
}

// --- crash reporting after start --------------------------------------------------------------

function onCrash(err) {
  const body = document.body.dataset;
  if (body.appError) return;
  if (body.appPanic !== undefined) {
    // The app wrote its own panic message into the status card; just make sure it is visible.
    body.appError = 'crash';
    if (statusEl) statusEl.hidden = false;
    return;
  }
  if (!(err instanceof WebAssembly.RuntimeError)) return;
  showError(
    'crash',
    'rotlab stopped',
    'Something went wrong inside rotlab and it cannot go on. Reloading the page usually helps.',
    describe(err),
  );
}

// --- switching to WebGL2 when WebGPU fails ------------------------------------------------------

// Set while the app runs on WebGPU that the loader chose by itself (not forced by the link).
let fallbackArmed = false;
let switching = false;
let startCalledAt = 0;

function inFirstFrames() {
  const readyAt = performance.getEntriesByName('rotlab:first-frame')[0]?.startTime;
  return readyAt === undefined || performance.now() - readyAt < FIRST_FRAMES_MS;
}

// Reloads the page with the WebGL2-capable bundle (the hash keeps the view). False when it may
// not: forced by the link, already on WebGL2, or no sessionStorage to remember it by.
function switchToWebGL2(reason) {
  if (switching) return true;
  if (!fallbackArmed || document.body.dataset.appReady === 'webgl2') return false;
  if (!rememberFallback(reason)) return false;
  switching = true;
  fallbackArmed = false;
  document.body.dataset.backendSwitch = reason;
  console.info(`rotlab: WebGPU failed (${reason}); reloading with WebGL2`);
  started = false;
  showLoading('Switching to WebGL2…');
  location.reload();
  return true;
}

function watchFirstFrames() {
  const body = document.body;
  const check = () => {
    if (!fallbackArmed) return;
    if (body.dataset.gpuLost !== undefined && inFirstFrames()) {
      switchToWebGL2(`the graphics device was lost: ${shorten(body.dataset.gpuLost || 'no reason given', 80)}`);
    } else if (body.dataset.appPanic !== undefined && inFirstFrames()) {
      switchToWebGL2('rotlab stopped in its first frames on WebGPU');
    }
  };
  new MutationObserver(check).observe(body, { attributes: true, attributeFilter: ['data-gpu-lost', 'data-app-panic'] });
  let visibleMs = 0;
  let last = performance.now();
  const timer = setInterval(() => {
    const now = performance.now();
    const step = now - last;
    last = now;
    if (!fallbackArmed || body.dataset.appReady) {
      if (!fallbackArmed || !inFirstFrames()) clearInterval(timer);
      return;
    }
    if (document.visibilityState === 'visible' && body.dataset.offscreen !== '1') visibleMs += step;
    if (visibleMs >= FIRST_FRAME_TIMEOUT_MS) {
      clearInterval(timer);
      switchToWebGL2(`no picture within ${Math.round(FIRST_FRAME_TIMEOUT_MS / 1000)} s`);
    }
  }, 500);
}

// An uncaught error in the first frames on WebGPU (a panic aborts as a RuntimeError).
function errorInFirstFrames(err) {
  if (!fallbackArmed || !startCalledAt || !inFirstFrames()) return false;
  if (!(err instanceof WebAssembly.RuntimeError) && document.body.dataset.appPanic === undefined) return false;
  return switchToWebGL2('rotlab stopped in its first frames on WebGPU');
}

window.addEventListener('error', (event) => {
  if (errorInFirstFrames(event.error)) return;
  if (started) onCrash(event.error);
});
window.addEventListener('unhandledrejection', (event) => {
  if (errorInFirstFrames(event.reason)) return;
  if (started) onCrash(event.reason);
});

// --- main -------------------------------------------------------------------------------------

// Sight, live slots, posters, release and restart: web/figure.js. An embed starts only when
// first near the viewport and a live slot is free, so a course page with many embeds neither
// starts them all at once nor holds more GPU contexts than the browser keeps.
let figure = null;

async function main() {
  mark('rotlab:loader');
  // A deck link is read (inflated, or fetched) while the wasm downloads.
  installDeckReader();
  if (!canvas || !(canvas instanceof HTMLCanvasElement)) {
    showError('start', 'rotlab could not start', 'The page has no <canvas id="rotlab-canvas">.');
    return;
  }
  figure = new Figure({ canvas });

  const wasm = wasmSupport();
  if (wasm !== 'ok') {
    showError(
      'no-wasm',
      'rotlab cannot run here',
      wasm === 'missing'
        ? 'rotlab needs WebAssembly, which this browser does not provide or has switched off. ' +
            'Please use a current version of Chrome, Edge, Firefox or Safari.'
        : "This page blocks WebAssembly: its Content-Security-Policy needs 'wasm-unsafe-eval' in script-src.",
      capabilitySummary(hasWebGPU(), undefined),
    );
    return;
  }

  // Which bundle and backend: web/policy.js decides, from what the browser offers.
  const forced = hashBackend(location.hash);
  const built = pageBundles();
  const choice = await chooseBundle({
    userAgent: navigator.userAgent,
    forced,
    remembered: forced ? null : rememberedFallback(),
    simd: hasWasmSimd(),
    built,
    webgl2: hasWebGL2,
    adapter: webgpuAdapter,
  });
  const { webgpu, webgl2 } = choice;
  if (!choice.ok && choice.reason === 'forced-webgpu') {
    showError(
      'no-gpu',
      'rotlab cannot draw with WebGPU here',
      `The link asks for WebGPU (backend=webgpu), and this browser gives no WebGPU adapter (${webgpu}). ` +
        'Without backend=webgpu in the address rotlab chooses a backend that works.',
      capabilitySummary(webgpu, webgl2),
    );
    return;
  }
  if (!choice.ok && choice.error === 'no-gpu') {
    showError(
      'no-gpu',
      'rotlab cannot draw here',
      choice.reason === 'forced-webgl2'
        ? 'The link asks for WebGL2 (backend=webgl2), and this browser offers no WebGL2 right now. ' +
            'Without backend=webgl2 in the address rotlab also tries WebGPU.'
        : 'rotlab draws with WebGPU or WebGL2, and this browser offers neither right now. ' +
            'Turning on hardware acceleration in the browser settings, updating the graphics driver, ' +
            'or trying another browser usually helps.',
      capabilitySummary(webgpu, webgl2),
    );
    return;
  }
  if (!choice.ok) {
    showError(
      'no-wasm',
      'rotlab cannot run here',
      'This copy of rotlab was built for quick local testing (web/build.sh --serve) and has no ' +
        'bundle for a browser without WebAssembly SIMD. Build the full page with `bash web/build.sh`, ' +
        'or use a current version of Chrome, Edge, Firefox or Safari.',
      capabilitySummary(webgpu, webgl2, `none of ${built.join(', ')}`),
    );
    return;
  }
  const body = document.body.dataset;
  body.backendChoice = choice.backend;
  body.backendWhy = choice.why;
  if (choice.note) showNote(choice.note);
  const bundle = bundleUrls(choice.bundle);
  const { startWith } = choice;
  showLoading('Loading rotlab…');
  // Nothing is downloaded before this figure is in sight with a live slot (web/slots.js).
  await figure.live(choice.backend);
  mark('rotlab:bundle');

  // The wasm is compiled as it streams in (`compileStreaming` on the response, as soon as its
  // headers are there), while the JS glue downloads beside it: neither waits for the other, and
  // `init` then only instantiates the compiled module.
  const wasmResponse = fetchWasm(bundle.wasm, (loaded, total) => {
    if (total > 0) {
      showLoading(`Loading rotlab… ${Math.min(100, Math.floor((100 * loaded) / total))}%`, loaded / total);
    } else {
      showLoading(`Loading rotlab… ${formatMB(loaded)}`);
    }
  });
  const wasmModule = wasmResponse.then(compileWasm).then((module) => {
    mark('rotlab:compiled');
    return module;
  });
  wasmModule.catch(() => {}); // awaited below; a failed download is reported as such first
  let app;
  try {
    [, app] = await Promise.all([wasmResponse, import(bundle.js.href)]);
  } catch (err) {
    figure.dropSlot();
    showError(
      'download',
      'rotlab could not be loaded',
      'Downloading the app failed. Please check the connection and reload the page.',
      describe(err),
    );
    return;
  }

  showLoading('Starting rotlab…');
  const slow = setTimeout(() => {
    showLoading('Starting rotlab… (this can take a while without a hardware GPU)');
  }, SLOW_START_MS);

  try {
    await app.default({ module_or_path: await wasmModule });
    mark('rotlab:init');
    await figure.firstVisible;
    // Without an adapter (or on WebGL2 by choice) wgpu does not ask again (src/web.rs).
    fallbackArmed = choice.armFallback;
    startCalledAt = performance.now();
    if (fallbackArmed) watchFirstFrames();
    await app.start(canvas, startWith);
  } catch (err) {
    clearTimeout(slow);
    if (switching) return;
    figure.dropSlot();
    // The device request failed (or the app stopped while starting): WebGL2 may still work.
    // src/web.rs says what failed in `data-start-error` (older bundles: only in the error's text).
    const detail = startErrorDetail(document.body.dataset.startError, describe(err));
    const panicked = document.body.dataset.appPanic !== undefined;
    if (switchToWebGL2(panicked ? 'rotlab stopped while starting on WebGPU' : `WebGPU did not start: ${shorten(detail, 100)}`)) {
      return;
    }
    if (document.body.dataset.appPanic !== undefined) {
      onCrash(err);
      return;
    }
    showError(
      'start',
      'rotlab could not start',
      [
        describe(err),
        'rotlab needs WebGPU or WebGL2. Turning on hardware acceleration in the browser settings, ' +
          'updating the graphics driver, or trying another browser usually helps.',
      ],
      capabilitySummary(webgpu, webgl2, bundle.name),
    );
    return;
  }
  clearTimeout(slow);
  if (switching) return;
  started = true;
  quietTextAgent(canvas);
  if (document.body.dataset.appPanic === undefined) hideStatus();
  hideNoteLater();
}

main().catch((err) => {
  showError('start', 'rotlab could not start', describe(err));
});
