/**
 * The Map panel: the design map's controls (#map-x, #map-y with their ranges, #map-quantity,
 * contours), the map on #map-canvas (drawn by the engine), the read-out of the cell under the
 * pointer or the keyboard cursor (#map-hover), a click or Enter that sets the state to a cell,
 * and the CSV export. The maps are computed on the curves' worker pool (map-runner.js).
 *
 * The map recomputes whenever what it depends on changes (map-grid.js `mapKey`: everything but
 * its own two parameters, which a click sets), coarse only during a slider's drag — but only
 * while the panel is on screen: a map nobody sees is not worth a second of both cores. One
 * scrolled into view that is out of date starts at once.
 *
 * A map setting is checked by the engine (`map_axes`) before it is kept; refused, its message
 * shows at the axis' fields, nothing is applied and the map shown stays.
 */
import { el } from './controls.js';
import { mapAxes, mapQuantities, mapAxis, specOf, mapKey, cellState, cellFields, cellAt, cellCentre, composite, computed, bestCell, mapPageCheck, MAP_FIELDS } from './map-grid.js';
import { siCells, mapSiCsv, siWhere, SI_MAP_FIELD } from './map-si.js';
import { paperOf, bestFor } from './units.js';
import { MapRunner } from './map-runner.js';
import { paramsOf, settingsOf, encodeHash, parseNumber } from './state.js';
import { fmt, watts, SweepStatus } from './readouts.js';
import { mainRun, runName } from './runs.js';
import { download, mapCsv } from './export.js';

const $ = (id) => document.getElementById(id);

/** A partial map is redrawn at most this often while its rows come in (ms). */
const PARTIAL_INTERVAL = 120;

/** The progress bar and text are updated at most this often (ms). */
const PROGRESS_INTERVAL = 100;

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

const FIELD_WORDS = { min: 'from', max: 'to', points: 'points' };

export class MapPanel {
  /**
   * @param {object} parts
   *   wasm: the engine's package (map_axes); engine: the adapter (drawMap, messageOf);
   *   getState(), setState(next): the page's state, and keeping a state whose map settings
   *     changed (nothing else: the engine has nothing to run for them);
   *   applyState(next, changed): what a click on a cell asks the page for;
   *   pool(), ready: the workers (curves.js's Curves has them); schedule(): asks for a frame.
   */
  constructor({ wasm, engine, getState, setState, applyState, pool, ready, schedule }) {
    Object.assign(this, { wasm, engine, getState, setState, applyState, schedule });
    this.canvas = $('map-canvas');
    this.hover = $('map-hover');
    this.section = $('map-section');
    this.visible = false;
    this.key = null; // what the map asked for last depends on
    this.shown = null; // the map to draw: coarse, partial or refined
    this.drawn = null; // { map, placed, best } of the last drawing
    this.dirtyFlag = true;
    this.drawnAt = -Infinity;
    this.cursor = null; // { i, j } of the keyboard cursor
    this.requestedAt = 0;
    this.requests = 0; // requests started, each map's `request.id` (for scripts that time them)
    this.status = new SweepStatus({ progress: $('map-progress'), text: $('map-status'), boxes: [this.section] }, PROGRESS_INTERVAL);
    this.error = null;
    this.runner = new MapRunner({
      pool,
      ready,
      axesOf: (request, spec) => this.gridOf(request, spec),
      onResult: (map) => this.show(map),
      onPartial: (map) => this.show(map),
      onState: (s, text, fraction) => {
        this.status.set(s, text, fraction);
        this.schedule();
      },
      onError: (message) => {
        // The map shown is of other parameters: it goes, rather than stand for these.
        this.error = message;
        this.shown = null;
        this.dirty = true;
        $('map-error').textContent = `The map could not be computed: ${message}`;
        $('map-error').hidden = false;
      },
    });
    this.build();
    this.wire();
    new IntersectionObserver((entries) => {
      const on = entries.some((e) => e.isIntersecting);
      if (on === this.visible) return;
      this.visible = on;
      if (on) {
        this.dirty = true;
        this.refresh();
      }
    }).observe(this.section);
  }

  get dirty() {
    return this.dirtyFlag;
  }

  set dirty(on) {
    this.dirtyFlag = on;
    if (on) this.schedule();
  }

  /** Whether a frame is still wanted: a drawing or progress waits for its interval. */
  get pending() {
    return (this.visible && this.dirtyFlag) || Boolean(this.status.pending);
  }

  /** The grid's values by the engine, after its checks: { x, y }; throws its Error. */
  axes(params, omega, spec) {
    const all = this.wasm.map_axes(params, omega, spec);
    return { x: all.subarray(0, spec.x.points), y: all.subarray(spec.x.points) };
  }

  /**
   * The grid's values of a request's `spec` (the paper's, maybe capped to a coarse size):
   * { x, y } and, in SI, `si`: the SI grid it stands for { spec, x, y, m1 } (the engine's).
   */
  gridOf(request, spec) {
    const grid = this.axes(request.params, request.omega, spec);
    if (!request.si) return grid;
    const cap = (a, n) => ({ ...a, points: n });
    const si = { x: cap(request.si.spec.x, spec.x.points), y: cap(request.si.spec.y, spec.y.points) };
    const all = this.wasm.drive_map_values(si);
    return { ...grid, si: { spec: si, x: all.subarray(0, si.x.points), y: all.subarray(si.x.points), m1: request.si.m1 } };
  }

  /**
   * The paper's grid of state `s`'s map at the paper's parameters `params` and `omega`: its
   * own, or in SI the engine's conversion of its SI grid for its drive (`drive_map_spec`,
   * which refuses in SI units). Throws the engine's Error.
   */
  paperSpec(s, params, omega) {
    return s.units === 'si' ? this.wasm.drive_map_spec(params, omega, specOf(s), s.m1) : specOf(s);
  }

  /** Null if the engine accepts the map of state `s`, else its reason. */
  check(s) {
    try {
      // A link's state in SI may not have its paper fields derived from its drive yet.
      const p = s.units === 'si' ? paperOf(s, this.wasm) : s;
      const params = paramsOf(p);
      this.axes(params, p.omega, this.paperSpec(s, params, p.omega));
      return null;
    } catch (e) {
      return this.engine.messageOf(e);
    }
  }

  /** The controls: an axis row each for x and y, then what is shown. */
  build() {
    const axisRow = (k) => {
      const select = el('select', { id: `map-${k}` });
      const num = (f, mode) => el('input', { type: 'text', inputmode: mode, id: `map-${k}-${f}`, class: 'num', autocomplete: 'off', spellcheck: 'false', 'aria-describedby': `msg-map-${k}` });
      return el(
        'fieldset',
        { class: 'map-axis', id: `map-axis-${k}` },
        el('legend', { text: k === 'x' ? 'x axis (along a row)' : 'y axis (row to row)' }),
        el('label', { class: 'map-param' }, 'parameter ', select),
        el('label', {}, 'from ', num('min', 'decimal')),
        el('label', {}, 'to ', num('max', 'decimal'), el('span', { class: 'unit', id: `map-${k}-unit` })),
        el('label', {}, 'points ', num('points', 'numeric')),
        el('label', { class: 'check' }, el('input', { type: 'checkbox', id: `map-${k}-log` }), ' logarithmic'),
        el('div', { class: 'msg', id: `msg-map-${k}`, role: 'alert', 'aria-live': 'assertive' }),
      );
    };
    const quantity = el('select', { id: 'map-quantity' });
    $('map-tools').append(
      axisRow('x'),
      axisRow('y'),
      el(
        'div',
        { class: 'map-view' },
        el('label', {}, 'Colour shows ', quantity),
        el('label', { class: 'check' }, el('input', { type: 'checkbox', id: 'map-contours' }), ' contour lines'),
        el('button', { type: 'button', id: 'map-swap', title: 'Exchange the x and y axes with their ranges' }, 'Swap x and y'),
      ),
    );
  }

  /** The choices of the axes and the quantity in unit system `units`, once per system. */
  options(units) {
    if (this.units === units) return;
    this.units = units;
    const axis = (a) => el('option', { value: a.name, text: `${a.sym} — ${a.label}${a.unit ? ` (${a.unit})` : ''}` });
    for (const k of ['x', 'y']) $(`map-${k}`).replaceChildren(...mapAxes(units).map(axis));
    $('map-quantity').replaceChildren(...mapQuantities(units).map(([v, text]) => el('option', { value: v, text })));
  }

  /** The state's map settings in the controls. */
  sync() {
    const s = this.getState();
    this.options(s.units);
    for (const k of ['x', 'y']) {
      $(`map-${k}`).value = s[`map-${k}`];
      for (const f of ['min', 'max', 'points']) {
        const field = $(`map-${k}-${f}`);
        if (document.activeElement !== field) field.value = String(s[`map-${k}-${f}`]);
      }
      $(`map-${k}-log`).checked = s[`map-${k}-log`];
    }
    $('map-quantity').value = s['map-quantity'];
    $('map-contours').checked = s['map-contours'];
    // In SI the range's unit follows the "to" field (the axis' choice names it too).
    for (const k of ['x', 'y']) {
      const unit = mapAxis(s[`map-${k}`])?.unit;
      $(`map-${k}-unit`).textContent = unit ? ` ${unit}` : '';
    }
    this.describe();
  }

  /** The caption under the map: what every cell is, and what a click does. */
  describe() {
    const s = this.getState();
    const [x, y] = [mapAxis(s['map-x']), mapAxis(s['map-y'])];
    const fixed = s['map-x'] === 'omega' || s['map-y'] === 'omega' ? '' : ` at ω = ${fmt(s.omega)}`;
    const best = s.f2 < 0 || s['map-x'] === 'f2' || s['map-y'] === 'f2' ? ' (for η and A_n under a load f₂ < 0, the most negative: the most work done against the load)' : '';
    const model = mapRun(s).model === 'clutch' ? 'ideal clutch (λ → ∞)' : 'penalty model';
    if (s.units === 'si') {
      const at = s['map-x'] === 'freq' || s['map-y'] === 'freq' ? '' : ` at f = ${fmt(s.freq)} Hz`;
      const v = s['target-speed'];
      const by = s.targetBy === 'eta' ? 'the highest |η|' : 'the least input power';
      const marks = v > 0
        ? `the diamond the cell of ${by} among those that reach the required speed v* = ${fmt(v)} m/s; the cells that do not are washed out, and the green line is where v̄₂ = v*`
        : 'the diamond the best cell: the largest value (for η and P under a load F₂ < 0, the most negative); set a required speed v* to mark where the drive meets it';
      $('map-info').textContent = `Every cell is a steady state of this drive (${model}), by the exact integrator${at}, with the other quantities in effect. The ring marks the drive in effect, ${marks}. Click a cell (or focus the map, move with the arrow keys and press Enter) to set ${x.sym} and ${y.sym} to its values.`;
      return;
    }
    $('map-info').textContent = `Every cell is a steady state of the ${model}, by the exact integrator${fixed}, with the other parameters in effect. The ring marks the state in effect, the diamond the best cell: the largest value${best}. Click a cell (or focus the map, move with the arrow keys and press Enter) to set ${x.sym} and ${y.sym} to its values.`;
  }

  /**
   * Tries state `next` for the map's settings `keys` of axis `k` (or of the view); returns
   * whether it was kept. A refusal is shown at the axis, and the controls show what is in effect.
   */
  apply(next, k, what) {
    const err = this.check(next);
    const msg = k ? $(`msg-map-${k}`) : null;
    if (err) {
      if (msg) msg.textContent = `${what}: ${err}. Nothing is applied; the map shown stays.`;
      this.sync();
      return false;
    }
    for (const a of ['x', 'y']) $(`msg-map-${a}`).textContent = '';
    this.setState(next);
    this.sync();
    this.refresh();
    return true;
  }

  wire() {
    for (const k of ['x', 'y']) {
      $(`map-${k}`).addEventListener('change', (ev) => {
        const a = mapAxis(ev.target.value);
        const s = this.getState();
        // A new parameter takes a range of its own: the old one belongs to the old parameter.
        const next = { ...s, [`map-${k}`]: a.name, [`map-${k}-min`]: a.min, [`map-${k}-max`]: a.max, [`map-${k}-log`]: a.log };
        this.apply(next, k, `${k} = ${a.sym} is not applied`);
      });
      $(`map-${k}-log`).addEventListener('change', (ev) => {
        const on = ev.target.checked;
        this.apply({ ...this.getState(), [`map-${k}-log`]: on }, k, `a ${on ? 'logarithmic' : 'linear'} ${k} axis is not applied`);
      });
      for (const f of ['min', 'max', 'points']) {
        const field = $(`map-${k}-${f}`);
        const key = `map-${k}-${f}`;
        const commit = (leaving) => {
          const s = this.getState();
          const text = field.value.trim();
          const v = parseNumber(text);
          if (leaving && field.getAttribute('aria-invalid') === 'true') {
            // Refused already (on Enter), and said so: leaving only puts back the value in effect.
            field.value = String(s[key]);
            field.removeAttribute('aria-invalid');
            return;
          }
          if (v === s[key]) {
            field.removeAttribute('aria-invalid');
            if (leaving) field.value = String(s[key]);
            return;
          }
          const err = v === null ? `“${text}” is not a number` : mapPageCheck(key, v);
          const what = `${k} axis, ${FIELD_WORDS[f]}: ${text} is not applied`;
          let kept;
          if (err) {
            $(`msg-map-${k}`).textContent = `${what}: ${err}. Nothing is applied; the map shown stays.`;
            kept = false;
          } else {
            kept = this.apply({ ...s, [key]: v }, k, what);
          }
          // A refused text stays to be corrected while the field has the focus, marked; it
          // gives way to the value in effect when the focus leaves (the message stays).
          if (!kept && !leaving) field.setAttribute('aria-invalid', 'true');
          else field.removeAttribute('aria-invalid');
          if (!kept) field.value = leaving ? String(this.getState()[key]) : text;
        };
        field.addEventListener('input', () => field.removeAttribute('aria-invalid'));
        field.addEventListener('keydown', (ev) => {
          if (ev.key === 'Enter') commit(false);
          else if (ev.key === 'Escape') {
            ev.stopPropagation();
            field.value = String(this.getState()[key]);
            field.removeAttribute('aria-invalid');
            $(`msg-map-${k}`).textContent = '';
          }
        });
        field.addEventListener('blur', () => commit(true));
      }
    }
    $('map-quantity').addEventListener('change', (ev) => {
      this.setState({ ...this.getState(), 'map-quantity': ev.target.value });
      this.dirty = true;
    });
    $('map-contours').addEventListener('change', (ev) => {
      this.setState({ ...this.getState(), 'map-contours': ev.target.checked });
      this.dirty = true;
    });
    $('map-swap').addEventListener('click', () => {
      const s = this.getState();
      const next = { ...s };
      for (const f of ['', '-min', '-max', '-points', '-log']) [next[`map-x${f}`], next[`map-y${f}`]] = [s[`map-y${f}`], s[`map-x${f}`]];
      this.apply(next, 'x', 'swapping the axes is not applied');
    });
    $('map-best').addEventListener('click', () => {
      const d = this.drawn;
      if (d?.best) this.setCell(d.best.index % d.map.nx, Math.floor(d.best.index / d.map.nx));
    });
    $('export-map-csv').addEventListener('click', () => this.exportCsv());
    this.wirePointer();
  }

  /** Hover, click, and the keyboard cursor on the canvas. */
  wirePointer() {
    const c = this.canvas;
    const cellOf = (ev) => {
      const d = this.drawn;
      if (!d || c.clientWidth === 0) return null;
      const r = c.width / c.clientWidth;
      return cellAt(d.placed, d.map.nx, d.map.ny, ev.offsetX * r, ev.offsetY * (c.height / c.clientHeight));
    };
    c.addEventListener('mousemove', (ev) => {
      const cell = cellOf(ev);
      if (cell) this.read(cell.i, cell.j, 'click');
      this.box('hoverBox', 'map-hover-box', cell);
    });
    c.addEventListener('mouseleave', () => {
      this.box('hoverBox', 'map-hover-box', null);
      // The keyboard cursor's cell, if there is one, is read out again instead.
      if (this.cursor) this.placeCursor();
      else this.read(null);
    });
    c.addEventListener('click', (ev) => {
      const cell = cellOf(ev);
      if (cell) this.setCell(cell.i, cell.j);
    });
    // The keyboard cursor is the keyboard's: a click that focuses the map shows none.
    c.addEventListener('focus', () => {
      const d = this.drawn;
      if (!d || !c.matches(':focus-visible')) return;
      this.cursor ??= this.stateCell() ?? { i: d.map.nx >> 1, j: d.map.ny >> 1 };
      this.placeCursor();
    });
    c.addEventListener('blur', () => {
      this.box('cursorBox', 'map-cursor', null);
      this.cursor = null;
    });
    c.addEventListener('keydown', (ev) => {
      const d = this.drawn;
      if (!d) return;
      // A map focused by a click gets its keyboard cursor at the first key.
      this.cursor ??= this.stateCell() ?? { i: d.map.nx >> 1, j: d.map.ny >> 1 };
      const step = ev.shiftKey ? 10 : 1;
      const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step], PageUp: [0, 10], PageDown: [0, -10], Home: [-Infinity, 0], End: [Infinity, 0] };
      if (ev.key === 'Enter' || ev.key === ' ') {
        ev.preventDefault();
        this.setCell(this.cursor.i, this.cursor.j);
        this.placeCursor();
      } else if (moves[ev.key]) {
        ev.preventDefault();
        const [di, dj] = moves[ev.key];
        const clamp = (v, n) => Math.max(0, Math.min(n - 1, v));
        this.cursor = { i: clamp(this.cursor.i + di, d.map.nx), j: clamp(this.cursor.j + dj, d.map.ny) };
        this.placeCursor();
      }
    });
  }

  /** The cell nearest to the state's own two parameters, if the state lies on the map. */
  stateCell() {
    const d = this.drawn;
    const s = this.getState();
    const nearest = (values, v) => {
      let best = 0;
      values.forEach((w, i) => Math.abs(w - v) < Math.abs(values[best] - v) && (best = i));
      return best;
    };
    const g = d.map.si ?? d.map;
    const at = (name) => s[mapAxis(name).fields[0]];
    const [x, y] = [at(g.spec.x.axis), at(g.spec.y.axis)];
    const inside = (vals, v) => v >= Math.min(vals[0], vals[vals.length - 1]) && v <= Math.max(vals[0], vals[vals.length - 1]);
    return inside(g.x, x) && inside(g.y, y) ? { i: nearest(g.x, x), j: nearest(g.y, y) } : null;
  }

  /**
   * Puts the keyboard cursor's box over its cell, and reads the cell out. The cursor is the
   * keyboard's (`this.cursor` is set by a key or a focus by Tab); a click shows none.
   */
  placeCursor() {
    const d = this.drawn;
    if (!d || !this.cursor) return;
    this.cursor = { i: Math.min(this.cursor.i, d.map.nx - 1), j: Math.min(this.cursor.j, d.map.ny - 1) };
    this.box('cursorBox', 'map-cursor', document.activeElement === this.canvas ? this.cursor : null);
    this.read(this.cursor.i, this.cursor.j, 'Enter');
  }

  /**
   * Shows the box `name` (an element of class `cls` over the canvas, made at first use) over
   * `cell` of the map drawn, at least 6 CSS pixels wide, or hides it (`cell` null).
   */
  box(name, cls, cell) {
    const d = this.drawn;
    if (!this[name]) {
      this[name] = el('div', { class: cls, 'aria-hidden': 'true' });
      this.canvas.parentElement.append(this[name]);
    }
    const b = this[name];
    b.hidden = !cell || !d;
    if (b.hidden) return;
    const r = this.canvas.width / Math.max(1, this.canvas.clientWidth);
    const { x, y } = cellCentre(d.placed, d.map.nx, d.map.ny, cell.i, cell.j);
    const w = Math.max(6, (d.placed.right - d.placed.left) / d.map.nx / r);
    const h = Math.max(6, (d.placed.bottom - d.placed.top) / d.map.ny / r);
    Object.assign(b.style, { left: `${x / r - w / 2}px`, top: `${y / r - h / 2}px`, width: `${w}px`, height: `${h}px` });
  }

  /** Shows cell (i, j) of the map drawn in #map-hover (its full-precision values in data-*). */
  read(i, j, how) {
    const d = this.drawn;
    const h = this.hover;
    for (const k of Object.keys(h.dataset)) delete h.dataset[k];
    if (i === null || !d) {
      h.textContent = 'Point at the map, or focus it and use the arrow keys, to read a cell.';
      return;
    }
    const m = d.map;
    const k = j * m.nx + i;
    const g = m.si ?? m;
    const [sx, sy] = [mapAxis(g.spec.x.axis).sym, mapAxis(g.spec.y.axis).sym];
    Object.assign(h.dataset, { i: String(i), j: String(j), x: String(g.x[i]), y: String(g.y[j]), stage: m.stage });
    const where = m.si ? siWhere(m, i, j, fmt) : `${sx} = ${fmt(m.x[i])}, ${sy} = ${fmt(m.y[j])}`;
    const act = how === 'click' ? 'click' : 'press Enter';
    if (!computed(m.values, k)) {
      h.textContent = `${where}: not computed yet (the refined map is coming in; the colour is the coarse map's).`;
      return;
    }
    for (const f of MAP_FIELDS) h.dataset[f] = String(m.values[f][k]);
    const v = (f) => fmt(m.values[f][k]);
    const steady = m.values.converged[k] ? `steady after ${m.values.periods[k]} periods` : `not steady after ${m.values.periods[k]} periods`;
    if (m.si && d.perf) {
      const p = (f) => d.perf[f][k];
      for (const f of ['speed_m_s', 'power_w', 'input_power_w']) h.dataset[f] = String(p(f));
      const meets = d.target > 0 ? (p('speed_m_s') >= d.target ? '; reaches v*' : '; short of v*') : '';
      h.textContent = `${where}: v̄₂ = ${fmt(p('speed_m_s'))} m/s, P = ${watts(p('power_w'))}, P_in = ${watts(p('input_power_w'))}, η = ${fmt(p('eta'))}${meets}; ${steady}${m.stage === 'coarse' ? ' (coarse map)' : ''}. To set ${sx} and ${sy} to these, ${act}.`;
      return;
    }
    h.textContent = `${where}: η = ${v('eta')}, mean du₂/dt = ${v('mean_v2')}, A_n = ${v('a_n')}, A_v = ${v('a_v')}; ${steady}${m.stage === 'coarse' ? ' (coarse map)' : ''}. To set ${sx} and ${sy} to these, ${act}.`;
  }

  /** Sets the state to cell (i, j) of the map drawn: the whole page follows. */
  setCell(i, j) {
    const d = this.drawn;
    if (!d) return;
    const g = d.map.si ?? d.map;
    this.applyState(cellState(this.getState(), g.spec, g.x[i], g.y[j]), cellFields(g.spec));
  }

  /** A map from the runner: the newest is the one to draw. */
  show(map) {
    this.error = null;
    $('map-error').hidden = true;
    this.shown = map;
    this.dirty = true;
    if (map.stage !== 'partial') document.dispatchEvent(new CustomEvent('vibromotor:map', { detail: map }));
  }

  /** What the map of state `s` is: the request for the runner, and its key. */
  request(s) {
    const params = paramsOf(s);
    const settings = mapSettings(s);
    const spec = this.paperSpec(s, params, s.omega);
    // In SI the cells are the paper's grid's; the SI grid and m₁ say what they stand for.
    const si = s.units === 'si' ? { spec: specOf(s), m1: s.m1 } : null;
    const key = mapKey(params, s.omega, settings, spec) + (si ? JSON.stringify(si) : '');
    return { params, settings, omega: s.omega, spec, si, key, label: { hash: encodeHash(s), name: runName(settings.model, settings.method) } };
  }

  /**
   * The state changed (an edit, a click, a link): the map is redrawn (its marks move), and
   * recomputed if what it depends on changed and it is on screen. `patient`: a drag's input.
   */
  refresh({ patient = false } = {}) {
    this.describe();
    if (!this.visible) {
      this.dirty = true;
      return;
    }
    let request;
    try {
      request = this.request(this.getState());
    } catch (e) {
      // A state whose map the engine refuses (it should not pass the checks): the map goes,
      // and says why, rather than the edit that led here failing.
      this.key = null;
      this.runner.cancel();
      this.runner.onError(this.engine.messageOf(e));
      return;
    }
    if (request.key === this.key) {
      // The same map: only its marks may have moved.
      this.dirty = true;
      return;
    }
    // A new map comes: the one shown stays as it is until its coarse picture replaces it.
    this.key = request.key;
    this.requestedAt = performance.now();
    request.id = ++this.requests;
    this.runner.start(request, { patient });
  }

  /** Computes the map again from the start, as if its inputs had changed (the benchmark's). */
  recompute() {
    this.key = null;
    this.shown = null;
    this.refresh();
  }

  /** A drag ended: its last map is computed in full. */
  settle() {
    this.runner.settle();
  }

  /** Draws the map if it changed; called from the page's animation frame. Returns whether it drew. */
  draw() {
    this.status.show();
    if (!this.dirtyFlag || !this.visible || this.canvas.width === 0) return false;
    const now = performance.now();
    // Rows of one map are drawn at most every PARTIAL_INTERVAL; the first drawing of a map
    // (its coarse picture, seen through its first rows if they came first) at once.
    const again = this.shown?.stage === 'partial' && this.drawn?.map.stage === 'partial' && this.drawn.map.request === this.shown.request;
    if (again && now - this.drawnAt < PARTIAL_INTERVAL) return false;
    this.dirtyFlag = false;
    const s = this.getState();
    const q = s['map-quantity'];
    // A map of the other unit system (just switched from) is not this state's map.
    let map = this.shown && Boolean(this.shown.si) === (s.units === 'si') ? this.shown : null;
    if (!map) {
      // Nothing computed yet (or the last map failed): the grid's axes over empty cells.
      let request;
      let axes;
      try {
        request = this.request(s);
        axes = this.gridOf(request, request.spec);
      } catch {
        return false;
      }
      const spec = request.spec;
      const n = spec.x.points * spec.y.points;
      const empty = {};
      for (const f of MAP_FIELDS) empty[f] = new Float64Array(n).fill(NaN);
      map = { spec, nx: spec.x.points, ny: spec.y.points, x: axes.x, y: axes.y, si: axes.si, values: empty, stage: 'empty', request: { omega: request.omega } };
    }
    // A partial map's contours would trace the seams between its rows and the coarse fill,
    // and cost a third of a frame each time: they wait for the map to be complete.
    const contours = s['map-contours'] && map.stage !== 'partial';
    let placed;
    let perf = null;
    const target = s['target-speed'];
    if (map.si) {
      // A real drive: the cells' SI values, and the design target's marks (map-si.js).
      perf = siCells(map, this.wasm);
      const values = perf[SI_MAP_FIELD[q]];
      const aim = target > 0 ? bestFor(perf, target, s.targetBy) : null;
      const best = aim ? aim.best?.index : bestCell(map, values, q, s);
      const speeds = target > 0 ? perf.speed_m_s : new Float64Array(0);
      placed = this.engine.drawMapSi(this.canvas, map.si.spec, map.si.m1, values, q, contours, best, speeds, target);
      this.showTarget(map, aim, s);
    } else {
      const values = map.stage === 'partial' ? composite(map, map.coarse, q) : map.values[q];
      placed = this.engine.drawMap(this.canvas, map.spec, values, q, contours, bestCell(map, values, q, s));
    }
    this.drawn = { map, placed, perf, target, best: map.stage === 'refined' || map.stage === 'coarse' ? placed.best : undefined };
    this.drawnAt = now;
    $('map-best').disabled = !this.drawn.best;
    $('export-map-csv').disabled = !(map.stage === 'refined' || map.stage === 'coarse');
    // What the pointer or the cursor reads is read again from the new drawing (its cell, if
    // the new grid still has it).
    if (this.cursor) this.placeCursor();
    else if (this.hover.dataset.i !== undefined) {
      const [i, j] = [Number(this.hover.dataset.i), Number(this.hover.dataset.j)];
      const inside = i < map.nx && j < map.ny;
      this.read(inside ? i : null, j, 'click');
      this.box('hoverBox', 'map-hover-box', inside ? { i, j } : null);
    }
    document.dispatchEvent(new CustomEvent('vibromotor:map-drawn', { detail: { stage: map.stage, id: map.request?.id, since: now - this.requestedAt } }));
    return true;
  }

  /**
   * The design target's answer on a map in SI (#map-target): the cell it picks, with its speed
   * and input power, or plainly that no cell reaches the required speed (and the fastest).
   */
  showTarget(map, aim, s) {
    // A polite live region: rewritten once a stage, not at each row of a partial map, so that
    // a screen reader is not made to read it every 120 ms.
    if (map.stage === 'partial') return;
    const out = $('map-target');
    const say = (text) => {
      if (out.textContent !== text) out.textContent = text;
    };
    const v = s['target-speed'];
    if (!(v > 0)) {
      say('Set a required speed v* (Design target) to mark on the map where this drive reaches it.');
      return;
    }
    if (map.stage === 'empty') {
      say(`Waiting for the map to mark where v̄₂ ≥ ${fmt(v)} m/s.`);
      return;
    }
    const { best, fastest } = aim;
    const at = (p) => siWhere(map, p.index % map.nx, Math.floor(p.index / map.nx), fmt);
    const partial = map.stage === 'refined' ? '' : ' (the refined map is still coming in)';
    if (!best) {
      const most = fastest ? `; the fastest cell is ${fmt(fastest.speed)} m/s, at ${at(fastest)}` : '';
      say(`No cell of this map reaches v* = ${fmt(v)} m/s${most}${partial}.`);
      return;
    }
    const by = s.targetBy === 'eta' ? `the highest |η| (${fmt(best.eta)})` : 'the least input power';
    say(`Best cell for v* = ${fmt(v)} m/s: ${at(best)} — v̄₂ = ${fmt(best.speed)} m/s at an input power of ${watts(best.inputPower)}, ${by} among the cells that reach it${partial}.`);
  }

  /** The map drawn, as CSV: the native CLI's columns, with the state and the grid as comments. */
  exportCsv() {
    const m = this.drawn?.map;
    if (!m || !(m.stage === 'refined' || m.stage === 'coarse')) return;
    const { hash, name } = m.label;
    const grid = `${m.nx} x ${m.ny} cells, ${m.stage} map${m.stage === 'coarse' ? ' (the refined map was still being computed)' : ''}; ${name}`;
    const header = ['vibromotor design map', `state ${hash}`, grid];
    const text = m.si ? mapSiCsv(m, this.drawn.perf, { header: [...header, `SI, a drive of m1 = ${m.si.m1} kg`] }) : mapCsv(m, { header });
    download('vibromotor-map.csv', new Blob([text], { type: 'text/csv' }));
  }
}
