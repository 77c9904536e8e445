/**
 * Functional checks of the worker pool (www/sweep-pool.js) in a real browser: results in ω
 * order and equal to the engine called directly, progress, cancellation (at once, midway, and
 * a drag's worth of superseded jobs), engine errors as readable messages, and no chunk left
 * behind. Times are printed for information only; nothing here depends on them.
 *
 * Results go to `window.checks` as { ok, text } and `document.body.dataset.done` becomes "1".
 */
import { SweepPool } from '../www/sweep-pool.js';
import init, { sweep_packed } from '../www/pkg/vibromotor.js';
import { sweep120 } from './baseline.js';

const checks = [];
const check = (ok, text) => checks.push({ ok: Boolean(ok), text });

/** Awaits a promise that must reject; returns the error (or null if it resolved). */
async function rejection(promise) {
  try {
    await promise;
    return null;
  } catch (err) {
    return err;
  }
}

async function main() {
  await init();
  const omegas = sweep120();
  const pool = new SweepPool();
  await pool.ready;
  check(pool.size >= 1, `the pool started ${pool.size} workers`);

  for (const warm of [false, true]) {
    const settings = { warm_start: warm };
    const progress = [];
    const r = await pool.run({ params: {}, settings, omegas, onProgress: (d, t) => progress.push([d, t]) }).promise;
    const direct = sweep_packed({}, settings, omegas);
    let worst = 0;
    for (let i = 0; i < omegas.length; i++) worst = Math.max(worst, Math.abs(r.eta[i] - direct[4 * omegas.length + i]));
    check(r.omega.every((w, i) => w === omegas[i]), `warm_start=${warm}: results in the order of omegas`);
    // Cold, every ω is computed alone, so the pool must agree exactly; warm, a chunk starts
    // from another ω than a whole sweep does, so only to the steady-state tolerance.
    check(warm ? worst < 1e-6 : worst === 0, `warm_start=${warm}: η equals the direct sweep's (largest difference ${worst})`);
    check(progress.length >= 2 && progress.at(-1)[0] === omegas.length && progress.at(-1)[1] === omegas.length, `warm_start=${warm}: ${progress.length} progress reports, the last ${progress.at(-1)}`);
    check(r.converged.every((c) => c === 1) && r.steps > 0, `warm_start=${warm}: all converged, ${r.steps} steps, ${r.ms.toFixed(1)} ms`);
  }

  const first = pool.run({ omegas });
  first.cancel();
  const e1 = await rejection(first.promise);
  check(e1 && e1.name === 'AbortError', `a job cancelled at once rejects with ${e1?.name}`);

  let cancelledAt = null;
  const midway = pool.run({
    omegas,
    onProgress: (d) => {
      if (cancelledAt === null) {
        cancelledAt = d;
        midway.cancel();
      }
    },
  });
  const after = await pool.run({ omegas }).promise;
  const e2 = await rejection(midway.promise);
  check(e2 && e2.name === 'AbortError', `a job cancelled after ${cancelledAt} points rejects with ${e2?.name}`);
  check(after.eta.length === omegas.length && after.eta.every(Number.isFinite), 'the next job still completes');

  let last;
  for (let i = 0; i < 30; i++) {
    last?.cancel();
    last = pool.run({ params: { mu: 1 + i / 30 }, omegas });
  }
  const final = await last.promise;
  const alone = sweep_packed({ mu: 1 + 29 / 30 }, {}, omegas);
  check(final.eta.every((v, i) => v === alone[4 * omegas.length + i]), '30 superseded jobs: the last one has the right answer');
  check(pool.inflight.size === 0 && pool.slots.every((s) => s.busy === 0), `no chunk is left in flight (${pool.inflight.size})`);

  const bad = await rejection(pool.run({ params: { mu: -1 }, omegas }).promise);
  check(bad?.message === 'mu must be > 0, got -1', `bad μ: "${bad?.message}"`);
  const wrong = await rejection(pool.run({ params: { mu: 'x' }, omegas }).promise);
  check(wrong?.message === 'mu must be a number, got "x"', `a string for μ: "${wrong?.message}"`);
  const badOmega = await rejection(pool.run({ omegas: [1, -2] }).promise);
  check(badOmega?.message === 'omega must be > 0, got -2', `bad ω: "${badOmega?.message}"`);
  const empty = await pool.run({ omegas: new Float64Array(0) }).promise;
  check(empty.eta.length === 0 && empty.steps === 0, 'an empty ω list resolves at once');

  // A trap in a worker's engine (a Rust panic) cannot be provoked with valid input, so the
  // worker's report of one is fed to the pool by hand: the job fails with the message, the
  // worker is replaced, and another job's chunks that worker held are computed elsewhere.
  // The victim has one chunk, so the same worker also holds the bystander's first chunk.
  const victim = pool.run({ omegas: Float64Array.of(1) });
  const bystander = pool.run({ params: { mu: 3 }, omegas });
  const [id, entry] = [...pool.inflight].find(([, e]) => e.indices.length === 1 && e.job.omegas.length === 1);
  const shared = [...pool.inflight.values()].some((e) => e.slot === entry.slot && e.job !== entry.job);
  const oldWorker = entry.slot.worker;
  pool.receive(entry.slot, { type: 'error', id, message: 'RuntimeError: unreachable', broken: true });
  const trapped = await rejection(victim.promise);
  check(trapped?.message === 'RuntimeError: unreachable', `a trapped chunk fails its job: "${trapped?.message}"`);
  check(!pool.slots.some((s) => s.worker === oldWorker), 'the trapped worker is replaced');
  const survived = await bystander.promise;
  const direct3 = sweep_packed({ mu: 3 }, {}, omegas);
  check(
    shared && survived.eta.every((v, i) => v === direct3[4 * omegas.length + i]),
    `a job with a chunk on the trapped worker (${shared ? 'it had one' : 'it had none: check not exercised'}) still gets every point right`,
  );
  await Promise.all(pool.slots.map((s) => s.loaded));
  const afterTrap = await pool.run({ omegas }).promise;
  check(afterTrap.eta.every(Number.isFinite) && pool.slots.every((s) => s.ready), `the pool works on with ${pool.slots.length} workers after the replacement`);

  pool.terminate();
}

main()
  .catch((err) => check(false, `exception: ${err?.stack ?? err}`))
  .finally(() => {
    window.checks = checks;
    document.body.dataset.done = '1';
  });
