// The views computed in the background while the page stays responsive: the (k, c) suspension
// map and the Padé comparison (one after the other in the 'background' worker: one background
// job at a time leaves a core to the page on a two-core machine), and the simulated ride of the
// truck view ('ride' worker). The controller (app.js) hands over its state through `ctx`.

import { html } from './dom.js';
import { exp3, sig4 } from './format.js';
import * as jobs from './jobs.js';
import { drawHeatMap, drawLogLog, PALETTE } from './plot.js';
import { DEFAULT_VIEW, GRID_SIZES, clone } from './state.js';
import { padeTable } from './views.js';

const $ = (id) => document.getElementById(id);
export const RIDE = { duration: 20, rate: 100, seed: 1 };

/** { state, lastGood, layout (the vehicle's, see vehicle_info), variableIndex, ranges, pins, truck, shownIndices }, set by app.js. */
let ctx = null;

export function setContext(context) {
  ctx = context;
}

/** The scenario without its active suspension (the map, the Padé comparison and the ride are passive). */
export function passiveScenario(s) {
  const { control: _control, ...rest } = s;
  return rest;
}

/** Stops the Padé comparison at the user's request; it restarts when the scenario changes. */
export function stopPade() {
  padeStoppedKey = pade?.key ?? null;
  jobs.cancel('background');
  padeStatus('stopped; change a control to compute it again');
}

/** The map is complete or was stopped: the Padé comparison may use the worker. */
export function mapSettled() {
  return Boolean(contour?.minima || contour?.stopped);
}

/** Leaves the ride view. */
export function stopRide() {
  rideKey = null;
  ctx.truck.setRide(null);
}

// The suspension map, computed in the 'background' worker.
let contour = null; // { key, n, k, c, values[quantity], done, total, minima, t0 }

export function contourAxles() {
  const count = ctx.state.scenario.vehicle.axles.length;
  const axles = ctx.state.view.sweep.split(',').map(Number).filter((a) => a < count);
  return axles.length ? axles : ctx.state.scenario.vehicle.axles.map((_, i) => i);
}

/** The sweep choices for this vehicle: all axles, each body's axles, each axle. */
export function syncContourAxles(view) {
  const select = $('contour-axles');
  const all = view.axles.map((_, i) => i);
  const choices = [[all.join(','), `all ${all.length} axles`]];
  view.bodies.forEach((b, bi) => {
    const own = view.axles.map((a, i) => (a.body === bi ? i : null)).filter((i) => i !== null);
    if (own.length > 1) choices.push([own.join(','), `the ${b.name}'s axles (${own.map((i) => i + 1).join(', ')})`]);
  });
  all.forEach((i) => choices.push([String(i), `axle ${i + 1}`]));
  const key = JSON.stringify(choices);
  if (select.dataset.choices !== key) {
    select.dataset.choices = key;
    select.replaceChildren();
    for (const [value, text] of choices) html('option', { value }, text, select);
  }
  if (!choices.some(([v]) => v === ctx.state.view.sweep)) ctx.state.view.sweep = all.join(',');
  select.value = ctx.state.view.sweep;
}

/** What the map depends on: everything but the swept suspensions' own values. */
function contourKey() {
  const s = clone(passiveScenario(ctx.lastGood.scenario));
  for (const a of contourAxles()) {
    s.vehicle.axles[a].suspension_stiffness_n_per_m = 0;
    s.vehicle.axles[a].suspension_damping_ns_per_m = 0;
  }
  return JSON.stringify({ s, axles: ctx.state.view.sweep, n: ctx.state.view.grid, ranges: ctx.ranges });
}

/** Stops a map that no longer matches the controls. */
export function contourCheck() {
  if (contour && contour.key !== contourKey()) {
    jobs.cancel('background');
    contour = null;
    if (pade && !pade.result) pade = null;
    $('contour-plot').dataset.state = 'waiting';
    $('contour-status').textContent = 'waiting for the controls to settle…';
    $('contour-cancel').hidden = true;
  }
}

export function contourStopped(text) {
  $('contour-status').textContent = text;
  $('contour-cancel').hidden = true;
  if (contour) contour.stopped = true;
}

export function startContour() {
  contourCheck();
  if (contour) return;
  const n = GRID_SIZES.includes(ctx.state.view.grid) ? ctx.state.view.grid : DEFAULT_VIEW.grid;
  const key = contourKey();
  const quantities = ctx.layout.quantities.map((q) => q.key);
  const job = { key, n, k: null, c: null, values: quantities.map(() => new Float64Array(n * n)), done: 0, total: n, minima: null, t0: performance.now() };
  contour = job;
  $('contour-plot').dataset.state = 'running';
  $('contour-progress').value = 0;
  $('contour-status').textContent = 'computing…';
  $('contour-cancel').hidden = false;
  const args = { scenario: JSON.stringify(passiveScenario(ctx.lastGood.scenario)), axles: contourAxles(), k: ctx.ranges.k, c: ctx.ranges.c, n, quantities };
  jobs.run('background', 'contour', args, (p) => {
    if (contour !== job) return;
    job.k = p.stiffness;
    job.c = p.damping;
    p.values.forEach((v, i) => job.values[i].set(v, p.column * n));
    job.done = p.done;
    // At most four redraws a second while the columns come in.
    const now = performance.now();
    if (!(now - (job.drawn ?? 0) < 250)) {
      job.drawn = now;
      drawContour();
    }
  }).then((r) => {
    if (contour !== job) return;
    job.minima = r.minima;
    job.done = job.total;
    $('contour-cancel').hidden = true;
    drawContour();
    startPade();
  }).catch((e) => {
    if (e.cancelled || contour !== job) return;
    contourStopped(`The map could not be computed: ${e.message}`);
  });
}

/** The current point of the map: the first swept suspension's k and c. */
function contourPoint() {
  const axles = contourAxles();
  const a = ctx.state.scenario.vehicle.axles[axles[0]];
  const same = axles.every((i) => {
    const b = ctx.state.scenario.vehicle.axles[i];
    return b.suspension_stiffness_n_per_m === a.suspension_stiffness_n_per_m && b.suspension_damping_ns_per_m === a.suspension_damping_ns_per_m;
  });
  return { k: a.suspension_stiffness_n_per_m, c: a.suspension_damping_ns_per_m, same, axle: axles[0] + 1 };
}

export function drawContour() {
  if (!contour?.k) return;
  // A variable's mean square (its mean-square unit), or the driver's a_v (m/s²).
  const i = Math.max(0, ctx.layout.quantities.findIndex((q) => q.key === ctx.state.view.map));
  if (!contour.values[i] || contour.values.length !== ctx.layout.quantities.length) return; // a map of another vehicle
  const q = ctx.layout.quantities[i];
  const variable = ctx.layout.variables[ctx.variableIndex[q.key]];
  const info = variable ? { name: `${variable.name} mean square`, unit: variable.mean_square_unit } : { name: q.name, unit: q.unit };
  const { done, total, n } = contour;
  const minimum = contour.minima?.[i] ?? null;
  const point = contourPoint();
  const a = contourAxles()[0];
  const pinned = ctx.pins.map((p) => ({ letter: p.letter, k: p.scenario.vehicle.axles[a]?.suspension_stiffness_n_per_m, c: p.scenario.vehicle.axles[a]?.suspension_damping_ns_per_m }));
  contour.placeCurrent = drawHeatMap($('contour-plot'), {
    title: `${info.name} over k and c`, k: contour.k, c: contour.c, values: contour.values[i].subarray(0, done * n),
    unit: info.unit, current: point, minimum, pins: pinned,
  });
  $('contour-progress').value = done / total;
  if (!contour.minima) {
    if (!contour.stopped) $('contour-status').textContent = `computing: ${done} of ${total} damping columns`;
    return;
  }
  $('contour-plot').dataset.state = 'done';
  const secs = ((performance.now() - contour.t0) / 1000).toFixed(2);
  const where = (point.same ? '' : ` The circle shows axle ${point.axle}; the swept suspensions differ.`)
    + (ctx.state.scenario.control ? ' The map is of the passive vehicle.' : '')
    + (ctx.pins.length ? ' Letters: the pinned scenarios\' suspensions.' : '');
  $('contour-status').textContent = minimum
    ? `Grid minimum ${exp3(minimum.value)} ${info.unit} at k = ${sig4(minimum.stiffness_n_per_m / 1000)} kN/m, c = ${sig4(minimum.damping_ns_per_m / 1000)} kN·s/m (${contour.k.length} × ${total} grid in ${secs} s).${where}`
    : '';
}

export function placeContourPoint() {
  if (contour?.placeCurrent) {
    const p = contourPoint();
    contour.placeCurrent(p.k, p.c);
  }
}

// The Padé comparison, computed in the 'background' worker after the map (one background job at
// a time leaves a core to the page on a two-core machine).
let pade = null; // { key, result }
let padeStoppedKey = null; // the comparison the user stopped (not restarted until the scenario changes)

export function padeStatus(text) {
  $('pade-status').textContent = text;
  $('pade-cancel').hidden = true;
}

export function startPade() {
  if (!$('pade-box').open || jobs.busy('background')) return;
  const scenario = passiveScenario(ctx.lastGood.scenario);
  const key = JSON.stringify({ ...scenario, inputs: 'pade1' });
  if (pade?.key === key) return;
  if (key === padeStoppedKey) return;
  const job = { key, result: null, t0: performance.now() };
  pade = job;
  $('pade-plot').dataset.state = 'running';
  $('pade-progress').value = 0;
  $('pade-status').textContent = 'computing…';
  $('pade-cancel').hidden = false;
  jobs.run('background', 'pade', { scenario: JSON.stringify(scenario) }, (p) => {
    if (pade !== job) return;
    $('pade-progress').value = p.done / p.total;
    $('pade-status').textContent = `computing: ${p.done} of ${p.total} parts`;
  }).then((r) => {
    if (pade !== job) return;
    job.result = r;
    job.ms = performance.now() - job.t0;
    $('pade-progress').value = 1;
    $('pade-cancel').hidden = true;
    drawPade();
  }).catch((e) => {
    if (pade !== job) return;
    pade = null;
    if (!e.cancelled) padeStatus(`The comparison could not be computed: ${e.message}`);
  });
}

/** Padé-1 and exact-delay PSDs of every variable shown, one panel per unit, and the error table. */
export function drawPade() {
  const r = pade?.result;
  if (!r || r.pade1.length !== ctx.layout.variables.length) return; // none yet, or of another vehicle
  const shown = ctx.shownIndices();
  const groups = new Map();
  shown.forEach((i, n) => {
    const info = ctx.layout.variables[i];
    if (!groups.has(info.psd_unit)) groups.set(info.psd_unit, []);
    const color = PALETTE[n % PALETTE.length];
    groups.get(info.psd_unit).push(
      { name: `${info.name}, Padé-1`, color, y: r.pade1[i], width: 2 },
      { name: `${info.name}, exact delays`, color, y: r.exact[i], width: 1.4 },
    );
  });
  drawLogLog($('pade-plot'), {
    title: 'Padé-1 against exact delays', x: r.frequency,
    panels: [...groups].map(([unit, series]) => ({ yLabel: `PSD, ${unit}`, series })),
  });
  padeTable($('pade-table'), r.table, ctx.layout.variables, shown);
  const passive = ctx.state.scenario.control ? ' of the passive vehicle' : '';
  $('pade-status').textContent = `Relative error of the mean squares${passive} against exact delays, for the variables shown above (computed in ${(pade.ms / 1000).toFixed(2)} s).`;
  $('pade-plot').dataset.state = 'done';
}

// The ride view, simulated in the 'ride' worker.
let rideKey = null;

export function startRide() {
  const scenario = JSON.stringify(passiveScenario(ctx.lastGood.scenario));
  if (rideKey === scenario) return;
  rideKey = scenario;
  $('truck-status').textContent = 'Simulating the ride…';
  jobs.run('ride', 'ride', { scenario, ...RIDE }).then((r) => {
    if (rideKey !== scenario || $('ride-view').getAttribute('aria-pressed') !== 'true') return;
    ctx.truck.setRide(r);
  }).catch((e) => {
    if (e.cancelled) return;
    rideKey = null;
    $('truck-status').textContent = `The ride could not be simulated: ${e.message}`;
  });
}
