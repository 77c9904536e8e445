/**
 * A pool of Web Workers that computes sweeps of the characteristics over ω off the main thread.
 *
 *   import { SweepPool } from './sweep-pool.js';
 *   const pool = new SweepPool({ workers, module });   // default min(4, hardwareConcurrency);
 *                                                      //   module: the compiled engine, if at hand
 *   await pool.ready;
 *   const job = pool.run({ params, settings, omegas, onProgress(done, total) {} });
 *   const result = await job.promise;                   // or job.cancel()
 *   const map = pool.run({ params, settings, map: { spec, omega },     // a design map's rows
 *                          onProgress(rows, total, partial) {} });
 *
 * `result` holds Float64Arrays omega, mean_v2, a_n, a_v, eta, energy_residual, periods and
 * converged (1/0), in the order of `omegas`, plus `steps` (integration steps in all) and `ms`
 * (wall time from run() to the result), and `busyMs` (the workers' time inside the engine,
 * summed). A cancelled job's promise rejects with an Error named
 * 'AbortError'; an engine error rejects it with the engine's readable message.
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
 *
 * Priorities: a request's `priority` (lower first; a sweep's default 0, a map's 1) decides
 * which job's chunks go out first, the oldest first among equals. The page gives the coarse
 * curves 0, the coarse map 1, the refined curves 2 and the refined map 3, so that an edit
 * brings a coarse picture of both within a frame or two, and no curve waits behind a second
 * of map rows.
 *
 * Failures: a worker that throws outside the engine, or falls silent for `stallMs` while it
 * holds chunks (killed, crashed, out of memory: a dead worker sends no word), is terminated and
 * replaced, and its chunks are handed to the others; a chunk that has outlived MAX_ATTEMPTS
 * workers fails its job. The engine's step budget bounds one call (it applies to a whole
 * chunk of ω, to each cell of a map's; a map's chunk is a few hundred cells of some 60 µs
 * each), so a live worker answers well within `stallMs`. A replacement that cannot load is
 * retried a few times; when no worker is left, every job fails with the reason and `onBroken`
 * is told, so a sweep never waits for ever.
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

/** Chunks handed to one worker ahead of time, so that it never waits for the next message. */
const DEPTH = 2;

/**
 * Chunks per worker a job is cut into, at the least: enough for the load to balance and for
 * progress to move, few enough that the workers rarely go back to their event loop (a
 * millisecond each time on a busy machine). For SWEEP-120 MAX_CHUNK_POINTS decides instead
 * (15 chunks of 8); 6, 15 and 30 chunks measured alike within the noise of a loaded machine.
 */
const CHUNKS_PER_WORKER = 4;

/** The most points in one chunk, so that a long sweep still reports progress often. */
const MAX_CHUNK_POINTS = 8;

/**
 * How long a worker holding chunks may stay silent before it is taken for dead (ms): a chunk
 * is one engine call under the step budget (5·10⁷ steps, about half a second), so even a
 * loaded machine answers well within it.
 */
export const STALL_MS = 12_000;

/** Workers a chunk may be handed to before its job fails: a chunk that kills every worker it
 * lands on is not worth more. */
const MAX_ATTEMPTS = 3;

/** Replacement workers that may fail to load, per worker of the pool, before it gives up. */
const RESPAWNS_PER_WORKER = 2;

/** The error a cancelled job's promise rejects with. */
function abortError() {
  const err = new Error('the sweep was cancelled');
  err.name = 'AbortError';
  return err;
}

/** The default pool size: one worker per core, at most four. */
function defaultWorkers() {
  const cores = (typeof navigator !== 'undefined' && navigator.hardwareConcurrency) || 1;
  return Math.min(4, Math.max(1, cores));
}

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
class Job {
  constructor(pool, request) {
    this.params = request.params ?? {};
    this.settings = request.settings ?? {};
    this.onProgress = typeof request.onProgress === 'function' ? request.onProgress : null;
    this.started = performance.now();
    // Lower goes first (see the module comment); a sweep's default before a map's.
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
class MapJob extends Job {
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

/** A fixed set of module workers sharing a queue of sweep jobs, oldest job first. */
export class SweepPool {
  /**
   * @param {{ workers?: number, module?: WebAssembly.Module, workerUrl?: string | URL,
   *           workerType?: 'module' | 'classic', stallMs?: number,
   *           createWorker?: () => Worker, onBroken?: (err: Error) => void }} [options]
   *   module: the compiled engine, sent to each worker (else each loads the .wasm itself);
   *   workerUrl, workerType: the worker's script (the single-file page's comes from a Blob);
   *   createWorker: makes a worker (tests hand in stand-ins).
   */
  constructor({ workers, module, workerUrl, workerType = 'module', stallMs = STALL_MS, createWorker, onBroken } = {}) {
    this.size = Math.max(1, Math.floor(workers ?? defaultWorkers()));
    this.module = module;
    this.stallMs = stallMs;
    this.onBroken = onBroken;
    this.createWorker = createWorker ?? (() => new Worker(workerUrl ?? new URL('./sweep-worker.js', import.meta.url), { type: workerType }));
    this.respawnsLeft = this.size * RESPAWNS_PER_WORKER;
    this.broken = null; // the Error that left the pool without workers, once it has
    this.watchdog = null;
    this.jobs = [];
    this.inflight = new Map(); // chunk id → { job, indices, attempts, slot }
    this.nextId = 1;
    this.slots = [];
    const readies = [];
    for (let i = 0; i < this.size; i++) {
      const slot = this.spawn();
      this.slots.push(slot);
      readies.push(slot.loaded);
    }
    /** Resolves once every worker has loaded the engine; rejects if one cannot. */
    this.ready = Promise.all(readies).then(() => undefined);
    // The rejection is the caller's to handle through `ready`; keep it from being reported twice.
    this.ready.catch(() => {});
  }

  /** Starts one worker; its `loaded` promise settles when the engine is loaded or fails to. */
  spawn() {
    const worker = this.createWorker();
    const slot = { worker, ready: false, busy: 0, heard: 0, dead: false, born: performance.now() };
    slot.loaded = new Promise((resolve, reject) => {
      worker.onmessage = (event) => {
        if (slot.dead) return;
        slot.heard = performance.now();
        const msg = event.data;
        if (msg.type === 'ready') {
          slot.ready = true;
          resolve();
          this.pump();
        } else if (msg.type === 'fatal') {
          reject(new Error(`sweep worker failed to load the engine: ${msg.message}`));
        } else {
          this.receive(slot, msg);
        }
      };
      // A module that fails to load or parse reports here, not through a message; so does an
      // exception thrown outside the engine once loaded, after which the worker is not trusted.
      worker.onerror = (event) => {
        event.preventDefault?.();
        const err = new Error(`sweep worker failed: ${event.message || 'could not load sweep-worker.js'}`);
        if (slot.ready) this.lose(slot, err.message);
        else reject(err);
      };
    });
    slot.loaded.catch(() => {});
    // The compiled engine, or nothing: the worker then loads the .wasm beside its script.
    worker.postMessage({ type: 'init', module: this.module });
    return slot;
  }

  /**
   * Replaces a worker whose engine trapped (a Rust panic): after a trap the instance's memory
   * may be inconsistent, so it must not compute again. The chunks it still held go back to
   * their jobs, to be handed out first.
   */
  replace(slot) {
    this.lose(slot, null);
  }

  /**
   * Terminates `slot`'s worker and starts another in its place. Its chunks go back to their
   * jobs; when `why` is given (the worker died, rather than trapped on its own chunk), each
   * counts as an attempt, and a chunk out of attempts fails its job with `why`.
   */
  lose(slot, why) {
    if (slot.dead) return;
    slot.dead = true;
    slot.worker.terminate();
    for (const [id, entry] of this.inflight) {
      if (entry.slot !== slot) continue;
      this.inflight.delete(id);
      const { job } = entry;
      if (job.settled) continue;
      const attempts = entry.attempts + (why ? 1 : 0);
      if (attempts >= MAX_ATTEMPTS) {
        job.finish(new Error(`${why}, on ${attempts} workers in turn, with the same points (${job.describe(entry.indices)})`));
        this.forget(job);
      } else {
        job.retry.push({ indices: entry.indices, attempts });
      }
    }
    const i = this.slots.indexOf(slot);
    if (i < 0) return;
    const fresh = this.spawn();
    this.slots[i] = fresh;
    fresh.loaded.then(
      () => this.pump(),
      (err) => this.respawnFailed(fresh, err),
    );
  }

  /** A replacement could not load: another is tried while the budget lasts, else the slot goes. */
  respawnFailed(slot, err) {
    const i = this.slots.indexOf(slot);
    if (i < 0) return;
    slot.dead = true;
    slot.worker.terminate();
    if (this.respawnsLeft-- > 0) {
      const fresh = this.spawn();
      this.slots[i] = fresh;
      fresh.loaded.then(
        () => this.pump(),
        (e) => this.respawnFailed(fresh, e),
      );
      return;
    }
    this.slots.splice(i, 1);
    if (this.slots.length > 0) return;
    // No worker is left: nothing would ever answer, so every job fails now, with the reason.
    this.broken = new Error(`no sweep worker could be started again (${err.message})`);
    for (const job of [...this.jobs]) {
      job.finish(this.broken);
      this.forget(job);
    }
    this.onBroken?.(this.broken);
  }

  /**
   * Checks, while chunks are out or wait, that every worker holding some has been heard from
   * lately, and that no replacement takes longer than `stallMs` to load.
   */
  watch() {
    if (this.watchdog !== null || (this.inflight.size === 0 && !this.jobs.some((j) => j.pending))) return;
    this.watchdog = setTimeout(() => {
      this.watchdog = null;
      const now = performance.now();
      const seconds = Math.round(this.stallMs / 1000);
      for (const slot of [...this.slots]) {
        if (slot.busy > 0 && now - slot.heard > this.stallMs) {
          this.lose(slot, `a sweep worker stopped answering for ${seconds} s`);
        } else if (!slot.ready && !slot.dead && now - slot.born > this.stallMs) {
          this.respawnFailed(slot, new Error(`a sweep worker did not load within ${seconds} s`));
        }
      }
      this.pump();
      this.watch();
    }, Math.max(50, this.stallMs / 4));
  }

  /**
   * Starts a sweep; returns `{ promise, cancel }` at once.
   * @param {{ params?: object, settings?: object, omegas: Float64Array | number[],
   *           onProgress?: (done: number, total: number) => void }} request
   */
  run(request) {
    const job = request.map ? new MapJob(this, request) : new Job(this, request);
    if (this.broken) {
      job.promise.catch(() => {});
      job.finish(this.broken);
    } else if (job.units === 0) {
      job.finish();
    } else {
      this.jobs.push(job);
      this.pump();
    }
    return { promise: job.promise, cancel: () => this.cancel(job) };
  }

  /** Cancels every job not yet finished. */
  cancelAll() {
    for (const job of [...this.jobs]) this.cancel(job);
  }

  /** Stops the workers; jobs still running are cancelled first. */
  terminate() {
    this.cancelAll();
    for (const slot of this.slots) {
      slot.dead = true;
      slot.worker.terminate();
    }
    this.slots = [];
    clearTimeout(this.watchdog);
    this.watchdog = null;
  }

  /** Settles `job` as cancelled and tells the workers to drop its chunks they hold. */
  cancel(job) {
    if (job.settled) return;
    // A superseded job is often dropped unawaited; its cancellation is no error to report.
    job.promise.catch(() => {});
    job.finish(abortError());
    this.forget(job);
  }

  /** Removes a settled job from the queue and drops its chunks that workers have not started. */
  forget(job) {
    this.jobs = this.jobs.filter((j) => j !== job);
    const byWorker = new Map();
    for (const [id, entry] of this.inflight) {
      if (entry.job !== job) continue;
      if (!byWorker.has(entry.slot)) byWorker.set(entry.slot, []);
      byWorker.get(entry.slot).push(id);
    }
    for (const [slot, ids] of byWorker) slot.worker.postMessage({ type: 'drop', ids });
    // The chunk a worker is running still answers; `receive` then finds no job waiting for it.
    this.pump();
  }

  /** The job to take a chunk from: the oldest pending one of the most urgent `priority`. */
  first() {
    let best = null;
    for (const j of this.jobs) if (j.pending && (!best || j.priority < best.priority)) best = j;
    return best;
  }

  /** Hands out chunks of the oldest jobs to workers with room in their queue. */
  pump() {
    for (const slot of this.slots) {
      while (slot.ready && !slot.dead && slot.busy < DEPTH) {
        const job = this.first();
        if (!job) return this.watch();
        const { indices, attempts } = job.take();
        const id = this.nextId++;
        this.inflight.set(id, { job, indices, attempts, slot });
        // An idle worker has nothing to say: its silence counts from its first chunk.
        if (slot.busy === 0) slot.heard = performance.now();
        slot.busy++;
        slot.worker.postMessage(...job.message(id, indices));
      }
    }
    this.watch();
  }

  /** Handles a worker's answer for one chunk, or its word that it dropped some. */
  receive(slot, msg) {
    if (msg.type === 'dropped') {
      for (const id of msg.ids) {
        if (this.inflight.delete(id)) slot.busy--;
      }
      this.pump();
      return;
    }
    const entry = this.inflight.get(msg.id);
    if (!entry) return;
    this.inflight.delete(msg.id);
    slot.busy--;
    const { job, indices } = entry;
    if (msg.type === 'error' && msg.broken) this.replace(slot);
    if (!job.settled) {
      if (msg.type === 'error') {
        job.finish(new Error(msg.message));
        this.forget(job);
        return;
      }
      job.store(indices, msg.data, msg.ms);
      if (job.onProgress) {
        // A throwing callback must not stall the pool: report it after the bookkeeping.
        try {
          job.onProgress(job.done, job.units, job.result);
        } catch (err) {
          queueMicrotask(() => {
            throw err;
          });
        }
      }
      if (!job.settled && job.done === job.units) {
        job.finish();
        this.jobs = this.jobs.filter((j) => j !== job);
      }
    }
    this.pump();
  }
}
