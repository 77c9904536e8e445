/**
 * The SWEEP-120 benchmark of issue 5, run in the browser by bench/run.mjs (or by hand: open
 * bench/index.html over HTTP from the repository root and read the console).
 *
 * It times the WebAssembly engine through the same worker pool the page uses, and the plain
 * JavaScript baseline (bench/baseline.js) on this page's main thread, in the same run; both are
 * compared with a reference computed once by the engine with a fine step and a tight tolerance.
 * The figures go to `window.benchResult`, and `document.body.dataset.done` becomes "1" (or
 * "error", with the message in `window.benchError`).
 *
 * Issue 10's figure: SWEEP-120 with the exact method through `sweep_packed` on one thread,
 * this page's main thread, the baseline's own, timed interleaved with it (`timeOneThread`);
 * Newmark's through the same call beside it. Its points go back to bench/run.mjs, which holds
 * them to the native engine's exact answer.
 */
import { SweepPool } from '../www/sweep-pool.js';
import init, { sweep_packed } from '../www/pkg/vibromotor.js';
import { baselineSweep, PAPER, sweep120 } from './baseline.js';

const query = new URLSearchParams(location.search);
/** Timed runs of the engine after the warm-up; the median is reported. */
const RUNS = Number(query.get('runs') ?? 15);
/** Timed runs of the baseline (each takes a few hundred ms). */
const BASELINE_RUNS = Number(query.get('baselineRuns') ?? 5);
/** Untimed runs first, so that the engine's code is compiled by the optimising tier. */
const WARMUP = 3;

/**
 * The engine's settings: its defaults (automatic dt, steady state by Newton), as the page
 * sends them, unless `?settings={json}` overrides some, to try a variant against the same
 * reference.
 */
const SETTINGS = JSON.parse(query.get('settings') ?? '{}');
/** The reference: a step ten times finer than the automatic one and a tight tolerance. */
const REFERENCE_SETTINGS = { dt: 0.0005, tolerance: 1e-11 };

function median(values) {
  const s = [...values].sort((x, y) => x - y);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

/** The worst relative error of η, A_v and v̄2 against the reference, and where it occurs. */
function worstError(result, reference) {
  let worst = { error: 0, field: '', omega: NaN };
  for (const field of ['eta', 'a_v', 'mean_v2']) {
    for (let i = 0; i < reference.omega.length; i++) {
      const ref = reference[field][i];
      const e = Math.abs(result[field][i] - ref) / Math.abs(ref);
      // A NaN (a diverged or missing point) must count as the worst error, not be skipped.
      if (!(e <= worst.error)) worst = { error: e, field, omega: reference.omega[i] };
    }
  }
  return worst;
}

/** One sweep through `pool`, timed from the request to the result. */
async function timedSweep(pool, omegas) {
  const t0 = performance.now();
  const result = await pool.run({ params: PAPER, settings: SETTINGS, omegas }).promise;
  return { ms: performance.now() - t0, result };
}

/** One baseline sweep on this thread, timed. */
function timedBaseline(omegas) {
  const t0 = performance.now();
  const result = baselineSweep(PAPER, omegas);
  return { ms: performance.now() - t0, result };
}

/**
 * Whether a baseline run is due after round `b` of `runs` engine rounds, `done` of the
 * `baselineRuns` having run: they are spread evenly among the engine's.
 */
const baselineDue = (b, runs, baselineRuns, done) => Math.floor(((b + 1) * baselineRuns) / Math.max(runs, baselineRuns)) > done;

/**
 * Times `runs` sweeps through `pool` and `baselineRuns` baseline sweeps, after the warm-up,
 * interleaved (a few engine runs, one baseline run, and again), so that both are sampled over
 * the same stretch of time: on a shared machine whose load drifts, timing one after the other
 * would let the drift decide the ratio.
 */
async function timeBoth(pool, omegas, runs, baselineRuns) {
  for (let i = 0; i < WARMUP; i++) await timedSweep(pool, omegas);
  let base = timedBaseline(omegas).result; // warm-up
  const times = [];
  const busy = [];
  const baseTimes = [];
  let result;
  for (let b = 0; b < Math.max(runs, baselineRuns); b++) {
    if (b < runs) {
      const t = await timedSweep(pool, omegas);
      times.push(t.ms);
      busy.push(t.result.busyMs);
      result = t.result;
    }
    if (baselineDue(b, runs, baselineRuns, baseTimes.length)) {
      const t = timedBaseline(omegas);
      baseTimes.push(t.ms);
      base = t.result;
    }
  }
  return { times, busy, result, baseTimes, base };
}

/** One SWEEP-120 through `sweep_packed` on this thread, unpacked like the pool's results. */
function timedPacked(settings, omegas) {
  const t0 = performance.now();
  const data = sweep_packed(PAPER, settings, omegas);
  const ms = performance.now() - t0;
  const n = omegas.length;
  const block = (k) => Array.from(data.subarray(k * n, (k + 1) * n));
  return { ms, result: { omega: block(0), mean_v2: block(1), a_n: block(2), a_v: block(3), eta: block(4), energy_residual: block(5), converged: block(7) } };
}

/**
 * Times the exact method's and Newmark's SWEEP-120 through `sweep_packed` on this thread and the
 * baseline on the same thread, interleaved (exact, Newmark, and every few rounds the baseline),
 * after a warm-up of each, for the same reason as `timeBoth`.
 */
function timeOneThread(omegas, runs, baselineRuns) {
  const exactSettings = { ...SETTINGS, method: 'exact' };
  const warmSettings = { ...exactSettings, warm_start: true };
  const newmarkSettings = { ...SETTINGS, method: 'newmark' };
  for (let i = 0; i < WARMUP; i++) {
    timedPacked(exactSettings, omegas);
    timedPacked(warmSettings, omegas);
    timedPacked(newmarkSettings, omegas);
  }
  const exact = [];
  const warm = [];
  const newmark = [];
  const base = [];
  let result;
  for (let b = 0; b < Math.max(runs, baselineRuns); b++) {
    if (b < runs) {
      const t = timedPacked(exactSettings, omegas);
      exact.push(t.ms);
      result = t.result;
      warm.push(timedPacked(warmSettings, omegas).ms);
      newmark.push(timedPacked(newmarkSettings, omegas).ms);
    }
    if (baselineDue(b, runs, baselineRuns, base.length)) base.push(timedBaseline(omegas).ms);
  }
  return { exact, warm, newmark, base, result };
}

/** Times `runs` sweeps through `pool` after the warm-up. */
async function timePool(pool, omegas, runs) {
  for (let i = 0; i < WARMUP; i++) await timedSweep(pool, omegas);
  const times = [];
  const busy = [];
  let result;
  for (let i = 0; i < runs; i++) {
    const t = await timedSweep(pool, omegas);
    times.push(t.ms);
    busy.push(t.result.busyMs);
    result = t.result;
  }
  return { times, busy, result };
}

async function main() {
  const omegas = sweep120();
  const out = { runs: RUNS, baselineRuns: BASELINE_RUNS, cores: navigator.hardwareConcurrency, settings: SETTINGS };

  const pool = new SweepPool();
  await pool.ready;
  out.workers = pool.size;

  const t0 = performance.now();
  const reference = await pool.run({ params: PAPER, settings: REFERENCE_SETTINGS, omegas }).promise;
  out.referenceMs = performance.now() - t0;
  out.referenceSteps = reference.steps;
  out.referenceUnconverged = reference.converged.filter((c) => c !== 1).length;

  const ours = await timeBoth(pool, omegas, RUNS, BASELINE_RUNS);
  out.oursMs = median(ours.times);
  out.oursMinMs = Math.min(...ours.times);
  out.oursMaxMs = Math.max(...ours.times);
  out.oursBusyMs = median(ours.busy);
  out.oursSteps = ours.result.steps;
  out.oursUnconverged = ours.result.converged.filter((c) => c !== 1).length;
  out.oursError = worstError(ours.result, reference);
  pool.terminate();

  // One worker alone gives the engine's single-core speed in the browser.
  const single = new SweepPool({ workers: 1 });
  await single.ready;
  const one = await timePool(single, omegas, Math.max(3, Math.ceil(RUNS / 3)));
  out.singleMs = median(one.times);
  out.singleBusyMs = median(one.busy);
  single.terminate();

  await init();
  const thread = timeOneThread(omegas, RUNS, BASELINE_RUNS);
  out.exactOneMs = median(thread.exact);
  out.exactOneMinMs = Math.min(...thread.exact);
  out.exactWarmOneMs = median(thread.warm);
  out.newmarkOneMs = median(thread.newmark);
  out.exactUnconverged = thread.result.converged.filter((c) => c !== 1).length;
  // Every point, for bench/run.mjs to compare with the native engine's exact answer.
  out.exactPoints = thread.result;
  out.baselineOneMs = median(thread.base);

  // The baseline's figure: every run of it, beside the pool's and beside the one-thread sweeps.
  out.baselineMs = median([...ours.baseTimes, ...thread.base]);
  out.baselineRuns = ours.baseTimes.length + thread.base.length;
  out.baselineSteps = ours.base.steps;
  out.baselineError = worstError(ours.base, reference);

  window.benchResult = out;
  document.body.dataset.done = '1';
  console.log(JSON.stringify(out, null, 2));
}

main().catch((err) => {
  window.benchError = String(err && err.stack ? err.stack : err);
  document.body.dataset.done = 'error';
  console.error(err);
});
