// SVG plots drawn from arrays the core computed: log-log PSD panels, the pole map, the
// (k, c) heat map and the design's Pareto front. Each plot is drawn at the pixel width of its
// container (so text keeps its size on a phone), its legend sits outside the axes, every curve
// has its own dash pattern, and a readout (hover, or the arrow keys on the focused plot) names
// the point under the cursor.
// Styles are SVG attributes, so an exported plot looks the same on its own.

import { clear, svg, svgText } from './dom.js';
import { tick, sig4 } from './format.js';

// At least 3:1 against white (checked by the browser test).
export const PALETTE = ['#1f77b4', '#d62728', '#2a8a2a', '#9467bd', '#b35900', '#0e7c86', '#8c564b', '#c2378f'];
// Dash patterns, one per curve of a panel: curves never differ by colour only.
export const DASHES = ['none', '8 3', '2 2', '10 3 2 3', '4 4', '1 3', '12 3 3 3', '6 2 2 2 2 2', '3 6', '14 4'];
const INK = '#222';
const MUTED = '#555';
const GRID = '#d9d9d9';
const FONT = 12;

const MIN_WIDTH = 300;
const MAX_WIDTH = 960;
const signatures = new WeakMap(); // plot element → what its last full drawing showed
const readouts = new WeakMap(); // plot element → { count, point(i), nearest(px, py) }

const widths = new WeakMap(); // plot element → its width, measured once (measuring forces a layout)

/** Width in pixels the plot gets: its container's, within [300, 960]. */
function plotWidth(el) {
  if (!widths.has(el)) {
    const w = el.parentElement?.clientWidth ?? 760;
    widths.set(el, Math.round(Math.min(MAX_WIDTH, Math.max(MIN_WIDTH, w || 760))));
  }
  return widths.get(el);
}

/** Forgets the measured widths (after the window changed size). */
export function forgetPlotWidths(elements) {
  for (const el of elements) widths.delete(el);
}

function margins(width) {
  const narrow = width < 520;
  return { left: narrow ? 58 : 74, right: 14, top: 14, bottom: 40 };
}

function begin(el, width, height, title) {
  clear(el);
  el.setAttribute('viewBox', `0 0 ${width} ${height}`);
  el.setAttribute('width', width);
  el.setAttribute('height', height);
  el.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  el.setAttribute('font-size', FONT);
  svg('rect', { x: 0, y: 0, width, height, fill: '#fff' }, el);
  const t = svg('title', {}, el);
  t.textContent = title;
}

/** Ticks of a log axis over [lo, hi] (both > 0): decades, with 2 and 5 when the span is short. */
export function logTicks(lo, hi) {
  if (!(lo > 0 && hi > lo && Number.isFinite(lo) && Number.isFinite(hi))) return [];
  const out = [];
  const decades = Math.log10(hi / lo);
  const mult = decades <= 2.5 ? [1, 2, 5] : [1];
  const first = Math.floor(Math.log10(lo));
  const last = Math.ceil(Math.log10(hi));
  for (let e = first; e <= last && out.length < 200; e++) {
    for (const m of mult) {
      const v = m * 10 ** e;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push({ v, major: m === 1 });
    }
  }
  return out;
}

/** Ticks of a linear axis over [lo, hi], about `n` of them at 1, 2, 5 × 10^k steps. */
export function linTicks(lo, hi, n = 6) {
  if (!(hi > lo && Number.isFinite(lo) && Number.isFinite(hi))) return [];
  const raw = (hi - lo) / n;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) ?? raw;
  const out = [];
  for (let i = Math.ceil(lo / step); i * step <= hi + step * 1e-9 && out.length < 100; i++) {
    const v = i * step;
    out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  }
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

/** Index of the first positive frequency (log axes skip 0 and below). */
function firstPositive(x) {
  let i = 0;
  while (i < x.length && !(x[i] > 0)) i++;
  return i;
}

/**
 * The path of (x[i], y[i]) for i ≥ i0 with y > 0, clipped to [yLo, ∞). Points closer than two
 * pixels apart are merged into their column's lowest and highest point, so a path has fewer
 * points than the plot has pixels and keeps every peak.
 */
function logPath(x, y, i0, sx, sy, yLo) {
  let d = '';
  let pen = false;
  let column = -Infinity;
  let lo = 0;
  let hi = 0;
  let px = 0;
  const flush = () => {
    if (column === -Infinity) return;
    d += `${pen ? 'L' : 'M'}${px.toFixed(1)} ${hi.toFixed(1)}`;
    pen = true;
    if (lo !== hi) d += `L${px.toFixed(1)} ${lo.toFixed(1)}`;
    column = -Infinity;
  };
  for (let i = i0; i < x.length; i++) {
    const v = y[i];
    if (!(v > 0 && Number.isFinite(v))) {
      flush();
      pen = false;
      continue;
    }
    const cx = sx(x[i]);
    const cy = sy(Math.max(v, yLo));
    const c = Math.floor(cx / 2);
    if (c !== column) {
      flush();
      column = c;
      px = cx;
      lo = cy;
      hi = cy;
    } else {
      if (cy > lo) lo = cy;
      if (cy < hi) hi = cy;
    }
  }
  flush();
  return d;
}

/** Lays out legend entries in rows below the axes; returns { height, place(g, y) }. */
function legendLayout(entries, left, right) {
  const rows = [];
  let row = [];
  let used = 0;
  for (const e of entries) {
    const w = 30 + e.name.length * FONT * 0.56 + 14;
    if (row.length && used + w > right - left) {
      rows.push(row);
      row = [];
      used = 0;
    }
    row.push({ ...e, x: left + used });
    used += w;
  }
  if (row.length) rows.push(row);
  return {
    height: rows.length * 17,
    place(g, y0) {
      rows.forEach((r, i) => {
        const y = y0 + i * 17 + 12;
        for (const e of r) {
          const item = svg('g', { class: 'legend-item' }, g);
          svg('line', { x1: e.x, x2: e.x + 24, y1: y - 4, y2: y - 4, stroke: e.color, 'stroke-width': e.width, 'stroke-dasharray': e.dash }, item);
          svgText(item, e.x + 30, y, e.name, { fill: INK });
        }
      });
    },
  };
}

/**
 * Log-log panels over a shared frequency axis.
 * spec = { title, x (Hz), xLabel, panels: [{ yLabel, series: [{ name, color, y, width, cacheKey }] }],
 *          markers: [{ x, label, color, dash }], bands: [{ x0, x1, label, color }] }
 * Each series of a panel gets its own dash pattern (by its position). A series with a
 * `cacheKey` (unique to its data, e.g. the baseline) keeps its path while the axes stay the
 * same; then only the other curves are redrawn. Frequencies ≤ 0 are left out.
 */
export function drawLogLog(el, spec) {
  const width = plotWidth(el);
  const m = margins(width);
  const panelHeight = width < 520 ? 200 : 230;
  const gap = 22;
  const n = Math.max(spec.panels.length, 1);
  const x = spec.x;
  const i0 = firstPositive(x);
  const valid = x.length - i0 >= 2 && x[x.length - 1] > x[i0];
  const [xLo, xHi] = valid ? [x[i0], x[x.length - 1]] : [0.1, 1];
  const [left, right] = [m.left, width - m.right];
  const sx = logScale(xLo, xHi, left, right);
  const yRanges = spec.panels.map((panel) => decadeRange(panel.series.map((s) => s.y)));
  const legends = spec.panels.map((panel) => legendLayout(panel.series.map((s, k) => ({
    name: s.name, color: s.color, width: s.width ?? 2, dash: DASHES[k % DASHES.length],
  })), left, right));
  // Below each panel: tick labels and the axis label (38 px), then its legend.
  const tops = [];
  let y = m.top;
  spec.panels.forEach((_, p) => {
    tops.push(y);
    y += panelHeight + 38 + legends[p].height + gap;
  });
  const height = y - gap + 6;
  const scaleY = (p) => logScale(yRanges[p][0], yRanges[p][1], tops[p] + panelHeight, tops[p]);
  const readout = {
    x, i0, n: x.length, panels: spec.panels, sx, scaleY, tops, panelHeight, left, right,
  };
  // Same axes, marks and series as last time: only the curves without a cache key change.
  const signature = JSON.stringify({
    width, title: spec.title, x: [xLo, xHi, x.length], yRanges, markers: spec.markers, bands: spec.bands,
    panels: spec.panels.map((panel) => [panel.yLabel, panel.series.map((s) => [s.name, s.color, s.width, s.cacheKey])]),
  });
  if (signatures.get(el) === signature) {
    const paths = el.querySelectorAll('path[data-series]');
    let k = 0;
    spec.panels.forEach((panel, p) => {
      const sy = scaleY(p);
      for (const s of panel.series) {
        if (!s.cacheKey) paths[k].setAttribute('d', logPath(x, s.y, i0, sx, sy, yRanges[p][0]));
        k += 1;
      }
    });
    setReadout(el, logLogReadout(readout));
    return;
  }
  begin(el, width, height, spec.title);
  signatures.set(el, signature);
  const xTicks = logTicks(xLo, xHi);
  spec.panels.forEach((panel, p) => {
    const top = tops[p];
    const bottom = top + panelHeight;
    const [yLo, yHi] = yRanges[p];
    const sy = scaleY(p);
    const g = svg('g', {}, el);
    for (const b of spec.bands ?? []) {
      const x0 = sx(Math.max(b.x0, xLo));
      const x1 = sx(Math.min(b.x1, xHi));
      if (x1 > x0) svg('rect', { x: x0, y: top, width: x1 - x0, height: panelHeight, fill: b.color, opacity: 0.15 }, g);
    }
    for (const t of xTicks) {
      const px = sx(t.v);
      if (t.major) svg('line', { x1: px, x2: px, y1: top, y2: bottom, stroke: GRID }, g);
      svgText(g, px, bottom + 15, tick(t.v), { 'text-anchor': 'middle', fill: INK });
    }
    for (const t of logTicks(yLo, yHi)) {
      if (!t.major) continue;
      const py = sy(t.v);
      svg('line', { x1: left, x2: right, y1: py, y2: py, stroke: GRID }, g);
      svgText(g, left - 5, py + 4, tick(t.v), { 'text-anchor': 'end', fill: INK });
    }
    svg('rect', { x: left, y: top, width: right - left, height: panelHeight, fill: 'none', stroke: MUTED }, g);
    svgText(g, 13, (top + bottom) / 2, panel.yLabel, {
      'text-anchor': 'middle', transform: `rotate(-90 13 ${(top + bottom) / 2})`, fill: INK,
    });
    svgText(g, right, bottom + 30, spec.xLabel ?? 'frequency, Hz', { 'text-anchor': 'end', fill: INK });
    for (const mk of spec.markers ?? []) {
      if (!(mk.x >= xLo && mk.x <= xHi)) continue;
      const px = sx(mk.x);
      const line = svg('line', { x1: px, x2: px, y1: top, y2: bottom, stroke: mk.color, 'stroke-width': 1.5, 'stroke-dasharray': mk.dash ?? '4 3' }, g);
      svg('title', {}, line).textContent = mk.label;
    }
    const clip = `clip-${el.id}-${p}`;
    const cp = svg('clipPath', { id: clip }, g);
    svg('rect', { x: left, y: top, width: right - left, height: panelHeight }, cp);
    const curves = svg('g', { 'clip-path': `url(#${clip})`, class: 'curves' }, g);
    panel.series.forEach((s, k) => {
      svg('path', {
        d: logPath(x, s.y, i0, sx, sy, yLo), fill: 'none', stroke: s.color,
        'stroke-width': s.width ?? 2, 'stroke-dasharray': DASHES[k % DASHES.length], 'data-series': s.name,
        'stroke-linejoin': 'round',
      }, curves);
    });
    const lg = svg('g', { class: 'legend' }, g);
    legends[p].place(lg, bottom + 38);
  });
  svg('g', { class: 'cursor' }, el);
  setReadout(el, logLogReadout(readout));
}

/** The readout of a log-log plot: frequency index i ↦ every series' value there. */
function logLogReadout(r) {
  return {
    count: r.n - r.i0,
    point(k) {
      const i = r.i0 + k;
      const f = r.x[i];
      const lines = [`${sig4(f)} Hz`];
      for (const panel of r.panels) {
        for (const s of panel.series) lines.push(`${s.name}: ${sig4(s.y[i])} ${panel.yLabel.replace(/^PSD, /, '')}`);
      }
      return { px: r.sx(f), py: r.tops[0], height: r.tops[r.tops.length - 1] + r.panelHeight - r.tops[0], lines, value: f };
    },
    nearest(px) {
      // Binary search on the monotone frequency grid.
      let lo = r.i0;
      let hi = r.n - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (r.sx(r.x[mid]) < px) lo = mid; else hi = mid;
      }
      const best = Math.abs(r.sx(r.x[lo]) - px) <= Math.abs(r.sx(r.x[hi]) - px) ? lo : hi;
      return best - r.i0;
    },
  };
}

function setReadout(el, readout) {
  const previous = readouts.get(el);
  readouts.set(el, readout);
  if (previous?.index !== undefined && previous.index < readout.count) {
    readout.index = previous.index;
    showCursor(el, readout.index, false);
  }
}

/** Draws the cursor of point `index` and writes its text to the plot's readout element. */
function showCursor(el, index, announce = true) {
  const r = readouts.get(el);
  const g = el.querySelector('g.cursor');
  if (!r || !g || !(r.count > 0)) return;
  const i = Math.max(0, Math.min(r.count - 1, index));
  r.index = i;
  const p = r.point(i);
  clear(g);
  el.appendChild(g); // on top
  if (p.height) {
    svg('line', { x1: p.px, x2: p.px, y1: p.py, y2: p.py + p.height, stroke: INK, 'stroke-width': 1 }, g);
  } else {
    svg('circle', { cx: p.px, cy: p.py, r: 8, fill: 'none', stroke: INK, 'stroke-width': 1.5 }, g);
  }
  const out = document.getElementById(`${el.id}-readout`);
  if (out) {
    out.textContent = p.lines.join(' · ');
    out.dataset.value = String(p.value);
    if (announce) out.dataset.index = String(i);
  }
}

/** Hover and keyboard readout for plot `el` (once per element). */
export function enableReadout(el) {
  if (el.dataset.readout) return;
  el.dataset.readout = '1';
  el.setAttribute('tabindex', '0');
  const local = (e) => {
    const box = el.getBoundingClientRect();
    const vb = el.viewBox.baseVal;
    const scale = vb && vb.width ? vb.width / box.width : 1;
    return [(e.clientX - box.left) * scale, (e.clientY - box.top) * scale];
  };
  el.addEventListener('pointermove', (e) => {
    const r = readouts.get(el);
    if (!r) return;
    const [px, py] = local(e);
    showCursor(el, r.nearest(px, py));
  });
  el.addEventListener('keydown', (e) => {
    const r = readouts.get(el);
    if (!r) return;
    const step = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 }[e.key];
    if (step === undefined && e.key !== 'Home' && e.key !== 'End') return;
    e.preventDefault();
    const big = Math.max(1, Math.round(r.count / 100));
    let i = r.index ?? 0;
    if (e.key === 'Home') i = 0;
    else if (e.key === 'End') i = r.count - 1;
    else i += step * (r.count > 200 && Math.abs(step) === 1 ? big : 1);
    showCursor(el, i);
  });
}

/** Grid lines and tick labels of linear axes: ticks `xs` on scale `sx`, `ys` on `sy`, in the box [left, right, top, bottom]. */
function linearGrid(el, xs, ys, sx, sy, [left, right, top, bottom]) {
  for (const v of xs) {
    svg('line', { x1: sx(v), x2: sx(v), y1: top, y2: bottom, stroke: GRID }, el);
    svgText(el, sx(v), bottom + 15, tick(v), { 'text-anchor': 'middle', fill: INK });
  }
  for (const v of ys) {
    svg('line', { x1: left, x2: right, y1: sy(v), y2: sy(v), stroke: GRID }, el);
    svgText(el, left - 5, sy(v) + 4, tick(v), { 'text-anchor': 'end', fill: INK });
  }
}

/** The index of the point of `points` ({ px, py }) nearest to pixel (px, py). */
function nearestPoint(points, px, py) {
  let best = 0;
  let dist = Infinity;
  points.forEach((p, i) => {
    const d = (p.px - px) ** 2 + (p.py - py) ** 2;
    if (d < dist) { dist = d; best = i; }
  });
  return best;
}

/**
 * The eigenvalues of `modes` (filled), `baseline` (hollow) and pinned sets (letters) in the
 * upper complex half-plane. The real axis spans the complex poles; real poles further left sit
 * on the left edge as arrows with their value.
 * pins = [{ letter, modes }]
 */
export function drawPoles(el, modes, baseline, pins = []) {
  const width = plotWidth(el);
  const m = margins(width);
  const height = 320;
  begin(el, width, height, 'Pole map');
  const all = [...modes, ...(baseline ?? []), ...pins.flatMap((p) => p.modes)];
  const complex = all.filter((md) => md.eigenvalue[1] > 0);
  const reMin = Math.min(-1, ...(complex.length ? complex : all).map((md) => md.eigenvalue[0])) * 1.15;
  const imMax = Math.max(1, ...all.map((md) => md.eigenvalue[1])) * 1.12;
  const [left, right, top, bottom] = [m.left, width - m.right, m.top, height - m.bottom - 18];
  const sx = linScale(reMin, 0, left, right);
  const sy = linScale(0, imMax, bottom, top);
  linearGrid(el, linTicks(reMin, 0), linTicks(0, imMax, 5), sx, sy, [left, right, top, bottom]);
  // Lines of constant damping ratio ζ: Im λ = −Re λ · √(1 − ζ²)/ζ.
  for (const zeta of [0.1, 0.2, 0.4, 0.7]) {
    const slope = Math.sqrt(1 - zeta * zeta) / zeta;
    let re = reMin;
    let im = -re * slope;
    if (im > imMax) { im = imMax; re = -im / slope; }
    svg('line', { x1: sx(0), y1: sy(0), x2: sx(re), y2: sy(im), stroke: '#767676', 'stroke-dasharray': '2 3' }, el);
    const atTop = im >= imMax * 0.999;
    svgText(el, sx(re) + (atTop ? 0 : 4), sy(im) + (atTop ? 13 : -4), `ζ ${zeta}`, { fill: MUTED, 'text-anchor': atTop ? 'middle' : 'start' });
  }
  svg('rect', { x: left, y: top, width: right - left, height: bottom - top, fill: 'none', stroke: MUTED }, el);
  const offLeft = new Set();
  const points = [];
  const place = (md, what, draw) => {
    const [re, im] = md.eigenvalue;
    if (re >= reMin) {
      const node = draw(sx(re), sy(im));
      points.push({ px: sx(re), py: sy(im), md, what });
      return node;
    }
    const key = re.toFixed(1);
    if (offLeft.has(key)) return null;
    offLeft.add(key);
    const yy = bottom - 8 - 15 * (offLeft.size - 1);
    svg('path', { d: `M${left + 2} ${yy}l8 -5v10z`, fill: MUTED }, el);
    svgText(el, left + 13, yy + 4, `λ = ${re.toFixed(1)}`, { fill: MUTED });
    return null;
  };
  for (const md of baseline ?? []) {
    place(md, 'baseline', (px, py) => svg('circle', { cx: px, cy: py, r: 5.5, fill: 'none', stroke: '#1f77b4', 'stroke-width': 1.5 }, el));
  }
  for (const pin of pins) {
    for (const md of pin.modes) {
      place(md, `pinned ${pin.letter}`, (px, py) => svgText(el, px, py + 4, pin.letter, { 'text-anchor': 'middle', 'font-weight': 'bold', fill: '#6b3fa0' }));
    }
  }
  for (const md of modes) {
    const c = place(md, 'current', (px, py) => svg('circle', { cx: px, cy: py, r: 3.5, fill: '#d62728' }, el));
    if (c) svg('title', {}, c).textContent = `${md.label}: ${sig4(md.natural_frequency_hz)} Hz, ζ = ${md.damping_ratio.toFixed(3)}`;
  }
  const legend = pins.length ? `filled: current, hollow: baseline, ${pins.map((p) => p.letter).join(', ')}: pinned` : 'filled: current, hollow: baseline';
  svgText(el, (left + right) / 2, height - 26, 'Re λ, 1/s', { 'text-anchor': 'middle', fill: INK });
  svgText(el, (left + right) / 2, height - 8, legend, { 'text-anchor': 'middle', fill: INK });
  svgText(el, 13, (top + bottom) / 2, 'Im λ, rad/s', { 'text-anchor': 'middle', transform: `rotate(-90 13 ${(top + bottom) / 2})`, fill: INK });
  svg('g', { class: 'cursor' }, el);
  points.sort((a, b) => a.px - b.px);
  setReadout(el, {
    count: points.length,
    point(i) {
      const p = points[i];
      const [re, im] = p.md.eigenvalue;
      return {
        px: p.px, py: p.py, value: re,
        lines: [`${p.what} ${p.md.label}`, `λ = ${re.toFixed(2)} ± ${im.toFixed(2)} j 1/s`, `${sig4(p.md.natural_frequency_hz)} Hz`, `ζ ${p.md.damping_ratio.toFixed(3)}`],
      };
    },
    nearest: (px, py) => nearestPoint(points, px, py),
  });
}

/**
 * A Pareto front: the objective (y) against the limit it was optimised under (x), on linear
 * axes. Feasible points are joined by the front's line and filled; infeasible ones are hollow.
 * spec = { title, xLabel, yLabel, front: [{ x, y, feasible, lines }],
 *          marks: [{ x, y, label, lines }] } (marks: the current vehicle, the optimum)
 */
export function drawPareto(el, spec) {
  const width = plotWidth(el);
  const m = margins(width);
  // The legend: one line, or on a narrow plot one line for the front and one for the marks.
  const marksText = spec.marks.map((mk, i) => `${i % 2 ? '◇' : '□'} ${mk.label}`).join(' · ');
  const frontText = 'line and dots: front (hollow: no point meets every limit)';
  const legend = width < 640 ? [frontText, marksText] : [`${frontText} · ${marksText}`];
  const height = 282 + 18 * legend.length;
  begin(el, width, height, spec.title);
  const all = [...spec.front, ...spec.marks].filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  const pad = (lo, hi) => {
    const span = hi - lo || Math.abs(hi) || 1;
    return [lo - 0.08 * span, hi + 0.08 * span];
  };
  const [xLo, xHi] = pad(Math.min(...all.map((p) => p.x)), Math.max(...all.map((p) => p.x)));
  const [yLo, yHi] = pad(Math.min(...all.map((p) => p.y)), Math.max(...all.map((p) => p.y)));
  const [left, right, top, bottom] = [m.left, width - m.right, m.top, height - m.bottom - 18 * legend.length];
  const sx = linScale(xLo, xHi, left, right);
  const sy = linScale(yLo, yHi, bottom, top);
  linearGrid(el, linTicks(xLo, xHi), linTicks(yLo, yHi, 5), sx, sy, [left, right, top, bottom]);
  svg('rect', { x: left, y: top, width: right - left, height: bottom - top, fill: 'none', stroke: MUTED }, el);
  const feasible = spec.front.filter((p) => p.feasible);
  if (feasible.length > 1) {
    svg('path', { d: feasible.map((p, i) => `${i ? 'L' : 'M'}${sx(p.x).toFixed(1)} ${sy(p.y).toFixed(1)}`).join(''), fill: 'none', stroke: PALETTE[0], 'stroke-width': 1.8 }, el);
  }
  const points = [];
  for (const p of spec.front) {
    const c = svg('circle', { cx: sx(p.x), cy: sy(p.y), r: 4, class: p.feasible ? 'front' : 'front infeasible', fill: p.feasible ? PALETTE[0] : '#fff', stroke: PALETTE[0], 'stroke-width': 1.5 }, el);
    svg('title', {}, c).textContent = p.lines.join(', ');
    points.push({ px: sx(p.x), py: sy(p.y), p });
  }
  const shapes = [
    (x, y) => `M${x - 5} ${y - 5}h10v10h-10z`, // square
    (x, y) => `M${x} ${y - 7}l7 7l-7 7l-7 -7z`, // diamond
  ];
  spec.marks.forEach((mk, i) => {
    const color = PALETTE[1 + i];
    const node = svg('path', { d: shapes[i % shapes.length](sx(mk.x), sy(mk.y)), class: 'mark', fill: 'none', stroke: color, 'stroke-width': 2 }, el);
    svg('title', {}, node).textContent = mk.lines.join(', ');
    points.push({ px: sx(mk.x), py: sy(mk.y), p: mk });
  });
  svgText(el, (left + right) / 2, bottom + 32, spec.xLabel, { 'text-anchor': 'middle', fill: INK });
  legend.forEach((line, i) => svgText(el, (left + right) / 2, bottom + 50 + 18 * i, line, { 'text-anchor': 'middle', fill: INK }));
  svgText(el, 13, (top + bottom) / 2, spec.yLabel, { 'text-anchor': 'middle', transform: `rotate(-90 13 ${(top + bottom) / 2})`, fill: INK });
  svg('g', { class: 'cursor' }, el);
  points.sort((a, b) => a.px - b.px);
  setReadout(el, {
    count: points.length,
    point(i) {
      const q = points[i];
      return { px: q.px, py: q.py, value: q.p.y, lines: q.p.lines };
    },
    nearest: (px, py) => nearestPoint(points, px, py),
  });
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
 *          unit, current: { k, c } | null, minimum: { stiffness_n_per_m, damping_ns_per_m } | null,
 *          pins: [{ letter, k, c }] }
 * Returns a function (k, c) that moves the current-point marker.
 */
export function drawHeatMap(el, spec) {
  const width = plotWidth(el);
  const m = margins(width);
  const height = Math.min(440, Math.max(300, width * 0.55));
  begin(el, width, height, spec.title);
  const { k, c, values } = spec;
  const [left, right, top, bottom] = [m.left, width - m.right - 80, m.top + 4, height - m.bottom];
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
  svg('rect', { x: left, y: top, width: right - left, height: bottom - top, fill: 'none', stroke: MUTED }, el);
  for (const v of linTicks(k[0], k[nk - 1], width < 520 ? 4 : 6)) {
    svgText(el, sx(v), bottom + 15, String(v / 1000), { 'text-anchor': 'middle', fill: INK });
  }
  for (const v of linTicks(c[0], c[nc - 1])) {
    svgText(el, left - 5, sy(v) + 4, String(v / 1000), { 'text-anchor': 'end', fill: INK });
  }
  svgText(el, (left + right) / 2, height - 8, 'stiffness k, kN/m', { 'text-anchor': 'middle', fill: INK });
  svgText(el, 13, (top + bottom) / 2, 'damping c, kN·s/m', { 'text-anchor': 'middle', transform: `rotate(-90 13 ${(top + bottom) / 2})`, fill: INK });
  if (spec.minimum) {
    const mx = sx(spec.minimum.stiffness_n_per_m);
    const my = sy(spec.minimum.damping_ns_per_m);
    const star = svg('path', { d: `M${mx} ${my - 8}L${mx + 7} ${my + 5}L${mx - 7} ${my + 5}Z`, fill: '#fff', stroke: '#000' }, el);
    svg('title', {}, star).textContent = 'grid minimum';
  }
  for (const p of spec.pins ?? []) {
    const px = sx(p.k);
    const py = sy(p.c);
    if (px < left || px > right || py < top || py > bottom) continue;
    svg('circle', { cx: px, cy: py, r: 8, fill: '#fff', stroke: '#000' }, el);
    svgText(el, px, py + 4, p.letter, { 'text-anchor': 'middle', 'font-weight': 'bold', fill: '#000' });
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
  const bx = right + 18;
  const steps = 40;
  for (let i = 0; i < steps; i++) {
    svg('rect', { x: bx, y: top + ((bottom - top) * i) / steps, width: 14, height: (bottom - top) / steps + 0.5, fill: viridis(1 - i / (steps - 1)) }, el);
  }
  if (hi > 0) {
    svgText(el, bx + 18, top + 10, sig4(hi), { fill: INK });
    svgText(el, bx + 18, bottom, sig4(lo), { fill: INK });
  }
  svgText(el, width - 4, top - 2 + 12, spec.unit, { 'text-anchor': 'end', fill: INK, transform: `translate(0 ${(bottom - top) / 2})` });
  svg('g', { class: 'cursor' }, el);
  setReadout(el, {
    count: values.length,
    point(i) {
      const ik = i % nk;
      const ic = Math.floor(i / nk);
      return {
        px: sx(k[ik]), py: sy(c[ic]), value: values[i],
        lines: [`k = ${sig4(k[ik] / 1000)} kN/m`, `c = ${sig4(c[ic] / 1000)} kN·s/m`, `${sig4(values[i])} ${spec.unit}`],
      };
    },
    nearest(px, py) {
      const ik = Math.max(0, Math.min(nk - 1, Math.round((px - sx(k[0])) / (sx(k[1] ?? k[0]) - sx(k[0]) || 1))));
      const ic = Math.max(0, Math.min(Math.floor((values.length - 1) / nk), Math.round((py - sy(c[0])) / (sy(c[1] ?? c[0]) - sy(c[0]) || 1))));
      return Math.min(values.length - 1, ic * nk + ik);
    },
  });
  return placeCurrent;
}
