// Pinned scenarios: up to three analyses kept as letters A–C, drawn beside the current one in
// the PSDs, the tables, the pole map and the suspension map. A pin keeps its scenario, its
// summary and its PSDs, so it costs no computation once made.

import { html } from './dom.js';
import { clone, controlLabel, inputsLabel, roadLabel } from './state.js';

const $ = (id) => document.getElementById(id);
const LETTERS = ['A', 'B', 'C'];

/** { state(), lastGood(), current(), layout(), drawable(), redraw() }, set by app.js. */
let ctx = null;
let list = [];
let ids = 0;

/** The pins, oldest first: { id, letter, label, scenario, summary, frequency, psd }. */
export function pinned() {
  return list;
}

/** Wires the pin and unpin-all buttons. */
export function setupPins(context) {
  ctx = context;
  $('pin-scenario').addEventListener('click', pinScenario);
  $('unpin-all').addEventListener('click', () => { list = []; changed(); });
}

/** Lets every pin go (their variables belong to another layout). */
export function forgetPins() {
  if (!list.length) return;
  list = [];
  listChanged();
}

function label(s) {
  const base = ctx.state().baselineVehicle.axles;
  const changedAxles = s.vehicle.axles
    .map((a, i) => (a.suspension_stiffness_n_per_m !== base[i]?.suspension_stiffness_n_per_m
      || a.suspension_damping_ns_per_m !== base[i]?.suspension_damping_ns_per_m ? i + 1 : null))
    .filter((i) => i !== null);
  const road = roadLabel(s.road);
  return `${s.vehicle.name || 'imported'}, ${s.speed_kmh} km/h, ${road}, ${inputsLabel(s.inputs)}, ${controlLabel(s.control)}${changedAxles.length ? `, suspensions of axle ${changedAxles.join(', ')} changed` : ''}`;
}

function pinScenario() {
  if (!ctx.drawable() || list.length >= LETTERS.length) return;
  const current = ctx.current();
  const scenario = ctx.lastGood().scenario;
  list.push({
    id: ++ids,
    letter: LETTERS.find((l) => !list.some((p) => p.letter === l)),
    label: label(scenario),
    scenario: clone(scenario),
    summary: current.summary,
    frequency: Float64Array.from(current.frequency),
    psd: ctx.layout().variables.map((_, i) => Float64Array.from(current.psd(i))),
  });
  changed();
}

function changed() {
  listChanged();
  ctx.redraw();
}

/** The pin buttons and the pin and unpin controls. */
function listChanged() {
  const box = $('pin-list');
  box.replaceChildren();
  for (const pin of list) {
    const b = html('button', { type: 'button', class: 'unpin', 'data-letter': pin.letter, title: `Remove pin ${pin.letter}` }, `${pin.letter}: ${pin.label} ×`, box);
    b.addEventListener('click', () => { list = list.filter((p) => p !== pin); changed(); });
  }
  $('pin-scenario').disabled = list.length >= LETTERS.length;
  $('pin-scenario').title = list.length >= LETTERS.length ? 'At most three scenarios can be pinned; remove one first.' : '';
  $('unpin-all').hidden = list.length === 0;
}
