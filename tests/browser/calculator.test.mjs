// The scaling calculator in headless Chromium against a real `flutterlab serve`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, openBrowser, foreignRequests, screenshot } from './harness.mjs';

let server; let b;
before(async () => {
  server = await startServer();
  b = await openBrowser();
});
after(async () => {
  await b?.browser.close();
  await server?.stop();
});

const value = (key) => b.page.locator(`[data-value="${key}"]`);

async function loadCalculator() {
  await b.page.goto(`${server.origin}/index.html`);
  await b.page.waitForSelector('body[data-ready="true"]');
}

test("the paper's worked example: 12.4 Hz -> 2.067 Hz, mass x216 (11.4 lb -> 2,462 lb), and 4.133 Hz with V_w = 2 V_m", async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await assert.doesNotReject(value('omega_alpha').filter({ hasText: /^2\.067$/ }).waitFor());
  assert.equal(await value('mass_factor').textContent(), '216');
  assert.equal(await value('mass').textContent(), '2,462');
  assert.equal(await b.page.locator('#s-omega_alpha').textContent(), '2.067');
  await screenshot(b.page, 'calculator-example-vw-eq-vm');

  await b.page.click('#example-2');
  await value('omega_alpha').filter({ hasText: /^4\.133$/ }).waitFor();
  assert.equal(await value('mass_factor').textContent(), '216', 'the mass ratio does not depend on the speed ratio');
  await screenshot(b.page, 'calculator-example-vw-eq-2vm');
});

test("the hinge box marks a run at another Mach number or Ubar than the full-scale condition", async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await value('omega_alpha').filter({ hasText: /^2\.067$/ }).waitFor();
  // The worked example flies at 100 ft/s: with a = 1100 ft/s (M 0.09) a Ch from a run at M 0.85
  // does not hold there. Without a speed of sound the page says the Mach number is not checked.
  await b.page.fill('#h-run_mach', '0.85');
  await b.page.locator('#hinge-banner', { hasText: 'not checked' }).waitFor();
  await b.page.fill('#w-sound', '1100');
  await b.page.locator('#hinge-out[data-mismatch="true"]').waitFor();
  assert.match(await b.page.locator('#h-run_mach-err').textContent(), /not similar: the run is at Mach number 0\.85/);
  assert.match(await b.page.locator('#hinge-banner').textContent(), /Mismatch/);
  await screenshot(b.page, 'calculator-hinge-mach-mismatch');
  // Cleared, nothing is marked.
  await b.page.fill('#h-run_mach', '');
  await b.page.locator('#hinge-out[data-mismatch="false"]').waitFor();
  assert.equal((await b.page.locator('#h-run_mach-err').textContent()).trim(), '');
});

test('the inputs live in the URL: opening the address again gives the same answers', async () => {
  await loadCalculator();
  await b.page.click('#example-2');
  await value('omega_alpha').filter({ hasText: /^4\.133$/ }).waitFor();
  await b.page.waitForFunction(() => location.search.includes('w-speed=200'));
  const shared = b.page.url();
  const other = await b.context.newPage();
  await other.goto(shared);
  await other.locator('[data-value="omega_alpha"]').filter({ hasText: /^4\.133$/ }).waitFor();
  assert.equal(await other.locator('#m-mass').inputValue(), '11.4');
  await other.close();
});

test('typing updates the results without a submit (debounced API calls)', async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await value('omega_alpha').filter({ hasText: /^2\.067$/ }).waitFor();
  await b.page.fill('#m-omega_alpha', '24.8');
  await value('omega_alpha').filter({ hasText: /^4\.133$/ }).waitFor();
});

test("a negative model chord shows the API's own message at the chord field", async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await value('omega_alpha').filter({ hasText: /^2\.067$/ }).waitFor();
  await b.page.fill('#m-chord', '-15.6');
  const slot = b.page.locator('#m-chord-err');
  await slot.filter({ hasText: /\S/ }).waitFor();
  const shown = (await slot.textContent()).trim();
  assert.equal(await b.page.getAttribute('#m-chord', 'aria-invalid'), 'true');
  assert.equal(await b.page.locator('#w-span-err').textContent(), '', 'no other field is blamed');
  // The same request sent straight to the API answers a problem naming a field, with this message.
  const sent = b.posts.filter((p) => p.url.includes('/v1/scaling/')).at(-1);
  const r = await fetch(sent.url, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: sent.body });
  assert.ok(r.status >= 400 && r.status < 500, `the API refuses it (status ${r.status})`);
  const problem = await r.json();
  const messages = [problem.message, problem.detail, ...(problem.errors || []).map((e) => e.message)].filter(Boolean);
  assert.ok(messages.includes(shown), `shown "${shown}" is one of the API's messages ${JSON.stringify(messages)}`);
  await screenshot(b.page, 'calculator-invalid-chord');
});

test("a full-scale speed that is not a number shows the API's message at that field only", async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await value('omega_alpha').filter({ hasText: /^2\.067$/ }).waitFor();
  await b.page.fill('#w-speed', 'fast');
  const slot = b.page.locator('#w-speed-err');
  await slot.filter({ hasText: /\S/ }).waitFor();
  assert.equal(await b.page.getAttribute('#w-speed', 'aria-invalid'), 'true');
  const blamed = await b.page.locator('#inputs .field-error').evaluateAll((ns) => ns.filter((n) => n.textContent.trim()).map((n) => n.id));
  assert.deepEqual(blamed, ['w-speed-err']);
  const sent = b.posts.filter((p) => p.url.endsWith('/v1/scaling/ratios')).at(-1);
  assert.equal(JSON.parse(sent.body).full_scale.speed_ft_s, 'fast', 'the page sends what was typed; the server judges it');
});

test('the groups side by side mark a mismatch and explain it: doubling the speed at the same speed of sound doubles Mach', async () => {
  await loadCalculator();
  await b.page.click('#example-2');
  await value('omega_alpha').filter({ hasText: /^4\.133$/ }).waitFor();
  await b.page.fill('#m-sound', '1116.45');
  await b.page.fill('#w-sound', '1116.45');
  const mach = b.page.locator('#groups tr[data-group="mach"].mismatch');
  await mach.waitFor();
  assert.match(await mach.locator('.tag').textContent(), /mismatch/);
  assert.ok((await mach.locator('td').nth(3).textContent()).trim().length > 10, 'the consequence is explained');
  const [m, w] = await mach.locator('td.num').allTextContents();
  assert.ok(Math.abs(Number(w) / Number(m) - 2) < 1e-3, `Mach ${m} -> ${w}`);
  assert.equal(await b.page.locator('#groups tr[data-group="ubar"] .tag').textContent(), 'match', 'Ubar is kept by the scaling');
  await screenshot(b.page, 'calculator-groups-mach-mismatch');
});

test('switching to SI converts the typed values: the same wing gives 1,117 kg at full scale, still x216', async () => {
  await loadCalculator();
  await b.page.click('#example-1');
  await value('mass').filter({ hasText: /^2,462$/ }).waitFor();
  await b.page.check('input[name="system"][value="SI"]');
  await value('mass').filter({ hasText: /^1,117$/ }).waitFor();
  assert.equal(await b.page.locator('#u-mass').inputValue(), 'kg');
  assert.equal(Number(await b.page.locator('#m-chord').inputValue()), 0.39624, '15.6 in = 0.39624 m');
  assert.equal(await value('mass_factor').textContent(), '216');
  assert.equal(await value('omega_alpha').textContent(), '2.067');
});

test("every request the calculator made went to the server's own origin", () => {
  assert.ok(b.requests.length > 5, `requests recorded: ${b.requests.length}`);
  assert.ok(b.requests.some((u) => u.includes('/vendor/uplot/') || u.includes('/v1/scaling/')));
  assert.deepEqual(foreignRequests(b.requests, server.origin), []);
  assert.deepEqual(b.consoleErrors.filter((e) => !/status of 4\d\d/.test(e)), []);
});
