// The flutterlab REST API as the pages see it. This is the only file that knows a URL: every
// request goes to the origin that served the page (no CDN, no other host), under /v1.
//
// Errors come back as RFC 9457 problem documents
//   {"status", "title", "message"|"detail", "field", "errors": [{"field", "message"}]}
// and are thrown as ApiError, whose fieldErrors() lists every (field, message) pair so a page can
// show each message next to the input it names.

const BASE = '/v1';

export class ApiError extends Error {
  constructor(status, problem) {
    const message = (problem && (problem.message || problem.detail || problem.title)) || `HTTP ${status}`;
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.problem = problem || {};
  }

  /// Every [field, message] the problem names; a problem without fields gives [null, message].
  fieldErrors() {
    const out = [];
    const p = this.problem;
    if (Array.isArray(p.errors)) {
      for (const e of p.errors) out.push([e.field ?? null, e.message ?? e.detail ?? String(e)]);
    }
    if (p.field && !out.some(([f]) => f === p.field)) out.push([p.field, this.message]);
    if (out.length === 0) out.push([null, this.message]);
    return out;
  }
}

async function request(method, path, { body, accept = 'application/json', signal, headers = {} } = {}) {
  const init = { method, headers: { Accept: accept, ...headers }, signal };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(BASE + path, init);
  } catch (err) {
    if (err.name === 'AbortError') throw err;
    throw new ApiError(0, { title: 'server unreachable', message: `The server did not answer (${err.message}).` });
  }
  const type = response.headers.get('Content-Type') || '';
  if (!response.ok) {
    let problem = null;
    if (type.includes('json')) {
      try { problem = await response.json(); } catch { problem = null; }
    } else {
      const text = await response.text();
      problem = { title: response.statusText, message: text || `HTTP ${response.status}` };
    }
    throw new ApiError(response.status, problem);
  }
  if (accept === 'text/csv' || !type.includes('json')) return response.text();
  return response.json();
}

// Some collections may come bare ([...]) or wrapped ({"jobs": [...]}): take either.
function listOf(answer, key) {
  if (Array.isArray(answer)) return answer;
  if (answer && Array.isArray(answer[key])) return answer[key];
  if (answer && Array.isArray(answer.items)) return answer.items;
  return [];
}

// --- the case document and presets ---------------------------------------------------------------
export async function caseFields() { return listOf(await request('GET', '/case-fields'), 'fields'); }
export async function summaryFields() { return listOf(await request('GET', '/summary-fields'), 'fields'); }
export async function presets() { return listOf(await request('GET', '/presets'), 'presets'); }
export function health() { return request('GET', '/health'); }

// --- jobs -------------------------------------------------------------------------------------------
/// `doc` is a case document or {"preset": NAME, "overrides": {...}}; answers the job (202).
export function submitJob(doc) { return request('POST', '/jobs', { body: doc }); }
export async function listJobs({ state, limit } = {}) {
  const q = new URLSearchParams();
  if (state) q.set('state', state);
  if (limit) q.set('limit', String(limit));
  const s = q.toString();
  return listOf(await request('GET', '/jobs' + (s ? `?${s}` : '')), 'jobs');
}
export function job(id) { return request('GET', `/jobs/${encodeURIComponent(id)}`); }
export function cancelJob(id) { return request('POST', `/jobs/${encodeURIComponent(id)}/cancel`, { body: {} }); }
export function result(id) { return request('GET', `/jobs/${encodeURIComponent(id)}/result`); }
/// The result without its histories, fields and table rows (?part=summary): small, for showing first.
/// Its `history_columns`, `fields_tbar` and each table's `row_count` say what the other parts hold.
export function resultSummary(id) { return resultPart(id, 'summary'); }
/// One part of a result: summary, history, table (with table=NAME) or fields (snapshot=K).
export function resultPart(id, part, params = {}) {
  const q = new URLSearchParams({ part, ...params });
  return request('GET', `/jobs/${encodeURIComponent(id)}/result?${q}`);
}
/// The time histories only: {tbar: [...], alpha_deg: [...], ...}.
export async function resultHistory(id) { return (await resultPart(id, 'history')).history; }
/// One table with its rows: {columns, rows, views}.
export async function resultTable(id, name) { return (await resultPart(id, 'table', { table: name })).table; }
/// One flow-field snapshot (0-based, in the order of the summary part's fields_tbar).
export async function resultField(id, k) { return (await resultPart(id, 'fields', { snapshot: String(k) })).fields[0]; }
/// The job's run at full scale: {preset: 'paper'} or {full_scale: {chord_ft, altitude_ft, span_ft}}.
export function fullScale(id, body) { return request('POST', `/jobs/${encodeURIComponent(id)}/full-scale`, { body }); }
/// The histories as CSV, or with `table` that result table.
export function resultCsv(id, table) {
  const query = table ? `?table=${encodeURIComponent(table)}` : '';
  return request('GET', `/jobs/${encodeURIComponent(id)}/result${query}`, { accept: 'text/csv' });
}

/// Follows a job's Server-Sent Events. `onEvent(type, data)` gets every event (data parsed as JSON
/// when it is JSON); the stream is closed after a final state, or by calling the returned function.
export function followJob(id, onEvent, onError) {
  const source = new EventSource(`${BASE}/jobs/${encodeURIComponent(id)}/events`);
  const final = new Set(['succeeded', 'failed', 'canceled']);
  let closed = false;
  const close = () => { if (!closed) { closed = true; source.close(); } };
  const handle = (type) => (ev) => {
    let data = ev.data;
    try { data = JSON.parse(ev.data); } catch { /* plain text */ }
    onEvent(type, data);
    const state = data && typeof data === 'object' ? (data.state ?? data.job?.state) : data;
    if (final.has(state) || final.has(type) || type === 'end' || type === 'done') close();
  };
  source.onmessage = handle('message');
  for (const t of ['progress', 'state', 'job', 'status', 'final', 'done', 'end', 'result',
                   'succeeded', 'failed', 'canceled', 'queued', 'running']) {
    source.addEventListener(t, handle(t));
  }
  source.onerror = () => {
    // EventSource reconnects by itself; report it only when the server closed the stream for good.
    if (source.readyState === EventSource.CLOSED && !closed) { closed = true; onError?.(); }
    else if (!closed) onError?.(true);
  };
  return close;
}

// --- scaling (synchronous) ------------------------------------------------------------------------
/// op: ratios | groups | similarity | convert | actuator | atmosphere
export function scaling(op, body, { signal } = {}) {
  return request('POST', `/scaling/${encodeURIComponent(op)}`, { body, signal });
}

// --- links between the pages (same origin, relative) ----------------------------------------------
export function resultsPage(id, compareId) {
  const q = new URLSearchParams({ job: id });
  if (compareId) q.set('compare', compareId);
  return `results.html?${q}`;
}
