// Live responses against the contract: starts a server binary on an ephemeral loopback port (the
// test server with the fake engine, or `flutterlab serve`), calls every route the way a client
// does, and validates each response body against the schema openapi.yaml gives for that path,
// method, status and media type (Ajv, JSON Schema 2020-12). Also checks that the spec's
// CaseDocument equals the schema built from the server's own field table.
//   node api_spec/tests/live_responses.mjs path/to/server-binary [serve]
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { isDeepStrictEqual } from 'node:util';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import YAML from 'yaml';
import { caseSchemaFromFields } from '../tools/case_schema.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const spec = YAML.parse(readFileSync(join(here, '..', 'openapi.yaml'), 'utf8'));
const [binary, ...prefixArgs] = process.argv.slice(2);
if (!binary) {
  console.error('usage: node live_responses.mjs SERVER_BINARY [serve]');
  process.exit(2);
}

const ajv = new Ajv2020({ strict: false, allErrors: true });
addFormats(ajv);
ajv.addSchema(spec, 'openapi.json');

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed++;
  else {
    failed++;
    console.error(`FAIL ${name}${detail ? ': ' + detail : ''}`);
  }
}

const escape = (s) => s.replaceAll('~', '~0').replaceAll('/', '~1');
function resolve(obj, pointer) {
  while (obj && obj.$ref) {
    pointer = obj.$ref;
    obj = pointer.slice(2).split('/').map((p) => p.replaceAll('~1', '/').replaceAll('~0', '~'))
      .reduce((o, k) => o[k], spec);
  }
  return [obj, pointer];
}

/// Validates a response against the spec's schema for (template, method, status, media type).
function validate(name, template, method, res, body) {
  const op = spec.paths[template]?.[method.toLowerCase()];
  if (!op) return check(name, false, `${method} ${template} is not in the spec`);
  const declared = op.responses[String(res.status)];
  if (!declared) return check(name, false, `status ${res.status} of ${method} ${template} is not in the spec`);
  const [response, pointer] = resolve(declared,
    `#/paths/${escape(template)}/${method.toLowerCase()}/responses/${res.status}`);
  const media = (res.headers.get('content-type') || '').split(';')[0];
  if (!response.content) return check(name, true);
  if (!response.content[media]) return check(name, false, `media type ${media} not declared for ${res.status}`);
  const schemaPointer = `${pointer}/content/${escape(media)}/schema`;
  const validator = ajv.compile({ $ref: `openapi.json${schemaPointer}` });
  const ok = validator(body);
  check(name, ok, ok ? '' : JSON.stringify(validator.errors.slice(0, 3)));
}

// 1. A server on an ephemeral port with a temporary data folder and a one-page web folder.
const root = mkdtempSync(join(tmpdir(), 'flutterlab-live-'));
mkdirSync(join(root, 'web'));
writeFileSync(join(root, 'web', 'index.html'), '<!doctype html><title>flutterlab</title>');
const child = spawn(binary, [...prefixArgs, '--port', '0', '--data', join(root, 'data'), '--web', join(root, 'web')],
  { env: { ...process.env, FLUTTERLAB_FAKE_STEP_MS: '10' }, stdio: ['ignore', 'pipe', 'inherit'] });
const port = await new Promise((ok, fail) => {
  let text = '';
  child.stdout.on('data', (d) => {
    text += d;
    if (text.includes('\n')) ok(JSON.parse(text.split('\n')[0]).port);
  });
  child.on('exit', (code) => fail(new Error(`server exited with ${code}`)));
});
const base = `http://127.0.0.1:${port}`;

async function call(method, path, { body, type = 'application/json', headers = {} } = {}) {
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    init.body = typeof body === 'string' ? body : JSON.stringify(body);
    init.headers['Content-Type'] = type;
  }
  const res = await fetch(base + path, init);
  const text = await res.text();
  let json;
  const media = (res.headers.get('content-type') || '').split(';')[0];
  if (media.endsWith('json')) json = JSON.parse(text);
  return { res, text, json };
}

async function expectRoute(name, template, method, path, options, status) {
  const r = await call(method, path, options);
  check(`${name}: status`, r.res.status === status, `got ${r.res.status}: ${r.text.slice(0, 200)}`);
  validate(name, template, method, r.res, r.json ?? r.text);
  return r;
}

const theodorsen = (tbar, alpha = 1.0) => ({
  kind: 'response', flow: { aero_model: 'theodorsen', mach: 0.3 }, initial: { alpha_deg: alpha },
  timeline: { tbar_end: tbar },
});

try {
  // 2. The catalogue.
  const health = await expectRoute('health', '/v1/health', 'GET', '/v1/health', {}, 200);
  await expectRoute('openapi', '/v1/openapi.yaml', 'GET', '/v1/openapi.yaml', {}, 200);
  await expectRoute('presets', '/v1/presets', 'GET', '/v1/presets', {}, 200);
  await expectRoute('airfoils', '/v1/airfoils', 'GET', '/v1/airfoils', {}, 200);
  const fields = await expectRoute('case fields', '/v1/case-fields', 'GET', '/v1/case-fields', {}, 200);
  check('spec CaseDocument matches the field table',
    isDeepStrictEqual(spec.components.schemas.CaseDocument, caseSchemaFromFields(fields.json.fields)),
    'run node api_spec/tools/sync_case_schema.mjs build/server/flutterlab');
  const summaryFields = await expectRoute('summary fields', '/v1/summary-fields', 'GET', '/v1/summary-fields', {}, 200);
  check('summary fields: flutter_ubar has a unit and a description',
    summaryFields.json.fields.some((f) => f.name === 'flutter_ubar' && f.unit === 'Ubar' && f.description.length > 10));
  await expectRoute('web page', '/', 'GET', '/', {}, 200);

  // 3. Jobs: submit, events, job, result JSON and CSV, cached resubmission, idempotency, list, cancel.
  const submitted = await expectRoute('submit', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(2.0) }, 202);
  const id = submitted.json.id;
  const events = await call('GET', `/v1/jobs/${id}/events`);
  check('events: status', events.res.status === 200);
  check('events: content type', events.res.headers.get('content-type') === 'text/event-stream');
  const blocks = events.text.split('\n\n').filter((b) => b.includes('data: '));
  check('events: some', blocks.length >= 2, `${blocks.length} events`);
  for (const block of blocks) {
    const name = /event: (\w+)/.exec(block)[1];
    const data = JSON.parse(/data: (.*)/.exec(block)[1]);
    const schema = name === 'progress' ? 'JobProgressEvent' : 'Job';
    const v = ajv.compile({ $ref: `openapi.json#/components/schemas/${schema}` });
    check(`event ${name}`, v(data), JSON.stringify(v.errors));
  }
  const job = await expectRoute('job', '/v1/jobs/{id}', 'GET', `/v1/jobs/${id}`, {}, 200);
  check('job succeeded', job.json.state === 'succeeded', job.json.state);
  await expectRoute('result', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result`, {}, 200);
  const csv = await expectRoute('result csv', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result`,
    { headers: { Accept: 'text/csv' } }, 200);
  check('csv header', csv.text.startsWith('tbar,xi,alpha_deg'));
  await expectRoute('result table missing', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?table=none`,
    { headers: { Accept: 'text/csv' } }, 406);
  // The parts a page loads one at a time.
  const summaryPart = await expectRoute('result summary part', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=summary`, {}, 200);
  check('summary part: history columns', Array.isArray(summaryPart.json.history_columns) && summaryPart.json.history_columns[0] === 'tbar');
  const historyPart = await expectRoute('result history part', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=history`, {}, 200);
  check('history part: the histories', historyPart.json.part === 'history' && historyPart.json.history.tbar.length === summaryPart.json.history_rows);
  await expectRoute('result fields part', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=fields`, {}, 200);
  await expectRoute('result table part missing', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=table&table=none`, {}, 404);
  await expectRoute('result snapshot missing', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=fields&snapshot=3`, {}, 404);
  await expectRoute('result bad part', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${id}/result?part=rows`, {}, 400);
  await expectRoute('full scale', '/v1/jobs/{id}/full-scale', 'POST', `/v1/jobs/${id}/full-scale`,
    { body: { full_scale: { chord_ft: 10, altitude_ft: 0, span_ft: 20 } } }, 200);
  await expectRoute('full scale, another Mach', '/v1/jobs/{id}/full-scale', 'POST', `/v1/jobs/${id}/full-scale`,
    { body: { full_scale: { chord_ft: 10, altitude_ft: 0, mach: 0.95 } } }, 422);
  await expectRoute('cached', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(2.0) }, 200);
  const key = { 'Idempotency-Key': 'live-1' };
  await expectRoute('keyed', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(1.0, 2.0), headers: key }, 202);
  await expectRoute('replayed', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(1.0, 2.0), headers: key }, 202);
  await expectRoute('key conflict', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(1.0, 3.0), headers: key }, 409);
  await expectRoute('list', '/v1/jobs', 'GET', '/v1/jobs?limit=2', {}, 200);
  await expectRoute('list bad state', '/v1/jobs', 'GET', '/v1/jobs?state=done', {}, 400);
  await expectRoute('cancel finished', '/v1/jobs/{id}/cancel', 'POST', `/v1/jobs/${id}/cancel`, { body: {} }, 409);
  const long = await expectRoute('submit long', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(300, 4.0) }, 202);
  const queued = await expectRoute('submit queued', '/v1/jobs', 'POST', '/v1/jobs', { body: theodorsen(300, 5.0) }, 202);
  await expectRoute('cancel queued', '/v1/jobs/{id}/cancel', 'POST', `/v1/jobs/${queued.json.id}/cancel`, { body: {} }, 200);
  for (let i = 0; i < 100; i++) {
    const j = await call('GET', `/v1/jobs/${long.json.id}`);
    if (j.json.state === 'running') break;
    await new Promise((r) => setTimeout(r, 20));
  }
  await expectRoute('cancel running', '/v1/jobs/{id}/cancel', 'POST', `/v1/jobs/${long.json.id}/cancel`, { body: {} }, 202);
  await expectRoute('result of canceled', '/v1/jobs/{id}/result', 'GET', `/v1/jobs/${queued.json.id}/result`, {}, 409);
  await expectRoute('full scale of canceled', '/v1/jobs/{id}/full-scale', 'POST', `/v1/jobs/${queued.json.id}/full-scale`,
    { body: { preset: 'paper' } }, 409);
  await expectRoute('cancel as a form', '/v1/jobs/{id}/cancel', 'POST', `/v1/jobs/${long.json.id}/cancel`,
    { body: 'a=b', type: 'application/x-www-form-urlencoded' }, 415);
  await expectRoute('no such job', '/v1/jobs/{id}', 'GET', '/v1/jobs/999999', {}, 404);
  await expectRoute('no such events', '/v1/jobs/{id}/events', 'GET', '/v1/jobs/999999/events', {}, 404);

  // 4. Errors of submission.
  await expectRoute('invalid', '/v1/jobs', 'POST', '/v1/jobs', { body: { flow: { mach: 5 } } }, 422);
  await expectRoute('malformed', '/v1/jobs', 'POST', '/v1/jobs', { body: '{"kind":' }, 400);
  await expectRoute('wrong type', '/v1/jobs', 'POST', '/v1/jobs', { body: 'kind=steady', type: 'text/plain' }, 415);
  await expectRoute('too large', '/v1/jobs', 'POST', '/v1/jobs', { body: 'x'.repeat(health.json.limits.max_body_bytes + 10) }, 413);

  // 5. Synchronous calculations.
  await expectRoute('run', '/v1/run', 'POST', '/v1/run', { body: theodorsen(1.0, 6.0) }, 200);
  await expectRoute('run euler', '/v1/run', 'POST', '/v1/run', { body: { kind: 'response' } }, 422);
  if (health.json.scaling) {
    // Each operation has its own path with a typed request and answer (no /v1/scaling/{operation}).
    const ops = await expectRoute('scaling operations', '/v1/scaling', 'GET', '/v1/scaling', {}, 200);
    const declared = Object.keys(spec.paths).filter((p) => p.startsWith('/v1/scaling/')).map((p) => p.slice(12));
    check('scaling operations as in the spec', isDeepStrictEqual([...ops.json.operations].sort(), [...declared].sort()),
      `server ${ops.json.operations} vs spec ${declared}`);
    /// The request must satisfy the spec's request schema, and the answer its answer schema.
    const requestValid = (path, body) => {
      const v = ajv.compile({
        $ref: `openapi.json#/paths/${escape(path)}/post/requestBody/content/${escape('application/json')}/schema` });
      return [v(body), v.errors];
    };
    const scale = async (name, path, body, status = 200) => {
      if (status === 200) {
        const [ok, errors] = requestValid(path, body);
        check(`${name}: request fits the schema`, ok, JSON.stringify(errors?.slice(0, 3)));
      }
      return expectRoute(name, path, 'POST', path, { body }, status);
    };
    // Every worked example of the scaling module and every preset's request answers through the API.
    const examples = join(here, '..', 'examples');
    for (const file of readdirSync(examples).filter((f) => f.startsWith('scaling_') && f.endsWith('.json'))) {
      const ex = JSON.parse(readFileSync(join(examples, file), 'utf8'));
      if (!ex.path || !ex.request) continue;
      await scale(`example ${file}`, ex.path, ex.request);
    }
    const presets = await scale('scaling presets', '/v1/scaling/presets', {});
    for (const p of presets.json.presets) {
      await scale(`preset ${p.name} as its request`, `/v1/scaling/${p.operation}`, p.request);
      await scale(`preset ${p.name} by name`, `/v1/scaling/${p.operation}`, { preset: p.name });
    }
    await scale('scaling ratios', '/v1/scaling/ratios', { length_ratio: 0.1667, velocity_ratio: 1, density_ratio: 1 });
    await scale('scaling ratios, primary', '/v1/scaling/ratios', { n_L: 0.5, n_M: 0.125, n_T: 0.5 });
    await scale('scaling ratios, conditions with quantities', '/v1/scaling/ratios', {
      model: { chord: { value: 15.6, unit: 'in' }, speed_m_s: 60, altitude_ft: 0 },
      full_scale: { chord_ft: 10, speed_kt: 400, density_kg_m3: 1.0 },
    });
    await scale('scaling atmosphere, a list', '/v1/scaling/atmosphere', { altitude_ft: [0, 10000, 36089], temperature_offset_k: 5 });
    await scale('scaling atmosphere, geometric', '/v1/scaling/atmosphere', { geometric_altitude_m: 11000 });
    // What the server refuses the schema refuses too.
    for (const [name, path, body] of [
      ['an unknown field', '/v1/scaling/ratios', { length_ratio: 0.5, warp: 1 }],
      ['a non-number', '/v1/scaling/ratios', { length_ratio: 'big' }],
      ['a negative ratio', '/v1/scaling/ratios', { length_ratio: -1, velocity_ratio: 1, density_ratio: 1 }],
      ['an unknown unit', '/v1/scaling/groups', { wing: { chord_furlong: 1 } }],
      ['a quantity without its unit', '/v1/scaling/atmosphere', { altitude: { value: 3 } }],
    ]) {
      await scale(`scaling refuses ${name}`, path, body, 422);
      check(`the request schema refuses ${name}`, !requestValid(path, body)[0]);
    }
    const unknown = await call('POST', '/v1/scaling/warp', { body: {} });
    check('scaling unknown: 404', unknown.res.status === 404, String(unknown.res.status));
    const problem = ajv.compile({ $ref: 'openapi.json#/components/schemas/Problem' });
    check('scaling unknown: a problem document', problem(unknown.json), JSON.stringify(problem.errors));
  }
} finally {
  child.kill('SIGTERM');
  await new Promise((ok) => child.on('exit', ok));
  rmSync(root, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
