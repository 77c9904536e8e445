/**
 * What each numeric control is: its id suffix, symbol, plain-words meaning, slider range and
 * scale, and where its value goes (the engine's Params, ω, the Settings, or the page itself).
 *
 * Defaults of the engine's parameters are not repeated here: the page reads them from the
 * engine (`new Simulator().params()`), so the paper's values live in one place only. The
 * slider ranges are only for exploration; the numeric fields accept any value the engine does.
 */

/** Scales a slider can have: linear, logarithmic, logarithmic with 0 at the far left, integer. */
export const SCALES = ['lin', 'log', 'log0', 'int', 'logint'];

/**
 * kind: 'param' (a field of Params; `path` inside it), 'omega', 'setting' or 'ui'.
 * group: the fieldset the control is shown in.
 */
export const CONTROLS = [
  { name: 'omega', kind: 'omega', group: 'excitation', sym: 'ω', label: 'excitation frequency', min: 0.02, max: 10, scale: 'log' },
  { name: 'a', kind: 'param', path: ['a'], group: 'excitation', sym: 'a', label: 'amplitude of the excitation force a·sin ωt', min: 0, max: 3, scale: 'lin' },
  { name: 'n1', kind: 'param', path: ['n1'], group: 'mass1', sym: 'n₁', label: 'stiffness parameter (spring constant n₁²)', min: 0, max: 5, scale: 'lin' },
  { name: 'h1', kind: 'param', path: ['h1'], group: 'mass1', sym: 'h₁', label: 'viscous friction of mass 1', min: 0.001, max: 10, scale: 'log0' },
  { name: 'mu', kind: 'param', path: ['mu'], group: 'mass2', sym: 'μ', label: 'mass of mass 2 (mass 1 is the unit)', min: 0.01, max: 100, scale: 'log' },
  { name: 'h2', kind: 'param', path: ['h2'], group: 'mass2', sym: 'h₂', label: 'viscous friction of mass 2', min: 0.001, max: 10, scale: 'log0' },
  { name: 'f2', kind: 'param', path: ['f2'], group: 'mass2', sym: 'f₂', label: 'constant force on mass 2 (< 0: a load against forward drift)', min: -0.05, max: 0.05, scale: 'lin' },
  { name: 'lambda', kind: 'param', path: ['lambda'], group: 'coupling', sym: 'λ', label: 'friction of the one-way coupling (penalty coefficient)', min: 0.1, max: 10000, scale: 'log0' },
  { name: 'u1', kind: 'param', path: ['initial', 'u1'], group: 'initial', sym: 'u₁(0)', label: 'initial displacement of mass 1', min: -2, max: 2, scale: 'lin' },
  { name: 'u2', kind: 'param', path: ['initial', 'u2'], group: 'initial', sym: 'u₂(0)', label: 'initial displacement of mass 2', min: -2, max: 2, scale: 'lin' },
  { name: 'v1', kind: 'param', path: ['initial', 'v1'], group: 'initial', sym: 'du₁/dt(0)', label: 'initial velocity of mass 1', min: -1, max: 1, scale: 'lin' },
  { name: 'v2', kind: 'param', path: ['initial', 'v2'], group: 'initial', sym: 'du₂/dt(0)', label: 'initial velocity of mass 2', min: -1, max: 1, scale: 'lin' },
  { name: 'dt', kind: 'setting', group: 'numerics', sym: 'dt', label: 'integration time step (manual; the period is split into whole steps)', min: 1e-5, max: 1, scale: 'log' },
  { name: 'periods', kind: 'ui', group: 'numerics', sym: 'N', label: 'excitation periods simulated for the time histories', min: 1, max: 200, scale: 'int', def: 20 },
  { name: 'max-periods', kind: 'setting', group: 'numerics', sym: 'N_max', label: 'most periods allowed to reach the steady state', min: 10, max: 100000, scale: 'logint' },
  { name: 'omega-min', kind: 'ui', group: 'sweep', sym: 'ω_min', label: 'lowest ω of the curves', min: 0.01, max: 10, scale: 'log', def: 0.05 },
  { name: 'omega-max', kind: 'ui', group: 'sweep', sym: 'ω_max', label: 'highest ω of the curves', min: 0.02, max: 20, scale: 'log', def: 5 },
  { name: 'omega-points', kind: 'ui', group: 'sweep', sym: 'points', label: 'number of ω points of the refined curves', min: 5, max: 1000, scale: 'logint', def: 120 },
];

/** The fieldsets, in display order, with their legends. */
export const GROUPS = [
  ['excitation', 'Excitation of mass 1'],
  ['mass1', 'Mass 1 — the vibrating mass (unit mass)'],
  ['mass2', 'Mass 2 — the translating mass'],
  ['coupling', 'One-way coupling (acts while du₁/dt > du₂/dt)'],
  ['initial', 'Initial conditions (eq. 14)'],
  ['numerics', 'Numerics'],
  ['sweep', 'Characteristic curves (ω range)'],
];

/** Choices that are not numbers, with their defaults; they live in the URL hash too. */
export const FLAGS = {
  model: 'penalty', // 'penalty' | 'clutch' | 'both'
  method: 'newmark', // the integrator of the read-outs and histories: 'newmark' | 'exact' | 'both' (runs.js)
  dtAuto: true,
  sameH: true,
  window: 'all', // 'all' or a number of last periods
  periodsAuto: true, // the time history's length chosen by the page (AUTO_HISTORY_STEPS)
  log: true,
  rule: 'located', // 'located' | 'stepstart'
};

/**
 * Integration steps one main-thread request may take: at about 10 ns a step in WebAssembly,
 * some 50 ms, so that no edit freezes the page; larger requests are refused with the engine's
 * message (which says what to change).
 */
export const MAIN_THREAD_STEPS = 5_000_000;

/**
 * Integration steps the automatic time history may take: its N is the control's default (20
 * periods) where a period is cheap, fewer where one takes many steps (low ω), but never fewer
 * than it took to reach the steady state plus one, so the steady motion always shows. 60 000
 * steps take about a millisecond; a longer run is one edit of N away.
 */
export const AUTO_HISTORY_STEPS = 60_000;

/**
 * The most samples a time history is drawn from: two per device pixel of a 4K-wide window over
 * the last period of a long run is well under it, and it bounds what one edit or link costs.
 */
export const MAX_HISTORY_SAMPLES = 200_000;

/**
 * The most samples an exact time history is drawn from: each costs an evaluation of the exact
 * motion (about 4 µs in WebAssembly), so 3000 take some 12 ms.
 */
export const EXACT_HISTORY_SAMPLES = 3000;

/** The history windows the page offers (the select's values): the whole run or the last N periods. */
export const WINDOWS = ['all', '5', '2', '1'];

/** Points of the coarse curves shown while the refined ones compute. */
export const COARSE_POINTS = 24;

/** Looks a control up by name. */
export function control(name) {
  return CONTROLS.find((c) => c.name === name);
}
