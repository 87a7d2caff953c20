// The dashboard's state and its URL form. The URL is a hash of readable parameters, e.g.
//   #vehicle=thesis-optimum&speed=90&road=smooth&inputs=pade1&k=180000,300000,…&c=11000,…
//   &psd=tractor_bounce_acc,semitrailer_bounce_acc&map=tractor_bounce_acc&sweep=0,1,2,3,4&grid=41&link=0
// An imported vehicle that is not a preset travels whole as `vehicle_json`; a road given by
// coefficients as `road=α,σ`; a non-default frequency grid as `freq=min,max,points,spacing`
// and gravity as `g`. Scenarios decoded from a URL are validated by the core before use.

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
    throw new Error(`link parameter "${name}" must be ${count ?? 'a list of'} comma-separated numbers`);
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
