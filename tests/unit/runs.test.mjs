// runs.js: which runs the integrator and model selects ask for, one overlay at a time, the
// legend names (the engine's own), and Newmark's relative error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { comparisonOf, curveRuns, curvesApart, historyRuns, namesOf, oneComparison, relativeErrors, runName, usesExact } from '../../www/runs.js';
import { decodeHash, encodeHash, linkState, settingsOf } from '../../www/state.js';
import { DEFAULTS } from './fakes.mjs';

const at = (method, model = 'penalty') => ({ ...DEFAULTS, method, model });

test('the legend names are the engine\'s (run_name in crate/src/wasm/convert.rs)', () => {
  assert.equal(runName('penalty', 'newmark'), 'penalty model (paper)');
  assert.equal(runName('penalty', 'exact'), 'penalty model, exact');
  assert.equal(runName('clutch', 'newmark'), 'ideal clutch (λ → ∞)');
  assert.equal(runName('clutch', 'exact'), 'ideal clutch, exact');
});

test('the paper\'s method is the default, and the curves are exact unless both methods are asked for', () => {
  assert.equal(DEFAULTS.method, 'newmark');
  assert.deepEqual(namesOf(historyRuns(DEFAULTS)), ['penalty model (paper)', null]);
  assert.deepEqual(namesOf(curveRuns(DEFAULTS)), ['penalty model, exact', null]);
  assert.deepEqual(namesOf(curveRuns(at('newmark', 'both'))), ['penalty model, exact', 'ideal clutch, exact']);
  assert.deepEqual(namesOf(curveRuns(at('exact', 'clutch'))), ['ideal clutch, exact', null]);
  // "Both" methods: Newmark's below, the exact over it, in the histories and the curves alike.
  assert.deepEqual(namesOf(historyRuns(at('both'))), ['penalty model (paper)', 'penalty model, exact']);
  assert.deepEqual(namesOf(curveRuns(at('both', 'clutch'))), ['ideal clutch (λ → ∞)', 'ideal clutch, exact']);
});

test('what the engine compares, what it is sent, and when the curves need a Simulator of their own', () => {
  assert.equal(comparisonOf(at('newmark')), 'none');
  assert.equal(comparisonOf(at('both')), 'method');
  assert.equal(comparisonOf(at('exact', 'both')), 'model');
  assert.equal(settingsOf(at('both')).method, 'newmark');
  assert.equal(settingsOf(at('exact', 'both')).method, 'exact');
  assert.equal(settingsOf(at('exact', 'both')).model, 'penalty');
  assert.equal(curvesApart(at('newmark')), true);
  assert.equal(curvesApart(at('newmark', 'both')), true);
  assert.equal(curvesApart(at('exact', 'both')), false);
  assert.equal(curvesApart(at('both', 'clutch')), false);
  assert.equal(usesExact(at('newmark', 'both')), false);
  assert.equal(usesExact(at('both')), true);
  assert.equal(usesExact(at('exact', 'clutch')), true);
});

test('one overlay at a time: the select just chosen keeps its "both", the other goes back', () => {
  const method = oneComparison(at('both', 'both'), at('newmark', 'both'));
  assert.equal(method.state.method, 'both');
  assert.equal(method.state.model, 'penalty');
  assert.match(method.note, /model went back to the penalty coupling/);
  const model = oneComparison(at('both', 'both'), at('both', 'clutch'));
  assert.equal(model.state.model, 'both');
  assert.equal(model.state.method, 'newmark');
  assert.match(model.note, /integrator went back to Newmark/);
  for (const s of [at('both', 'clutch'), at('exact', 'both'), DEFAULTS]) assert.deepEqual(oneComparison(s, DEFAULTS), { state: s, note: null });
});

test('the integrator round-trips through the URL; a link overlaying both keeps the models\' overlay', () => {
  for (const method of ['newmark', 'exact', 'both']) {
    const s = at(method, method === 'both' ? 'clutch' : 'both');
    assert.deepEqual(linkState(encodeHash(s), DEFAULTS, () => null).next, s);
  }
  assert.deepEqual(decodeHash('#method=rk4').bad.map((b) => b.name), ['method']);
  const link = linkState('#method=both&model=both', DEFAULTS, () => null);
  assert.equal(link.next.model, 'both');
  assert.equal(link.next.method, 'newmark');
  assert.deepEqual(link.bad.map((b) => [b.name, b.raw]), [['method', 'both']]);
  assert.match(link.bad[0].reason, /one overlay at a time/);
});

test('Newmark\'s relative error is |newmark/exact − 1|, with the worst of v̄₂, A_v and η', () => {
  const exact = { mean_v2: 0.03, a_v: 0.01, eta: 0.15 };
  const e = relativeErrors({ mean_v2: 0.03 * (1 + 2e-6), a_v: 0.01 * (1 - 5e-6), eta: 0.15 }, exact);
  assert.ok(Math.abs(e.mean_v2 - 2e-6) < 1e-15);
  assert.ok(Math.abs(e.a_v - 5e-6) < 1e-15);
  assert.equal(e.eta, 0);
  assert.equal(e.worst, e.a_v);
  // No relative error where the exact value is 0 or undefined: the worst says so too.
  const none = relativeErrors({ mean_v2: 1e-9, a_v: 0.01, eta: NaN }, { mean_v2: 0, a_v: 0.01, eta: NaN });
  assert.ok(Number.isNaN(none.mean_v2) && Number.isNaN(none.eta) && Number.isNaN(none.worst));
  assert.equal(none.a_v, 0);
});
