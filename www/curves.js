/**
 * The characteristic curves against ω (the paper's Fig. 3–6), computed off the main thread by
 * the worker pool: a coarse grid first so something shows at once, then the refined grid.
 */
import { SweepPool, FIELDS } from './sweep-pool.js';
import { MAP_FIELDS } from './map-grid.js';
import { MAIN_THREAD_STEPS, COARSE_POINTS } from './defs.js';
import { settingsOf, paramsOf, encodeHash } from './state.js';
import { curveRuns, namesOf } from './runs.js';

/** What the curves of state `s` are: the request for `Curves.start`, one sweep per run of curveRuns. */
export function curvesRequest(s) {
  const runs = curveRuns(s).filter(Boolean);
  const settings = runs.map((run) => settingsOf(s, { mainThread: false, run }));
  return {
    params: paramsOf(s),
    settings,
    min: s['omega-min'],
    max: s['omega-max'],
    points: s['omega-points'],
    log: s.log,
    coarse: COARSE_POINTS,
    // What the curves are of, for their CSV: the state may have moved on when it is saved.
    label: { hash: encodeHash(s), names: namesOf(runs), runs, m1: s.m1 },
  };
}

/** `points` values of ω from `min` to `max`, evenly spaced on a log or a linear scale. */
export function omegaGrid(min, max, points, log) {
  const out = new Float64Array(points);
  for (let i = 0; i < points; i++) {
    const f = points === 1 ? 0 : i / (points - 1);
    out[i] = log ? Math.exp(Math.log(min) + f * Math.log(max / min)) : min + f * (max - min);
  }
  return out;
}

/**
 * A stand-in for the pool when Web Workers cannot start: the same interface, computing one ω
 * at a time on the main thread between tasks, each call under the main thread's step budget
 * (MAIN_THREAD_STEPS, some 50 ms), so the page never freezes for long; a point over it fails
 * the sweep with the engine's message, as a worker's over its own budget does. A map's request
 * (`map`) is computed one row per task (`mapPacked`), each cell under the same budget.
 */
export class MainThreadPool {
  constructor(sweepPacked, mapPacked) {
    this.sweepPacked = sweepPacked;
    this.mapPacked = mapPacked;
    this.ready = Promise.resolve();
  }

  run(request) {
    return request.map ? this.runMap(request) : this.runSweep(request);
  }

  /** Calls `task(i)` for i = 0…n−1, one per macrotask, until done, failed or cancelled. */
  tasks(n, task, result, onProgress) {
    let cancelled = false;
    const promise = new Promise((resolve, reject) => {
      let i = 0;
      const step = () => {
        if (cancelled) {
          const err = new Error('the sweep was cancelled');
          err.name = 'AbortError';
          reject(err);
          return;
        }
        try {
          task(i);
          i += 1;
          onProgress?.(i, n, result);
        } catch (err) {
          reject(err instanceof Error ? err : new Error(String(err)));
          return;
        }
        if (i >= n) resolve(result);
        else setTimeout(step, 0);
      };
      setTimeout(step, 0);
    });
    return { promise, cancel: () => (cancelled = true) };
  }

  /** A map, one row per task: a row of even 400 cells of the exact method takes some 25 ms. */
  runMap({ params, settings, map, onProgress }) {
    const { spec, omega } = map;
    const cols = spec.x.points;
    const result = { steps: 0 };
    for (const f of MAP_FIELDS) result[f] = new Float64Array(cols * spec.y.points).fill(NaN);
    const sliced = { ...settings, max_steps: Math.min(settings.max_steps ?? Infinity, MAIN_THREAD_STEPS) };
    const row = (j) => {
      const data = this.mapPacked(params, sliced, omega, spec, j, j + 1);
      MAP_FIELDS.forEach((f, b) => result[f].set(data.subarray(b * cols, (b + 1) * cols), j * cols));
      result.steps += data[MAP_FIELDS.length * cols];
    };
    return this.tasks(spec.y.points, row, result, onProgress);
  }

  runSweep({ params, settings, omegas, onProgress }) {
    const n = omegas.length;
    const result = {};
    for (const f of FIELDS) result[f] = new Float64Array(n);
    const sliced = { ...settings, max_steps: Math.min(settings.max_steps ?? Infinity, MAIN_THREAD_STEPS) };
    const point = (i) => {
      const data = this.sweepPacked(params, sliced, omegas.slice(i, i + 1));
      FIELDS.forEach((f, b) => (result[f][i] = data[b]));
    };
    return this.tasks(n, point, result, onProgress && ((done, total) => onProgress(done, total)));
  }
}

/** The longest the workers may take to load before the curves are computed on the page (ms). */
const READY_MS = 20_000;

/**
 * Runs the sweeps for the page and keeps the latest finished curves.
 *
 * A new request cancels the running sweep, with one exception: a slider's input during a drag
 * is *patient*, and lets a running coarse stage finish first. Were every input to cancel what
 * runs, a steady drag with inputs closer together than one coarse sweep (a slow machine, or an
 * expensive setting) would show no curve until the pointer stopped. So during a drag the curves
 * follow as fast as coarse sweeps complete; the drag's end (`settle`) starts the last request
 * at once, and that one is computed in full. Typed values, presets and selects never wait: a
 * slow value entered by mistake is corrected as soon as the correction is made.
 */
export class Curves {
  /**
   * @param {object} hooks  onResult(curves), onState(state, text, fraction), onError(message),
   *                        onNotice(message); `sweepPacked` and `mapPacked` are the engine's
   *                        functions for the main-thread fallback (which the maps share).
   */
  constructor({ onResult, onState, onError, onNotice, sweepPacked, mapPacked, pool = {} }) {
    this.hooks = { onResult, onState, onError };
    this.generation = 0;
    this.jobs = [];
    this.latest = null;
    this.waiting = null; // the newest request, not started yet
    this.coarseRunning = false;
    this.fallback = new MainThreadPool(sweepPacked, mapPacked);
    const toPage = (why) => {
      onNotice(`The curves are computed on the page instead of in Web Workers (${why}): more slowly, and only where each point takes under ${MAIN_THREAD_STEPS.toLocaleString('en')} steps.`);
      this.pool = this.fallback;
    };
    try {
      // When the pool loses every worker, the sweep running fails with the reason (onError);
      // the next one is computed on the page.
      this.pool = new SweepPool({ ...pool, onBroken: (err) => toPage(err.message) });
      // Workers that neither load nor fail (a browser that never answers) count as failed.
      let timer;
      const late = new Promise((_, reject) => (timer = setTimeout(() => reject(new Error(`they did not load within ${READY_MS / 1000} s`)), READY_MS)));
      this.ready = Promise.race([this.pool.ready, late])
        .catch((err) => {
          if (this.pool === this.fallback) return;
          this.pool.terminate();
          toPage(`Web Workers could not start: ${err.message}`);
        })
        .finally(() => clearTimeout(timer));
    } catch (err) {
      this.pool = this.fallback;
      this.ready = Promise.resolve();
      onNotice(`The curves are computed on the page (Web Workers are not available here: ${err.message}).`);
    }
  }

  /** Where the curves are computed: 'workers' or 'page'. */
  get where() {
    return this.pool === this.fallback ? 'page' : 'workers';
  }

  /** Cancels whatever is running; a request waiting for it is dropped too. */
  cancel() {
    for (const job of this.jobs) job.cancel();
    this.jobs = [];
    this.waiting = null;
    this.coarseRunning = false;
    this.generation++;
  }

  /**
   * Asks for the curves of `request` = { params, settings: [primary, overlay?], min, max,
   * points, log, coarse, label }; they replace those of any older request, and carry its
   * `label` (what they are of). A `patient` request (a drag's input) waits for a running
   * coarse stage to finish (see the class comment).
   */
  start(request, { patient = false } = {}) {
    if (patient && this.coarseRunning) {
      this.waiting = request; // run() settles it as soon as the coarse stage is in
      return;
    }
    this.cancel();
    this.run(request, this.generation);
  }

  /**
   * A request waiting for a coarse stage starts now (the drag is over, or the stage ended);
   * returns whether there was one.
   */
  settle() {
    if (!this.waiting) return false;
    this.start(this.waiting);
    return true;
  }

  async run(request, generation) {
    const current = () => generation === this.generation;
    await this.ready;
    if (!current()) return;
    const stages = [
      ['coarse', Math.min(request.coarse, request.points)],
      ['refined', request.points],
    ];
    try {
      for (const [stage, points] of stages) {
        if (stage === 'refined' && points <= request.coarse) break;
        const omegas = omegaGrid(request.min, request.max, points, request.log);
        const done = request.settings.map(() => 0);
        const total = omegas.length * request.settings.length;
        this.hooks.onState('running', `computing the ${stage} curves: 0 of ${total} points`, 0);
        this.coarseRunning = stage === 'coarse';
        this.jobs = request.settings.map((settings, k) =>
          this.pool.run({
            params: request.params,
            settings,
            omegas,
            // Both coarse pictures (the curves', then the map's) before either refined one.
            priority: stage === 'coarse' ? 0 : 2,
            onProgress: (d) => {
              done[k] = d;
              const sum = done.reduce((a, b) => a + b, 0);
              if (current()) this.hooks.onState('running', `computing the ${stage} curves: ${sum} of ${total} points`, sum / total);
            },
          }),
        );
        const results = await Promise.all(this.jobs.map((j) => j.promise));
        if (!current()) return;
        this.coarseRunning = false;
        this.latest = { omegas, primary: results[0], overlay: results[1] ?? null, stage, log: request.log, label: request.label };
        this.hooks.onResult(this.latest);
        // The refined stage of an outdated request is not worth its time.
        if (this.settle()) return;
      }
      const ms = this.latest?.primary?.ms;
      this.hooks.onState('done', `${this.latest.omegas.length} points${ms ? ` in ${Math.round(ms)} ms` : ''}`, 1);
    } catch (err) {
      if (err?.name === 'AbortError' || !current()) return;
      // The failure was an outdated request's; the newest may well run.
      if (this.settle()) return;
      this.cancel();
      this.hooks.onState('error', 'the curves could not be computed', 0);
      this.hooks.onError(err?.message ?? String(err));
    }
  }
}
