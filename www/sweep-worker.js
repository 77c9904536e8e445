/**
 * One worker of the sweep pool (see sweep-pool.js): it loads the WebAssembly engine once and
 * then computes chunks of ω on request, one at a time, each in a single call into the engine.
 *
 * Messages in:  { type: 'init', module? }   (first: the compiled engine, or nothing to load the
 *                 .wasm beside the package's script)
 *               { type: 'chunk', id, params, settings, omegas: Float64Array }
 *               { type: 'map', id, params, settings, omega, spec, from, to }   (rows from…to−1
 *                 of a design map, by map_packed)
 *               { type: 'drop', ids: number[] }   (chunks of a cancelled job, not yet started)
 * Messages out: { type: 'ready' } once the engine is loaded, or { type: 'fatal', message }
 *               { type: 'done', id, data: Float64Array, ms }   (a sweep's 8 blocks of n, or a
 *                 map's 7 of rows × points; then the work done)
 *               { type: 'error', id, message, broken }   (the engine's readable message;
 *                 broken: the engine trapped, and this worker must be replaced)
 *               { type: 'dropped', ids }   (chunks removed by a 'drop'; they get no answer)
 *
 * Chunks are queued here and started from a macrotask, so that a 'drop' sent after a chunk
 * but before the worker reached it is seen first: a cancelled job costs at most the chunk
 * already running.
 */
import init, { map_packed, sweep_packed_steps } from './pkg/vibromotor.js';

/** Chunks received and not yet started, oldest first. */
const queue = [];
/** Whether a drain of the queue is already scheduled. */
let scheduled = false;
/** Whether the engine is loaded; chunks wait in the queue until it is. */
let loaded = false;

/** The engine's errors arrive as Errors with its readable message; a trap as a RuntimeError. */
function messageOf(err) {
  if (typeof err === 'string') return err;
  if (err && typeof err.message === 'string') return err.message;
  return String(err);
}

/** Computes one chunk and posts its result, transferring the buffer instead of copying it. */
function compute(chunk) {
  const t0 = performance.now();
  try {
    const data =
      chunk.type === 'map'
        ? map_packed(chunk.params, chunk.settings, chunk.omega, chunk.spec, chunk.from, chunk.to)
        : sweep_packed_steps(chunk.params, chunk.settings, chunk.omegas);
    self.postMessage({ type: 'done', id: chunk.id, data, ms: performance.now() - t0 }, [
      data.buffer,
    ]);
  } catch (err) {
    // A trap (a Rust panic) may leave the instance's memory inconsistent: compute nothing more
    // here, and let the pool replace this worker.
    const broken = err instanceof WebAssembly.RuntimeError;
    if (broken) {
      loaded = false;
      queue.length = 0;
    }
    self.postMessage({ type: 'error', id: chunk.id, message: messageOf(err), broken });
  }
}

/**
 * Runs one queued chunk, then yields to the event loop before the next, so that messages
 * (new chunks, drops) that arrived meanwhile are handled in between.
 */
function drain() {
  scheduled = false;
  const chunk = queue.shift();
  if (chunk) compute(chunk);
  if (queue.length > 0) schedule();
}

/** A MessageChannel posts a macrotask without setTimeout's clamping. */
const tick = new MessageChannel();
tick.port1.onmessage = drain;

function schedule() {
  if (loaded && !scheduled) {
    scheduled = true;
    tick.port2.postMessage(null);
  }
}

/** Loads the engine once: from the module the page compiled (one compile for all workers, and
 * the only way for the single-file page, whose wasm has no URL), else from beside the script. */
function load(module) {
  init(module ? { module_or_path: module } : undefined).then(
    () => {
      loaded = true;
      self.postMessage({ type: 'ready' });
      if (queue.length > 0) schedule();
    },
    (err) => self.postMessage({ type: 'fatal', message: messageOf(err) }),
  );
}

self.onmessage = (event) => {
  const msg = event.data;
  if (msg.type === 'init') {
    load(msg.module);
  } else if (msg.type === 'chunk' || msg.type === 'map') {
    queue.push(msg);
    schedule();
  } else if (msg.type === 'drop') {
    const ids = new Set(msg.ids);
    const dropped = [];
    for (let i = queue.length - 1; i >= 0; i--) {
      if (ids.has(queue[i].id)) dropped.push(queue.splice(i, 1)[0].id);
    }
    // The pool counts the chunks each worker holds; it learns here which ones will not answer.
    if (dropped.length > 0) self.postMessage({ type: 'dropped', ids: dropped });
  }
};

