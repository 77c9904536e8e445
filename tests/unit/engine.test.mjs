// engine.js against a fake wasm package: what it sends, how long a history it asks for, how it
// words a step budget's refusal, and a new Simulator after a trap.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Engine, historyPeriods, historySamples, isTrap } from '../../www/engine.js';
import { EXACT_HISTORY_SAMPLES, MAX_HISTORY_SAMPLES } from '../../www/defs.js';
import { DEFAULTS, fakeWasm } from './fakes.mjs';
import { curveRuns } from '../../www/runs.js';
import { settingsOf } from '../../www/state.js';

test('the defaults are read from the engine', () => {
  const engine = new Engine(fakeWasm());
  assert.deepEqual(engine.defaults, DEFAULTS);
  assert.equal(engine.defaults.mu, 2);
  assert.equal(engine.defaults['max-periods'], 1000);
});

test('run() pushes the state and asks for a history sampled for the width drawn', () => {
  const wasm = fakeWasm();
  const engine = new Engine(wasm);
  const r = engine.run({ ...DEFAULTS, omega: 1, mu: 3 }, 1000);
  const calls = Object.fromEntries(wasm.made[0].calls.map(([k, ...v]) => [k, v]));
  assert.equal(calls.set_params[0].mu, 3);
  assert.equal(calls.set_omega[0], 1);
  assert.equal(calls.set_comparison[0], 'none');
  assert.equal(calls.set_settings[0].method, 'newmark');
  // 20 automatic periods of T = 2π, two samples per pixel of the whole run.
  assert.equal(r.periods, 20);
  assert.ok(Math.abs(calls.run_history[0] - 20 * 2 * Math.PI) < 1e-12);
  assert.equal(calls.run_history[1], 2000);
});

test('a window under a period, or a huge N, cannot ask for more than MAX_HISTORY_SAMPLES', () => {
  assert.equal(historySamples({ window: '1' }, 20, 1000), 40_000);
  assert.equal(historySamples({ window: '1e-9' }, 20, 1000), 40_000); // read as one period
  assert.equal(historySamples({ window: 'all' }, 10_000, 4000), 8000);
  assert.equal(historySamples({ window: '1' }, 10_000, 4000), MAX_HISTORY_SAMPLES);
  assert.equal(historySamples({ window: 'all' }, 1, 0), 500);
});

test('the automatic N is shorter where a period is costly, never short of the steady state', () => {
  const auto = { periodsAuto: true };
  assert.equal(historyPeriods(auto, { steps_per_period: 1000, periods: 4, converged: true }), 20);
  assert.equal(historyPeriods(auto, { steps_per_period: 10_000, periods: 4, converged: true }), 6);
  assert.equal(historyPeriods(auto, { steps_per_period: 100_000, periods: 9, converged: true }), 10);
  assert.equal(historyPeriods({ periodsAuto: false, periods: 7 }, { steps_per_period: 1e9 }), 7);
});

test('a refusal keeps the engine\'s message; a step budget\'s names what the page can change', () => {
  const engine = new Engine(fakeWasm());
  assert.equal(engine.check({ ...DEFAULTS, mu: -1 }), 'mu must be > 0, got -1');
  assert.equal(engine.check(DEFAULTS), null);
  const budget = Object.assign(new Error('over'), { name: 'StepBudget', needed: 1.23e8, budget: 5e6 });
  const auto = engine.refusalOf(budget, DEFAULTS);
  assert.match(auto, /about 123,000,000 integration steps, over the page's budget of 5,000,000/);
  assert.match(auto, /smaller λ, a larger μ or a higher ω/);
  assert.match(engine.refusalOf(budget, { ...DEFAULTS, dtAuto: false, periodsAuto: false }), /a larger time step needs fewer, and so do fewer periods N/);
  // Newmark's refusal points to the integrator without a time step; that one's own says no step.
  assert.match(auto, /choose the exact integrator, which takes no time steps/);
  const exact = engine.refusalOf(budget, { ...DEFAULTS, method: 'exact' });
  assert.match(exact, /123,000,000 evaluations of the exact motion/);
  assert.match(exact, /a higher ω or a softer spring \(smaller n₁\) needs fewer evaluations/);
  assert.doesNotMatch(exact, /time step|chatter/);
});

test('after a trap the Simulator is replaced, the caller told, and the error passed on', () => {
  const wasm = fakeWasm();
  const told = [];
  const engine = new Engine(wasm, { onTrap: (m) => told.push(m) });
  const first = engine.sim;
  assert.deepEqual(engine.drawHistory([], 0, 1), [10, 990]);
  first.trap = true;
  assert.throws(() => engine.drawHistory([], 0, 1), (e) => isTrap(e));
  assert.notEqual(engine.sim, first);
  assert.equal(wasm.made.length, 2);
  assert.equal(first.freed, true);
  assert.equal(engine.traps, 1);
  assert.deepEqual(told, ['internal error in the engine: panicked at src/charts/history.rs: index out of bounds']);
  // The new one works, and an ordinary error replaces nothing.
  assert.deepEqual(engine.drawHistory([], 0, 1), [10, 990]);
  assert.throws(() => engine.push({ ...DEFAULTS, mu: 0 }), /mu must be > 0/);
  assert.equal(wasm.made.length, 2);
});

test('each integrator choice sets the main run\'s method and what is compared', () => {
  for (const [method, model, sent, comparison] of [
    ['newmark', 'penalty', 'newmark', 'none'],
    ['exact', 'penalty', 'exact', 'none'],
    ['both', 'clutch', 'newmark', 'method'],
    ['exact', 'both', 'exact', 'model'],
  ]) {
    const wasm = fakeWasm();
    new Engine(wasm).run({ ...DEFAULTS, method, model }, 1000);
    const calls = Object.fromEntries(wasm.made[0].calls.map(([k, ...v]) => [k, v]));
    assert.equal(calls.set_settings[0].method, sent, `${method}/${model}`);
    assert.equal(calls.set_comparison[0], comparison, `${method}/${model}`);
  }
});

test('Newmark\'s run comes with the exact characteristics; a failing exact method leaves the state standing', () => {
  const r = new Engine(fakeWasm()).run(DEFAULTS, 1000);
  assert.equal(r.exact.eta, 0.1 * (1 + 1e-6));
  assert.equal(r.exactError, null);
  const own = new Engine(fakeWasm()).run({ ...DEFAULTS, method: 'exact' }, 1000);
  assert.equal(own.exact, own.chars, 'the exact run is its own reference');
  const failed = new Engine(fakeWasm({ exactFails: true })).run(DEFAULTS, 1000);
  assert.equal(failed.exact, null);
  assert.match(failed.exactError, /more evaluations than its budget/);
  assert.equal(failed.chars.eta, 0.1);
});

test('an exact history is sampled once per pixel and at most EXACT_HISTORY_SAMPLES times', () => {
  assert.equal(historySamples({ window: 'all' }, 20, 1000, true), 1000);
  assert.equal(historySamples({ window: '1' }, 20, 1000, true), EXACT_HISTORY_SAMPLES);
  assert.equal(historySamples({ window: 'all' }, 20, 100, true), 500);
  // Newmark's own history in the same state takes two per pixel.
  assert.equal(historySamples({ window: 'all' }, 20, 1000, false), 2000);
  const wasm = fakeWasm();
  new Engine(wasm).run({ ...DEFAULTS, method: 'both' }, 1000);
  assert.equal(wasm.made[0].calls.find(([k]) => k === 'run_history')[2], 1000, 'an exact overlay is sampled as exact');
});

test('exact curves beside Newmark\'s read-outs are drawn by a Simulator of their own, set once per state', () => {
  const wasm = fakeWasm();
  const engine = new Engine(wasm);
  const s = { ...DEFAULTS, model: 'both' };
  engine.run(s, 1000);
  const canvases = { eta: {}, mean_v2: {} };
  engine.drawCurves(s, canvases, null, true);
  assert.equal(wasm.made.length, 2);
  const own = wasm.made[1];
  const sent = own.calls.find(([k]) => k === 'set_settings')[1];
  assert.equal(sent.method, 'exact');
  assert.equal(own.calls.find(([k]) => k === 'set_comparison')[1], 'model');
  assert.deepEqual(own.calls.filter(([k]) => k === 'draw_curve').map(([, kind]) => kind), ['eta', 'mean_v2']);
  engine.drawCurves(s, canvases, null, true);
  assert.equal(own.calls.filter(([k]) => k === 'characteristics').length, 1, 'computed once for the state');
  assert.equal(wasm.made[0].calls.filter(([k]) => k === 'draw_curve').length, 0);
  // With the integrator's "both" the main Simulator holds the curves' runs and draws them.
  engine.run({ ...DEFAULTS, method: 'both' }, 1000);
  engine.drawCurves({ ...DEFAULTS, method: 'both' }, canvases, null, true);
  assert.equal(wasm.made[0].calls.filter(([k]) => k === 'draw_curve').length, 2);
  assert.equal(wasm.made.length, 2);
});

test('a manual dt goes to Newmark\'s method only: the exact reference and curves are sent none', () => {
  const wasm = fakeWasm();
  const engine = new Engine(wasm);
  const s = { ...DEFAULTS, dtAuto: false, dt: 0.005 };
  const r = engine.run(s, 1000);
  const sent = (sim) => sim.calls.find(([k]) => k === 'set_settings')[1];
  assert.equal(sent(wasm.made[0]).dt, 0.005);
  // The engine's exact_characteristics would hand the dt on: the reference comes from the
  // curves' own Simulator, which is sent none.
  assert.equal(wasm.made.length, 2);
  assert.equal(sent(wasm.made[1]).dt, null);
  assert.equal(sent(wasm.made[1]).method, 'exact');
  assert.equal(r.exact.eta, 0.1 * (1 + 1e-6));
  for (const run of curveRuns(s).filter(Boolean)) assert.equal(settingsOf(s, { run }).dt, null);
  assert.equal(settingsOf({ ...s, method: 'exact' }).dt, null);
  assert.equal(settingsOf({ ...s, method: 'both' }).dt, 0.005);
});
