/**
 * The sweep pool's jobs (sweep-pool.js): one request's chunks, what has come back, and how its
 * promise settles.
 *
 * Why chunks: a low ω costs far more steps than a high one (its period is longer at the same
 * step), so the ω list is cut into small interleaved chunks (chunk k takes points k, k+K, …),
 * which cost about the same, and handed out one by one to whichever worker is free. Small
 * chunks also make progress fine-grained and cancellation quick: a cancelled job's chunks that
 * a worker has not started are dropped, so at most the chunk in hand is wasted. With
 * `settings.warm_start` the chunks are runs of neighbouring ω instead (see `contiguous`).
 *
 * A map (`MapJob`) is cut into runs of whole rows instead, each one `map_packed` call, since
 * the engine solves a row by continuation along it; its result holds MAP_FIELDS (map-grid.js),
 * row-major, and `onProgress` gets the partial result too (NaN where a row is not in yet), for
 * a picture that fills in.
 */

import { MAP_FIELDS } from './map-grid.js';

/** The fields of a result, in the order of the blocks the engine packs. */
export const FIELDS = [
  'omega',
  'mean_v2',
  'a_n',
  'a_v',
  'eta',
  'energy_residual',
  'periods',
  'converged',
];

/** Cells in one chunk of a map's rows: at some 60 µs a cell with the exact method, about 25 ms
 * of work, so that progress moves and a cancel waits little, while a worker goes back to its
 * event loop rarely enough not to matter. */
const MAP_CHUNK_CELLS = 400;

/**
 * Chunks per worker a job is cut into, at the least: enough for the load to balance and for
 * progress to move, few enough that the workers rarely go back to their event loop (a
 * millisecond each time on a busy machine). For SWEEP-120 MAX_CHUNK_POINTS decides instead
 * (15 chunks of 8); 6, 15 and 30 chunks measured alike within the noise of a loaded machine.
 */
const CHUNKS_PER_WORKER = 4;

/** The most points in one chunk, so that a long sweep still reports progress often. */
const MAX_CHUNK_POINTS = 8;

/** Cuts indices 0…n−1 into `count` interleaved chunks: chunk k holds k, k+count, k+2·count… */
function interleave(n, count) {
  const chunks = [];
  for (let k = 0; k < count; k++) {
    const indices = [];
    for (let i = k; i < n; i += count) indices.push(i);
    chunks.push(indices);
  }
  return chunks;
}

/**
 * A rough relative cost of one ω, only to balance chunks: the automatic step makes a period
 * cost about max(1, 1/ω) times the steps of a period at ω = 1.
 */
function roughCost(omega) {
  return Math.max(1, 1 / Math.max(omega, 1e-6));
}

/**
 * Cuts the ω list into `count` runs of neighbouring ω (in ascending ω) of about equal rough
 * cost, the costliest first. Used with `settings.warm_start`, where the engine starts each ω
 * from the previous one's steady state: that saves periods only between close ω (measured on
 * SWEEP-120: 0.80 M steps in contiguous chunks of 8 against 0.93 M cold, but 1.7 M when the
 * neighbours in a chunk are 30 points apart).
 */
function contiguous(omegas, count) {
  const order = Array.from(omegas.keys()).sort((i, j) => omegas[i] - omegas[j]);
  const total = order.reduce((sum, i) => sum + roughCost(omegas[i]), 0);
  const chunks = [];
  let indices = [];
  let cost = 0;
  for (const i of order) {
    indices.push(i);
    cost += roughCost(omegas[i]);
    if (cost >= total / count && chunks.length < count - 1) {
      chunks.push(indices);
      indices = [];
      cost = 0;
    }
  }
  if (indices.length > 0) chunks.push(indices);
  return chunks;
}
/**
 * One request: its chunks, what has come back, and how its promise settles. A sweep's units
 * are its ω; a map's (`MapJob`) are its rows.
 */
export class Job {
  constructor(pool, request) {
    this.params = request.params ?? {};
    this.settings = request.settings ?? {};
    this.onProgress = typeof request.onProgress === 'function' ? request.onProgress : null;
    this.started = performance.now();
    // Lower goes first (see sweep-pool.js's module comment); a sweep's default before a map's.
    this.priority = request.priority ?? (request.map ? 1 : 0);
    this.setup(request);
    this.chunks = this.cut(pool);
    this.next = 0;
    // Chunks handed back by a worker that had to be replaced ({ indices, attempts }), handed
    // out again first.
    this.retry = [];
    this.done = 0;
    this.steps = 0;
    this.busyMs = 0;
    this.result = this.empty();
    this.settled = false;
    this.promise = new Promise((resolve, reject) => {
      this.resolve = resolve;
      this.reject = reject;
    });
  }

  /** Reads what the request asks for: its ω. */
  setup({ omegas }) {
    this.omegas = omegas instanceof Float64Array ? omegas : Float64Array.from(omegas ?? []);
    this.units = this.omegas.length;
  }

  /** The ω cut into chunks (lists of indices). */
  cut(pool) {
    const n = this.units;
    const count = Math.min(n, Math.max(pool.size * CHUNKS_PER_WORKER, Math.ceil(n / MAX_CHUNK_POINTS)));
    return this.settings.warm_start ? contiguous(this.omegas, count) : interleave(n, count);
  }

  /** The result's arrays before anything came back. */
  empty() {
    const result = {};
    for (const f of FIELDS) result[f] = new Float64Array(this.units);
    return result;
  }

  /** The message that hands a chunk to a worker, and what it transfers. */
  message(id, indices) {
    const omegas = new Float64Array(indices.length);
    indices.forEach((i, j) => (omegas[j] = this.omegas[i]));
    return [{ type: 'chunk', id, params: this.params, settings: this.settings, omegas }, [omegas.buffer]];
  }

  /** A chunk's points in words, for the message of a chunk that no worker survives. */
  describe(indices) {
    return `ω = ${indices.map((i) => this.omegas[i].toPrecision(3)).join(', ')}`;
  }

  /** Whether chunks are left to hand out. */
  get pending() {
    return !this.settled && (this.retry.length > 0 || this.next < this.chunks.length);
  }

  /** The next chunk to hand out: { indices, attempts } (workers it was handed to before). */
  take() {
    return this.retry.length > 0 ? this.retry.shift() : { indices: this.chunks[this.next++], attempts: 0 };
  }

  /** Copies one chunk's packed blocks to their places in the result arrays. */
  store(indices, data, ms) {
    const m = indices.length;
    FIELDS.forEach((f, b) => {
      const out = this.result[f];
      for (let j = 0; j < m; j++) out[indices[j]] = data[b * m + j];
    });
    this.steps += data[FIELDS.length * m];
    this.busyMs += ms;
    this.done += m;
  }

  finish(err) {
    this.settled = true;
    if (err) {
      this.reject(err);
    } else {
      this.result.steps = this.steps;
      this.result.ms = performance.now() - this.started;
      // Time the workers spent inside the engine, summed: busyMs / (ms · workers) is how well
      // the pool kept them busy.
      this.result.busyMs = this.busyMs;
      this.resolve(this.result);
    }
  }
}

/**
 * A design map's request, `map` = { spec, omega }: map_packed's grid, and the ω of the cells
 * where no axis is ω. Its units are the rows: each is computed by continuation along x in the
 * engine, so a chunk is a run of whole rows (one map_packed call), of about MAP_CHUNK_CELLS
 * cells, and the runs are handed out spread over the map (`spread`), so that a picture drawn
 * from the rows in so far covers it evenly. The result holds MAP_FIELDS, each rows × points
 * long, row-major, NaN until its row is in (which is how a partial map tells its holes).
 */
export class MapJob extends Job {
  setup({ map }) {
    this.spec = map.spec;
    this.omega = map.omega;
    this.cols = map.spec.x.points;
    this.units = map.spec.y.points;
  }

  cut(pool) {
    const rows = this.units;
    const count = Math.min(rows, Math.max(pool.size * CHUNKS_PER_WORKER, Math.ceil((rows * this.cols) / MAP_CHUNK_CELLS)));
    const runs = [];
    for (let k = 0; k < count; k++) {
      const from = Math.floor((k * rows) / count);
      const to = Math.floor(((k + 1) * rows) / count);
      runs.push(Array.from({ length: to - from }, (_, r) => from + r));
    }
    return spread(count).map((k) => runs[k]);
  }

  empty() {
    const result = {};
    for (const f of MAP_FIELDS) result[f] = new Float64Array(this.units * this.cols).fill(NaN);
    return result;
  }

  message(id, rows) {
    const [from, to] = [rows[0], rows[rows.length - 1] + 1];
    return [{ type: 'map', id, params: this.params, settings: this.settings, omega: this.omega, spec: this.spec, from, to }, []];
  }

  describe(rows) {
    const y = this.spec.y;
    return `rows ${rows[0] + 1}–${rows[rows.length - 1] + 1} of ${this.units} (${y.axis} from ${y.min} to ${y.max})`;
  }

  /** A run of rows comes back as map_packed packs it: MAP_FIELDS blocks of rows × points. */
  store(rows, data, ms) {
    const m = rows.length * this.cols;
    const at = rows[0] * this.cols;
    MAP_FIELDS.forEach((f, b) => this.result[f].set(data.subarray(b * m, (b + 1) * m), at));
    this.steps += data[MAP_FIELDS.length * m];
    this.busyMs += ms;
    this.done += rows.length;
  }
}

/**
 * The order 0…count−1 spread out: each next index as far as can be from those before (by
 * bit reversal), so that the first few chunks of a map already span it top to bottom.
 */
function spread(count) {
  let bits = 0;
  while (1 << bits < count) bits++;
  const order = [];
  for (let k = 0; k < 1 << bits; k++) {
    let r = 0;
    for (let b = 0; b < bits; b++) if (k & (1 << b)) r |= 1 << (bits - 1 - b);
    if (r < count) order.push(r);
  }
  return order;
}
