// web/deck.js, the page's deck reader, without a browser (Node has the same fetch,
// DecompressionStream and TextDecoder):
//   node --test tests/e2e/deck.test.mjs
// A link the CLI wrote (`rotlab deck link`, where ROTLAB_BIN is built; tests/run.sh sets it) and
// one Node's zlib wrote read back to the file's JSON; every way a link or a file is not a deck
// says so in a sentence; a deck file is fetched relative to the page; the address's deck value.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { MAX_DECK_BYTES, base64url, base64urlBytes, deckAnswer, deckLink, hashDeck, linkValue, readDeck } from '../../web/deck.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const FILE = path.join(ROOT, 'docs/decks/gimbal-lock.rotlab.json');
const TEXT = fs.readFileSync(FILE, 'utf8');

const b64url = (bytes) => Buffer.from(bytes).toString('base64url');
const link = (text) => `1.${b64url(zlib.deflateRawSync(Buffer.from(text, 'utf8')))}`;

describe('deck links', () => {
  test('a link of the example deck reads back to its JSON', async () => {
    assert.deepEqual(await readDeck(link(TEXT)), { deck: JSON.parse(TEXT) });
  });

  test("the CLI's link reads back to the file's JSON", async (t) => {
    const bin = process.env.ROTLAB_BIN;
    if (!bin || !fs.existsSync(bin)) {
      t.skip('ROTLAB_BIN is not built (tests/run.sh builds and sets it)');
      return;
    }
    const out = execFileSync(bin, ['deck', 'link', FILE, '--base', 'https://example.edu/'], { encoding: 'utf8' });
    const value = out.trim().split('#deck=')[1];
    assert.ok(value?.startsWith('1.'), out);
    const read = await readDeck(value);
    // The CLI writes the deck as it read it: defaults left out, unknown fields dropped.
    assert.equal(read.deck.title, JSON.parse(TEXT).title);
    assert.deepEqual(
      read.deck.steps.map((s) => [s.id, s.state, s.caption]),
      JSON.parse(TEXT).steps.map((s) => [s.id, s.state, s.caption]),
    );
  });

  test("the editor's link (the browser deflates) reads back, by this reader and by zlib", async () => {
    const json = JSON.stringify(JSON.parse(TEXT));
    const value = await linkValue(json);
    assert.match(value, /^1\.[A-Za-z0-9_-]+$/);
    assert.deepEqual(await readDeck(value), { deck: JSON.parse(TEXT) });
    assert.equal(zlib.inflateRawSync(Buffer.from(value.slice(2), 'base64url')).toString('utf8'), json);
    assert.ok(value.length < json.length, `${value.length} vs ${json.length}: deflated`);
    for (let n = 0; n < 300; n += 37) {
      const bytes = Uint8Array.from({ length: n }, (_, i) => (i * 91 + 7) % 256);
      assert.deepEqual([...base64urlBytes(base64url(bytes))], [...bytes], `${n} bytes`);
    }
  });

  test('base64url with and without padding, and what is not', () => {
    assert.deepEqual([...base64urlBytes('-_8')], [0xfb, 0xff]);
    assert.deepEqual([...base64urlBytes('Zm8=')], [...Buffer.from('fo')]);
    assert.deepEqual([...base64urlBytes('')], []);
    for (const bad of ['A', 'AB+C', 'AB/C', 'a b']) assert.equal(base64urlBytes(bad), null, bad);
  });

  test('a link that is not a deck says why, in a sentence', async () => {
    const cases = [
      ['2.abc', /does not start with 1\./],
      ['1.***', /not base64url/],
      ['1.AAAA', /not raw DEFLATE/],
      [`1.${b64url(zlib.deflateRawSync(Buffer.from([0xff, 0xfe, 0x41])))}`, /not UTF-8/],
      [link('{"rotlab_deck": 1,'), /^not a rotlab deck: /],
      [`1.${b64url(zlib.deflateRawSync(Buffer.alloc(MAX_DECK_BYTES + 1, 32)))}`, /over 1048576 bytes inflated/],
    ];
    for (const [value, want] of cases) {
      const read = await readDeck(value);
      assert.equal(read.deck, undefined, value.slice(0, 40));
      assert.match(read.error, want, value.slice(0, 40));
    }
  });
});

describe('deck files by URL', () => {
  let server;
  let base;
  before(async () => {
    server = http.createServer((req, res) => {
      if (req.url.split('?')[0] === '/decks/gimbal.rotlab.json') {
        res.writeHead(200, { 'content-type': 'application/json' });
        res.end(TEXT);
      } else if (req.url === '/huge.json') {
        res.writeHead(200, { 'content-type': 'application/json' });
        res.end(' '.repeat(MAX_DECK_BYTES + 1));
      } else {
        res.writeHead(404, 'Not Found');
        res.end();
      }
    });
    await new Promise((r) => server.listen(0, '127.0.0.1', r));
    base = `http://127.0.0.1:${server.address().port}`;
    globalThis.location = { href: `${base}/rotlab/index.html#deck=x` };
    globalThis.window = new EventTarget();
  });
  after(() => {
    server.close();
    delete globalThis.location;
    delete globalThis.window;
  });

  test('relative to the page and absolute', async () => {
    assert.deepEqual(await readDeck('@../decks/gimbal.rotlab.json'), { deck: JSON.parse(TEXT) });
    assert.deepEqual(await readDeck(`@${base}/decks/gimbal.rotlab.json`), { deck: JSON.parse(TEXT) });
  });

  test('a missing, an oversize and an unreachable file say so', async () => {
    assert.match((await readDeck('@missing.json')).error, /^deck=@missing\.json: .* answered 404 Not Found$/);
    assert.match((await readDeck('@/huge.json')).error, /^the deck is 1048577 bytes; at most 1048576 are read$/);
    assert.match((await readDeck('@http://127.0.0.1:1/x.json')).error, /could not be fetched .*CORS/);
  });

  test('the app asks each frame for a link: null until made, then the value, and a rotlab:deck event', async () => {
    const json = `{"rotlab_deck":1,"title":"${Date.now()}","steps":[]}`;
    const made = new Promise((r) => window.addEventListener('rotlab:deck', r, { once: true }));
    assert.equal(deckLink(json), null);
    await made;
    assert.equal(deckLink(json), await linkValue(json));
  });

  test('the app asks each frame: {} until read, then the answer, and a rotlab:deck event', async () => {
    const value = `@../decks/gimbal.rotlab.json?${Date.now()}`;
    const read = new Promise((r) => window.addEventListener('rotlab:deck', r, { once: true }));
    assert.deepEqual(deckAnswer(value), {});
    await read;
    assert.deepEqual(deckAnswer(value), { deck: JSON.parse(TEXT) });
  });
});

test("the address's deck value, decoded as the app decodes it", () => {
  assert.equal(hashDeck('#scene=slerp'), null);
  assert.equal(hashDeck('#deck=1.abc-_&step=2'), '1.abc-_');
  assert.equal(hashDeck('#embed=1&deck=%40decks%2Fa.rotlab.json'), '@decks/a.rotlab.json');
  assert.equal(hashDeck('deck=@a+b.json'), '@a+b.json');
  assert.equal(hashDeck('#deck=%E0%A4'), null);
});
