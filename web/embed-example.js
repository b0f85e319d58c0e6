// Drives the embedded rotlab scene with the iframe message API (see spec/rotations.md).
const steps = [
  ['Free gimbal: three independent rings', 'scene=gimbal&seq=xyz&rot=euler:xyz:30,40,20&embed=1'],
  ['Middle angle at 60°', 'scene=gimbal&seq=xyz&rot=euler:xyz:30,60,20&embed=1'],
  ['Middle angle at 85°: nearly locked', 'scene=gimbal&seq=xyz&rot=euler:xyz:30,85,20&embed=1'],
  ['Middle angle at 90°: gimbal lock', 'scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20&embed=1'],
  ['At lock, turning z by δ equals turning x by −δ', 'scene=gimbal&seq=xyz&rot=euler:xyz:30,90,20&demo=1&embed=1'],
];
let step = 0;
const frame = document.getElementById('scene');
const label = document.getElementById('step-label');
const reported = document.getElementById('reported');

function show(i) {
  step = Math.max(0, Math.min(steps.length - 1, i));
  const [text, state] = steps[step];
  label.textContent = `Step ${step + 1} of ${steps.length}: ${text}`;
  frame.contentWindow?.postMessage({ type: 'rotlab:set', state }, '*');
}

window.addEventListener('message', (event) => {
  if (event.source !== frame.contentWindow) return;
  const data = event.data;
  if (data && data.type === 'rotlab:state' && typeof data.state === 'string') {
    reported.textContent = data.state;
    document.body.dataset.reported = data.state;
  }
});
document.getElementById('prev').addEventListener('click', () => show(step - 1));
document.getElementById('next').addEventListener('click', () => show(step + 1));
label.textContent = `Step 1 of ${steps.length}: ${steps[0][0]}`;
