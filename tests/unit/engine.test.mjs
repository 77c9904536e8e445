// engine.js against a fake wasm package: what it sends, how long a history it asks for, how it
// words a step budget's refusal, and a new Simulator after a trap.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Engine, historyPeriods, historySamples, isTrap } from '../../www/engine.js';
import { MAX_HISTORY_SAMPLES } from '../../www/defs.js';
import { DEFAULTS, fakeWasm } from './fakes.mjs';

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
  assert.equal(calls.set_overlay[0], false);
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
