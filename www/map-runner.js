/**
 * Runs the design maps for the page on the worker pool: a coarse map first, so that a picture
 * shows within a frame or two, then the refined one, row by row (the partial map is reported as
 * its rows come in). DOM-free: the page hands in the pool, the engine's check of a grid and the
 * hooks; tests hand in stand-ins.
 *
 * Cancellation and patience follow the curves (curves.js): a new request cancels what runs,
 * except a slider's input during a drag, which is *patient*: it waits for a running coarse
 * stage to finish, and is itself computed coarse only — a refined map of a second would be
 * cancelled by the drag's next input anyway, after costing the workers a chunk each. The drag's
 * end (`settle`) starts the last request in full, or refines the coarse map it left.
 */
import { COARSE_MAP_POINTS, MAP_FIELDS } from './map-grid.js';

/** The grid `spec` with each axis at most `points` long (same ranges, same scales). */
export function coarseSpec(spec, points) {
  const cap = (a) => ({ ...a, points: Math.min(a.points, points) });
  return { x: cap(spec.x), y: cap(spec.y) };
}

const cells = (spec) => spec.x.points * spec.y.points;

export class MapRunner {
  /**
   * @param {object} hooks
   *   pool(): the pool to run on (the curves' pool, or its main-thread stand-in);
   *   ready: a promise settled once the pool can take work;
   *   axesOf(request, spec): { x, y, si? } — the grid's values, by the engine (`map_axes`), and
 *     in SI the SI grid they stand for (map-si.js);
   *   onResult(map): a stage finished (map.stage 'coarse' or 'refined');
   *   onPartial(map): rows of the refined stage came in (map.stage 'partial');
   *   onState(state, text, fraction): 'running', 'coarse' (left coarse by a drag), 'done',
   *     'error';
   *   onError(message): the map could not be computed (the previous one stays).
   */
  constructor({ pool, ready, axesOf, onResult, onPartial, onState, onError }) {
    Object.assign(this, { pool, ready, axesOf, onResult, onPartial, onState, onError });
    this.generation = 0;
    this.job = null;
    this.waiting = null; // the newest patient request, not started yet
    this.coarseRunning = false;
    this.unrefined = null; // a request a drag left with its coarse map only
    this.coarse = null; // the coarse map of the request running or shown last
  }

  /** Cancels whatever runs; a request waiting for it is dropped too. */
  cancel() {
    this.job?.cancel();
    this.job = null;
    this.how = null;
    this.waiting = null;
    this.unrefined = null;
    this.coarseRunning = false;
    this.generation++;
  }

  /**
   * Asks for the map of `request` = { params, settings, omega, spec, coarse?, label }; it
   * replaces any older one. A `patient` request (a drag's input) waits for a running coarse
   * stage, and stops at its own coarse stage.
   */
  start(request, { patient = false } = {}) {
    if (patient && this.coarseRunning) {
      this.waiting = request;
      return;
    }
    this.cancel();
    this.run(request, this.generation, { coarseOnly: patient });
  }

  /**
   * The drag is over: the request that waited starts now, in full, or the coarse map the drag
   * left is refined. Returns whether there was anything to do.
   */
  settle() {
    if (this.waiting) {
      const request = this.waiting;
      this.waiting = null;
      this.start(request);
      return true;
    }
    if (this.unrefined) {
      const request = this.unrefined;
      this.cancel();
      this.run(request, this.generation, { skipCoarse: true });
      return true;
    }
    // The drag's last request is still in its coarse stage: it goes on to the refined one.
    if (this.how?.coarseOnly) {
      this.how.coarseOnly = false;
      return true;
    }
    return false;
  }

  /** Starts the request that waited for a coarse stage, in place of what ran. */
  next(how) {
    const request = this.waiting;
    this.cancel();
    this.run(request, this.generation, how);
  }

  async run(request, generation, { coarseOnly = false, skipCoarse = false } = {}) {
    const current = () => generation === this.generation;
    await this.ready;
    if (!current()) return;
    const coarse = coarseSpec(request.spec, request.coarse ?? COARSE_MAP_POINTS);
    // A map no larger than the coarse one is computed once, at once.
    const small = cells(coarse) === cells(request.spec);
    const stages = [];
    if (!skipCoarse || small) stages.push(['coarse', small ? request.spec : coarse]);
    if (!small) stages.push(['refined', request.spec]);
    // Read at the end of the coarse stage: a drag that ends meanwhile clears it (`settle`).
    const how = { coarseOnly };
    this.how = how;
    if (skipCoarse && !small) {
      this.coarse = this.coarse?.request === request ? this.coarse : null;
    } else {
      this.coarse = null;
    }
    let last = null;
    try {
      for (const [stage, spec] of stages) {
        if (stage === 'refined' && how.coarseOnly) {
          this.how = null;
          this.unrefined = request;
          this.onState('coarse', `coarse map (${coarse.x.points} × ${coarse.y.points}) while you drag; refined when you let go`, 1);
          return;
        }
        const axes = this.axesOf(request, spec);
        const base = { request, spec, nx: spec.x.points, ny: spec.y.points, x: axes.x, y: axes.y, si: axes.si, label: request.label };
        const total = cells(spec);
        const words = stage === 'coarse' && !small ? 'coarse map' : 'map';
        this.onState('running', `computing the ${words}: 0 of ${total.toLocaleString('en')} cells`, 0);
        this.coarseRunning = stage === 'coarse';
        this.job = this.pool().run({
          params: request.params,
          settings: request.settings,
          map: { spec, omega: request.omega },
          // After the coarse curves, before the refined ones (sweep-pool.js).
          priority: stage === 'coarse' ? 1 : 3,
          onProgress: (rows, all, partial) => {
            if (!current()) return;
            const done = rows * spec.x.points;
            this.onState('running', `computing the ${words}: ${done.toLocaleString('en')} of ${total.toLocaleString('en')} cells`, rows / all);
            if (stage === 'refined' && partial && rows < all) this.onPartial({ ...base, values: partial, stage: 'partial', coarse: this.coarse });
          },
        });
        const result = await this.job.promise;
        if (!current()) return;
        this.job = null;
        this.coarseRunning = false;
        const values = {};
        for (const f of MAP_FIELDS) values[f] = result[f];
        last = { ...base, values, stage: small ? 'refined' : stage, ms: result.ms, steps: result.steps };
        if (stage === 'coarse' && !small) this.coarse = last;
        this.onResult(last);
        // A drag's newer input waited for this coarse stage: it goes next, coarse too.
        if (this.waiting) {
          this.next({ coarseOnly: true });
          return;
        }
      }
      this.how = null;
      this.onState('done', `${last.nx} × ${last.ny} cells in ${Math.round(last.ms)} ms`, 1);
    } catch (err) {
      if (err?.name === 'AbortError' || !current()) return;
      this.coarseRunning = false;
      if (this.waiting) {
        // The failure was an outdated request's; the newest may well run.
        this.next({ coarseOnly: true });
        return;
      }
      this.job = null;
      this.onState('error', 'the map could not be computed', 0);
      this.onError(err?.message ?? String(err));
    }
  }
}
