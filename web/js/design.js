// "Optimise suspension": core's passive suspension design (docs/model.md §15) for the scenario
// shown, run in its own worker lane ('design') a few SQP iterations per step, with progress and
// a Stop button; the optimum can be applied to the sliders, and "Undo" puts back the suspensions
// it replaced. The objective, the suspensions set
// free and the number of starts are chosen here; bounds, limits and conditions take core's
// defaults for the scenario (its speed and road).

import { clear, html } from './dom.js';
import { sig4 } from './format.js';
import * as jobs from './jobs.js';
import { toKilo } from './fields.js';
import { clone } from './state.js';

const $ = (id) => document.getElementById(id);

/** { scenario() (the passive scenario shown), apply(stiffness, damping) }, set by app.js. */
let ctx = null;
let result = null; // the last finished design: { result, key (see designKey) }
let before = null; // the suspensions the optimum replaced: { stiffness, damping }, N/m and N·s/m

/** Fills the design controls and wires the buttons. */
export function setupDesign(context) {
  ctx = context;
  $('optimise').addEventListener('click', start);
  $('design-cancel').addEventListener('click', () => {
    jobs.cancel('design');
    finish('Stopped; press “Optimise suspension” to start again.');
  });
  $('design-apply').addEventListener('click', () => {
    if (!result) return;
    const axles = ctx.scenario().vehicle.axles;
    before = { stiffness: axles.map((a) => a.suspension_stiffness_n_per_m), damping: axles.map((a) => a.suspension_damping_ns_per_m) };
    $('undo-optimum').hidden = false;
    ctx.apply(result.result.stiffness_n_per_m, result.result.damping_ns_per_m);
  });
  $('undo-optimum').addEventListener('click', () => {
    if (!before) return;
    const { stiffness, damping } = before;
    forgetUndo();
    ctx.apply(stiffness, damping);
  });
}

/** The objective choices of the vehicle's layout (vehicle_info): its performance variables and the driver's a_v. */
export function setDesignLayout(layout) {
  const objective = $('design-objective');
  const chosen = objective.value;
  objective.replaceChildren();
  html('option', { value: '' }, 'the four body accelerations (relative to the current suspensions)', objective);
  const av = layout.quantities.find((q) => q.key === 'driver_a_v');
  if (av) html('option', { value: av.key }, av.name, objective);
  layout.variables.slice(0, layout.performance_count).forEach((v) => {
    html('option', { value: v.key }, `mean square of ${v.name}`, objective);
  });
  if ([...objective.options].some((o) => o.value === chosen)) objective.value = chosen;
}

function forgetUndo() {
  before = null;
  $('undo-optimum').hidden = true;
}

/** What a design depends on: the scenario without its design and its suspensions' values. */
function designKey(scenario) {
  const s = clone(scenario);
  delete s.design;
  for (const a of s.vehicle.axles) {
    a.suspension_stiffness_n_per_m = 0;
    a.suspension_damping_ns_per_m = 0;
  }
  return JSON.stringify(s);
}

/** After an update: the optimum applies only to the scenario it was computed for. */
export function designCheck() {
  // The suspensions before the optimum fit only a vehicle with as many axles.
  if (before && before.stiffness.length !== ctx.scenario().vehicle.axles.length) forgetUndo();
  if (!result) return;
  const stale = designKey(ctx.scenario()) !== result.key;
  $('design-apply').hidden = stale;
  $('design-stale').hidden = !stale;
}

/** The `design` field of the controls' choice. */
function designSpec() {
  const spec = { suspensions: $('design-suspensions').value, starts: Number($('design-starts').value) };
  if ($('design-objective').value) spec.objective = $('design-objective').value;
  return spec;
}

function finish(text) {
  $('design-status').textContent = text;
  $('design-cancel').hidden = true;
  $('optimise').disabled = false;
  $('design-box').dataset.state = 'stopped';
}

function start() {
  forgetUndo();
  const scenario = { ...ctx.scenario(), design: designSpec() };
  $('design-box').dataset.state = 'running';
  $('optimise').disabled = true;
  $('design-cancel').hidden = false;
  $('design-progress').value = 0;
  $('design-status').textContent = 'starting…';
  const t0 = performance.now();
  jobs.run('design', 'design', { scenario: JSON.stringify(scenario) }, (p) => {
    const runs = Math.max(p.runs_total, 1);
    $('design-progress').value = Math.min((p.runs_done + Math.min(p.iteration / 20, 0.9)) / runs, 1);
    const best = p.best_objective === null ? '' : `, best objective so far ${sig4(p.best_objective)}`;
    $('design-status').textContent = `optimising: run ${Math.min(p.runs_done + 1, runs)} of ${runs} (${p.stage}), SQP iteration ${p.iteration}${best}`;
  }).then((r) => {
    result = { result: r.result, key: designKey(scenario) };
    $('design-progress').value = 1;
    finish('');
    $('design-box').dataset.state = 'done';
    show(r.result, scenario, (performance.now() - t0) / 1000);
  }).catch((e) => {
    if (!e.cancelled) finish(`The design could not be computed: ${e.message}`);
  });
}

/** The optimum beside the scenario's suspensions, the objective and the active limits. */
function show(d, scenario, secs) {
  const o = d.objective;
  const change = o.baseline_value ? ` (${((o.value / o.baseline_value - 1) * 100).toFixed(1)} % against the current suspensions, ${sig4(o.baseline_value)})` : '';
  const active = d.constraints.filter((c) => c.active).map((c) => `${c.name}${c.suspension ? ` of suspension ${c.suspension}` : ''}${c.axle ? ` of axle ${c.axle}` : ''} = ${sig4(c.limit)}`);
  $('design-summary').dataset.objective = String(o.value);
  $('design-summary').textContent = `Objective ${o.name}: ${sig4(o.value)} ${o.unit}${change}; ${d.feasible ? 'every limit holds' : 'no point meets every limit: the least-violating one is shown'}; ${d.converged ? 'converged' : 'not converged'} after ${d.iterations} SQP iterations (${d.evaluations} evaluations, ${secs.toFixed(2)} s). Active limits: ${active.length ? active.join(', ') : 'none'}.`;
  const body = $('design-table').tBodies[0];
  clear(body);
  scenario.vehicle.axles.forEach((a, i) => {
    const tr = html('tr', { 'data-axle': String(i + 1) }, null, body);
    html('th', { scope: 'row' }, a.name ? `${i + 1} (${a.name})` : String(i + 1), tr);
    for (const [now, best] of [[a.suspension_stiffness_n_per_m, d.stiffness_n_per_m[i]], [a.suspension_damping_ns_per_m, d.damping_ns_per_m[i]]]) {
      html('td', { class: 'num now', 'data-value': String(now) }, String(toKilo(now)), tr);
      html('td', { class: `num optimum${best !== now ? ' changed' : ''}`, 'data-value': String(best) }, sig4(toKilo(best)), tr);
    }
  });
  designCheck();
}
