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
 * Real drives to start from in SI (issue 12), each the numbers of a plausible device and the
 * reasoning behind them (README, "Designing a real drive"); `note` is the page's one line.
 * Both are tuned as the paper's values are proportioned: mass 1's quality factor
 * √(k·m₁)/c₁ = 10, the coupling c_λ = 100·m₁·n₁ (the paper's λ = 100 at n₁ = 1), μ between 2
 * and 3, so they behave like the paper's drive at the scale of a real one.
 */
export const DRIVE_PRESETS = {
  pipe: {
    title: 'In-pipe robot',
    note: 'In-pipe robot: a 50 g voice-coil mover on a 40 Hz spring (k = 3160 N/m, Q = 10) inside a 150 g body whose bristles grip the pipe one way; 0.3 N of drive, a 0.05 N cable drag.',
    drive: { m1: 0.05, m2: 0.15, k: 3160, c1: 1.26, c2: 2, clambda: 1260, F0: 0.3, F2: -0.05 },
    freq: 40,
    range: [5, 200],
    // The map's m₂ axis: the paper's μ range 0.2 … 10 of this m₁.
    bodyRange: [0.01, 0.5],
  },
  capsule: {
    title: 'Capsule robot',
    note: 'Capsule robot: a 1.5 g magnet on a 20 Hz spring (k = 23.7 N/m, Q = 10) in a 3.5 g pill-sized shell, driven by an outside coil at 3 mN against 0.5 mN of the gut’s resistance.',
    drive: { m1: 0.0015, m2: 0.0035, k: 23.7, c1: 0.019, c2: 0.1, clambda: 19, F0: 0.003, F2: -0.0005 },
    freq: 15,
    range: [2, 100],
    bodyRange: [0.0003, 0.015],
  },
};

/** The SI controls start at the in-pipe robot (the paper's own values start the paper's system). */
const SI = DRIVE_PRESETS.pipe;

/**
 * kind: 'param' (a field of Params; `path` inside it), 'omega', 'setting' or 'ui'; for a real
 * drive 'drive' (a field of the engine's Drive), 'freq' (f in Hz) and 'mirror' (the target's
 * load, which is −F₂ shown a second time).
 * group: the fieldset the control is shown in.
 * units: 'paper' or 'si' for a control shown in that unit system only (none: in both); `unit`
 * is its unit, `siUnit` the unit of a shared control in SI (the initial conditions), `siLabel`
 * its meaning there when the paper's words would not fit.
 */
export const CONTROLS = [
  { name: 'omega', units: 'paper', kind: 'omega', group: 'excitation', sym: 'ω', label: 'excitation frequency', min: 0.02, max: 10, scale: 'log' },
  { name: 'a', units: 'paper', kind: 'param', path: ['a'], group: 'excitation', sym: 'a', label: 'amplitude of the excitation force a·sin ωt', min: 0, max: 3, scale: 'lin' },
  { name: 'n1', units: 'paper', kind: 'param', path: ['n1'], group: 'mass1', sym: 'n₁', label: 'stiffness parameter (spring constant n₁²)', min: 0, max: 5, scale: 'lin' },
  { name: 'h1', units: 'paper', kind: 'param', path: ['h1'], group: 'mass1', sym: 'h₁', label: 'viscous friction of mass 1', min: 0.001, max: 10, scale: 'log0' },
  { name: 'mu', units: 'paper', kind: 'param', path: ['mu'], group: 'mass2', sym: 'μ', label: 'mass of mass 2 (mass 1 is the unit)', min: 0.01, max: 100, scale: 'log' },
  { name: 'h2', units: 'paper', kind: 'param', path: ['h2'], group: 'mass2', sym: 'h₂', label: 'viscous friction of mass 2', min: 0.001, max: 10, scale: 'log0' },
  { name: 'f2', units: 'paper', kind: 'param', path: ['f2'], group: 'mass2', sym: 'f₂', label: 'constant force on mass 2 (< 0: a load against forward drift)', min: -0.05, max: 0.05, scale: 'lin' },
  { name: 'lambda', units: 'paper', kind: 'param', path: ['lambda'], group: 'coupling', sym: 'λ', label: 'friction of the one-way coupling (penalty coefficient)', min: 0.1, max: 1e9, scale: 'log0' },
  { name: 'u1', siUnit: 'm', kind: 'param', path: ['initial', 'u1'], group: 'initial', sym: 'u₁(0)', label: 'initial displacement of mass 1', min: -2, max: 2, scale: 'lin' },
  { name: 'u2', siUnit: 'm', kind: 'param', path: ['initial', 'u2'], group: 'initial', sym: 'u₂(0)', label: 'initial displacement of mass 2', min: -2, max: 2, scale: 'lin' },
  { name: 'v1', siUnit: 'm/s', kind: 'param', path: ['initial', 'v1'], group: 'initial', sym: 'du₁/dt(0)', label: 'initial velocity of mass 1', min: -1, max: 1, scale: 'lin' },
  { name: 'v2', siUnit: 'm/s', kind: 'param', path: ['initial', 'v2'], group: 'initial', sym: 'du₂/dt(0)', label: 'initial velocity of mass 2', min: -1, max: 1, scale: 'lin' },
  { name: 'dt', kind: 'setting', group: 'numerics', sym: 'dt', label: 'integration time step (manual; the period is split into whole steps)', min: 1e-5, max: 1, scale: 'log' },
  { name: 'periods', kind: 'ui', group: 'numerics', sym: 'N', label: 'excitation periods simulated for the time histories', min: 1, max: 200, scale: 'int', def: 20 },
  { name: 'max-periods', kind: 'setting', group: 'numerics', sym: 'N_max', label: 'most periods allowed to reach the steady state', min: 10, max: 100000, scale: 'logint' },
  { name: 'omega-min', units: 'paper', kind: 'ui', group: 'sweep', sym: 'ω_min', label: 'lowest ω of the curves', min: 0.01, max: 10, scale: 'log', def: 0.05 },
  { name: 'omega-max', units: 'paper', kind: 'ui', group: 'sweep', sym: 'ω_max', label: 'highest ω of the curves', min: 0.02, max: 20, scale: 'log', def: 5 },
  { name: 'omega-points', kind: 'ui', group: 'sweep', sym: 'points', label: 'number of ω points of the refined curves', siLabel: 'number of f points of the refined curves', min: 5, max: 1000, scale: 'logint', def: 120 },
  // A real drive in SI (issue 12), shown instead of the paper's parameters when the unit
  // system is 'si'; the engine converts them (units.js). The sliders span real drives: grams
  // to kilograms, hertz to hundreds of hertz; the fields take any value the engine accepts.
  { name: 'freq', kind: 'freq', units: 'si', group: 'excitation', sym: 'f', unit: 'Hz', label: 'excitation frequency (ω = 2πf)', min: 0.1, max: 1000, scale: 'log', def: SI.freq },
  { name: 'F0', kind: 'drive', units: 'si', group: 'excitation', sym: 'F₀', unit: 'N', label: 'amplitude of the excitation force F₀·sin 2πft', min: 0.001, max: 1000, scale: 'log0', def: SI.drive.F0 },
  { name: 'm1', kind: 'drive', units: 'si', group: 'mass1', sym: 'm₁', unit: 'kg', label: 'vibrating mass', min: 0.001, max: 10, scale: 'log', def: SI.drive.m1 },
  { name: 'k', kind: 'drive', units: 'si', group: 'mass1', sym: 'k', unit: 'N/m', label: 'spring stiffness', min: 1, max: 1e6, scale: 'log0', def: SI.drive.k },
  { name: 'c1', kind: 'drive', units: 'si', group: 'mass1', sym: 'c₁', unit: 'N·s/m', label: 'viscous friction of the vibrating mass', min: 1e-4, max: 1000, scale: 'log0', def: SI.drive.c1 },
  { name: 'm2', kind: 'drive', units: 'si', group: 'mass2', sym: 'm₂', unit: 'kg', label: 'driven body', min: 0.001, max: 100, scale: 'log', def: SI.drive.m2 },
  { name: 'c2', kind: 'drive', units: 'si', group: 'mass2', sym: 'c₂', unit: 'N·s/m', label: 'viscous friction of the driven body', min: 1e-4, max: 1000, scale: 'log0', def: SI.drive.c2 },
  { name: 'F2', kind: 'drive', units: 'si', group: 'mass2', sym: 'F₂', unit: 'N', label: 'constant force on the driven body (< 0: a load resisting the drive)', min: -5, max: 5, scale: 'lin', def: SI.drive.F2 },
  { name: 'clambda', kind: 'drive', units: 'si', group: 'coupling', sym: 'c_λ', unit: 'N·s/m', label: 'damping of the one-way coupling (penalty, λ = c_λ/m₁)', min: 0.01, max: 1e8, scale: 'log0', def: SI.drive.clambda },
  { name: 'freq-min', kind: 'ui', units: 'si', group: 'sweep', sym: 'f_min', unit: 'Hz', label: 'lowest f of the curves', min: 0.01, max: 1000, scale: 'log', def: SI.range[0] },
  { name: 'freq-max', kind: 'ui', units: 'si', group: 'sweep', sym: 'f_max', unit: 'Hz', label: 'highest f of the curves', min: 0.1, max: 10000, scale: 'log', def: SI.range[1] },
  { name: 'target-speed', kind: 'ui', units: 'si', group: 'target', sym: 'v*', unit: 'm/s', label: 'required mean speed of the driven body (0: no target)', min: 1e-5, max: 1, scale: 'log0', def: 0 },
  { name: 'target-load', kind: 'mirror', units: 'si', group: 'target', sym: 'load', unit: 'N', label: 'the load it must carry, −F₂ (sets F₂)', min: -5, max: 5, scale: 'lin', def: -SI.drive.F2 },
];

/** Whether control `c` is shown in unit system `units` ('paper' or 'si'): its own, or shared. */
export const inSystem = (c, units) => !c.units || c.units === units;

/** Control `c`'s unit in unit system `units`, if it has one there (the paper's have none). */
export const unitOf = (c, units) => c.unit ?? (units === 'si' ? c.siUnit : undefined);

/** The fieldsets, in display order, with their legends (and, where it differs, their legend in SI). */
export const GROUPS = [
  ['excitation', 'Excitation of mass 1', 'Excitation F₀·sin 2πft of the vibrating mass'],
  ['mass1', 'Mass 1 — the vibrating mass (unit mass)', 'Mass 1 — the vibrating mass m₁ on its spring'],
  ['mass2', 'Mass 2 — the translating mass', 'Mass 2 — the driven body'],
  ['coupling', 'One-way coupling (acts while du₁/dt > du₂/dt)'],
  // In SI only (GROUP_UNITS): after the drive, before the numerics, so its answer is at hand.
  ['target', 'Design target (a required speed against a load)'],
  ['initial', 'Initial conditions (eq. 14)', 'Initial conditions (m, m/s)'],
  ['numerics', 'Numerics'],
  ['sweep', 'Characteristic curves (ω range)', 'Characteristic curves (f range, Hz)'],
];

/** Fieldsets shown in one unit system only. */
export const GROUP_UNITS = { target: 'si' };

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
  units: 'paper', // 'paper' | 'si' (units.js)
  targetBy: 'power', // the best frequency for a target: 'power' (least input power) | 'eta' (largest |η|)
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
