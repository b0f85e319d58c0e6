// The scenes of a built dist/, from dist/scenes.json: web/build.sh writes it with
// `rotlab scenes --json`, i.e. from the scene registry (src/scenes/mod.rs), the one list of
// scenes. The browser tests and benchmarks read the list here instead of keeping a copy; a test
// that uses a few scenes on purpose checks them with `knownScenes`.
import fs from 'node:fs';
import path from 'node:path';

// [{name, title, slides, keys}] in lecture order; throws with a hint when dist/ lacks the file.
export function readScenes(dist) {
  const file = path.join(dist, 'scenes.json');
  if (!fs.existsSync(file)) {
    throw new Error(`${file} is missing: build dist/ with \`bash web/build.sh\` (it writes \`rotlab scenes --json\` there)`);
  }
  const list = JSON.parse(fs.readFileSync(file, 'utf8'));
  if (!Array.isArray(list) || list.length === 0 || !list.every((s) => typeof s?.name === 'string' && Array.isArray(s.keys) && Array.isArray(s.app_keys))) {
    throw new Error(`${file}: not the list \`rotlab scenes --json\` prints`);
  }
  return list;
}

// The scene names, in lecture order.
export function sceneNames(dist) {
  return readScenes(dist).map((s) => s.name);
}

// `subset` (names a test picked), after checking that each is a scene of `dist`.
export function knownScenes(dist, subset, what) {
  const names = sceneNames(dist);
  const unknown = subset.filter((n) => !names.includes(n));
  if (unknown.length) throw new Error(`${what}: ${unknown.join(', ')} not in ${path.join(dist, 'scenes.json')} (${names.join(', ')})`);
  return subset;
}
