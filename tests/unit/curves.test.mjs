// curves.js's main-thread fallback: one ω per task, each under the main thread's step budget,
// so a page without Web Workers never freezes for a whole sweep.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { MainThreadPool, omegaGrid } from '../../www/curves.js';
import { FIELDS } from '../../www/sweep-pool.js';
import { MAIN_THREAD_STEPS } from '../../www/defs.js';

/** A sweep_packed stand-in: 8 blocks per call, recorded. */
function fakeSweep(calls, failAt = Infinity) {
  return (params, settings, omegas) => {
    calls.push({ n: omegas.length, max: settings.max_steps });
    if (omegas[0] >= failAt) throw new Error('this needs about 9e6 integration steps, over the budget');
    const out = new Float64Array(FIELDS.length * omegas.length);
    omegas.forEach((o, j) => FIELDS.forEach((f, b) => (out[b * omegas.length + j] = b === 0 ? o : 2 * o)));
    return out;
  };
}

test('the fallback computes one ω per task, each under MAIN_THREAD_STEPS', async () => {
  const calls = [];
  const pool = new MainThreadPool(fakeSweep(calls));
  const omegas = omegaGrid(0.1, 3, 12, true);
  const progress = [];
  const result = await pool.run({ params: {}, settings: { max_steps: 50_000_000 }, omegas, onProgress: (d) => progress.push(d) }).promise;
  assert.equal(calls.length, 12);
  for (const c of calls) assert.deepEqual(c, { n: 1, max: MAIN_THREAD_STEPS });
  assert.deepEqual(progress, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
  assert.deepEqual(Array.from(result.omega), Array.from(omegas));
  assert.equal(result.eta[5], 2 * omegas[5]);
});

test('a point over the budget fails the sweep with the engine\'s message; a cancel stops it', async () => {
  const calls = [];
  const pool = new MainThreadPool(fakeSweep(calls, 1));
  await assert.rejects(pool.run({ params: {}, settings: {}, omegas: omegaGrid(0.1, 3, 12, true) }).promise, /over the budget/);
  const job = new MainThreadPool(fakeSweep([])).run({ params: {}, settings: {}, omegas: omegaGrid(0.1, 3, 100, true) });
  job.cancel();
  await assert.rejects(job.promise, (e) => e.name === 'AbortError');
});
