/**
 * What the Map panel (map-panel.js) asks of the engine for a state's map (DOM-free): its run
 * and settings, its grid's values after the engine's checks, and the request for the runner
 * (map-runner.js) with the key that tells when a map is out of date.
 */
import { specOf, mapKey } from './map-grid.js';
import { mainRun, runName } from './runs.js';
import { paramsOf, settingsOf, encodeHash } from './state.js';

/**
 * The engine's run of a state's map: the model of the main run, by the exact integrator
 * whatever the integrator select says (as the curves are): some 60 µs a cell, where Newmark's
 * method would take a hundred times that.
 */
export const mapRun = (s) => ({ ...mainRun(s), method: 'exact' });

/** The engine's settings of a state's map. */
export function mapSettings(s) {
  return settingsOf(s, { mainThread: false, run: mapRun(s) });
}

/** The grid's values by the engine (`wasm`), after its checks: { x, y }; throws its Error. */
export function axes(wasm, params, omega, spec) {
  const all = wasm.map_axes(params, omega, spec);
  return { x: all.subarray(0, spec.x.points), y: all.subarray(spec.x.points) };
}

/**
 * The grid's values of a request's `spec` (the paper's, maybe capped to a coarse size):
 * { x, y } and, in SI, `si`: the SI grid it stands for { spec, x, y, m1 } (the engine's).
 */
export function gridOf(wasm, request, spec) {
  const grid = axes(wasm, request.params, request.omega, spec);
  if (!request.si) return grid;
  const cap = (a, n) => ({ ...a, points: n });
  const si = { x: cap(request.si.spec.x, spec.x.points), y: cap(request.si.spec.y, spec.y.points) };
  const all = wasm.drive_map_values(si);
  return { ...grid, si: { spec: si, x: all.subarray(0, si.x.points), y: all.subarray(si.x.points), m1: request.si.m1 } };
}

/**
 * The paper's grid of state `s`'s map at the paper's parameters `params` and `omega`: its
 * own, or in SI the engine's conversion of its SI grid for its drive (`drive_map_spec`,
 * which refuses in SI units). Throws the engine's Error.
 */
export function paperSpec(wasm, s, params, omega) {
  return s.units === 'si' ? wasm.drive_map_spec(params, omega, specOf(s), s.m1) : specOf(s);
}

/** What the map of state `s` is: the request for the runner, and its key. */
export function requestOf(wasm, s) {
  const params = paramsOf(s);
  const settings = mapSettings(s);
  const spec = paperSpec(wasm, s, params, s.omega);
  // In SI the cells are the paper's grid's; the SI grid and m₁ say what they stand for.
  const si = s.units === 'si' ? { spec: specOf(s), m1: s.m1 } : null;
  const key = mapKey(params, s.omega, settings, spec) + (si ? JSON.stringify(si) : '');
  return { params, settings, omega: s.omega, spec, si, key, label: { hash: encodeHash(s), name: runName(settings.model, settings.method) } };
}
