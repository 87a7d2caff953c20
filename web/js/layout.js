// What the page's controls and tables take from the vehicle's axle layout: core's vehicle_info
// (the response variables, 4 + 4N + 2 for N axles, the performance count, the coordinates and the
// map quantities), the slider pair of every axle and its ranges, the PSD choices and the map
// quantities.

import { html } from './dom.js';
import { DEFAULT_VIEW } from './state.js';

const $ = (id) => document.getElementById(id);

/**
 * The layout of `vehicle` from core, with a key that changes when anything the page builds from
 * it changes: { layout, key }, or null for a vehicle core refuses (the update reports it).
 */
export function vehicleLayout(wasm, vehicle) {
  let layout;
  try {
    layout = JSON.parse(wasm.vehicle_info(JSON.stringify({ vehicle })));
  } catch {
    return null;
  }
  return { layout, key: JSON.stringify([layout.variables, layout.performance_count, layout.coordinates, layout.quantities]) };
}

/** Keeps to the variables and the map quantities of `layout` what `view` shows (from a link or another vehicle). */
export function fitView(view, layout) {
  const keys = layout.variables.map((v) => v.key);
  view.psd = view.psd.filter((k) => keys.includes(k));
  if (view.psd.length === 0) view.psd = DEFAULT_VIEW.psd.filter((k) => keys.includes(k));
  if (view.psd.length === 0) view.psd = [keys[0]];
  if (!layout.quantities.some((q) => q.key === view.map)) view.map = layout.quantities[0].key;
}

/**
 * The PSD variable checkboxes (psd-var-KEY) and the map quantities (contour-var) of `layout`;
 * `onPsd(keys)` gets the variables checked after a change (at least one stays checked).
 */
export function buildLayoutChoices(layout, onPsd) {
  const vars = $('psd-vars');
  vars.replaceChildren();
  layout.variables.forEach((v) => {
    const label = html('label', {}, null, vars);
    const box = html('input', { type: 'checkbox', id: `psd-var-${v.key}`, value: v.key }, null, label);
    label.append(` ${v.name}`);
    box.addEventListener('change', () => {
      const chosen = layout.variables.map((x) => x.key).filter((k) => $(`psd-var-${k}`).checked);
      if (chosen.length === 0) { box.checked = true; return; }
      onPsd(chosen);
    });
  });
  const mapVar = $('contour-var');
  mapVar.replaceChildren();
  for (const q of layout.quantities) html('option', { value: q.key }, q.name, mapVar);
}

/**
 * The stiffness and damping rows of `count` axles (k1…kN, c1…cN), in kN/m and kN·s/m;
 * `onInput(axle, q, valueKilo, id)` gets a moved slider (0-based axle, q 'k' or 'c').
 */
export function buildAxleControls(count, onInput) {
  const box = $('axle-controls');
  box.replaceChildren();
  for (let i = 1; i <= count; i++) {
    const group = html('div', { class: 'axle', role: 'group', 'aria-labelledby': `axle${i}-title` }, null, box);
    html('h3', { id: `axle${i}-title` }, `Axle ${i}`, group);
    for (const [q, what, unit, step] of [['k', 'stiffness', 'kN/m', 1], ['c', 'damping', 'kN·s/m', 0.1]]) {
      const row = html('div', { class: 'row slider' }, null, group);
      html('label', { for: `${q}${i}` }, `${q}${i}, ${what}, ${unit}`, row);
      const range = html('input', { type: 'range', id: `${q}${i}`, step }, null, row);
      html('label', { for: `${q}${i}-value`, class: 'visually-hidden' }, `${q}${i}, ${what}, ${unit}, typed`, row);
      const typed = html('input', { type: 'number', id: `${q}${i}-value`, step: 'any', min: 0, inputmode: 'decimal' }, null, row);
      range.addEventListener('input', () => onInput(i - 1, q, Number(range.value), range.id));
      typed.addEventListener('change', () => onInput(i - 1, q, Number(typed.value), typed.id));
    }
  }
}

/** Slider ranges: the vehicle's design ranges (else `defaultRanges`), widened to hold its own suspensions (and a quarter more stiffness). */
export function sliderRanges(vehicle, defaultRanges) {
  const r = vehicle.suspension_ranges ?? defaultRanges;
  const ks = vehicle.axles.map((a) => a.suspension_stiffness_n_per_m);
  const cs = vehicle.axles.map((a) => a.suspension_damping_ns_per_m);
  const up = (x, step) => Math.ceil(x / step) * step;
  const down = (x, step) => Math.floor(x / step) * step;
  return {
    k: [Math.min(r.stiffness_n_per_m[0], down(Math.min(...ks), 1000)), Math.max(r.stiffness_n_per_m[1], up(1.25 * Math.max(...ks), 10_000))],
    c: [Math.min(r.damping_ns_per_m[0], down(Math.min(...cs), 100)), Math.max(r.damping_ns_per_m[1], up(1.25 * Math.max(...cs), 1000))],
  };
}
