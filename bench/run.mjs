/**
 * The browser half of `npm run bench` (issue 5): serves the repository (with the release build
 * in www/pkg) on a local port, runs the SWEEP-120 harness (bench/index.html) and the real page
 * (dist/index.html, or index.html at the root) in headless Chromium, and prints the table with
 * PASS/MISS beside each target.
 *
 *   node bench/run.mjs [--runs 15] [--loads 5] [--inputs 60] [--json out.json]
 *                      [--settings '{"tolerance":1e-7}']   (engine settings to try in SWEEP-120)
 *                      [--no-page]   (SWEEP-120 only, without the page measurements)
 *                      [--no-map]   (without MAP-200×200)  [--map-runs 5]
 *                      [--native criterion.log]   (criterion's output, for the native rows)
 *
 * The exact method's SWEEP-120 points are held to the native CLI's exact answer at the same ω
 * (target/release/vibromotor, or $VIBROMOTOR_CLI; `cargo build --release --bin vibromotor`).
 *
 * Build first (scripts/bench.sh does): `npm run build` (wasm-pack --release into www/pkg, then
 * dist/). Playwright comes from `playwright-core` (or `@playwright/test`) in
 * node_modules, or from the module path in $PLAYWRIGHT_CORE; the browser is /usr/bin/chromium
 * (or $CHROMIUM). The figures are printed, never asserted: the exit code says only whether the
 * benchmark ran.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { loadavg } from 'node:os';
import { gzipSync } from 'node:zlib';

import { option } from './options.mjs';
import { serve } from './serve.mjs';
import { measurePage } from './page.mjs';
import { measureMap, measureNativeMap } from './map.mjs';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../tests/chromium.mjs';

/** The tree to serve: this repository, or $BENCH_ROOT (a copy with another build). */
const ROOT = process.env.BENCH_ROOT ?? join(dirname(fileURLToPath(import.meta.url)), '..');
/**
 * The release page: dist/ as `npm run build` leaves it (index.html, www/, www/pkg/), else the
 * repository root, whose index.html loads the same www/ and www/pkg/.
 */
const PAGE_ROOT = existsSync(join(ROOT, 'dist', 'index.html')) ? join(ROOT, 'dist') : ROOT;
const WASM = join(PAGE_ROOT, 'www', 'pkg', 'vibromotor_bg.wasm');
/** The native CLI of this checkout (not of $BENCH_ROOT's copy: the native engine is the same). */
const CLI = process.env.VIBROMOTOR_CLI ?? join(dirname(fileURLToPath(import.meta.url)), '..', 'target', 'release', 'vibromotor');
/** Issue 10's size limit of the .wasm, raw, in bytes. */
const WASM_LIMIT = 350_000;

/** Playwright's Chromium launcher from whichever package is installed. */
async function chromiumLauncher() {
  const tried = [];
  const candidates = [process.env.PLAYWRIGHT_CORE, 'playwright-core', '@playwright/test'];
  for (const name of candidates.filter(Boolean)) {
    try {
      const spec = name.startsWith('/') ? pathToFileURL(name).href : name;
      const mod = await import(spec);
      const chromium = mod.chromium ?? mod.default?.chromium;
      if (chromium) return chromium;
    } catch (err) {
      tried.push(`${name}: ${err.message.split('\n')[0]}`);
    }
  }
  throw new Error(`no Playwright found (npm install at the repository root):\n  ${tried.join('\n  ')}`);
}

/** Runs bench/index.html to completion and returns its figures. */
async function runHarness(browser, base, runs, settings) {
  const page = await browser.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error') console.error(`[harness] ${m.text()}`);
  });
  page.on('pageerror', (e) => console.error(`[harness] ${e.message}`));
  const query = new URLSearchParams({ runs: String(runs) });
  if (settings) query.set('settings', settings);
  await page.goto(`${base}/bench/index.html?${query}`);
  await page.waitForFunction(() => document.body && document.body.dataset.done, null, {
    timeout: 600_000,
    polling: 200,
  });
  const done = await page.evaluate(() => document.body.dataset.done);
  if (done !== '1') throw new Error(`harness failed: ${await page.evaluate(() => window.benchError)}`);
  const result = await page.evaluate(() => window.benchResult);
  await page.close();
  return result;
}

const fmt = {
  ms: (v) => (Number.isFinite(v) ? `${v.toFixed(1)} ms` : 'n/a'),
  err: (e) => (e && Number.isFinite(e.error) ? `${e.error.toExponential(1)} (${e.field} at ω=${e.omega.toFixed(3)})` : 'n/a'),
  rate: (v) => (Number.isFinite(v) ? `${(v / 1e6).toFixed(1)} M steps/s` : 'n/a'),
  kb: (v) => `${(v / 1024).toFixed(1)} KB`,
};

/** A criterion figure such as "13.195 ms" or "75.785 Melem/s" in ms or elements per second. */
function criterionValue(text) {
  const [number, unit] = text.trim().split(/\s+/);
  const scale = { ns: 1e-6, µs: 1e-3, us: 1e-3, ms: 1, s: 1e3, 'elem/s': 1, 'Kelem/s': 1e3, 'Melem/s': 1e6, 'Gelem/s': 1e9 };
  return Number(number) * (scale[unit] ?? NaN);
}

/**
 * Reads criterion's console output: for each benchmark, the middle (estimate) of its `time`
 * and `thrpt` intervals. A long name stands on a line of its own, the figures on the next.
 */
function parseCriterion(text) {
  const out = {};
  let name = null;
  for (const line of text.split('\n')) {
    const head = line.match(/^(\S+\/\S+)/);
    if (head && !line.startsWith('Benchmarking')) name = head[1];
    const fig = line.match(/(time|thrpt):\s+\[([^\]]+)\]/);
    // The "change:" block repeats time and thrpt as percentages against the last run.
    if (name && fig && !fig[2].includes('%')) {
      const parts = fig[2].trim().split(/\s+/);
      (out[name] ??= {})[fig[1]] = criterionValue(`${parts[2]} ${parts[3]}`);
    }
  }
  return out;
}

/** MAP-200×200's rows (issue 11): the page's workers, alone and after an edit, and natively. */
function mapRows(m, native) {
  if (m.note) return [['MAP-200×200 (ω × μ, exact), page', `n/a (${m.note})`, '', '']];
  const a = m.alone;
  const e = m.edited;
  const rows = [
    ['MAP-200×200 (ω × μ, exact) to the full map, page (median)', `${fmt.ms(a.full)} (${fmt.ms(a.fullMin)}–${fmt.ms(a.fullMax)}; ${a.runs} runs, ${a.workers} workers, ${a.cells} cells)`, '≤ 1500 ms', verdict(a.full <= 1500)],
    ['  first coarse picture drawn (median)', fmt.ms(a.coarse), '≤ 100 ms', verdict(a.coarse <= 100)],
    ['  longest main-thread task meanwhile', Number.isFinite(a.longest) ? (a.longest > 0 ? fmt.ms(a.longest) : 'none over 50 ms') : 'n/a', '≤ 50 ms', verdict(Number.isFinite(a.longest) ? a.longest <= 50 : undefined)],
    ['  the same after an edit of a (curves too): full / coarse', `${fmt.ms(e.full)} / ${fmt.ms(e.coarse)} (longest task ${e.longest > 0 ? fmt.ms(e.longest) : 'none over 50 ms'})`, '', ''],
  ];
  if (native) {
    rows.push(['MAP-200×200 native CLI, all cores (median)', native.note ? `n/a (${native.note})` : `${fmt.ms(native.median)} (min ${fmt.ms(native.min)}, ${native.runs} runs)`, '≤ 1000 ms', verdict(native.note ? undefined : native.median <= 1000)]);
  }
  return rows;
}

/**
 * The worst relative difference between the exact SWEEP-120 of the browser (`points`: arrays of
 * omega, mean_v2, a_n, a_v, eta) and the native CLI's `characteristics --method exact` at the
 * same ω (each written with String(x), so the CLI reads the very same doubles). Returns
 * { error, field, omega } or { note } when the CLI is missing or fails.
 */
function exactAgreement(points) {
  if (!points) return { note: 'no exact points' };
  if (!existsSync(CLI)) return { note: `no native CLI at ${CLI} (cargo build --release --bin vibromotor)` };
  let native;
  try {
    const args = ['characteristics', '--omega', points.omega.map(String).join(','), '--method', 'exact', '--format', 'json'];
    native = JSON.parse(execFileSync(CLI, args, { encoding: 'utf8', maxBuffer: 1 << 26 }));
  } catch (err) {
    return { note: `the CLI failed: ${err.message.split('\n')[0]}` };
  }
  let worst = { error: 0, field: '', omega: NaN };
  for (const field of ['mean_v2', 'a_n', 'a_v', 'eta']) {
    native.forEach((c, i) => {
      const e = Math.abs(points[field][i] - c[field]) / Math.abs(c[field]);
      // A NaN (a missing point) is the worst error, not one to pass over.
      if (!(e <= worst.error)) worst = { error: e, field, omega: c.omega };
    });
  }
  return worst;
}

/** PASS or MISS, or a dash where the figure could not be measured. */
function verdict(ok) {
  return ok === undefined ? '-' : ok ? 'PASS' : 'MISS';
}

function printTable(rows) {
  const w0 = Math.max(...rows.map((r) => r[0].length));
  const w1 = Math.max(...rows.map((r) => r[1].length));
  const w2 = Math.max(...rows.map((r) => r[2].length));
  const line = (r) => `${r[0].padEnd(w0)}  ${r[1].padEnd(w1)}  ${r[2].padEnd(w2)}  ${r[3]}`;
  console.log(line(['measure', 'figure', 'target', 'verdict']));
  console.log(line(['-'.repeat(w0), '-'.repeat(w1), '-'.repeat(w2), '-------']));
  for (const r of rows) console.log(line(r));
}

/** The native rows of the table from criterion's figures, if it ran. */
function nativeRows(native) {
  if (!native) return [['native (criterion)', 'n/a (not run: scripts/bench.sh runs it)', '', '']];
  const steps = Object.entries(native).filter(([n, f]) => n.startsWith('newmark/steps') && f.thrpt);
  const rows = [];
  if (steps.length > 0) {
    const slowest = Math.min(...steps.map(([, f]) => f.thrpt));
    const each = steps.map(([n, f]) => `${n.split('/').pop()}: ${fmt.rate(f.thrpt)}`).join(', ');
    rows.push(['native integrator, one core (criterion)', `${fmt.rate(slowest)} slowest (ω ${each})`, '≥ 80 M steps/s', verdict(slowest >= 80e6)]);
  }
  const sweep = native['sweep/SWEEP-120'];
  if (sweep?.time) rows.push(['native SWEEP-120, one core (criterion)', fmt.ms(sweep.time), '', '']);
  // The exact integrator's steady states per second over SWEEP-120's grid (issue 10: ≥ 50,000).
  const [cold, warm] = ['exact/steady-states-cold', 'exact/steady-states-warm'].map((n) => native[n]?.thrpt);
  if (cold) {
    const rate = (v) => `${Math.round(v).toLocaleString('en')}/s`;
    rows.push(['native exact steady states, one core (criterion)', `${rate(cold)} cold${warm ? `, ${rate(warm)} warm-started` : ''}`, '≥ 50,000/s', verdict(cold >= 50_000)]);
  }
  return rows.length ? rows : [['native (criterion)', 'n/a (no figures found in its output)', '', '']];
}

async function main() {
  const runs = Number(option('runs', 15));
  const loads = Number(option('loads', 5));
  const inputs = Number(option('inputs', 60));
  const jsonOut = option('json', null);
  const settings = option('settings', null);
  const nativeLog = option('native', null);
  const native = nativeLog && existsSync(nativeLog) ? parseCriterion(readFileSync(nativeLog, 'utf8')) : null;

  // Two cores shared with whatever else runs: the load average says how far to trust the figures.
  const loadBefore = loadavg()[0];
  const wasm = readFileSync(WASM);
  const wasmRaw = wasm.length;
  const wasmGzip = gzipSync(wasm, { level: 9 }).length;

  const chromium = await chromiumLauncher();
  // The harness imports ../www/ from bench/, so it is served from the repository; the page
  // from its release folder, on a port of its own.
  const server = await serve(ROOT);
  const base = `http://127.0.0.1:${server.address().port}`;
  const pageServer = PAGE_ROOT === ROOT ? server : await serve(PAGE_ROOT);
  const pageUrl = `http://127.0.0.1:${pageServer.address().port}/index.html`;
  const browser = await chromium.launch({
    executablePath: CHROMIUM_PATH,
    args: CHROMIUM_ARGS,
  });
  let h;
  let p;
  let m;
  try {
    h = await runHarness(browser, base, runs, settings);
    p = process.argv.includes('--no-page')
      ? { loadNote: 'skipped', redrawNote: 'skipped', longtaskNote: 'skipped' }
      : await measurePage(browser, pageUrl, { loads, inputs });
    m = process.argv.includes('--no-map') || process.argv.includes('--no-page') ? { note: 'skipped' } : await measureMap(browser, pageUrl, { runs: Number(option('map-runs', 5)) });
  } finally {
    await browser.close();
    server.close();
    if (pageServer !== server) pageServer.close();
  }

  const ratio = h.baselineMs / h.oursMs;
  const accurate = (e) => e && e.error <= 1e-4;
  // The exact method's speed-up, against the baseline runs interleaved with it on the same thread.
  const exactRatio = h.baselineOneMs / h.exactOneMs;
  const agreement = exactAgreement(h.exactPoints);
  const rows = [
    ...(settings ? [['engine settings tried', settings, '', '']] : []),
    ['SWEEP-120 wasm, worker pool (median)', `${fmt.ms(h.oursMs)} (min ${fmt.ms(h.oursMinMs)}, max ${fmt.ms(h.oursMaxMs)}; ${h.runs} runs, ${h.workers} workers)`, '≤ 25 ms', verdict(h.oursMs <= 25)],
    ['  workers busy in the engine (summed)', `${fmt.ms(h.oursBusyMs)} = ${((100 * h.oursBusyMs) / (h.oursMs * h.workers)).toFixed(0)} % of ${h.workers} × wall`, '', ''],
    ['SWEEP-120 wasm, one worker (median)', `${fmt.ms(h.singleMs)} (busy ${fmt.ms(h.singleBusyMs)})`, '', ''],
    ['SWEEP-120 JS baseline (median)', `${fmt.ms(h.baselineMs)} (${h.baselineRuns} runs, main thread)`, '', ''],
    ['speed-up over the baseline', `${ratio.toFixed(1)}×`, '≥ 10×', verdict(ratio >= 10)],
    ['worst rel. error, wasm', fmt.err(h.oursError), '≤ 1e-4', verdict(accurate(h.oursError))],
    ['worst rel. error, baseline', fmt.err(h.baselineError), '(reported)', ''],
    ['SWEEP-120 exact, sweep_packed, one thread (median)', `${fmt.ms(h.exactOneMs)} (min ${fmt.ms(h.exactOneMinMs)}; main thread, ${h.runs} runs; ${h.exactUnconverged} unconverged)`, '', ''],
    ['  the same with warm_start (each ω from its neighbour)', `${fmt.ms(h.exactWarmOneMs)}`, '', ''],
    ['  Newmark through the same call, same thread', `${fmt.ms(h.newmarkOneMs)}`, '', ''],
    ['  the baseline interleaved with them', `${fmt.ms(h.baselineOneMs)}`, '', ''],
    ['speed-up of the exact sweep over the baseline', `${exactRatio.toFixed(1)}× (same thread, same run)`, '≥ 60×', verdict(exactRatio >= 60)],
    ['worst rel. error, exact vs native --method exact', agreement.note ? `n/a (${agreement.note})` : agreement.error === 0 ? `0 (all ${h.exactPoints.omega.length} points equal to the last bit)` : fmt.err(agreement), '≤ 1e-9', verdict(agreement.note ? undefined : agreement.error <= 1e-9)],
    ['reference (dt 0.0005, tol 1e-11)', `${fmt.ms(h.referenceMs)}, ${(h.referenceSteps / 1e6).toFixed(1)} M steps, ${h.referenceUnconverged} unconverged`, '', ''],
    ['steps, wasm / baseline', `${(h.oursSteps / 1e6).toFixed(2)} M / ${(h.baselineSteps / 1e6).toFixed(2)} M`, '', ''],
    ['steps/s, wasm pool / one worker / baseline', `${fmt.rate(h.oursSteps / (h.oursMs / 1e3))} / ${fmt.rate(h.oursSteps / (h.singleMs / 1e3))} / ${fmt.rate(h.baselineSteps / (h.baselineMs / 1e3))}`, '', ''],
    ['slider input → history redraw (median)', p.redraw ? `${fmt.ms(p.redraw.median)} (p90 ${fmt.ms(p.redraw.p90)}, ${p.redraw.count} inputs on ${p.redraw.control}; ${p.redraw.method})` : `n/a (${p.redrawNote})`, '≤ 8 ms', verdict(p.redraw ? p.redraw.median <= 8 : undefined)],
    ...(p.redrawFrame && p.redrawFrame !== p.redraw
      ? [['  the same, up to the end of the frame (median)', `${fmt.ms(p.redrawFrame.median)} (p90 ${fmt.ms(p.redrawFrame.p90)}; ${p.redrawFrame.method})`, '(≤ 8 ms)', verdict(p.redrawFrame.median <= 8)]]
      : []),
    ...(p.redrawFrame
      ? [['  of which handler / frame callbacks / paint', `${fmt.ms(p.redrawFrame.handler)} / ${fmt.ms(p.redrawFrame.frame)} / ${fmt.ms(p.redrawFrame.paint)} (medians each)`, '', '']]
      : []),
    ['longest main-thread task during sweeps', p.longtask ? `${p.longtask.count ? fmt.ms(p.longtask.longest) : 'none over 50 ms'} (${p.longtask.count} tasks over 50 ms in a drag of ${p.longtask.sweeps} inputs, each asking for new curves)` : `n/a (${p.longtaskNote})`, '≤ 50 ms', verdict(p.longtask ? p.longtask.longest <= 50 : undefined)],
    ...mapRows(m, process.argv.includes('--no-map') ? null : measureNativeMap(CLI)),
    ['cold load to first drawn chart (median)', p.load ? `${fmt.ms(p.load.median)} (max ${fmt.ms(p.load.max)}, ${p.load.count} loads)` : `n/a (${p.loadNote})`, '≤ 1000 ms', verdict(p.load ? p.load.median <= 1000 : undefined)],
    ...nativeRows(native),
    ['.wasm size raw / gzip -9', `${wasmRaw.toLocaleString('en')} bytes / ${fmt.kb(wasmGzip)}`, `≤ ${WASM_LIMIT.toLocaleString('en')} bytes`, verdict(wasmRaw <= WASM_LIMIT)],
  ];
  const where = PAGE_ROOT === ROOT ? 'index.html at the repository root' : 'dist/index.html';
  const busy = `load average ${loadBefore.toFixed(1)} before, ${loadavg()[0].toFixed(1)} after`;
  console.log(`\nvibromotor browser benchmark — Chromium headless, ${h.cores} logical cores, ${busy}; page: ${where}\n`);
  printTable(rows);
  if (loadBefore > 1.5) {
    console.log(`\nnote: the machine was busy (load average ${loadBefore.toFixed(1)} on ${h.cores} cores); the times are slower than on a quiet machine, the pool's most of all.`);
  }
  if (jsonOut) writeFileSync(jsonOut, JSON.stringify({ harness: h, page: p, map: m, wasmRaw, wasmGzip, exactAgreement: agreement }, null, 2));
}

main().catch((err) => {
  console.error(`bench: ${err.stack ?? err}`);
  process.exit(1);
});
