// export.js: the curves' CSV names each row's model and method in columns of their own, in
// words without commas (a legend name such as "penalty model, exact" holds one).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sweepCsv, sweepSiCsv } from '../../www/export.js';
import { FIELDS } from '../../www/sweep-pool.js';
import { performancePacked } from './fakes.mjs';

const result = (scale) => Object.fromEntries(FIELDS.map((f, k) => [f, Float64Array.of(0.1 * (k + 1) * scale, 0.2 * (k + 1) * scale)]));

test('one row per ω and run, with its model and method first', () => {
  const curves = { primary: result(1), overlay: result(2) };
  const runs = [{ model: 'penalty', method: 'newmark' }, { model: 'penalty', method: 'exact' }];
  const lines = sweepCsv(curves, runs, { header: ['state #omega=1'] }).trimEnd().split('\n');
  assert.equal(lines[0], '# state #omega=1');
  assert.equal(lines[1], ['model', 'method', ...FIELDS].join(','));
  const rows = lines.slice(2).map((l) => l.split(','));
  assert.equal(rows.length, 4);
  for (const r of rows) assert.equal(r.length, 2 + FIELDS.length);
  assert.deepEqual(rows.map((r) => r.slice(0, 2).join(' ')), ['penalty newmark', 'penalty newmark', 'penalty exact', 'penalty exact']);
  // Full precision: each number reads back as the same double.
  assert.equal(Number(rows[3][2 + FIELDS.indexOf('eta')]), curves.overlay.eta[1]);
});

test('without an overlay, only the main run\'s rows', () => {
  const lines = sweepCsv({ primary: result(1), overlay: null }, [{ model: 'clutch', method: 'exact' }, null]).trimEnd().split('\n');
  assert.equal(lines.length, 3);
  assert.ok(lines.slice(1).every((l) => l.startsWith('clutch,exact,')));
});

test('in SI the curves have the CLI’s SI columns, each number the engine’s performance', () => {
  const curves = { omegas: Float64Array.of(10, 20), primary: result(1), overlay: result(2) };
  const runs = [{ model: 'penalty', method: 'exact' }, { model: 'clutch', method: 'exact' }];
  // The engine's performance_packed stands in as the issue defines it: P_in = m₁·A_v·f.
  const conv = { performance_packed: performancePacked };
  const lines = sweepSiCsv(curves, runs, 0.05, conv, { header: ['m1 = 0.05 kg'] }).trimEnd().split('\n');
  assert.equal(lines[1], 'model,method,freq_hz,speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged');
  const rows = lines.slice(2).map((l) => l.split(','));
  assert.equal(rows.length, 4);
  assert.deepEqual(rows[3].slice(0, 2), ['clutch', 'exact']);
  assert.equal(Number(rows[1][2]), 20 / (2 * Math.PI));
  assert.equal(Number(rows[3][6]), 0.05 * curves.overlay.a_v[1] * (20 / (2 * Math.PI)));
  assert.equal(Number(rows[0][8]), curves.primary.energy_residual[0]);
});
