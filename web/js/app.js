// The dashboard controller: reads the controls into a scenario, runs the core (WASM) on it and
// redraws the views. All numbers come from the core; this file only moves and draws them.
// Every analysis runs in a worker (jobs.js), at most one per animation frame, so the page's
// thread only draws: a slider dragged one step per frame is drawn at the display's rate. The
// suspension map, the Padé comparison, the design and the ride run in workers of their own,
// cancellable, with progress.
//
// Test hooks (stable): ids k1…kN, c1…cN (from the vehicle's axles), speed, road, inputs,
// vehicle, control, psd-plot, modes-table, ms-table, truck-view, ride-view, pin-scenario,
// driver-x, driver-height, exposure-hours, comfort-panel (comfort-av, comfort-a8, comfort-eu,
// comfort-plot), road-damage-table, warnings, optimise, undo-optimum, design-box data-state; body
// data-ready="1" after start-up; body data-update-ms (from the request to the drawn views of
// the last update, ms), data-compute-ms (its analysis alone, in the worker), data-update-count
// and data-update-where ("worker") after each update;
// body data-url-update (the update count the URL was last written for); contour-plot and
// pade-plot data-state ("running", "done"); truck-view data-frame (animation frames drawn),
// data-mode and data-state ("mode", "ride").

import {
  buildComfortLegend, renderComfort, renderComfortLine, renderPavement, renderPinnedAssessment, renderRoadClass,
} from './assessment.js';
import { designCheck, designSettings, setDesignLayout, setDesignSettings, setupDesign } from './design.js';
import { download, html } from './dom.js';
import { clearFieldErrors, controlOf, fromKilo, showFieldError, toKilo } from './fields.js';
import {
  contourCheck, contourStopped, drawContour, drawPade, mapSettled, passiveScenario, placeContourPoint, setContext, startContour, startPade, startRide,
  stopPade, stopRide, syncContourAxles,
} from './background.js';
import { sig4 } from './format.js';
import * as jobs from './jobs.js';
import { drawLogLog, drawPoles, enableReadout, forgetPlotWidths, PALETTE } from './plot.js';
import {
  clone, controlFromLabel, controlLabel, decodeState, DEFAULT_VIEW, encodeState, GRID_SIZES, inputsLabel, inputsValue, presetOf, roadLabel,
} from './state.js';
import { buildAxleControls, buildLayoutChoices, fitView, sliderRanges, vehicleLayout } from './layout.js';
import { forgetPins, pinned, setupPins } from './pins.js';
import { TruckView } from './truck.js';
import { concaveRows, controlRows, keyNumbers, MeanSquareTable, measuredMarks, ModesTable, StaticsTable } from './views.js';
import { loadWasm } from './wasm.js';

const $ = (id) => document.getElementById(id);
const DEFER_MS = 200; // quiet time before the URL, the map, the Padé view and the ride follow
const STATUS_MS = 150; // an analysis running longer than this says so under the controls
const CONTROL_LABELS = ['passive', 'lqg', 'h2-full', 'h2-lsm1', 'h2-lsm2'];
const PLOTS = ['psd-plot', 'comfort-plot', 'pole-map', 'contour-plot', 'pade-plot'];

let wasm;
let catalog;
let layout; // the vehicle's layout from core (vehicle_info): variables, performance_count, coordinates, quantities
let layoutKey = null; // what the layout-dependent controls and tables were built for
let layoutVehicle = null; // the baseline vehicle the layout was asked for
let variableIndex; // key → index
let state; // { scenario, preset, baselineVehicle, view }
let lastGood; // the state of the last successful update
let ranges; // slider ranges, N/m and N·s/m: { k: [lo, hi], c: [lo, hi] }
let current = null; // Analysis (see wrapResult)
let baseline = null;
let baselineGeneration = 0;
let pending = 0;
let frameRequested = false;
let updateCount = 0;
let updateGeneration = 0;
let deferTimer = null;
let tables;
let truck;
let axleCount = 0;
let lastEdited = null; // id of the control changed last (analysis errors are shown there)
let writtenHash = null;
const BASELINE = 1;
const CURRENT = 2;

// ---------- start-up ----------

loadWasm().then(({ bindings, module }) => {
  jobs.setModule(module);
  start(bindings);
}).catch((e) => {
  $('loading').textContent = `The model could not be loaded: ${e.message}`;
});

function start(bindings) {
  wasm = bindings;
  catalog = JSON.parse(wasm.catalog());
  truck = new TruckView($('truck-view'), $('truck-status'));
  buildComfortLegend(catalog);
  setContext({
    get state() { return state; },
    get lastGood() { return lastGood; },
    get ranges() { return ranges; },
    get pins() { return pinned(); },
    get layout() { return layout; },
    get variableIndex() { return variableIndex; },
    truck,
    shownIndices,
  });
  buildControls();
  tables = { statics: new StaticsTable($('statics-table'), []) };
  setupPins({
    state: () => state,
    lastGood: () => lastGood,
    current: () => current,
    layout: () => layout,
    drawable,
    redraw: () => { if (current) render(true); drawContour(); },
  });
  setupDesign({
    catalog,
    scenario: () => passiveScenario(lastGood.scenario),
    validate: (scenario) => wasm.normalize_scenario(JSON.stringify(scenario)),
    changed: writeUrl,
    apply: (stiffness, damping) => change(CURRENT, null, (s) => {
      s.scenario.vehicle.axles.forEach((a, i) => {
        a.suspension_stiffness_n_per_m = stiffness[i];
        a.suspension_damping_ns_per_m = damping[i];
      });
    }),
  });
  for (const id of PLOTS) enableReadout($(id));
  watchDetails();
  let initial;
  try {
    initial = location.hash.length > 1 ? decodeState(location.hash, catalog) : defaultState();
    initial.scenario = normalized(initial);
  } catch (e) {
    showError(`The link could not be used (${e.message}); showing the default scenario.`);
    initial = defaultState();
  }
  applyState(initial);
  $('loading').hidden = true;
  window.addEventListener('hashchange', followUrl);
  window.addEventListener('popstate', followUrl);
  let resizeTimer = null;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => {
      forgetPlotWidths(PLOTS.map($));
      if (current) { render(true); drawContour(); drawPade(); truck.build(); }
    }, 150);
  });
}

function defaultState() {
  const scenario = clone(catalog.default_scenario);
  return { scenario, preset: scenario.vehicle.name, baselineVehicle: clone(scenario.vehicle), view: clone(DEFAULT_VIEW) };
}

/**
 * The scenario of a decoded link, validated by core together with the link's design settings
 * (applyState keeps the settings in the design panel, not in the scenario).
 */
function normalized(decoded) {
  const design = decoded.design && Object.keys(decoded.design).length ? { design: decoded.design } : {};
  return JSON.parse(wasm.normalize_scenario(JSON.stringify({ ...decoded.scenario, ...design })));
}

/** Makes `next` the state (from a link, an import or the default) and updates everything. */
function applyState(next) {
  // The design settings live in the design panel, not in the analysed scenario.
  setDesignSettings(next.design ?? {});
  delete next.design;
  delete next.scenario.design;
  state = next;
  if (state.preset !== 'custom') state.preset = presetOf(state.scenario.vehicle, catalog) ?? 'custom';
  lastGood = clone(state);
  clearFieldErrors();
  syncControls();
  requestUpdate(BASELINE);
}

/** Follows a hash the user typed or Back/Forward brought. */
function followUrl() {
  if (location.hash === writtenHash || !catalog) return;
  let next;
  try {
    next = location.hash.length > 1 ? decodeState(location.hash, catalog) : defaultState();
    next.scenario = normalized(next);
  } catch (e) {
    showError(`The link could not be used (${e.message}); the view was not changed.`);
    return;
  }
  hideError();
  writtenHash = location.hash;
  applyState(next);
}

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
  for (const r of catalog.roads) option(road, r.key, `${r.key}: ${r.description} (α ${r.alpha_per_m} 1/m, σ ${r.sigma_m} m; ISO 8608 class ${r.iso8608_class})`);
  const iso = catalog.iso8608;
  for (const c of iso.classes) {
    const band = c.band_m3[1] === null ? `Gd(n0) above ${c.band_m3[0]} m³` : `Gd(n0) ${c.band_m3[0]}–${c.band_m3[1]} m³`;
    option(road, `iso8608-${c.class}`, `ISO 8608 class ${c.class} (${band}; σ ${Number(c.sigma_m.toPrecision(3))} m at α ${iso.default_alpha_per_m} 1/m)`);
  }
  option(road, 'custom', 'custom α and σ');
  road.addEventListener('change', () => change(BASELINE, 'road', (s) => {
    if (road.value === 'custom') {
      const r = resolvedRoad();
      s.scenario.road = { alpha_per_m: r.alpha_per_m, sigma_m: r.sigma_m };
    } else if (road.value.startsWith('iso8608-')) {
      s.scenario.road = { iso8608: road.value.slice('iso8608-'.length) };
    } else {
      s.scenario.road = road.value;
    }
  }));
  for (const [id, set] of [
    ['driver-x', (s, v) => { s.scenario.driver = { ...s.scenario.driver, x_m: v }; }],
    ['driver-height', (s, v) => { s.scenario.driver = { ...s.scenario.driver, height_m: v }; }],
    ['exposure-hours', (s, v) => { s.scenario.exposure_hours = v; }],
  ]) {
    // The baseline sits in the same seat for the same time: it is recomputed too.
    $(id).addEventListener('change', () => change(BASELINE, id, (s) => set(s, $(id).value.trim() === '' ? NaN : Number($(id).value))));
  }
  for (const id of ['road-alpha', 'road-sigma']) {
    $(id).addEventListener('change', () => change(BASELINE, id, (s) => {
      s.scenario.road = { alpha_per_m: Number($('road-alpha').value), sigma_m: Number($('road-sigma').value) };
    }));
  }

  const inputs = $('inputs');
  option(inputs, 'pade1', 'Padé-1 delays (thesis)');
  for (let n = 2; n <= catalog.max_pade_order; n++) option(inputs, `pade${n}`, `Padé-${n} delays`);
  option(inputs, 'exact', 'exact delays');
  option(inputs, 'uncorrelated', 'uncorrelated wheels');
  inputs.addEventListener('change', () => change(BASELINE, 'inputs', (s) => { s.scenario.inputs = inputsValue(inputs.value); }));

  buildControlOptions();
  $('speed').addEventListener('input', () => setSpeed(Number($('speed').value)));
  $('speed-value').addEventListener('change', () => setSpeed(Number($('speed-value').value)));

  $('link-axles').addEventListener('change', () => { state.view.link = $('link-axles').checked; scheduleDeferred(); });
  $('reset-suspensions').addEventListener('click', () => change(CURRENT, null, (s) => {
    s.baselineVehicle.axles.forEach((a, i) => {
      s.scenario.vehicle.axles[i].suspension_stiffness_n_per_m = a.suspension_stiffness_n_per_m;
      s.scenario.vehicle.axles[i].suspension_damping_ns_per_m = a.suspension_damping_ns_per_m;
    });
  }));

  const mapVar = $('contour-var');
  mapVar.addEventListener('change', () => { state.view.map = mapVar.value; lastGood.view.map = mapVar.value; drawContour(); scheduleDeferred(); });
  $('contour-axles').addEventListener('change', () => { state.view.sweep = $('contour-axles').value; lastGood.view.sweep = state.view.sweep; contourCheck(); scheduleDeferred(); });
  $('contour-n').addEventListener('change', () => { state.view.grid = Number($('contour-n').value); lastGood.view.grid = state.view.grid; contourCheck(); scheduleDeferred(); });
  $('contour-cancel').addEventListener('click', () => { jobs.cancel('background'); contourStopped('stopped; change a control to compute it again'); });
  $('pade-box').addEventListener('toggle', () => scheduleDeferred());
  $('pade-cancel').addEventListener('click', stopPade);
  $('compute-cancel').addEventListener('click', () => {
    workerNext = null;
    workerJob = null;
    jobs.cancel('analysis');
    computeStatus(null);
    state = clone(lastGood);
    syncControls();
    status('Stopped; the last computed values are shown.');
  });

  $('concave-conditions').addEventListener('click', () => change(BASELINE, null, (s) => {
    s.scenario.speed_kmh = catalog.concave_test.speed_kmh;
    s.scenario.road = catalog.concave_test.road;
  }));

  $('export-scenario').addEventListener('click', () => exportText('scenario', 'truckride-scenario.json', 'application/json'));
  $('export-results').addEventListener('click', () => exportText('results', 'truckride-results.json', 'application/json'));
  $('export-csv').addEventListener('click', () => exportText('csv', 'truckride-psd.csv', 'text/csv'));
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
  $('announce').addEventListener('click', announce);
  $('ride-view').addEventListener('click', () => {
    const on = $('ride-view').getAttribute('aria-pressed') !== 'true';
    $('ride-view').setAttribute('aria-pressed', String(on));
    $('ride-view').textContent = on ? 'Show the selected mode' : 'Ride over the road';
    if (on) startRide(); else stopRide();
  });
  $('truck-play').addEventListener('click', () => {
    const on = $('truck-play').getAttribute('aria-pressed') !== 'true';
    $('truck-play').setAttribute('aria-pressed', String(on));
    $('truck-play').textContent = on ? 'Pause' : 'Play';
    truck.play(on);
  });
}

/**
 * Asks core for the layout of the state's vehicle and, when it differs from the one shown,
 * rebuilds what depends on it: the PSD choices, the map quantities, the mean-square and modes
 * tables and the design objectives.
 */
function refreshLayout() {
  layoutVehicle = state.baselineVehicle;
  const next = vehicleLayout(wasm, state.scenario.vehicle);
  if (!next) return; // an invalid vehicle is reported by the update; the last layout stays
  for (const view of [state.view, lastGood?.view].filter(Boolean)) fitView(view, next.layout);
  if (next.key === layoutKey) return;
  const rebuilt = layoutKey !== null;
  ({ layout, key: layoutKey } = next);
  variableIndex = Object.fromEntries(layout.variables.map((v, i) => [v.key, i]));
  buildLayoutChoices(layout, (chosen) => {
    state.view.psd = chosen;
    lastGood.view.psd = chosen;
    renderPsd();
    renderKeyNumbers();
    drawPade();
    scheduleDeferred();
  });
  tables.ms = new MeanSquareTable($('ms-table'), layout.variables, layout.performance_count);
  tables.modes = new ModesTable($('modes-table'), layout.coordinates, selectMode);
  setDesignLayout(layout);
  weightOptions(layout.weight_presets);
  // Pins of another layout have other variables: they are let go.
  if (rebuilt) forgetPins();
}

/** True when the current analysis has the variables of the layout (not of a vehicle still being analysed). */
function drawable() {
  return Boolean(current) && current.summary.variables.length === layout.variables.length;
}

/** The active-suspension controls: kind, weights, ρ, sensor noise, tuning. */
function buildControlOptions() {
  const options = catalog.control;
  $('control').addEventListener('change', () => change(CURRENT, 'control', (s) => {
    const control = controlFromLabel($('control').value, s.scenario.control, controlOptions());
    if (control) s.scenario.control = control;
    else delete s.scenario.control;
  }));
  const weights = $('control-weights');
  weightOptions(options.weight_presets);
  weights.addEventListener('change', () => change(CURRENT, 'control-weights', (s) => { s.scenario.control.weights = weights.value; }));
  $('control-rho').addEventListener('change', () => {
    const values = $('control-rho').value.split(',').map((t) => (t.trim() === '' ? NaN : Number(t)));
    if (values.some((v) => !Number.isFinite(v))) {
      clearFieldErrors();
      showFieldError('control-rho', 'ρ: enter one number, or one per actuator separated by commas.');
      return;
    }
    change(CURRENT, 'control-rho', (s) => { s.scenario.control.rho = values.length === 1 ? values[0] : values; });
  });
  $('control-noise').addEventListener('change', () => change(CURRENT, 'control-noise', (s) => {
    s.scenario.control.sensor_noise = Number($('control-noise').value);
  }));
  $('control-tune').addEventListener('change', () => change(CURRENT, 'control-tune', (s) => {
    if ($('control-tune').checked) s.scenario.control.tune = true;
    else delete s.scenario.control.tune;
  }));
}

/** The control options of the catalog with the weight presets of the vehicle's layout. */
function controlOptions() {
  if (!layout) return catalog.control;
  return { ...catalog.control, layout_weight_presets: layout.weight_presets, default_weights: layout.default_weights };
}

/** The weight presets offered (those of the vehicle's layout) and "imported values". */
function weightOptions(presets) {
  const weights = $('control-weights');
  weights.replaceChildren();
  for (const name of presets) option(weights, name, name === 'table-4.1' ? 'thesis Table 4.1' : name);
  option(weights, 'custom', 'imported values', { disabled: '' });
}

/** The road's α and σ: a preset's, an ISO class's (at its α, by default the catalog's), or its own. */
function resolvedRoad() {
  const r = state.scenario.road;
  if (typeof r === 'string') return catalog.roads.find((x) => x.key === r);
  if (r.iso8608 && r.sigma_m === undefined) {
    const c = catalog.iso8608.classes.find((x) => x.class === r.iso8608);
    return c && { alpha_per_m: catalog.iso8608.default_alpha_per_m, sigma_m: c.sigma_m };
  }
  return r;
}

/** Asks core which control and input options combine with the rest of the scenario. */
function syncCombinations() {
  const s = state.scenario;
  const inputs = [...$('inputs').options].map((o) => o.value);
  const candidates = [
    ...CONTROL_LABELS.map((label) => {
      const c = controlFromLabel(label, s.control, controlOptions());
      const { control: _c, ...rest } = s;
      return c ? { ...rest, control: c } : rest;
    }),
    ...inputs.map((label) => ({ ...s, inputs: inputsValue(label) })),
  ];
  const problems = JSON.parse(wasm.scenario_problems(JSON.stringify(candidates)));
  const reasons = [];
  const mark = (select, value, problem) => {
    const o = [...select.options].find((x) => x.value === value);
    const selected = select.value === value;
    o.disabled = Boolean(problem) && !selected;
    o.title = problem ? problem.message : '';
    if (problem && !selected) reasons.push(`${o.textContent.replace(/ \(not available\)$/, '')}: ${problem.message.replace(/^invalid [^:]+: /, '')}`);
    o.textContent = o.textContent.replace(/ \(not available\)$/, '') + (problem && !selected ? ' (not available)' : '');
  };
  CONTROL_LABELS.forEach((label, i) => mark($('control'), label, problems[i]));
  inputs.forEach((label, i) => mark($('inputs'), label, problems[CONTROL_LABELS.length + i]));
  $('combo-hint').textContent = reasons.length ? `Not available with the rest of this scenario: ${reasons.join(' ')}` : '';
}

/** Puts the state into every control. */
function syncControls() {
  const s = state.scenario;
  if (state.baselineVehicle !== layoutVehicle) refreshLayout();
  if (s.vehicle.axles.length !== axleCount) {
    axleCount = s.vehicle.axles.length;
    buildAxleControls(axleCount, (axle, q, kilo, id) => setSuspension(axle, q, fromKilo(kilo), id));
  }
  const vehicle = $('vehicle');
  const custom = vehicle.querySelector('option[value="custom"]');
  custom.disabled = state.preset !== 'custom';
  custom.textContent = state.preset === 'custom' ? `imported: ${state.baselineVehicle.name || 'unnamed vehicle'}` : 'imported vehicle';
  vehicle.value = state.preset;
  $('truck-title').textContent = `The truck: ${s.vehicle.name || 'imported vehicle'}`;
  const ctl = s.control;
  $('control').value = controlLabel(ctl);
  $('control-options').hidden = !ctl;
  $('control-noise-row').hidden = ctl?.kind !== 'h2';
  if (ctl) {
    const weights = $('control-weights');
    const customWeights = Array.isArray(ctl.weights);
    weights.querySelector('option[value="custom"]').disabled = !customWeights;
    weights.value = customWeights ? 'custom' : ctl.weights;
    $('control-rho').value = Array.isArray(ctl.rho) ? ctl.rho.join(', ') : String(ctl.rho);
    $('control-noise').value = ctl.kind === 'h2' ? String(ctl.sensor_noise) : '';
    $('control-tune').checked = Boolean(ctl.tune);
  }
  const speed = $('speed');
  speed.max = String(Math.max(150, Math.ceil(s.speed_kmh)));
  speed.value = String(s.speed_kmh);
  $('speed-value').value = String(s.speed_kmh);
  const road = $('road');
  road.value = typeof s.road === 'string' ? s.road : s.road.iso8608 ? `iso8608-${s.road.iso8608}` : 'custom';
  $('custom-road').hidden = road.value !== 'custom';
  const r = resolvedRoad();
  if (r) {
    $('road-alpha').value = String(r.alpha_per_m);
    $('road-sigma').value = String(r.sigma_m);
  }
  $('inputs').value = inputsLabel(s.inputs);
  $('driver-x').value = String(s.driver?.x_m ?? '');
  $('driver-height').value = String(s.driver?.height_m ?? '');
  $('exposure-hours').value = String(s.exposure_hours ?? '');
  const cf = catalog.comfort;
  $('driver-height').max = String(cf.max_driver_height_m);
  $('exposure-hours').max = String(cf.max_exposure_hours);
  $('driver-hint').textContent = `The seat lies from the rearmost tractor axle to ${cf.max_driver_ahead_of_steer_axle_m} m ahead of the steer axle, 0 to ${cf.max_driver_height_m} m above the tractor's CG (a preset puts it ${cf.default_driver_height_m} m up, over the steer axle); exposure over 0 up to ${cf.max_exposure_hours} h a day (default ${cf.default_exposure_hours} h).`;
  ranges = sliderRanges(state.baselineVehicle, catalog.default_suspension_ranges);
  s.vehicle.axles.forEach((a, i) => {
    const title = $(`axle${i + 1}-title`);
    title.textContent = a.name ? `Axle ${i + 1} (${a.name})` : `Axle ${i + 1}`;
    for (const [q, field] of [['k', 'suspension_stiffness_n_per_m'], ['c', 'suspension_damping_ns_per_m']]) {
      const range = $(`${q}${i + 1}`);
      range.min = String(toKilo(ranges[q][0]));
      range.max = String(toKilo(ranges[q][1]));
      range.value = String(toKilo(a[field]));
      $(`${q}${i + 1}-value`).value = String(toKilo(a[field]));
    }
  });
  $('link-axles').checked = state.view.link;
  for (const v of layout.variables) $(`psd-var-${v.key}`).checked = state.view.psd.includes(v.key);
  $('contour-var').value = state.view.map;
  $('contour-n').value = String(GRID_SIZES.includes(state.view.grid) ? state.view.grid : DEFAULT_VIEW.grid);
  syncCombinations();
}

/** Applies `mutate` to the state and schedules an update of kind `kind`; `source` is the control's id. */
function change(kind, source, mutate) {
  hideError();
  lastEdited = source;
  mutate(state);
  syncControls();
  requestUpdate(kind);
}

function setSpeed(v) {
  hideError();
  lastEdited = 'speed-value';
  state.scenario.speed_kmh = v;
  $('speed-value').value = String(v);
  if ($('speed').value !== String(v)) $('speed').value = String(v);
  requestUpdate(BASELINE);
}

/** Sets stiffness (q = 'k') or damping ('c', SI) of suspension `axle` (0-based), of all when linked. */
function setSuspension(axle, q, v, source) {
  hideError();
  lastEdited = source.replace(/^([kc]\d+)$/, '$1-value');
  const field = q === 'k' ? 'suspension_stiffness_n_per_m' : 'suspension_damping_ns_per_m';
  const axles = state.view.link ? state.scenario.vehicle.axles.map((_, i) => i) : [axle];
  for (const i of axles) {
    state.scenario.vehicle.axles[i][field] = v;
    const range = $(`${q}${i + 1}`);
    const typed = $(`${q}${i + 1}-value`);
    if (i !== axle || document.activeElement !== range) range.value = String(toKilo(v));
    if (document.activeElement !== typed) typed.value = String(toKilo(v));
  }
  requestUpdate(CURRENT);
}

function choosePreset(name) {
  const v = catalog.vehicles.find((x) => x.name === name);
  if (!v) return;
  change(BASELINE, 'vehicle', (s) => {
    s.preset = name;
    s.baselineVehicle = clone(v);
    s.scenario.vehicle = clone(v);
    s.scenario.driver = clone(catalog.comfort.default_drivers[catalog.vehicles.indexOf(v)]);
  });
}

async function importScenario() {
  const input = $('import-file');
  const file = input.files[0];
  if (!file) return;
  input.value = '';
  const limit = catalog.max_scenario_bytes;
  if (file.size > limit) {
    showError(`Import of “${file.name}” refused, nothing was changed: the file is ${(file.size / 1048576).toFixed(1)} MiB; scenario files of at most ${(limit / 1048576).toFixed(0)} MiB are accepted.`);
    return;
  }
  const text = await file.text();
  let scenario;
  let design;
  try {
    scenario = JSON.parse(wasm.normalize_scenario(text));
    design = JSON.parse(text.replace(/^\uFEFF/, '')).design; // as written, not as resolved
  } catch (e) {
    showError(`Import of “${file.name}” failed, nothing was changed: ${e.message}`);
    return;
  }
  const preset = presetOf(scenario.vehicle, catalog);
  hideError();
  applyState({
    scenario,
    preset: preset ?? 'custom',
    baselineVehicle: preset ? clone(catalog.vehicles.find((x) => x.name === preset)) : clone(scenario.vehicle),
    view: state.view,
    design: design ?? designSettings(),
  });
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

/** An analysis made in a worker. */
function wrapResult(r) {
  return {
    summary: JSON.parse(r.summary), frequency: r.frequency, sideView: JSON.parse(r.sideView), psd: (i) => r.psd[i], weighted: (i) => r.weighted[i],
  };
}

function runUpdate() {
  frameRequested = false;
  const kind = pending;
  pending = 0;
  const text = JSON.stringify(state.scenario);
  const problem = JSON.parse(wasm.scenario_problems(text));
  if (problem) {
    failed(problem.message, problem.field);
    return;
  }
  updateInWorker(text, Boolean(kind & BASELINE) || !baseline);
}

let workerJob = null; // { started } while an analysis runs in the worker
let workerNext = null; // the newest request that waits for it: { text, needBase }
const RESTART_MS = 500; // a worker analysis running longer than this is stopped for a newer one

/**
 * Runs the analysis in the worker. A newer request waits for a running analysis that started
 * less than RESTART_MS ago (so a drag keeps getting drawn at the worker's pace) and replaces it
 * otherwise (a slow design is not finished when the controls have moved on).
 */
function updateInWorker(text, needBase) {
  if (workerJob && performance.now() - workerJob.started < RESTART_MS) {
    workerNext = { text, needBase: needBase || workerNext?.needBase };
    return;
  }
  workerNext = null;
  const generation = ++updateGeneration;
  const snapshot = clone(state);
  const t0 = performance.now();
  const job = { started: t0, status: setTimeout(() => computeStatus('Computing the analysis in the background…'), STATUS_MS) };
  workerJob = job;
  const done = () => {
    clearTimeout(job.status);
    if (workerJob === job) workerJob = null;
    if (workerNext && generation === updateGeneration) {
      const next = workerNext;
      workerNext = null;
      updateInWorker(next.text, next.needBase);
    } else if (!workerJob) {
      computeStatus(null);
    }
  };
  jobs.run('analysis', 'analysis', { scenario: text, baseline: needBase ? JSON.stringify(baselineScenario()) : null })
    .then((r) => {
      if (generation !== updateGeneration) return;
      document.body.dataset.computeMs = r.ms.toFixed(2);
      const latest = state;
      state = snapshot; // what was analysed
      show(wrapResult(r.current), r.baseline ? wrapResult(r.baseline) : null, t0);
      state = latest;
      done();
    })
    .catch((e) => {
      if (!e.cancelled && generation === updateGeneration) {
        computeStatus(null);
        failed(e.message, null);
      }
      done();
    });
}

/** An update failed: the message goes next to the control it is about, the views keep the last values. */
function failed(message, field) {
  if (!current) {
    // Nothing valid was shown yet (a link to a vehicle that cannot be analysed): start over.
    showError(`The link's scenario cannot be analysed (${message}); showing the default scenario.`);
    applyState(defaultState());
    return;
  }
  clearFieldErrors();
  const id = (field && controlOf(field, state.scenario)) || lastEdited;
  const text = `${message}. The views show the last valid values.`;
  if (!id || !showFieldError(id, text)) showError(text);
  document.body.dataset.failed = String(Number(document.body.dataset.failed ?? 0) + 1);
}

function show(next, nextBase, t0) {
  clearFieldErrors();
  if (nextBase) {
    baseline = nextBase;
    baselineGeneration += 1;
  }
  current = next;
  lastGood = clone(state);
  render();
  void document.body.offsetHeight; // style and layout of the new views count too
  const ms = performance.now() - t0;
  updateCount += 1;
  document.body.dataset.updateMs = ms.toFixed(2);
  document.body.dataset.updateCount = String(updateCount);
  document.body.dataset.updateWhere = 'worker';
  document.body.dataset.ready = '1';
  designCheck();
  contourCheck();
  scheduleDeferred();
}

/**
 * Draws the current analysis: the results column at once; the tables and plots of the views
 * below at once when any of them is on screen, else when the update settles (a drag then
 * spends its frames on what is seen).
 */
function render(everything = false) {
  if (!drawable()) return;
  const summary = current.summary;
  const mode = Math.min(state.view.mode ?? 0, summary.modes.length - 1);
  renderPsd();
  renderRoadClass(summary);
  renderComfortLine(catalog, summary);
  renderKeyNumbers();
  syncContourAxles(current.sideView);
  truck.setVehicle(current.sideView);
  truck.setMode(summary.modes[mode], mode);
  detailsDirty = true;
  if (everything || detailsOnScreen()) renderDetails(everything);
}

let detailsDirty = false;
let comfortPlotDirty = false; // the weighted seat PSDs wait while their panel is off screen
let comfortPlotAt = -Infinity; // when they were drawn last
const COMFORT_PLOT_MS = 100; // while a slider moves they follow at most ten times a second
const onScreen = new Set(); // sections of the views that intersect the viewport

function detailsOnScreen() {
  return onScreen.size > 0 || !('IntersectionObserver' in window);
}

/** Watches which sections of the views are on screen; one coming into view is brought up to date. */
function watchDetails() {
  if (!('IntersectionObserver' in window)) return;
  const observer = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (e.isIntersecting) onScreen.add(e.target); else onScreen.delete(e.target);
    }
    if ((detailsDirty || comfortPlotDirty) && onScreen.size && current) renderDetails();
  });
  for (const section of document.querySelectorAll('.views > section')) observer.observe(section);
}

/** The tables, the pole map and the panels of the views below the results column. */
function renderDetails(settledNow = false) {
  if (!drawable()) return;
  detailsDirty = false;
  const summary = current.summary;
  const base = baseline.summary;
  const now = performance.now();
  const seen = !('IntersectionObserver' in window) || onScreen.has($('comfort-panel'));
  const plot = settledNow || (seen && now - comfortPlotAt >= COMFORT_PLOT_MS);
  comfortPlotDirty = !plot;
  if (plot) comfortPlotAt = now;
  renderComfort(catalog, summary, base, plot && { x: current.frequency, y: current.weighted, base: baseline.weighted, key: `baseline${baselineGeneration}` });
  renderPavement(catalog, summary, state.scenario.vehicle.axles.map((a) => a.name));
  renderPinnedAssessment(catalog, pinned());
  tables.ms.update(summary, base, pinned());
  const method = {
    lyapunov: 'Lyapunov covariance analysis',
    'delayed-lyapunov': 'the closed-form covariance with exact delays',
    quadrature: 'integration of the PSD',
  }[summary.mean_square_method];
  $('ms-method').textContent = `Mean squares by ${method} (accuracy ${summary.mean_square_accuracy.toExponential(1)}); change of the mean square against the preset's suspensions on the same road, speed and inputs (+ is larger).`;
  tables.modes.update(summary.modes, base.modes, pinned());
  drawPoles($('pole-map'), summary.modes, base.modes, pinned().map((p) => ({ letter: p.letter, modes: p.summary.modes })));
  tables.statics.setNames(state.scenario.vehicle.axles.map((a) => a.name));
  tables.statics.update(summary, pinned());
  tables.modes.select(Math.min(state.view.mode ?? 0, summary.modes.length - 1));
  renderConcave();
  renderControl();
  placeContourPoint();
}

/** The shown variables' RMS and change beside the PSD plot. */
function renderKeyNumbers() {
  if (!drawable()) return;
  keyNumbers($('key-numbers'), shownIndices(), layout.variables, current.summary, baseline.summary, pinned());
}

function selectMode(i) {
  state.view.mode = i;
  if (lastGood) lastGood.view.mode = i;
  tables.modes.select(i);
  truck.setMode(current.summary.modes[i], i);
  if ($('ride-view').getAttribute('aria-pressed') === 'true') $('ride-view').click();
  scheduleDeferred();
}

function shownIndices() {
  return state.view.psd.map((k) => variableIndex[k]);
}

function renderControl() {
  const summary = current.summary;
  const c = summary.control;
  $('control-panel').hidden = !c;
  if (!c) return;
  const kind = c.kind === 'lqg' ? 'Full-state LQG' : `H2 with a Kalman filter, ${c.measurements} measurements, sensor noise ${c.sensor_noise}`;
  const rho = c.rho.every((r) => r === c.rho[0]) ? String(c.rho[0]) : c.rho.join(', ');
  const filter = c.filter_riccati ? `, filter Riccati ${c.filter_riccati.relative_residual.toExponential(1)}` : '';
  const tuning = c.tuning ? ` Tuning: ${c.tuning.message} (${c.tuning.steps.length} designs).` : '';
  $('control-summary').textContent = `${kind}; ρ = ${rho}. Relative residuals: control Riccati ${c.control_riccati.relative_residual.toExponential(1)}${filter}, closed-loop covariance ${c.covariance_residual.toExponential(1)}.${tuning} The PSD plot, the key numbers, the mean-square table below and this table show the closed loop; the modes, the map and the Padé comparison are the passive vehicle's.`;
  const controlled = pinned().filter((p) => p.summary.control);
  controlRows($('control-table'), $('actuator-table'), c, summary, layout.variables, controlled);
}

function sameGrid(a, b) {
  return a.length === b.length && a[0] === b[0] && a[a.length - 1] === b[b.length - 1];
}

/** PSD panels of the chosen variables, one panel per PSD unit, with the baseline and the pins. */
function renderPsd() {
  if (!drawable()) return;
  const groups = new Map();
  state.view.psd.forEach((key, n) => {
    const i = variableIndex[key];
    const info = layout.variables[i];
    if (!groups.has(info.psd_unit)) groups.set(info.psd_unit, []);
    const color = PALETTE[n % PALETTE.length];
    const series = groups.get(info.psd_unit);
    series.push({ name: info.name, color, y: current.psd(i), width: 2.2 });
    series.push({ name: `${info.name}, baseline`, color, y: baseline.psd(i), width: 1.1, cacheKey: `baseline${baselineGeneration}:${i}` });
    for (const pin of pinned()) {
      if (sameGrid(pin.frequency, current.frequency)) {
        series.push({ name: `${info.name}, pinned ${pin.letter}`, color, y: pin.psd[i], width: 1.5, cacheKey: `pin${pin.letter}${pin.id}:${i}` });
      }
    }
  });
  const panels = [...groups].map(([unit, series]) => ({ yLabel: `PSD, ${unit}`, series }));
  const { markers, bands } = measuredMarks(state.scenario.vehicle);
  drawLogLog($('psd-plot'), { title: 'Response PSDs', x: current.frequency, panels, markers, bands });
}

function renderConcave() {
  const m = state.scenario.vehicle.measured;
  $('concave-panel').hidden = !m;
  if (!m) return;
  const road = roadLabel(state.scenario.road);
  const same = state.scenario.speed_kmh === catalog.concave_test.speed_kmh && road === catalog.concave_test.road;
  $('concave-note').textContent = `Measured at ${m.speed_kmh} km/h on ${m.road}. ` +
    (same ? 'The scenario has the test conditions.' : `The scenario runs at ${state.scenario.speed_kmh} km/h on the ${road} road.`) +
    ' On the PSD plot: black dashed lines, measured cab-floor peaks; grey dotted, the thesis model; orange band, the measured front-axle resonance.';
  $('concave-conditions').disabled = same;
  concaveRows($('concave-table').tBodies[0], m, current.summary, variableIndex);
}

function status(text) {
  $('update-status').textContent = text;
}

/** Puts the key numbers into the live region (on request, or once an update settles). */
function announce() {
  if (!drawable()) return;
  const parts = shownIndices().map((i) => {
    const v = layout.variables[i];
    return `${v.name} RMS ${sig4(current.summary.variables[i].rms)} ${v.unit}`;
  });
  status(`Updated: ${parts.join('; ')}.`);
}

function showError(text) {
  $('error-text').textContent = text;
  $('error-box').hidden = false;
}

function hideError() {
  $('error-box').hidden = true;
  $('error-text').textContent = '';
}

function computeStatus(text) {
  $('compute-status').hidden = !text;
  if (text) $('compute-text').textContent = text;
}

async function exportText(what, name, type) {
  if (!current) return;
  try {
    const r = await jobs.run('export', 'export', { scenario: JSON.stringify(lastGood.scenario), what });
    download(name, type, r.text);
  } catch (e) {
    if (!e.cancelled) showError(`The export failed: ${e.message}`);
  }
}

// ---------- deferred work: the URL, the suspension map, the Padé comparison, the ride ----------

function scheduleDeferred() {
  clearTimeout(deferTimer);
  deferTimer = setTimeout(runDeferred, DEFER_MS);
}

function runDeferred() {
  if ((detailsDirty || comfortPlotDirty) && current) renderDetails(true);
  writeUrl();
  startContour();
  if (mapSettled()) startPade();
  if ($('ride-view').getAttribute('aria-pressed') === 'true') startRide();
  announce();
}

function writeUrl() {
  const { hash, complete } = encodeState({ ...lastGood, design: designSettings() }, catalog);
  const target = hash ? `#${hash}` : '';
  if (location.hash !== target) history.replaceState(null, '', target || location.pathname + location.search);
  writtenHash = location.hash;
  $('share-url').value = location.href;
  $('link-note').textContent = complete ? '' : 'This imported vehicle is too large for a link: the link holds the rest of the view; share the vehicle with “Scenario JSON”.';
  document.body.dataset.urlUpdate = String(updateCount);
}

