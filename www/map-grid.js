/**
 * The design map's vocabulary, DOM-free: the parameters a map can vary and their starting
 * ranges, the quantities it can show, its settings in the page's state and the URL hash, the
 * grid the workers compute (`specOf`), what a map depends on (`mapKey`), the state a cell
 * stands for (`cellState`), which cell lies under a point, and the picture shown while the
 * refined map is still coming in (`composite`).
 *
 * Checking a grid is the engine's (`map_axes`): nothing here repeats its rules beyond "a whole
 * number of points", which the page needs to read the field at all.
 */

/**
 * The parameters a map can vary, as the engine names them, with a starting range each (taken
 * when the parameter is chosen for an axis: a range of μ means nothing for ω) and the state's
 * fields that a cell sets.
 */
export const MAP_AXES = [
  { name: 'omega', sym: 'ω', label: 'excitation frequency', min: 0.1, max: 3, log: false, fields: ['omega'] },
  { name: 'mu', sym: 'μ', label: 'mass of mass 2', min: 0.2, max: 10, log: true, fields: ['mu'] },
  { name: 'h1', sym: 'h₁', label: 'friction of mass 1', min: 0.01, max: 1, log: true, fields: ['h1'] },
  { name: 'h2', sym: 'h₂', label: 'friction of mass 2', min: 0.01, max: 1, log: true, fields: ['h2'] },
  { name: 'h', sym: 'h', label: 'both frictions, h₁ = h₂', min: 0.01, max: 1, log: true, fields: ['h1', 'h2'] },
  { name: 'n1', sym: 'n₁', label: 'stiffness parameter', min: 0.2, max: 3, log: false, fields: ['n1'] },
  { name: 'a', sym: 'a', label: 'excitation amplitude', min: 0.1, max: 2, log: false, fields: ['a'] },
  { name: 'f2', sym: 'f₂', label: 'constant force on mass 2', min: -0.01, max: 0.01, log: false, fields: ['f2'] },
  { name: 'lambda', sym: 'λ', label: 'penalty coefficient of the coupling', min: 1, max: 10000, log: true, fields: ['lambda'] },
];

/**
 * The quantities a real drive's map can vary (issue 12), as the engine names them
 * (`drive_map_spec`: each is the paper's axis of the same parameter per unit of m₁), with a
 * starting range each that suits the in-pipe robot and the state's SI fields a cell sets. k is
 * logarithmic only: n₁ = √(k/m₁) keeps no linear grid of k evenly spaced.
 */
export const MAP_AXES_SI = [
  { name: 'freq', sym: 'f', unit: 'Hz', label: 'excitation frequency', min: 5, max: 200, log: false, fields: ['freq'] },
  { name: 'm2', sym: 'm₂', unit: 'kg', label: 'driven body', min: 0.01, max: 1, log: true, fields: ['m2'] },
  { name: 'c1', sym: 'c₁', unit: 'N·s/m', label: 'damping of the vibrating mass', min: 0.01, max: 10, log: true, fields: ['c1'] },
  { name: 'c2', sym: 'c₂', unit: 'N·s/m', label: 'damping of the driven body', min: 0.01, max: 10, log: true, fields: ['c2'] },
  { name: 'c', sym: 'c', unit: 'N·s/m', label: 'both dampings, c₁ = c₂', min: 0.01, max: 10, log: true, fields: ['c1', 'c2'] },
  { name: 'k', sym: 'k', unit: 'N/m', label: 'spring stiffness (logarithmic)', min: 100, max: 100000, log: true, fields: ['k'] },
  { name: 'F0', sym: 'F₀', unit: 'N', label: 'excitation force amplitude', min: 0.05, max: 1, log: false, fields: ['F0'] },
  { name: 'F2', sym: 'F₂', unit: 'N', label: 'constant force on the driven body', min: -0.2, max: 0.2, log: false, fields: ['F2'] },
  { name: 'clambda', sym: 'c_λ', unit: 'N·s/m', label: 'damping of the one-way coupling', min: 1, max: 100000, log: true, fields: ['clambda'] },
];

/** The axes a map offers in unit system `units` ('paper' or 'si'). */
export const mapAxes = (units) => (units === 'si' ? MAP_AXES_SI : MAP_AXES);

/** An axis' description by its engine name, of either system (their names differ). */
export const mapAxis = (name) => MAP_AXES.find((a) => a.name === name) ?? MAP_AXES_SI.find((a) => a.name === name);

/** Whether a state's map axes are of its own unit system. */
export const mapInSystem = (s) => [s['map-x'], s['map-y']].every((n) => mapAxes(s.units).some((a) => a.name === n));

/** The quantities a map can show (the engine's names for `draw_map`), in words. */
export const MAP_QUANTITIES = [
  ['eta', 'η = A_n/A_v (efficiency)'],
  ['mean_v2', 'mean du₂/dt (drift velocity)'],
  ['a_n', 'A_n (useful work per period)'],
  ['a_v', 'A_v (work of the drive)'],
];

/** The quantities in SI, by the same names: the speed, the useful and input power, η. */
export const MAP_QUANTITIES_SI = [
  ['eta', 'η = P/P_in (efficiency)'],
  ['mean_v2', 'v̄₂ (mean speed, m/s)'],
  ['a_n', 'P (useful power, W)'],
  ['a_v', 'P_in (input power, W)'],
];

/** The quantities a map shows in unit system `units`. */
export const mapQuantities = (units) => (units === 'si' ? MAP_QUANTITIES_SI : MAP_QUANTITIES);

/** The fields of a map cell, in the order of map_packed's blocks. */
export const MAP_FIELDS = ['mean_v2', 'a_n', 'a_v', 'eta', 'energy_residual', 'periods', 'converged'];

/** Points per axis of the coarse map shown first (and alone during a drag). */
export const COARSE_MAP_POINTS = 24;

/**
 * The map's settings in the page's state (their names are the URL's keys too): the issue's
 * MAP benchmark's axes, ω 0.1–3 linear by μ 0.2–10 logarithmic, η with contour lines.
 */
export const MAP_DEFAULTS = {
  'map-x': 'omega',
  'map-x-min': 0.1,
  'map-x-max': 3,
  'map-x-points': 120,
  'map-x-log': false,
  'map-y': 'mu',
  'map-y-min': 0.2,
  'map-y-max': 10,
  'map-y-points': 120,
  'map-y-log': true,
  'map-quantity': 'eta',
  'map-contours': true,
};

/**
 * The map's settings that a state in SI starts from when it has no map of its own (a link in
 * SI without one): f over the in-pipe robot's 5–200 Hz by m₂ over 0.01–1 kg.
 */
export const MAP_DEFAULTS_SI = {
  ...MAP_DEFAULTS,
  'map-x': 'freq',
  'map-x-min': 5,
  'map-x-max': 200,
  'map-x-log': false,
  'map-y': 'm2',
  'map-y-min': 0.01,
  'map-y-max': 1,
  'map-y-log': true,
};

/** The state's map keys, also the URL's. */
export const MAP_KEYS = Object.keys(MAP_DEFAULTS);

const NUMBER_KEYS = ['map-x-min', 'map-x-max', 'map-y-min', 'map-y-max'];
const POINT_KEYS = ['map-x-points', 'map-y-points'];
const BOOL_KEYS = ['map-x-log', 'map-y-log', 'map-contours'];

/** The page's own check of a map setting (null or why not): a number of points is whole. */
export function mapPageCheck(name, v) {
  if (POINT_KEYS.includes(name) && !(Number.isInteger(v) && v >= 2)) return `must be a whole number of at least 2, got ${v}`;
  return null;
}

/** The grid of a state's map, as map_packed and draw_map read it; `points` caps each axis. */
export function specOf(s, points = Infinity) {
  const axis = (k) => ({
    axis: s[`map-${k}`],
    min: s[`map-${k}-min`],
    max: s[`map-${k}-max`],
    points: Math.min(points, s[`map-${k}-points`]),
    log: s[`map-${k}-log`],
  });
  return { x: axis('x'), y: axis('y') };
}

/** The state's map settings of a grid (the inverse of `specOf`, points uncapped). */
export function mapSettingsOf(spec) {
  const out = {};
  for (const k of ['x', 'y']) {
    const a = spec[k];
    Object.assign(out, { [`map-${k}`]: a.axis, [`map-${k}-min`]: a.min, [`map-${k}-max`]: a.max, [`map-${k}-points`]: a.points, [`map-${k}-log`]: a.log });
  }
  return out;
}

/**
 * What a state's map depends on, as a text to compare: the parameters and ω except those the
 * axes set, the settings and the grid. A change of anything else — the two parameters a click
 * sets, the quantity shown, the contours — leaves the map as it is (only its marks move).
 */
export function mapKey(params, omega, settings, spec) {
  const p = structuredClone(params);
  let w = omega;
  for (const name of [spec.x.axis, spec.y.axis]) {
    if (name === 'omega') w = null;
    for (const f of mapAxis(name)?.fields ?? []) if (f !== 'omega') delete p[f];
  }
  return JSON.stringify([p, w, settings, spec]);
}

/**
 * The state with the two parameters of cell (x, y) set: what a click on it asks for. The h
 * axis sets both frictions; an axis of one friction leaves the other, so "same friction" goes
 * when they then differ.
 */
export function cellState(s, spec, x, y) {
  const next = { ...s };
  for (const [name, v] of [
    [spec.x.axis, x],
    [spec.y.axis, y],
  ]) {
    for (const f of mapAxis(name).fields) next[f] = v;
  }
  if (next.sameH && next.h1 !== next.h2) next.sameH = false;
  return next;
}

/** The state fields a cell sets, for the page's bookkeeping of what changed. */
export function cellFields(spec) {
  return [...mapAxis(spec.x.axis).fields, ...mapAxis(spec.y.axis).fields];
}

/**
 * The cell under the point (px, py), in device pixels, of a map drawn with its cells in
 * `placed` = { left, top, right, bottom } (draw_map's answer): { i, j } (x index, y index;
 * j = 0 at the bottom), or null outside. The chart paints the pixel column q (from the left
 * edge) with cell floor((q + ½)·nx / w), and the row p (from the top) with row
 * ny − 1 − floor((p + ½)·ny / h): this finds the pixel, then its cell, so that what is read is
 * the colour under the pointer.
 */
export function cellAt(placed, nx, ny, px, py) {
  const w = placed.right - placed.left;
  const h = placed.bottom - placed.top;
  if (!(w > 0 && h > 0) || px < placed.left || px >= placed.right || py < placed.top || py >= placed.bottom) return null;
  const q = Math.floor(px - placed.left);
  const p = Math.floor(py - placed.top);
  // The same operations in the same order as the chart (charts/map.rs), so as to round alike.
  const i = Math.min(nx - 1, Math.floor(((q + 0.5) / w) * nx));
  const j = ny - 1 - Math.min(ny - 1, Math.floor(((p + 0.5) / h) * ny));
  return { i, j };
}

/** The centre of cell (i, j) in device pixels of `placed`. */
export function cellCentre(placed, nx, ny, i, j) {
  return {
    x: placed.left + ((i + 0.5) / nx) * (placed.right - placed.left),
    y: placed.bottom - ((j + 0.5) / ny) * (placed.bottom - placed.top),
  };
}

/**
 * The best cell of `values` (the quantity drawn) on map `map` at state `s`, or undefined: the
 * fastest forward drift for mean du₂/dt and the largest A_v, but for η and A_n the most useful
 * work, which under a load (f₂ < 0) is the most negative: A_n = f₂·∫du₂/dt is the work of the
 * load, negative while the drive wins against it. So η and A_n count with the sign of f₂ — the
 * state's, or the cell's own when f₂ is an axis; a load that pushes mass 2 backwards makes
 * them positive again, and such a cell is then no candidate. (The chart marks what is chosen.)
 */
export function bestCell(map, values, quantity, s) {
  const signed = quantity === 'eta' || quantity === 'a_n';
  const f2x = map.spec.x.axis === 'f2';
  const f2y = map.spec.y.axis === 'f2';
  let best;
  let most = -Infinity;
  for (let j = 0; j < map.ny; j++) {
    for (let i = 0; i < map.nx; i++) {
      const k = j * map.nx + i;
      const v = values[k];
      if (!Number.isFinite(v)) continue;
      const u = signed ? v * Math.sign(f2x ? map.x[i] : f2y ? map.y[j] : s.f2) : v;
      if (u > most) {
        most = u;
        best = k;
      }
    }
  }
  return best;
}

/** Whether cell k of a (partial) map result has been computed: `converged` is 0 or 1 then. */
export const computed = (values, k) => !Number.isNaN(values.converged[k]);

/**
 * The values to draw of `quantity` while the refined map comes in row by row: its own where
 * computed, elsewhere the coarse map's nearest cell (both grids span the same ranges, evenly
 * on the same scales, so the nearest is by fraction of the range).
 */
export function composite(refined, coarse, quantity) {
  const { nx, ny } = refined;
  const out = Float64Array.from(refined.values[quantity]);
  if (!coarse) return out;
  const near = (k, n, m) => (n === 1 ? 0 : Math.round((k / (n - 1)) * (m - 1)));
  for (let j = 0; j < ny; j++) {
    const cj = near(j, ny, coarse.ny);
    for (let i = 0; i < nx; i++) {
      const k = j * nx + i;
      if (!computed(refined.values, k)) out[k] = coarse.values[quantity][cj * coarse.nx + near(i, nx, coarse.nx)];
    }
  }
  return out;
}

/** The map's settings of a state as URL hash entries. */
export function encodeMap(s, q) {
  for (const k of MAP_KEYS) {
    const v = s[k];
    q.set(k, typeof v === 'boolean' ? (v ? '1' : '0') : String(v));
  }
}

/**
 * Reads the map's settings from a hash's URLSearchParams into `values`, reporting malformed
 * ones in `bad` ({ name, raw, reason }); `has(key)` says whether a key is there once.
 * `number` parses a number as a person types it (state.js's parseNumber).
 */
export function decodeMap(q, has, values, bad, number) {
  // Either system's names: which belong to the link's system is the engine's check.
  const names = [...MAP_AXES, ...MAP_AXES_SI].map((a) => a.name);
  const quantities = MAP_QUANTITIES.map(([k]) => k);
  for (const k of MAP_KEYS) {
    if (!has(k)) continue;
    const raw = q.get(k);
    if (k === 'map-x' || k === 'map-y') {
      if (names.includes(raw)) values[k] = raw;
      else bad.push({ name: k, raw, reason: `expected one of ${names.join(', ')}` });
    } else if (k === 'map-quantity') {
      if (quantities.includes(raw)) values[k] = raw;
      else bad.push({ name: k, raw, reason: `expected one of ${quantities.join(', ')}` });
    } else if (BOOL_KEYS.includes(k)) {
      if (raw === '1' || raw === '0') values[k] = raw === '1';
      else bad.push({ name: k, raw, reason: 'expected 1 or 0' });
    } else {
      const x = number(raw);
      const err = x === null ? 'not a number' : mapPageCheck(k, x);
      if (err) bad.push({ name: k, raw, reason: err });
      else values[k] = x;
    }
  }
}

/** Whether a key belongs to the map's settings. */
export const isMapKey = (k) => MAP_KEYS.includes(k);

/** The map settings a decoded link gives, if any: { key: value } of those it holds. */
export function mapValuesOf(values) {
  const out = {};
  for (const k of MAP_KEYS) if (k in values) out[k] = values[k];
  return out;
}

export { NUMBER_KEYS as MAP_NUMBER_KEYS, POINT_KEYS as MAP_POINT_KEYS, BOOL_KEYS as MAP_BOOL_KEYS };
