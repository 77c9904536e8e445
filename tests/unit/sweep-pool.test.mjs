// sweep-pool.js with stand-in workers: a worker that dies holding chunks is replaced and its
// chunks finish elsewhere; a sweep that cannot finish fails, with the reason, in bounded time.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SweepPool, FIELDS } from '../../www/sweep-pool.js';

/**
 * A fake worker speaking the worker's protocol. `behaviour(n)` for the n-th worker made:
 * 'ok', 'silent-after-1' (answers one chunk, then never again, as a killed worker), 'silent',
 * 'no-load' (its engine fails to load), 'hang' (it never says it loaded or failed),
 * 'throw-after-1' (an uncaught error after one chunk).
 */
function workers(behaviour) {
  const made = [];
  const create = () => {
    const kind = behaviour(made.length);
    let answered = 0;
    const w = {
      kind,
      terminated: false,
      onmessage: null,
      onerror: null,
      post(data) {
        setImmediate(() => !w.terminated && w.onmessage?.({ data }));
      },
      postMessage(msg) {
        if (w.terminated) return;
        if (msg.type === 'init') {
          if (kind === 'no-load') w.post({ type: 'fatal', message: 'no engine here' });
          else if (kind !== 'hang') w.post({ type: 'ready' });
        } else if (msg.type === 'chunk') {
          const gone = kind === 'silent' || (kind.endsWith('after-1') && answered >= 1);
          if (gone && kind.startsWith('throw')) return setImmediate(() => w.onerror?.({ message: 'RangeError: out of memory', preventDefault() {} }));
          if (gone) return;
          answered++;
          const m = msg.omegas.length;
          const data = new Float64Array(FIELDS.length * m + 1);
          FIELDS.forEach((f, b) => msg.omegas.forEach((o, j) => (data[b * m + j] = b === 0 ? o : o * (b + 1))));
          data[FIELDS.length * m] = 100 * m;
          w.post({ type: 'done', id: msg.id, data, ms: 1 });
        }
      },
      terminate() {
        w.terminated = true;
      },
    };
    made.push(w);
    return w;
  };
  return { made, create };
}

const omegas = Float64Array.from({ length: 40 }, (_, i) => 0.1 + i * 0.1);

/** Every point of a result is the fake engine's answer for its ω. */
function assertComplete(result) {
  for (let i = 0; i < omegas.length; i++) {
    assert.equal(result.omega[i], omegas[i]);
    assert.equal(result.eta[i], omegas[i] * (FIELDS.indexOf('eta') + 1));
  }
}

test('a worker that stops answering mid-sweep is replaced, and the sweep completes', async () => {
  const w = workers((n) => (n === 0 ? 'silent-after-1' : 'ok'));
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 60 });
  await pool.ready;
  const result = await pool.run({ omegas }).promise;
  assertComplete(result);
  assert.ok(w.made[0].terminated, 'the silent worker is terminated');
  assert.equal(w.made.length, 3, 'and one started in its place');
  assert.equal(pool.slots.length, 2, 'the pool is full again');
  pool.terminate();
});

test('an uncaught error in a loaded worker hands its chunks to another', async () => {
  const w = workers((n) => (n === 1 ? 'throw-after-1' : 'ok'));
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 10_000 });
  await pool.ready;
  assertComplete(await pool.run({ omegas }).promise);
  assert.ok(w.made[1].terminated);
  assert.equal(pool.slots.length, 2);
  pool.terminate();
});

test('when every worker dies on the same points, the sweep fails with the reason', async () => {
  const w = workers(() => 'silent');
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 40 });
  await pool.ready;
  await assert.rejects(pool.run({ omegas }).promise, /stopped answering.*on 3 workers in turn/);
  pool.terminate();
});

test('replacements that cannot load leave the pool broken: sweeps fail at once, onBroken told', async () => {
  const broken = [];
  const w = workers((n) => (n < 2 ? 'silent-after-1' : 'no-load'));
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 40, onBroken: (e) => broken.push(e.message) });
  await pool.ready;
  await assert.rejects(pool.run({ omegas }).promise, /no sweep worker could be started again \(sweep worker failed to load the engine: no engine here\)/);
  assert.equal(broken.length, 1);
  assert.equal(pool.slots.length, 0);
  // Four replacements (two per worker) were tried, besides the two that died.
  assert.equal(w.made.length, 2 + 2 + 4);
  await assert.rejects(pool.run({ omegas }).promise, /no sweep worker/);
});

test('replacements that never finish loading count as failed: the sweep still ends, with the reason', async () => {
  const w = workers((n) => (n < 2 ? 'silent-after-1' : 'hang'));
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 40 });
  await pool.ready;
  await assert.rejects(pool.run({ omegas }).promise, /no sweep worker could be started again \(a sweep worker did not load within 0 s\)/);
  assert.ok(w.made.slice(2).every((x) => x.terminated), 'the hung ones are terminated');
});

test('an idle pool sets no timer: the watchdog runs only while chunks are out', async () => {
  const w = workers(() => 'ok');
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 1000 });
  await pool.ready;
  await pool.run({ omegas }).promise;
  await new Promise((r) => setTimeout(r, 300));
  assert.equal(pool.watchdog, null);
  pool.terminate();
});
