/**
 * Builds the control panel: for every numeric control a label saying what the symbol means, a
 * slider, a numeric field, a reset button and an inline message region (role="alert"), all
 * with stable ids (`slider-<name>`, `param-<name>`, `reset-<name>`, `msg-<name>`).
 *
 * The panel reports edits and shows what it is told; deciding whether a value is acceptable is
 * left to the caller (which asks the engine), so no rule of the model is repeated here.
 */
import { CONTROLS, GROUPS, GROUP_UNITS, inSystem, unitOf } from './defs.js';
import { parseNumber } from './state.js';

/** Slider positions: fine enough for smooth dragging, coarse enough for arrow keys. */
const STEPS = 1000;

/** The slider position of a value, clamped to the slider's range. */
export function toPosition(c, v) {
  const clamp = (p) => Math.min(STEPS, Math.max(0, Math.round(p)));
  switch (c.scale) {
    case 'log':
    case 'logint':
      return clamp((STEPS * Math.log(Math.max(v, c.min) / c.min)) / Math.log(c.max / c.min));
    case 'log0':
      // Position 0 is exactly 0; positions 1…STEPS span min…max logarithmically.
      if (v <= 0) return 0;
      return Math.max(1, clamp(1 + ((STEPS - 1) * Math.log(Math.max(v, c.min) / c.min)) / Math.log(c.max / c.min)));
    default:
      return clamp((STEPS * (v - c.min)) / (c.max - c.min));
  }
}

/** The value of a slider position, rounded to three significant digits so that the field
 * shows exactly the value in effect. */
export function fromPosition(c, p) {
  let v;
  switch (c.scale) {
    case 'log':
    case 'logint':
      v = c.min * Math.exp((p / STEPS) * Math.log(c.max / c.min));
      break;
    case 'log0':
      v = p <= 0 ? 0 : c.min * Math.exp(((p - 1) / (STEPS - 1)) * Math.log(c.max / c.min));
      break;
    default:
      v = c.min + (p / STEPS) * (c.max - c.min);
  }
  if (c.scale === 'int' || c.scale === 'logint') return Math.round(v);
  if (Math.abs(v) < 1e-9 * (c.max - c.min)) return 0;
  return Number(v.toPrecision(3));
}

/** Creates an element with attributes and children. */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
}

/** A field's text for a value: the full-precision number, so nothing is lost. */
export function fieldText(v) {
  return String(v);
}

/**
 * Builds the panel inside `root`. `extras[group]` are nodes appended to that group's fieldset
 * (checkboxes and selects the caller owns). The hooks receive the edits (see edit.js):
 * `onSet(name, value)` a slider's value, `onType(name, text)` a field's text as it changes,
 * `onCommit(name)` Enter, `onLeave(name)` the field losing the focus, `onEscape(name)`, and
 * `onReset(name)` a reset button's press.
 */
export function buildControls(root, defaults, { onSet, onType, onCommit, onLeave, onEscape, onReset, extras = {} }) {
  const rows = new Map();
  const groups = [];
  for (const [group, legend, siLegend = legend] of GROUPS) {
    const legendNode = el('legend', { text: legend });
    const fs = el('fieldset', { class: 'group', id: `group-${group}` }, legendNode);
    const g = { group, fs, legendNode, legend, siLegend, rows: [], extras: extras[group] ?? [] };
    groups.push(g);
    for (const c of CONTROLS.filter((c) => c.group === group)) {
      const id = `param-${c.name}`;
      const msgId = `msg-${c.name}`;
      const slider = el('input', {
        type: 'range',
        id: `slider-${c.name}`,
        min: '0',
        max: String(STEPS),
        step: '1',
        'aria-label': `${c.sym}, ${c.label} (slider)`,
        'aria-controls': id,
      });
      const field = el('input', {
        type: 'text',
        inputmode: 'decimal',
        id,
        class: 'num',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-describedby': msgId,
      });
      const reset = el('button', {
        type: 'button',
        class: 'reset',
        id: `reset-${c.name}`,
        title: `Reset ${c.sym} to ${defaults[c.name]}`,
        'aria-label': `Reset ${c.sym} to ${defaults[c.name]}`,
        text: '↺',
      });
      const msg = el('div', { class: 'msg', id: msgId, role: 'alert', 'aria-live': 'assertive' });
      const label = el(
        'label',
        { for: id },
        el('span', { class: 'sym', text: c.sym }),
        el('span', { class: 'meaning', text: c.label }),
        // The unit, in SI (a paper control has none: its quantities are per unit mass).
        el('span', { class: 'unit', text: c.unit ?? '' }),
      );
      const row = el('div', { class: 'ctl', id: `ctl-${c.name}` }, label, el('div', { class: 'inputs' }, slider, field, reset), msg);
      slider.addEventListener('input', () => onSet(c.name, fromPosition(c, Number(slider.value))));
      field.addEventListener('input', () => onType(c.name, field.value));
      // Enter applies the text now; Escape restores the value from before the typing.
      field.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter') onCommit(c.name);
        else if (ev.key === 'Escape') {
          // The field's Escape is the field's: it does not also leave the presentation mode.
          ev.stopPropagation();
          onEscape(c.name);
        }
      });
      field.addEventListener('blur', () => onLeave(c.name));
      reset.addEventListener('click', () => onReset(c.name));
      rows.set(c.name, { c, slider, field, msg, row, label });
      g.rows.push(rows.get(c.name));
      fs.append(row);
    }
    for (const node of extras[group] ?? []) fs.append(node);
    root.append(fs);
  }

  let shown = null; // the unit system the panel shows
  return {
    /**
     * Shows the controls of unit system `units` ('paper' or 'si'); the other's rows leave the
     * document (so that the panel holds only what applies: no hidden slider to tab to or to
     * find), keeping their values, which are the other system's, waiting. The shared ones
     * (the initial conditions) show their SI unit in SI. Nothing moves unless the system
     * changes, so no focused control loses its focus.
     */
    system(units) {
      if (units === shown) return;
      shown = units;
      for (const g of groups) {
        const own = g.rows.filter(({ c }) => inSystem(c, units)).map((r) => r.row);
        g.fs.replaceChildren(g.legendNode, ...own, ...g.extras);
      }
      for (const { c, slider, label } of rows.values()) {
        const unit = unitOf(c, units);
        label.querySelector('.unit').textContent = unit ? `(${unit})` : '';
        label.querySelector('.meaning').textContent = (units === 'si' && c.siLabel) || c.label;
        slider.setAttribute('aria-label', `${c.sym}${unit ? ` in ${unit}` : ''}, ${c.label} (slider)`);
      }
      for (const g of groups) {
        g.fs.hidden = Boolean(GROUP_UNITS[g.group]) && GROUP_UNITS[g.group] !== units;
        g.legendNode.textContent = units === 'si' ? g.siLegend : g.legend;
      }
    },
    /** Shows `v` in the field (unless the user is typing there) and on the slider. */
    show(name, v, { keepField = false } = {}) {
      const r = rows.get(name);
      if (!r) return;
      r.slider.value = String(toPosition(r.c, v));
      // Screen readers announce the value, not the slider's internal position.
      r.slider.setAttribute('aria-valuetext', `${r.c.sym} = ${v}`);
      if (!keepField) r.field.value = fieldText(v);
    },
    /**
     * Shows an inline message for a control (empty to clear). The region is a live one, and a
     * write of the same words would be announced again: only a change of words is written.
     */
    message(name, text) {
      const r = rows.get(name);
      if (!r || r.msg.textContent === text) return;
      r.msg.textContent = text;
      r.row.classList.toggle('has-msg', Boolean(text));
    },
    /** Marks the field's text as refused (not in effect), or clears the mark. */
    refused(name, on) {
      const r = rows.get(name);
      if (!r) return;
      r.row.classList.toggle('invalid', on);
      r.field.setAttribute('aria-invalid', on ? 'true' : 'false');
    },
    /** The text in a control's field. */
    text(name) {
      return rows.get(name)?.field.value ?? '';
    },
    /** Enables or disables a control's slider and field. */
    enable(name, on) {
      const r = rows.get(name);
      if (!r) return;
      r.slider.disabled = !on;
      r.field.disabled = !on;
      r.row.classList.toggle('disabled', !on);
    },
    /** The field element of a control. */
    field(name) {
      return rows.get(name)?.field;
    },
  };
}
