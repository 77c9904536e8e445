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
import { AUTO_HISTORY_STEPS, MAX_HISTORY_SAMPLES, control } from './defs.js';
import { defaultState, paramsOf, settingsOf } from './state.js';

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
 */
export function historySamples(s, periods, width) {
  const shown = s.window === 'all' ? periods : Math.min(periods, Math.max(1, Number(s.window) || 1));
  return Math.min(MAX_HISTORY_SAMPLES, Math.max(500, Math.ceil((2 * Math.max(1, width) * periods) / shown)));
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

  /** A new Simulator in place of one a trap may have left inconsistent. */
  recreate(e) {
    const old = this.sim;
    this.sim = new this.wasm.Simulator();
    this.traps++;
    try {
      old.free();
    } catch {
      // Its borrow flag may still be set by the trap; the memory is then simply not reused.
    }
    this.onTrap?.(this.messageOf(e));
  }

  /** Pushes a state's inputs into the simulator; throws the engine's Error if one is bad. */
  push(s) {
    this.call((sim) => {
      sim.set_params(paramsOf(s));
      sim.set_settings(settingsOf(s));
      sim.set_omega(s.omega);
      sim.set_overlay(s.model === 'both');
    });
  }

  /**
   * Pushes a state and runs it: characteristics at ω, then the history drawn `width` device
   * pixels wide. Returns { summary, chars, overlayChars, periods }; throws the engine's Error
   * on refusal (the simulator then holds no results: run the state in effect again).
   */
  run(s, width) {
    this.push(s);
    return this.call((sim) => {
      const chars = sim.characteristics();
      const periods = historyPeriods(s, chars);
      const period = (2 * Math.PI) / s.omega;
      const summary = sim.run_history(periods * period, historySamples(s, periods, width));
      return { summary, chars, overlayChars: sim.overlay_characteristics(), periods };
    });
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
    const advice = s.dtAuto
      ? 'the automatic time step stays under the chatter bound 2/(λ(1 + 1/μ) + h₁ + h₂/μ), so a smaller λ, a larger μ or a higher ω needs fewer (the ideal clutch model has no such bound)'
      : 'a larger time step needs fewer';
    const periods = s.periodsAuto ? '' : ', and so do fewer periods N';
    return `this needs about ${steps(e.needed)} integration steps, over the page's budget of ${steps(e.budget)}: ${advice}${periods}`;
  }

  /** The engine's settings in effect, e.g. to learn which fields (methods) it knows. */
  settings() {
    return this.call((sim) => sim.settings());
  }

  drawHistory(canvases, from, to) {
    return this.call((sim) => sim.draw_history(...canvases, from, to));
  }

  drawPhase(canvas) {
    return this.call((sim) => sim.draw_phase(canvas));
  }

  drawCurve(canvas, kind, omegas, values, overlay, log) {
    return this.call((sim) => sim.draw_curve(canvas, kind, omegas, values, overlay, log));
  }

  /** Draws a design map, marking cell `best`; returns where its cells are (`draw_map`). */
  drawMap(canvas, spec, values, quantity, contours, best) {
    return this.call((sim) => sim.draw_map(canvas, spec, values, quantity, contours, best));
  }

  historySeries() {
    return this.call((sim) => sim.history_series());
  }

  overlaySeries() {
    return this.call((sim) => sim.overlay_series());
  }
}
