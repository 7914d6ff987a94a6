// The job console and the results page in headless Chromium against a real `flutterlab serve`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startServer, openBrowser, foreignRequests, screenshot, submitAndWait, drawAll } from './harness.mjs';

let server; let b; let preset; let formPreset; let names; let allPresets;
before(async () => {
  server = await startServer();
  b = await openBrowser();
  // A short closed-loop case: the paper's closed-loop preset run with the Theodorsen model.
  const list = await (await fetch(`${server.origin}/v1/presets`)).json();
  const presets = Array.isArray(list) ? list : list.presets;
  preset = presets.find((p) => p.name === 'fig4') || presets.find((p) => p.case?.kind === 'closed_loop');
  names = presets.map((p) => p.name);
  allPresets = presets;
  formPreset = preset || presets[0];
});
after(async () => {
  await b?.browser.close();
  await server?.stop();
});

const field = (path) => b.page.locator(`[id="f-${path}"]`);
const errorOf = (path) => b.page.locator(`[id="err-${path}"]`);

async function openConsoleWith(presetName) {
  await b.page.goto(`${server.origin}/console.html`);
  await b.page.waitForSelector('body[data-ready="true"]');
  await b.page.selectOption('#preset', presetName);
  const chosen = allPresets.find((p) => p.name === presetName);
  assert.equal(await field('kind').inputValue(), chosen.case.kind, 'the form holds the preset');
}

test('the case form shows every field of GET /v1/case-fields with its unit and default', async () => {
  await openConsoleWith(formPreset.name);
  const fields = await (await fetch(`${server.origin}/v1/case-fields`)).json();
  const list = Array.isArray(fields) ? fields : fields.fields;
  assert.equal(await b.page.locator('#fields [data-path]').count(), list.length);
  const mu = list.find((f) => f.path === 'structure.mu');
  const hint = await b.page.locator('[id="hint-structure.mu"]').textContent();
  assert.match(hint, /default/);
  if (mu.unit) assert.ok(hint.includes(mu.unit));
});

test("an out-of-range mass ratio shows the API's message under structure.mu", async () => {
  await openConsoleWith(formPreset.name);
  await field('structure.mu').fill('-5');
  await b.page.click('#submit');
  await errorOf('structure.mu').filter({ hasText: /\S/ }).waitFor();
  const shown = (await errorOf('structure.mu').textContent()).trim();
  assert.equal(await field('structure.mu').getAttribute('aria-invalid'), 'true');
  const sent = b.posts.filter((p) => p.url.endsWith('/v1/jobs')).at(-1);
  const r = await fetch(sent.url, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: sent.body });
  assert.equal(r.status, 422);
  const problem = await r.json();
  const messages = [problem.message, problem.detail, ...(problem.errors || []).filter((e) => e.field === 'structure.mu').map((e) => e.message)];
  assert.ok(messages.includes(shown), `shown "${shown}" is one of the API's messages ${JSON.stringify(messages)}`);
  const blamed = await b.page.locator('#fields .field-error').evaluateAll((ns) => ns.filter((n) => n.textContent.trim()).map((n) => n.id));
  assert.deepEqual(blamed, ['err-structure.mu'], 'only the offending field is marked');
  await screenshot(b.page, 'console-invalid-mu');
});

test('a short Theodorsen closed-loop job from the console shows progress, finishes and draws its plots', async () => {
  assert.ok(preset, `a closed-loop preset exists among ${names}`);
  await openConsoleWith(preset.name);
  await field('flow.aero_model').selectOption('theodorsen');
  await field('timeline.tbar_end').fill('30');
  await b.page.click('#submit');
  await b.page.locator('#active-state[data-state="succeeded"]').waitFor({ timeout: 120000 });
  const events = Number(await b.page.locator('#active-progress').getAttribute('data-events'));
  assert.ok(events >= 1, `events received from the stream: ${events}`);
  assert.equal(await b.page.locator('#active-progress').evaluate((n) => n.value), 1);
  const id = (await b.page.locator('#active-id').textContent()).trim();
  await b.page.locator(`#jobs tr[data-job="${id}"][data-state="succeeded"]`).waitFor();
  await screenshot(b.page, 'console-closed-loop-succeeded');

  await b.page.click('#active-results');
  await drawAll(b.page);
  for (const panel of ['alpha', 'xi', 'beta', 'ch', 'power', 'sensor']) {
    const plot = b.page.locator(`[data-panel="${panel}"] .plot`);
    const points = Number(await plot.getAttribute('data-points'));
    assert.ok(points > 20, `panel ${panel} has ${points} points`);
  }
  assert.equal(await b.page.locator('[data-panel="beta"] .plot').getAttribute('data-series'), '2', 'beta and its command');
  assert.ok(await b.page.locator('#summary tbody tr[data-key="suppressed"]').count() === 1, 'the closed-loop summary');
  await screenshot(b.page, 'results-closed-loop-theodorsen');

  // Downloads: the histories as CSV (asked of the server with Accept: text/csv) and the JSON.
  const [csv] = await Promise.all([b.page.waitForEvent('download'), b.page.click('text=Download CSV')]);
  const csvText = readFileSync(await csv.path(), 'utf8');
  assert.match(csvText.split('\n')[0], /^tbar,/);
  assert.ok(csvText.split('\n').length > 20);
  const [js] = await Promise.all([b.page.waitForEvent('download'), b.page.click('text=Download JSON')]);
  const doc = JSON.parse(readFileSync(await js.path(), 'utf8'));
  assert.equal(doc.kind, 'closed_loop');
  assert.equal(doc.case.flow.aero_model, 'theodorsen');
});

test('two results overlaid: ticking two jobs and Compare draws both on every panel', async () => {
  assert.ok(preset, `a closed-loop preset exists among ${names}`);
  await openConsoleWith(preset.name);
  await field('flow.aero_model').selectOption('theodorsen');
  await field('timeline.tbar_end').fill('30');
  await field('actuator.beta_max_deg').fill('1');
  await b.page.click('#submit');
  await b.page.locator('#active-state[data-state="succeeded"]').waitFor({ timeout: 120000 });
  const second = (await b.page.locator('#active-id').textContent()).trim();
  await b.page.locator(`#jobs tr[data-job="${second}"][data-state="succeeded"]`).waitFor();
  const rows = b.page.locator('#jobs tr[data-state="succeeded"]');
  assert.ok(await rows.count() >= 2, 'the earlier job is listed too');
  await rows.nth(0).locator('input[type="checkbox"]').check();
  await rows.nth(1).locator('input[type="checkbox"]').check();
  await b.page.click('#compare');
  await drawAll(b.page);
  assert.match(b.page.url(), /compare=/);
  assert.equal(await b.page.locator('[data-panel="alpha"] .plot').getAttribute('data-series'), '2', 'alpha of A and of B');
  assert.equal(await b.page.locator('[data-panel="beta"] .plot').getAttribute('data-series'), '4', 'beta and command of A and of B');
  assert.equal(await b.page.locator('#summary thead th').count(), 3, 'summary columns A and B');
  await screenshot(b.page, 'results-compare-two');
});

test('a long steady Euler job shows intermediate progress from the event stream and is canceled from the console', async () => {
  const steady = 'naca0012_m080_a125';
  assert.ok(names.includes(steady), `preset ${steady} exists`);
  await openConsoleWith(steady);
  await field('numerics.max_iterations').fill('200000');
  await field('numerics.residual_drop_orders').fill('15');
  await b.page.click('#submit');
  await b.page.waitForFunction(() => {
    const bar = document.getElementById('active-progress');
    return bar.value > 0 && bar.value < 1 && Number(bar.dataset.events) >= 2;
  }, null, { timeout: 60000 });
  assert.match(await b.page.locator('#active-progress-text').textContent(), /%/);
  await screenshot(b.page, 'console-steady-running');
  await b.page.click('#cancel');
  await b.page.locator('#active-state[data-state="canceled"]').waitFor({ timeout: 60000 });
  const id = (await b.page.locator('#active-id').textContent()).trim();
  await b.page.locator(`#jobs tr[data-job="${id}"][data-state="canceled"]`).waitFor();
  const job = await (await fetch(`${server.origin}/v1/jobs/${id}`)).json();
  assert.equal(job.state, 'canceled');
});

test('a flutter sweep draws its flutter boundary and a suppression map its map (Theodorsen)', async () => {
  const submit = (doc) => submitAndWait(server.origin, doc);
  const sweep = await submit({ kind: 'flutter_sweep', flow: { aero_model: 'theodorsen' }, sweep: { mach: [0.5, 0.6, 0.7, 0.8] } });
  await b.page.goto(`${server.origin}/results.html?job=${sweep}`);
  await drawAll(b.page);
  const boundary = b.page.locator('[data-table-plot] .plot', { hasText: 'Flutter boundary' });
  assert.equal(await boundary.getAttribute('data-series'), '2', 'flutter and static divergence Ubar');
  assert.equal(await boundary.getAttribute('data-points'), '8', 'one flutter and one divergence Ubar per Mach');
  await screenshot(b.page, 'results-flutter-sweep');

  const mapCase = { ...preset.case, kind: 'suppression_map', timeline: { tbar_end: 20 },
    map: { ...preset.case.map, beta_max_deg: [1, 2, 3], aero_model: 'theodorsen' } };
  const map = await submit(mapCase);
  await b.page.goto(`${server.origin}/results.html?job=${map}`);
  await drawAll(b.page);
  const cells = Number(await b.page.locator('[data-table-plot="map"] .plot').getAttribute('data-points'));
  const expected = 3 * (preset.case.map?.sample_period_tau?.length || 1);
  assert.equal(cells, expected, 'one cell per (beta_max, sample period)');
  await screenshot(b.page, 'results-suppression-map');
});

test('from a finished fig4 job to the full-scale panel in two clicks, with the API\'s numbers', async () => {
  const r = await fetch(`${server.origin}/v1/jobs`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ preset: 'fig4', overrides: { 'flow.aero_model': 'theodorsen' } }) });
  const job = await r.json();
  for (let i = 0; i < 600; i++) {
    const j = await (await fetch(`${server.origin}/v1/jobs/${job.id}`)).json();
    if (j.state === 'succeeded') break;
    await new Promise((ok) => setTimeout(ok, 100));
  }
  // Click 1: the job's results link in the console's job list; click 2: the paper's condition.
  await b.page.goto(`${server.origin}/console.html`);
  await b.page.waitForSelector('body[data-ready="true"]');
  await b.page.locator(`#jobs tr[data-job="${job.id}"] a`, { hasText: 'results' }).click();
  await b.page.waitForSelector('body[data-ready="true"]');
  await b.page.locator('#full-scale:not([hidden])').waitFor();
  await b.page.click('#fs-paper');
  await b.page.locator('#full-scale[data-ready="true"]').waitFor();
  const api = await (await fetch(`${server.origin}/v1/jobs/${job.id}/full-scale`, { method: 'POST',
    headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ preset: 'paper' }) })).json();
  const shown = async (key) => Number(await b.page.locator(`#fs-table tr[data-key="${key}"]`).getAttribute('data-value'));
  assert.equal(await shown('peak-hinge-moment'), api.peaks.hinge_moment_n_m_per_m.value);
  assert.equal(await shown('average-power'), api.average_power.hp_per_ft);
  assert.equal(await b.page.locator('#fs-plots [data-fs-panel] .plot').count(), 2, 'hinge moment and power against seconds');
  assert.match(await b.page.locator('#fs-notes').textContent(), /against the paper's 0\.20/);
  await screenshot(b.page, 'results-full-scale');
});

test("a job's case goes back into the form, and the form's case can be edited as JSON", async () => {
  const r = await fetch(`${server.origin}/v1/jobs`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ kind: 'response', flow: { aero_model: 'theodorsen', mach: 0.42 }, speed: { ubar: 1.7 },
      timeline: { tbar_end: 2 }, label: 'reload me' }) });
  const job = await r.json();
  await b.page.goto(`${server.origin}/console.html`);
  await b.page.waitForSelector('body[data-ready="true"]');
  await b.page.locator(`#jobs tr[data-job="${job.id}"] button[data-edit]`).click();
  await b.page.locator('#form-banner', { hasText: `Loaded job ${job.id}` }).waitFor();
  assert.equal(await field('flow.mach').inputValue(), '0.42');
  assert.equal(await field('speed.ubar').inputValue(), '1.7');
  assert.equal(await b.page.locator('#job-label').inputValue(), 'reload me');
  // The JSON editor holds the same case; a change applied there reaches the form.
  await b.page.click('#json-editor summary');
  const doc = JSON.parse(await b.page.locator('#case-json').inputValue());
  assert.equal(doc.flow.mach, 0.42);
  doc.speed.ubar = 2.25;
  await b.page.fill('#case-json', JSON.stringify(doc));
  await b.page.click('#json-apply');
  assert.equal(await field('speed.ubar').inputValue(), '2.25');
  await b.page.fill('#case-json', '{"speed": ');
  await b.page.click('#json-apply');
  assert.match(await b.page.locator('#json-banner').textContent(), /Not JSON/);
});

test("every request the pages made went to the server's own origin", () => {
  assert.ok(b.requests.some((u) => u.includes('/v1/jobs')));
  assert.ok(b.requests.some((u) => u.includes('/vendor/uplot/uPlot.esm.js')));
  assert.deepEqual(foreignRequests(b.requests, server.origin), []);
  assert.deepEqual(b.consoleErrors.filter((e) => !/status of 4\d\d/.test(e)), []);
});
