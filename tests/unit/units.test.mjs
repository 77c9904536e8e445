// The unit systems (www/units.js, issue 12) with a stand-in for the engine's conversion: the
// page converts no number itself, so the stand-in's arithmetic (the mapping of the issue) is
// only what the logic is checked against; the real conversion is the engine's, tested in Rust
// and against the native CLI by tests/e2e/units.spec.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { DRIVE_PRESETS } from '../../www/defs.js';
import { defaultState, encodeHash, linkState, linkStateByParts, pageCheck } from '../../www/state.js';
import { resolve, switchUnits, targetBands, bestFor, targetText, curvesSi, presetOf, presetState, paperOf } from '../../www/units.js';
import { watts, fmt } from '../../www/readouts.js';
import { performancePacked } from './fakes.mjs';

/** The engine's conversion, as the issue defines it (μ = m₂/m₁, h = c/m₁, n₁ = √(k/m₁), …). */
const conv = {
  drive_params(d) {
    if (!(d.m1 > 0)) throw new Error(`m1 must be > 0 kg, got ${d.m1}`);
    if (!(d.k >= 0)) throw new Error(`k must be ≥ 0 N/m, got ${d.k}`);
    return { mu: d.m2 / d.m1, h1: d.c1 / d.m1, h2: d.c2 / d.m1, n1: Math.sqrt(d.k / d.m1), a: d.F0 / d.m1, f2: d.F2 / d.m1, lambda: d.clambda / d.m1, initial: d.initial };
  },
  drive_of(p, m1) {
    return { m1, m2: p.mu * m1, k: p.n1 * p.n1 * m1, c1: p.h1 * m1, c2: p.h2 * m1, clambda: p.lambda * m1, F0: p.a * m1, F2: p.f2 * m1, initial: p.initial };
  },
  omega_of_freq(f) {
    if (!(f > 0)) throw new Error(`f must be > 0 Hz, got ${f}`);
    return 2 * Math.PI * f;
  },
  freq_of_omega: (w) => w / (2 * Math.PI),
  performance_packed: performancePacked,
  // The map's axes: ω ↔ f, n₁ ↔ k (logarithmic), the others per unit of m₁.
  drive_map_of(spec, m1) {
    const si = { omega: 'freq', mu: 'm2', h1: 'c1', h2: 'c2', h: 'c', n1: 'k', a: 'F0', f2: 'F2', lambda: 'clambda' };
    const axis = (a) => {
      const v = (x) => (a.axis === 'omega' ? x / (2 * Math.PI) : a.axis === 'n1' ? x * x * m1 : x * m1);
      return { axis: si[a.axis], min: v(a.min), max: v(a.max), points: a.points, log: a.log || a.axis === 'n1' };
    };
    return { x: axis(spec.x), y: axis(spec.y) };
  },
  drive_map_spec(params, omega, spec, m1) {
    const paper = { freq: 'omega', m2: 'mu', c1: 'h1', c2: 'h2', c: 'h', k: 'n1', F0: 'a', F2: 'f2', clambda: 'lambda' };
    const axis = (a) => {
      if (!(a.axis in paper)) throw new Error(`axis must be one of the SI quantities, got ${a.axis}`);
      if (a.log && !(a.min > 0)) throw new Error(`a logarithmic axis must stay above 0, got ${a.min}`);
      const v = (x) => (a.axis === 'freq' ? 2 * Math.PI * x : a.axis === 'k' ? Math.sqrt(x / m1) : x / m1);
      return { axis: paper[a.axis], min: v(a.min), max: v(a.max), points: a.points, log: a.log };
    };
    return { x: axis(spec.x), y: axis(spec.y) };
  },
};

const PAPER = { mu: 2, h1: 0.1, h2: 0.1, n1: 1, a: 0.5, f2: 0.001, lambda: 100, initial: { u1: 0, u2: 0, v1: 0.05, v2: 0.15 } };
const DEFAULTS = defaultState(PAPER, { max_periods: 5000 }, 0.1);

test('the default state holds the paper’s system and, waiting, the in-pipe robot in SI', () => {
  assert.equal(DEFAULTS.units, 'paper');
  assert.equal(DEFAULTS.m1, DRIVE_PRESETS.pipe.drive.m1);
  assert.equal(DEFAULTS.freq, DRIVE_PRESETS.pipe.freq);
  assert.equal(DEFAULTS['target-load'], -DEFAULTS.F2);
  assert.equal(resolve(DEFAULTS, ['mu'], conv), DEFAULTS, 'the paper’s system is taken as it is');
});

test('in SI the drive is the truth: an edit derives the paper’s parameters, the load sets F₂', () => {
  const si = resolve({ ...DEFAULTS, units: 'si', m2: 0.2 }, ['m2'], conv);
  assert.equal(si.mu, 0.2 / DEFAULTS.m1);
  assert.equal(si.n1, Math.sqrt(DEFAULTS.k / DEFAULTS.m1));
  assert.equal(si.omega, 2 * Math.PI * DEFAULTS.freq);
  assert.equal(si['omega-max'], 2 * Math.PI * DEFAULTS['freq-max']);
  assert.equal(si.sameH, false, 'c₁ ≠ c₂ is no "same friction"');
  const loaded = resolve({ ...si, 'target-load': 0.2 }, ['target-load'], conv);
  assert.equal(loaded.F2, -0.2);
  assert.equal(loaded.f2, -0.2 / DEFAULTS.m1);
  assert.throws(() => resolve({ ...si, m1: 0 }, ['m1'], conv), /m1 must be > 0 kg/);
  assert.throws(() => resolve({ ...si, freq: 0 }, ['freq'], conv), /f must be > 0 Hz/);
  // A preset, an experiment or a map's cell edits the paper's fields: they become the drive.
  const cell = resolve({ ...si, mu: 4 }, ['mu'], conv);
  assert.equal(cell.m2, 4 * DEFAULTS.m1);
  assert.equal(cell.mu, 4);
});

test('paper → SI → paper restores the paper’s fields exactly; an edit in between converts', () => {
  const paper = { ...DEFAULTS, mu: 3, h1: 0.3, h2: 0.3, omega: 0.7 };
  const to = switchUnits(paper, 'si', null, conv);
  assert.equal(to.state.units, 'si');
  assert.equal(to.state.m2, 3 * paper.m1);
  assert.equal(to.state.freq, 0.7 / (2 * Math.PI));
  assert.equal(to.state.mu, 3, 'the paper’s own values are run, not a rounding of them');
  const back = switchUnits(to.state, 'paper', to.memo, conv);
  for (const k of ['mu', 'h1', 'h2', 'n1', 'a', 'f2', 'lambda', 'omega', 'omega-min', 'omega-max', 'sameH']) assert.equal(back.state[k], paper[k], k);
  // Edited in SI: the paper's fields are the drive's (derived when the edit was run).
  const edited = paperOf({ ...to.state, m2: 0.5 }, conv);
  const after = switchUnits(edited, 'paper', to.memo, conv);
  assert.equal(after.state.mu, 0.5 / paper.m1);
  assert.equal(switchUnits(paper, 'paper', null, conv).state, paper);
});

test('a switch of systems takes the map along: the same physical ranges, and back exactly', () => {
  const paper = { ...DEFAULTS, 'map-y': 'n1', 'map-y-min': 0.5, 'map-y-max': 2, 'map-y-log': false };
  const to = switchUnits(paper, 'si', null, conv);
  const s = to.state;
  assert.deepEqual([s['map-x'], s['map-y']], ['freq', 'k']);
  assert.equal(s['map-x-min'], paper['map-x-min'] / (2 * Math.PI));
  assert.equal(s['map-y-min'], 0.5 * 0.5 * s.m1);
  assert.equal(s['map-y-log'], true, 'k takes only a logarithmic axis');
  assert.equal(s['map-x-points'], paper['map-x-points']);
  const back = switchUnits(s, 'paper', to.memo, conv).state;
  for (const k of ['map-x', 'map-x-min', 'map-x-max', 'map-y', 'map-y-min', 'map-y-max', 'map-y-log']) assert.equal(back[k], paper[k], k);
  // The map edited in SI: converted back by the engine, not restored.
  const edited = switchUnits({ ...paperOf(s, conv), 'map-x-max': 1 }, 'paper', to.memo, conv).state;
  assert.equal(edited['map-x'], 'omega');
  assert.equal(edited['map-x-max'], 2 * Math.PI);
  assert.equal(edited['map-y-log'], true);  // A range with no SI counterpart (a linear n₁ axis from 0 would be a logarithmic k axis
  // from 0) gives way to the SI defaults rather than to a map refused at every edit.
  const fromZero = switchUnits({ ...paper, 'map-y-min': 0 }, 'si', null, conv).state;
  assert.deepEqual([fromZero['map-x'], fromZero['map-y'], fromZero['map-y-min']], ['freq', 'm2', 0.01]);
});

test('a state in SI has an SI map: from a preset, and from a link without one', () => {
  const pipe = presetState(DEFAULTS, DRIVE_PRESETS.pipe);
  assert.deepEqual([pipe['map-x'], pipe['map-x-min'], pipe['map-x-max'], pipe['map-y']], ['freq', 5, 200, 'm2']);
  assert.deepEqual([pipe['map-y-min'], pipe['map-y-max']], DRIVE_PRESETS.pipe.bodyRange);
  const bare = linkState('#units=si&m1=0.05', DEFAULTS, () => null).next;
  assert.deepEqual([bare['map-x'], bare['map-y']], ['freq', 'm2']);
  const own = linkState('#units=si&map-x=k&map-x-min=100&map-x-max=10000&map-x-log=1', DEFAULTS, () => null);
  assert.deepEqual(own.bad, []);
  assert.deepEqual([own.next['map-x'], own.next['map-x-max'], own.next['map-y']], ['k', 10000, 'm2']);
  // A link whose system cannot run falls back to the defaults' system, and to their map.
  const fallback = linkStateByParts(own, DEFAULTS, (t) => (t.units === 'si' ? 'too costly' : null));
  assert.deepEqual([fallback.units, fallback['map-x'], fallback['map-y']], ['paper', 'omega', 'mu']);
});

test('each system links only its own fields; an SI link round-trips', () => {
  const paperHash = encodeHash(DEFAULTS);
  for (const k of ['units', 'm1', 'freq', 'target-speed', 'target-load', 'target-by']) assert.ok(!new URLSearchParams(paperHash.slice(1)).has(k), k);
  const si = resolve({ ...presetState(DEFAULTS, DRIVE_PRESETS.capsule), 'target-speed': 0.005, targetBy: 'eta' }, ['m1'], conv);
  const q = new URLSearchParams(encodeHash(si).slice(1));
  assert.equal(q.get('units'), 'si');
  assert.equal(q.get('target-by'), 'eta');
  for (const k of ['mu', 'omega', 'omega-min', 'target-load']) assert.ok(!q.has(k), k);
  const link = linkState(encodeHash(si), DEFAULTS, () => null);
  assert.deepEqual(link.bad, []);
  for (const k of ['units', 'targetBy', 'm1', 'm2', 'k', 'c1', 'c2', 'clambda', 'F0', 'F2', 'freq', 'freq-min', 'freq-max', 'target-speed']) assert.equal(link.next[k], si[k], k);
  assert.equal(linkState('#units=metric', DEFAULTS, () => null).bad[0].name, 'units');
});

test('the page’s own SI checks: an ordered range of f, a speed ≥ 0', () => {
  const s = { ...DEFAULTS };
  assert.equal(pageCheck('freq-min', 1, s), null);
  assert.match(pageCheck('freq-min', 0, s), /> 0 Hz/);
  assert.match(pageCheck('freq-min', 500, s), /below f_max = 200 Hz/);
  assert.match(pageCheck('freq-max', 4, s), /above f_min = 5 Hz/);
  assert.match(pageCheck('target-speed', -1, s), /≥ 0 m\/s/);
  assert.equal(pageCheck('target-speed', 0, s), null);
});

test('presets: the state of one, and which one the state still is', () => {
  const s = presetState(DEFAULTS, DRIVE_PRESETS.pipe);
  assert.equal(presetOf(s, DRIVE_PRESETS), 'pipe');
  assert.equal(presetOf({ ...s, m2: 0.2 }, DRIVE_PRESETS), null);
  assert.equal(presetOf({ ...presetState(s, DRIVE_PRESETS.capsule) }, DRIVE_PRESETS), 'capsule');
  assert.equal(presetOf({ ...s, units: 'paper' }, DRIVE_PRESETS), null);
  for (const p of Object.values(DRIVE_PRESETS)) {
    assert.ok(p.note.startsWith(p.title), 'the note names the preset');
    assert.ok(p.range[0] < p.freq && p.freq < p.range[1]);
    assert.doesNotThrow(() => conv.drive_params({ ...p.drive, initial: PAPER.initial }));
  }
});

test('target bands: where the speed reaches v, ends placed on the straight line between points', () => {
  const f = [1, 2, 3, 4, 5, 6];
  assert.deepEqual(targetBands(f, [0, 1, 3, 1, 0, 0], 2), [[2.5, 3.5]]);
  assert.deepEqual(targetBands(f, [3, 3, 0, 0, 3, 3], 2), [[1, 2 + 1 / 3], [4 + 2 / 3, 6]]);
  assert.deepEqual(targetBands(f, [3, NaN, 3, 0, 0, 0], 2), [[1, 1], [3, 3 + 1 / 3]], 'a point that is not a number breaks a band');
  assert.deepEqual(targetBands(f, [0, 0, 0, 0, 0, 0], 2), []);
});

test('the best frequency: least input power or highest |η| among the points that reach v', () => {
  const perf = {
    freq_hz: [10, 20, 30, 40],
    speed_m_s: [0.01, 0.03, 0.05, 0.02],
    input_power_w: [1e-3, 4e-3, 9e-3, 2e-3],
    power_w: [0, 0, 0, 0],
    eta: [-0.5, -0.3, -0.4, -0.2],
  };
  assert.equal(bestFor(perf, 0.02, 'power').best.freq, 40);
  assert.equal(bestFor(perf, 0.02, 'eta').best.freq, 30, 'under a load η < 0: its magnitude counts');
  const none = bestFor(perf, 1, 'power');
  assert.equal(none.best, null);
  assert.equal(none.fastest.freq, 30);
});

test('the target in words: the frequency with its speed and input power, or plainly none', () => {
  const s = { ...DEFAULTS, units: 'si', 'target-speed': 0.02 };
  const curves = { omegas: Float64Array.from([10, 20, 30, 40], (f) => 2 * Math.PI * f), primary: { mean_v2: [0.01, 0.03, 0.05, 0.02], a_n: [0, 0, 0, 0], a_v: [1, 2, 3, 0.5], eta: [0.1, 0.2, 0.3, 0.1] }, overlay: null, label: { m1: 0.05 } };
  const si = curvesSi(curves, s, conv);
  assert.equal(si.target.best.freq, 40);
  assert.equal(si.bands.length, 1);
  const text = targetText(si.target, s, fmt, 'refined', watts);
  assert.match(text, /^Best frequency f = 40\.00 Hz: v̄₂ = 0\.02000 m\/s at an input power of 1\.000 W — the least input power among the frequencies from 5 to 200 Hz that reach 0\.02 m\/s against a load of 0\.05 N\.$/);
  const far = { ...s, 'target-speed': 5 };
  assert.equal(targetText(curvesSi(curves, far, conv).target, far, fmt, 'coarse'), 'No frequency from 5 to 200 Hz reaches 5 m/s against a load of 0.05 N: the fastest is 0.05000 m/s, at 30.00 Hz (coarse curves; refining).');
  assert.match(targetText(null, { ...s, 'target-speed': 0 }, fmt), /^Set a required speed/);
  assert.equal(curvesSi(curves, { ...s, 'target-speed': 0 }, conv).target, null);
});

test('powers read with an SI prefix; their data-value stays in W', () => {
  assert.equal(watts(0.007645), '7.645 mW');
  assert.equal(watts(-0.002027), '−2.027 mW');
  assert.equal(watts(2e-5), '20.00 µW');
  assert.equal(watts(1.5), '1.500 W');
  assert.equal(watts(0), '0.000 W');
});
