/**
 * The engine adapter: the page's one handle on the WebAssembly `Simulator`. It pushes a state's
 * inputs, runs the history and the characteristics, words a refusal the way the page can act
 * on it, and draws. It touches no DOM (canvases are passed through to Rust as they are) and
 * takes the wasm package's namespace as an argument, so node's tests can hand it a stand-in.
 *
 * After a trap (a Rust panic) the instance's objects may be left half-updated — wasm-bindgen's
 * borrow flag of the `Simulator` stays set, and every later call would throw — so the adapter
 * drops that `Simulator` and makes a new one; the caller then runs the accepted state again.
 */
import { AUTO_HISTORY_STEPS, EXACT_HISTORY_SAMPLES, MAX_HISTORY_SAMPLES, control } from './defs.js';
import { defaultState, paramsOf, settingsOf } from './state.js';
import { comparisonOf, curveRuns, curvesApart, usesExact } from './runs.js';
import { SI_CURVE } from './units.js';

/** Whether `e` is a trap of the WebAssembly instance rather than an error the engine returned. */
export const isTrap = (e) => typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;

/**
 * The periods of the time history: the state's N, or when automatic the default N, fewer
 * where that would take over AUTO_HISTORY_STEPS steps, but at least the periods to the
 * steady state plus one (see defs.js).
 */
export function historyPeriods(s, chars) {
  if (!s.periodsAuto) return s.periods;
  const most = control('periods').def;
  const affordable = Math.max(1, Math.floor(AUTO_HISTORY_STEPS / Math.max(1, chars.steps_per_period)));
  const steady = chars.converged ? Math.min(most, chars.periods + 1) : most;
  return Math.min(most, Math.max(affordable, steady));
}

/**
 * Samples of a history of `periods` periods drawn `width` device pixels wide: two per pixel of
 * the window shown, however few periods it shows, within [500, MAX_HISTORY_SAMPLES]. A window
 * under one period cannot be asked for (state.js refuses it), and is read as one here too.
 *
 * Newmark's history costs its steps and its samples are a stride of them; the exact motion
 * costs each sample (a few µs), so where a run is exact (`exact`) the history has one sample
 * per pixel (it has no step to alias) and at most EXACT_HISTORY_SAMPLES.
 */
export function historySamples(s, periods, width, exact = false) {
  const shown = s.window === 'all' ? periods : Math.min(periods, Math.max(1, Number(s.window) || 1));
  const [perPixel, most] = exact ? [1, EXACT_HISTORY_SAMPLES] : [2, MAX_HISTORY_SAMPLES];
  return Math.min(most, Math.max(500, Math.ceil((perPixel * Math.max(1, width) * periods) / shown)));
}

export class Engine {
  /**
   * @param {object} wasm  the wasm package's namespace (Simulator, last_panic, …), initialised
   * @param {{ onTrap?: (message: string) => void }} [hooks]  told when a Simulator is replaced
   */
  constructor(wasm, { onTrap } = {}) {
    this.wasm = wasm;
    this.onTrap = onTrap;
    this.traps = 0;
    this.sim = new wasm.Simulator();
    /**
     * The Simulator the curves are drawn with when they are not the main run's (runs.js,
     * `curvesApart`): the exact curves beside Newmark's read-outs. Its marker and legend names
     * must be the curves' own, and `draw_curve` takes both from the Simulator that draws.
     */
    this.curveSim = null;
    this.curve = null; // { sim, chars } of the state keyed by curveKey
    this.curveKey = null;
    /** The page's default state, read from the engine: the paper's values live there only. */
    this.defaults = defaultState(this.sim.params(), this.sim.settings(), this.sim.omega());
  }

  /**
   * The text of anything thrown: the engine throws Errors with its message; a panic in Rust
   * arrives as an opaque trap, whose real message the engine keeps for `last_panic()`.
   */
  messageOf(e) {
    let panic;
    if (isTrap(e)) {
      try {
        panic = this.wasm.last_panic?.();
      } catch {
        // An instance too broken to say why: the trap's own text follows.
      }
    }
    if (panic) return `internal error in the engine: ${panic}`;
    return typeof e === 'string' ? e : e?.message ?? String(e);
  }

  /** Calls `f(sim)`; a trap replaces the Simulator before the error goes on to the caller. */
  call(f) {
    try {
      return f(this.sim);
    } catch (e) {
      if (isTrap(e)) this.recreate(e);
      throw e;
    }
  }

  /** A new Simulator in place of one a trap may have left inconsistent (the curves' one too). */
  recreate(e) {
    const old = [this.sim, this.curveSim];
    this.sim = new this.wasm.Simulator();
    this.curveSim = null; // made again when the curves are next drawn
    this.curveKey = null;
    this.traps++;
    for (const sim of old) {
      try {
        sim?.free();
      } catch {
        // Its borrow flag may still be set by the trap; the memory is then simply not reused.
      }
    }
    this.onTrap?.(this.messageOf(e));
  }

  /** Pushes a state's inputs into the simulator; throws the engine's Error if one is bad. */
  push(s) {
    this.call((sim) => {
      sim.set_params(paramsOf(s));
      sim.set_settings(settingsOf(s));
      sim.set_omega(s.omega);
      sim.set_comparison(comparisonOf(s));
    });
  }

  /**
   * Pushes a state and runs it: characteristics at ω, then the history drawn `width` device
   * pixels wide. Returns { summary, chars, overlayChars, exact, exactError, periods }: `exact`
   * the exact method's characteristics at the same state (the main run's own when it is
   * exact), for Newmark's error; should the exact method fail where Newmark did not,
   * `exactError` says why and the state stands. Throws the engine's Error on refusal (the
   * simulator then holds no results: run the state in effect again).
   */
  run(s, width) {
    this.push(s);
    return this.call((sim) => {
      const chars = sim.characteristics();
      const overlayChars = sim.overlay_characteristics();
      let exact = chars;
      let exactError = null;
      if (s.method !== 'exact') {
        try {
          exact = this.exactOf(s, sim, overlayChars);
        } catch (e) {
          if (isTrap(e)) throw e;
          [exact, exactError] = [null, this.messageOf(e)];
        }
      }
      const periods = historyPeriods(s, chars);
      const period = (2 * Math.PI) / s.omega;
      const summary = sim.run_history(periods * period, historySamples(s, periods, width, usesExact(s)));
      return { summary, chars, overlayChars, exact, exactError, periods };
    });
  }

  /**
   * The exact characteristics of Newmark's run at state `s`, the cheapest way: the overlay's
   * when the methods are compared; the engine's `exact_characteristics` with the automatic
   * step; with a manual dt, which that call would hand on to the exact method (it would bracket
   * its switches on the dt grid, up to a hundred times slower), the curves' own exact run.
   */
  exactOf(s, sim, overlayChars) {
    if (comparisonOf(s) === 'method') return overlayChars;
    if (settingsOf(s).dt === null) return sim.exact_characteristics();
    return this.curvesRun(s).chars;
  }

  /** Validates a candidate's inputs without running it: null, or the engine's reason. */
  check(s) {
    try {
      this.push(s);
      return null;
    } catch (e) {
      return this.messageOf(e);
    }
  }

  /**
   * A refusal of state `s` in the page's words: the engine's message, except that a step
   * budget's advice names what the page lets one change (with the automatic time step "use a
   * larger time step" is no advice: the chatter bound sets it).
   */
  refusalOf(e, s) {
    if (e?.name !== 'StepBudget') return this.messageOf(e);
    const steps = (x) => Math.round(x).toLocaleString('en');
    const periods = s.periodsAuto ? '' : ', and so do fewer periods N';
    if (s.method === 'exact') {
      // The exact method has no time step: its budget counts evaluations of the exact motion,
      // and a period's search for switches samples mass 1's oscillation, fast where n₁ ≫ ω.
      return `this needs about ${steps(e.needed)} evaluations of the exact motion, over the page's budget of ${steps(e.budget)}: more friction (larger h₁, h₂) settles the motion in fewer periods${periods}, and a higher ω or a softer spring (smaller n₁) needs fewer evaluations in each`;
    }
    const advice = s.dtAuto
      ? 'the automatic time step stays under the chatter bound 2/(λ(1 + 1/μ) + h₁ + h₂/μ), so a smaller λ, a larger μ or a higher ω needs fewer (the ideal clutch model has no such bound)'
      : 'a larger time step needs fewer';
    const exact = ' — or choose the exact integrator, which takes no time steps and has no such bound';
    return `this needs about ${steps(e.needed)} integration steps, over the page's budget of ${steps(e.budget)}: ${advice}${periods}${exact}`;
  }

  /** The engine's settings in effect, e.g. to learn which fields (methods) it knows. */
  settings() {
    return this.call((sim) => sim.settings());
  }

  /** Draws the time histories, labelled in unit system `units` (the paper's by default). */
  drawHistory(canvases, from, to, units = 'paper') {
    return this.call((sim) => {
      // Told at every drawing, so a Simulator made anew (after a trap) labels them rightly too.
      sim.set_chart_units(units);
      return sim.draw_history(...canvases, from, to);
    });
  }

  drawPhase(canvas) {
    return this.call((sim) => sim.draw_phase(canvas));
  }

  /** Draws a design map, marking cell `best`; returns where its cells are (`draw_map`). */
  drawMap(canvas, spec, values, quantity, contours, best) {
    return this.call((sim) => sim.draw_map(canvas, spec, values, quantity, contours, best));
  }

  /** A real drive's map in SI (map-si.js): `speeds` (empty: no target) against `target` m/s. */
  drawMapSi(canvas, spec, m1, values, quantity, contours, best, speeds, target) {
    return this.call((sim) => sim.draw_map_si(canvas, spec, m1, values, quantity, contours, best, speeds, target));
  }

  historySeries() {
    return this.call((sim) => sim.history_series());
  }

  overlaySeries() {
    return this.call((sim) => sim.overlay_series());
  }

  /**
   * Draws the curves of state `s` on `canvases` ({ kind: canvas }) from `curves` (the pool's
   * result, or null for empty charts), by the Simulator of the curves' runs: the main one, or
   * one of their own set to the same state (its characteristics give the marker). Should the
   * engine refuse that one, the main Simulator draws: the curves stay right, only their marker
   * is the main run's. With `si` (units.js' `curvesSi`, for a state in SI) they are drawn
   * against f in Hz in SI values, with the design target's marks.
   */
  drawCurves(s, canvases, curves, log, si = null) {
    const empty = new Float64Array(0);
    this.call((main) => {
      let sim = main;
      if (curvesApart(s)) {
        try {
          sim = this.curvesRun(s).sim;
        } catch (e) {
          if (isTrap(e)) throw e;
        }
      }
      for (const [kind, canvas] of Object.entries(canvases)) {
        if (si) {
          // A real drive (issue 12): against f in Hz, the engine's SI values (units.js,
          // `curvesSi`), the design target's bands and best frequency marked.
          const field = SI_CURVE[kind];
          const values = curves ? si.primary[field] : empty;
          const overlay = curves && si.overlay ? si.overlay[field] : empty;
          sim.draw_curve_si(canvas, kind, curves ? si.primary.freq_hz : empty, values, overlay, log, s.m1, Float64Array.from(si.bands.flat()), si.target?.best?.freq);
          continue;
        }
        sim.draw_curve(canvas, kind, curves ? curves.omegas : empty, curves ? curves.primary[kind] : empty, curves?.overlay ? curves.overlay[kind] : empty, log);
      }
    });
  }

  /**
   * The curves' own Simulator set to state `s` and its characteristics, computed once per
   * state: { sim, chars }. Throws the engine's refusal.
   */
  curvesRun(s) {
    const [primary, overlay] = curveRuns(s);
    const settings = settingsOf(s, { run: primary });
    const key = JSON.stringify([paramsOf(s), settings, s.omega, Boolean(overlay)]);
    if (this.curveKey === key) return this.curve;
    this.curveKey = null; // set again once the run succeeds
    this.curveSim ??= new this.wasm.Simulator();
    const sim = this.curveSim;
    sim.set_params(paramsOf(s));
    sim.set_settings(settings);
    sim.set_omega(s.omega);
    sim.set_comparison(overlay ? 'model' : 'none');
    this.curve = { sim, chars: sim.characteristics() };
    this.curveKey = key;
    return this.curve;
  }
}
