// A course page that records a student's results from embedded rotlab exercises (see the
// iframe message API in spec/rotations.md): it hears every attempt as a `rotlab:exercise`
// message and can answer for the student with `rotlab:answer`.
const KEY = 'rotlab-course-results';
const results = JSON.parse(localStorage.getItem(KEY) || '{}');
const body = document.querySelector('#results tbody');
const last = document.getElementById('last-report');

function render() {
  body.textContent = '';
  for (const section of document.querySelectorAll('.problem')) {
    const r = results[section.dataset.ex] || {};
    const row = document.createElement('tr');
    const score = typeof r.score === 'number' ? r.score.toFixed(2) : '';
    for (const cell of [section.dataset.ex, r.seed ?? section.dataset.seed, r.attempts ?? 0,
      r.solved ? 'yes' : 'no', score, r.answer ?? '']) {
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
  const frames = [...document.querySelectorAll('.problem iframe')];
  if (!frames.some((f) => f.contentWindow === event.source)) return;
  if (data.error) {
    last.textContent = `${data.id}: not read (${data.error}); not counted.`;
    return;
  }
  results[data.id] = { seed: data.seed, attempts: data.attempts, solved: data.solved, score: data.score, answer: data.answer };
  localStorage.setItem(KEY, JSON.stringify(results));
  last.textContent = `${data.id}: ${data.solved ? 'solved' : 'not yet'} after ${data.attempts} attempt(s).`;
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
