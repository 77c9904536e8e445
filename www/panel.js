/**
 * The control panel (#controls): every control of defs.js (built by controls.js) with the
 * page's own checkboxes and selects in their groups — the same h, automatic dt and N, the
 * logarithmic axis, the switching rule, how the design target picks its best frequency, its
 * answer and the button that goes there — what the panel shows for a state (`sync`), what
 * applies to it (`refresh`), and the design target's answer for the curves (`showTarget`).
 * An edit goes to main.js: the defs' controls through `handlers` (edit.js), the page's own
 * through `applyState`.
 */
import { CONTROLS, AUTO_HISTORY_STEPS, DRIVE_PRESETS, control } from './defs.js';
import { buildControls, el } from './controls.js';
import { showMethod, fmt, watts } from './readouts.js';
import * as units from './units.js';
import { curveRuns, historyRuns, namesOf } from './runs.js';

const $ = (id) => document.getElementById(id);

/**
 * Builds the panel into #controls; `handlers` are controls.js's (onSet, onType, onCommit,
 * onLeave, onEscape, onReset), `getState()` the state in effect, `applyState(next, changed)`
 * main.js's, `wasm` the engine's package (the SI curves). Returns `panel` (controls.js's) and
 * `sync`, `refresh`, `showTarget`.
 */
export function controlPanel({ defaults, handlers, getState, applyState, wasm }) {
  // The page's own checkboxes and selects, for their groups of the panel.
  const sameH = el('input', { type: 'checkbox', id: 'param-same-h' });
  const dtAuto = el('input', { type: 'checkbox', id: 'param-dt-auto' });
  const logX = el('input', { type: 'checkbox', id: 'param-omega-log' });
  const periodsAuto = el('input', { type: 'checkbox', id: 'param-periods-auto' });
  const rule = el(
    'select',
    { id: 'param-switch-rule' },
    el('option', { value: 'located', text: 'located: steps split where du₁/dt − du₂/dt changes sign' }),
    el('option', { value: 'stepstart', text: 'step start: coupling fixed for each whole step' }),
  );
  // The design target's form (issue 12): its speed and load are controls (defs.js); how the
  // best frequency is chosen, the answer in words and a button to go there are the page's.
  const targetBy = el(
    'select',
    { id: 'param-target-by' },
    el('option', { value: 'power', text: 'the least input power' }),
    el('option', { value: 'eta', text: 'the highest efficiency |η|' }),
  );
  const targetResult = el('p', { id: 'target-result', class: 'target-result', role: 'status', 'aria-live': 'polite' });
  const targetGo = el('button', { type: 'button', id: 'target-go', hidden: '', text: 'Go to the best frequency' });
  // Said where the disabled controls are: the exact method has nothing for them to set.
  const exactNote = el('p', { id: 'numerics-exact-note', class: 'info', text: 'The exact integrator takes no time step: dt and the switching rule apply to Newmark’s method only.' });
  const panel = buildControls($('controls'), defaults, {
    ...handlers,
    extras: {
      mass1: [el('label', { class: 'check paper-only' }, sameH, ' same friction h₁ = h₂ = h (as in the paper)')],
      target: [el('label', { class: 'select' }, 'Best frequency: ', targetBy), targetResult, targetGo],
      numerics: [
        exactNote,
        el('label', { class: 'check' }, dtAuto, ' automatic time step (recommended)'),
        el('label', { class: 'check' }, periodsAuto, ` automatic N: ${control('periods').def} periods, fewer at low ω (at most ${AUTO_HISTORY_STEPS.toLocaleString('en')} steps, never short of the steady state)`),
        el('label', { class: 'select' }, 'Switching rule ', rule),
      ],
      sweep: [el('label', { class: 'check' }, logX, ' logarithmic ', el('span', { id: 'log-axis-symbol', text: 'ω' }), ' axis and spacing')],
    },
  });
  sameH.addEventListener('change', () => {
    const next = { ...getState(), sameH: sameH.checked };
    if (sameH.checked) next.h2 = next.h1;
    applyState(next, ['h2']);
  });
  dtAuto.addEventListener('change', () => applyState({ ...getState(), dtAuto: dtAuto.checked }, ['dt']));
  logX.addEventListener('change', () => applyState({ ...getState(), log: logX.checked }, ['log']));
  periodsAuto.addEventListener('change', () => applyState({ ...getState(), periodsAuto: periodsAuto.checked }, ['periods']));
  rule.addEventListener('change', () => applyState({ ...getState(), rule: rule.value }, ['rule']));
  targetBy.addEventListener('change', () => applyState({ ...getState(), targetBy: targetBy.value }, ['targetBy']));
  targetGo.addEventListener('click', () => {
    const freq = Number(targetGo.dataset.freq);
    if (freq > 0) applyState({ ...getState(), freq }, ['freq']);
  });

  /** Shows every value of the state in its control. */
  function sync(state) {
    for (const c of CONTROLS) {
      panel.show(c.name, state[c.name]);
      panel.message(c.name, '');
    }
    sameH.checked = state.sameH;
    dtAuto.checked = state.dtAuto;
    logX.checked = state.log;
    periodsAuto.checked = state.periodsAuto;
    rule.value = state.rule;
    $('param-model').value = state.model;
    $('param-method').value = state.method;
    $('param-window').value = String(state.window);
    $('units').value = state.units;
    targetBy.value = state.targetBy;
    showSystem(state);
  }

  /**
   * Enables what applies: the time step and the switching rule only where Newmark's method
   * runs (the exact one has neither), the dt field only with a manual step, the rule only for
   * the penalty model.
   */
  function refresh(state, result) {
    periodsAuto.checked = state.periodsAuto; // typing N turns it off
    const stepped = state.method !== 'exact';
    panel.enable('dt', stepped && !state.dtAuto);
    dtAuto.disabled = !stepped;
    if (state.dtAuto && stepped && result) panel.show('dt', result.summary.dt);
    if (state.periodsAuto) panel.show('periods', state.periods);
    rule.disabled = state.model === 'clutch' || !stepped;
    exactNote.hidden = stepped;
    // The ideal clutch is the λ → ∞ limit: λ means nothing to it.
    panel.enable('lambda', state.model !== 'clutch');
    const legends = { history: namesOf(historyRuns(state)), curves: namesOf(curveRuns(state)) };
    for (const legend of document.querySelectorAll('[data-overlay-legend]')) {
      const names = legends[legend.dataset.overlayLegend];
      legend.hidden = !names[1];
      legend.querySelector('[data-name="primary"]').textContent = names[0];
      legend.querySelector('[data-name="overlay"]').textContent = names[1] ?? '';
    }
    showMethod($('curves-method'), state);
  }

  /** Shows the controls, read-outs and notes of the state's unit system (style.css hides the rest). */
  function showSystem(state) {
    document.documentElement.dataset.units = state.units;
    $('log-axis-symbol').textContent = state.units === 'si' ? 'f' : 'ω';
    panel.system(state.units);
    const preset = units.presetOf(state, DRIVE_PRESETS);
    $('units-note').textContent = preset
      ? DRIVE_PRESETS[preset].note
      : 'A real drive in SI: masses in kg, k in N/m, dampings in N·s/m, forces in N (F₂ < 0 resists the drive), f in Hz; the engine maps it exactly onto the paper’s model.';
  }

  /**
   * The SI curves and the design target's answer (#target-result; `data-freq` the best
   * frequency at full precision, `data-met` whether any frequency meets it), for the curves in
   * hand; returns what engine.drawCurves draws in SI.
   */
  function showTarget(curves, state) {
    const si = curves ? units.curvesSi(curves, state, wasm) : { primary: null, overlay: null, bands: [], target: null };
    const best = si.target?.best;
    targetResult.textContent = units.targetText(curves ? si.target : null, state, fmt, curves?.stage, watts);
    targetResult.dataset.met = String(Boolean(best));
    targetResult.dataset.freq = best ? String(best.freq) : '';
    targetGo.hidden = !best;
    targetGo.dataset.freq = best ? String(best.freq) : '';
    if (best) targetGo.textContent = `Go to f = ${fmt(best.freq)} Hz`;
    return si;
  }

  return { panel, sync, refresh, showTarget };
}
