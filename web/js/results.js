// Results: the paper's time-history panels, a second result overlaid, the summary side by side with
// each figure's meaning and unit (GET /v1/summary-fields), the views every table declares (V-g and V-f
// of flutter results, the flutter boundary of sweeps, the suppression map, ...), both results'
// tables in compare mode, CSV of the histories and of each table, JSON.
import * as api from './api.js';
import { el, fmt, saveText } from './common.js';
import { jobView } from './jobs.js';
import { historyPanels, historyPanelPlot, viewPlot, mapPlot, linePlot, fieldPlot, COLORS } from './plots.js';

const $ = (id) => document.getElementById(id);

let summaryFields = new Map();  // name -> {unit, description, at_case_field}
let presetList = null;           // GET /v1/presets, for the paper's published figures
let shown = 0;                   // how many times show() was called: a later call stops an earlier one's loading

/// The preset whose case this result ran, apart from the resolution (mesh, numerics, output): its
/// published figures are the paper's for this result.
function matchingPreset(r) {
  const strip = (c) => { const { mesh, numerics, output, ...rest } = c || {}; return JSON.stringify(rest); };
  const mine = strip(r?.case);
  return (presetList || []).find((p) => Array.isArray(p.paper) && strip(p.case) === mine) || null;
}

/// The paper's figures for the case beside this run's.
function paperTable(a, preset) {
  const box = $('paper');
  box.hidden = !preset;
  if (!preset) return;
  $('paper-h').textContent = `The paper, for preset ${preset.name}`;
  $('paper-table').tBodies[0].replaceChildren(...preset.paper.map((f) => {
    const unit = summaryFields.get(f.summary)?.unit;
    const yesNo = unit === 'yes/no';
    const show = (v) => (yesNo && typeof v !== 'boolean' ? fmt(v === 1) : fmt(v));
    return el('tr', { 'data-key': f.summary },
      el('th', { scope: 'row' }, el('span', { text: summaryFields.get(f.summary)?.description || f.summary }), ' ', el('code', { class: 'small muted', text: f.summary })),
      el('td', { class: 'num', text: show(f.value) }), el('td', { class: 'num', text: show(a.summary?.[f.summary]) }),
      el('td', { class: 'small muted', text: f.source }));
  }));
}

/// A case field's value by its dotted path ("timeline.power_at_tbar").
function caseValue(r, path) { return path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), r?.case); }

/// The figure's name for people: its description, unit and, for figures taken at an instant the case
/// sets, that instant; the snake_case key stays visible, small, for the API and the CSV.
function figureCell(k, a, b) {
  const f = summaryFields.get(k);
  const cell = el('th', { scope: 'row' });
  if (!f) { cell.append(el('code', { text: k })); return cell; }
  const at = f.at_case_field ? [...new Set([a, b].filter(Boolean).map((r) => caseValue(r, f.at_case_field)).filter((v) => v !== undefined))] : [];
  cell.append(el('span', { class: 'figure-name', text: f.description }),
    ...(at.length ? [el('span', { class: 'figure-at', text: ` (at τ̄ = ${at.map((v) => fmt(v)).join(' / ')})` })] : []),
    ' ', el('code', { class: 'figure-key small muted', text: k }));
  return cell;
}

function summaryTable(a, b) {
  // In the order of the table of summary figures (grouped by what they describe), unknown ones last.
  const rank = new Map([...summaryFields.keys()].map((k, i) => [k, i]));
  const keys = [...new Set([...Object.keys(a.summary || {}), ...Object.keys(b?.summary || {})])]
    .sort((p, q) => (rank.get(p) ?? 1e9) - (rank.get(q) ?? 1e9));
  $('summary').tHead.replaceChildren(el('tr', {}, el('th', { text: 'figure' }), el('th', { class: 'num', text: b ? 'A' : 'value' }), b && el('th', { class: 'num', text: 'B' })));
  const body = $('summary').tBodies[0];
  body.textContent = '';
  for (const k of keys) {
    const unit = summaryFields.get(k)?.unit;
    const shownUnit = unit && !['yes/no', 'word'].includes(unit) ? ` ${unit}` : '';
    const cell = (r) => { const v = r?.summary?.[k]; return el('td', { class: 'num', text: typeof v === 'object' && v !== null ? JSON.stringify(v) : `${fmt(v, 5)}${v === null || v === undefined || typeof v !== 'number' ? '' : shownUnit}` }); };
    const differs = b && JSON.stringify(a.summary?.[k]) !== JSON.stringify(b.summary?.[k]);
    body.append(el('tr', { 'data-key': k, class: differs ? 'differs' : '' }, figureCell(k, a, b), cell(a), b && cell(b)));
  }
  if (!keys.length) body.append(el('tr', {}, el('td', { class: 'muted', text: 'no summary figures' })));
  $('notes').replaceChildren(...[...(a.notes || []).map((n) => el('li', { text: b ? `A: ${n}` : n })),
    ...(b?.notes || []).map((n) => el('li', { text: `B: ${n}` }))]);
}

// --- one result as the page loads it ------------------------------------------------------------
/// The summary part at once (`doc`: ?part=summary, small), the rest fetched when a panel needs it,
/// each piece once: the histories (?part=history), a table (?part=table), a flow-field snapshot
/// (?part=fields&snapshot=K), the whole result (the JSON download).
function resultData(id, doc) {
  const cache = new Map();
  const once = (key, load) => {
    if (!cache.has(key)) {
      const p = load();
      cache.set(key, p);
      p.catch(() => cache.delete(key));  // a failed fetch is tried again next time
    }
    return cache.get(key);
  };
  return {
    id, doc,
    history: () => once('history', () => api.resultHistory(id)),
    table: (name) => once(`table:${name}`, () => api.resultTable(id, name)),
    field: (k) => once(`field:${k}`, () => api.resultField(id, k)),
    whole: () => once('whole', () => api.result(id)),
  };
}

const hasHistory = (doc) => (doc?.history_rows ?? 0) > 0 && (doc?.history_columns?.length ?? 0) > 0;

// --- panels drawn when they come near the screen ---------------------------------------------------
/// Every plot is a placeholder of about its size until it comes within LAZY_MARGIN of the screen;
/// then its data are fetched (beside the other panels' fetches) and it is drawn when the browser is
/// idle, one plot per task, so neither the first screen nor a scroll waits for plots out of sight.
/// `[data-lazy]` is pending, loading, drawn or failed; `body[data-drawn]` says all are drawn.
const LAZY_MARGIN = '300px 0px';
let lazy = null;  // this show()'s observer and draw queue; a later show() replaces it

function resetLazy() {
  lazy?.observer.disconnect();
  const state = { draws: [], drawing: false, observer: null };
  state.observer = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      state.observer.unobserve(e.target);
      loadPanel(state, e.target);
    }
  }, { rootMargin: LAZY_MARGIN });
  lazy = state;
}

/// The browser's next idle moment (or the next task where there is no requestIdleCallback).
const idle = () => new Promise((ok) => (window.requestIdleCallback ? requestIdleCallback(() => ok(), { timeout: 250 }) : setTimeout(ok, 0)));

function lazyCount() {
  const n = document.querySelectorAll('#out [data-lazy="pending"], #out [data-lazy="loading"]').length;
  if (n) delete document.body.dataset.drawn;
  else document.body.dataset.drawn = 'true';
}

/// `cell` is drawn by draw(await load()) once it is near the screen.
function lazyPanel(cell, load, draw) {
  cell.dataset.lazy = 'pending';
  cell.classList.add('lazy');
  cell.lazyPanel = { load, draw };
  lazy.observer.observe(cell);
}

function loadPanel(state, cell) {
  cell.dataset.lazy = 'loading';
  cell.lazyPanel.load().then((data) => {
    state.draws.push(() => {
      if (cell.isConnected) cell.lazyPanel.draw(data);
      cell.dataset.lazy = 'drawn';
    });
    if (!state.drawing) drawQueued(state);
  }, (err) => {
    if (state !== lazy) return;
    cell.dataset.lazy = 'failed';
    cell.replaceChildren(el('p', { class: 'banner error', text: `Could not load this panel: ${err.message}` }));
    lazyCount();
  });
}

async function drawQueued(state) {
  state.drawing = true;
  while (state.draws.length) {
    await idle();
    if (state !== lazy) return;  // another result was asked for meanwhile
    state.draws.shift()();
    lazyCount();
  }
  state.drawing = false;
}

// --- the tables ---------------------------------------------------------------------------------
/// A table behind a <details>: its rows (the first 500) are fetched and made when it is first opened.
function tableHtml(name, t, tag, data, onCsv) {
  const body = el('tbody');
  const table = el('table', { class: 'data small' },
    el('thead', {}, el('tr', {}, t.columns.map((c) => el('th', { class: 'num', text: c })))), body);
  const rows = t.row_count ?? t.rows.length;
  let filled = false;
  const fill = async () => {
    if (filled || !details.open) return;
    filled = true;
    body.replaceChildren(el('tr', {}, el('td', { class: 'muted', colspan: t.columns.length, text: 'loading…' })));
    try {
      const full = t.rows.length || !rows ? t : await data.table(name);
      body.replaceChildren(...full.rows.slice(0, 500).map((r) => el('tr', {}, r.map((v) => el('td', { class: 'num', text: fmt(v, 5) })))));
      details.dataset.filled = 'true';
    } catch (err) {
      filled = false;
      body.replaceChildren(el('tr', {}, el('td', { class: 'banner error', colspan: t.columns.length, text: `Could not load the table: ${err.message}` })));
    }
  };
  const details = el('details', { 'data-table': name, 'data-result': tag || 'A', ontoggle: fill },
    el('summary', { text: `${tag ? `${tag}: ` : ''}table ${name} (${rows} rows × ${t.columns.length} columns)` }),
    el('button', { type: 'button', class: 'table-csv', text: `Download ${name}.csv`, onclick: onCsv }),
    el('div', { class: 'table-scroll' }, table));
  return details;
}

const isTable = (t) => t && Array.isArray(t.columns) && Array.isArray(t.rows);
const rowCount = (t) => t.row_count ?? t.rows.length;

/// The tables of one or two results in the order the engine made them (`table_order`; a JSON object
/// has none), then any others.
function tableNames(...results) {
  const names = [];
  for (const r of results.filter(Boolean)) {
    for (const n of [...(Array.isArray(r.table_order) ? r.table_order : []), ...Object.keys(r.tables || {})]) {
      if (isTable(r.tables?.[n]) && !names.includes(n)) names.push(n);
    }
  }
  return names;
}

/// What one view of a table needs, for one result: the table's rows, the other tables its marks
/// read (the shocks at a frame) and, for a view drawn frame by frame, the histories (the pitch angle
/// at the frame).
async function viewSet(data, name, view, tag) {
  const others = [...new Set((view.marks || []).map((m) => m.x_table).filter((t) => t && data.doc.tables?.[t]))];
  const [table, history, ...otherTables] = await Promise.all([data.table(name),
    view.frame_column && hasHistory(data.doc) ? data.history() : null, ...others.map((t) => data.table(t))]);
  return { table, summary: data.doc.summary, tables: Object.fromEntries(others.map((t, k) => [t, otherTables[k]])),
    history: history || undefined, tag };
}

/// Every view of every table (the engine declares them), each a panel drawn when it is near the
/// screen: A's and B's tables of the same name on one plot, B dashed; a table only one result has is
/// drawn for it alone.
function tablePlots(A, B) {
  const host = $('table-plots');
  host.textContent = '';
  for (const name of tableNames(A.doc, B?.doc)) {
    const sets = [[A, 'A'], [B, 'B']].filter(([r]) => r && isTable(r.doc.tables?.[name]) && rowCount(r.doc.tables[name]))
      .map(([r, tag]) => ({ data: r, tag: B ? tag : '' }));
    if (!sets.length) continue;
    const views = sets[0].data.doc.tables[name].views || [];
    if (!views.length) {
      host.append(el('p', { class: 'muted small', 'data-table-plot': name, text: `table ${name}: no view declared (a result from an engine before views); see the table below` }));
      continue;
    }
    for (const [k, view] of views.entries()) {
      if (view.style === 'map') {
        for (const set of sets) {
          const cell = el('div', { 'data-table-plot': name, 'data-view': String(k), class: 'lazy-map' });
          host.append(cell);
          lazyPanel(cell, () => viewSet(set.data, name, view, set.tag), (s) => mapView(cell, s, view));
        }
        continue;
      }
      const cell = el('div', { 'data-table-plot': name, 'data-view': String(k), class: view.frame_column ? 'lazy-frame' : '' });
      host.append(cell);
      lazyPanel(cell, () => Promise.all(sets.map((set) => viewSet(set.data, name, view, set.tag))), (loaded) => {
        if (view.frame_column) frameView(cell, view, loaded);
        else if (!viewPlot(cell, view, loaded)) cell.remove();
      });
    }
  }
}

/// A view drawn one frame at a time (the surface pressure at each sampled tbar): a slider over the
/// frames, the pitch angle at the frame beside it, a play button that steps along the history; the
/// y range is the whole table's so the curve moves, not the axis.
function frameView(cell, view, sets) {
  const fi = sets[0].table.columns.indexOf(view.frame_column);
  const frames = [...new Set(sets[0].table.rows.map((r) => r[fi]))].sort((p, q) => p - q);
  let lo = Infinity; let hi = -Infinity;
  for (const s of sets) {
    for (const a of view.y) {
      const yi = s.table.columns.indexOf(a.column);
      for (const r of s.table.rows) if (typeof r[yi] === 'number') { lo = Math.min(lo, r[yi]); hi = Math.max(hi, r[yi]); }
    }
  }
  const pad = 0.05 * (hi - lo || 1);
  const yRange = [lo - pad, hi + pad];
  // Each result's rows by frame, once (not filtered again at every step of the slider).
  const byFrame = sets.map((s) => {
    const m = new Map();
    for (const r of s.table.rows) { if (!m.has(r[fi])) m.set(r[fi], []); m.get(r[fi]).push(r); }
    return m;
  });
  const slider = el('input', { type: 'range', class: 'frame-slider', min: 0, max: frames.length - 1, step: 1, value: 0,
    'aria-label': `${view.frame_column} of the frame` });
  const readout = el('span', { class: 'small frame-readout', 'aria-live': 'polite' });
  const play = el('button', { type: 'button', class: 'frame-play', text: 'Play' });
  const plotHost = el('div');
  const alphaAt = (set, t) => {
    const h = set.history;
    if (!Array.isArray(h?.tbar) || !h.tbar.length) return undefined;
    let k = 0;
    while (k + 1 < h.tbar.length && Math.abs(h.tbar[k + 1] - t) <= Math.abs(h.tbar[k] - t)) k++;
    return h.alpha_deg?.[k];
  };
  const draw = () => {
    const t = frames[Number(slider.value)];
    const frameSets = sets.map((s, k) => {
      const own = [...byFrame[k].keys()];
      const near = own.reduce((p, q) => (Math.abs(q - t) < Math.abs(p - t) ? q : p), own[0]);
      return { ...s, frame: near, table: { ...s.table, rows: byFrame[k].get(near) || [] } };
    });
    const plot = viewPlot(plotHost, { ...view, title: `${view.title}, τ̄ = ${fmt(t)}` }, frameSets, { yRange });
    const box = plotHost.querySelector('.plot');
    if (box) {
      box.dataset.frame = String(t);
      box.dataset.firstY = String(plot?.data?.[1]?.find((v) => v !== null) ?? '');
    }
    const a = alphaAt(sets[0], t);
    readout.textContent = `τ̄ ${fmt(t)} (${Number(slider.value) + 1} of ${frames.length})${a !== undefined ? ` · α ${fmt(a)}°` : ''}`;
  };
  let timer = null;
  play.addEventListener('click', () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = 'Play'; return; }
    play.textContent = 'Pause';
    timer = setInterval(() => {
      if (!cell.isConnected) { clearInterval(timer); timer = null; return; }
      slider.value = String((Number(slider.value) + 1) % frames.length);
      draw();
    }, 250);
  });
  slider.addEventListener('input', draw);
  cell.replaceChildren(el('div', { class: 'frame-controls' }, el('label', { text: `${view.frame_column} ` }, slider), play, readout), plotHost);
  draw();
}

/// The flow-field snapshots of an Euler result: a Mach (or Cp) contour picture with its colour bar;
/// each snapshot is fetched when it is first shown.
function fieldsView(A) {
  const host = $('fields');
  host.textContent = '';
  const tbars = Array.isArray(A.doc.fields_tbar) ? A.doc.fields_tbar : [];
  $('fields-section').hidden = !tbars.length;
  if (!tbars.length) return;
  const pick = el('select', { id: 'field-snapshot', 'aria-label': 'snapshot' }, tbars.map((t, k) => el('option', { value: String(k), text: `τ̄ ${fmt(t)}` })));
  const variable = el('select', { id: 'field-variable', 'aria-label': 'variable' },
    el('option', { value: 'mach', text: 'Mach number' }), el('option', { value: 'cp', text: 'pressure coefficient Cp' }));
  const plotHost = el('div', { class: 'lazy-field' });
  const drawSnap = (snap) => fieldPlot(plotHost, snap, { variable: variable.value, step: variable.value === 'mach' ? 0.05 : 0.1 });
  const redraw = async () => {
    const k = pick.value;
    try {
      const snap = await A.field(Number(k));
      if (pick.value === k) drawSnap(snap);
    } catch (err) {
      plotHost.replaceChildren(el('p', { class: 'banner error', text: `Could not load the snapshot: ${err.message}` }));
    }
  };
  pick.addEventListener('change', redraw);
  variable.addEventListener('change', redraw);
  host.append(el('div', { class: 'frame-controls' }, el('label', { text: 'snapshot ' }, pick), ' ', el('label', { text: 'show ' }, variable)), plotHost);
  lazyPanel(plotHost, () => A.field(Number(pick.value)), drawSnap);
}

function mapView(cell, set, view) {
  const pick = el('select', { 'aria-label': 'map value' }, view.values.map((v) => el('option', { value: v.column, text: `${v.label}${v.unit ? ` [${v.unit}]` : ''}` })));
  pick.value = view.values[0].column;
  const plotHost = el('div');
  const draw = () => mapPlot(plotHost, set.table, { x: view.x.column, y: view.y[0].column, value: pick.value,
    xLabel: view.x.label, yLabel: view.y[0].label, title: `${view.title}${set.tag ? ` (${set.tag})` : ''}` });
  cell.replaceChildren(el('label', { text: 'colour by ' }, pick), plotHost);
  pick.addEventListener('change', draw);
  draw();
}

/// The history panels (the paper's figure layout), each drawn when it is near the screen from the
/// histories (?part=history, fetched once for all of them).
function historyPanelsView(A, B, paper) {
  const host = $('plots');
  host.textContent = '';
  for (const panel of historyPanels(A.doc.history_columns, B && hasHistory(B.doc) ? B.doc.history_columns : [])) {
    const cell = el('div', { 'data-panel': panel.key });
    host.append(cell);
    const part = (data) => (data && hasHistory(data.doc) ? data.history().then((history) => ({ history, summary: data.doc.summary, case: data.doc.case })) : null);
    lazyPanel(cell, () => Promise.all([part(A), part(B)]), ([a, b]) => {
      if (!historyPanelPlot(cell, panel, a, b, ['A', 'B'], paper)) cell.remove();
    });
  }
}

function tablesList(A, B) {
  const out = [];
  for (const [r, tag] of [[A, B ? 'A' : ''], [B, 'B']]) {
    if (!r) continue;
    for (const n of tableNames(r.doc)) {
      out.push(tableHtml(n, r.doc.tables[n], tag, r, () => download(() => api.resultCsv(r.id, n), `${n}-${r.id}.csv`)));
    }
  }
  $('tables').replaceChildren(...out);
}

/// JSON (the whole result, fetched when asked for), the histories as CSV when there are any, and a
/// CSV per table (the API's ?table=NAME): made from the summary part.
function downloadButtons(A) {
  const { doc, id } = A;
  $('downloads').replaceChildren(...[
    el('button', { type: 'button', text: 'Download JSON', onclick: () => download(async () => JSON.stringify(await A.whole(), null, 2), `result-${id}.json`, 'application/json') }),
    hasHistory(doc) ? el('button', { type: 'button', id: 'csv-history', text: 'Download CSV', onclick: () => download(() => api.resultCsv(id), `history-${id}.csv`) }) : null,
    ...tableNames(doc).map((n) => el('button', { type: 'button', class: 'csv-table', 'data-table': n, text: `CSV ${n}`, onclick: () => download(() => api.resultCsv(id, n), `${n}-${id}.csv`) }))].filter(Boolean));
}

async function download(fetchText, filename, type = 'text/csv') {
  try { saveText(await fetchText(), filename, type); } catch (err) { $('pick-banner').textContent = err.message; $('pick-banner').className = 'banner error'; }
}

function describe(r) {
  const c = r.case || {};
  return [c.kind, c.airfoil?.name, c.flow?.aero_model, c.flow?.mach !== undefined && `M ${c.flow.mach}`,
    c.speed?.ubar !== undefined && `Ubar ${c.speed.ubar}`, c.structure?.mu !== undefined && `mu ${c.structure.mu}`].filter(Boolean).join(' · ');
}

/// The summary parts first (the summary, the paper's figures, the downloads, the table list), then
/// every plot as a placeholder drawn when it comes near the screen.
async function show(idA, idB) {
  $('pick-banner').textContent = '';
  $('pick-banner').className = 'banner';
  const generation = ++shown;
  delete document.body.dataset.ready;
  delete document.body.dataset.drawn;
  let a; let b;
  try {
    const [ra, rb, fields, presets] = await Promise.all([api.resultSummary(idA), idB ? api.resultSummary(idB) : Promise.resolve(null),
      summaryFields.size ? null : api.summaryFields().catch(() => []), presetList ? null : api.presets().catch(() => [])]);
    a = ra; b = rb;
    if (fields) summaryFields = new Map(fields.map((f) => [f.name, f]));
    if (presets) presetList = presets;
  } catch (err) {
    if (generation !== shown) return;
    $('pick-banner').textContent = `Could not load the result: ${err.message}`;
    $('pick-banner').className = 'banner error';
    return;
  }
  if (generation !== shown) return;
  const A = resultData(idA, a);
  const B = b ? resultData(idB, b) : null;
  $('out').hidden = false;
  $('title').textContent = b ? `A ${idA.slice(0, 12)} against B ${idB.slice(0, 12)}` : `Result ${idA.slice(0, 12)}`;
  $('subtitle').textContent = `A: ${describe(a)} · engine ${a.engine_version || '?'}${b ? ` — B: ${describe(b)}` : ''}`;
  $('plots-legend').textContent = b ? 'Solid lines: A; dashed: B. Drag across a plot to zoom, double-click to reset.' : 'Drag across a plot to zoom, double-click to reset.';
  summaryTable(a, b);
  const preset = matchingPreset(a);
  paperTable(a, preset);
  downloadButtons(A);
  tablesList(A, B);
  setUpFullScale(idA, a);
  resetLazy();
  $('plots-section').hidden = !hasHistory(a);
  historyPanelsView(A, B, preset?.paper || []);
  tablePlots(A, B);
  fieldsView(A);
  lazyCount();
  document.body.dataset.ready = 'true';
}

// --- At full scale: POST /v1/jobs/{id}/full-scale, its numbers and two plots against seconds -----
function fullScaleRows(fs) {
  const p = fs.peaks || {};
  const at = (x) => (x ? ` at ${fmt(x.t_s)} s` : '');
  const rows = [
    ['condition', `${fmt(fs.conditions?.chord?.ft)} ft chord, V ${fmt(fs.conditions?.speed?.ft_s)} ft/s, ρ ${fmt(fs.conditions?.density?.kg_m3)} kg/m³ (${fs.condition_source})`],
    ['frequencies', `pitch ${fmt(fs.frequencies?.pitch_hz)} Hz, plunge ${fmt(fs.frequencies?.plunge_hz)} Hz, flap ${fmt(fs.frequencies?.flap_hz)} Hz` +
      (fs.frequencies?.flutter_hz !== undefined ? `, flutter ${fmt(fs.frequencies.flutter_hz)} Hz` : '') +
      (fs.frequencies?.response_hz !== undefined ? `, response ${fmt(fs.frequencies.response_hz)} Hz` : '')],
    ['peak hinge moment', p.hinge_moment_n_m_per_m ? `${fmt(p.hinge_moment_n_m_per_m.value)} N·m/m (${fmt(p.hinge_moment_lbf_ft_per_ft.value)} lbf·ft/ft)${at(p.hinge_moment_n_m_per_m)}` : '—', 'peak-hinge-moment', p.hinge_moment_n_m_per_m?.value],
    ['peak power', p.power_w_per_m ? `${fmt(p.power_w_per_m.value)} W/m (${fmt(p.power_hp_per_ft.value)} hp/ft)${at(p.power_w_per_m)}` : '—'],
    ['peak flap rate', p.flap_rate_deg_s ? `${fmt(p.flap_rate_deg_s.value)} deg/s${at(p.flap_rate_deg_s)}` : '—'],
    ['average power', fs.average_power ? `${fmt(fs.average_power.w_per_m)} W/m (${fmt(fs.average_power.hp_per_ft)} hp/ft) over τ̄ ${fs.window_tbar ? fs.window_tbar.map((v) => fmt(v)).join('–') : '?'} (${fs.window_source})` : '—', 'average-power', fs.average_power?.hp_per_ft],
  ];
  if (fs.average_power?.w !== undefined) rows.push(['average power, span', `${fmt(fs.average_power.w)} W (${fmt(fs.average_power.hp)} hp)`]);
  if (fs.power_at_tbar) rows.push([`power at τ̄ ${fmt(fs.power_at_tbar.tbar)}`, `${fmt(fs.power_at_tbar.hp_per_ft)} hp/ft`]);
  if (fs.paper) rows.push(['the paper (Fig. 4)', `${fs.paper.power_at_tbar_21_hp_per_ft} hp/ft at τ̄ 21, ${fs.paper.average_power_hp_per_ft} hp/ft average over τ̄ 16.6–28`]);
  const t = fs.actuator?.tracking;
  if (t && t.tracks_within_one_sample !== undefined) {
    rows.push(['actuator', `${t.tracks_within_one_sample ? 'tracks' : 'does not track'} the command within one sample (needs ${fmt(t.required_rate_deg_per_tbar)}, has ${fmt(t.available_rate_deg_per_tbar)} deg per τ̄)`, 'actuator', t.tracks_within_one_sample]);
  }
  return rows;
}

function showFullScale(fs) {
  $('fs-table').tBodies[0].replaceChildren(...fullScaleRows(fs).map(([k, v, key, value]) =>
    el('tr', { 'data-key': key, 'data-value': value === undefined ? undefined : String(value) }, el('th', { scope: 'row', text: k }), el('td', { text: v }))));
  $('fs-notes').replaceChildren(...(fs.notes || []).map((n) => el('li', { text: n })));
  const h = fs.history || {};
  const host = $('fs-plots');
  host.textContent = '';
  const t = h.t_s || [];
  const panels = [
    { key: 'hinge', title: 'Hinge moment per span at full scale', y: 'H [N·m/m]', col: 'hinge_moment_n_m_per_m', peak: fs.peaks?.hinge_moment_n_m_per_m },
    { key: 'power', title: 'Flap power per span at full scale', y: 'P [W/m]', col: 'power_w_per_m', peak: fs.peaks?.power_w_per_m,
      average: fs.average_power?.w_per_m, window: fs.window_tbar },
  ];
  for (const p of panels) {
    if (!Array.isArray(h[p.col])) continue;
    const series = [{ label: p.title.split(' ')[0], color: COLORS[0] }];
    const data = [t, h[p.col]];
    // The peak as a marked point, the average as a line over its window.
    if (p.peak) {
      data.push(t.map((x) => (x === p.peak.t_s ? p.peak.value : null)));
      series.push({ label: 'peak', color: COLORS[1], points: true, width: 0 });
    }
    if (p.average !== undefined && p.window) {
      data.push(h.tbar.map((tb) => (tb >= p.window[0] && tb <= p.window[1] ? p.average : null)));
      series.push({ label: 'average over the window', color: COLORS[2], dash: [6, 4] });
    }
    const cell = el('div', { 'data-fs-panel': p.key });
    host.append(cell);
    linePlot(cell, { title: p.title, xLabel: 't [s]', yLabel: p.y, data, series });
  }
  $('fs-out').hidden = false;
  $('full-scale').dataset.ready = 'true';
}

async function convertFullScale(id, body) {
  $('fs-err').textContent = '';
  $('fs-err').className = 'banner';
  try {
    showFullScale(await api.fullScale(id, body));
  } catch (err) {
    $('fs-err').textContent = err.message;
    $('fs-err').className = 'banner error';
  }
}

/// `doc`: the summary part; a result with a hinge-moment history can be scaled.
function setUpFullScale(id, doc) {
  const canScale = hasHistory(doc) && doc.history_columns.includes('ch');
  $('full-scale').hidden = !canScale;
  $('fs-out').hidden = true;
  delete $('full-scale').dataset.ready;
  if (!canScale) return;
  $('fs-paper').onclick = () => convertFullScale(id, { preset: 'paper' });
  $('fs-form').onsubmit = (ev) => {
    ev.preventDefault();
    const unit = $('fs-units').value === 'si' ? 'm' : 'ft';
    const condition = { [`chord_${unit}`]: Number($('fs-chord').value), [`altitude_${unit}`]: Number($('fs-altitude').value) };
    if ($('fs-span').value !== '') condition[`span_${unit}`] = Number($('fs-span').value);
    convertFullScale(id, { full_scale: condition });
  };
}

async function start() {
  const q = new URLSearchParams(location.search);
  const idA = q.get('job') || '';
  const idB = q.get('compare') || '';
  // The result asked for in the address is fetched at once, beside the list of jobs.
  const shownFirst = idA ? show(idA, idB || null) : null;
  let jobs = [];
  try { jobs = await api.listJobs({ state: 'succeeded', limit: 100 }); } catch { jobs = []; }
  const options = jobs.map(jobView).filter((v) => v.state === 'succeeded');
  for (const id of [idA, idB]) if (id && !options.some((v) => v.id === id)) options.unshift({ id, kind: '' });
  for (const sel of [$('job-a'), $('job-b')]) {
    for (const v of options) sel.append(el('option', { value: v.id, text: `${v.id.slice(0, 12)} ${v.kind}${v.aero ? ` · ${v.aero}` : ''}` }));
  }
  $('job-a').value = idA || (options[0]?.id ?? '');
  $('job-b').value = idB;
  $('pick').addEventListener('submit', (ev) => {
    ev.preventDefault();
    const params = new URLSearchParams({ job: $('job-a').value });
    if ($('job-b').value) params.set('compare', $('job-b').value);
    history.replaceState(null, '', `?${params}`);
    show($('job-a').value, $('job-b').value || null);
  });
  if (shownFirst) await shownFirst;
  else if (!options.length) { $('pick-banner').textContent = 'No finished jobs yet: submit one from the job console.'; $('pick-banner').className = 'banner'; }
}
start();
