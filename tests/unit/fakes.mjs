// Stand-ins for the unit tests: the engine's parameters as `new Simulator().params()` gives
// them, a fake wasm package for engine.js, and timers that run only when told.
import { defaultState } from '../../www/state.js';

/** The paper's values (13)–(14), as the engine reports them. */
export const ENGINE_PARAMS = { mu: 2, h1: 0.1, h2: 0.1, n1: 1, a: 0.5, f2: 0.001, lambda: 100, initial: { u1: 0, u2: 0, v1: 0.05, v2: 0.15 } };
export const ENGINE_SETTINGS = { model: 'penalty', method: 'newmark', switch_rule: 'located', dt: null, periods: null, max_periods: 1000, max_steps: 50_000_000, tolerance: 1e-9, warm_start: false };

/** The page's default state from those. */
export const DEFAULTS = defaultState(ENGINE_PARAMS, ENGINE_SETTINGS, 0.1);

/**
 * A fake wasm package: a Simulator that refuses μ ≤ 0 as the engine does, records what it is
 * given, and traps (a WebAssembly.RuntimeError) in a drawing method when told to. Its exact
 * method has no time step (steps_per_period 0) and its η differs from Newmark's by 1e-6
 * relative; `exactFails` makes the exact method refuse.
 */
/**
 * The engine's performance_packed as the issue defines it (f = ω/2π, m₁·A_n, P = m₁·A_n·f,
 * P_in = m₁·A_v·f): only what the page's SI logic is checked against; the real one is the
 * engine's, tested in Rust and against the native CLI end to end.
 */
export function performancePacked(omegas, v, an, av, eta, m1) {
  const n = omegas.length;
  const out = new Float64Array(6 * n);
  for (let i = 0; i < n; i++) {
    const f = omegas[i] / (2 * Math.PI);
    [f, v[i], m1 * an[i], m1 * an[i] * f, m1 * av[i] * f, eta[i]].forEach((x, b) => (out[b * n + i] = x));
  }
  return out;
}

export function fakeWasm({ stepsPerPeriod = 1000, exactFails = false } = {}) {
  const made = [];
  class Simulator {
    constructor() {
      this.calls = [];
      this.freed = false;
      this.trap = false;
      made.push(this);
    }
    params() { return structuredClone(ENGINE_PARAMS); }
    settings() { return { ...ENGINE_SETTINGS }; }
    omega() { return 0.1; }
    set_params(p) {
      if (!(p.mu > 0)) throw new Error(`mu must be > 0, got ${p.mu}`);
      this.calls.push(['set_params', p]);
    }
    set_settings(s) {
      this.calls.push(['set_settings', s]);
      this.method = s.method;
    }
    set_omega(o) { this.calls.push(['set_omega', o]); }
    set_comparison(kind) {
      if (!['none', 'model', 'method'].includes(kind)) throw new Error(`comparison must be one of "none", "model", "method", got "${kind}"`);
      this.calls.push(['set_comparison', kind]);
    }
    characteristics() {
      this.calls.push(['characteristics']);
      if (this.method === 'exact') return this.exact_characteristics();
      return { steps_per_period: stepsPerPeriod, periods: 4, converged: true, mean_v2: 0.03, a_v: 0.0127, eta: 0.1 };
    }
    exact_characteristics() {
      if (exactFails) throw new Error('the exact method needs more evaluations than its budget');
      return { steps_per_period: 0, periods: 5, converged: true, mean_v2: 0.03, a_v: 0.0127, eta: 0.1 * (1 + 1e-6) };
    }
    draw_curve(canvas, kind) { this.calls.push(['draw_curve', kind]); }
    run_history(tEnd, samples) {
      this.calls.push(['run_history', tEnd, samples]);
      return { dt: 0.01, samples, t_end: tEnd };
    }
    overlay_characteristics() { return undefined; }
    set_chart_units(units) {
      if (!['paper', 'si'].includes(units)) throw new Error(`units must be "paper" or "si", got "${units}"`);
      this.calls.push(['set_chart_units', units]);
    }
    draw_history() {
      if (this.trap) throw new WebAssembly.RuntimeError('unreachable');
      return [10, 990];
    }
    free() { this.freed = true; }
  }
  return { Simulator, made, last_panic: () => 'panicked at src/charts/history.rs: index out of bounds' };
}

/** Timers that fire only on `run(ms)`, in order of their due time. */
export function fakeTimers() {
  let now = 0;
  let id = 0;
  const due = new Map();
  return {
    set(f, ms) {
      due.set(++id, { f, at: now + ms });
      return id;
    },
    clear(i) {
      due.delete(i);
    },
    /** Advances the clock by `ms`, running what falls due. */
    run(ms) {
      const end = now + ms;
      for (;;) {
        const next = [...due.entries()].sort((a, b) => a[1].at - b[1].at)[0];
        if (!next || next[1].at > end) break;
        due.delete(next[0]);
        now = next[1].at;
        next[1].f();
      }
      now = end;
    },
    get pending() {
      return due.size;
    },
  };
}
