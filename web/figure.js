// One figure's life on a course page of many (shared/spec/rotations.md, "Many embeds on one
// page"): when it is in sight, when it may hold a GPU context (a live slot, web/slots.js), the
// picture it shows while it holds none (its poster), how it lets go and how it comes back.
//
// - In sight: the IntersectionObserver (150 px margin), reveal.js's `slide:start` /
//   `slide:stop` messages, and the tab's visibility. Out of sight the body says
//   `data-offscreen="1"` and the app draws no frames; `rotlab:visibility` wakes it.
// - `data-rotlab-live="1"` while this document holds a slot (and so a GPU context), else "0".
// - The poster, over the canvas until the first frame: the figure's own last frame where this
//   frame kept one (sessionStorage), else the build's poster of its link (posters/index.json,
//   written by `rotlab posters`), else a skeleton (the scene's title over the shape of its view),
//   never a spinner; it fades to the live view at its first frame. The app hands over a
//   screenshot when asked (`rotlab:capture` → `window.rotlabImage`), a moment after its first frame
//   and whenever it leaves sight.
// - Released (another embed in view needed the slot): the document reloads into poster mode, as
//   wasm memory cannot shrink otherwise. It keeps its state: the hash (the app keeps it current),
//   the poster, and what the hash does not hold (the app's `:extra`, the answer being typed).
//   Back in sight it takes a slot and starts where it was.
// - A lost context or device, or a crash, after the first frames of an embed: the poster with a
//   quiet line, and a restart when in sight, at most MAX_RESTARTS times in a row; then a sentence
//   says why it cannot go on.
// What a frame keeps is under one sessionStorage key, `rotlab-figure:<window.name>`: the frame's
// name survives its own reloads, and nothing else is per frame.

import { CHANNEL, Slots, isPhone, slotCap } from './slots.js';

const KEY_PREFIX = 'rotlab-figure:';
const MAX_RESTARTS = 3;
// A figure that has run this long without a fault has its restart count cleared.
const HEALTHY_MS = 30000;
// The poster taken after the first frame waits for the scene to settle.
const FIRST_POSTER_MS = 1200;
const POSTER_QUALITY = 0.82;
// The poster's fade to the live view (style.css's transition is a little shorter).
const FADE_MS = 200;

function storage() {
  try {
    return window.sessionStorage;
  } catch {
    return null; // a sandboxed frame: no poster kept, no extra state; it still works
  }
}

function frameName() {
  let name = window.name;
  if (!name) {
    name = `rotlab-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`;
    try {
      window.name = name;
    } catch {
      // Cannot name the frame: its record lasts only as long as this document.
    }
  }
  return name;
}

// The build's poster for a link: its hash's keys sorted (the same rule as `rotlab posters`),
// without `backend` (the picture does not depend on it).
export function posterKey(hash) {
  return String(hash || '')
    .replace(/^#/, '')
    .split('&')
    .filter((kv) => kv && !kv.startsWith('backend='))
    .sort()
    .join('&');
}

// In a reveal.js presentation (its `slide:start` tells an embed it is on a slide), a clicker's
// keys pressed while the embed has focus move the presentation, not the embed: PageDown and
// PageUp go to reveal.js as its postMessage API's `next` / `prev` before the app sees them.
function forwardClickerKeys() {
  const methods = { PageDown: 'next', PageUp: 'prev' };
  window.addEventListener(
    'keydown',
    (e) => {
      const method = methods[e.key];
      if (!method || e.altKey || e.ctrlKey || e.metaKey) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      window.parent.postMessage(JSON.stringify({ method }), '*');
    },
    true,
  );
}

// An embed takes no focus until the student uses it. eframe focuses its text agent as it
// starts; in a frame that would take the keyboard from the course page around it (its
// scrolling, reveal.js's arrow keys, a presenter's clicker) every time an embed starts or
// restarts. The first press or key inside the frame (which a Tab into it also brings) gives
// focus back to eframe.
function leaveFocusAlone() {
  const proto = HTMLElement.prototype;
  const focus = proto.focus;
  proto.focus = function () {};
  const use = () => {
    proto.focus = focus;
    for (const type of USE_EVENTS) window.removeEventListener(type, use, true);
  };
  for (const type of USE_EVENTS) window.addEventListener(type, use, true);
}
const USE_EVENTS = ['pointerdown', 'keydown', 'touchstart', 'focusin'];

export class Figure {
  constructor({ canvas, body = document.body, embed = window !== window.top }) {
    this.canvas = canvas;
    this.body = body;
    this.embed = embed;
    this.key = `${KEY_PREFIX}${frameName()}`;
    this.store = storage();
    this.record = this.read();
    if (typeof this.record.link !== 'string') {
      this.record.link = location.hash;
      this.save();
    }
    this.inView = false;
    this.slideShown = true;
    this.slots = null;
    this.ready = false;
    this.lostAt = null;
    this.restartArmed = false;
    this.posterEl = null;
    // Which poster request is the latest (an image loading or decoding late is dropped).
    this.posterToken = 0;
    this.noteEl = null;
    this.body.dataset.rotlabFigure = this.key;
    this.body.dataset.rotlabLive = '0';
    this.showPoster();
    this.firstVisible = new Promise((resolve) => {
      this.markVisible = resolve;
    });
    this.watchSight();
    this.watchApp();
    if (this.embed) leaveFocusAlone();
  }

  read() {
    try {
      const r = JSON.parse(this.store?.getItem(this.key) || 'null');
      return r && typeof r === 'object' ? r : {};
    } catch {
      return {};
    }
  }

  save() {
    try {
      this.store?.setItem(this.key, JSON.stringify(this.record));
    } catch {
      // Full storage: drop the picture, keep the rest.
      try {
        delete this.record.poster;
        this.store?.setItem(this.key, JSON.stringify(this.record));
      } catch {
        // Nothing kept; a restart shows the skeleton.
      }
    }
  }

  // --- the poster ---------------------------------------------------------------------------

  showPoster() {
    if (!this.posterEl) {
      this.posterEl = document.createElement('div');
      this.posterEl.id = 'rotlab-poster';
      this.posterEl.setAttribute('aria-hidden', 'true');
      // Before the canvas: eframe puts its text agent right after it (loader.js quietTextAgent).
      this.canvas.before(this.posterEl);
    }
    clearTimeout(this.fadeTimer);
    this.posterEl.classList.remove('rotlab-fade');
    this.posterEl.hidden = false;
    if (this.record.poster) {
      if (this.posterEl.dataset.kind !== 'kept') this.posterKept(this.record.poster);
    } else if (!this.posterEl.dataset.kind) {
      this.skeleton();
      this.buildPoster();
    }
  }

  // Puts `node` (an <img> loaded, a canvas drawn) up as the poster of `kind`; the one before
  // stays until then. `data-ready` on the poster says a picture is up (tests read it).
  posterShow(node, kind) {
    this.posterEl.replaceChildren(node);
    this.posterEl.dataset.kind = kind;
    this.posterEl.dataset.ready = '1';
    this.body.dataset.rotlabPoster = kind;
  }

  // The build's poster file of this link.
  posterImage(src, kind) {
    const token = ++this.posterToken;
    const img = new Image();
    img.alt = '';
    img.decoding = 'async';
    img.onload = () => {
      if (token === this.posterToken) this.posterShow(img, kind);
    };
    img.src = src;
  }

  // A canvas (or ImageBitmap) copied onto a canvas of the poster's own.
  posterCanvas(source, kind) {
    this.posterToken++;
    const canvas = document.createElement('canvas');
    canvas.width = source.width;
    canvas.height = source.height;
    canvas.getContext('2d')?.drawImage(source, 0, 0);
    this.posterShow(canvas, kind);
  }

  // The poster kept in storage, a data: URL. A course page's CSP (`img-src 'self'`) may refuse
  // it as an image's source, so it is decoded from its bytes (createImageBitmap reads a Blob:
  // nothing is loaded) and drawn.
  async posterKept(url) {
    const token = ++this.posterToken;
    try {
      const comma = url.indexOf(',');
      const type = /^data:([^;,]+)/.exec(url)?.[1] || 'image/webp';
      const bytes = Uint8Array.from(atob(url.slice(comma + 1)), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type }));
      if (token === this.posterToken) this.posterCanvas(bitmap, 'kept');
      bitmap.close();
    } catch {
      // An unreadable record: the skeleton and the build's poster instead.
      if (token === this.posterToken && !this.posterEl.dataset.kind) {
        this.skeleton();
        this.buildPoster();
      }
    }
  }

  // The scene's title over the shape of its view: what the figure is about, before any picture.
  skeleton() {
    const scene = new URLSearchParams(location.hash.replace(/^#/, '')).get('scene') || 'slerp';
    const title = document.createElement('p');
    title.className = 'rotlab-skeleton-title';
    title.textContent = scene.replace(/-/g, ' ');
    const view = document.createElement('div');
    view.className = 'rotlab-skeleton-view';
    this.posterToken++;
    this.posterShow(title, 'skeleton');
    this.posterEl.append(view);
    fetch(new URL('../scenes.json', import.meta.url))
      .then((r) => (r.ok ? r.json() : []))
      .then((list) => {
        const info = Array.isArray(list) ? list.find((s) => s.name === scene) : null;
        if (info?.title) title.textContent = info.title;
      })
      .catch(() => {});
  }

  // The build's picture of this link (light or dark, 1× or 2×), where it made one.
  // The view as it is now first, else the link the frame was opened with (a playing or dragged
  // figure has moved on from it, but it is still its figure).
  buildPoster() {
    const dark = window.matchMedia?.('(prefers-color-scheme: dark)').matches;
    const scale = (window.devicePixelRatio || 1) > 1.25 ? 2 : 1;
    const variant = `${dark ? 'dark' : 'light'}@${scale}x`;
    fetch(new URL('../posters/index.json', import.meta.url))
      .then((r) => (r.ok ? r.json() : null))
      .then((index) => {
        const of = (hash) => index?.posters?.[posterKey(hash)]?.[variant];
        const file = of(location.hash) || of(this.record.link);
        if (file && this.posterEl.dataset.kind === 'skeleton' && !this.ready) {
          this.posterImage(new URL(`../posters/${file}`, import.meta.url).href, 'built');
        }
      })
      .catch(() => {});
  }

  // At the first frame the live view is drawn under it already: the poster fades out over it
  // (at once where the student asked for reduced motion, style.css).
  hidePoster() {
    const el = this.posterEl;
    if (!el || el.hidden) return;
    el.classList.add('rotlab-fade');
    clearTimeout(this.fadeTimer);
    this.fadeTimer = setTimeout(() => {
      el.hidden = true;
      el.classList.remove('rotlab-fade');
    }, FADE_MS);
  }

  // Asks the app for its current frame (it answers through `window.rotlabImage`).
  capture() {
    if (!this.ready) return;
    if (!this.posterDue) {
      this.posterDue = new Promise((resolve) => {
        this.posterCame = resolve;
      });
    }
    window.dispatchEvent(new Event('rotlab:capture'));
  }

  // The app's pictures (src/web.rs `page_image`): `rgba` is a view of wasm memory, copied
  // here at once. "png": Export PNG's file, downloaded as `name`; "poster": this figure's.
  image(purpose, name, w, h, rgba) {
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('no 2-D canvas');
    ctx.putImageData(new ImageData(new Uint8ClampedArray(rgba), w, h), 0, 0);
    if (purpose === 'poster') {
      this.keepPoster(canvas);
      return;
    }
    canvas.toBlob((blob) => {
      if (!blob) return console.error(`rotlab: saving ${name} failed: the browser encoded nothing`);
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = name;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 0);
    }, 'image/png');
  }

  keepPoster(source) {
    this.posterCame?.();
    this.posterDue = null;
    // At most twice the CSS size: a sharp poster, a small record.
    const rect = this.canvas.getBoundingClientRect();
    const scale = Math.min(1, (2 * Math.max(1, rect.width)) / source.width);
    let canvas = source;
    if (scale < 1) {
      canvas = document.createElement('canvas');
      canvas.width = Math.round(source.width * scale);
      canvas.height = Math.round(source.height * scale);
      canvas.getContext('2d')?.drawImage(source, 0, 0, canvas.width, canvas.height);
    }
    let url = canvas.toDataURL('image/webp', POSTER_QUALITY);
    // Safari encodes no WebP (it hands back PNG): JPEG is a fifth of that.
    if (!url.startsWith('data:image/webp')) url = canvas.toDataURL('image/jpeg', POSTER_QUALITY);
    this.record.poster = url;
    this.record.hash = location.hash;
    this.record.at = Date.now();
    this.save();
    this.posterCanvas(canvas, 'kept');
    if (this.ready) this.posterEl.hidden = true;
  }

  // --- sight --------------------------------------------------------------------------------

  watchSight() {
    let intersecting = typeof IntersectionObserver !== 'function';
    const update = () => {
      const inView = intersecting && this.slideShown && document.visibilityState !== 'hidden';
      if (inView === this.inView) return;
      this.inView = inView;
      if (inView) {
        delete this.body.dataset.offscreen;
        this.markVisible();
        window.dispatchEvent(new Event('rotlab:visibility'));
        if (this.restartArmed) this.restart();
      } else {
        this.body.dataset.offscreen = '1';
        this.capture();
      }
      this.slots?.see(inView);
    };
    this.updateSight = update;
    if (intersecting) {
      update(); // no IntersectionObserver: always in sight
    } else {
      new IntersectionObserver(
        (entries) => {
          for (const entry of entries) intersecting = entry.isIntersecting;
          update();
        },
        { rootMargin: '150px' },
      ).observe(this.canvas);
    }
    document.addEventListener('visibilitychange', update);
    // reveal.js tells the iframes of a slide when it is shown and left.
    window.addEventListener('message', (event) => {
      if (event.data === 'slide:start' || event.data === 'slide:stop') {
        this.slideShown = event.data === 'slide:start';
        if (!this.inReveal && event.source === window.parent) {
          this.inReveal = true;
          forwardClickerKeys();
        }
        update();
      }
    });
  }

  // --- the slot -----------------------------------------------------------------------------

  // Resolves once this figure may hold a GPU context: in sight, with a slot.
  async live(backend) {
    const locks = typeof navigator !== 'undefined' ? navigator.locks : null;
    let channel = null;
    try {
      channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    } catch {
      channel = null;
    }
    this.slots = new Slots({
      cap: slotCap({ backend, phone: isPhone(window) }),
      locks: locks && typeof locks.request === 'function' ? locks : null,
      channel,
      id: this.key,
      onRelease: () => this.release('another figure in view needed the slot'),
    });
    this.slots.see(this.inView);
    const slot = await this.slots.acquire();
    this.body.dataset.rotlabLive = '1';
    this.body.dataset.rotlabSlot = String(slot);
    return slot;
  }

  // Gives the slot back without a picture change (the start failed).
  dropSlot() {
    this.slots?.drop();
    this.body.dataset.rotlabLive = '0';
  }

  // Lets go of the GPU context and the wasm memory: the document reloads into poster mode.
  async release(why) {
    // A poster asked for as it left sight is a frame or two away: wait for it, briefly.
    if (this.posterDue) await Promise.race([this.posterDue, new Promise((r) => setTimeout(r, 500))]);
    this.record.released = why;
    this.record.hash = location.hash;
    this.save();
    this.ready = false;
    this.showPoster();
    this.body.dataset.rotlabLive = '0';
    console.info(`rotlab: released (${why})`);
    location.reload();
  }

  // --- the app's life -----------------------------------------------------------------------

  watchApp() {
    window.rotlabImage = (...args) => this.image(...args);
    // The reader's theme changed: a kept poster is of the other theme. A live figure takes a
    // new one; one showing a poster shows the build's of the new theme instead.
    window.matchMedia?.('(prefers-color-scheme: dark)').addEventListener?.('change', () => {
      if (this.ready) {
        this.capture();
        return;
      }
      delete this.record.poster;
      this.save();
      delete this.posterEl.dataset.kind;
      this.showPoster();
    });
    const seen = new Set();
    const check = () => {
      const d = this.body.dataset;
      if (d.appReady && !this.ready) this.onReady();
      if (d.backendSwitch !== undefined) return; // the loader reloads with WebGL2 instead
      if (d.gpuLost !== undefined && !seen.has('lost')) {
        seen.add('lost');
        this.lost(`the graphics device was lost: ${d.gpuLost || 'no reason given'}`);
      }
      if (d.appPanic !== undefined && !seen.has('panic')) {
        seen.add('panic');
        this.lost('rotlab stopped');
      }
    };
    new MutationObserver(() => setTimeout(check, 50)).observe(this.body, {
      attributes: true,
      attributeFilter: ['data-app-ready', 'data-gpu-lost', 'data-app-panic', 'data-backend-switch'],
    });
    this.canvas.addEventListener('webglcontextlost', () => setTimeout(() => this.lost('the WebGL context was lost'), 50));
  }

  onReady() {
    this.ready = true;
    this.hidePoster();
    if (this.record.released) {
      delete this.record.released;
      this.save();
    }
    setTimeout(() => this.capture(), FIRST_POSTER_MS);
    setTimeout(() => {
      if (this.ready && !this.lostAt && this.record.restarts) {
        delete this.record.restarts;
        this.save();
      }
    }, HEALTHY_MS);
  }

  // A fault after the start. In an embed: the poster and a quiet line, and a restart when in
  // sight; the full page keeps the loader's and the app's own message.
  lost(why) {
    if (!this.embed || this.lostAt || this.body.dataset.backendSwitch !== undefined) return;
    if (!this.ready) return; // before the first frame the loader's own fallback and messages apply
    this.lostAt = Date.now();
    this.ready = false;
    this.body.dataset.rotlabLive = '0';
    this.showPoster();
    const tries = (this.record.restarts || 0) + 1;
    if (tries > MAX_RESTARTS) {
      this.note(`This figure stopped ${MAX_RESTARTS} times (${why}) and cannot go on here. Reloading the page may help.`);
      this.body.dataset.rotlabFault = 'gave-up';
      return;
    }
    this.record.restarts = tries;
    this.save();
    this.body.dataset.rotlabFault = why;
    // The app's own card (a reload hint) would cover the poster: this figure restarts itself.
    const status = document.getElementById('rotlab-status');
    if (status) status.hidden = true;
    this.note(`Graphics stopped (${why}); restarting…`);
    this.restartArmed = true;
    if (this.inView) setTimeout(() => this.restart(), 600);
  }

  restart() {
    this.restartArmed = false;
    this.release('restart after a fault');
  }

  note(text) {
    if (!this.noteEl) {
      this.noteEl = document.createElement('p');
      this.noteEl.id = 'rotlab-figure-note';
      this.noteEl.setAttribute('role', 'status');
      this.posterEl.after(this.noteEl);
    }
    this.noteEl.textContent = text;
  }
}
