// rotlab's bundle and backend policy (ES module, no DOM): which of the page's bundles to load and
// which backend to ask for, and why, from what the browser offers. web/loader.js gathers the
// inputs (user agent, the hash, sessionStorage, probes) and acts on the answer; the table tests
// (tests/e2e/policy.test.mjs, `node --test`, no browser) cover every case.
//
// The bundle names live here and nowhere else: web/build.sh reads them from BUNDLE_NAMES below
// (one `role: 'name'` per line), the e2e tests import them.
//
// The policy ("never a black screen"): by what has been shown to work, not by navigator.gpu
// alone. `backend=webgpu|webgl2` in the URL hash forces one (no automatic switch then). Else a
// switch to WebGL2 remembered for this session (the loader's reload after WebGPU failed). Else
// WebKit/Safari (every iOS browser too) gets WebGL2: Safari 26's WebGPU draws black with
// wgpu/egui. Else WebGPU when navigator.gpu gives an adapter, else WebGL2. Without WebGL2 where
// WebGL2 was chosen (and not forced), WebGPU is tried after all. The WebGL2-capable bundle's
// no-SIMD build serves browsers without WebAssembly SIMD; the WebGL2-capable bundle stands in for
// the WebGPU-only one where a build lacks that (a `web/build.sh --serve` build).

export const BUNDLE_NAMES = Object.freeze({
  webgpu: 'rotlab',
  webgl: 'rotlab-webgl',
  webglNoSimd: 'rotlab-webgl-nosimd',
});
// Every bundle, in build order (what a build without <meta name="rotlab-bundles"> has).
export const ALL_BUNDLES = Object.freeze(Object.values(BUNDLE_NAMES));

// The bundle's two files, relative to index.html.
export function bundleFiles(name) {
  return { js: `${name}.js`, wasm: `${name}_bg.wasm` };
}

// sessionStorage key of the remembered switch to WebGL2.
export const FALLBACK_KEY = 'rotlab-backend';

// WebKit: Safari on macOS, iOS and iPadOS (whose desktop mode says "Macintosh"), every iOS
// browser (CriOS, FxiOS, EdgiOS run on WebKit), Epiphany/WebKitGTK. Chromium-based browsers and
// Firefox also say AppleWebKit or like Gecko, but name themselves (HeadlessChrome too).
export function isWebKit(ua) {
  return /AppleWebKit\//.test(ua || '') && !/(Chrome|Chromium|Edg|Firefox)\//.test(ua || '');
}

// `backend=webgpu|webgl2` in a URL hash (shared/spec/rotations.md), else null.
export function hashBackend(hash) {
  for (const part of String(hash || '').replace(/^#/, '').split('&')) {
    const eq = part.indexOf('=');
    if (eq < 0 || part.slice(0, eq) !== 'backend') continue;
    let value = part.slice(eq + 1);
    try {
      value = decodeURIComponent(value);
    } catch {
      // Keep it as written.
    }
    value = value.trim().toLowerCase();
    if (value === 'webgpu' || value === 'webgl2') return value;
  }
  return null;
}

// The remembered switch's reason, from sessionStorage's text under FALLBACK_KEY, else null.
export function rememberedReason(text) {
  try {
    const saved = JSON.parse(text || 'null');
    return saved && saved.backend === 'webgl2' ? String(saved.reason || 'WebGPU failed') : null;
  } catch {
    return null;
  }
}

// What sessionStorage keeps for a switch to WebGL2.
export function rememberText(reason) {
  return JSON.stringify({ backend: 'webgl2', reason });
}

// The bundle names of <meta name="rotlab-bundles" content="…"> (null: no tag = every bundle).
export function builtBundles(content) {
  const names = content == null ? [] : String(content).split(/[\s,]+/).filter(Boolean);
  return names.length ? names : [...ALL_BUNDLES];
}

// The choice. Inputs:
//   userAgent   navigator.userAgent
//   forced      hashBackend(location.hash): 'webgpu' | 'webgl2' | null
//   remembered  rememberedReason(…): the reason of this session's switch to WebGL2, or null
//   simd        WebAssembly SIMD validates
//   built       builtBundles(…): the bundles this build has
//   webgl2      () => boolean: can a canvas give a WebGL2 context (asked only when needed)
//   adapter     async () => 'yes' | 'no' | 'no adapter' | 'timed out': navigator.gpu's
//               requestAdapter() ('no': no navigator.gpu or not a secure context), asked only
//               when needed
// Returns { ok: true, backend: 'webgpu' | 'webgl2', why: 'forced' | 'switched' | 'webkit' |
// 'adapter' | 'no-adapter', bundle (a name), startWith (what `start` is told: true, false = leave
// WebGPU out of wgpu's instance, undefined = the adapter request timed out), armFallback (switch
// to WebGL2 when WebGPU fails in the first frames), note (the quiet line, or null), webgpu,
// webgl2 (what the probes said; 'not asked' / undefined when not asked) }, or { ok: false, error:
// 'no-gpu' | 'no-wasm', reason: 'forced-webgpu' | 'forced-webgl2' | 'neither' | 'no-bundle',
// webgpu, webgl2 }.
export async function chooseBundle({ userAgent, forced = null, remembered = null, simd, built = ALL_BUNDLES, webgl2: probeWebGL2, adapter }) {
  let webgl2Seen;
  const webgl2Probe = () => {
    if (webgl2Seen === undefined) webgl2Seen = !!probeWebGL2();
    return webgl2Seen;
  };
  if (forced) remembered = null;
  let why = forced ? 'forced' : remembered ? 'switched' : isWebKit(userAgent) ? 'webkit' : null;
  let webgpu;
  let webgl2;
  if (forced === 'webgl2' || (why && why !== 'forced')) {
    webgpu = 'not asked';
    webgl2 = webgl2Probe();
    // Nothing else to draw with: let WebGPU try after all, unless the link said WebGL2.
    if (!webgl2 && forced !== 'webgl2') why = null;
  }
  if (!why || forced === 'webgpu') {
    webgpu = await adapter();
    webgl2 = webgpu === 'yes' ? undefined : webgl2Probe();
    if (!why) why = webgpu === 'yes' ? 'adapter' : 'no-adapter';
  }
  const wantWebGL2 = forced === 'webgl2' || why === 'switched' || why === 'webkit' || webgpu !== 'yes';
  if (forced === 'webgpu' && webgpu !== 'yes') return { ok: false, error: 'no-gpu', reason: 'forced-webgpu', webgpu, webgl2 };
  if (wantWebGL2 ? !webgl2 : webgpu !== 'yes') {
    return { ok: false, error: 'no-gpu', reason: forced === 'webgl2' ? 'forced-webgl2' : 'neither', webgpu, webgl2 };
  }
  // Every browser with WebGPU has SIMD; the no-SIMD bundle still has WebGPU for any that has not.
  const wanted = !simd
    ? [BUNDLE_NAMES.webglNoSimd]
    : wantWebGL2
      ? [BUNDLE_NAMES.webgl]
      : [BUNDLE_NAMES.webgpu, BUNDLE_NAMES.webgl];
  const bundle = wanted.find((b) => built.includes(b));
  if (!bundle) return { ok: false, error: 'no-wasm', reason: 'no-bundle', webgpu, webgl2 };
  let note = null;
  if (why === 'switched') note = `Drawing with WebGL2: WebGPU did not work here (${remembered}).`;
  // 'no' = no navigator.gpu (or not a secure context): nothing to say about an adapter.
  else if (why === 'no-adapter' && webgpu !== 'no') {
    note = `Drawing with WebGL2: WebGPU gave no adapter here${webgpu === 'timed out' ? ' (timed out)' : ''}.`;
  }
  // false leaves WebGPU out of wgpu's instance (src/web.rs), so the WebGL2-capable bundle does not
  // take WebGPU by itself; undefined: the adapter request timed out, wgpu may try again.
  const startWith = wantWebGL2 ? (webgpu === 'timed out' ? undefined : false) : true;
  return {
    ok: true,
    backend: wantWebGL2 ? 'webgl2' : 'webgpu',
    why,
    bundle,
    startWith,
    armFallback: startWith !== false && forced !== 'webgpu',
    note,
    webgpu,
    webgl2,
  };
}

// The reason a failed start gives for switching to WebGL2: the app's own detail (src/web.rs sets
// `data-start-error` on <body> when `start` fails), else the error's text.
export function startErrorDetail(startError, described) {
  const text = startError !== undefined && startError !== null && startError !== '' ? String(startError) : String(described || '');
  // A JsValue's Debug text (wasm-bindgen): `JsValue(OperationError: …\n<stack>)`.
  return text.replace(/^JsValue\((.*)\)$/s, '$1').split('\n')[0];
}
