// Scaling calculator. Model and full-scale inputs go to the scaling API as they are typed, each
// value under its unit's name (`chord_in`, `speed_ft_s`), so the API does every conversion and
// names the offending field (`model.chord_in`) when it refuses one:
//   POST /v1/scaling/ratios      {model, full_scale, model_values} -> every ratio, full-scale values
//   POST /v1/scaling/similarity  {model: wing, full_scale: wing}   -> the groups side by side
//   POST /v1/scaling/convert     sides + ch, power coefficient      -> hinge moment and power
//   POST /v1/scaling/actuator    sides + demand, sampling, rate     -> actuator sizing
// The page converts no physics; it only builds requests and shows answers.
import * as api from './api.js';
import { el, fmt, debounce, setFieldError, clearFieldErrors, showApiError } from './common.js';
import { UNITS, SYSTEM_DEFAULTS, API_SUFFIX, toSI, fromSI } from './units.js';

const $ = (id) => document.getElementById(id);

// Flight-condition rows (both sides are inputs) and model rows (the full-scale side is the scaled
// value, or a real full-scale wing's value when typed). `name` is the API's quantity name.
const ROWS = [
  { key: 'chord', name: 'chord', label: 'Chord c', q: 'length', cond: true },
  { key: 'span', name: 'span', label: 'Span', q: 'length', cond: true },
  { key: 'speed', name: 'speed', label: 'Flight speed V', q: 'speed', cond: true },
  { key: 'density', name: 'density', label: 'Air density ρ∞', q: 'density', cond: true, air: 'density' },
  { key: 'altitude', name: 'altitude', label: 'Altitude (ISA, geopotential)', q: 'altitude', cond: true, air: 'altitude' },
  { key: 'sound', name: 'speed_of_sound', label: 'Speed of sound a∞', q: 'speed', cond: true, optional: true },
  { key: 'omega_h', name: 'plunge_frequency', label: 'Plunge frequency ω_h', q: 'frequency' },
  { key: 'omega_alpha', name: 'pitch_frequency', label: 'Pitch frequency ω_α', q: 'frequency' },
  { key: 'flutter', name: 'flutter_frequency', label: 'Flutter frequency ω_F', q: 'frequency' },
  { key: 'mass', name: 'mass', label: 'Wing mass (weight)', q: 'mass' },
];

// Nondimensional section parameters for the groups (optional: a blank one is not compared).
const SECTION = [
  { key: 'a_h', label: 'Elastic axis a_h (semichords from midchord)' },
  { key: 'x_alpha', label: 'Static unbalance x_α' },
  { key: 'r_alpha', label: 'Radius of gyration r_α' },
  { key: 'omega_beta_over_omega_alpha', label: 'ω_β / ω_α' },
  { key: 'c_beta', label: 'Hinge c_β (semichords from midchord)' },
  { key: 'x_beta', label: 'Flap static moment x_β' },
  { key: 'r_beta', label: 'Flap radius of gyration r_β' },
];

// Simulation output for hinge moment, power and the actuator (all nondimensional, as a result has them).
const HINGE = [
  { key: 'ch', label: 'Hinge moment coefficient Ch' },
  { key: 'power_coefficient', label: 'Power coefficient Ch dβ/dτ̄ (β in rad)' },
  { key: 'average_power_coefficient', label: 'Average power coefficient', optional: true },
  { key: 'mass_ratio', label: 'The run\'s mass ratio μ', optional: true },
];
// What the simulation ran at: checked against the conditions above, never sent as conditions
// (a Ch from a run at another Mach number or Ubar gives a wrong dimensional number).
const RUN = [
  { key: 'run_ubar', label: 'The run\'s Ubar', optional: true },
  { key: 'run_mach', label: 'The run\'s Mach number', optional: true },
];
const ACTUATOR = [
  { key: 'peak_ch', label: 'Peak |Ch| demanded' },
  { key: 'peak_flap_rate_deg_per_tbar', label: 'Peak flap rate [deg per τ̄]' },
  { key: 'peak_power_coefficient', label: 'Peak power coefficient', optional: true },
  { key: 'safety_factor', label: 'Safety factor (≥ 1)' },
  { key: 'beta_max_deg', label: 'Flap travel limit β_max [deg]' },
  { key: 'sample_period_tau', label: 'Sampling period T_e ω_α [τ]' },
  { key: 'actuator_rate_deg_s', label: 'Actuator rate available, full scale [deg/s]', optional: true },
];

// The paper's worked example (its Refs. 36-37 wing): chord about 15.6 in, span 48 in, 11.4 lb,
// 2.4 Hz, 12.4 Hz, flutter 6.1 Hz; the full-scale wing six times larger, same air.
function example(speedFactor) {
  const s = {
    system: 'US', air: 'density',
    'u-chord': 'in', 'm-chord': '15.6', 'w-chord': '93.6',
    'u-span': 'in', 'm-span': '48', 'w-span': '288',
    'u-speed': 'ft/s', 'm-speed': '100', 'w-speed': String(100 * speedFactor),
    'u-density': 'slug/ft³', 'm-density': '0.0023769', 'w-density': '0.0023769',
    'u-altitude': 'ft', 'm-altitude': '0', 'w-altitude': '0',
    'u-sound': 'ft/s', 'm-sound': '', 'w-sound': '',
    'u-omega_h': 'Hz', 'm-omega_h': '2.4', 'u-omega_alpha': 'Hz', 'm-omega_alpha': '12.4',
    'u-flutter': 'Hz', 'm-flutter': '6.1', 'u-mass': 'lb', 'm-mass': '11.4',
    'w-omega_h': '', 'w-omega_alpha': '', 'w-flutter': '', 'w-mass': '',
  };
  for (const r of SECTION) { s[`m-${r.key}`] = ''; s[`w-${r.key}`] = ''; }
  return s;
}
const HINGE_DEFAULTS = { 'h-ch': '0.004', 'h-power_coefficient': '0.0001', 'h-average_power_coefficient': '',
  'a-peak_ch': '0.004', 'a-peak_flap_rate_deg_per_tbar': '7', 'a-peak_power_coefficient': '', 'a-safety_factor': '1.25',
  'a-beta_max_deg': '2', 'a-sample_period_tau': String(0.4 * Math.PI), 'a-actuator_rate_deg_s': '' };

// --- building the inputs -------------------------------------------------------------------------
function inputCell(id, label, { placeholder } = {}) {
  const slot = `${id}-err`;
  return el('div', {},
    el('input', { id, type: 'text', inputmode: 'decimal', autocomplete: 'off', 'aria-label': label, placeholder,
      'data-error-slot': slot, 'aria-describedby': slot, 'data-state': '' }),
    el('span', { class: 'field-error', id: slot, role: 'alert' }));
}

function head(host, cols) { for (const c of cols) host.append(el('div', { class: 'head', text: c })); }

function buildGrid(host) {
  head(host, ['quantity', 'model', 'full scale', 'unit']);
  for (const r of ROWS) {
    const full = inputCell(`w-${r.key}`, `${r.label}, full scale${r.cond ? '' : ' (blank: the scaled model value)'}`,
      { placeholder: r.cond ? (r.optional ? 'ISA' : '') : 'scaled' });
    if (!r.cond) full.prepend(el('div', { class: 'small' }, 'scaled: ', el('output', { id: `s-${r.key}`, class: 'big', text: '—' })));
    const cells = [
      el('label', { for: `m-${r.key}`, text: r.label + (r.optional ? ' (optional)' : '') }),
      inputCell(`m-${r.key}`, `${r.label}, model`, { placeholder: r.optional ? 'ISA' : '' }),
      full,
      el('select', { id: `u-${r.key}`, 'aria-label': `${r.label} unit`, 'data-state': '' },
        Object.keys(UNITS[r.q]).map((u) => el('option', { value: u, text: u }))),
    ];
    for (const c of cells) { c.dataset.row = r.key; host.append(c); }
  }
  host.append(el('div', { class: 'head', text: 'section (optional, for the groups)', style: 'grid-column: 1 / -1' }));
  for (const r of SECTION) {
    for (const c of [el('label', { for: `m-${r.key}`, text: r.label }), inputCell(`m-${r.key}`, `${r.label}, model`),
      inputCell(`w-${r.key}`, `${r.label}, full scale`), el('span', { class: 'unit', text: '—' })]) {
      c.dataset.row = r.key; host.append(c);
    }
  }
}

function buildSimple(host, rows, prefix) {
  host.style.gridTemplateColumns = 'minmax(14rem, 2fr) 1fr';
  for (const r of rows) {
    host.append(el('label', { for: `${prefix}-${r.key}`, text: r.label + (r.optional ? ' (optional)' : '') }),
      inputCell(`${prefix}-${r.key}`, r.label));
  }
}

function stateIds() { return [...document.querySelectorAll('[data-state]')].map((n) => n.id); }

// --- state <-> URL ---------------------------------------------------------------------------------
function readState() {
  const s = { system: document.querySelector('input[name="system"]:checked').value, air: $('air').value };
  for (const id of stateIds()) s[id] = $(id).value;
  return s;
}

function writeState(s) {
  for (const r of document.querySelectorAll('input[name="system"]')) r.checked = r.value === (s.system || 'US');
  if (s.air) $('air').value = s.air;
  for (const id of stateIds()) if (s[id] !== undefined && $(id)) $(id).value = s[id];
  rememberUnits();
  showAirRows();
}

function stateToUrl(s) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(s)) if (v !== '' && v !== undefined) q.set(k, v);
  history.replaceState(null, '', `${location.pathname}?${q}`);
}

function stateFromUrl() {
  const q = new URLSearchParams(location.search);
  return [...q.keys()].length ? Object.fromEntries(q.entries()) : null;
}

function showAirRows() {
  const air = $('air').value;
  for (const r of ROWS.filter((x) => x.air)) {
    for (const n of document.querySelectorAll(`#inputs > [data-row="${r.key}"]`)) n.style.display = r.air === air ? '' : 'none';
  }
}

/// Changes a row's unit and converts its typed values, so a quantity stays the same quantity.
function convertRow(r, unit) {
  const sel = $(`u-${r.key}`);
  const from = sel.dataset.prev || sel.value;
  sel.value = unit;
  sel.dataset.prev = unit;
  if (from === unit) return;
  for (const side of ['m', 'w']) {
    const v = typed(`${side}-${r.key}`);
    if (typeof v !== 'number') continue;
    $(`${side}-${r.key}`).value = String(Number(fromSI(r.q, unit, toSI(r.q, from, v)).toPrecision(8)));
  }
}

function applySystem(system) {
  for (const r of ROWS) convertRow(r, SYSTEM_DEFAULTS[system][r.q]);
}

function rememberUnits() {
  for (const r of ROWS) $(`u-${r.key}`).dataset.prev = $(`u-${r.key}`).value;
}

// --- requests --------------------------------------------------------------------------------------
/// The typed value: a number, the text itself when it is not one (the API then says why), or
/// undefined when blank.
function typed(id) {
  const t = $(id).value.trim();
  if (t === '') return undefined;
  const v = Number(t);
  return Number.isFinite(v) ? v : t;
}

/// Where each API field of the last requests came from: "model.chord_in" -> input id.
let fieldInputs = new Map();

function put(obj, objPath, key, value, inputId) {
  if (value === undefined) return;
  obj[key] = value;
  fieldInputs.set(`${objPath}.${key}`, inputId);
}

function apiName(r) { return `${r.name}_${API_SUFFIX[$(`u-${r.key}`).value]}`; }

function condition(side, objPath) {
  const c = {};
  const air = $('air').value;
  for (const r of ROWS.filter((x) => x.cond && (!x.air || x.air === air))) put(c, objPath, apiName(r), typed(`${side}-${r.key}`), `${side}-${r.key}`);
  return c;
}

function inputForField(field) {
  if (!field) return null;
  const f = String(field);
  if (fieldInputs.has(f)) return $(fieldInputs.get(f));
  // A field the page did not send (a missing one): match by side and quantity name.
  const [side, rest = ''] = f.split('.');
  const prefix = { model: 'm', full_scale: 'w', model_values: 'm', full_scale_values: 'w' }[side];
  const row = [...ROWS, ...SECTION].find((r) => rest.startsWith(r.name || r.key));
  if (prefix && row) return $(`${prefix}-${row.key}`);
  for (const [p, id] of fieldInputs) if (p.startsWith(`${f}_`) || p === f) return $(id);
  return null;
}

// --- calling the API ------------------------------------------------------------------------------
let inflight = null;

async function recompute() {
  inflight?.abort();
  const ctl = new AbortController();
  inflight = ctl;
  const s = readState();
  stateToUrl(s);
  clearFieldErrors(document.body);
  for (const b of ['calc-banner', 'groups-banner', 'hinge-banner', 'act-banner']) { $(b).textContent = ''; $(b).className = 'banner'; }
  fieldInputs = new Map();
  const model = condition('m', 'model');
  const full = condition('w', 'full_scale');
  const modelValues = {};
  for (const r of ROWS.filter((x) => !x.cond)) put(modelValues, 'model_values', apiName(r), typed(`m-${r.key}`), `m-${r.key}`);
  let answer;
  try {
    answer = await api.scaling('ratios', { model, full_scale: full, model_values: modelValues }, { signal: ctl.signal });
  } catch (err) {
    if (err.name === 'AbortError') return;
    showApiError(err, inputForField, $('calc-banner'));
    clearOutputs();
    return;
  }
  if (ctl.signal.aborted) return;
  showRatios(answer);
  showScaled(answer);
  document.body.dataset.ready = 'true';
  // The rest needs the scaled full-scale values; each section reports its own errors.
  await Promise.all([similarity(model, full, answer, ctl), hingePower(model, full, answer, ctl), actuator(model, full, answer, ctl)]);
}

/// Full-scale value of a model row: the typed one, else the scaled answer (in the same unit).
function fullValue(r, answer) {
  const t = typed(`w-${r.key}`);
  if (t !== undefined) return { value: t, id: `w-${r.key}` };
  const v = answer.full_scale_values?.[apiName(r)];
  return v === undefined ? null : { value: v, id: `m-${r.key}` };
}

function wing(side, cond, objPath, answer) {
  const w = { ...cond };
  const rowOf = (key) => ROWS.find((x) => x.key === key);
  const val = (key) => (side === 'm' ? { value: typed(`m-${key}`), id: `m-${key}` } : fullValue(rowOf(key), answer));
  for (const key of ['omega_alpha', 'omega_h']) {
    const v = val(key);
    if (v && v.value !== undefined) put(w, objPath, apiName(rowOf(key)), v.value, v.id);
  }
  // Mass per span from the mass and the span, in SI (the API takes kg_per_m).
  const m = val('mass');
  const span = typed(`${side}-span`);
  if (m && typeof m.value === 'number' && typeof span === 'number' && span > 0) {
    put(w, objPath, 'mass_per_span_kg_per_m', toSI('mass', $('u-mass').value, m.value) / toSI('length', $('u-span').value, span), m.id);
  }
  for (const r of SECTION) put(w, objPath, r.key, typed(`${side}-${r.key}`), `${side}-${r.key}`);
  return w;
}

async function similarity(model, full, answer, ctl) {
  try {
    const body = { model: wing('m', model, 'model', answer), full_scale: wing('w', full, 'full_scale', answer) };
    const sim = await api.scaling('similarity', body, { signal: ctl.signal });
    if (!ctl.signal.aborted) showGroups(sim);
  } catch (err) {
    if (err.name === 'AbortError') return;
    showApiError(err, inputForField, $('groups-banner'));
    $('groups').tBodies[0].textContent = '';
  }
}

/// Both sides' conditions with the pitch frequency (it fixes the time per τ̄, hence rates and power).
function sides(model, full, answer) {
  const m = { ...model }; const w = { ...full };
  const r = ROWS.find((x) => x.key === 'omega_alpha');
  const vm = typed('m-omega_alpha');
  if (vm !== undefined) m[apiName(r)] = vm;
  const vw = fullValue(r, answer);
  if (vw) w[apiName(r)] = vw.value;
  return { model: m, full_scale: w };
}

function readRows(rows, prefix, objPath) {
  const out = {};
  for (const r of rows) put(out, objPath, r.key, typed(`${prefix}-${r.key}`), `${prefix}-${r.key}`);
  return out;
}

/// Marks the run's Ubar and Mach where they differ from the full-scale condition's.
function markRunMismatch(conv) {
  const w = conv.full_scale?.conditions || {};
  const mach = w.mach ?? (w.speed?.m_s && w.speed_of_sound?.m_s ? w.speed.m_s / w.speed_of_sound.m_s : undefined);
  const checks = [['run_mach', mach, 'Mach number'], ['run_ubar', w.ubar ?? conv.ubar, 'Ubar']];
  const said = [];
  for (const [key, value, name] of checks) {
    const given = typed(`h-${key}`);
    const input = $(`h-${key}`);
    if (typeof given !== 'number' || typeof value !== 'number') { setFieldError(input, ''); continue; }
    if (Math.abs(given - value) > 1e-3 * Math.max(1, Math.abs(value))) {
      const m = `not similar: the run is at ${name} ${fmt(given)}, the full-scale condition above at ${fmt(value)}; its Ch and power do not hold there`;
      setFieldError(input, m);
      said.push(m);
    } else setFieldError(input, '');
  }
  $('hinge-out').dataset.mismatch = said.length ? 'true' : 'false';
  if (said.length) { $('hinge-banner').textContent = `Mismatch: ${said.join('; ')}.`; $('hinge-banner').className = 'banner error'; }
  else if (typeof typed('h-run_mach') === 'number' && mach === undefined) {
    $('hinge-banner').textContent = 'The full-scale condition above has no Mach number (give its speed of sound, or the altitude): the run\'s Mach number is not checked.';
    $('hinge-banner').className = 'banner';
  }
}

async function hingePower(model, full, answer, ctl) {
  const body = { ...sides(model, full, answer), ...readRows(HINGE, 'h', '') };
  for (const r of HINGE) fieldInputs.set(r.key, `h-${r.key}`);
  try {
    const conv = await api.scaling('convert', body, { signal: ctl.signal });
    if (!ctl.signal.aborted) { showHinge(conv); markRunMismatch(conv); }
  } catch (err) {
    if (err.name === 'AbortError') return;
    showApiError(err, inputForField, $('hinge-banner'));
    $('hinge-out').textContent = '';
  }
}

async function actuator(model, full, answer, ctl) {
  const body = { ...sides(model, full, answer), ...readRows(ACTUATOR, 'a', '') };
  for (const r of ACTUATOR) fieldInputs.set(r.key, `a-${r.key}`);
  try {
    const act = await api.scaling('actuator', body, { signal: ctl.signal });
    if (!ctl.signal.aborted) showActuator(act);
  } catch (err) {
    if (err.name === 'AbortError') return;
    showApiError(err, inputForField, $('act-banner'));
    $('act-out').textContent = '';
  }
}

// --- showing the answers ----------------------------------------------------------------------------
function showRatios(answer) {
  const prim = answer.primary || {};
  const fr = answer.flow_ratios || {};
  $('primary').textContent = [
    ['n_L', prim.n_L], ['n_M', prim.n_M], ['n_T', prim.n_T],
    ['L_m/L_w', fr.length_ratio], ['V_m/V_w', fr.velocity_ratio], ['ρ_m/ρ_w', fr.density_ratio],
  ].filter(([, v]) => typeof v === 'number').map(([k, v]) => `${k} = ${fmt(v, 5)}`).join(' · ');
  const dims = new Map((answer.quantities || []).map((q) => [q.name, q]));
  const body = $('ratios').tBodies[0];
  body.textContent = '';
  for (const [name, v] of Object.entries(answer.ratios || {})) {
    if (typeof v !== 'number') continue;
    const q = dims.get(name);
    const d = q?.dimension ? Object.entries(q.dimension).filter(([, e]) => e).map(([b, e]) => (e === 1 ? b : `${b}^${e}`)).join(' ') : '';
    body.append(el('tr', { 'data-ratio': name, title: q?.description || '' },
      el('th', { scope: 'row', text: name.replaceAll('_', ' ') }),
      el('td', { class: 'num', text: fmt(v, 5) }),
      el('td', { class: 'num', text: fmt(answer.full_scale_over_model?.[name] ?? 1 / v, 5) }),
      el('td', { class: 'small muted', text: d || '1' })));
  }
  const notes = [...(answer.notes || []), ...(answer.paper_comparison || []).map((p) => p.note)];
  $('ratio-notes').replaceChildren(...notes.map((n) => el('li', { text: n })));
}

const CARD_LABELS = { omega_h: 'Plunge frequency at full scale', omega_alpha: 'Pitch frequency at full scale',
  flutter: 'Flutter frequency at full scale', mass: 'Wing mass at full scale' };

function showScaled(answer) {
  const cards = $('cards');
  cards.textContent = '';
  for (const r of ROWS.filter((x) => !x.cond)) {
    const v = answer.full_scale_values?.[apiName(r)];
    $(`s-${r.key}`).textContent = typeof v === 'number' ? fmt(v, 4) : '—';
    if (typeof v !== 'number') continue;
    const unit = $(`u-${r.key}`).value;
    cards.append(el('div', { class: 'card', 'data-card': r.key },
      el('div', { class: 'label', text: CARD_LABELS[r.key] }),
      el('div', { class: 'big' }, el('span', { 'data-value': r.key, text: fmt(v, 4) }), ` ${unit}`),
      el('div', { class: 'small muted', text: `model ${fmt(typed(`m-${r.key}`), 4)} ${unit}` })));
  }
  const fm = answer.full_scale_over_model?.mass;
  if (typeof fm === 'number') {
    cards.append(el('div', { class: 'card', 'data-card': 'mass_factor' },
      el('div', { class: 'label', text: 'Mass factor full / model' }),
      el('div', { class: 'big' }, '× ', el('span', { 'data-value': 'mass_factor', text: fmt(fm, 5) }))));
  }
  const c = answer.conditions || {};
  const cond = (x) => [typeof x?.mach === 'number' && `M ${fmt(x.mach, 3)}`, typeof x?.reynolds === 'number' && `Re ${fmt(x.reynolds, 3)}`].filter(Boolean).join(', ');
  $('conditions').textContent = cond(c.model) || cond(c.full_scale) ? `model: ${cond(c.model) || '—'} · full scale: ${cond(c.full_scale) || '—'}` : '';
}

function showGroups(sim) {
  $('groups-intro').textContent = [sim.summary, sim.mach_reynolds?.message].filter(Boolean).join(' ');
  const body = $('groups').tBodies[0];
  body.textContent = '';
  for (const g of sim.groups || []) {
    let tag;
    if (!g.compared) tag = el('span', { class: 'tag', text: 'not compared' });
    else tag = el('span', { class: `tag ${g.matched ? 'match' : 'mismatch'}`, text: g.matched ? 'match' : 'mismatch' });
    const why = g.compared ? (g.matched ? '' : (g.consequence || '') + (typeof g.relative_difference === 'number' ? ` (${fmt(100 * g.relative_difference, 3)} %)` : ''))
      : (g.missing ? `missing: ${[...new Set(Object.values(g.missing))].join('; ')}` : '');
    body.append(el('tr', { 'data-group': g.name, class: g.compared && !g.matched ? 'mismatch' : '' },
      el('th', { scope: 'row', title: g.name }, g.symbol || g.name, el('div', { class: 'small muted', text: g.kind || '' })),
      el('td', { class: 'num', text: fmt(g.model, 5) }), el('td', { class: 'num', text: fmt(g.full_scale, 5) }),
      el('td', {}, tag), el('td', { class: 'small', text: why })));
  }
}

function twoSides(rows) {
  return el('table', { class: 'data small' },
    el('thead', {}, el('tr', {}, el('th', { text: '' }), el('th', { class: 'num', text: 'model' }), el('th', { class: 'num', text: 'full scale' }))),
    el('tbody', {}, rows.map(([label, m, w, key]) => el('tr', { 'data-key': key || '' }, el('th', { scope: 'row', text: label }),
      el('td', { class: 'num', text: m }), el('td', { class: 'num', text: w })))));
}

const both = (o, a, b) => (o && (typeof o[a] === 'number' || typeof o[b] === 'number') ? `${fmt(o[a], 4)} ${unitOf(a)} · ${fmt(o[b], 4)} ${unitOf(b)}` : '—');
function unitOf(k) {
  return { n_m_per_m: 'N·m/m', lbf_ft_per_ft: 'lbf·ft/ft', n_m: 'N·m', lbf_ft: 'lbf·ft', w_per_m: 'W/m', hp_per_ft: 'hp/ft', w: 'W', hp: 'hp', deg_s: 'deg/s', rad_s: 'rad/s' }[k] || k;
}

function showHinge(conv) {
  const m = conv.model || {}; const w = conv.full_scale || {};
  const rows = [
    ['Hinge moment per span', both(m.hinge_moment, 'n_m_per_m', 'lbf_ft_per_ft'), both(w.hinge_moment, 'n_m_per_m', 'lbf_ft_per_ft'), 'hinge_moment_per_span'],
    ['Hinge moment (whole span)', both(m.hinge_moment, 'n_m', 'lbf_ft'), both(w.hinge_moment, 'n_m', 'lbf_ft'), 'hinge_moment'],
    ['Power per span', both(m.power, 'w_per_m', 'hp_per_ft'), both(w.power, 'w_per_m', 'hp_per_ft'), 'power_per_span'],
    ['Power (whole span)', both(m.power, 'w', 'hp'), both(w.power, 'w', 'hp'), 'power'],
    ['Average power per span', both(m.average_power, 'w_per_m', 'hp_per_ft'), both(w.average_power, 'w_per_m', 'hp_per_ft'), 'average_power'],
    ['Per unit Ch', both(m.scales?.hinge_moment_per_unit_ch, 'n_m_per_m', 'lbf_ft_per_ft'), both(w.scales?.hinge_moment_per_unit_ch, 'n_m_per_m', 'lbf_ft_per_ft'), 'per_unit_ch'],
    ['Per unit power coefficient', both(m.scales?.power_per_unit_power_coefficient, 'w_per_m', 'hp_per_ft'), both(w.scales?.power_per_unit_power_coefficient, 'w_per_m', 'hp_per_ft'), 'per_unit_power'],
    ['One τ̄ lasts', `${fmt(m.scales?.time_per_tbar_s, 4)} s`, `${fmt(w.scales?.time_per_tbar_s, 4)} s`, 'time_per_tbar'],
  ].filter(([, a, b]) => a !== '—' || b !== '—');
  $('hinge-out').replaceChildren(twoSides(rows), el('ul', { class: 'small muted' }, (conv.notes || []).map((n) => el('li', { text: n }))));
}

function showActuator(act) {
  const m = act.model || {}; const w = act.full_scale || {}; const t = act.tracking || {};
  const rows = [
    ['Hinge moment per span', both(m.hinge_moment, 'n_m_per_m', 'lbf_ft_per_ft'), both(w.hinge_moment, 'n_m_per_m', 'lbf_ft_per_ft'), 'hinge_moment'],
    ['Flap rate', both(m.flap_rate, 'deg_s', 'rad_s'), both(w.flap_rate, 'deg_s', 'rad_s'), 'flap_rate'],
    ['Power per span', both(m.power, 'w_per_m', 'hp_per_ft'), both(w.power, 'w_per_m', 'hp_per_ft'), 'power'],
    ['Sampling period', `${fmt(m.sample_period_s, 4)} s`, `${fmt(w.sample_period_s, 4)} s`, 'sample_period'],
    ['Rate to track within one sample', both(m.required_tracking_rate, 'deg_s', 'rad_s'), both(w.required_tracking_rate, 'deg_s', 'rad_s'), 'required_tracking_rate'],
    ['Rate available', both(m.available_rate, 'deg_s', 'rad_s'), both(w.available_rate, 'deg_s', 'rad_s'), 'available_rate'],
  ].filter(([, a, b]) => a !== '—' || b !== '—');
  const verdict = typeof t.tracks_within_one_sample === 'boolean'
    ? el('p', { class: `banner ${t.tracks_within_one_sample ? 'ok' : 'error'}`, 'data-tracks': String(t.tracks_within_one_sample),
      text: `${t.tracks_within_one_sample ? 'The actuator tracks' : 'The actuator does not track'} the command within one sampling step${t.note ? `: ${t.note}` : ''}` })
    : (t.note ? el('p', { class: 'small', text: t.note }) : null);
  $('act-out').replaceChildren(...[verdict, twoSides(rows), el('ul', { class: 'small muted' }, (act.notes || []).map((n) => el('li', { text: n })))].filter(Boolean));
}

function clearOutputs() {
  for (const r of ROWS.filter((x) => !x.cond)) $(`s-${r.key}`).textContent = '—';
  for (const id of ['cards', 'primary', 'ratio-notes', 'conditions', 'hinge-out', 'act-out', 'groups-intro']) $(id).textContent = '';
  $('ratios').tBodies[0].textContent = '';
  $('groups').tBodies[0].textContent = '';
}

// --- a finished job fills the hinge box: its peak Ch, power at τ̄, average power, Ubar, Mach, μ ----
async function fillJobPicker() {
  const pick = $('h-job');
  try {
    const jobs = await api.listJobs({ state: 'succeeded', limit: 50 });
    for (const j of jobs) pick.append(el('option', { value: j.id, text: `${j.id} ${j.kind}${j.label ? ` · ${j.label}` : ''}` }));
  } catch { /* no server list: the picker stays empty */ }
  pick.addEventListener('change', async () => {
    if (!pick.value) return;
    try {
      const r = await api.result(pick.value);
      const ch = r.history?.ch || [];
      const peak = ch.reduce((a, x) => (Math.abs(x) > Math.abs(a) ? x : a), 0);
      const values = { ch: peak, power_coefficient: r.summary?.power_coefficient_at_tbar, average_power_coefficient: r.summary?.average_power_coefficient,
        mass_ratio: r.case?.structure?.mu, run_ubar: r.case?.speed?.ubar, run_mach: r.case?.flow?.mach };
      for (const [k, v] of Object.entries(values)) if ($(`h-${k}`)) $(`h-${k}`).value = typeof v === 'number' ? String(v) : '';
      $('h-job-link').href = `results.html?job=${encodeURIComponent(pick.value)}`;
      $('h-job-link').hidden = false;
      recompute();
    } catch (err) {
      $('hinge-banner').textContent = `Could not load job ${pick.value}: ${err.message}`;
      $('hinge-banner').className = 'banner error';
    }
  });
}

// --- start ---------------------------------------------------------------------------------------
function start() {
  buildGrid($('inputs'));
  buildSimple($('hinge-inputs'), HINGE, 'h');
  buildSimple($('hinge-inputs'), RUN, 'h');
  fillJobPicker();
  buildSimple($('act-inputs'), ACTUATOR, 'a');
  const later = debounce(recompute, 250);
  for (const form of ['calc', 'hinge', 'actuator']) {
    $(form).addEventListener('input', (ev) => { if (ev.target.id) setFieldError(ev.target, ''); later(); });
    $(form).addEventListener('change', (ev) => {
      if (ev.target.name === 'system') applySystem(ev.target.value);
      const row = ROWS.find((r) => ev.target.id === `u-${r.key}`);
      if (row) convertRow(row, ev.target.value);
      if (ev.target.id === 'air') showAirRows();
      later();
    });
    $(form).addEventListener('submit', (ev) => { ev.preventDefault(); recompute(); });
  }
  $('example-1').addEventListener('click', () => { writeState({ ...readState(), ...example(1) }); recompute(); });
  $('example-2').addEventListener('click', () => { writeState({ ...readState(), ...example(2) }); recompute(); });
  $('share').addEventListener('click', async () => {
    try { await navigator.clipboard.writeText(location.href); $('share-status').textContent = 'Link copied.'; } catch { $('share-status').textContent = 'The address bar holds the link.'; }
  });
  writeState({ ...example(1), ...HINGE_DEFAULTS, ...(stateFromUrl() || {}) });
  recompute();
}
start();
