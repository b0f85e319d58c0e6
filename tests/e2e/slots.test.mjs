// web/slots.js, the live-slot agreement, without a browser: documents are Slots objects on
// Node's BroadcastChannel (a real one, across them), and navigator.locks is a fake with the Web
// Locks semantics the agreement uses (exclusive named locks, ifAvailable, waiting with a signal,
// a lock held until the callback's promise settles; a released document's locks go with it).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { CHANNEL, Slots, slotCap } from '../../web/slots.js';

class FakeLocks {
  constructor() {
    this.held = new Map(); // name -> owner
    this.queue = new Map(); // name -> [grant]
  }
  // `owner` stands for the document (a released one frees what it holds).
  forOwner(owner) {
    return {
      request: (name, options, callback) =>
        new Promise((resolve, reject) => {
          const grant = () => {
            this.held.set(name, owner);
            Promise.resolve(callback({ name })).then(() => this.free(name), () => this.free(name));
            resolve();
          };
          if (!this.held.has(name)) return grant();
          if (options.ifAvailable) {
            Promise.resolve(callback(null)).then(resolve, reject);
            return undefined;
          }
          const q = this.queue.get(name) || [];
          const entry = () => grant();
          q.push(entry);
          this.queue.set(name, q);
          options.signal?.addEventListener('abort', () => {
            const i = q.indexOf(entry);
            if (i >= 0) q.splice(i, 1);
            reject(new DOMException('aborted', 'AbortError'));
          });
          return undefined;
        }),
    };
  }
  free(name) {
    this.held.delete(name);
    const next = this.queue.get(name)?.shift();
    if (next) next();
  }
  freeOwner(owner) {
    for (const [name, o] of [...this.held]) if (o === owner) this.free(name);
  }
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A page of `n` documents sharing `cap` slots; a released one is "reloaded": its locks are
// freed and a fresh Slots object (out of view, not live) takes its place.
function page(n, cap) {
  const locks = new FakeLocks();
  const docs = [];
  const released = [];
  const make = (i) => {
    const owner = {};
    const channel = new BroadcastChannel(CHANNEL);
    const s = new Slots({
      cap,
      locks: locks.forOwner(owner),
      channel,
      id: `doc-${i}-${docs[i] ? docs[i].generation + 1 : 0}`,
      offerMs: 30,
      waitMs: 1000,
      retryMs: 200,
      onRelease: () => {
        released.push(i);
        setTimeout(() => {
          channel.close();
          locks.freeOwner(owner);
          docs[i] = make(i);
          docs[i].generation = (s.generation || 0) + 1;
        }, 10);
      },
    });
    s.generation = 0;
    return s;
  };
  for (let i = 0; i < n; i++) docs.push(make(i));
  const close = () => {
    for (const d of docs) d.channel?.close();
  };
  return { locks, docs, released, close };
}

async function untilLive(doc, ms = 3000) {
  const t0 = Date.now();
  while (!doc().live) {
    if (Date.now() - t0 > ms) return false;
    await sleep(10);
  }
  return true;
}

test('slot caps: 8 on WebGPU, 6 on WebGL2, 4 on a phone', () => {
  assert.equal(slotCap({ backend: 'webgpu', phone: false }), 8);
  assert.equal(slotCap({ backend: 'webgl2', phone: false }), 6);
  assert.equal(slotCap({ backend: 'webgl2', phone: true }), 4);
});

test('scrolling through ten documents with three slots: never more than three live, the least recently seen let go', async () => {
  const p = page(10, 3);
  try {
    let maxLive = 0;
    const count = () => p.docs.filter((d) => d.live).length + 0;
    for (let i = 0; i < 10; i++) {
      // The one before goes out of view, this one comes in.
      if (i > 0) p.docs[i - 1].see(false);
      p.docs[i].see(true);
      p.docs[i].acquire();
      assert.ok(await untilLive(() => p.docs[i]), `document ${i} got no slot (live: ${count()})`);
      maxLive = Math.max(maxLive, count());
      assert.ok(count() <= 3, `${count()} live at once`);
      await sleep(40); // the released one's reload
    }
    assert.equal(maxLive, 3);
    // 0 was seen longest ago, so it went first, then 1, 2, …: in scroll order.
    assert.deepEqual(p.released, [0, 1, 2, 3, 4, 5, 6]);
    assert.deepEqual(
      p.docs.map((d) => d.live),
      [false, false, false, false, false, false, false, true, true, true],
    );
  } finally {
    p.close();
  }
});

test('a document in view is never asked to let go; an asker waits until one leaves', async () => {
  const p = page(3, 2);
  try {
    for (const i of [0, 1]) {
      p.docs[i].see(true);
      p.docs[i].acquire();
      assert.ok(await untilLive(() => p.docs[i]));
    }
    p.docs[2].see(true);
    p.docs[2].acquire();
    await sleep(300);
    assert.equal(p.docs[2].live, false, 'took a slot from a document in view');
    assert.deepEqual(p.released, []);
    p.docs[1].see(false); // `left` wakes the asker at once
    assert.ok(await untilLive(() => p.docs[2], 1500), 'the asker did not get the slot once one left view');
    assert.deepEqual(p.released, [1]);
  } finally {
    p.close();
  }
});

test('a document out of view takes no slot; coming into view it does', async () => {
  const p = page(2, 1);
  try {
    p.docs[0].acquire();
    await sleep(100);
    assert.equal(p.docs[0].live, false);
    p.docs[0].see(true);
    assert.ok(await untilLive(() => p.docs[0]));
  } finally {
    p.close();
  }
});

test('without Web Locks every document goes live once in view (no agreement possible)', async () => {
  const s = new Slots({ cap: 1, locks: null, channel: null, id: 'x', retryMs: 20 });
  const a = s.acquire();
  await sleep(50);
  assert.equal(s.live, false);
  s.see(true);
  assert.equal(await a, 0);
});

test('messages of other shapes are ignored', () => {
  const s = new Slots({ cap: 1, locks: null, channel: null, id: 'x' });
  for (const m of [null, 'slide:start', 42, { type: 'release' }, { type: 'offer', to: 'x', slot: 'a' }, { type: 'zzz' }]) {
    s.onMessage(m);
  }
  assert.equal(s.live, false);
  assert.equal(s.releasing, false);
});
