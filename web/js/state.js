// The dashboard's state and its URL form. The URL is a hash of readable parameters, e.g.
//   #vehicle=thesis-optimum&speed=90&road=smooth&inputs=pade1&k=180000,300000,…&c=11000,…
//   &psd=tractor_bounce_acc,semitrailer_bounce_acc&map=tractor_bounce_acc&sweep=0,1,2,3,4&grid=41&link=0
// An imported vehicle that is not a preset travels whole as `vehicle_json`; a road given by
// coefficients as `road=α,σ`; a non-default frequency grid as `freq=min,max,points,spacing`
// and gravity as `g`; an active suspension as `control=lqg|h2-full|h2-lsm1|h2-lsm2` with
// `weights` (a preset or 14 numbers), `rho` (one or five numbers), `noise` (H2) and `tune`
// (`1`, or max_iterations,factor). Scenarios decoded from a URL are validated by the core before use.

export const DEFAULT_VIEW = Object.freeze({
  psd: ['tractor_bounce_acc', 'semitrailer_bounce_acc'],
  map: 'tractor_bounce_acc',
  sweep: '0,1,2,3,4',
  grid: 41,
  link: false,
});

export const GRID_SIZES = [11, 21, 41];

export function clone(value) {
  return JSON.parse(JSON.stringify(value));
}

/** "pade1", "pade6", "exact" or "uncorrelated" for the scenario's `inputs` value. */
export function inputsLabel(inputs) {
  if (typeof inputs === 'string') return inputs;
  return `pade${inputs.pade}`;
}

/** The scenario `inputs` value for a label: Padé orders above 1 are written {"pade": N}. */
export function inputsValue(label) {
  const m = /^pade(\d+)$/.exec(label);
  if (m && m[1] !== '1') return { pade: Number(m[1]) };
  return label;
}

/** The control select's value for a scenario's `control` field (absent: passive). */
export function controlLabel(control) {
  if (!control) return 'passive';
  return control.kind === 'h2' ? `h2-${control.measurements ?? 'full'}` : 'lqg';
}

/**
 * The `control` field for a control select value, keeping the weights, ρ, sensor noise and
 * tuning of `previous`; null for passive.
 */
export function controlFromLabel(label, previous, options) {
  if (label === 'passive') return null;
  const control = {
    kind: label === 'lqg' ? 'lqg' : 'h2',
    weights: previous?.weights ?? options.weight_presets[0],
    rho: previous?.rho ?? options.default_rho,
  };
  if (control.kind === 'h2') {
    control.measurements = label.slice(3);
    control.sensor_noise = previous?.sensor_noise ?? options.default_sensor_noise;
  }
  if (previous?.tune) control.tune = previous.tune;
  return control;
}

/** True when vehicles `a` and `b` differ at most in their suspension stiffness and damping. */
export function sameExceptSuspensions(a, b) {
  const strip = (v) => {
    const c = clone(v);
    for (const axle of c.axles ?? []) {
      axle.suspension_stiffness_n_per_m = 0;
      axle.suspension_damping_ns_per_m = 0;
    }
    return JSON.stringify(c);
  };
  return strip(a) === strip(b);
}

/** The preset whose vehicle `v` is, up to its suspensions, or null. */
export function presetOf(v, catalog) {
  const p = catalog.vehicles.find((p) => sameExceptSuspensions(p, v));
  return p ? p.name : null;
}

/** The hash (without '#') of `state` = { scenario, preset, baselineVehicle, view }. */
export function encodeState(state, catalog) {
  const s = state.scenario;
  const p = new URLSearchParams();
  p.set('vehicle', state.preset);
  if (state.preset === 'custom') p.set('vehicle_json', JSON.stringify(state.baselineVehicle));
  p.set('speed', String(s.speed_kmh));
  p.set('road', typeof s.road === 'string' ? s.road : `${s.road.alpha_per_m},${s.road.sigma_m}`);
  p.set('inputs', inputsLabel(s.inputs));
  p.set('k', s.vehicle.axles.map((a) => a.suspension_stiffness_n_per_m).join(','));
  p.set('c', s.vehicle.axles.map((a) => a.suspension_damping_ns_per_m).join(','));
  const f = s.frequency;
  const df = catalog.default_scenario.frequency;
  if (f.min_hz !== df.min_hz || f.max_hz !== df.max_hz || f.points !== df.points || f.spacing !== df.spacing) {
    p.set('freq', `${f.min_hz},${f.max_hz},${f.points},${f.spacing}`);
  }
  if (s.gravity_m_per_s2 !== catalog.default_scenario.gravity_m_per_s2) p.set('g', String(s.gravity_m_per_s2));
  const ctl = s.control;
  if (ctl) {
    p.set('control', controlLabel(ctl));
    p.set('weights', Array.isArray(ctl.weights) ? ctl.weights.join(',') : ctl.weights);
    p.set('rho', Array.isArray(ctl.rho) ? ctl.rho.join(',') : String(ctl.rho));
    if (ctl.kind === 'h2') p.set('noise', String(ctl.sensor_noise));
    if (ctl.tune === true) p.set('tune', '1');
    else if (ctl.tune) p.set('tune', `${ctl.tune.max_iterations},${ctl.tune.factor}`);
  }
  p.set('psd', state.view.psd.join(','));
  p.set('map', state.view.map);
  p.set('sweep', state.view.sweep);
  p.set('grid', String(state.view.grid));
  p.set('link', state.view.link ? '1' : '0');
  return p.toString();
}

function numbers(text, name, count) {
  const parts = text.split(',');
  const values = parts.map((t) => (t.trim() === '' ? NaN : Number(t)));
  if ((count && parts.length !== count) || values.some((v) => !Number.isFinite(v))) {
    const what = count === 1 ? 'a number' : `${count ?? 'one or more'} numbers separated by commas`;
    throw new Error(`link parameter "${name}" must be ${what}, not "${text}"`);
  }
  return values;
}

/**
 * The state a hash describes, with a scenario object still to be validated by the core.
 * Missing parameters take the default scenario's values; malformed ones are errors naming them.
 */
export function decodeState(hash, catalog) {
  const p = new URLSearchParams(hash.replace(/^#/, ''));
  const d = catalog.default_scenario;
  const presetName = p.get('vehicle') ?? d.vehicle.name;
  let baselineVehicle;
  let preset = presetName;
  if (presetName === 'custom') {
    try {
      baselineVehicle = JSON.parse(p.get('vehicle_json') ?? '');
    } catch {
      throw new Error('link parameter "vehicle_json" is not a JSON vehicle');
    }
  } else {
    const found = catalog.vehicles.find((v) => v.name === presetName);
    if (!found) {
      throw new Error(`link parameter "vehicle": unknown preset "${presetName}"; the presets are ${catalog.vehicles.map((v) => v.name).join(', ')}`);
    }
    baselineVehicle = clone(found);
  }
  const vehicle = clone(baselineVehicle);
  const axles = Array.isArray(vehicle.axles) ? vehicle.axles : [];
  for (const [name, field] of [['k', 'suspension_stiffness_n_per_m'], ['c', 'suspension_damping_ns_per_m']]) {
    if (p.has(name)) {
      numbers(p.get(name), name, axles.length).forEach((v, i) => { axles[i][field] = v; });
    }
  }
  const scenario = clone(d);
  scenario.vehicle = vehicle;
  if (p.has('speed')) scenario.speed_kmh = numbers(p.get('speed'), 'speed', 1)[0];
  if (p.has('road')) {
    const r = p.get('road');
    if (r.includes(',')) {
      const [alpha, sigma] = numbers(r, 'road', 2);
      scenario.road = { alpha_per_m: alpha, sigma_m: sigma };
    } else {
      scenario.road = r;
    }
  }
  if (p.has('inputs')) scenario.inputs = inputsValue(p.get('inputs'));
  if (p.has('freq')) {
    const parts = p.get('freq').split(',');
    if (parts.length !== 4) throw new Error('link parameter "freq" must be min_hz,max_hz,points,spacing');
    const [min, max, points] = numbers(parts.slice(0, 3).join(','), 'freq', 3);
    scenario.frequency = { min_hz: min, max_hz: max, points, spacing: parts[3] };
  }
  if (p.has('g')) scenario.gravity_m_per_s2 = numbers(p.get('g'), 'g', 1)[0];
  const label = p.get('control') ?? 'passive';
  if (!['passive', 'lqg', 'h2-full', 'h2-lsm1', 'h2-lsm2'].includes(label)) {
    throw new Error(`link parameter "control": unknown "${label}"; use passive, lqg, h2-full, h2-lsm1 or h2-lsm2`);
  }
  const control = controlFromLabel(label, null, catalog.control);
  if (control) {
    if (p.has('weights')) {
      const w = p.get('weights');
      control.weights = w.includes(',') ? numbers(w, 'weights', 14) : w;
    }
    if (p.has('rho')) {
      const rho = numbers(p.get('rho'), 'rho');
      control.rho = rho.length === 1 ? rho[0] : rho;
    }
    if (p.has('noise') && control.kind === 'h2') control.sensor_noise = numbers(p.get('noise'), 'noise', 1)[0];
    if (p.get('tune') === '1') {
      control.tune = true;
    } else if (p.has('tune')) {
      const [maxIterations, factor] = numbers(p.get('tune'), 'tune', 2);
      control.tune = { max_iterations: maxIterations, factor };
    }
    scenario.control = control;
  }
  const keys = new Set(catalog.variables.map((v) => v.key));
  const view = { ...DEFAULT_VIEW, psd: [...DEFAULT_VIEW.psd] };
  if (p.has('psd')) {
    const psd = p.get('psd').split(',').filter((k) => keys.has(k));
    if (psd.length) view.psd = psd;
  }
  if (keys.has(p.get('map'))) view.map = p.get('map');
  if (p.has('sweep') && /^[0-4](,[0-4])*$/.test(p.get('sweep'))) view.sweep = p.get('sweep');
  if (GRID_SIZES.includes(Number(p.get('grid')))) view.grid = Number(p.get('grid'));
  view.link = p.get('link') === '1';
  return { scenario, preset, baselineVehicle, view };
}
