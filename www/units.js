/**
 * The unit systems of the page (issue 12), DOM-free: the paper's per-unit-mass parameters, or
 * a real drive in SI (kg, N/m, N·s/m, N, Hz). The engine stays dimensionless and converts
 * (`drive_params`, `drive_of`, `omega_of_freq`, `freq_of_omega`, `performance_packed`): no
 * number is converted here, so `conv` below is always the wasm package (or a test's stand-in).
 *
 * In SI the SI fields of the state are the truth and the paper's fields are derived from them
 * by the engine before every run (`resolve`); in the paper's system the reverse, the SI fields
 * waiting untouched. Switching systems converts once, so the physical state is the same; a
 * switch back with nothing edited in between restores the previous fields bit for bit
 * (`switchUnits`' memo), so paper → SI → paper changes no number by a rounding.
 *
 * The design target is page logic on the engine's SI numbers: where the primary curve's speed
 * meets the required speed (`targetBands`) and the frequency that meets it best (`bestFor`).
 */
import { initialOf, paramsOf } from './state.js';
import { MAP_DEFAULTS, MAP_DEFAULTS_SI, MAP_KEYS, mapInSystem, mapSettingsOf, specOf } from './map-grid.js';

/** The fields of the engine's Drive that the state holds (the initial conditions are shared). */
export const DRIVE_FIELDS = ['m1', 'm2', 'k', 'c1', 'c2', 'clambda', 'F0', 'F2'];

/** The paper's parameters that a drive determines (the initial conditions are the same numbers). */
export const PARAM_FIELDS = ['mu', 'h1', 'h2', 'n1', 'a', 'f2', 'lambda'];

/** Frequencies in Hz of the SI state and the ω of the paper's they stand for. */
export const FREQ_PAIRS = [
  ['freq', 'omega'],
  ['freq-min', 'omega-min'],
  ['freq-max', 'omega-max'],
];

/** The state fields each system owns (shown, linked and edited in that system only). */
export const SYSTEM_FIELDS = {
  // "Same friction" is the paper's h₁ = h₂: a drive's c₁ ≠ c₂ ends it, and a switch back
  // restores it with the paper's fields.
  paper: [...PARAM_FIELDS, ...FREQ_PAIRS.map(([, w]) => w), 'sameH'],
  si: [...DRIVE_FIELDS, ...FREQ_PAIRS.map(([f]) => f)],
};

const PAPER_ONLY = new Set(SYSTEM_FIELDS.paper.filter((f) => f !== 'sameH'));
const SI_ONLY = new Set([...SYSTEM_FIELDS.si, 'target-load']);

/** The engine's Drive object of a state (its SI fields and the shared initial conditions). */
export function driveOf(s) {
  const d = {};
  for (const f of DRIVE_FIELDS) d[f] = s[f];
  d.initial = initialOf(s);
  return d;
}

/** The target's load mirrors F₂: a load carried is a force resisting the drive. */
const mirrored = (s) => ({ ...s, 'target-load': s.F2 === undefined ? undefined : -s.F2 });

/**
 * The state with its paper fields derived by the engine from its SI fields. Throws the
 * engine's Error for an unphysical drive ("m1 must be > 0 kg, got 0", "f must be > 0 Hz, got 0").
 */
export function paperOf(s, conv) {
  const p = conv.drive_params(driveOf(s));
  const out = { ...s };
  for (const f of PARAM_FIELDS) out[f] = p[f];
  for (const [f, w] of FREQ_PAIRS) out[w] = conv.omega_of_freq(s[f]);
  // Two frictions that differ cannot be "the same friction".
  if (out.h1 !== out.h2) out.sameH = false;
  return out;
}

/**
 * The state with its SI fields converted by the engine from its paper fields, for the state's
 * m₁ (the one thing the paper's parameters do not say); the paper fields stay as they are.
 */
export function siOf(s, conv) {
  const d = conv.drive_of(paramsOf(s), s.m1);
  const out = { ...s };
  for (const f of DRIVE_FIELDS) out[f] = d[f];
  for (const [f, w] of FREQ_PAIRS) out[f] = conv.freq_of_omega(s[w]);
  return mirrored(out);
}

/**
 * The state a candidate `next` stands for, before it is run. In the paper's system: `next`.
 * In SI, after an edit of `changed`: the target's load sets F₂; an edit of paper fields only
 * (a preset, a guided experiment, a map's cell, a fix) converts them to the drive; a switch of
 * systems (`changed` holds 'units', converted by `switchUnits`) is taken as it is; any other
 * edit derives the paper's fields from the drive. Throws the engine's refusal.
 */
export function resolve(next, changed, conv) {
  if (next.units !== 'si') return next;
  let s = next;
  if (changed.includes('target-load')) s = { ...s, F2: -s['target-load'] };
  if (changed.includes('units')) return mirrored(s);
  const paperEdit = changed.some((n) => PAPER_ONLY.has(n)) && !changed.some((n) => SI_ONLY.has(n));
  return mirrored(paperEdit ? siOf(s, conv) : paperOf(s, conv));
}

/**
 * The fields a system owns, as one object (for the memo's comparison), with the map's settings,
 * whose axes and ranges are the system's too.
 */
const owned = (system, s) => Object.fromEntries([...SYSTEM_FIELDS[system], ...MAP_KEYS].map((f) => [f, s[f]]));

/**
 * The map's settings of state `s` (in its system) converted by the engine into system `to`: the
 * same physical ranges (ω's axis is f's, μ's m₂'s, n₁'s k's — logarithmic —, …), for the
 * drive's m₁. A map not of its own system (none should be), or one the engine refuses in `to`,
 * starts from `to`'s defaults.
 */
function mapSwitched(s, to, conv) {
  const defaults = to === 'si' ? MAP_DEFAULTS_SI : MAP_DEFAULTS;
  if (!mapInSystem(s)) return defaults;
  try {
    if (to === 'paper') return mapSettingsOf(conv.drive_map_spec(paramsOf(s), s.omega, specOf(s), s.m1));
    const si = conv.drive_map_of(specOf(s), s.m1);
    // Checked as the SI map it becomes: a paper range with no SI counterpart (a linear n₁ axis
    // from 0 is a logarithmic k axis from 0) gives way to the SI defaults, not to a map the
    // engine would refuse at every edit.
    conv.drive_map_spec(paramsOf(s), s.omega, si, s.m1);
    return mapSettingsOf(si);
  } catch {
    return defaults;
  }
}
const same = (a, b) => Object.keys(a).every((k) => Object.is(a[k], b[k]));

/**
 * The state in system `to` for state `s`, and the memo for the next switch. `memo` (null at
 * first) remembers the last switch: the fields left behind and those arrived at. A switch back
 * with the arrived fields unedited restores the fields left behind exactly; otherwise the
 * engine converts (paper → SI keeps m₁; SI → paper takes the paper fields already derived).
 */
export function switchUnits(s, to, memo, conv) {
  const from = s.units;
  if (from === to) return { state: s, memo };
  let next;
  if (memo && memo.to === from && same(owned(from, s), memo.arrived)) next = { ...s, ...memo.left, units: to };
  else if (to === 'si') next = { ...siOf(s, conv), ...mapSwitched(s, to, conv), units: 'si' };
  else next = { ...s, ...mapSwitched(s, to, conv), units: 'paper' };
  return { state: mirrored(next), memo: { to, arrived: owned(to, next), left: owned(from, s) } };
}

/** The blocks of `performance_packed`'s answer, in order. */
export const PERFORMANCE_FIELDS = ['freq_hz', 'speed_m_s', 'useful_work_j', 'power_w', 'input_power_w', 'eta'];

/** Which SI block each curve kind draws: speed, useful power, input power, η. */
export const SI_CURVE = { mean_v2: 'speed_m_s', a_n: 'power_w', a_v: 'input_power_w', eta: 'eta' };

/**
 * A sweep result ({ omega, mean_v2, a_n, a_v, eta } arrays at `omegas`) as the engine's SI
 * performance of a drive of vibrating mass m1: { freq_hz: Float64Array, speed_m_s, … }.
 */
export function performanceOf(omegas, run, m1, conv) {
  const n = omegas.length;
  const data = conv.performance_packed(omegas, run.mean_v2, run.a_n, run.a_v, run.eta, m1);
  return Object.fromEntries(PERFORMANCE_FIELDS.map((f, b) => [f, data.subarray(b * n, (b + 1) * n)]));
}

/**
 * Where a curve's speed meets the target `v`: the intervals of frequency [from, to] over which
 * speed ≥ v, each end placed where the straight line between the neighbouring points crosses v
 * (at the grid's end, the end point). Points that are not numbers break an interval.
 */
export function targetBands(freqs, speed, v) {
  const bands = [];
  const meets = (i) => Number.isFinite(speed[i]) && speed[i] >= v;
  const cross = (i, j) => freqs[i] + ((v - speed[i]) / (speed[j] - speed[i])) * (freqs[j] - freqs[i]);
  let from = null;
  for (let i = 0; i < freqs.length; i++) {
    if (meets(i) && from === null) from = i > 0 && Number.isFinite(speed[i - 1]) ? cross(i - 1, i) : freqs[i];
    if (from !== null && !meets(i)) {
      bands.push([from, Number.isFinite(speed[i]) ? cross(i - 1, i) : freqs[i - 1]]);
      from = null;
    }
  }
  if (from !== null) bands.push([from, freqs[freqs.length - 1]]);
  return bands;
}

/**
 * The point of the curves that meets the target speed `v` best: by 'power' the least input
 * power, by 'eta' the largest |η| (under a resisting load, F₂ < 0, A_n and η are negative by
 * the paper's sign convention, so the most efficient point is the most negative η: its
 * magnitude is what counts). Returns { index, freq, speed, inputPower, power, eta } or null
 * when no point meets it; `fastest` is the point of the highest speed either way.
 */
export function bestFor(perf, v, by) {
  let best = null;
  let fastest = null;
  const n = perf.freq_hz.length;
  const score = (i) => (by === 'eta' ? Math.abs(perf.eta[i]) : -perf.input_power_w[i]);
  for (let i = 0; i < n; i++) {
    const speed = perf.speed_m_s[i];
    if (!Number.isFinite(speed)) continue;
    if (fastest === null || speed > perf.speed_m_s[fastest]) fastest = i;
    if (speed < v || !Number.isFinite(score(i))) continue;
    if (best === null || score(i) > score(best)) best = i;
  }
  const point = (i) =>
    i === null ? null : { index: i, freq: perf.freq_hz[i], speed: perf.speed_m_s[i], inputPower: perf.input_power_w[i], power: perf.power_w[i], eta: perf.eta[i] };
  return { best: point(best), fastest: point(fastest) };
}

/**
 * The drive preset (a key of `presets`, DRIVE_PRESETS in defs.js) whose drive and frequency the
 * state holds exactly, or null: the page names the preset only while its values stand.
 */
export function presetOf(s, presets) {
  for (const [key, p] of Object.entries(presets)) {
    if (s.units === 'si' && s.freq === p.freq && DRIVE_FIELDS.every((f) => s[f] === p.drive[f])) return key;
  }
  return null;
}

/**
 * The state of a drive preset: its drive, frequency, curves' and map's ranges in SI, starting at rest
 * (a real drive is switched on from rest; the steady state does not depend on it).
 */
export function presetState(s, preset) {
  const [lo, hi] = preset.range;
  // The map: f over the curves' range by m₂ over the preset's range of bodies.
  const [light, heavy] = preset.bodyRange;
  const map = { 'map-x': 'freq', 'map-x-min': lo, 'map-x-max': hi, 'map-x-log': false, 'map-y': 'm2', 'map-y-min': light, 'map-y-max': heavy, 'map-y-log': true };
  return { ...s, ...preset.drive, ...map, freq: preset.freq, 'freq-min': lo, 'freq-max': hi, u1: 0, u2: 0, v1: 0, v2: 0, units: 'si', 'target-load': -preset.drive.F2 };
}

/**
 * What the curves show in SI, and the target's marks on them: { primary, overlay, bands,
 * target } for `curves` (the pool's result, with the m₁ it was computed for in its label) and
 * the state's target (`target-speed` > 0, best by `targetBy`); `target` is bestFor's answer,
 * null without a target.
 */
export function curvesSi(curves, s, conv) {
  const m1 = curves.label?.m1 ?? s.m1;
  const primary = performanceOf(curves.omegas, curves.primary, m1, conv);
  const overlay = curves.overlay ? performanceOf(curves.omegas, curves.overlay, m1, conv) : null;
  const v = s['target-speed'];
  if (!(v > 0)) return { primary, overlay, bands: [], target: null };
  return { primary, overlay, bands: targetBands(primary.freq_hz, primary.speed_m_s, v), target: bestFor(primary, v, s.targetBy) };
}

/**
 * The design target's answer in words, from curvesSi's `target` at the state `s`: the best
 * frequency in Hz with the speed and input power there, or plainly that no frequency of the
 * curves' range meets it (and the fastest there is). `fmt` formats a number, `power` a power
 * in W; `stage` is the curves' ('coarse' while the refined ones compute).
 */
export function targetText(target, s, fmt, stage, power = (x) => `${fmt(x)} W`) {
  const v = s['target-speed'];
  // The values the user gave are quoted as given (to six digits), the computed ones by `fmt`.
  const given = (x) => String(Number(x.toPrecision(6))).replaceAll('-', '−');
  if (!(v > 0)) return 'Set a required speed v* to mark where this drive reaches it, and the best frequency for it.';
  const load = -s.F2;
  const against = load > 0 ? ` against a load of ${given(load)} N` : load < 0 ? ` with a force of ${given(-load)} N helping` : ' with no load';
  const range = `from ${given(s['freq-min'])} to ${given(s['freq-max'])} Hz`;
  const coarse = stage === 'coarse' ? ' (coarse curves; refining)' : '';
  if (!target) return `Waiting for the curves${against}.`;
  const { best, fastest } = target;
  if (!best) {
    const most = fastest ? ` the fastest is ${fmt(fastest.speed)} m/s, at ${fmt(fastest.freq)} Hz` : ' no point of the curves settled';
    return `No frequency ${range} reaches ${given(v)} m/s${against}:${most}${coarse}.`;
  }
  const by = s.targetBy === 'eta' ? `the highest |η| (${fmt(best.eta)})` : 'the least input power';
  return `Best frequency f = ${fmt(best.freq)} Hz: v̄₂ = ${fmt(best.speed)} m/s at an input power of ${power(best.inputPower)} — ${by} among the frequencies ${range} that reach ${given(v)} m/s${against}${coarse}.`;
}
