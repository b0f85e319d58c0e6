// Live slots: how many rotlab documents of one origin hold a GPU context at once, and which
// (shared/spec/rotations.md, "Many embeds on one page"). A module without DOM:
// tests/e2e/slots.test.mjs runs it in Node against a fake of navigator.locks.
//
// Why: every frame of one site shares one GPU process and its live WebGL contexts (16 in
// Chromium, 8 on Android, 16 in Safari); past that the browser silently loses the oldest, and the
// embed a student scrolled past is blank when they come back. So the embeds agree among
// themselves, and never leave it to the browser.
//
// How they agree:
// - A slot is a Web Lock, `rotlab-slot-0` … `rotlab-slot-<cap-1>`. A live document holds one for
//   its whole life: a reload, a close or a crash frees it, so a slot can never leak.
// - A document in view with no slot free asks on the BroadcastChannel `rotlab-slots`
//   (`need`); every live document out of view offers its slot with the time it was last seen
//   (`offer`); the asker picks the least recently seen and asks it to let go (`release`), then
//   waits for that lock. A document in view is never asked, and one asked turns the request
//   down by staying silent if it has come back into view meanwhile (the asker then asks again).
// - Leaving view says `left`, so an asker that found every slot in view asks again at once.
// Times are `Date.now()` (the documents' performance clocks have different origins).

export const CHANNEL = 'rotlab-slots';
export const LOCK_PREFIX = 'rotlab-slot-';

// The live cap: 8 on WebGPU; on WebGL2 6, or 4 on a phone (Android Chrome keeps only 8
// contexts, and the page itself or another tab may hold some).
export function slotCap({ backend, phone }) {
  if (backend === 'webgpu') return 8;
  return phone ? 4 : 6;
}

// A phone: a coarse pointer and a small screen. `win`: the window (or a stand-in in tests).
export function isPhone(win) {
  try {
    const coarse = !!win.matchMedia?.('(pointer: coarse)').matches;
    return coarse && Math.min(win.screen.width, win.screen.height) <= 600;
  } catch {
    return false;
  }
}

export class Slots {
  // `locks`: navigator.locks (null: no agreement possible; every document goes live at once, as
  // before slots). `channel`: a BroadcastChannel (null: no one can be asked to let go; an asker
  // waits for a free slot). `onRelease`: called once when this document is asked to let go
  // (it reloads into poster mode, which frees the lock).
  constructor({ cap, locks, channel, id, onRelease, now = () => Date.now(), offerMs = 150, waitMs = 5000, retryMs = 2000 }) {
    Object.assign(this, { cap, locks, channel, id, onRelease, now, offerMs, waitMs, retryMs });
    this.inView = false;
    this.lastSeen = 0;
    this.slot = -1;
    this.releasing = false;
    this.offers = null;
    this.wake = null;
    this.acquiring = null;
    this.unlock = null;
    if (channel) channel.onmessage = (event) => this.onMessage(event.data);
  }

  get live() {
    return this.slot >= 0;
  }

  post(msg) {
    try {
      this.channel?.postMessage({ ...msg, from: this.id });
    } catch {
      // A closed channel: nobody to tell.
    }
  }

  // In view (true) or out of it (false): the IntersectionObserver, reveal.js's slide messages
  // and the tab's visibility, combined by the caller.
  see(inView) {
    const was = this.inView;
    this.inView = inView;
    if (inView || was) this.lastSeen = this.now();
    if (was && !inView) this.post({ type: 'left' });
    this.poke();
  }

  poke() {
    const wake = this.wake;
    this.wake = null;
    wake?.();
  }

  // Resolves with the slot's number once this document holds one: at once where a slot is free,
  // else after asking; it waits while out of view.
  acquire() {
    if (!this.acquiring) this.acquiring = this.run();
    return this.acquiring;
  }

  async run() {
    if (!this.locks) {
      while (!this.inView) await this.pause(this.retryMs);
      this.slot = 0;
      return 0;
    }
    for (;;) {
      if (this.inView) {
        for (let i = 0; i < this.cap; i++) {
          if (await this.take(i, 0)) return this.hold(i);
        }
        const victim = await this.ask();
        if (victim) {
          this.post({ type: 'release', to: victim.from });
          if (await this.take(victim.slot, this.waitMs)) return this.hold(victim.slot);
          continue;
        }
      }
      await this.pause(this.retryMs);
    }
  }

  hold(i) {
    this.slot = i;
    return i;
  }

  // Takes lock `i`: at once or not at all (`waitMs` 0), else waiting at most `waitMs`. On
  // success the lock stays held until `drop()` or the document goes.
  take(i, waitMs) {
    return new Promise((granted) => {
      const options = waitMs > 0 ? { signal: AbortSignal.timeout(waitMs) } : { ifAvailable: true };
      Promise.resolve()
        .then(() =>
          this.locks.request(`${LOCK_PREFIX}${i}`, options, (lock) => {
            if (!lock) {
              granted(false);
              return null;
            }
            granted(true);
            return new Promise((release) => {
              this.unlock = release;
            });
          }),
        )
        .catch(() => granted(false));
    });
  }

  // Asks the live documents out of view; the least recently seen offer, or null.
  async ask() {
    if (!this.channel) return null;
    this.offers = [];
    this.post({ type: 'need' });
    await new Promise((resolve) => setTimeout(resolve, this.offerMs));
    const offers = this.offers;
    this.offers = null;
    offers.sort((a, b) => a.lastSeen - b.lastSeen || String(a.from).localeCompare(String(b.from)));
    return offers[0] || null;
  }

  // Waits `ms`, or less when something changed (this document's view, another's leaving).
  pause(ms) {
    return new Promise((resolve) => {
      const timer = setTimeout(() => {
        this.wake = null;
        resolve();
      }, ms);
      this.wake = () => {
        clearTimeout(timer);
        resolve();
      };
    });
  }

  onMessage(m) {
    if (!m || typeof m !== 'object' || m.from === this.id) return;
    switch (m.type) {
      case 'need':
        if (this.live && !this.inView && !this.releasing) {
          this.post({ type: 'offer', to: m.from, slot: this.slot, lastSeen: this.lastSeen });
        }
        break;
      case 'offer':
        if (m.to === this.id && this.offers && Number.isInteger(m.slot)) this.offers.push(m);
        break;
      case 'release':
        if (m.to === this.id && this.live && !this.inView && !this.releasing) {
          this.releasing = true;
          this.onRelease?.();
        }
        break;
      case 'left':
      case 'freed':
        this.poke();
        break;
      default:
        break;
    }
  }

  // Gives the slot back without leaving the document (a start that failed, a lost context).
  drop() {
    this.unlock?.();
    this.unlock = null;
    this.slot = -1;
    this.acquiring = null;
    this.post({ type: 'freed' });
  }
}
