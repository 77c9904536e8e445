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
 * The curves as CSV text, one row per ω and run: its model (penalty, clutch) and method
 * (newmark, exact) in columns of their own, words without commas, so any CSV reader splits them.
 */
export function sweepCsv(curves, runs, { header = [] } = {}) {
  const lines = header.map((h) => `# ${h}`);
  lines.push(['model', 'method', ...FIELDS].join(','));
  const results = [[runs[0], curves.primary]];
  if (curves.overlay) results.push([runs[1], curves.overlay]);
  for (const [run, r] of results) {
    for (let i = 0; i < r.omega.length; i++) {
      lines.push([run.model, run.method, ...FIELDS.map((f) => String(r[f][i]))].join(','));
    }
  }
  return lines.join('\n') + '\n';
}

/**
 * The curves of a real drive of vibrating mass `m1` (kg) as CSV text in SI, one row per
 * frequency and run: the native CLI's SI columns (`freq_hz`, `speed_m_s`, `useful_work_j`,
 * `power_w`, `input_power_w`, `eta`) from the engine's `performance_packed` (`conv`), then the
 * steady state's bookkeeping.
 */
export function sweepSiCsv(curves, runs, m1, conv, { header = [] } = {}) {
  const lines = header.map((h) => `# ${h}`);
  const kept = ['energy_residual', 'periods', 'converged'];
  lines.push(['model', 'method', ...PERFORMANCE_FIELDS, ...kept].join(','));
  const results = [[runs[0], curves.primary]];
  if (curves.overlay) results.push([runs[1], curves.overlay]);
  for (const [run, r] of results) {
    const perf = performanceOf(curves.omegas, r, m1, conv);
    for (let i = 0; i < r.omega.length; i++) {
      lines.push([run.model, run.method, ...PERFORMANCE_FIELDS.map((f) => String(perf[f][i])), ...kept.map((f) => String(r[f][i]))].join(','));
    }
  }
  return lines.join('\n') + '\n';
}

/**
 * A design map as CSV text, as the native CLI's `vibromotor map` writes it: the two axes'
 * names, then the characteristics, one row per cell, x varying fastest.
 */
export function mapCsv(map, { header = [] } = {}) {
  const lines = header.map((h) => `# ${h}`);
  const fields = MAP_FIELDS;
  lines.push([map.spec.x.axis, map.spec.y.axis, ...fields].join(','));
  const v = map.values;
  for (let j = 0; j < map.ny; j++) {
    for (let i = 0; i < map.nx; i++) {
      const k = j * map.nx + i;
      const cells = fields.map((f) => (f === 'converged' ? String(v.converged[k] === 1) : String(v[f][k])));
      lines.push([String(map.x[i]), String(map.y[j]), ...cells].join(','));
    }
  }
  return lines.join('\n') + '\n';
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
