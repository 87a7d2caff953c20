// The assessment views: ISO 2631-1 comfort at the driver's seat (a_v with its Annex C bands,
// A(8) against the action and limit values of Directive 2002/44/EC, the weighted seat PSDs),
// the ISO 8608 class of the road, the pavement loading of every axle with the road-friendly
// check of Directive 96/53/EC, and the warnings. Every number and every verdict (band, EU
// status, pass/fail) comes from core's summary; this file only lays them out and colours them.

import { clear, html } from './dom.js';
import { change, exp3, fixed, sig4 } from './format.js';
import { drawLogLog, PALETTE } from './plot.js';

const $ = (id) => document.getElementById(id);

/** The catalog's band index of each band name (for its colour class band-0 … band-5). */
function bandIndex(catalog, name) {
  return catalog.comfort.bands.findIndex((b) => b.name === name);
}

function bandRange(b) {
  return b.upper_m_per_s2 === null ? `above ${b.lower_m_per_s2} m/s²` : `${b.lower_m_per_s2}–${b.upper_m_per_s2} m/s²`;
}

/** The legend of the Annex C bands, once. */
export function buildComfortLegend(catalog) {
  const list = $('comfort-band-legend');
  clear(list);
  catalog.comfort.bands.forEach((b, i) => {
    html('li', { class: `band band-${i}` }, `${b.name}: ${bandRange(b)}`, list);
  });
  const c = catalog.comfort;
  const meter = $('comfort-a8-meter');
  meter.low = c.eu_action_value_m_per_s2;
  meter.high = c.eu_limit_value_m_per_s2;
  meter.max = 1.5 * c.eu_limit_value_m_per_s2;
  meter.optimum = 0;
}

function setValue(id, text, value) {
  const e = $(id);
  e.textContent = text;
  e.dataset.value = String(value);
}

/**
 * The comfort panel for `summary` (and the baseline's, for the change): a_v and its bands,
 * A(8) and its EU status, the weighted RMS values, the VDVs, and the weighted seat PSDs
 * `weighted(i)` on `frequency`; `baseWeighted(i)` are the baseline's, drawn thin.
 */
export function renderComfort(catalog, summary, base, frequency, weighted, baseWeighted, baseKey) {
  const c = summary.comfort;
  const b = base.comfort;
  setValue('comfort-av', `${sig4(c.a_v_m_per_s2)} m/s²`, c.a_v_m_per_s2);
  const av = $('comfort-av');
  av.className = `value band band-${bandIndex(catalog, c.comfort_bands[c.comfort_bands.length - 1])}`;
  $('comfort-av-change').textContent = ` (${change(c.a_v_m_per_s2, b.a_v_m_per_s2)} against the baseline, ${sig4(b.a_v_m_per_s2)} m/s²)`;
  const bands = $('comfort-bands');
  clear(bands);
  for (const name of c.comfort_bands) html('span', { class: `band band-${bandIndex(catalog, name)}`, 'data-band': name }, name, bands);
  setValue('comfort-a8', `${sig4(c.a8_m_per_s2)} m/s²`, c.a8_m_per_s2);
  $('comfort-a8-meter').value = Math.min(c.a8_m_per_s2, $('comfort-a8-meter').max);
  const eu = $('comfort-eu');
  eu.textContent = c.eu_2002_44;
  eu.dataset.status = c.eu_2002_44;
  eu.className = `eu ${c.eu_2002_44.replace(/ /g, '-')}`;
  const lim = catalog.comfort;
  $('comfort-eu-note').textContent = `Directive 2002/44/EC: action value ${lim.eu_action_value_m_per_s2} m/s², limit value ${lim.eu_limit_value_m_per_s2} m/s², for ${c.exposure_hours} h a day.`;
  setValue('comfort-awz', `${sig4(c.a_wz_m_per_s2)} m/s²`, c.a_wz_m_per_s2);
  setValue('comfort-awx', `${sig4(c.a_wx_m_per_s2)} m/s²`, c.a_wx_m_per_s2);
  setValue('comfort-awp', `${sig4(c.a_w_pitch_rad_per_s2)} rad/s²`, c.a_w_pitch_rad_per_s2);
  setValue('comfort-vdv', `${sig4(c.vdv_estimated_m_per_s1_75)} m/s¹·⁷⁵ (Gaussian ${sig4(c.vdv_gaussian_m_per_s1_75)})`, c.vdv_estimated_m_per_s1_75);
  $('comfort-seat').textContent = `Seat ${c.driver_x_m} m ahead of and ${c.driver_height_m} m above the tractor's CG; daily exposure ${c.exposure_hours} h.`;
  const groups = new Map();
  c.weighted_psd.forEach((w, i) => {
    if (!groups.has(w.psd_unit)) groups.set(w.psd_unit, []);
    const color = PALETTE[i % PALETTE.length];
    const label = `${w.weighting}-weighted ${w.key}`;
    groups.get(w.psd_unit).push(
      { name: label, color, y: weighted(i), width: 2.2 },
      { name: `${label}, baseline`, color, y: baseWeighted(i), width: 1.1, cacheKey: `${baseKey}:w${i}` },
    );
  });
  drawLogLog($('comfort-plot'), {
    title: 'ISO 2631-1 weighted seat PSDs', x: frequency,
    panels: [...groups].map(([unit, series]) => ({ yLabel: `weighted PSD, ${unit}`, series })),
  });
}

/** The ISO 8608 class of the road analysed, under the road selector. */
export function renderRoadClass(summary) {
  const r = summary.road;
  const e = $('road-class');
  e.textContent = `ISO 8608 class ${r.iso8608.class}: Gd(n0) = ${exp3(r.iso8608.gd_n0_m3)} m³ (α ${sig4(r.alpha_per_m)} 1/m, σ ${sig4(r.sigma_m)} m).`;
  e.dataset.class = r.iso8608.class;
}

/** Pavement loading per axle and the road-friendly verdict, then the warnings. */
export function renderPavement(catalog, summary, axleNames) {
  const body = $('road-damage-table').tBodies[0];
  clear(body);
  summary.road_damage.forEach((a, i) => {
    const tr = html('tr', { 'data-axle': String(a.axle) }, null, body);
    html('th', { scope: 'row' }, axleNames[i] ? `${a.axle} (${axleNames[i]})` : String(a.axle), tr);
    const cell = (cls, text, value) => html('td', { class: `num ${cls}`, 'data-value': String(value) }, text, tr);
    cell('load', sig4(a.static_load_n), a.static_load_n);
    cell('dlc', fixed(a.dlc, 4), a.dlc);
    cell('stress', fixed(a.road_stress_factor, 4), a.road_stress_factor);
    cell('lift-off', a.lift_off_probability < 1e-4 ? a.lift_off_probability.toExponential(2) : fixed(a.lift_off_probability, 4), a.lift_off_probability);
    cell('qv-f', fixed(a.quarter_vehicle_frequency_hz, 3), a.quarter_vehicle_frequency_hz);
    cell('qv-zeta', fixed(a.quarter_vehicle_damping_ratio, 3), a.quarter_vehicle_damping_ratio);
    html('td', { class: `friendly ${a.road_friendly ? 'better' : 'worse'}`, 'data-value': String(a.road_friendly) }, a.road_friendly ? 'pass' : 'fail', tr);
  });
  const c = catalog.comfort;
  const passed = summary.road_damage.filter((a) => a.road_friendly).length;
  $('pavement-summary').textContent = `Road-friendly (Directive 96/53/EC, Annex II): f ≤ ${c.road_friendly_max_frequency_hz} Hz and ζ ≥ ${c.road_friendly_min_damping_ratio} of the axle's quarter vehicle; ${passed} of ${summary.road_damage.length} axles pass. Pavement-wear factor (fourth-power wear relative to the static loads) ${fixed(summary.pavement_wear_factor, 4)}.`;
  const list = $('warnings');
  clear(list);
  if (summary.warnings.length === 0) html('li', { class: 'none' }, 'None: every linear-model assumption checked holds.', list);
  for (const w of summary.warnings) html('li', { class: 'warning' }, w, list);
  list.dataset.count = String(summary.warnings.length);
}
