// sweep-pool.js with stand-in workers: a worker that dies holding chunks is replaced and its
// chunks finish elsewhere; a sweep that cannot finish fails, with the reason, in bounded time.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SweepPool, FIELDS } from '../../www/sweep-pool.js';
import { MAP_FIELDS } from '../../www/map-grid.js';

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
      received: [],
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
        } else if (msg.type === 'chunk' || msg.type === 'map') {
          w.received.push(msg);
          const gone = kind === 'silent' || (kind.endsWith('after-1') && answered >= 1);
          if (gone && kind.startsWith('throw')) return setImmediate(() => w.onerror?.({ message: 'RangeError: out of memory', preventDefault() {} }));
          if (gone) return;
          answered++;
          if (msg.type === 'map') return w.post({ type: 'done', id: msg.id, data: fakeRows(msg), ms: 1 });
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

/**
 * map_packed's answer for rows from…to−1 of a map, as the fake engine computes it: block b of
 * cell (i, j) holds 1000·j + i + b/10, then the work done.
 */
function fakeRows({ spec, from, to }) {
  const nx = spec.x.points;
  const m = (to - from) * nx;
  const data = new Float64Array(MAP_FIELDS.length * m + 1);
  for (let b = 0; b < MAP_FIELDS.length; b++) {
    for (let r = 0; r < m; r++) data[b * m + r] = 1000 * (from + Math.floor(r / nx)) + (r % nx) + b / 10;
  }
  data[MAP_FIELDS.length * m] = m;
  return data;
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

const spec = { x: { axis: 'omega', min: 0.1, max: 3, points: 30, log: false }, y: { axis: 'mu', min: 0.2, max: 10, points: 50, log: true } };

/** Every cell of a map result is the fake engine's answer for it. */
function assertMap(result) {
  for (let j = 0; j < 50; j++) {
    for (let i = 0; i < 30; i++) {
      MAP_FIELDS.forEach((f, b) => assert.equal(result[f][j * 30 + i], 1000 * j + i + b / 10, `${f} at (${i}, ${j})`));
    }
  }
}

test('a map goes out as runs of whole rows, spread over the map, and comes back complete', async () => {
  const w = workers(() => 'ok');
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 10_000 });
  await pool.ready;
  const seen = [];
  const result = await pool.run({ params: {}, settings: {}, map: { spec, omega: 1 }, onProgress: (rows, total, partial) => seen.push([rows, total, partial.eta.filter(Number.isNaN).length]) }).promise;
  assertMap(result);
  assert.equal(result.steps, 1500);
  const runs = w.made.flatMap((x) => x.received).map((m) => [m.from, m.to]);
  // Every row exactly once, in runs of whole rows.
  assert.deepEqual(runs.flatMap(([a, b]) => Array.from({ length: b - a }, (_, k) => a + k)).sort((a, b) => a - b), Array.from({ length: 50 }, (_, k) => k));
  // The first runs handed out lie far apart (the picture fills in evenly).
  assert.ok(Math.abs(runs[1][0] - runs[0][0]) >= 20, `first runs at rows ${runs[0][0]} and ${runs[1][0]}`);
  // Progress counts rows, and the partial result has NaN exactly where rows are missing.
  assert.deepEqual(seen.at(-1), [50, 50, 0]);
  for (const [rows, , holes] of seen) assert.equal(holes, (50 - rows) * 30);
  pool.terminate();
});

test('a worker that dies holding rows of a map: they are redone by another, the map completes', async () => {
  const w = workers((n) => (n === 0 ? 'silent-after-1' : 'ok'));
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 60 });
  await pool.ready;
  assertMap(await pool.run({ params: {}, settings: {}, map: { spec, omega: 1 } }).promise);
  assert.ok(w.made[0].terminated);
  assert.equal(pool.slots.length, 2);
  pool.terminate();
});

test('rows no worker survives fail the map, naming them', async () => {
  const w = workers(() => 'silent');
  const pool = new SweepPool({ workers: 2, createWorker: w.create, stallMs: 40 });
  await pool.ready;
  await assert.rejects(pool.run({ params: {}, settings: {}, map: { spec, omega: 1 } }).promise, /on 3 workers in turn, with the same points \(rows \d+–\d+ of 50 \(mu from 0.2 to 10\)\)/);
  pool.terminate();
});

test('a sweep asked for after a map still goes out first; lower priorities first', async () => {
  const w = workers(() => 'ok');
  const pool = new SweepPool({ workers: 1, createWorker: w.create, stallMs: 10_000 });
  await pool.ready;
  const map = pool.run({ params: {}, settings: {}, map: { spec, omega: 1 }, priority: 3 });
  const sweep = pool.run({ omegas, priority: 2 });
  const coarse = pool.run({ params: {}, settings: {}, map: { spec: { ...spec, y: { ...spec.y, points: 4 } }, omega: 1 }, priority: 1 });
  await Promise.all([map.promise, sweep.promise, coarse.promise]);
  const order = w.made[0].received.map((m) => (m.type === 'chunk' ? 'sweep' : m.spec.y.points === 4 ? 'coarse' : 'map'));
  // The map's first chunk went out alone (DEPTH 2: its second too), before the others were asked for.
  const firstOther = order.findIndex((k) => k !== 'map');
  const rest = order.slice(firstOther);
  assert.ok(rest.indexOf('coarse') < rest.indexOf('sweep'), order.join(' '));
  assert.ok(rest.lastIndexOf('sweep') < rest.indexOf('map'), order.join(' '));
  pool.terminate();
});
