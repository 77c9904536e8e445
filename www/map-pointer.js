/**
 * The cell under the pointer or the keyboard cursor on the Map panel's canvas (map-panel.js):
 * its read-out (#map-hover, full precision in data-*), the boxes over it, and a click or Enter
 * that sets the state to it (an edit like any other, through the panel's applyState).
 */
import { el } from './controls.js';
import { mapAxis, cellState, cellFields, cellAt, cellCentre, computed, MAP_FIELDS } from './map-grid.js';
import { siWhere } from './map-si.js';
import { fmt, watts } from './readouts.js';

export class MapPointer {
  /** Wires the canvas of `panel`, the MapPanel, whose map drawn (`drawn`) it reads. */
  constructor(panel) {
    this.panel = panel;
    this.canvas = panel.canvas;
    this.hover = document.getElementById('map-hover');
    this.cursor = null; // { i, j } of the keyboard cursor
    this.wire();
  }

  /** Hover, click, and the keyboard cursor on the canvas. */
  wire() {
    const c = this.canvas;
    const cellOf = (ev) => {
      const d = this.panel.drawn;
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
      const d = this.panel.drawn;
      if (!d || !c.matches(':focus-visible')) return;
      this.cursor ??= this.stateCell() ?? { i: d.map.nx >> 1, j: d.map.ny >> 1 };
      this.placeCursor();
    });
    c.addEventListener('blur', () => {
      this.box('cursorBox', 'map-cursor', null);
      this.cursor = null;
    });
    c.addEventListener('keydown', (ev) => {
      const d = this.panel.drawn;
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
    const d = this.panel.drawn;
    const s = this.panel.getState();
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
    const d = this.panel.drawn;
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
    const d = this.panel.drawn;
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
    const d = this.panel.drawn;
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
    const d = this.panel.drawn;
    if (!d) return;
    const g = d.map.si ?? d.map;
    this.panel.applyState(cellState(this.panel.getState(), g.spec, g.x[i], g.y[j]), cellFields(g.spec));
  }

  /**
   * What the pointer or the cursor reads is read again from a new drawing of `map` (its cell,
   * if the new grid still has it).
   */
  reread(map) {
    if (this.cursor) this.placeCursor();
    else if (this.hover.dataset.i !== undefined) {
      const [i, j] = [Number(this.hover.dataset.i), Number(this.hover.dataset.j)];
      const inside = i < map.nx && j < map.ny;
      this.read(inside ? i : null, j, 'click');
      this.box('hoverBox', 'map-hover-box', inside ? { i, j } : null);
    }
  }
}
