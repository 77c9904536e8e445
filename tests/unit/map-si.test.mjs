// The design map of a real drive (www/map-si.js, issue 12) with a stand-in for the engine's
// performance_packed: which ω each cell's powers are taken at, the coarse fill of a partial
// map, the CSV with the native CLI's SI columns, and the cell a click sets in SI.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { MAP_FIELDS, MAP_AXES_SI, cellState, cellFields, mapAxes, mapAxis, mapInSystem, MAP_DEFAULTS_SI } from '../../www/map-grid.js';
import { siCells, mapSiCsv, siWhere, SI_MAP_FIELD } from '../../www/map-si.js';
import { fmt } from '../../www/readouts.js';
import { performancePacked } from './fakes.mjs';

/** The engine's performance (fakes.mjs), counting its calls. */
const conv = {
  calls: 0,
  performance_packed(...args) {
    this.calls++;
    return performancePacked(...args);
  },
};

/** A 3 × 2 map over ω (x) and μ (y), standing for f and m₂ of a 50 g drive. */
function map(stage = 'refined') {
  const values = {};
  for (const f of MAP_FIELDS) values[f] = Float64Array.from({ length: 6 }, (_, k) => (f === 'converged' ? 1 : k + 1));
  const si = { spec: { x: { axis: 'freq', points: 3 }, y: { axis: 'm2', points: 2 } }, x: [1, 2, 3], y: [0.01, 0.5], m1: 0.05 };
  const x = si.x.map((f) => 2 * Math.PI * f);
  return { spec: { x: { axis: 'omega' }, y: { axis: 'mu' } }, nx: 3, ny: 2, x, y: [0.2, 10], si, values, stage, request: { omega: 7 } };
}

test('each cell’s powers are taken at its own frequency where f is an axis, else at the map’s', () => {
  const m = map();
  const perf = siCells(m, conv);
  assert.equal(conv.calls, 1, 'one call for the whole grid');
  for (let k = 0; k < 6; k++) {
    const f = m.si.x[k % 3];
    assert.ok(Math.abs(perf.freq_hz[k] - f) < 1e-12, `f of cell ${k}`);
    assert.ok(Math.abs(perf.input_power_w[k] - 0.05 * (k + 1) * f) < 1e-12, `P_in of cell ${k}`);
  }
  // f on y: each row's own; neither: the map's ω for every cell.
  const swapped = { ...map(), spec: { x: { axis: 'mu' }, y: { axis: 'omega' } }, y: [1, 2] };
  assert.deepEqual([...siCells(swapped, conv).freq_hz].map((f) => f * 2 * Math.PI), [1, 1, 1, 2, 2, 2]);
  const fixed = { ...map(), spec: { x: { axis: 'mu' }, y: { axis: 'h' } } };
  assert.ok([...siCells(fixed, conv).freq_hz].every((f) => Math.abs(f * 2 * Math.PI - 7) < 1e-12));
  assert.equal(SI_MAP_FIELD.a_v, 'input_power_w');
});

test('a partial map’s cells not in yet take the coarse map’s values, as its colours do', () => {
  const m = map('partial');
  for (const f of MAP_FIELDS) m.values[f] = Float64Array.from({ length: 6 }, (_, k) => (k < 3 ? k + 1 : NaN));
  const coarse = map('coarse');
  for (const f of MAP_FIELDS) coarse.values[f] = Float64Array.from({ length: 6 }, () => 100);
  m.coarse = coarse;
  const perf = siCells(m, conv);
  assert.deepEqual([...perf.speed_m_s], [1, 2, 3, 100, 100, 100]);
});

test('the SI map’s CSV has the CLI’s SI columns; a cell in words has its units', () => {
  const m = map();
  const perf = siCells(m, conv);
  const lines = mapSiCsv(m, perf, { header: ['state #x'] }).trim().split('\n');
  assert.equal(lines[0], '# state #x');
  assert.equal(lines[1], 'freq,m2,speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged');
  assert.equal(lines.length, 2 + 6);
  const last = lines[2 + 5].split(',');
  assert.deepEqual(last.slice(0, 3), ['3', '0.5', '6']);
  assert.equal(Number(last[5]), perf.input_power_w[5]);
  assert.equal(last.at(-1), 'true');
  assert.equal(siWhere(m, 2, 1, fmt), `f = ${fmt(3)} Hz, m₂ = ${fmt(0.5)} kg`);
});

test('a cell of an SI map sets the drive’s fields; c sets both dampings', () => {
  const s = { units: 'si', freq: 40, m2: 0.15, c1: 1, c2: 2, sameH: false };
  const spec = { x: { axis: 'freq' }, y: { axis: 'c' } };
  assert.deepEqual(cellState(s, spec, 12, 0.5), { ...s, freq: 12, c1: 0.5, c2: 0.5 });
  assert.deepEqual(cellFields(spec), ['freq', 'c1', 'c2']);
  assert.equal(mapAxes('si'), MAP_AXES_SI);
  assert.equal(mapAxis('k').unit, 'N/m');
  assert.ok(mapInSystem({ units: 'si', ...MAP_DEFAULTS_SI }));
  assert.ok(!mapInSystem({ units: 'paper', ...MAP_DEFAULTS_SI }));
});
