/**
 * What the page computes for a state: the main run (the read-outs and the time histories), what
 * is overlaid on it, and the runs the curves are made of, each a model and an integration
 * method; their legend names; and Newmark's error against the exact answer. DOM-free.
 *
 * Two choices decide it. The model select (`state.model`: penalty, clutch, or both overlaid)
 * and the integrator select (`state.method`: Newmark, the paper's; exact, without a time step;
 * or both overlaid). The engine overlays one other run at a time (`set_comparison`), so only one
 * of the two may be "both": choosing "both" in one ends the other's overlay (`oneComparison`).
 *
 * The curves are computed with the exact method whatever the integrator select says: they are
 * the truth the read-outs are compared with, and far cheaper. Only with the integrator's "both"
 * are Newmark's curves drawn as well, under the exact ones, so the two methods can be compared
 * over ω too.
 */

/** The integrator select's values. */
export const METHODS = ['newmark', 'exact', 'both'];

/**
 * A run's legend name, as the engine's charts write it (run_name in crate/src/wasm/convert.rs),
 * so the page's legends and the charts' agree.
 */
export function runName(model, method) {
  if (model === 'clutch') return method === 'exact' ? 'ideal clutch, exact' : 'ideal clutch (λ → ∞)';
  return method === 'exact' ? 'penalty model, exact' : 'penalty model (paper)';
}

/** What the engine computes beside the main run: 'model', 'method' or 'none'. */
export function comparisonOf(s) {
  if (s.model === 'both') return 'model';
  if (s.method === 'both') return 'method';
  return 'none';
}

/** The main run: { model, method } as the engine's settings name them. */
export function mainRun(s) {
  return { model: s.model === 'clutch' ? 'clutch' : 'penalty', method: s.method === 'exact' ? 'exact' : 'newmark' };
}

/** The main run and the overlaid one (or null): the other model, or the other method. */
export function historyRuns(s) {
  const main = mainRun(s);
  const kind = comparisonOf(s);
  if (kind === 'model') return [main, { ...main, model: main.model === 'clutch' ? 'penalty' : 'clutch' }];
  if (kind === 'method') return [main, { ...main, method: main.method === 'exact' ? 'newmark' : 'exact' }];
  return [main, null];
}

/**
 * The runs of the curves: exact, for the model chosen (and the clutch overlaid when the models
 * are); with the integrator's "both", Newmark's first and the exact ones over them.
 */
export function curveRuns(s) {
  const [main, other] = historyRuns(s);
  if (comparisonOf(s) === 'method') return [main, other];
  return [{ ...main, method: 'exact' }, other && { ...other, method: 'exact' }];
}

/** Legend names of a pair of runs, the overlay's null when there is none. */
export const namesOf = (runs) => runs.map((r) => r && runName(r.model, r.method));

/** Whether any run of the main computation is exact (its histories cost per sample, not per step). */
export function usesExact(s) {
  return historyRuns(s).some((r) => r?.method === 'exact');
}

/** Whether the curves are drawn by a run other than the main one (so by another Simulator). */
export function curvesApart(s) {
  const [a, b] = curveRuns(s);
  const [c, d] = historyRuns(s);
  const same = (x, y) => (x === null && y === null) || (x && y && x.model === y.model && x.method === y.method);
  return !(same(a, c) && same(b, d));
}

/**
 * A state in which at most one of the two selects overlays: when both would, the one just
 * chosen keeps its overlay and the other goes back to its first choice (the penalty model, or
 * Newmark's method). Returns { state, note }, `note` saying what was changed (or null).
 */
export function oneComparison(next, prev) {
  if (next.model !== 'both' || next.method !== 'both') return { state: next, note: null };
  if (prev.method === 'both') {
    return {
      state: { ...next, method: 'newmark' },
      note: 'One overlay at a time: the two models are now overlaid, so the integrator went back to Newmark’s method alone.',
    };
  }
  return {
    state: { ...next, model: 'penalty' },
    note: 'One overlay at a time: Newmark’s and the exact motion are now overlaid, so the model went back to the penalty coupling alone.',
  };
}

/** The fields whose relative error the page shows, with their symbols. */
export const ERROR_FIELDS = [
  ['mean_v2', 'v̄₂'],
  ['a_v', 'A_v'],
  ['eta', 'η'],
];

/**
 * Newmark's relative error against the exact characteristics, |newmark/exact − 1| for each of
 * ERROR_FIELDS, and the worst of them (NaN where an exact value is 0 or NaN: no relative error
 * is defined there, and the worst then says so rather than hide it).
 */
export function relativeErrors(newmark, exact) {
  const out = {};
  let worst = 0;
  for (const [f] of ERROR_FIELDS) {
    const e = exact[f] !== 0 && Number.isFinite(exact[f]) ? Math.abs(newmark[f] / exact[f] - 1) : NaN;
    out[f] = e;
    if (!(e <= worst)) worst = e;
  }
  out.worst = worst;
  return out;
}
