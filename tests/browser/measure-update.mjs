// Benchmark (not a test): moves a suspension slider N times in headless Chromium and prints the
// median and 95th percentile of the page's data-update-ms (compute and render time of one
// update) as JSON. The suspension map is left to finish first; it is progressive and exempt.
//
//   DASHBOARD_URL=http://127.0.0.1:8080/ node measure-update.mjs [--steps 200] [--slider k1]

import { parseArgs } from 'node:util';
import { launch, openDashboard } from './harness.mjs';

const { values: args } = parseArgs({
  options: { steps: { type: 'string', default: '200' }, slider: { type: 'string', default: 'k1' }, url: { type: 'string' } },
});
const steps = Number(args.steps);
const url = args.url ?? process.env.DASHBOARD_URL;
if (!url) throw new Error('give --url or DASHBOARD_URL');

function quantile(sorted, q) {
  const i = (sorted.length - 1) * q;
  const lo = Math.floor(i);
  return sorted[lo] + (sorted[Math.ceil(i)] - sorted[lo]) * (i - lo);
}

const session = await launch();
try {
  const { page, errors } = await openDashboard(session.context, url);
  await page.waitForSelector('#contour-plot[data-state="done"]', { timeout: 120_000 });
  const slider = page.locator(`#${args.slider}`);
  await slider.focus();
  const samples = [];
  for (let i = 0; i < steps; i++) {
    const before = await page.evaluate(() => Number(document.body.dataset.updateCount));
    // Up for the first half, back down for the second: the slider stays in its range.
    await page.keyboard.press(i < steps / 2 ? 'ArrowRight' : 'ArrowLeft');
    await page.waitForFunction((n) => Number(document.body.dataset.updateCount) > n, before);
    samples.push(await page.evaluate(() => Number(document.body.dataset.updateMs)));
  }
  const sorted = [...samples].sort((a, b) => a - b);
  console.log(JSON.stringify({
    slider: args.slider,
    steps,
    median_ms: Number(quantile(sorted, 0.5).toFixed(2)),
    p95_ms: Number(quantile(sorted, 0.95).toFixed(2)),
    min_ms: sorted[0],
    max_ms: sorted[sorted.length - 1],
    console_errors: errors.length,
  }));
} finally {
  await session.close();
}
