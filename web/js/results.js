// Results: the paper's time-history panels, a second result overlaid, the summary side by side,
// CSV/JSON downloads, every table, the flutter boundary of sweeps and the suppression map.
import * as api from './api.js';
import { el, fmt, saveText } from './common.js';
import { jobView } from './jobs.js';
import { historyPlots, tablePlot, mapPlot, linePlot, COLORS } from './plots.js';

const $ = (id) => document.getElementById(id);

function numericColumns(t) {
  return t.columns.filter((c, i) => t.rows.some((r) => typeof r[i] === 'number'));
}

function summaryTable(a, b) {
  const keys = [...new Set([...Object.keys(a.summary || {}), ...Object.keys(b?.summary || {})])];
  $('summary').tHead.replaceChildren(el('tr', {}, el('th', { text: 'figure' }), el('th', { class: 'num', text: b ? 'A' : 'value' }), b && el('th', { class: 'num', text: 'B' })));
  const body = $('summary').tBodies[0];
  body.textContent = '';
  for (const k of keys) {
    const cell = (r) => { const v = r?.summary?.[k]; return el('td', { class: 'num', text: typeof v === 'object' && v !== null ? JSON.stringify(v) : fmt(v, 5) }); };
    const differs = b && JSON.stringify(a.summary?.[k]) !== JSON.stringify(b.summary?.[k]);
    body.append(el('tr', { 'data-key': k, class: differs ? 'differs' : '' }, el('th', { text: k, scope: 'row' }), cell(a), b && cell(b)));
  }
  if (!keys.length) body.append(el('tr', {}, el('td', { class: 'muted', text: 'no summary figures' })));
  $('notes').replaceChildren(...[...(a.notes || []).map((n) => el('li', { text: b ? `A: ${n}` : n })),
    ...(b?.notes || []).map((n) => el('li', { text: `B: ${n}` }))]);
}

function tableHtml(name, t) {
  const table = el('table', { class: 'data small' },
    el('thead', {}, el('tr', {}, t.columns.map((c) => el('th', { class: 'num', text: c })))),
    el('tbody', {}, t.rows.slice(0, 500).map((r) => el('tr', {}, r.map((v) => el('td', { class: 'num', text: fmt(v, 5) }))))));
  return el('details', { 'data-table': name }, el('summary', { text: `table ${name} (${t.rows.length} rows × ${t.columns.length} columns)` }), table);
}

/// Flutter boundary (sweeps) and the map (suppression maps); other numeric tables get an x-y plot.
function tablePlots(a) {
  const host = $('table-plots');
  host.textContent = '';
  for (const [name, t] of Object.entries(a.tables || {})) {
    if (!t || !Array.isArray(t.columns) || !Array.isArray(t.rows) || t.rows.length < 1) continue;
    const numeric = numericColumns(t);
    const cell = el('div', { 'data-table-plot': name });
    host.append(cell);
    if (name === 'map' && t.columns.length >= 3) {
      const x = t.columns[0]; const y = t.columns[1];
      const candidates = t.columns.slice(2);
      const pick = el('select', { 'aria-label': 'map value' }, candidates.map((c) => el('option', { value: c, text: c })));
      const preferred = candidates.find((c) => /suppress/i.test(c)) || candidates.find((c) => numeric.includes(c)) || candidates[0];
      pick.value = preferred;
      const draw = () => mapPlot(plotHost, t, { x, y, value: pick.value });
      const plotHost = el('div');
      cell.append(el('label', { text: 'colour by ' }, pick), plotHost);
      pick.addEventListener('change', draw);
      draw();
      continue;
    }
    if (numeric.length < 2 || t.rows.length < 2) continue;
    // x: Mach for sweeps, tbar for sampled histories, else the first numeric column.
    const x = numeric.find((c) => /^mach$/i.test(c)) || numeric.find((c) => /^tbar$/i.test(c)) || numeric[0];
    const ubar = numeric.filter((c) => c !== x && /ubar/i.test(c));
    // The controller's samples: what the law asked for against what the limit let through.
    const commands = ['unclipped_command_deg', 'command_deg', 'applied_command_deg'].filter((c) => numeric.includes(c));
    const ys = ubar.length ? ubar
      : name === 'samples' && commands.length ? commands
      : numeric.filter((c) => c !== x && !/^(sample|index|step|k)$/i.test(c)).slice(0, 3);
    const title = ubar.length && /mach/i.test(x) ? `Flutter boundary (${name}): ${ys.join(', ')} against ${x}` : `${name}: ${ys.join(', ')} against ${x}`;
    tablePlot(cell, t, { title, x, ys });
  }
  $('tables').replaceChildren(...Object.entries(a.tables || {}).filter(([, t]) => t?.columns).map(([n, t]) => tableHtml(n, t)));
}

function describe(r) {
  const c = r.case || {};
  return [c.kind, c.airfoil?.name, c.flow?.aero_model, c.flow?.mach !== undefined && `M ${c.flow.mach}`,
    c.speed?.ubar !== undefined && `Ubar ${c.speed.ubar}`, c.structure?.mu !== undefined && `mu ${c.structure.mu}`].filter(Boolean).join(' · ');
}

async function show(idA, idB) {
  $('pick-banner').textContent = '';
  $('pick-banner').className = 'banner';
  let a; let b = null;
  try {
    [a, b] = await Promise.all([api.result(idA), idB ? api.result(idB) : Promise.resolve(null)]);
  } catch (err) {
    $('pick-banner').textContent = `Could not load the result: ${err.message}`;
    $('pick-banner').className = 'banner error';
    return;
  }
  $('out').hidden = false;
  $('title').textContent = b ? `A ${idA.slice(0, 12)} against B ${idB.slice(0, 12)}` : `Result ${idA.slice(0, 12)}`;
  $('subtitle').textContent = `A: ${describe(a)} · engine ${a.engine_version || '?'}${b ? ` — B: ${describe(b)}` : ''}`;
  $('plots-legend').textContent = b ? 'Solid lines: A; dashed: B. Drag across a plot to zoom, double-click to reset.' : 'Drag across a plot to zoom, double-click to reset.';
  summaryTable(a, b);
  if (a.history && Array.isArray(a.history.tbar) && a.history.tbar.length) historyPlots($('plots'), a, b);
  else $('plots').replaceChildren(el('p', { class: 'muted', text: 'This result has no time history.' }));
  tablePlots(a);
  setUpFullScale(idA, a);
  $('downloads').replaceChildren(
    el('button', { type: 'button', text: 'Download JSON', onclick: () => saveText(JSON.stringify(a, null, 2), `result-${idA}.json`, 'application/json') }),
    ' ',
    el('button', { type: 'button', text: 'Download CSV', onclick: async () => {
      try { saveText(await api.resultCsv(idA), `history-${idA}.csv`, 'text/csv'); } catch (err) { $('pick-banner').textContent = err.message; $('pick-banner').className = 'banner error'; }
    } }));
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

function setUpFullScale(id, result) {
  const canScale = Array.isArray(result.history?.ch) && result.history.ch.length > 0;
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
  if (idA) show(idA, idB || null);
  else if (!options.length) { $('pick-banner').textContent = 'No finished jobs yet: submit one from the job console.'; $('pick-banner').className = 'banner'; }
}
start();
