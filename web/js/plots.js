// Plots with uPlot (copied from npm into vendor/ at build time): time histories against tbar with an
// optional second result overlaid, the views tables declare (V-g, V-f, the flutter boundary, Cp(x/c),
// ...) with their marks at summary figures, and the suppression map; every plot exports to PNG and SVG.
import uPlot from '../vendor/uplot/uPlot.esm.js';
import { el, fmt } from './common.js';

export const COLORS = ['#1f5fae', '#c0392b', '#2e8b57', '#8e44ad', '#d35400', '#16a085'];
const B_COLORS = ['#e67e22', '#7d3c98'];  // the compared result: orange, purple, dashed

/// The paper's figure panels: each is a title, a y label and the history columns drawn on it.
export const HISTORY_PANELS = [
  { key: 'alpha', title: 'Pitch α', y: 'α [deg]', series: ['alpha_deg'] },
  { key: 'xi', title: 'Plunge ξ = h/b', y: 'ξ', series: ['xi'] },
  { key: 'beta', title: 'Flap β and its command', y: 'β [deg]', series: ['beta_deg', 'beta_cmd_deg'] },
  { key: 'ch', title: 'Hinge moment coefficient Ch', y: 'Ch', series: ['ch'] },
  { key: 'power', title: 'Power coefficient Ch dβ/dτ̄', y: 'C_P power', series: ['power_coefficient'] },
  { key: 'sensor', title: 'Sensor output (filtered acceleration)', y: 'sensor', series: ['sensor'] },
  { key: 'cl', title: 'Lift coefficient Cl', y: 'Cl', series: ['cl'] },
  { key: 'cm', title: 'Moment coefficient Cm', y: 'Cm', series: ['cm'] },
];

const LABELS = { alpha_deg: 'α', xi: 'ξ', beta_deg: 'β', beta_cmd_deg: 'β command', ch: 'Ch',
  power_coefficient: 'power coeff.', sensor: 'sensor', cl: 'Cl', cm: 'Cm' };

function finiteCount(arr) {
  let n = 0;
  for (const v of arr || []) if (typeof v === 'number' && Number.isFinite(v)) n++;
  return n;
}

/// Puts several (x, ys) sets on one sorted x axis, with nulls where a set has no sample.
export function alignOnX(sets) {
  if (sets.length === 1) return [sets[0].x, ...sets[0].ys];
  const xs = [...new Set(sets.flatMap((s) => s.x))].sort((a, b) => a - b);
  const index = new Map(xs.map((x, i) => [x, i]));
  const out = [xs];
  for (const s of sets) {
    for (const y of s.ys) {
      const col = new Array(xs.length).fill(null);
      s.x.forEach((x, i) => { col[index.get(x)] = y[i] ?? null; });
      out.push(col);
    }
  }
  return out;
}

/// Axis tick labels readable at any magnitude (uPlot's default rounds 1e-4 to 0). A log axis passes
/// null for the ticks it leaves unlabelled.
function ticks(u, splits) {
  const big = Math.max(...splits.map((v) => Math.abs(v ?? 0)));
  const label = big !== 0 && (big < 1e-2 || big >= 1e6) ? (v) => (v === 0 ? '0' : v.toExponential(1))
    : (v) => String(Number(v.toPrecision(6)));
  return splits.map((v) => (v === null || v === undefined ? '' : label(v)));
}

function width(host) {
  const w = Math.floor(host.getBoundingClientRect().width || 560) - 12;
  return Math.max(240, Math.min(w, Math.floor(document.documentElement.clientWidth || w) - 24));
}

/// A y axis as wide as its longest tick label plus the rotated axis label, so neither is cut off.
function axisSize(u, values, axisIdx, cycleNum) {
  const axis = u.axes[axisIdx];
  if (cycleNum > 1) return axis._size;  // uPlot's convergence loop: keep the last answer
  let size = axis.ticks.size + axis.gap + 22;  // tick, gap, the rotated label
  if (values?.length) {
    u.ctx.font = axis.font[0];
    size += Math.max(...values.map((v) => u.ctx.measureText(String(v)).width)) / (window.devicePixelRatio || 1);
  }
  return Math.ceil(size);
}

/// An axis label that fits: the labels of the columns when short, else their common unit.
export function axisLabel(axes) {
  const unitOf = (a) => (a.unit ? ` [${a.unit}]` : '');
  const full = axes.map((a) => `${a.label}${unitOf(a)}`).join(', ');
  if (full.length <= 44) return full;
  const units = [...new Set(axes.map((a) => a.unit || ''))];
  return units.length === 1 && units[0] ? `[${units[0]}]` : `${axes[0].label}${unitOf(axes[0])}, …`;
}

/// Marks (flutter point, divergence speed, hinge line) drawn over a plot: {label, x, y}, a vertical
/// line where y is null, a horizontal one where x is null.
function marksPlugin(marks) {
  return {
    hooks: {
      draw: [(u) => {
        const g = u.ctx;
        const { left, top, width: w, height: h } = u.bbox;
        const dpr = window.devicePixelRatio || 1;
        g.save();
        g.font = `${11 * dpr}px sans-serif`;
        marks.forEach((m, k) => {
          const color = MARK_COLORS[k % MARK_COLORS.length];
          g.strokeStyle = color; g.fillStyle = color; g.lineWidth = 1.5 * dpr;
          const px = m.x === null ? null : u.valToPos(m.x, 'x', true);
          const py = m.y === null ? null : u.valToPos(m.y, m.scale || 'y', true);
          g.setLineDash(px !== null && py !== null ? [] : [5 * dpr, 4 * dpr]);
          g.beginPath();
          if (px !== null && py !== null) {
            g.arc(px, py, 5 * dpr, 0, 2 * Math.PI);
            g.stroke();
            g.fillText(m.text, Math.min(px + 7 * dpr, left + w - g.measureText(m.text).width), Math.max(top + 12 * dpr, py - 7 * dpr));
          } else if (px !== null) {
            g.moveTo(px, top); g.lineTo(px, top + h); g.stroke();
            g.fillText(m.text, Math.min(px + 4 * dpr, left + w - g.measureText(m.text).width), top + 12 * dpr * (k + 1));
          } else {
            g.moveTo(left, py); g.lineTo(left + w, py); g.stroke();
            g.fillText(m.text, left + 4 * dpr, py - 4 * dpr);
          }
        });
        g.restore();
      }],
    },
  };
}
const MARK_COLORS = ['#b3261e', '#6d4c00', '#1e7b34', '#5b2c83'];

/// Draws a uPlot into `host`; the number of finite y samples goes into data-points (tests read it),
/// the marks into data-marks. `yScale`: {log, inverted}. Every plot gets PNG and SVG buttons.
export function linePlot(host, { title, xLabel, yLabel, data, series, height = 230, points = false, marks = [],
  yScale = {}, xScale = {}, yRange = null }) {
  host.textContent = '';
  const box = el('div', { class: 'plot', role: 'figure', 'aria-label': title });
  host.append(box);
  const slug = title.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 60) || 'plot';
  const head = el('div', { class: 'plot-head' }, el('h3', { text: title }));
  box.append(head);
  const shown = marks.filter((m) => (m.x === null || Number.isFinite(m.x)) && (m.y === null || Number.isFinite(m.y)) && (m.x !== null || m.y !== null));
  const opts = {
    width: width(host),
    height,
    scales: { x: { time: false, distr: xScale.log ? 3 : 1, dir: xScale.inverted ? -1 : 1 },
      y: { distr: yScale.log ? 3 : 1, dir: yScale.inverted ? -1 : 1,
        // The marks stay in view: the range covers them as well as the data.
        range: (u, lo, hi) => {
          if (yRange) return yRange;
          const ys = shown.filter((m) => m.y !== null).map((m) => m.y);
          let a = Math.min(lo ?? Infinity, ...ys); let b = Math.max(hi ?? -Infinity, ...ys);
          if (!Number.isFinite(a) || !Number.isFinite(b)) return [0, 1];
          if (yScale.log) return uPlot.rangeLog(a, b, 10, true);
          if (a === b) { a -= Math.abs(a) * 0.1 || 1; b += Math.abs(b) * 0.1 || 1; }
          return uPlot.rangeNum(a, b, 0.1, true);
        } } },
    axes: [{ label: xLabel, values: ticks }, { label: yLabel, size: axisSize, values: ticks }],
    cursor: { drag: { x: true, y: false } },
    plugins: shown.length ? [marksPlugin(shown.map((m) => ({ ...m, text: m.x !== null && m.y !== null ? `${m.label} (${fmt(m.x)}, ${fmt(m.y)})` : `${m.label} ${fmt(m.x ?? m.y)}` })))] : [],
    series: [{ label: xLabel, value: (u, v) => (v === null ? '—' : fmt(v)) },
      ...series.map((s) => ({
        label: s.label, stroke: s.color, width: s.width ?? 1.6, dash: s.dash, spanGaps: true,
        points: { show: points || s.points, size: 5, fill: s.color },
        value: (u, v) => (v === null ? '—' : fmt(v)),
      }))],
  };
  const plot = new uPlot(opts, data, box);
  const n = data.slice(1).reduce((a, col) => a + finiteCount(col), 0);
  box.dataset.points = String(n);
  box.dataset.series = String(series.length);
  box.dataset.marks = JSON.stringify(shown.map((m) => ({ label: m.label, x: m.x, y: m.y })));
  box.dataset.xLabel = xLabel;  // the axis labels are drawn on the canvas: here for tests and tools
  box.dataset.yLabel = yLabel;
  head.append(el('span', { class: 'plot-export' },
    el('button', { type: 'button', class: 'export-png', text: 'PNG', 'aria-label': `${title}: save as PNG`, onclick: () => savePng(plot, slug) }),
    el('button', { type: 'button', class: 'export-svg', text: 'SVG', 'aria-label': `${title}: save as SVG`, onclick: () => saveSvg(plot, { title, marks: shown }, slug) })));
  return plot;
}

function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/// The plot's canvas (axes, series and marks as drawn) on white, as a PNG of the plot's size.
export function plotPng(plot) {
  const src = plot.ctx.canvas;
  const out = document.createElement('canvas');
  out.width = src.width; out.height = src.height;
  const g = out.getContext('2d');
  g.fillStyle = '#fff';
  g.fillRect(0, 0, out.width, out.height);
  g.drawImage(src, 0, 0);
  return new Promise((ok) => out.toBlob(ok, 'image/png'));
}
async function savePng(plot, slug) { saveBlob(await plotPng(plot), `${slug}.png`); }

const esc = (t) => String(t).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

/// The plot redrawn as SVG from its data and scales: frame, ticks, axis labels, series, marks, legend.
export function plotSvg(plot, { title, marks = [] }) {
  const W = plot.width; const H = plot.height;
  const { left, top, width: w, height: h } = plot.bbox;
  const dpr = window.devicePixelRatio || 1;
  const [L, T, BW, BH] = [left / dpr, top / dpr, w / dpr, h / dpr];
  const X = (v) => plot.valToPos(v, 'x');
  const Y = (v, scale = 'y') => plot.valToPos(v, scale);
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H + 24}" viewBox="0 -24 ${W} ${H + 24}" font-family="sans-serif" font-size="11">`,
    `<rect x="0" y="-24" width="${W}" height="${H + 24}" fill="#fff"/>`, `<text x="4" y="-8" font-size="13" font-weight="600">${esc(title)}</text>`,
    `<rect x="${L}" y="${T}" width="${BW}" height="${BH}" fill="none" stroke="#999"/>`];
  const splits = (i, scale) => {
    const s = plot.axes[i]._splits;
    if (Array.isArray(s) && s.length) return s;
    const { min, max } = plot.scales[scale];
    return Array.from({ length: 6 }, (_, k) => min + ((max - min) * k) / 5);
  };
  const xs = splits(0, 'x'); const ys = splits(1, 'y');
  ticks(plot, xs).forEach((t, k) => { const px = L + X(xs[k]); parts.push(`<line x1="${px}" y1="${T + BH}" x2="${px}" y2="${T + BH + 4}" stroke="#666"/><text x="${px}" y="${T + BH + 16}" text-anchor="middle">${esc(t)}</text>`); });
  ticks(plot, ys).forEach((t, k) => { const py = T + Y(ys[k]); parts.push(`<line x1="${L - 4}" y1="${py}" x2="${L}" y2="${py}" stroke="#666"/><text x="${L - 6}" y="${py + 4}" text-anchor="end">${esc(t)}</text>`); });
  parts.push(`<text x="${L + BW / 2}" y="${T + BH + 34}" text-anchor="middle">${esc(plot.axes[0].label ?? '')}</text>`);
  parts.push(`<text transform="translate(12 ${T + BH / 2}) rotate(-90)" text-anchor="middle">${esc(plot.axes[1].label ?? '')}</text>`);
  parts.push(`<clipPath id="box"><rect x="${L}" y="${T}" width="${BW}" height="${BH}"/></clipPath><g clip-path="url(#box)">`);
  plot.series.forEach((s, i) => {
    if (i === 0 || s.show === false) return;
    const color = typeof s.stroke === 'function' ? s.stroke(plot, i) : s.stroke;
    const pts = [];
    let d = '';
    plot.data[0].forEach((x, k) => {
      const y = plot.data[i][k];
      if (y === null || y === undefined || !Number.isFinite(y)) return;
      const px = (L + X(x)).toFixed(1); const py = (T + Y(y, s.scale || 'y')).toFixed(1);
      d += `${d ? 'L' : 'M'}${px} ${py}`;
      pts.push([px, py]);
    });
    const dash = s.dash ? ` stroke-dasharray="${s.dash.join(' ')}"` : '';
    const showPoints = typeof s.points?.show === 'function' ? s.points.show(plot, i) : s.points?.show;
    if (showPoints) pts.forEach(([px, py]) => parts.push(`<circle cx="${px}" cy="${py}" r="2.5" fill="${color}"/>`));
    if (d && !(showPoints && s.width === 0)) parts.push(`<path d="${d}" fill="none" stroke="${color}" stroke-width="${s.width ?? 1.6}"${dash}/>`);
  });
  marks.forEach((m, k) => {
    const color = MARK_COLORS[k % MARK_COLORS.length];
    if (m.x !== null && m.y !== null) parts.push(`<circle cx="${L + X(m.x)}" cy="${T + Y(m.y)}" r="5" fill="none" stroke="${color}" stroke-width="1.5"/>`);
    else if (m.x !== null) parts.push(`<line x1="${L + X(m.x)}" y1="${T}" x2="${L + X(m.x)}" y2="${T + BH}" stroke="${color}" stroke-dasharray="5 4"/>`);
    else parts.push(`<line x1="${L}" y1="${T + Y(m.y)}" x2="${L + BW}" y2="${T + Y(m.y)}" stroke="${color}" stroke-dasharray="5 4"/>`);
  });
  parts.push('</g>');
  const legend = [...plot.series.slice(1).map((s, i) => [s.label, typeof s.stroke === 'function' ? s.stroke(plot, i + 1) : s.stroke]),
    ...marks.map((m, k) => [`${m.label} ${m.x !== null ? fmt(m.x) : ''}${m.x !== null && m.y !== null ? ', ' : ''}${m.y !== null ? fmt(m.y) : ''}`, MARK_COLORS[k % MARK_COLORS.length]])];
  legend.forEach(([label, color], k) => {
    parts.push(`<rect x="${L + 6}" y="${T + 6 + 14 * k}" width="12" height="3" fill="${color}"/><text x="${L + 22}" y="${T + 10 + 14 * k}">${esc(label)}</text>`);
  });
  parts.push('</svg>');
  return parts.join('');
}
function saveSvg(plot, meta, slug) { saveBlob(new Blob([plotSvg(plot, meta)], { type: 'image/svg+xml' }), `${slug}.svg`); }

/// The paper's marks on the closed-loop panels (Figs. 3-10): the learning end and the perturbation on
/// every panel, the half-decay interval on the pitch panel, the average power over that interval and
/// the power at timeline.power_at_tbar on the power panel. One result's, or two tagged A / B.
function historyMarks(panel, results) {
  const marks = [];
  for (const [r, tag] of results) {
    const s = r?.summary || {};
    const t = tag ? ` (${tag})` : '';
    const num = (k) => (typeof s[k] === 'number' ? s[k] : undefined);
    const line = (label, x) => { if (x !== undefined) marks.push({ label: label + t, x, y: null }); };
    line('learning end', num('learning_end_tbar'));
    line('perturbation', num('perturbation_tbar'));
    if (panel.key === 'alpha' && num('tbar_half_end') !== undefined) {
      line('half-decay start', num('tbar_half_start'));
      line(`half-decay end, τ̄½ = ${fmt(num('tbar_half'))}`, num('tbar_half_end'));
    }
    if (panel.key === 'power') {
      if (num('average_power_coefficient') !== undefined) marks.push({ label: `average over the half-decay interval${t}`, x: null, y: num('average_power_coefficient') });
      const at = r?.case?.timeline?.power_at_tbar;
      if (typeof at === 'number' && num('power_coefficient_at_tbar') !== undefined) marks.push({ label: `at τ̄ ${fmt(at)}${t}`, x: at, y: num('power_coefficient_at_tbar') });
    }
  }
  return marks;
}

/// The history panels a result has (or two results have): those with a column that holds numbers.
/// `columns`: per result, the names of its history columns with numbers (?part=summary's
/// `history_columns`), so the panels can be laid out before the histories are fetched.
export function historyPanels(...columns) {
  const have = new Set(columns.flat().filter(Boolean));
  return HISTORY_PANELS.filter((p) => p.series.some((c) => have.has(c)));
}

/// One history panel for one result, or two overlaid (b dashed): `a`, `b` are {history, summary,
/// case}. `paper`: the preset's published figures (their instants go on the pitch panel). Returns
/// the uPlot, or null when neither result has the panel's columns.
export function historyPanelPlot(host, panel, a, b, names = ['A', 'B'], paper = []) {
  const results = b ? [[a, names[0]], [b, names[1]]] : [[a, '']];
  // The paper's instants (a preset's published figures) on the pitch panel.
  const paperMarks = paper.filter((f) => ['tbar_half_start', 'tbar_half_end', 'learning_end_tbar', 'perturbation_tbar'].includes(f.summary))
    .map((f) => ({ label: `the paper: ${f.summary.replaceAll('_', ' ')} ${fmt(f.value)}`, x: f.value, y: null }));
  const cols = panel.series.filter((c) => finiteCount(a.history?.[c]) > 0 || (b && finiteCount(b.history?.[c]) > 0));
  if (!cols.length || !Array.isArray(a.history?.tbar)) return null;
  const sets = [{ x: a.history.tbar, ys: cols.map((c) => a.history[c] || []) }];
  const series = cols.map((c, i) => ({ label: `${LABELS[c] ?? c}${b ? ` (${names[0]})` : ''}`, color: COLORS[i] }));
  if (b && b.history?.tbar) {
    sets.push({ x: b.history.tbar, ys: cols.map((c) => b.history[c] || []) });
    cols.forEach((c, i) => series.push({ label: `${LABELS[c] ?? c} (${names[1]})`, color: B_COLORS[i % 2], dash: [6, 4] }));
  }
  return linePlot(host, { title: panel.title, xLabel: 'τ̄ = ω_α t / 2π', yLabel: panel.y, data: alignOnX(sets), series,
    marks: [...historyMarks(panel, results), ...(panel.key === 'alpha' ? paperMarks : [])] });
}

/// One view a table declares (the engine's TableView: x, y columns with labels and units, a series
/// column, marks at summary figures), for one result or two overlaid. `sets`: [{table, summary, tag}],
/// the second dashed. Rows are sorted on x within each series.
export function viewPlot(host, view, sets, { yRange } = {}) {
  const groups = [];
  const marks = [];
  sets.forEach((set, k) => {
    const cols = set.table.columns;
    const xi = cols.indexOf(view.x.column);
    const si = view.series_column ? cols.indexOf(view.series_column) : -1;
    const keys = si >= 0 ? [...new Set(set.table.rows.map((r) => r[si]))].sort((p, q) => p - q) : [null];
    const tag = set.tag ? ` (${set.tag})` : '';
    for (const axis of view.y) {
      const yi = cols.indexOf(axis.column);
      if (xi < 0 || yi < 0) continue;
      for (const key of keys) {
        const rows = set.table.rows.filter((r) => (key === null || r[si] === key) && typeof r[xi] === 'number' && typeof r[yi] === 'number')
          .sort((p, q) => p[xi] - q[xi]);
        if (!rows.length) continue;
        const name = [view.y.length > 1 || key === null ? axis.label : '', key !== null ? `${view.series_label || view.series_column} ${fmt(key)}` : '']
          .filter(Boolean).join(', ');
        const n = groups.filter((g) => g.set === k).length;
        groups.push({ set: k, label: name + tag, x: rows.map((r) => r[xi]), y: rows.map((r) => r[yi]),
          color: k === 0 ? COLORS[n % COLORS.length] : B_COLORS[n % B_COLORS.length], dash: k === 0 ? undefined : [6, 4] });
      }
    }
    const num = (name) => (typeof set.summary?.[name] === 'number' ? set.summary[name] : undefined);
    for (const m of view.marks || []) {
      if (m.x_table) {  // a frame's mark from another table's row at the frame (the shocks at this tbar)
        const other = set.tables?.[m.x_table];
        const row = other?.rows.find((r) => Math.abs(r[0] - set.frame) < 1e-9);
        const x = row?.[other.columns.indexOf(m.x_column)];
        if (typeof x === 'number' && Number.isFinite(x)) marks.push({ label: m.label + tag, x, y: null });
        continue;
      }
      const x = m.x_summary ? num(m.x_summary) : null;
      const y = m.y_summary ? num(m.y_summary) : (typeof m.y_value === 'number' ? m.y_value : null);
      if (x === undefined || y === undefined) continue;  // the figure is absent or null for this result
      marks.push({ label: m.label + tag, x, y });
    }
  });
  if (!groups.length) return null;
  const points = view.style === 'points';
  return linePlot(host, {
    title: view.title, xLabel: axisLabel([view.x]), yLabel: axisLabel(view.y),
    data: alignOnX(groups.map((g) => ({ x: g.x, ys: [g.y] }))),
    series: groups.map((g) => ({ label: g.label, color: g.color, dash: g.dash, points })),
    points, marks, yRange,
    xScale: { log: view.x.log, inverted: view.x.inverted },
    yScale: { log: view.y.some((a) => a.log), inverted: view.y.some((a) => a.inverted) },
  });
}

/// The suppression map: a grid coloured by one column over two others (booleans green / red,
/// numbers on a blue-white-red scale centred on zero).
export function mapPlot(host, table, { x, y, value, xLabel = x, yLabel = y, title = 'Suppression map' }) {
  host.textContent = '';
  const [xi, yi, vi] = [x, y, value].map((c) => table.columns.indexOf(c));
  const xs = [...new Set(table.rows.map((r) => r[xi]))].sort((p, q) => p - q);
  const ys = [...new Set(table.rows.map((r) => r[yi]))].sort((p, q) => p - q);
  // A yes/no column (true/false, or 0/1 under a name like "suppressed") is coloured green / red.
  const raw = table.rows.map((r) => r[vi]);
  const yesNo = raw.every((v) => typeof v === 'boolean' || ((v === 0 || v === 1) && /suppress|stable|ok/i.test(value)));
  const vals = yesNo ? [] : raw.filter((v) => typeof v === 'number');
  const vmax = Math.max(1e-300, ...vals.map(Math.abs));
  const cw = Math.max(14, Math.min(60, Math.floor(520 / xs.length)));
  const ch = Math.max(14, Math.min(40, Math.floor(320 / ys.length)));
  const left = 64; const bottom = 40; const top = 10;
  const canvas = el('canvas', { class: 'map', width: left + cw * xs.length + 10, height: top + ch * ys.length + bottom,
    role: 'img', 'aria-label': `map of ${value} over ${x} and ${y}` });
  const g = canvas.getContext('2d');
  g.font = '11px sans-serif';
  let cells = 0;
  for (const r of table.rows) {
    const i = xs.indexOf(r[xi]); const j = ys.indexOf(r[yi]); const v = r[vi];
    let color = '#ccc';
    if (yesNo) color = v ? '#3c9d5d' : '#c9473b';
    else if (typeof v === 'number' && Number.isFinite(v)) {
      const t = Math.max(-1, Math.min(1, v / vmax));
      const c = (k) => Math.round(255 - 200 * Math.abs(t) * k);
      color = t >= 0 ? `rgb(255,${c(1)},${c(1)})` : `rgb(${c(1)},${c(0.7)},255)`;
    }
    g.fillStyle = color;
    g.fillRect(left + i * cw, top + (ys.length - 1 - j) * ch, cw - 1, ch - 1);
    cells++;
  }
  g.fillStyle = '#333';
  const stepX = Math.ceil(xs.length / 10); const stepY = Math.ceil(ys.length / 8);
  xs.forEach((v, i) => { if (i % stepX === 0) g.fillText(fmt(v, 3), left + i * cw, top + ch * ys.length + 14); });
  ys.forEach((v, j) => { if (j % stepY === 0) g.fillText(fmt(v, 3), 4, top + (ys.length - 1 - j) * ch + ch / 2 + 4); });
  g.fillText(xLabel, left + (cw * xs.length) / 2 - 10, top + ch * ys.length + 32);
  const box = el('div', { class: 'plot', role: 'figure', 'aria-label': `map ${value}` },
    el('h3', { text: `${title}: ${value} over ${xLabel} (across) and ${yLabel} (up)` }), canvas,
    el('p', { class: 'small muted', text: vals.length ? `blue negative … white 0 … red positive (|max| ${fmt(vmax)})` : 'green yes, red no' }));
  box.dataset.points = String(cells);
  host.append(box);
}

/// A colour for t in [0, 1]: dark blue, blue, cyan, yellow, red (a perceptually ordered ramp).
const RAMP = [[30, 40, 120], [40, 110, 200], [70, 190, 200], [240, 220, 80], [200, 40, 30]];
export function rampColor(t) {
  const x = Math.max(0, Math.min(1, t)) * (RAMP.length - 1);
  const k = Math.min(RAMP.length - 2, Math.floor(x)); const f = x - k;
  const c = RAMP[k].map((v, i) => Math.round(v + (RAMP[k + 1][i] - v) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

/// A flow-field snapshot as a contour picture of one variable (Mach by default) near the airfoil:
/// each mesh cell filled with its band's colour (bands `step` wide), the sonic line where Mach
/// crosses 1, and a colour bar with values. `snap`: {tbar, ni, nj, x, y, mach, cp}.
export function fieldPlot(host, snap, { variable = 'mach', step = 0.05, window: win = [-0.5, 1.5, -0.7, 0.7], title } = {}) {
  host.textContent = '';
  const v = snap[variable];
  const { ni, nj, x, y } = snap;
  const finite = v.filter((a) => typeof a === 'number' && Number.isFinite(a));
  const lo = Math.floor(Math.min(...finite) / step) * step; const hi = Math.ceil(Math.max(...finite) / step) * step;
  const W = Math.max(240, Math.min(640, Math.floor(host.getBoundingClientRect().width || 640) - 80));
  const H = Math.round((W * (win[3] - win[2])) / (win[1] - win[0]));
  const canvas = el('canvas', { class: 'field', width: W, height: H, role: 'img', 'aria-label': `${variable} contours at tbar ${fmt(snap.tbar)}` });
  const g = canvas.getContext('2d');
  g.fillStyle = '#fff'; g.fillRect(0, 0, W, H);
  const px = (xx) => ((xx - win[0]) / (win[1] - win[0])) * W;
  const py = (yy) => H - ((yy - win[2]) / (win[3] - win[2])) * H;
  const band = (a) => (Math.floor((a - lo) / step) + 0.5) / Math.max(1, Math.round((hi - lo) / step));
  const node = (i, j) => j * ni + (i % ni);
  for (let j = 0; j + 1 < nj; j++) {
    for (let i = 0; i < ni; i++) {
      const q = [node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)];
      const mean = q.reduce((acc, k) => acc + v[k], 0) / 4;
      if (!Number.isFinite(mean)) continue;
      g.fillStyle = rampColor(band(mean));
      g.strokeStyle = g.fillStyle;
      g.beginPath();
      q.forEach((k, n) => (n ? g.lineTo(px(x[k]), py(y[k])) : g.moveTo(px(x[k]), py(y[k]))));
      g.closePath(); g.fill(); g.stroke();
    }
  }
  // The airfoil (ring 0) in grey, the sonic line in black.
  g.fillStyle = '#777'; g.beginPath();
  for (let i = 0; i <= ni; i++) { const k = node(i, 0); if (i) g.lineTo(px(x[k]), py(y[k])); else g.moveTo(px(x[k]), py(y[k])); }
  g.fill();
  if (variable === 'mach' && lo < 1 && hi > 1) {
    g.strokeStyle = '#000'; g.lineWidth = 1.5;
    for (let j = 0; j + 1 < nj; j++) {
      for (let i = 0; i < ni; i++) {
        const a = node(i, j); const b = node(i + 1, j); const c = node(i, j + 1);
        for (const [p, q] of [[a, b], [a, c]]) {
          if ((v[p] - 1) * (v[q] - 1) < 0) {
            const f = (1 - v[p]) / (v[q] - v[p]);
            const sx = px(x[p] + f * (x[q] - x[p])); const sy = py(y[p] + f * (y[q] - y[p]));
            g.fillStyle = '#000'; g.fillRect(sx - 1, sy - 1, 2, 2);
          }
        }
      }
    }
  }
  // The colour bar: one swatch per band, the values beside it.
  const bands = Math.max(1, Math.round((hi - lo) / step));
  const bar = el('canvas', { class: 'colorbar', width: 70, height: H, role: 'img', 'aria-label': `colour bar ${variable} ${fmt(lo)} to ${fmt(hi)}` });
  const b = bar.getContext('2d');
  b.font = '11px sans-serif';
  const bh = (H - 20) / bands;
  for (let k = 0; k < bands; k++) {
    b.fillStyle = rampColor((k + 0.5) / bands);
    b.fillRect(4, 10 + (bands - 1 - k) * bh, 16, Math.ceil(bh));
  }
  b.fillStyle = '#222';
  const labelEvery = Math.max(1, Math.ceil(bands / 10));
  for (let k = 0; k <= bands; k += labelEvery) b.fillText(fmt(lo + k * step, 3), 24, 14 + (bands - k) * bh);
  const box = el('div', { class: 'plot field-plot', role: 'figure', 'aria-label': title || `${variable} field` },
    el('h3', { text: title || `${variable === 'mach' ? 'Mach number' : variable} at τ̄ = ${fmt(snap.tbar)}` }),
    el('div', { class: 'field-row' }, canvas, bar),
    el('p', { class: 'small muted', text: `bands of ${step}; ${variable === 'mach' ? 'black dots: the sonic line (M = 1); ' : ''}x/c ${win[0]} to ${win[1]}` }));
  box.dataset.min = String(lo); box.dataset.max = String(hi);
  box.dataset.bands = String(bands);
  host.append(box);
  return box;
}
