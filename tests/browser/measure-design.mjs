// Benchmark (not a test): the bench binary's `design_tandems` problem run from the dashboard's
// design panel in headless Chromium — the thesis vehicle, tandems tied (6 parameters), the
// driver's a_v over three conditions (60 km/h smooth, 90 km/h medium, 110 km/h smooth), every
// limit (RMS deflection 4 mm, DLC 0.15, static deflection 150 mm, road-friendly), four starts.
// Prints as JSON the wall time from "Optimise suspension" to the shown optimum (the worker's
// WASM run, min/median/max over the runs), how many progress messages the page showed meanwhile
// and the longest gap between the page's animation frames (the page stays free).
//
//   DASHBOARD_URL=http://127.0.0.1:8080/ node measure-design.mjs [--runs 5]

import { parseArgs } from 'node:util';
import { launch, openDashboard, settled } from './harness.mjs';

const { values: args } = parseArgs({ options: { runs: { type: 'string', default: '5' }, url: { type: 'string' } } });
const url = args.url ?? process.env.DASHBOARD_URL;
if (!url) throw new Error('give --url or DASHBOARD_URL');

const session = await launch();
try {
  const { page, errors } = await openDashboard(session.context, url);
  await settled(page, 0);
  // The suspension map and the Padé comparison finish first (they share the two cores).
  await page.waitForSelector('#contour-plot[data-state="done"]', { timeout: 300_000 });
  const set = async (selector, text) => { await page.fill(selector, text); await page.dispatchEvent(selector, 'change'); };
  await page.selectOption('#design-objective', 'driver_a_v');
  await set('#design-starts', '4');
  await set('#design-rms', '4');
  await set('#design-dlc', '0.15');
  await set('#design-static', '150');
  await page.check('#design-road-friendly');
  await page.dispatchEvent('#design-road-friendly', 'change');
  for (const [i, [speed, road]] of [['60', 'smooth'], ['90', 'medium'], ['110', 'smooth']].entries()) {
    await page.click('#design-add-condition');
    await set(`#design-conditions tbody tr:nth-child(${i + 1}) input.speed`, speed);
    await page.selectOption(`#design-conditions tbody tr:nth-child(${i + 1}) select`, road);
  }
  const runs = [];
  for (let n = 0; n < Number(args.runs); n++) {
    const run = await page.evaluate(() => new Promise((resolve) => {
      const box = document.getElementById('design-box');
      let messages = 0;
      let longest = 0;
      let last = performance.now();
      let done = false;
      const status = new MutationObserver(() => { messages += 1; });
      status.observe(document.getElementById('design-status'), { childList: true, characterData: true, subtree: true });
      const frame = (t) => {
        longest = Math.max(longest, t - last);
        last = t;
        if (!done) requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
      const watch = new MutationObserver(() => {
        if (box.dataset.state !== 'done') return;
        done = true;
        watch.disconnect();
        status.disconnect();
        resolve({ seconds: Number(box.dataset.seconds), messages, longest_frame_gap_ms: Math.round(longest) });
      });
      watch.observe(box, { attributes: true, attributeFilter: ['data-state'] });
      document.getElementById('optimise').click();
    }));
    runs.push(run);
  }
  const s = runs.map((r) => r.seconds).sort((a, b) => a - b);
  console.log(JSON.stringify({
    workload: 'design_tandems in the dashboard',
    min_s: s[0],
    median_s: s[Math.floor(s.length / 2)],
    max_s: s[s.length - 1],
    progress_messages: runs.map((r) => r.messages),
    longest_frame_gap_ms: Math.max(...runs.map((r) => r.longest_frame_gap_ms)),
    summary: await page.textContent('#design-summary'),
    errors,
  }, null, 1));
} finally {
  await session.close();
}
