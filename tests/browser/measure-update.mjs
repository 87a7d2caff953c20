// Benchmark (not a test): drags a suspension slider in headless Chromium with one input event
// per animation frame, as a hand does, and prints as JSON the median and 95th percentile of the
// gaps between frames (ms, paint included), the updates drawn per frame (body
// data-update-count; 1 means every input was drawn), the page's own data-update-ms (analysis and
// drawing), data-compute-ms (the analysis alone) and how many updates the worker made, for the
// passive vehicle and with H2-LSM2. The suspension map and the Padé comparison are left to
// finish first (they run in workers and would share the two cores). `--scroll ID` scrolls that
// element (e.g. comfort-panel) into view first: the views below the results column are drawn
// with every update only while one of them is on screen.
//
//   DASHBOARD_URL=http://127.0.0.1:8080/ node measure-update.mjs [--frames 300] [--slider k1] [--scroll comfort-panel]

import { parseArgs } from 'node:util';
import { launch, openDashboard } from './harness.mjs';

const { values: args } = parseArgs({
  options: {
    frames: { type: 'string', default: '300' }, slider: { type: 'string', default: 'k1' }, url: { type: 'string' }, scroll: { type: 'string' },
  },
});
const frames = Number(args.frames);
const url = args.url ?? process.env.DASHBOARD_URL;
if (!url) throw new Error('give --url or DASHBOARD_URL');

function quantile(sorted, q) {
  const i = (sorted.length - 1) * q;
  const lo = Math.floor(i);
  return sorted[lo] + (sorted[Math.ceil(i)] - sorted[lo]) * (i - lo);
}

/** Moves `slider` one step per animation frame for `n` frames; returns gaps and update counts. */
function drag(page, slider, n) {
  return page.evaluate(([id, count]) => new Promise((resolve) => {
    const el = document.getElementById(id);
    const step = Number(el.step) || 1;
    const start = Number(el.value);
    const updates0 = Number(document.body.dataset.updateCount);
    const times = [];
    const ms = [];
    const compute = [];
    let inWorker = 0;
    let lastCount = updates0;
    const frame = (t) => {
      times.push(t);
      const c = Number(document.body.dataset.updateCount);
      if (c !== lastCount) {
        ms.push(Number(document.body.dataset.updateMs));
        compute.push(Number(document.body.dataset.computeMs));
        if (document.body.dataset.updateWhere === 'worker') inWorker += 1;
        lastCount = c;
      }
      if (times.length > count) {
        resolve({ gaps: times.slice(2).map((x, i) => x - times[i + 1]), updates: c - updates0, ms, compute, inWorker });
        return;
      }
      // Up for the first half, back down for the second: the slider stays in its range.
      const k = times.length;
      el.value = String(start + step * (k <= count / 2 ? k : count - k));
      el.dispatchEvent(new Event('input', { bubbles: true }));
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }), [slider, n]);
}

function summarise(label, r) {
  const gaps = [...r.gaps].sort((a, b) => a - b);
  const ms = [...r.ms].sort((a, b) => a - b);
  const compute = r.compute.filter(Number.isFinite).sort((a, b) => a - b);
  return {
    scenario: label,
    frames: r.gaps.length,
    median_frame_gap_ms: Number(quantile(gaps, 0.5).toFixed(2)),
    p95_frame_gap_ms: Number(quantile(gaps, 0.95).toFixed(2)),
    updates_per_frame: Number((r.updates / (r.gaps.length + 1)).toFixed(3)),
    median_update_ms: ms.length ? Number(quantile(ms, 0.5).toFixed(2)) : null,
    median_analysis_ms: compute.length ? Number(quantile(compute, 0.5).toFixed(2)) : null,
    updates_in_worker: r.inWorker,
  };
}

async function settle(page) {
  await page.waitForSelector('#contour-plot[data-state="done"]', { timeout: 180_000 });
  await page.waitForSelector('#pade-plot[data-state="done"]', { timeout: 180_000 });
}

const session = await launch();
try {
  const { page, errors } = await openDashboard(session.context, url);
  await settle(page);
  if (args.scroll) {
    await page.evaluate((id) => document.getElementById(id).scrollIntoView({ block: 'start' }), args.scroll);
    await page.waitForTimeout(300);
  }
  const out = [summarise('passive', await drag(page, args.slider, frames))];
  await page.selectOption('#control', 'h2-lsm2');
  await page.waitForFunction(() => document.body.dataset.updateWhere !== undefined && document.getElementById('compute-status').hidden);
  await page.waitForTimeout(500);
  // One warm-up drag lets the page learn that H2-LSM2 is fast enough for its own thread.
  await drag(page, args.slider, 10);
  await settle(page);
  out.push(summarise('h2-lsm2', await drag(page, args.slider, frames)));
  console.log(JSON.stringify({ slider: args.slider, scrolled_to: args.scroll ?? null, results: out, console_errors: errors.length }, null, 1));
} finally {
  await session.close();
}
