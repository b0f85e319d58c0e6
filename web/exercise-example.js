// A course page that grades embedded rotlab exercises (see the iframe message API in
// spec/rotations.md): it hears every attempt as a `rotlab:exercise` message and can answer for
// the student with `rotlab:answer`. Each iframe fixes its seed with `lock=1`: the row of a
// problem records only attempts at that graded seed; attempts at practice seeds ("Practise
// another", reported with `practice: true`) are counted beside it and never replace it. Credit
// is the best score at the graded seed: an answer after the solution was shown scores 0.
const KEY = 'rotlab-course-results';
const results = JSON.parse(localStorage.getItem(KEY) || '{}');
const body = document.querySelector('#results tbody');
const last = document.getElementById('last-report');

function render() {
  body.textContent = '';
  for (const section of document.querySelectorAll('.problem')) {
    const r = results[section.dataset.ex] || {};
    const row = document.createElement('tr');
    const score = typeof r.credit === 'number' ? r.credit.toFixed(2) : '';
    const solved = r.solved ? (r.revealed && !r.credit ? 'yes, after the solution' : 'yes') : 'no';
    for (const cell of [section.dataset.ex, section.dataset.seed, r.attempts ?? 0, solved, r.hints ?? 0,
      r.revealed ? 'yes' : 'no', score, r.practice ?? 0, r.answer ?? '']) {
      const td = document.createElement('td');
      td.textContent = String(cell);
      row.append(td);
    }
    body.append(row);
  }
  document.body.dataset.results = JSON.stringify(results);
}

window.addEventListener('message', (event) => {
  const data = event.data;
  if (!data || data.type !== 'rotlab:exercise' || typeof data.id !== 'string') return;
  const section = [...document.querySelectorAll('.problem')].find(
    (s) => s.querySelector('iframe')?.contentWindow === event.source);
  if (!section || section.dataset.ex !== data.id) return;
  if (data.error) {
    last.textContent = `${data.id}: not read (${data.error}); not counted.`;
    return;
  }
  const r = (results[data.id] ??= {});
  if (data.practice || String(data.seed) !== section.dataset.seed) {
    r.practice = (r.practice ?? 0) + 1;
    last.textContent = `${data.id}: practice (seed ${data.seed}), ${data.solved ? 'right' : 'not yet'}; not graded.`;
  } else {
    Object.assign(r, {
      seed: data.seed, attempts: data.attempts, solved: r.solved || data.solved, hints: data.hints,
      revealed: data.revealed, credit: Math.max(r.credit ?? 0, data.score), answer: data.answer,
    });
    const how = data.revealed ? ' (the solution was shown: no credit for it)' : '';
    last.textContent = `${data.id}: ${data.solved ? 'solved' : 'not yet'} after ${data.attempts} attempt(s)${how}.`;
  }
  localStorage.setItem(KEY, JSON.stringify(results));
  render();
});

for (const form of document.querySelectorAll('form.answer')) {
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const frame = form.closest('.problem').querySelector('iframe');
    const answer = form.elements.answer.value;
    frame.contentWindow?.postMessage({ type: 'rotlab:answer', answer }, '*');
  });
}
document.getElementById('clear').addEventListener('click', () => {
  for (const k of Object.keys(results)) delete results[k];
  localStorage.removeItem(KEY);
  render();
});
render();
