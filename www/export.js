/**
 * Exports: CSV of the current time history and of the curves, and a PNG of any chart.
 * Numbers are written with String(x), the shortest text that reads back as the same double.
 */
import { FIELDS } from './sweep-pool.js';
import { MAP_FIELDS } from './map-grid.js';
import { PERFORMANCE_FIELDS, performanceOf } from './units.js';

/** Offers `blob` as a download named `name`. */
export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Splits a packed history (six blocks of n) into named columns. */
function columns(series, suffix) {
  const n = series.length / 6;
  const names = ['t', 'u1', 'u2', 'v1', 'v2', 'engaged'];
  return names.map((name, k) => [name + suffix, series.subarray(k * n, (k + 1) * n)]);
}

/**
 * The time history as CSV text: t, u1, u2, du1/dt, du2/dt, engaged, and the overlaid model's
 * columns (suffixed with its name) when there is one. `header` lines (state, units) come first
 * as comments.
 */
export function historyCsv(series, overlay, { header = [], overlayName = 'clutch' } = {}) {
  const cols = columns(series, '');
  if (overlay && overlay.length > 0) {
    // The models may use different time steps, hence different sample times: the overlay
    // keeps its own t column when they differ, and the shorter columns end in empty cells.
    const own = columns(overlay, `_${overlayName}`);
    const sameTimes = overlay.length === series.length && own[0][1].every((t, i) => t === cols[0][1][i]);
    cols.push(...(sameTimes ? own.slice(1) : own));
  }
  const n = Math.max(...cols.map(([, c]) => c.length));
  const lines = header.map((h) => `# ${h}`);
  lines.push(cols.map(([name]) => name).join(','));
  for (let i = 0; i < n; i++) lines.push(cols.map(([, c]) => (i < c.length ? String(c[i]) : '')).join(','));
  return lines.join('\n') + '\n';
}

/**
 * Curves as CSV text, one row per point and run: the run's model and method first, then
 * `columnsOf(result)`'s columns, each [name, (i) => text].
 */
function runsCsv(curves, runs, columnsOf, header) {
  const results = [[runs[0], curves.primary]];
  if (curves.overlay) results.push([runs[1], curves.overlay]);
  const lines = header.map((h) => `# ${h}`);
  results.forEach(([run, r], n) => {
    const columns = columnsOf(r);
    if (n === 0) lines.push(['model', 'method', ...columns.map(([name]) => name)].join(','));
    for (let i = 0; i < r.omega.length; i++) lines.push([run.model, run.method, ...columns.map(([, text]) => text(i))].join(','));
  });
  return lines.join('\n') + '\n';
}

/** A result's fields `fields` as CSV columns, at full precision. */
const fieldColumns = (r, fields) => fields.map((f) => [f, (i) => String(r[f][i])]);

/**
 * The curves as CSV text, one row per ω and run: its model (penalty, clutch) and method
 * (newmark, exact) in columns of their own, words without commas, so any CSV reader splits them.
 */
export function sweepCsv(curves, runs, { header = [] } = {}) {
  return runsCsv(curves, runs, (r) => fieldColumns(r, FIELDS), header);
}

/**
 * The curves of a real drive of vibrating mass `m1` (kg) as CSV text in SI, one row per
 * frequency and run: the native CLI's SI columns (`freq_hz`, `speed_m_s`, `useful_work_j`,
 * `power_w`, `input_power_w`, `eta`) from the engine's `performance_packed` (`conv`), then the
 * steady state's bookkeeping.
 */
export function sweepSiCsv(curves, runs, m1, conv, { header = [] } = {}) {
  const columnsOf = (r) => [...fieldColumns(performanceOf(curves.omegas, r, m1, conv), PERFORMANCE_FIELDS), ...fieldColumns(r, ['energy_residual', 'periods', 'converged'])];
  return runsCsv(curves, runs, columnsOf, header);
}

/** A map cell's field `f` as CSV text: `converged` as true/false, the rest at full precision. */
export const cellText = (values, f) => (k) => (f === 'converged' ? String(values.converged[k] === 1) : String(values[f][k]));

/**
 * A map as CSV text over the grid `grid` ({ spec, x, y }: its axes' names and values), one row
 * per cell, x varying fastest: the two coordinates, then `columns`, each [name, (k) => text].
 */
export function gridCsv(grid, columns, header = []) {
  const lines = header.map((h) => `# ${h}`);
  lines.push([grid.spec.x.axis, grid.spec.y.axis, ...columns.map(([name]) => name)].join(','));
  const nx = grid.x.length;
  for (let j = 0; j < grid.y.length; j++) {
    for (let i = 0; i < nx; i++) {
      const k = j * nx + i;
      lines.push([String(grid.x[i]), String(grid.y[j]), ...columns.map(([, text]) => text(k))].join(','));
    }
  }
  return lines.join('\n') + '\n';
}

/**
 * A design map as CSV text, as the native CLI's `vibromotor map` writes it: the two axes'
 * names, then the characteristics, one row per cell, x varying fastest.
 */
export function mapCsv(map, { header = [] } = {}) {
  return gridCsv(map, MAP_FIELDS.map((f) => [f, cellText(map.values, f)]), header);
}

/** Adds a "Save PNG" button (id `png-<canvas id>`) to the container of each canvas. */
export function addPngButtons(canvases, prefix = 'vibromotor') {
  for (const canvas of canvases) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'png';
    button.id = `png-${canvas.id}`;
    button.textContent = 'PNG';
    button.setAttribute('aria-label', `Save the chart ${canvas.getAttribute('aria-label')} as PNG`);
    button.title = `Save this chart (${canvas.getAttribute('aria-label')}) as a PNG image`;
    button.addEventListener('click', () => {
      canvas.toBlob((blob) => blob && download(`${prefix}-${canvas.id.replace(/^chart-/, '')}.png`, blob), 'image/png');
    });
    // A wrapper the size of the canvas anchors the button to the canvas's own corner.
    const wrap = document.createElement('div');
    wrap.className = 'canvas-wrap';
    canvas.replaceWith(wrap);
    wrap.append(canvas, button);
  }
}
