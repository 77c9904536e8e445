// The design map's DOM-free parts: what a map depends on, what a cell sets, which cell lies
// under a pixel, the picture while rows come in, the URL, the CSV, and the runner's stages,
// patience and cancellation with a stand-in pool.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { MAP_DEFAULTS, MAP_FIELDS, specOf, mapKey, cellState, cellFields, cellAt, composite, bestCell, encodeMap, decodeMap } from '../../www/map-grid.js';
import { MapRunner, coarseSpec } from '../../www/map-runner.js';
import { MainThreadPool } from '../../www/curves.js';
import { encodeHash, decodeHash, linkState, paramsOf, parseNumber } from '../../www/state.js';
import { mapCsv } from '../../www/export.js';
import { DEFAULTS, ENGINE_PARAMS } from './fakes.mjs';

test('the map depends on everything but its own two parameters', () => {
  const spec = specOf(DEFAULTS);
  const key = (s) => mapKey(paramsOf(s), s.omega, { model: 'penalty' }, specOf(s));
  const base = key(DEFAULTS);
  // ω and μ are the axes: a click that sets them leaves the map as it is.
  assert.equal(key({ ...DEFAULTS, omega: 2.5, mu: 7 }), base);
  assert.notEqual(key({ ...DEFAULTS, a: 0.6 }), base);
  assert.notEqual(key({ ...DEFAULTS, 'map-x-points': 50 }), base);
  // Over h (both frictions) neither friction counts; over μ and λ the state's ω does.
  const h = { ...DEFAULTS, 'map-x': 'h', 'map-y': 'lambda' };
  assert.equal(key({ ...h, h1: 0.3, h2: 0.4, lambda: 5 }), key(h));
  assert.notEqual(key({ ...h, omega: 0.7 }), key(h));
  assert.deepEqual(spec, { x: { axis: 'omega', min: 0.1, max: 3, points: 120, log: false }, y: { axis: 'mu', min: 0.2, max: 10, points: 120, log: true } });
  assert.deepEqual(specOf(DEFAULTS, 24).y, { ...spec.y, points: 24 });
});

test('a cell sets its two parameters; h sets both frictions, h1 alone ends "same friction"', () => {
  const s = { ...DEFAULTS, sameH: true };
  const omegaMu = specOf(s);
  assert.deepEqual([cellState(s, omegaMu, 1.5, 4).omega, cellState(s, omegaMu, 1.5, 4).mu], [1.5, 4]);
  const both = cellState(s, { x: { axis: 'h' }, y: { axis: 'a' } }, 0.3, 0.9);
  assert.deepEqual([both.h1, both.h2, both.a, both.sameH], [0.3, 0.3, 0.9, true]);
  const one = cellState(s, { x: { axis: 'h1' }, y: { axis: 'f2' } }, 0.3, -0.01);
  assert.deepEqual([one.h1, one.h2, one.f2, one.sameH], [0.3, DEFAULTS.h2, -0.01, false]);
  assert.deepEqual(cellFields({ x: { axis: 'h' }, y: { axis: 'omega' } }), ['h1', 'h2', 'omega']);
});

test('the cell under a pixel is the one the chart painted there', () => {
  // charts/map.rs paints pixel column q with floor((q + ½)/w · nx), row p with
  // ny − 1 − floor((p + ½)/h · ny); every pixel of an awkward size must map back alike.
  const placed = { left: 72, top: 40, right: 72 + 833, bottom: 40 + 457 };
  const [nx, ny] = [200, 37];
  for (let q = 0; q < 833; q++) {
    const want = Math.floor(((q + 0.5) / 833) * nx);
    for (const f of [0, 0.3, 0.99]) assert.equal(cellAt(placed, nx, ny, placed.left + q + f, 41).i, want, `column ${q}`);
  }
  for (let p = 0; p < 457; p++) {
    assert.equal(cellAt(placed, nx, ny, 100, placed.top + p + 0.5).j, ny - 1 - Math.floor(((p + 0.5) / 457) * ny), `row ${p}`);
  }
  assert.equal(cellAt(placed, nx, ny, 71.9, 100), null);
  assert.equal(cellAt(placed, nx, ny, 905, 100), null);
  assert.equal(cellAt(placed, nx, ny, 100, 497), null);
});

test('rows not in yet are drawn from the coarse map, those in from their own values', () => {
  const cells = (nx, ny, f) => {
    const values = {};
    for (const k of MAP_FIELDS) values[k] = new Float64Array(nx * ny).fill(NaN);
    for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) if (f(i, j) !== null) ((values.eta[j * nx + i] = f(i, j)), (values.converged[j * nx + i] = 1));
    return { nx, ny, values };
  };
  const coarse = cells(3, 3, (i, j) => 100 + 10 * j + i);
  // Rows 0 and 4 of five are in (η there is NaN, as where A_v = 0: still "computed").
  const refined = cells(5, 5, (i, j) => (j === 0 ? i : j === 4 ? NaN : null));
  const out = composite(refined, coarse, 'eta');
  assert.deepEqual(Array.from(out.subarray(0, 5)), [0, 1, 2, 3, 4]);
  assert.ok(out.subarray(20, 25).every(Number.isNaN));
  // Row 2 is the coarse row 1; columns 0, 1, 2, 3, 4 the coarse columns 0, 1, 1, 2, 2 (rounded).
  assert.deepEqual(Array.from(out.subarray(10, 15)), [110, 111, 111, 112, 112]);
  assert.deepEqual(Array.from(composite(refined, null, 'eta').subarray(10, 15)).map(Number.isNaN), [true, true, true, true, true]);
});

test('the best cell: the largest value, but η and A_n with the sign of f₂ (a load counts negative)', () => {
  const map = { spec: { x: { axis: 'omega' }, y: { axis: 'mu' } }, nx: 3, ny: 2, x: [1, 2, 3], y: [1, 2] };
  const eta = [0.1, NaN, -0.3, 0.2, -0.1, 0.05];
  assert.equal(bestCell(map, eta, 'eta', { f2: 0.001 }), 3);
  assert.equal(bestCell(map, eta, 'eta', { f2: -0.001 }), 2, 'under a load the most negative η is the most useful');
  assert.equal(bestCell(map, eta, 'a_n', { f2: -0.001 }), 2);
  assert.equal(bestCell(map, eta, 'mean_v2', { f2: -0.001 }), 3, 'the fastest drift, load or not');
  // f₂ as an axis: each cell's own sign. Row 0 has f₂ = −0.01, row 1 f₂ = +0.01.
  const overF2 = { ...map, spec: { x: { axis: 'omega' }, y: { axis: 'f2' } }, y: [-0.01, 0.01] };
  assert.equal(bestCell(overF2, [0.1, NaN, -0.3, 0.2, -0.1, 0.25], 'eta', { f2: 0.001 }), 2);
  assert.equal(bestCell(overF2, [0.1, NaN, -0.03, 0.2, -0.1, 0.25], 'eta', { f2: 0.001 }), 5);
  assert.equal(bestCell(map, [NaN, NaN, NaN, NaN, NaN, NaN], 'eta', { f2: 1 }), undefined);
});

test('the map settings round-trip through the URL, and bad ones are named', () => {
  const s = { ...DEFAULTS, 'map-x': 'lambda', 'map-x-min': 1, 'map-x-max': 1e4, 'map-x-log': true, 'map-y': 'f2', 'map-y-min': -0.02, 'map-y-max': 0.02, 'map-y-log': false, 'map-y-points': 77, 'map-quantity': 'mean_v2', 'map-contours': false };
  const { values, bad } = decodeHash(encodeHash(s));
  assert.deepEqual(bad, []);
  for (const k of Object.keys(MAP_DEFAULTS)) assert.equal(values[k], s[k], k);
  const q = new URLSearchParams('map-x=muu&map-y-points=2.5&map-x-log=yes&map-quantity=speed&map-x-min=abc');
  const got = {};
  const wrong = [];
  decodeMap(q, (k) => q.has(k), got, wrong, parseNumber);
  assert.deepEqual(got, {});
  assert.deepEqual(wrong.map((b) => b.name).sort(), ['map-quantity', 'map-x', 'map-x-log', 'map-x-min', 'map-y-points']);
  const out = new URLSearchParams();
  encodeMap(DEFAULTS, out);
  assert.equal(out.get('map-y-log'), '1');
});

test('a link whose grid the engine refuses keeps the map defaults and says why', () => {
  const check = (name, cand) => (name === 'map' ? (cand['map-y-min'] <= 0 ? 'a logarithmic y axis must stay above 0' : null) : null);
  const refused = linkState('#mu=3&map-y-min=0&map-x-points=50', DEFAULTS, check);
  assert.equal(refused.next.mu, 3);
  assert.equal(refused.next['map-y-min'], DEFAULTS['map-y-min']);
  assert.equal(refused.next['map-x-points'], DEFAULTS['map-x-points'], 'the grid is one: none of it is taken');
  assert.match(refused.bad.find((b) => b.name === 'map').reason, /above 0; the map keeps its defaults/);
  const kept = linkState('#map-y-min=0.5&map-x-points=50', DEFAULTS, check);
  assert.deepEqual([kept.next['map-y-min'], kept.next['map-x-points'], kept.bad.length], [0.5, 50, 0]);
});

test('the map CSV has the native CLI\'s columns, one row per cell, x fastest', () => {
  const values = {};
  for (const f of MAP_FIELDS) values[f] = Float64Array.from({ length: 6 }, (_, k) => (f === 'converged' ? k % 2 : k + 0.5));
  const map = { spec: { x: { axis: 'omega' }, y: { axis: 'mu' } }, nx: 3, ny: 2, x: [0.1, 1, 3], y: [0.2, 10], values };
  const lines = mapCsv(map, { header: ['state #x'] }).trim().split('\n');
  assert.equal(lines[0], '# state #x');
  assert.equal(lines[1], 'omega,mu,mean_v2,a_n,a_v,eta,energy_residual,periods,converged');
  assert.equal(lines.length, 2 + 6);
  assert.equal(lines[2 + 4], '1,10,4.5,4.5,4.5,4.5,4.5,4.5,false');
  assert.equal(lines[2 + 5].split(',').at(-1), 'true');
});

/** A stand-in pool: each job answers when told, with η = the cell's index + 1000·points. */
function fakePool() {
  const jobs = [];
  return {
    jobs,
    run(request) {
      let reject;
      let resolve;
      const promise = new Promise((res, rej) => ((resolve = res), (reject = rej)));
      const job = {
        request,
        promise,
        cancelled: false,
        cancel() {
          job.cancelled = true;
          const e = new Error('cancelled');
          e.name = 'AbortError';
          reject(e);
        },
        answer() {
          const { spec } = request.map;
          const n = spec.x.points * spec.y.points;
          const out = { ms: 5, steps: n };
          for (const f of MAP_FIELDS) out[f] = Float64Array.from({ length: n }, (_, k) => (f === 'converged' ? 1 : k + 1000 * spec.x.points));
          request.onProgress?.(1, spec.y.points, out);
          resolve(out);
        },
        fail: (message) => reject(new Error(message)),
      };
      jobs.push(job);
      return job;
    },
  };
}

const tick = () => new Promise((r) => setTimeout(r, 0));

function runner(pool) {
  const seen = { results: [], states: [], errors: [], partials: 0 };
  const r = new MapRunner({
    pool: () => pool,
    ready: Promise.resolve(),
    axesOf: (req, spec) => ({ x: new Float64Array(spec.x.points), y: new Float64Array(spec.y.points) }),
    onResult: (m) => seen.results.push(`${m.stage} ${m.nx}x${m.ny}`),
    onPartial: () => seen.partials++,
    onState: (s) => seen.states.push(s),
    onError: (m) => seen.errors.push(m),
  });
  return { r, seen };
}

const request = (points = 120) => ({ params: ENGINE_PARAMS, settings: {}, omega: 0.1, spec: specOf({ ...DEFAULTS, 'map-x-points': points, 'map-y-points': points }) });

test('a map is computed coarse first, then refined, each stage on the pool', async () => {
  const pool = fakePool();
  const { r, seen } = runner(pool);
  r.start(request());
  await tick();
  assert.deepEqual(pool.jobs[0].request.map.spec, coarseSpec(request().spec, 24));
  assert.equal(pool.jobs[0].request.priority, 1);
  pool.jobs[0].answer();
  await tick();
  assert.equal(pool.jobs[1].request.priority, 3);
  pool.jobs[1].answer();
  await tick();
  assert.deepEqual(seen.results, ['coarse 24x24', 'refined 120x120']);
  assert.equal(seen.states.at(-1), 'done');
  // A small map is one stage.
  r.start(request(10));
  await tick();
  pool.jobs[2].answer();
  await tick();
  assert.deepEqual(seen.results.slice(2), ['refined 10x10']);
  assert.equal(pool.jobs.length, 3);
});

test('during a drag: inputs wait for the coarse stage, stop there, and the end refines the last', async () => {
  const pool = fakePool();
  const { r, seen } = runner(pool);
  const first = request();
  r.start(first, { patient: true });
  await tick();
  const second = { ...request(), omega: 0.2 };
  const third = { ...request(), omega: 0.3 };
  r.start(second, { patient: true });
  r.start(third, { patient: true });
  assert.equal(pool.jobs.length, 1, 'the coarse stage runs on; the newest input waits');
  pool.jobs[0].answer();
  await tick();
  await tick();
  assert.equal(pool.jobs.length, 2, 'the waiting input starts at once, the refined stage of the first never');
  assert.equal(pool.jobs[1].request.map.omega, 0.3);
  pool.jobs[1].answer();
  await tick();
  assert.equal(seen.states.at(-1), 'coarse', 'a drag\'s map stays coarse');
  assert.equal(pool.jobs.length, 2);
  assert.equal(r.settle(), true);
  await tick();
  assert.equal(pool.jobs.length, 3);
  assert.deepEqual([pool.jobs[2].request.map.omega, pool.jobs[2].request.map.spec.x.points], [0.3, 120], 'the end refines the last input, skipping its coarse stage');
  pool.jobs[2].answer();
  await tick();
  assert.deepEqual(seen.results, ['coarse 24x24', 'coarse 24x24', 'refined 120x120']);
  assert.equal(seen.states.at(-1), 'done');
  assert.equal(r.settle(), false);
});

test('a drag that ends while its last coarse stage runs goes on to the refined map', async () => {
  const pool = fakePool();
  const { r, seen } = runner(pool);
  r.start(request(), { patient: true });
  await tick();
  // The pointer is let go before the coarse map is in: nothing waits, nothing is left coarse yet.
  assert.equal(r.settle(), true);
  pool.jobs[0].answer();
  await tick();
  assert.equal(pool.jobs.length, 2);
  assert.equal(pool.jobs[1].request.map.spec.x.points, 120);
  pool.jobs[1].answer();
  await tick();
  assert.deepEqual(seen.results, ['coarse 24x24', 'refined 120x120']);
  assert.equal(seen.states.at(-1), 'done');
});

test('a new request cancels the running one; a failure says why and leaves the runner usable', async () => {
  const pool = fakePool();
  const { r, seen } = runner(pool);
  r.start(request());
  await tick();
  r.start({ ...request(), omega: 0.5 });
  await tick();
  assert.equal(pool.jobs[0].cancelled, true);
  pool.jobs[1].fail('the exact integrator cannot solve this case (the coupled modes nearly coincide)');
  await tick();
  assert.deepEqual(seen.errors, ['the exact integrator cannot solve this case (the coupled modes nearly coincide)']);
  assert.equal(seen.states.at(-1), 'error');
  assert.deepEqual(seen.results, []);
  r.start(request(10));
  await tick();
  pool.jobs[2].answer();
  await tick();
  assert.deepEqual(seen.results, ['refined 10x10']);
});

test('without workers a map is computed on the page, one row per task', async () => {
  const calls = [];
  const mapPacked = (params, settings, omega, spec, from, to) => {
    calls.push([from, to, settings.max_steps]);
    const n = (to - from) * spec.x.points;
    const out = new Float64Array(MAP_FIELDS.length * n + 1);
    for (let b = 0; b < MAP_FIELDS.length; b++) for (let k = 0; k < n; k++) out[b * n + k] = from * 100 + k + b / 10;
    out[MAP_FIELDS.length * n] = 7;
    return out;
  };
  const pool = new MainThreadPool(null, mapPacked);
  const spec = specOf({ ...DEFAULTS, 'map-x-points': 4, 'map-y-points': 3 });
  const result = await pool.run({ params: {}, settings: {}, map: { spec, omega: 1 } }).promise;
  assert.deepEqual(calls.map((c) => c.slice(0, 2)), [[0, 1], [1, 2], [2, 3]]);
  assert.ok(calls.every((c) => c[2] === 5_000_000));
  assert.equal(result.eta[2 * 4 + 3], 203 + 0.3);
  assert.equal(result.steps, 21);
});
