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
 * How a request is cut into chunks, and why: sweep-jobs.js. The workers, their loading and
 * their replacement: sweep-slots.js.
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
 * workers (sweep-slots.js) fails its job. The engine's step budget bounds one call (it
 * applies to a whole chunk of ω, to each cell of a map's; a map's chunk is a few hundred
 * cells of some 60 µs each), so a live worker answers well within `stallMs`. A replacement that cannot load is
 * retried a few times; when no worker is left, every job fails with the reason and `onBroken`
 * is told, so a sweep never waits for ever.
 */
import { Job, MapJob } from './sweep-jobs.js';
import { WorkerSlots } from './sweep-slots.js';

export { FIELDS } from './sweep-jobs.js';
export { STALL_MS } from './sweep-slots.js';

/** Chunks handed to one worker ahead of time, so that it never waits for the next message. */
const DEPTH = 2;

/** The error a cancelled job's promise rejects with. */
function abortError() {
  const err = new Error('the sweep was cancelled');
  err.name = 'AbortError';
  return err;
}

/** A fixed set of module workers sharing a queue of sweep jobs, oldest job first. */
export class SweepPool extends WorkerSlots {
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
