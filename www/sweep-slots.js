/**
 * The sweep pool's workers (sweep-pool.js): starting them, their protocol of loading (`init`,
 * then `ready` or `fatal`), and replacing one that dies, throws or falls silent, its chunks
 * handed back to their jobs. SweepPool extends this class with the queue of jobs: the chunks'
 * scheduling (`pump`), the answers (`receive`) and the settling of jobs (`forget`), which the
 * methods here call.
 */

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

/** The default pool size: one worker per core, at most four. */
function defaultWorkers() {
  const cores = (typeof navigator !== 'undefined' && navigator.hardwareConcurrency) || 1;
  return Math.min(4, Math.max(1, cores));
}

/** A fixed set of module workers, each in a slot, replaced when it is lost. */
export class WorkerSlots {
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
}
