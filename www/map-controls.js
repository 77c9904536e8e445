/**
 * The Map panel's controls (map-panel.js): an axis row each for x and y (#map-x, #map-y with
 * their ranges), what is shown (#map-quantity, contours), the swap, best-cell and CSV buttons,
 * and the caption under the map (#map-info). A setting is checked by the engine through the
 * panel before it is kept; refused, its message shows at the axis' fields.
 */
import { el } from './controls.js';
import { mapAxes, mapQuantities, mapAxis, mapPageCheck } from './map-grid.js';
import { mapRun } from './map-request.js';
import { parseNumber } from './state.js';
import { fmt } from './readouts.js';

const $ = (id) => document.getElementById(id);

const FIELD_WORDS = { min: 'from', max: 'to', points: 'points' };

export class MapControls {
  /** Builds the controls into #map-tools and wires them to `panel`, the MapPanel. */
  constructor(panel) {
    this.panel = panel;
    this.build();
    this.wire();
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
    const s = this.panel.getState();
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
    const s = this.panel.getState();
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
    const err = this.panel.check(next);
    const msg = k ? $(`msg-map-${k}`) : null;
    if (err) {
      if (msg) msg.textContent = `${what}: ${err}. Nothing is applied; the map shown stays.`;
      this.sync();
      return false;
    }
    for (const a of ['x', 'y']) $(`msg-map-${a}`).textContent = '';
    this.panel.setState(next);
    this.sync();
    this.panel.refresh();
    return true;
  }

  wire() {
    for (const k of ['x', 'y']) {
      $(`map-${k}`).addEventListener('change', (ev) => {
        const a = mapAxis(ev.target.value);
        const s = this.panel.getState();
        // A new parameter takes a range of its own: the old one belongs to the old parameter.
        const next = { ...s, [`map-${k}`]: a.name, [`map-${k}-min`]: a.min, [`map-${k}-max`]: a.max, [`map-${k}-log`]: a.log };
        this.apply(next, k, `${k} = ${a.sym} is not applied`);
      });
      $(`map-${k}-log`).addEventListener('change', (ev) => {
        const on = ev.target.checked;
        this.apply({ ...this.panel.getState(), [`map-${k}-log`]: on }, k, `a ${on ? 'logarithmic' : 'linear'} ${k} axis is not applied`);
      });
      for (const f of ['min', 'max', 'points']) {
        const field = $(`map-${k}-${f}`);
        const key = `map-${k}-${f}`;
        const commit = (leaving) => {
          const s = this.panel.getState();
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
          if (!kept) field.value = leaving ? String(this.panel.getState()[key]) : text;
        };
        field.addEventListener('input', () => field.removeAttribute('aria-invalid'));
        field.addEventListener('keydown', (ev) => {
          if (ev.key === 'Enter') commit(false);
          else if (ev.key === 'Escape') {
            ev.stopPropagation();
            field.value = String(this.panel.getState()[key]);
            field.removeAttribute('aria-invalid');
            $(`msg-map-${k}`).textContent = '';
          }
        });
        field.addEventListener('blur', () => commit(true));
      }
    }
    $('map-quantity').addEventListener('change', (ev) => {
      this.panel.setState({ ...this.panel.getState(), 'map-quantity': ev.target.value });
      this.panel.dirty = true;
    });
    $('map-contours').addEventListener('change', (ev) => {
      this.panel.setState({ ...this.panel.getState(), 'map-contours': ev.target.checked });
      this.panel.dirty = true;
    });
    $('map-swap').addEventListener('click', () => {
      const s = this.panel.getState();
      const next = { ...s };
      for (const f of ['', '-min', '-max', '-points', '-log']) [next[`map-x${f}`], next[`map-y${f}`]] = [s[`map-y${f}`], s[`map-x${f}`]];
      this.apply(next, 'x', 'swapping the axes is not applied');
    });
    $('map-best').addEventListener('click', () => {
      const d = this.panel.drawn;
      if (d?.best) this.panel.pointer.setCell(d.best.index % d.map.nx, Math.floor(d.best.index / d.map.nx));
    });
    $('export-map-csv').addEventListener('click', () => this.panel.exportCsv());
  }
}
