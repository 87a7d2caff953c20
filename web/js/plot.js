// SVG plots drawn from arrays the core computed: log-log PSD panels, the pole map and the
// (k, c) heat map. Styles are SVG attributes, so an exported plot looks the same on its own.

import { clear, svg, svgText } from './dom.js';
import { tick, sig4 } from './format.js';

export const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];

const WIDTH = 760;
const signatures = new WeakMap(); // plot element → what its last full drawing showed
const MARGIN = { left: 78, right: 18, top: 16, bottom: 46 };
const PANEL_HEIGHT = 230;
const PANEL_GAP = 34;

function begin(el, height, title) {
  clear(el);
  el.setAttribute('viewBox', `0 0 ${WIDTH} ${height}`);
  el.setAttribute('width', WIDTH);
  el.setAttribute('height', height);
  el.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  svg('rect', { x: 0, y: 0, width: WIDTH, height, fill: '#fff' }, el);
  const t = svg('title', {}, el);
  t.textContent = title;
}

/** Ticks of a log axis over [lo, hi]: decades, with 2 and 5 when the span is short. */
function logTicks(lo, hi) {
  const out = [];
  const decades = Math.log10(hi / lo);
  const mult = decades <= 2.5 ? [1, 2, 5] : [1];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); e++) {
    for (const m of mult) {
      const v = m * 10 ** e;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push({ v, major: m === 1 });
    }
  }
  return out;
}

/** Ticks of a linear axis over [lo, hi], about `n` of them at 1, 2, 5 × 10^k steps. */
function linTicks(lo, hi, n = 6) {
  const raw = (hi - lo) / n;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) ?? raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

/** A y range of whole decades covering the positive finite values of `arrays`, at most 7 decades deep. */
function decadeRange(arrays) {
  let max = 0;
  let min = Infinity;
  for (const a of arrays) {
    for (let i = 0; i < a.length; i++) {
      const v = a[i];
      if (v > 0 && Number.isFinite(v)) {
        if (v > max) max = v;
        if (v < min) min = v;
      }
    }
  }
  if (!(max > 0)) return [1e-3, 1];
  const hi = 10 ** Math.ceil(Math.log10(max) + 1e-9);
  const lo = Math.max(10 ** Math.floor(Math.log10(min)), hi * 1e-7);
  return [lo, hi];
}

function logScale(lo, hi, a, b) {
  const l0 = Math.log10(lo);
  const k = (b - a) / (Math.log10(hi) - l0);
  return (v) => a + (Math.log10(v) - l0) * k;
}

function linScale(lo, hi, a, b) {
  const k = (b - a) / (hi - lo);
  return (v) => a + (v - lo) * k;
}

/** The path of (x[i], y[i]) with y > 0, clipped to [yLo, ∞). */
function logPath(x, y, sx, sy, yLo) {
  let d = '';
  let pen = false;
  for (let i = 0; i < x.length; i++) {
    const v = y[i];
    if (v > 0 && Number.isFinite(v)) {
      const py = sy(Math.max(v, yLo)).toFixed(1);
      d += `${pen ? 'L' : 'M'}${sx(x[i]).toFixed(1)} ${py}`;
      pen = true;
    } else {
      pen = false;
    }
  }
  return d;
}

/**
 * Log-log panels over a shared frequency axis.
 * spec = { title, x (Hz), panels: [{ yLabel, series: [{ name, color, y, faint, dash, cacheKey }] }],
 *          markers: [{ x, label, color, dash }], bands: [{ x0, x1, label, color }] }
 * A series with a `cacheKey` (unique to its data, e.g. the baseline) keeps its path while the
 * axes stay the same; then only the other curves are redrawn.
 */
export function drawLogLog(el, spec) {
  const n = Math.max(spec.panels.length, 1);
  const height = MARGIN.top + n * PANEL_HEIGHT + (n - 1) * PANEL_GAP + MARGIN.bottom;
  const x = spec.x;
  const [xLo, xHi] = [x[0], x[x.length - 1]];
  const [left, right] = [MARGIN.left, WIDTH - MARGIN.right];
  const sx = logScale(xLo, xHi, left, right);
  const yRanges = spec.panels.map((panel) => decadeRange(panel.series.map((s) => s.y)));
  const scaleY = (p) => {
    const top = MARGIN.top + p * (PANEL_HEIGHT + PANEL_GAP);
    return logScale(yRanges[p][0], yRanges[p][1], top + PANEL_HEIGHT, top);
  };
  // Same axes, marks and series as last time: only the curves without a cache key change.
  const signature = JSON.stringify({
    title: spec.title, x: [xLo, xHi, x.length], yRanges, markers: spec.markers, bands: spec.bands,
    panels: spec.panels.map((panel) => [panel.yLabel, panel.series.map((s) => [s.name, s.color, s.faint, s.dash, s.cacheKey])]),
  });
  if (signatures.get(el) === signature) {
    const paths = el.querySelectorAll('path[data-series]');
    let k = 0;
    spec.panels.forEach((panel, p) => {
      const sy = scaleY(p);
      for (const s of panel.series) {
        if (!s.cacheKey) paths[k].setAttribute('d', logPath(x, s.y, sx, sy, yRanges[p][0]));
        k += 1;
      }
    });
    return;
  }
  begin(el, height, spec.title);
  signatures.set(el, signature);
  const xTicks = logTicks(xLo, xHi);
  spec.panels.forEach((panel, p) => {
    const top = MARGIN.top + p * (PANEL_HEIGHT + PANEL_GAP);
    const bottom = top + PANEL_HEIGHT;
    const [yLo, yHi] = yRanges[p];
    const sy = scaleY(p);
    const g = svg('g', {}, el);
    for (const b of spec.bands ?? []) {
      const x0 = sx(Math.max(b.x0, xLo));
      const x1 = sx(Math.min(b.x1, xHi));
      if (x1 > x0) svg('rect', { x: x0, y: top, width: x1 - x0, height: PANEL_HEIGHT, fill: b.color, opacity: 0.15 }, g);
    }
    for (const t of xTicks) {
      const px = sx(t.v);
      svg('line', { x1: px, x2: px, y1: top, y2: bottom, stroke: t.major ? '#ccc' : '#eee' }, g);
      if (p === n - 1) svgText(g, px, bottom + 16, tick(t.v), { 'text-anchor': 'middle' });
    }
    for (const t of logTicks(yLo, yHi)) {
      const py = sy(t.v);
      svg('line', { x1: left, x2: right, y1: py, y2: py, stroke: t.major ? '#ccc' : '#eee' }, g);
      if (t.major) svgText(g, left - 6, py + 4, tick(t.v), { 'text-anchor': 'end' });
    }
    svg('rect', { x: left, y: top, width: right - left, height: PANEL_HEIGHT, fill: 'none', stroke: '#888' }, g);
    svgText(g, 16, (top + bottom) / 2, panel.yLabel, {
      'text-anchor': 'middle', transform: `rotate(-90 16 ${(top + bottom) / 2})`,
    });
    for (const m of spec.markers ?? []) {
      if (m.x < xLo || m.x > xHi) continue;
      const px = sx(m.x);
      const line = svg('line', { x1: px, x2: px, y1: top, y2: bottom, stroke: m.color, 'stroke-dasharray': m.dash ?? '4 3' }, g);
      svg('title', {}, line).textContent = m.label;
    }
    const clip = `clip-${el.id}-${p}`;
    const cp = svg('clipPath', { id: clip }, g);
    svg('rect', { x: left, y: top, width: right - left, height: PANEL_HEIGHT }, cp);
    const curves = svg('g', { 'clip-path': `url(#${clip})` }, g);
    for (const s of panel.series) {
      svg('path', {
        d: logPath(x, s.y, sx, sy, yLo), fill: 'none', stroke: s.color,
        'stroke-width': s.faint ? 1.2 : 1.8, opacity: s.faint ? 0.35 : 1,
        'stroke-dasharray': s.dash ?? 'none', 'data-series': s.name,
      }, curves);
    }
    const named = panel.series.filter((s) => !s.faint || s.legend);
    named.forEach((s, i) => {
      const ly = top + 16 + i * 16;
      svg('line', { x1: right - 210, x2: right - 188, y1: ly - 4, y2: ly - 4, stroke: s.color, 'stroke-width': 2, 'stroke-dasharray': s.dash ?? 'none', opacity: s.faint ? 0.5 : 1 }, g);
      svgText(g, right - 183, ly, s.name, { 'font-size': 11 });
    });
  });
  svgText(el, (left + right) / 2, height - 10, spec.xLabel ?? 'frequency, Hz', { 'text-anchor': 'middle' });
}

/**
 * The eigenvalues of `modes` (filled) and `baseline` (hollow, faint) in the upper complex
 * half-plane. The real axis spans the complex poles; real poles further left sit on the left
 * edge as arrows with their value.
 */
export function drawPoles(el, modes, baseline) {
  const height = 300;
  begin(el, height, 'Pole map');
  const all = [...modes, ...(baseline ?? [])];
  const complex = all.filter((m) => m.eigenvalue[1] > 0);
  const reMin = Math.min(-1, ...(complex.length ? complex : all).map((m) => m.eigenvalue[0])) * 1.15;
  const imMax = Math.max(1, ...all.map((m) => m.eigenvalue[1])) * 1.12;
  const [left, right, top, bottom] = [MARGIN.left, WIDTH - MARGIN.right, MARGIN.top, height - MARGIN.bottom];
  const sx = linScale(reMin, 0, left, right);
  const sy = linScale(0, imMax, bottom, top);
  for (const v of linTicks(reMin, 0)) {
    svg('line', { x1: sx(v), x2: sx(v), y1: top, y2: bottom, stroke: '#eee' }, el);
    svgText(el, sx(v), bottom + 16, String(v), { 'text-anchor': 'middle' });
  }
  for (const v of linTicks(0, imMax, 5)) {
    svg('line', { x1: left, x2: right, y1: sy(v), y2: sy(v), stroke: '#eee' }, el);
    svgText(el, left - 6, sy(v) + 4, String(v), { 'text-anchor': 'end' });
  }
  // Lines of constant damping ratio ζ: Im λ = −Re λ · √(1 − ζ²)/ζ.
  for (const zeta of [0.1, 0.2, 0.4, 0.7]) {
    const slope = Math.sqrt(1 - zeta * zeta) / zeta;
    let re = reMin;
    let im = -re * slope;
    if (im > imMax) { im = imMax; re = -im / slope; }
    svg('line', { x1: sx(0), y1: sy(0), x2: sx(re), y2: sy(im), stroke: '#bbb', 'stroke-dasharray': '2 3' }, el);
    const atTop = im >= imMax * 0.999;
    svgText(el, sx(re) + (atTop ? 0 : 4), sy(im) + (atTop ? 12 : -4), `ζ ${zeta}`, { 'font-size': 10, fill: '#888', 'text-anchor': atTop ? 'middle' : 'start' });
  }
  svg('rect', { x: left, y: top, width: right - left, height: bottom - top, fill: 'none', stroke: '#888' }, el);
  const offLeft = new Set();
  const place = (m, draw) => {
    const [re, im] = m.eigenvalue;
    if (re >= reMin) return draw(sx(re), sy(im));
    const key = re.toFixed(1);
    if (offLeft.has(key)) return null;
    offLeft.add(key);
    const y = bottom - 8 - 14 * (offLeft.size - 1);
    svg('path', { d: `M${left + 2} ${y}l8 -5v10z`, fill: '#555' }, el);
    svgText(el, left + 13, y + 4, `λ = ${re.toFixed(1)}`, { 'font-size': 10, fill: '#555' });
    return null;
  };
  for (const m of baseline ?? []) {
    place(m, (x, y) => svg('circle', { cx: x, cy: y, r: 5, fill: 'none', stroke: '#1f77b4', opacity: 0.45 }, el));
  }
  for (const m of modes) {
    const c = place(m, (x, y) => svg('circle', { cx: x, cy: y, r: 3.5, fill: '#d62728' }, el));
    if (c) svg('title', {}, c).textContent = `${m.label}: ${sig4(m.natural_frequency_hz)} Hz, ζ = ${m.damping_ratio.toFixed(3)}`;
  }
  svgText(el, (left + right) / 2, height - 10, 'Re λ, 1/s (filled: current, hollow: baseline)', { 'text-anchor': 'middle' });
  svgText(el, 16, (top + bottom) / 2, 'Im λ, rad/s', { 'text-anchor': 'middle', transform: `rotate(-90 16 ${(top + bottom) / 2})` });
}

// Viridis at nine stops.
const VIRIDIS = ['#440154', '#472d7b', '#3b528b', '#2c728e', '#21918c', '#28ae80', '#5ec962', '#addc30', '#fde725'];

function hex(c) {
  return [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
}

/** The viridis colour of t in [0, 1]. */
function viridis(t) {
  const x = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const f = x - i;
  const [a, b] = [hex(VIRIDIS[i]), hex(VIRIDIS[i + 1])];
  return `rgb(${a.map((v, j) => Math.round(v + (b[j] - v) * f)).join(',')})`;
}

/**
 * The heat map of a (k, c) grid on a log colour scale.
 * spec = { title, k (N/m), c (N·s/m), values (element ic·nk + ik, computed columns only),
 *          unit, current: { k, c } | null, minimum: { stiffness_n_per_m, damping_ns_per_m } | null }
 * Returns a function (k, c) that moves the current-point marker.
 */
export function drawHeatMap(el, spec) {
  const height = 420;
  begin(el, height, spec.title);
  const { k, c, values } = spec;
  const [left, right, top, bottom] = [MARGIN.left, WIDTH - MARGIN.right - 90, MARGIN.top, height - MARGIN.bottom];
  const nk = k.length;
  const nc = c.length;
  const dk = (k[nk - 1] - k[0]) / (nk - 1);
  const dc = (c[nc - 1] - c[0]) / (nc - 1);
  const sx = linScale(k[0] - dk / 2, k[nk - 1] + dk / 2, left, right);
  const sy = linScale(c[0] - dc / 2, c[nc - 1] + dc / 2, bottom, top);
  let lo = Infinity;
  let hi = 0;
  for (const v of values) {
    if (v > 0) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  }
  const span = hi > lo ? Math.log10(hi / lo) : 1;
  const w = (right - left) / nk + 0.5;
  const h = (bottom - top) / nc + 0.5;
  const cells = svg('g', { id: `${el.id}-cells` }, el);
  for (let i = 0; i < values.length; i++) {
    const ik = i % nk;
    const ic = Math.floor(i / nk);
    const v = values[i];
    svg('rect', {
      x: (sx(k[ik]) - w / 2).toFixed(1), y: (sy(c[ic]) - h / 2).toFixed(1), width: w.toFixed(1), height: h.toFixed(1),
      fill: v > 0 ? viridis(Math.log10(v / lo) / span) : '#ccc',
    }, cells);
  }
  svg('rect', { x: left, y: top, width: right - left, height: bottom - top, fill: 'none', stroke: '#888' }, el);
  for (const v of linTicks(k[0], k[nk - 1])) {
    svgText(el, sx(v), bottom + 16, String(v / 1000), { 'text-anchor': 'middle' });
  }
  for (const v of linTicks(c[0], c[nc - 1])) {
    svgText(el, left - 6, sy(v) + 4, String(v / 1000), { 'text-anchor': 'end' });
  }
  svgText(el, (left + right) / 2, height - 10, 'stiffness k, kN/m', { 'text-anchor': 'middle' });
  svgText(el, 16, (top + bottom) / 2, 'damping c, kN·s/m', { 'text-anchor': 'middle', transform: `rotate(-90 16 ${(top + bottom) / 2})` });
  if (spec.minimum) {
    const mx = sx(spec.minimum.stiffness_n_per_m);
    const my = sy(spec.minimum.damping_ns_per_m);
    const star = svg('path', { d: `M${mx} ${my - 8}L${mx + 7} ${my + 5}L${mx - 7} ${my + 5}Z`, fill: '#fff', stroke: '#000' }, el);
    svg('title', {}, star).textContent = 'grid minimum';
  }
  // The current point: placed by the returned function, hidden outside the grid.
  const marker = svg('g', { id: `${el.id}-current` }, el);
  svg('circle', { r: 7, fill: 'none', stroke: '#fff', 'stroke-width': 3 }, marker);
  svg('circle', { r: 7, fill: 'none', stroke: '#d62728', 'stroke-width': 1.5 }, marker);
  svg('title', {}, marker).textContent = 'current suspension';
  const placeCurrent = (kv, cv) => {
    const px = sx(kv);
    const py = sy(cv);
    const inside = px >= left && px <= right && py >= top && py <= bottom;
    marker.setAttribute('visibility', inside ? 'visible' : 'hidden');
    marker.setAttribute('transform', `translate(${px.toFixed(1)} ${py.toFixed(1)})`);
  };
  if (spec.current) placeCurrent(spec.current.k, spec.current.c);
  // Colour bar.
  const bx = right + 24;
  const steps = 40;
  for (let i = 0; i < steps; i++) {
    svg('rect', { x: bx, y: top + ((bottom - top) * i) / steps, width: 16, height: (bottom - top) / steps + 0.5, fill: viridis(1 - i / (steps - 1)) }, el);
  }
  if (hi > 0) {
    svgText(el, bx + 20, top + 10, sig4(hi), { 'font-size': 10 });
    svgText(el, bx + 20, bottom, sig4(lo), { 'font-size': 10 });
  }
  svgText(el, bx + 8, top - 4, spec.unit, { 'font-size': 10, 'text-anchor': 'middle' });
  return placeCurrent;
}
