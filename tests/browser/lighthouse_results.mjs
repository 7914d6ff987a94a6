// Lighthouse's performance audit of the results page on a fig4 Euler closed loop (coarse mesh), against
// a real `flutterlab serve` with Debian's Chromium: the median of 3 runs must score at least 90 with a
// total blocking time under 200 ms. Lighthouse's default settings (a phone, simulated throttling: 4x
// slower CPU, 150 ms round trips, 1.6 Mbit/s). The machine this runs on is shared and noisy, so
// each metric is the median of the runs, and the spread is written beside it.
//
// Writes into FLUTTERLAB_ARTIFACTS (build/test-artifacts/browser):
//   lighthouse-results.json       the median run's whole Lighthouse report
//   lighthouse-results-N.json     every run's report (N = 1, 2, 3)
//   lighthouse-results.txt        one line: performance, TBT, the other metrics, spread, load average
//   lighthouse-results-desktop.json  one run with Lighthouse's desktop settings (a 1350 x 940 screen,
//                                 where more plots are on the first screen; reported, not required)
//
// Environment: as harness.mjs, LIGHTHOUSE_RUNS (3) and LIGHTHOUSE_DESKTOP_RUNS (1).
//   node lighthouse_results.mjs            (from tests/browser, after scripts/build)
import { mkdirSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join } from 'node:path';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import * as chromeLauncher from 'chrome-launcher';
import { startServer, submitAndWait, ARTIFACTS } from './harness.mjs';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const RUNS = Number(process.env.LIGHTHOUSE_RUNS || 3);
const DESKTOP_RUNS = Number(process.env.LIGHTHOUSE_DESKTOP_RUNS ?? 1);
const MIN_SCORE = 90;
const MAX_TBT_MS = 200;

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor((s.length - 1) / 2)]; };
const load = () => loadavg().map((v) => v.toFixed(2)).join(' ');

async function audit(url, config = undefined) {
  const chrome = await chromeLauncher.launch({
    chromePath: CHROMIUM,
    chromeFlags: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'],
  });
  try {
    const answer = await lighthouse(url, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance'] }, config);
    return answer.lhr;
  } finally {
    await chrome.kill();
  }
}

function metrics(lhr) {
  const a = lhr.audits;
  return {
    performance: Math.round(lhr.categories.performance.score * 100),
    tbt_ms: Math.round(a['total-blocking-time'].numericValue),
    fcp_ms: Math.round(a['first-contentful-paint'].numericValue),
    lcp_ms: Math.round(a['largest-contentful-paint'].numericValue),
    si_ms: Math.round(a['speed-index'].numericValue),
    cls: Number(a['cumulative-layout-shift'].numericValue.toFixed(3)),
    bytes: Math.round(a['total-byte-weight'].numericValue),
  };
}

mkdirSync(ARTIFACTS, { recursive: true });
const server = await startServer();
let failed = false;
try {
  const id = await submitAndWait(server.origin, { preset: 'fig4', overrides: { mesh: { preset: 'coarse' } } }, { timeoutS: 300 });
  const size = (await (await fetch(`${server.origin}/v1/jobs/${id}/result`)).text()).length;
  const url = `${server.origin}/results.html?job=${id}`;
  const runs = [];
  for (let k = 1; k <= RUNS; k++) {
    const before = load();
    const lhr = await audit(url);
    const m = { ...metrics(lhr), load_before: before, load_after: load() };
    if (lhr.runtimeError) m.runtime_error = lhr.runtimeError.message;
    runs.push({ lhr, m });
    writeFileSync(join(ARTIFACTS, `lighthouse-results-${k}.json`), JSON.stringify(lhr));
    console.log(`run ${k}: ${JSON.stringify(m)}`);
  }
  const pick = (key) => runs.map((r) => r.m[key]);
  const med = Object.fromEntries(['performance', 'tbt_ms', 'fcp_ms', 'lcp_ms', 'si_ms', 'cls'].map((key) => [key, median(pick(key))]));
  const spread = (key) => `${Math.min(...pick(key))}-${Math.max(...pick(key))}`;
  // The report kept whole: the run whose score is the median.
  const middle = [...runs].sort((p, q) => p.m.performance - q.m.performance)[Math.floor((runs.length - 1) / 2)];
  writeFileSync(join(ARTIFACTS, 'lighthouse-results.json'), JSON.stringify(middle.lhr));
  const line = `lighthouse results page (fig4 Euler, coarse mesh, result ${size} bytes, Lighthouse ${middle.lhr.lighthouseVersion}, ` +
    `${middle.lhr.configSettings.formFactor}, ${middle.lhr.configSettings.throttlingMethod}): ` +
    `performance ${med.performance} (runs ${pick('performance').join(', ')}; spread ${spread('performance')}), ` +
    `TBT ${med.tbt_ms} ms (runs ${pick('tbt_ms').join(', ')}; spread ${spread('tbt_ms')}), ` +
    `FCP ${med.fcp_ms} ms, LCP ${med.lcp_ms} ms, SI ${med.si_ms} ms, CLS ${med.cls} (medians); ` +
    `page bytes ${pick('bytes').join(', ')}; load average ${runs.map((r) => r.m.load_before).join(' | ')}`;
  let desktop = '';
  for (let k = 1; k <= DESKTOP_RUNS; k++) {
    const lhr = await audit(url, desktopConfig);
    const m = metrics(lhr);
    writeFileSync(join(ARTIFACTS, `lighthouse-results-desktop${DESKTOP_RUNS > 1 ? `-${k}` : ''}.json`), JSON.stringify(lhr));
    console.log(`desktop run ${k}: ${JSON.stringify(m)}`);
    desktop += `${desktop ? '; ' : ' | desktop (not required): '}performance ${m.performance}, TBT ${m.tbt_ms} ms, LCP ${m.lcp_ms} ms, CLS ${m.cls}`;
  }
  writeFileSync(join(ARTIFACTS, 'lighthouse-results.txt'), `${line}${desktop}\n`);
  console.log(line + desktop);
  if (med.performance < MIN_SCORE) { console.error(`FAIL: performance ${med.performance} < ${MIN_SCORE}`); failed = true; }
  if (med.tbt_ms >= MAX_TBT_MS) { console.error(`FAIL: total blocking time ${med.tbt_ms} ms >= ${MAX_TBT_MS} ms`); failed = true; }
  const errors = runs.filter((r) => r.m.runtime_error);
  if (errors.length) { console.error(`FAIL: Lighthouse runtime errors: ${errors.map((r) => r.m.runtime_error).join('; ')}`); failed = true; }
} finally {
  await server.stop();
}
console.log(failed ? '0 passed, 1 failed' : '1 passed, 0 failed');
process.exit(failed ? 1 : 0);
