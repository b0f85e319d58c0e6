// The page's deck reader (spec "Decks"): the browser itself inflates a `deck=1.DATA` link
// (base64url of raw DEFLATE, `DecompressionStream('deflate-raw')`), fetches a `deck=@URL` file
// (relative to this page, or absolute: another site must allow CORS, and the page's
// Content-Security-Policy its connect-src) and parses the JSON, so the wasm carries no inflate or
// JSON reader for decks. What the deck says (its steps, their checks) is the app's to read
// (src/spec/deck.rs, from the parsed tree).
//
// `window.rotlabDeck(link)` answers at once, every time it is asked (the app asks each frame
// while it waits): `{deck}` (the parsed JSON), `{error}` (a sentence for the page's note) or `{}`
// while the read is under way; when it ends the window gets a `rotlab:deck` event (the app then
// draws a frame and asks again). The loader asks for the address's deck before the wasm has
// arrived, so a deck link's first frame is already its step.

export const MAX_DECK_BYTES = 1 << 20;

// link → its answer; the last few only (a page plays one deck at a time).
const answers = new Map();
const KEPT = 4;

// base64url (RFC 4648 §5), with or without padding → bytes; null when it is not.
export function base64urlBytes(text) {
  const t = text.replace(/=+$/, '');
  if (!/^[A-Za-z0-9_-]*$/.test(t) || t.length % 4 === 1) return null;
  const std = t.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (t.length % 4)) % 4);
  const bin = atob(std);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

// Raw DEFLATE → bytes, refusing more than MAX_DECK_BYTES inflated.
async function inflate(bytes) {
  const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const parts = [];
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    n += value.length;
    if (n > MAX_DECK_BYTES) {
      reader.cancel().catch(() => {});
      throw new Error(`over ${MAX_DECK_BYTES} bytes inflated`);
    }
    parts.push(value);
  }
  return new Uint8Array(await new Blob(parts).arrayBuffer());
}

// The text of a deck link's JSON; throws an Error whose message is the page's note.
async function linkText(link) {
  const bad = (why) => new Error(`the deck link does not read: ${why}`);
  if (!link.startsWith('1.')) throw bad('it does not start with 1. (nor @ for a file)');
  const packed = base64urlBytes(link.slice(2));
  if (!packed) throw bad('not base64url');
  if (typeof DecompressionStream !== 'function') throw bad('this browser cannot inflate (no DecompressionStream)');
  let bytes;
  try {
    bytes = await inflate(packed);
  } catch (e) {
    throw bad(/over \d+ bytes/.test(e.message) ? e.message : 'not raw DEFLATE');
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw bad('not UTF-8');
  }
}

// The text of a deck file at `where` (relative to this page, or absolute).
async function fileText(where) {
  let url;
  try {
    url = new URL(where, location.href);
  } catch {
    throw new Error(`deck=@${where}: not a URL`);
  }
  let response;
  try {
    response = await fetch(url, { credentials: 'same-origin' });
  } catch {
    throw new Error(
      `deck=@${where}: ${url.href} could not be fetched (a deck file on another site must allow CORS, ` +
        "and this page's Content-Security-Policy must allow it in connect-src)",
    );
  }
  if (!response.ok) throw new Error(`deck=@${where}: ${url.href} answered ${response.status} ${response.statusText}`.trim());
  const size = Number(response.headers.get('content-length'));
  if (size > MAX_DECK_BYTES) throw new Error(`the deck is ${size} bytes; at most ${MAX_DECK_BYTES} are read`);
  const text = await response.text();
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > MAX_DECK_BYTES) throw new Error(`the deck is ${bytes} bytes; at most ${MAX_DECK_BYTES} are read`);
  return text;
}

// Reads `link` (a `deck=` value: `1.DATA` or `@URL`) → {deck} or {error}.
export async function readDeck(link) {
  try {
    const text = link.startsWith('@') ? await fileText(link.slice(1)) : await linkText(link);
    try {
      return { deck: JSON.parse(text) };
    } catch (e) {
      return { error: `not a rotlab deck: ${e.message}` };
    }
  } catch (e) {
    return { error: e.message };
  }
}

// The answer for `link` now; starts reading it the first time it is asked.
export function deckAnswer(link) {
  const known = answers.get(link);
  if (known) return known;
  const answer = {};
  answers.set(link, answer);
  while (answers.size > KEPT) answers.delete(answers.keys().next().value);
  readDeck(String(link)).then((read) => {
    Object.assign(answer, read);
    window.dispatchEvent(new Event('rotlab:deck'));
  });
  return answer;
}

// The `deck=` value of a URL hash, decoded as the app decodes it (null without one).
export function hashDeck(hash) {
  for (const pair of hash.replace(/^#/, '').split('&')) {
    if (!pair.startsWith('deck=')) continue;
    try {
      return decodeURIComponent(pair.slice(5)) || null; // `+` stays `+`, as the app reads it
    } catch {
      return null;
    }
  }
  return null;
}

// --- links: the deck editor's Copy and Play ---------------------------------------------------

// bytes → base64url without padding.
export function base64url(bytes) {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

// The `deck=` value of a deck's JSON text: `1.` and base64url of its raw DEFLATE.
export async function linkValue(json) {
  const stream = new Blob([new TextEncoder().encode(json)]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return `1.${base64url(new Uint8Array(await new Response(stream).arrayBuffer()))}`;
}

// json → its value, or null while the browser deflates it; the last few only.
const links = new Map();

export function deckLink(json) {
  if (links.has(json)) return links.get(json);
  links.set(json, null);
  while (links.size > KEPT) links.delete(links.keys().next().value);
  linkValue(json).then(
    (value) => {
      links.set(json, value);
      window.dispatchEvent(new Event('rotlab:deck'));
    },
    () => links.delete(json),
  );
  return null;
}

// --- files: the deck editor's open, drop and download ----------------------------------------

// A deck file picked or dropped, waiting for the app to take it: {name, text}.
let picked = null;

async function takeFile(file) {
  if (!file) return;
  const text = file.size > MAX_DECK_BYTES ? '' : await file.text().catch(() => '');
  picked = { name: file.name, text };
  window.dispatchEvent(new Event('rotlab:deck'));
}

// The browser's file picker, for a .rotlab.json file.
function pickDeck() {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = '.json,application/json';
  input.addEventListener('change', () => takeFile(input.files?.[0]));
  input.click();
}

// Downloads `bytes` (a Uint8Array) as `name`.
function download(name, bytes) {
  const url = URL.createObjectURL(new Blob([bytes], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

// Installs `window.rotlabDeck` (and the editor's: `rotlabDeckLink`, `rotlabPickDeck`,
// `rotlabTakeDeckFile`, `rotlabDownload`, and a .json file dropped on the page) and starts reading
// the address's deck, if it has one.
export function installDeckReader() {
  window.rotlabDeck = (link) => deckAnswer(String(link));
  window.rotlabDeckLink = (json) => deckLink(String(json));
  window.rotlabPickDeck = pickDeck;
  window.rotlabTakeDeckFile = () => {
    const file = picked;
    picked = null;
    return file;
  };
  window.rotlabDownload = download;
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => {
    const file = [...(e.dataTransfer?.files || [])].find((f) => /\.json$/i.test(f.name));
    if (!file) return;
    e.preventDefault();
    takeFile(file);
  });
  const link = hashDeck(location.hash);
  if (link) deckAnswer(link);
}
