// The results page's views in headless Chromium against a real `flutterlab serve`: V-g and V-f of a
// flutter result from the views its tables declare, the flutter point at the summary's flutter_ubar,
// a CSV per table, summary figures with their meaning and unit, both results' tables in compare
// mode, PNG and SVG export of a plot, and no horizontal scrolling at phone width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { startServer, openBrowser, foreignRequests, screenshot, submitAndWait, drawAll, ARTIFACTS } from './harness.mjs';

let server; let b; let flutter; let flutterResult; let locked;
const post = (doc) => submitAndWait(server.origin, doc);
const result = async (id) => (await fetch(`${server.origin}/v1/jobs/${id}/result`)).json();

before(async () => {
  server = await startServer();
  b = await openBrowser();
  flutter = await post({ preset: 'open_loop_64a006', overrides: { kind: 'flutter', flow: { aero_model: 'theodorsen' } } });
  flutterResult = await result(flutter);
  locked = await post({ preset: 'open_loop_64a006', overrides: { kind: 'flutter', flow: { aero_model: 'theodorsen' }, structure: { flap: 'locked' } } });
});
after(async () => {
  await b?.browser.close();
  await server?.stop();
});

async function open(query) {
  await b.page.goto(`${server.origin}/results.html?${query}`);
  await drawAll(b.page);
}

test('a Theodorsen flutter result draws V-g and V-f, one series per mode, with the flutter point at flutter_ubar', async () => {
  await open(`job=${flutter}`);
  const modes = new Set(flutterResult.tables.v_g.rows.map((r) => r[flutterResult.tables.v_g.columns.indexOf('mode')]));
  assert.ok(modes.size >= 2, 'the p-k table has several modes');
  const vg = b.page.locator('[data-table-plot="v_g"] .plot', { hasText: 'V-g (p-k)' });
  const vf = b.page.locator('[data-table-plot="v_g"] .plot', { hasText: 'V-f (p-k)' });
  assert.equal(await vg.getAttribute('data-series'), String(modes.size), 'a series per mode');
  assert.equal(await vf.getAttribute('data-series'), String(modes.size));
  assert.equal(Number(await vg.getAttribute('data-points')), flutterResult.tables.v_g.rows.length, 'every p-k point drawn');
  const flutterMark = (marks) => JSON.parse(marks).find((m) => m.label === 'flutter');
  const gMark = flutterMark(await vg.getAttribute('data-marks'));
  assert.equal(gMark.x, flutterResult.summary.flutter_ubar, 'V-g: the flutter point at the summary flutter_ubar');
  assert.equal(gMark.y, 0, 'at zero damping');
  const fMark = flutterMark(await vf.getAttribute('data-marks'));
  assert.equal(fMark.x, flutterResult.summary.flutter_ubar);
  assert.equal(fMark.y, flutterResult.summary.flutter_frequency_ratio, 'V-f: at the flutter frequency');
  // The x axis is Ubar (not the mode index): the axis label says so.
  assert.match(await vg.getAttribute('data-x-label'), /^Ubar/);
  assert.equal(await vg.getAttribute('data-y-label'), 'damping g');
  assert.equal(await b.page.locator('[data-table-plot="k_method"] .plot', { hasText: 'V-g (k-method)' }).count(), 1);
  await screenshot(b.page, 'results-flutter-vg');
});

test('a CSV per table from the page, not the API\'s "ask for ?table=NAME"', async () => {
  await open(`job=${flutter}`);
  assert.equal(await b.page.locator('#csv-history').count(), 0, 'no history CSV for a result without histories');
  const [dl] = await Promise.all([b.page.waitForEvent('download'), b.page.click('#downloads button.csv-table[data-table="v_g"]')]);
  const text = readFileSync(await dl.path(), 'utf8');
  const lines = text.trim().split('\n');
  assert.equal(lines[0], flutterResult.tables.v_g.columns.join(','));
  assert.equal(lines.length, 1 + flutterResult.tables.v_g.rows.length);
  assert.equal(dl.suggestedFilename(), `v_g-${flutter}.csv`);
});

test('summary figures show their meaning and unit from GET /v1/summary-fields', async () => {
  const fields = (await (await fetch(`${server.origin}/v1/summary-fields`)).json()).fields;
  const ubar = fields.find((f) => f.name === 'flutter_ubar');
  await open(`job=${flutter}`);
  const row = b.page.locator('#summary tbody tr[data-key="flutter_ubar"]');
  assert.equal(await row.locator('.figure-name').textContent(), ubar.description);
  assert.match(await row.locator('td').first().textContent(), new RegExp(`${ubar.unit}$`));
  for (const key of Object.keys(flutterResult.summary)) {
    assert.equal(await b.page.locator(`#summary tbody tr[data-key="${key}"] .figure-name`).count(), 1, `${key} has a description`);
  }
});

test('compare mode shows both results\' tables and overlays B on the V-g plot', async () => {
  await open(`job=${flutter}&compare=${locked}`);
  assert.ok(await b.page.locator('#tables details[data-result="A"][data-table="v_g"]').count() === 1);
  assert.ok(await b.page.locator('#tables details[data-result="B"][data-table="v_g"]').count() === 1);
  const lockedResult = await result(locked);
  const modes = (r) => new Set(r.tables.v_g.rows.map((x) => x[0])).size;
  const vg = b.page.locator('[data-table-plot="v_g"] .plot', { hasText: 'V-g (p-k)' });
  assert.equal(Number(await vg.getAttribute('data-series')), modes(flutterResult) + modes(lockedResult));
});

test('PNG export of a panel is a PNG of the panel\'s size; SVG export is an SVG with its series', async () => {
  await open(`job=${flutter}`);
  const plot = b.page.locator('[data-table-plot="v_g"] .plot').first();
  const canvas = plot.locator('canvas').first();
  const size = await canvas.evaluate((c) => ({ w: c.width, h: c.height }));
  const [png] = await Promise.all([b.page.waitForEvent('download'), plot.locator('button.export-png').click()]);
  const bytes = readFileSync(await png.path());
  assert.ok(bytes.length > 1000, `a non-empty PNG (${bytes.length} bytes)`);
  assert.deepEqual([...bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'the PNG signature');
  assert.equal(bytes.readUInt32BE(16), size.w, 'width of the panel');
  assert.equal(bytes.readUInt32BE(20), size.h, 'height of the panel');
  const [svg] = await Promise.all([b.page.waitForEvent('download'), plot.locator('button.export-svg').click()]);
  const text = readFileSync(await svg.path(), 'utf8');
  assert.match(text, /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  assert.ok((text.match(/<path /g) || []).length >= 2, 'a path per mode');
  assert.match(text, /V-g \(p-k\)/);
});

// A log axis spanning less than a decade: uPlot passes null for the ticks it leaves unlabelled (the
// tick labeller threw on them, and the plot was never drawn).
test('a response that grows into a limit cycle draws its pitch amplitude per cycle on a log axis, the limit cycle marked', async () => {
  const id = await post({ preset: 'open_loop_0012', overrides: { flow: { aero_model: 'euler' }, mesh: { preset: 'coarse' }, speed: { ubar: 4 },
    numerics: { steps_per_tbar: 20, min_steps_per_cycle: 0 } } });
  const r = await result(id);
  assert.equal(r.summary.limit_cycle, true);
  const errors = [];
  const onError = (e) => errors.push(String(e));
  b.page.on('pageerror', onError);
  try {
    await open(`job=${id}`);
    const plot = b.page.locator('[data-table-plot="pitch_cycles"] .plot');
    await plot.scrollIntoViewIfNeeded();
    await b.page.locator('[data-table-plot="pitch_cycles"] .plot canvas').first().waitFor();
    assert.equal(Number(await plot.getAttribute('data-points')), r.tables.pitch_cycles.rows.length, 'every cycle drawn');
    const mark = JSON.parse(await plot.getAttribute('data-marks')).find((m) => m.label === 'limit cycle');
    assert.equal(mark.y, r.summary.limit_cycle_alpha_amplitude_deg, 'the limit cycle at its amplitude');
    assert.deepEqual(errors, []);
  } finally {
    b.page.off('pageerror', onError);
  }
});

// A flutter search whose trial grew into a limit cycle: the trials' limit-cycle amplitude against
// Ubar, a column null but for that trial, drawn with the flutter point marked.
test('a flutter search draws the limit-cycle amplitude of its trials against Ubar', async () => {
  const id = await post({ preset: 'open_loop_0012', overrides: { kind: 'flutter', flow: { aero_model: 'euler' }, mesh: { preset: 'coarse' },
    speed: { ubar: 4 }, timeline: { stop_alpha_deg: 20 }, numerics: { steps_per_tbar: 20, min_steps_per_cycle: 0 } } });
  const r = await result(id);
  const t = r.tables.trials;
  const k = t.views.findIndex((v) => v.title.startsWith('Limit-cycle amplitude'));
  assert.ok(k >= 0, 'the view is declared');
  const amplitudes = t.rows.map((row) => row[t.columns.indexOf('limit_cycle_alpha_amplitude_deg')]).filter((a) => a !== null);
  assert.ok(amplitudes.length >= 1 && amplitudes.every((a) => a > 5 && a < 15), `amplitudes ${amplitudes}`);
  const errors = [];
  const onError = (e) => errors.push(String(e));
  b.page.on('pageerror', onError);
  try {
    await open(`job=${id}`);
    const cell = b.page.locator(`[data-table-plot="trials"][data-view="${k}"]`);
    await cell.scrollIntoViewIfNeeded();
    await cell.locator('.plot canvas').first().waitFor();
    const marks = JSON.parse(await cell.locator('.plot').getAttribute('data-marks'));
    assert.ok(marks.some((m) => m.label === 'flutter'), 'the flutter point marked');
    assert.deepEqual(errors, []);
  } finally {
    b.page.off('pageerror', onError);
  }
});

test('a coarse Euler response: Cp(x/c) with the hinge line and a time slider, a Mach contour picture with a colour bar', async () => {
  const id = await post({ preset: 'fig6', overrides: { kind: 'response', mesh: { preset: 'coarse' }, numerics: { max_iterations: 200 },
    timeline: { tbar_end: 0.3 }, output: { surface_every_tbar: 0.05, field_snapshots_tbar: [0.1, 0.25] } } });
  const r = await result(id);
  const frames = [...new Set(r.tables.surface_history.rows.map((x) => x[0]))];
  assert.ok(frames.length >= 5, `surface frames ${frames.length}`);
  assert.equal(r.fields.length, 2);
  await open(`job=${id}`);
  const plot = () => b.page.locator('[data-table-plot="surface_history"] .plot');
  const marks = JSON.parse(await plot().getAttribute('data-marks'));
  const hinge = marks.find((m) => m.label === 'hinge');
  assert.equal(hinge.x, r.summary.hinge_x_over_c, 'the hinge line at the summary hinge_x_over_c');
  assert.equal(hinge.y, null, 'a vertical line');
  assert.equal(Number(await plot().getAttribute('data-series')), 2, 'upper and lower surface');
  const before = { frame: await plot().getAttribute('data-frame'), y: await plot().getAttribute('data-first-y') };
  assert.equal(Number(before.frame), frames[0]);
  await b.page.locator('.frame-slider').fill(String(frames.length - 1));
  const after = { frame: await plot().getAttribute('data-frame'), y: await plot().getAttribute('data-first-y') };
  assert.equal(Number(after.frame), frames[frames.length - 1], 'the slider moves the frame');
  assert.notEqual(after.y, before.y, 'and the curve');
  const field = b.page.locator('#fields .field-plot');
  assert.equal(await field.locator('canvas.field').count(), 1);
  assert.equal(await field.locator('canvas.colorbar').count(), 1, 'a colour bar');
  const machs = r.fields[0].mach.filter((m) => m !== null);
  assert.ok(Number(await field.getAttribute('data-min')) <= Math.min(...machs));
  assert.ok(Number(await field.getAttribute('data-max')) >= Math.max(...machs));
  await screenshot(b.page, 'results-euler-flow');
});

test("a closed loop in the paper's layout: the learning end, the perturbation, the half-decay interval marked, the paper's figures for fig4", async () => {
  const id = await post({ preset: 'fig4', overrides: { mesh: { preset: 'coarse' } } });
  const r = await result(id);
  const presets = (await (await fetch(`${server.origin}/v1/presets`)).json()).presets;
  const paper = presets.find((p) => p.name === 'fig4').paper;
  await open(`job=${id}`);
  const panels = await b.page.locator('#plots [data-panel]').evaluateAll((cells) => cells.map((c) => c.dataset.panel));
  assert.deepEqual(panels.slice(0, 5), ['alpha', 'xi', 'beta', 'ch', 'power'], 'pitch, plunge, flap with command, hinge moment, power');
  const marksOf = async (panel) => JSON.parse(await b.page.locator(`#plots [data-panel="${panel}"] .plot`).getAttribute('data-marks'));
  const alpha = await marksOf('alpha');
  const at = (marks, label) => marks.find((m) => m.label.startsWith(label));
  assert.equal(at(alpha, 'learning end').x, r.summary.learning_end_tbar);
  assert.equal(at(alpha, 'perturbation').x, r.summary.perturbation_tbar);
  assert.equal(at(alpha, 'half-decay start').x, r.summary.tbar_half_start);
  assert.equal(at(alpha, 'half-decay end').x, r.summary.tbar_half_end);
  assert.equal(at(alpha, 'the paper: tbar half end').x, 28, "the paper's averaging interval ends at tbar 28");
  const power = await marksOf('power');
  assert.equal(at(power, 'learning end').x, r.summary.learning_end_tbar);
  assert.equal(at(power, 'average over the half-decay interval').y, r.summary.average_power_coefficient);
  assert.equal(at(power, 'at τ̄').x, r.case.timeline.power_at_tbar);
  assert.equal(at(power, 'at τ̄').y, r.summary.power_coefficient_at_tbar);
  assert.equal(await b.page.locator('#plots [data-panel="power"] .plot').getAttribute('data-y-label'), 'C_P power', 'not "Cp"');
  // The paper's published figures beside this run's.
  assert.equal(await b.page.locator('#paper').isVisible(), true);
  assert.equal(await b.page.locator('#paper-table tbody tr').count(), paper.length);
  assert.equal(await b.page.locator('#paper-table tr[data-key="tbar_half_end"] td').first().textContent(), '28');
  assert.equal(await b.page.locator('#paper-table tr[data-key="suppressed"] td').nth(1).textContent(), 'yes');
  // "At tbar" figures say which tbar.
  assert.match(await b.page.locator('#summary tr[data-key="power_coefficient_at_tbar"] .figure-at').textContent(),
    new RegExp(`τ̄ = ${r.case.timeline.power_at_tbar}`));
  await screenshot(b.page, 'results-closed-loop-paper-layout');
});

// The page fetches what the panels on the screen need: the summary part first, each table's rows
// when a view of it comes near the screen, the histories once for all the history panels, a table's
// rows for its list when it is opened; never the whole result (that is the JSON download's).
test('a fig4 Euler result loads its parts on demand, and still shows the histories, the surface Cp slider and a table', async () => {
  const id = await post({ preset: 'fig4', overrides: { mesh: { preset: 'coarse' } } });
  const r = await result(id);
  const context = await b.browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page = await context.newPage();
  const asked = [];
  page.on('request', (q) => { const u = new URL(q.url()); if (u.pathname === `/v1/jobs/${id}/result`) asked.push(u.search); });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  try {
    await page.goto(`${server.origin}/results.html?job=${id}`);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForLoadState('networkidle');
    assert.equal(asked[0], '?part=summary', 'the summary part first');
    assert.ok(!asked.includes(''), `never the whole result (asked: ${asked.join(' ')})`);
    assert.ok(!asked.includes('?part=history'), 'the histories are not fetched before their panels are near the screen');
    const alpha = page.locator('#plots [data-panel="alpha"]');
    assert.equal(await alpha.getAttribute('data-lazy'), 'pending', 'the pitch panel waits below the first screen');
    const before = await page.evaluate(() => document.querySelector('#plots-section').getBoundingClientRect().top);
    assert.ok(before > 900, `the history panels start below the first screen (${before} px)`);

    // The histories: scrolled to, fetched once for every panel, drawn with every sample.
    await alpha.scrollIntoViewIfNeeded();
    await page.locator('#plots [data-panel="alpha"][data-lazy="drawn"] .plot').waitFor();
    assert.equal(Number(await alpha.locator('.plot').getAttribute('data-points')), r.history.tbar.length);
    await page.locator('#plots [data-panel="power"]').scrollIntoViewIfNeeded();
    await page.locator('#plots [data-panel="power"][data-lazy="drawn"] .plot').waitFor();
    assert.equal(asked.filter((q) => q === '?part=history').length, 1, 'the histories fetched once for all panels');

    // The surface pressure: the slider moves the frame and the curve.
    const surface = page.locator('[data-table-plot="surface_history"]');
    await surface.scrollIntoViewIfNeeded();
    await page.locator('[data-table-plot="surface_history"][data-lazy="drawn"] .plot').waitFor();
    assert.ok(asked.includes('?part=table&table=surface_history'));
    assert.ok(asked.includes('?part=table&table=shocks'), "the shocks' table for the frame's shock marks");
    const plot = surface.locator('.plot');
    const frames = [...new Set(r.tables.surface_history.rows.map((x) => x[0]))];
    const first = { frame: await plot.getAttribute('data-frame'), y: await plot.getAttribute('data-first-y') };
    assert.equal(Number(first.frame), frames[0]);
    await surface.locator('.frame-slider').fill(String(frames.length - 1));
    assert.equal(Number(await plot.getAttribute('data-frame')), frames[frames.length - 1], 'the slider moves the frame');
    assert.notEqual(await plot.getAttribute('data-first-y'), first.y, 'and the curve');
    assert.match(await surface.locator('.frame-readout').textContent(), /α/, 'the pitch angle at the frame');

    // A table's rows when it is opened.
    const shocks = page.locator('#tables details[data-table="shocks"]');
    await shocks.locator('summary').click();
    await page.locator('#tables details[data-table="shocks"][data-filled="true"]').waitFor();
    assert.equal(await shocks.locator('tbody tr').count(), Math.min(500, r.tables.shocks.rows.length));
    assert.equal(await shocks.locator('tbody tr').first().locator('td').count(), r.tables.shocks.columns.length);

    // Everything else is still there once scrolled to; still nothing asked twice, nor the whole result.
    await drawAll(page);
    assert.ok(await page.locator('.plot').count() >= 14, 'every plot drawn');
    assert.equal(await page.locator('[data-lazy="failed"]').count(), 0);
    assert.ok(!asked.includes(''), 'never the whole result');
    assert.equal(asked.length, new Set(asked).size, `each part asked for once (${asked.join(' ')})`);
    await screenshot(page, 'results-fig4-euler-lazy');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

// Lighthouse's total blocking time, measured the same way in the page: the long tasks (over 50 ms)
// from the navigation until the page has drawn every plot (scrolled to each in turn), each counted
// beyond its first 50 ms. Kept in the artifacts (results-blocking-time.json); Lighthouse itself runs
// in browser.lighthouse_results (lighthouse_results.mjs).
test('a fig4 Euler result draws without blocking the page: total blocking time under 200 ms', async () => {
  const id = await post({ preset: 'fig4', overrides: { mesh: { preset: 'coarse' } } });
  const context = await b.browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: true });
  });
  await page.goto(`${server.origin}/results.html?job=${id}`);
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForLoadState('networkidle');
  const firstScreen = await page.evaluate(() => window.__longTasks.slice());
  await drawAll(page);
  const tasks = await page.evaluate(() => window.__longTasks);
  const plots = await page.locator('.plot').count();
  await context.close();
  const blocking = (ts) => ts.reduce((sum, d) => sum + Math.max(0, d - 50), 0);
  mkdirSync(ARTIFACTS, { recursive: true });
  writeFileSync(join(ARTIFACTS, 'results-blocking-time.json'),
    `${JSON.stringify({ case: 'fig4, mesh coarse', plots, first_screen_long_tasks_ms: firstScreen, first_screen_blocking_time_ms: blocking(firstScreen),
      long_tasks_ms: tasks, total_blocking_time_ms: blocking(tasks) }, null, 1)}\n`);
  assert.ok(plots >= 14, `the page drew its plots (${plots})`);
  assert.ok(blocking(tasks) < 200, `total blocking time ${blocking(tasks).toFixed(0)} ms (long tasks ${tasks.map((d) => d.toFixed(0)).join(', ')})`);
});

test('at 400 px no page scrolls sideways', async () => {
  await b.page.setViewportSize({ width: 400, height: 800 });
  try {
    for (const path of ['index.html', 'console.html', `results.html?job=${flutter}`]) {
      await b.page.goto(`${server.origin}/${path}`);
      if (path.startsWith('results')) await drawAll(b.page);
      else await b.page.waitForSelector('body[data-ready="true"]');
      const width = await b.page.evaluate(() => document.documentElement.scrollWidth);
      await screenshot(b.page, `phone-${path.split(/[.?]/)[0]}`);
      assert.ok(width <= 400, `${path}: scrollWidth ${width} > 400`);
    }
  } finally {
    await b.page.setViewportSize({ width: 1440, height: 900 });
  }
});

test("every request went to the server's own origin, and no page error", () => {
  assert.deepEqual(foreignRequests(b.requests, server.origin), []);
  assert.deepEqual(b.consoleErrors.filter((e) => !/status of 4\d\d/.test(e)), []);
});
