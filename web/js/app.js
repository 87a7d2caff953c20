// The dashboard controller: reads the controls into a scenario, runs the core (WASM) on it and
// redraws the views. All numbers come from the core; this file only moves and draws them.
//
// Test hooks (stable): ids k1…k5, c1…c5, speed, road, inputs, vehicle, control, psd-plot,
// modes-table, ms-table; body data-ready="1" after start-up; body data-update-ms (compute and
// render time of the last update, ms) and data-update-count after each update; body
// data-url-update (the update count the URL was last written for); contour-plot data-state
// ("running", "done"); pade-plot data-state ("done").

import { download, html } from './dom.js';
import { exp3, sig4 } from './format.js';
import { PALETTE, drawHeatMap, drawLogLog, drawPoles } from './plot.js';
import {
  clone, controlFromLabel, controlLabel, decodeState, DEFAULT_VIEW, encodeState, inputsLabel, inputsValue, presetOf,
} from './state.js';
import { concaveRows, controlRows, MeanSquareTable, ModesTable, padeTable, StaticsTable } from './views.js';

const $ = (id) => document.getElementById(id);
const AXLES = 5;
const K_STEP = 1000; // slider step, N/m
const C_STEP = 100; // slider step, N·s/m
const DEFER_MS = 200; // quiet time before the URL, the suspension map and the Padé view follow

let wasm;
let catalog;
let variableIndex; // key → index
let state; // { scenario, preset, baselineVehicle, view }
let lastGood; // the state of the last successful update
let ranges; // slider ranges { k: [lo, hi], c: [lo, hi] }
let current = null; // AnalysisView
let baseline = null; // AnalysisView of the baseline vehicle
let summary;
let baseSummary;
let frequency;
let baselinePsd = new Map();
let baselineGeneration = 0;
let pending = 0;
let frameRequested = false;
let updateCount = 0;
let deferTimer = null;
let tables;
const BASELINE = 1;
const CURRENT = 2;

// ---------- start-up ----------

function start(bindings) {
  if (wasm) return;
  wasm = bindings;
  catalog = JSON.parse(wasm.catalog());
  variableIndex = Object.fromEntries(catalog.variables.map((v, i) => [v.key, i]));
  buildControls();
  tables = {
    ms: new MeanSquareTable($('ms-table'), catalog.variables, catalog.performance_count),
    modes: new ModesTable($('modes-table'), catalog.coordinates),
    statics: new StaticsTable($('statics-table'), []),
  };
  let initial;
  try {
    initial = location.hash.length > 1 ? decodeState(location.hash, catalog) : defaultState();
    initial.scenario = JSON.parse(wasm.normalize_scenario(JSON.stringify(initial.scenario)));
  } catch (e) {
    showError(`The link could not be used (${e.message}); showing the default scenario.`);
    initial = defaultState();
  }
  state = initial;
  if (state.preset !== 'custom') state.preset = presetOf(state.scenario.vehicle, catalog) ?? 'custom';
  lastGood = clone(state);
  syncControls();
  $('loading').hidden = true;
  requestUpdate(BASELINE);
}

function defaultState() {
  const scenario = clone(catalog.default_scenario);
  return { scenario, preset: scenario.vehicle.name, baselineVehicle: clone(scenario.vehicle), view: clone(DEFAULT_VIEW) };
}

window.addEventListener('TrunkApplicationStarted', () => start(window.wasmBindings));
if (window.wasmBindings) start(window.wasmBindings);

// ---------- controls ----------

function option(select, value, text, attrs = {}) {
  return html('option', { value, ...attrs }, text, select);
}

function buildControls() {
  $('controls').addEventListener('submit', (e) => e.preventDefault());
  const vehicle = $('vehicle');
  for (const v of catalog.vehicles) option(vehicle, v.name, v.name);
  option(vehicle, 'custom', 'imported vehicle', { disabled: '' });
  vehicle.addEventListener('change', () => choosePreset(vehicle.value));

  const road = $('road');
  for (const r of catalog.roads) option(road, r.key, `${r.key}: ${r.description} (α ${r.alpha_per_m} 1/m, σ ${r.sigma_m} m)`);
  option(road, 'custom', 'custom α and σ');
  road.addEventListener('change', () => {
    if (road.value === 'custom') {
      const r = resolvedRoad();
      change(BASELINE, (s) => { s.scenario.road = { alpha_per_m: r.alpha_per_m, sigma_m: r.sigma_m }; });
    } else {
      change(BASELINE, (s) => { s.scenario.road = road.value; });
    }
  });
  for (const id of ['road-alpha', 'road-sigma']) {
    $(id).addEventListener('change', () => {
      const alpha = Number($('road-alpha').value);
      const sigma = Number($('road-sigma').value);
      change(BASELINE, (s) => { s.scenario.road = { alpha_per_m: alpha, sigma_m: sigma }; });
    });
  }

  const inputs = $('inputs');
  option(inputs, 'pade1', 'Padé-1 delays (thesis)');
  for (let n = 2; n <= catalog.max_pade_order; n++) option(inputs, `pade${n}`, `Padé-${n} delays`);
  option(inputs, 'exact', 'exact delays');
  option(inputs, 'uncorrelated', 'uncorrelated wheels');
  inputs.addEventListener('change', () => change(BASELINE, (s) => { s.scenario.inputs = inputsValue(inputs.value); }));

  buildControlOptions();
  $('speed').addEventListener('input', () => setSpeed(Number($('speed').value)));
  $('speed-value').addEventListener('change', () => setSpeed(Number($('speed-value').value)));

  const box = $('axle-controls');
  for (let i = 1; i <= AXLES; i++) {
    const group = html('div', { class: 'axle', role: 'group', 'aria-labelledby': `axle${i}-title` }, null, box);
    html('h3', { id: `axle${i}-title` }, `Axle ${i}`, group);
    for (const [q, what, unit] of [['k', 'stiffness', 'N/m'], ['c', 'damping', 'N·s/m']]) {
      const row = html('div', { class: 'row slider' }, null, group);
      html('label', { for: `${q}${i}` }, `${q}${i}, ${what}, ${unit}`, row);
      const range = html('input', { type: 'range', id: `${q}${i}`, step: q === 'k' ? K_STEP : C_STEP }, null, row);
      html('label', { for: `${q}${i}-value`, class: 'visually-hidden' }, `${q}${i}, ${what}, ${unit}, typed`, row);
      const typed = html('input', { type: 'number', id: `${q}${i}-value`, step: 'any', min: 0, inputmode: 'decimal' }, null, row);
      range.addEventListener('input', () => setSuspension(i - 1, q, Number(range.value)));
      typed.addEventListener('change', () => setSuspension(i - 1, q, Number(typed.value)));
    }
  }
  $('link-axles').addEventListener('change', () => { state.view.link = $('link-axles').checked; scheduleDeferred(); });
  $('reset-suspensions').addEventListener('click', () => change(CURRENT, (s) => {
    s.baselineVehicle.axles.forEach((a, i) => {
      s.scenario.vehicle.axles[i].suspension_stiffness_n_per_m = a.suspension_stiffness_n_per_m;
      s.scenario.vehicle.axles[i].suspension_damping_ns_per_m = a.suspension_damping_ns_per_m;
    });
  }));

  const vars = $('psd-vars');
  catalog.variables.forEach((v) => {
    const label = html('label', {}, null, vars);
    const box = html('input', { type: 'checkbox', id: `psd-var-${v.key}`, value: v.key }, null, label);
    label.append(` ${v.name}`);
    box.addEventListener('change', () => {
      const chosen = catalog.variables.map((x) => x.key).filter((k) => $(`psd-var-${k}`).checked);
      if (chosen.length === 0) { box.checked = true; return; }
      state.view.psd = chosen;
      renderPsd();
      scheduleDeferred();
    });
  });

  const mapVar = $('contour-var');
  for (const v of catalog.variables) option(mapVar, v.key, v.name);
  mapVar.addEventListener('change', () => { state.view.map = mapVar.value; drawContour(); scheduleDeferred(); });
  $('contour-axles').addEventListener('change', () => { state.view.sweep = $('contour-axles').value; contourCheck(); scheduleDeferred(); });
  $('contour-n').addEventListener('change', () => { state.view.grid = Number($('contour-n').value); contourCheck(); scheduleDeferred(); });
  $('pade-box').addEventListener('toggle', () => scheduleDeferred());

  $('concave-conditions').addEventListener('click', () => change(BASELINE, (s) => {
    s.scenario.speed_kmh = catalog.concave_test.speed_kmh;
    s.scenario.road = catalog.concave_test.road;
  }));

  $('export-scenario').addEventListener('click', () => current && download('truckride-scenario.json', 'application/json', current.scenario_json()));
  $('export-results').addEventListener('click', () => current && download('truckride-results.json', 'application/json', current.results_json()));
  $('export-csv').addEventListener('click', () => current && download('truckride-psd.csv', 'text/csv', current.psd_csv()));
  $('export-svg').addEventListener('click', () => {
    const id = $('export-plot').value;
    const text = `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString($(id))}\n`;
    download(`truckride-${id}.svg`, 'image/svg+xml', text);
  });
  $('import-file').addEventListener('change', importScenario);
  $('copy-link').addEventListener('click', async () => {
    writeUrl();
    try {
      await navigator.clipboard.writeText(location.href);
      status('Link copied.');
    } catch {
      $('share-url').select();
      status('Select and copy the link below.');
    }
  });
  $('error-dismiss').addEventListener('click', hideError);
}

/** The active-suspension controls: kind, weights, ρ, sensor noise, tuning. */
function buildControlOptions() {
  const options = catalog.control;
  $('control').addEventListener('change', () => change(CURRENT, (s) => {
    const control = controlFromLabel($('control').value, s.scenario.control, options);
    if (control) s.scenario.control = control;
    else delete s.scenario.control;
  }));
  const weights = $('control-weights');
  for (const name of options.weight_presets) option(weights, name, name === 'table-4.1' ? 'thesis Table 4.1' : name);
  option(weights, 'custom', 'imported values', { disabled: '' });
  weights.addEventListener('change', () => change(CURRENT, (s) => { s.scenario.control.weights = weights.value; }));
  $('control-rho').addEventListener('change', () => {
    const values = $('control-rho').value.split(',').map((t) => (t.trim() === '' ? NaN : Number(t)));
    if (values.some((v) => !Number.isFinite(v))) {
      showError('ρ: enter one number, or five numbers separated by commas.');
      syncControls();
      return;
    }
    change(CURRENT, (s) => { s.scenario.control.rho = values.length === 1 ? values[0] : values; });
  });
  $('control-noise').addEventListener('change', () => change(CURRENT, (s) => {
    s.scenario.control.sensor_noise = Number($('control-noise').value);
  }));
  $('control-tune').addEventListener('change', () => change(CURRENT, (s) => {
    if ($('control-tune').checked) s.scenario.control.tune = true;
    else delete s.scenario.control.tune;
  }));
}

/** Slider ranges: the vehicle's design ranges, widened to hold its own suspensions (and a quarter more stiffness). */
function sliderRanges(vehicle) {
  const r = vehicle.suspension_ranges ?? catalog.default_suspension_ranges;
  const ks = vehicle.axles.map((a) => a.suspension_stiffness_n_per_m);
  const cs = vehicle.axles.map((a) => a.suspension_damping_ns_per_m);
  const up = (x, step) => Math.ceil(x / step) * step;
  const down = (x, step) => Math.floor(x / step) * step;
  return {
    k: [Math.min(r.stiffness_n_per_m[0], down(Math.min(...ks), K_STEP)), Math.max(r.stiffness_n_per_m[1], up(1.25 * Math.max(...ks), 10 * K_STEP))],
    c: [Math.min(r.damping_ns_per_m[0], down(Math.min(...cs), C_STEP)), Math.max(r.damping_ns_per_m[1], up(1.25 * Math.max(...cs), 10 * C_STEP))],
  };
}

function resolvedRoad() {
  const r = state.scenario.road;
  return typeof r === 'string' ? catalog.roads.find((x) => x.key === r) : r;
}

/** Puts the state into every control. */
function syncControls() {
  const s = state.scenario;
  const vehicle = $('vehicle');
  vehicle.querySelector('option[value="custom"]').disabled = state.preset !== 'custom';
  vehicle.value = state.preset;
  const ctl = s.control;
  $('control').value = controlLabel(ctl);
  $('control-options').hidden = !ctl;
  $('control-noise-row').hidden = ctl?.kind !== 'h2';
  if (ctl) {
    const weights = $('control-weights');
    const custom = Array.isArray(ctl.weights);
    weights.querySelector('option[value="custom"]').disabled = !custom;
    weights.value = custom ? 'custom' : ctl.weights;
    $('control-rho').value = Array.isArray(ctl.rho) ? ctl.rho.join(', ') : String(ctl.rho);
    $('control-noise').value = ctl.kind === 'h2' ? String(ctl.sensor_noise) : '';
    $('control-tune').checked = Boolean(ctl.tune);
  }
  const speed = $('speed');
  speed.max = String(Math.max(150, Math.ceil(s.speed_kmh)));
  speed.value = String(s.speed_kmh);
  $('speed-value').value = String(s.speed_kmh);
  const road = $('road');
  road.value = typeof s.road === 'string' ? s.road : 'custom';
  $('custom-road').hidden = road.value !== 'custom';
  const r = resolvedRoad();
  $('road-alpha').value = String(r.alpha_per_m);
  $('road-sigma').value = String(r.sigma_m);
  $('inputs').value = inputsLabel(s.inputs);
  ranges = sliderRanges(state.baselineVehicle);
  s.vehicle.axles.forEach((a, i) => {
    const title = $(`axle${i + 1}-title`);
    title.textContent = a.name ? `Axle ${i + 1} (${a.name})` : `Axle ${i + 1}`;
    for (const [q, field] of [['k', 'suspension_stiffness_n_per_m'], ['c', 'suspension_damping_ns_per_m']]) {
      const range = $(`${q}${i + 1}`);
      range.min = String(ranges[q][0]);
      range.max = String(ranges[q][1]);
      range.value = String(a[field]);
      $(`${q}${i + 1}-value`).value = String(a[field]);
    }
  });
  $('link-axles').checked = state.view.link;
  for (const v of catalog.variables) $(`psd-var-${v.key}`).checked = state.view.psd.includes(v.key);
  $('contour-var').value = state.view.map;
  const sweep = $('contour-axles');
  sweep.value = state.view.sweep;
  if (sweep.value !== state.view.sweep) { state.view.sweep = DEFAULT_VIEW.sweep; sweep.value = state.view.sweep; }
  $('contour-n').value = String(state.view.grid);
}

/** Applies `mutate` to the state and schedules an update of kind `kind`. */
function change(kind, mutate) {
  hideError();
  mutate(state);
  syncControls();
  requestUpdate(kind);
}

function setSpeed(v) {
  hideError();
  state.scenario.speed_kmh = v;
  $('speed-value').value = String(v);
  if ($('speed').value !== String(v)) $('speed').value = String(v);
  requestUpdate(BASELINE);
}

/** Sets stiffness (q = 'k') or damping ('c') of suspension `axle` (0-based), of all when linked. */
function setSuspension(axle, q, v) {
  hideError();
  const field = q === 'k' ? 'suspension_stiffness_n_per_m' : 'suspension_damping_ns_per_m';
  const axles = state.view.link ? [0, 1, 2, 3, 4] : [axle];
  for (const i of axles) {
    state.scenario.vehicle.axles[i][field] = v;
    const range = $(`${q}${i + 1}`);
    const typed = $(`${q}${i + 1}-value`);
    if (i !== axle || document.activeElement !== range) range.value = String(v);
    if (document.activeElement !== typed) typed.value = String(v);
  }
  requestUpdate(CURRENT);
}

function choosePreset(name) {
  const v = catalog.vehicles.find((x) => x.name === name);
  if (!v) return;
  change(BASELINE, (s) => {
    s.preset = name;
    s.baselineVehicle = clone(v);
    s.scenario.vehicle = clone(v);
  });
}

async function importScenario() {
  const input = $('import-file');
  const file = input.files[0];
  if (!file) return;
  const text = await file.text();
  input.value = '';
  let scenario;
  try {
    scenario = JSON.parse(wasm.normalize_scenario(text));
  } catch (e) {
    showError(`Import of “${file.name}” failed, nothing was changed: ${e.message}`);
    return;
  }
  const preset = presetOf(scenario.vehicle, catalog);
  state.scenario = scenario;
  state.preset = preset ?? 'custom';
  state.baselineVehicle = preset ? clone(catalog.vehicles.find((x) => x.name === preset)) : clone(scenario.vehicle);
  hideError();
  syncControls();
  requestUpdate(BASELINE);
}

// ---------- updates ----------

function requestUpdate(kind) {
  pending |= kind | CURRENT;
  if (!frameRequested) {
    frameRequested = true;
    requestAnimationFrame(runUpdate);
  }
}

/** The preset's vehicle, passive, on the same road at the same speed with the same inputs. */
function baselineScenario() {
  const { control: _control, ...rest } = state.scenario;
  return { ...rest, vehicle: state.baselineVehicle };
}

/** The scenario without its active suspension (the map and the Padé comparison are passive). */
function passiveScenario() {
  const { control: _control, ...rest } = state.scenario;
  return rest;
}

function runUpdate() {
  frameRequested = false;
  const kind = pending;
  pending = 0;
  const t0 = performance.now();
  let nextBaseline = null;
  let next = null;
  try {
    if (kind & BASELINE || !baseline) nextBaseline = new wasm.AnalysisView(JSON.stringify(baselineScenario()));
    next = new wasm.AnalysisView(JSON.stringify(state.scenario));
  } catch (e) {
    nextBaseline?.free();
    if (!current) {
      // Nothing valid was shown yet (a link to a vehicle that cannot be analysed): start over.
      showError(`The link's scenario cannot be analysed (${e.message}); showing the default scenario.`);
      state = defaultState();
      lastGood = clone(state);
      syncControls();
      requestUpdate(BASELINE);
      return;
    }
    showError(`${e.message}. The last valid values were restored.`);
    state = clone(lastGood);
    syncControls();
    return;
  }
  if (nextBaseline) {
    baseline?.free();
    baseline = nextBaseline;
    baseSummary = JSON.parse(baseline.summary());
    frequency = baseline.frequency_hz();
    baselinePsd = new Map();
    baselineGeneration += 1;
  }
  current?.free();
  current = next;
  summary = JSON.parse(current.summary());
  lastGood = clone(state);
  render();
  void document.body.offsetHeight; // style and layout of the new views count too
  const ms = performance.now() - t0;
  updateCount += 1;
  document.body.dataset.updateMs = ms.toFixed(2);
  document.body.dataset.updateCount = String(updateCount);
  $('update-status').textContent = `Updated in ${ms.toFixed(1)} ms.`;
  document.body.dataset.ready = '1';
  contourCheck();
  scheduleDeferred();
}

function render() {
  renderPsd();
  tables.ms.update(summary, baseSummary);
  const method = summary.mean_square_method === 'lyapunov' ? 'Lyapunov covariance analysis' : 'integration of the exact-delay PSD';
  $('ms-method').textContent = `Mean squares by ${method} (accuracy ${summary.mean_square_accuracy.toExponential(1)}); change against the preset's suspensions on the same road, speed and inputs.`;
  tables.modes.update(summary.modes, baseSummary.modes);
  drawPoles($('pole-map'), summary.modes, baseSummary.modes);
  tables.statics.setNames(state.scenario.vehicle.axles.map((a) => a.name));
  tables.statics.update(summary);
  renderConcave();
  renderControl();
  placeContourPoint();
}

function renderControl() {
  const c = summary.control;
  $('control-panel').hidden = !c;
  if (!c) return;
  const kind = c.kind === 'lqg' ? 'Full-state LQG' : `H2 with a Kalman filter, ${c.measurements} measurements, sensor noise ${c.sensor_noise}`;
  const rho = c.rho.every((r) => r === c.rho[0]) ? String(c.rho[0]) : c.rho.join(', ');
  const filter = c.filter_riccati ? `, filter Riccati ${c.filter_riccati.relative_residual.toExponential(1)}` : '';
  const tuning = c.tuning ? ` Tuning: ${c.tuning.message} (${c.tuning.steps.length} designs).` : '';
  $('control-summary').textContent = `${kind}; ρ = ${rho}. Relative residuals: control Riccati ${c.control_riccati.relative_residual.toExponential(1)}${filter}, closed-loop covariance ${c.covariance_residual.toExponential(1)}.${tuning} The tables above show the closed loop; the modes are the passive vehicle's.`;
  controlRows($('control-table'), $('actuator-table'), c, summary, catalog.variables);
}

function baselineSeries(i) {
  if (!baselinePsd.has(i)) baselinePsd.set(i, baseline.psd(i));
  return baselinePsd.get(i);
}

function measuredMarks() {
  const m = state.scenario.vehicle.measured;
  if (!m) return { markers: [], bands: [] };
  const markers = [
    { x: m.tractor_cab_floor_bounce_hz, label: `measured cab-floor bounce ${m.tractor_cab_floor_bounce_hz} Hz`, color: '#000', dash: '6 3' },
    { x: m.tractor_cab_floor_pitch_hz, label: `measured cab-floor pitch ${m.tractor_cab_floor_pitch_hz} Hz`, color: '#000', dash: '6 3' },
    ...m.other_cab_floor_peaks_hz.map((f) => ({ x: f, label: `measured cab-floor peak ${f} Hz`, color: '#555', dash: '2 3' })),
    { x: m.thesis_model_tractor_bounce_hz, label: `thesis model tractor bounce ${m.thesis_model_tractor_bounce_hz} Hz`, color: '#999', dash: '1 2' },
    { x: m.thesis_model_tractor_pitch_hz, label: `thesis model tractor pitch ${m.thesis_model_tractor_pitch_hz} Hz`, color: '#999', dash: '1 2' },
    { x: m.thesis_model_front_axle_hz, label: `thesis model front axle ${m.thesis_model_front_axle_hz} Hz`, color: '#999', dash: '1 2' },
  ];
  const [b0, b1] = m.front_axle_resonance_band_hz;
  return { markers, bands: [{ x0: b0, x1: b1, label: 'measured front-axle resonance band', color: '#ff7f0e' }] };
}

/** PSD panels of the chosen variables, one panel per PSD unit. */
function renderPsd() {
  const groups = new Map();
  state.view.psd.forEach((key, n) => {
    const i = variableIndex[key];
    const info = catalog.variables[i];
    if (!groups.has(info.psd_unit)) groups.set(info.psd_unit, []);
    const color = PALETTE[n % PALETTE.length];
    groups.get(info.psd_unit).push(
      { name: info.name, color, y: current.psd(i) },
      { name: `${info.name}, baseline`, color, y: baselineSeries(i), faint: true, cacheKey: `baseline${baselineGeneration}:${i}` },
    );
  });
  const panels = [...groups].map(([unit, series]) => ({ yLabel: `PSD, ${unit}`, series }));
  const { markers, bands } = measuredMarks();
  drawLogLog($('psd-plot'), { title: 'Response PSDs', x: frequency, panels, markers, bands });
}

function renderConcave() {
  const m = state.scenario.vehicle.measured;
  $('concave-panel').hidden = !m;
  if (!m) return;
  const road = typeof state.scenario.road === 'string' ? state.scenario.road : 'custom';
  const same = state.scenario.speed_kmh === catalog.concave_test.speed_kmh && road === catalog.concave_test.road;
  $('concave-note').textContent = `Measured at ${m.speed_kmh} km/h on ${m.road}. ` +
    (same ? 'The scenario has the test conditions.' : `The scenario runs at ${state.scenario.speed_kmh} km/h on the ${road} road.`) +
    ' On the PSD plot: black dashed lines, measured cab-floor peaks; grey dotted, the thesis model; orange band, the measured front-axle resonance.';
  $('concave-conditions').disabled = same;
  concaveRows($('concave-table').tBodies[0], m, summary, variableIndex);
}

function status(text) {
  $('update-status').textContent = text;
}

function showError(text) {
  $('error-text').textContent = text;
  $('error-box').hidden = false;
}

function hideError() {
  $('error-box').hidden = true;
  $('error-text').textContent = '';
}

// ---------- deferred work: the URL, the suspension map, the Padé comparison ----------

function scheduleDeferred() {
  clearTimeout(deferTimer);
  deferTimer = setTimeout(runDeferred, DEFER_MS);
}

function runDeferred() {
  writeUrl();
  startContour();
  renderPade();
}

function writeUrl() {
  const hash = `#${encodeState(state, catalog)}`;
  if (location.hash !== hash) history.replaceState(null, '', hash);
  $('share-url').value = location.href;
  document.body.dataset.urlUpdate = String(updateCount);
}

let contour = null; // { job, key, gen, k, c, axles, placeCurrent }
let contourGen = 0;

function contourAxles() {
  return state.view.sweep.split(',').map(Number);
}

/** What the map depends on: everything but the swept suspensions' own values. */
function contourKey() {
  const s = clone(passiveScenario());
  for (const a of contourAxles()) {
    s.vehicle.axles[a].suspension_stiffness_n_per_m = 0;
    s.vehicle.axles[a].suspension_damping_ns_per_m = 0;
  }
  return JSON.stringify({ s, axles: state.view.sweep, n: state.view.grid, ranges });
}

/** Stops a map that no longer matches the controls. */
function contourCheck() {
  if (contour && contour.key !== contourKey()) {
    contourGen += 1;
    contour.job.free();
    contour = null;
    $('contour-plot').dataset.state = 'waiting';
    $('contour-status').textContent = 'waiting for the controls to settle…';
  }
}

function startContour() {
  contourCheck();
  if (contour) return;
  const n = state.view.grid;
  let job;
  try {
    job = new wasm.ContourJob(JSON.stringify(passiveScenario()), Uint32Array.from(contourAxles()), ranges.k[0], ranges.k[1], n, ranges.c[0], ranges.c[1], n);
  } catch (e) {
    $('contour-status').textContent = `The map could not be computed: ${e.message}`;
    return;
  }
  contourGen += 1;
  contour = { job, key: contourKey(), gen: contourGen, k: job.stiffness_n_per_m(), c: job.damping_ns_per_m(), t0: performance.now() };
  $('contour-plot').dataset.state = 'running';
  $('contour-progress').value = 0;
  const gen = contourGen;
  const step = () => {
    if (gen !== contourGen) return;
    let more;
    try {
      more = contour.job.step();
    } catch (e) {
      $('contour-status').textContent = `The map stopped: ${e.message}`;
      return;
    }
    drawContour();
    if (more) setTimeout(step, 0);
  };
  setTimeout(step, 0);
}

/** The current point of the map: the first swept suspension's k and c. */
function contourPoint() {
  const axles = contourAxles();
  const a = state.scenario.vehicle.axles[axles[0]];
  const same = axles.every((i) => {
    const b = state.scenario.vehicle.axles[i];
    return b.suspension_stiffness_n_per_m === a.suspension_stiffness_n_per_m && b.suspension_damping_ns_per_m === a.suspension_damping_ns_per_m;
  });
  return { k: a.suspension_stiffness_n_per_m, c: a.suspension_damping_ns_per_m, same, axle: axles[0] + 1 };
}

function drawContour() {
  if (!contour) return;
  const i = variableIndex[state.view.map];
  const info = catalog.variables[i];
  const done = contour.job.columns_done();
  const total = contour.c.length;
  const minimum = JSON.parse(contour.job.minimum(i));
  const point = contourPoint();
  contour.placeCurrent = drawHeatMap($('contour-plot'), {
    title: `${info.name} mean square over k and c`, k: contour.k, c: contour.c, values: contour.job.values(i),
    unit: info.mean_square_unit, current: point, minimum,
  });
  $('contour-progress').value = done / total;
  if (done < total) {
    $('contour-status').textContent = `computing: ${done} of ${total} damping columns`;
    return;
  }
  $('contour-plot').dataset.state = 'done';
  const secs = ((performance.now() - contour.t0) / 1000).toFixed(2);
  const where = (point.same ? '' : ` The circle shows axle ${point.axle}; the swept suspensions differ.`)
    + (state.scenario.control ? ' The map is of the passive vehicle.' : '');
  $('contour-status').textContent = minimum
    ? `Grid minimum ${exp3(minimum.mean_square)} ${info.mean_square_unit} at k = ${sig4(minimum.stiffness_n_per_m / 1000)} kN/m, c = ${sig4(minimum.damping_ns_per_m / 1000)} kN·s/m (${contour.k.length} × ${total} grid in ${secs} s).${where}`
    : '';
}

function placeContourPoint() {
  if (contour?.placeCurrent) {
    const p = contourPoint();
    contour.placeCurrent(p.k, p.c);
  }
}

let pade = null; // { cmp, key }

function renderPade() {
  if (!$('pade-box').open) return;
  const key = JSON.stringify({ ...passiveScenario(), inputs: 'pade1' });
  if (!pade || pade.key !== key) {
    const t0 = performance.now();
    let cmp;
    try {
      cmp = new wasm.PadeComparison(JSON.stringify(passiveScenario()));
    } catch (e) {
      $('pade-status').textContent = `The comparison could not be computed: ${e.message}`;
      return;
    }
    pade?.cmp.free();
    pade = { cmp, key, table: JSON.parse(cmp.table()), x: cmp.frequency_hz(), ms: performance.now() - t0 };
  }
  const shown = state.view.psd.map((k) => variableIndex[k]);
  const first = shown[0];
  const info = catalog.variables[first];
  drawLogLog($('pade-plot'), {
    title: `${info.name}: Padé-1 against exact delays`, x: pade.x,
    panels: [{
      yLabel: `PSD, ${info.psd_unit}`,
      series: [
        { name: `${info.name}, Padé-1`, color: '#1f77b4', y: pade.cmp.psd_pade1(first) },
        { name: `${info.name}, exact delays`, color: '#d62728', y: pade.cmp.psd_exact(first), dash: '5 3' },
      ],
    }],
  });
  padeTable($('pade-table'), pade.table, catalog.variables, shown);
  const passive = state.scenario.control ? ' of the passive vehicle' : '';
  $('pade-status').textContent = `Relative error of the mean squares${passive} against exact delays, for the variables shown above (computed in ${pade.ms.toFixed(0)} ms).`;
  $('pade-plot').dataset.state = 'done';
}

