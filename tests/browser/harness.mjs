// The browser tests' fixture: a real `flutterlab serve` on an ephemeral loopback port with a fresh
// data folder, and Debian's headless Chromium driven by playwright-core. Every request the page
// makes is recorded so a test can check that all of them went to the server's own origin.
//
// Environment (set by tests/CMakeLists.txt; defaults for running by hand from the repository):
//   FLUTTERLAB            the flutterlab executable      (build/server/flutterlab)
//   FLUTTERLAB_WEB        the folder served at /         (web)
//   FLUTTERLAB_ARTIFACTS  where screenshots go           (build/test-artifacts/browser)
//   CHROMIUM              the browser                    (/usr/bin/chromium)
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync, existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const FLUTTERLAB = process.env.FLUTTERLAB || join(repo, 'build', 'server', 'flutterlab');
export const WEB_DIR = process.env.FLUTTERLAB_WEB || join(repo, 'web');
export const ARTIFACTS = process.env.FLUTTERLAB_ARTIFACTS || join(repo, 'build', 'test-artifacts', 'browser');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => ok(port)); });
  });
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Starts `flutterlab serve` and waits until it answers GET /v1/health. Returns {origin, stop, log}.
export async function startServer() {
  if (!existsSync(FLUTTERLAB)) throw new Error(`no flutterlab executable at ${FLUTTERLAB} (build first)`);
  if (!existsSync(join(WEB_DIR, 'vendor', 'uplot', 'uPlot.esm.js'))) {
    throw new Error(`${WEB_DIR}/vendor/uplot is missing: run \`npm ci && npm run build\` in web/ (scripts/build does)`);
  }
  const data = mkdtempSync(join(tmpdir(), 'flutterlab-browser-'));
  let lastError = null;
  for (let attempt = 0; attempt < 3; attempt++) {
    const port = await freePort();
    const child = spawn(FLUTTERLAB, ['serve', '--host', '127.0.0.1', '--port', String(port), '--data', data, '--web', WEB_DIR],
      { stdio: ['ignore', 'pipe', 'pipe'] });
    let log = '';
    child.stdout.on('data', (d) => { log += d; });
    child.stderr.on('data', (d) => { log += d; });
    let exited = null;
    child.on('exit', (code, signal) => { exited = { code, signal }; });
    const origin = `http://127.0.0.1:${port}`;
    const deadline = Date.now() + 20000;
    while (Date.now() < deadline && !exited) {
      try {
        const r = await fetch(`${origin}/v1/health`, { headers: { Connection: 'close' } });
        if (r.ok) {
          const stop = async () => {
            if (!exited) {
              child.kill('SIGTERM');
              for (let i = 0; i < 50 && !exited; i++) await sleep(100);
              if (!exited) child.kill('SIGKILL');
            }
            rmSync(data, { recursive: true, force: true });
          };
          return { origin, stop, log: () => log };
        }
      } catch { /* not listening yet */ }
      await sleep(100);
    }
    if (!exited) child.kill('SIGKILL');
    lastError = new Error(`flutterlab serve did not come up on ${origin}: ${exited ? `exited ${JSON.stringify(exited)}` : 'timeout'}\n${log}`);
  }
  rmSync(data, { recursive: true, force: true });
  throw lastError;
}

/// Launches headless Chromium with a laptop-sized page that records every request it makes.
export async function openBrowser() {
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'],
  });
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, acceptDownloads: true });
  const requests = [];
  const posts = [];
  const consoleErrors = [];
  context.on('request', (r) => {
    requests.push(r.url());
    if (r.method() === 'POST') posts.push({ url: r.url(), body: r.postData() });
  });
  context.setDefaultTimeout(60000);  // CI runs other suites beside these on 2 cores
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  return { browser, context, page, requests, posts, consoleErrors };
}

/// The requests that did not go to `origin` (data: and blob: URLs of the page's own making are
/// not network requests to anyone and are allowed; blob URLs must belong to the origin too).
export function foreignRequests(requests, origin) {
  return requests.filter((u) => {
    if (u.startsWith('data:')) return false;
    if (u.startsWith('blob:')) return !u.startsWith(`blob:${origin}/`);
    try { return new URL(u).origin !== origin; } catch { return true; }
  });
}

/// Submits a case (or {"preset", "overrides"}) to POST /v1/jobs and waits for it to finish; answers
/// the job id of a success and throws on any other end (with the job's error), or after `timeoutS`.
export async function submitAndWait(origin, doc, { timeoutS = 60 } = {}) {
  const r = await fetch(`${origin}/v1/jobs`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(doc) });
  if (r.status !== 202 && r.status !== 200) throw new Error(`submission answered ${r.status}: ${await r.text()}`);
  const job = await r.json();
  for (let i = 0; i < timeoutS * 10; i++) {
    const j = await (await fetch(`${origin}/v1/jobs/${job.id}`)).json();
    if (j.state === 'succeeded') return j.id;
    if (['failed', 'canceled'].includes(j.state)) throw new Error(`job ${j.id} ${j.state}: ${JSON.stringify(j.error)}`);
    await sleep(100);
  }
  throw new Error(`job ${job.id} did not finish in ${timeoutS} s`);
}

export async function screenshot(page, name) {
  mkdirSync(ARTIFACTS, { recursive: true });
  const file = join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}

/// The results page draws each plot when it comes near the screen: waits for the page, scrolls to
/// every panel not drawn yet until all are (`body[data-drawn]`), then back to the top.
export async function drawAll(page, { timeout = 60000 } = {}) {
  await page.waitForSelector('body[data-ready="true"]');
  const deadline = Date.now() + timeout;
  while (Date.now() < deadline) {
    const left = await page.evaluate(() => {
      const next = document.querySelector('#out [data-lazy="pending"]');
      if (next) next.scrollIntoView({ block: 'center' });
      return document.querySelectorAll('#out [data-lazy="pending"], #out [data-lazy="loading"]').length;
    });
    if (!left) {
      await page.waitForSelector('body[data-drawn="true"]');
      await page.evaluate(() => window.scrollTo(0, 0));
      return;
    }
    await sleep(25);
  }
  throw new Error('the results page did not draw every panel in time');
}
