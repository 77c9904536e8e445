/**
 * The design map of a real drive in SI (issue 12), DOM-free: its cells' values as the engine's
 * SI performance (`performance_packed`, one call for the whole grid), where a cell is in words,
 * and the CSV with the native CLI's SI columns. The map itself is computed in the paper's
 * terms on the paper's grid (the engine's `drive_map_spec`); `map.si` holds the SI
 * grid it stands for ({ spec, x, y, m1 }), so no number is converted here.
 */
import { composite, mapAxis, MAP_FIELDS } from './map-grid.js';
import { PERFORMANCE_FIELDS } from './units.js';
import { cellText, gridCsv } from './export.js';

/** The characteristics a drive's performance is made of. */
const MADE_OF = ['mean_v2', 'a_n', 'a_v', 'eta'];

/** Which SI field each quantity of the map shows: speed, useful power, input power, η. */
export const SI_MAP_FIELD = { mean_v2: 'speed_m_s', a_n: 'power_w', a_v: 'input_power_w', eta: 'eta' };

/** Each cell's ω (row-major): the axis' own where ω is one, else the map's. */
function cellOmegas(map) {
  const { nx, ny, spec } = map;
  const out = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      out[j * nx + i] = spec.x.axis === 'omega' ? map.x[i] : spec.y.axis === 'omega' ? map.y[j] : map.request.omega;
    }
  }
  return out;
}

/**
 * The SI performance of every cell of a map in SI: { freq_hz, speed_m_s, useful_work_j,
 * power_w, input_power_w, eta } as Float64Arrays, row-major. A partial map's cells not yet
 * computed take the coarse map's nearest cell in SI, as its colours do (`composite`).
 */
export function siCells(map, conv) {
  const n = map.nx * map.ny;
  const data = conv.performance_packed(cellOmegas(map), ...MADE_OF.map((f) => map.values[f]), map.si.m1);
  const perf = Object.fromEntries(PERFORMANCE_FIELDS.map((f, b) => [f, data.subarray(b * n, (b + 1) * n)]));
  if (map.stage !== 'partial' || !map.coarse) return perf;
  // The coarse map's cells in SI at their own frequencies, then filled in where the refined
  // rows are not in yet: each power stays paired with the ω it was computed at.
  const coarse = siCells(map.coarse, conv);
  const both = (m, values) => ({ nx: m.nx, ny: m.ny, values: { ...values, converged: m.values.converged } });
  const [refined, filler] = [both(map, perf), both(map.coarse, coarse)];
  return Object.fromEntries(PERFORMANCE_FIELDS.map((f) => [f, composite(refined, filler, f)]));
}

/**
 * A map in SI as CSV text, as the native CLI's `vibromotor map --units si` writes it: the SI
 * axes' names, then the drive's performance and the steady state's bookkeeping, one row per
 * cell, x varying fastest.
 */
export function mapSiCsv(map, perf, { header = [] } = {}) {
  const si = ['speed_m_s', 'useful_work_j', 'power_w', 'input_power_w', 'eta'].map((f) => [f, (k) => String(perf[f][k])]);
  const kept = MAP_FIELDS.filter((f) => !MADE_OF.includes(f)).map((f) => [f, cellText(map.values, f)]);
  return gridCsv(map.si, [...si, ...kept], header);
}

/** Where cell (i, j) of a map in SI is, in words: "f = 40 Hz, m₂ = 0.15 kg". */
export function siWhere(map, i, j, fmt) {
  const [ax, ay] = [mapAxis(map.si.spec.x.axis), mapAxis(map.si.spec.y.axis)];
  return `${ax.sym} = ${fmt(map.si.x[i])} ${ax.unit}, ${ay.sym} = ${fmt(map.si.y[j])} ${ay.unit}`;
}
