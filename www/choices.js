/**
 * The page's choices that set a whole state, beside the control panel (panel.js): the unit
 * system (#units), the overlays and the time window (#param-model, #param-method,
 * #param-window), and the presets: the paper's values and figures, and the real drives.
 */
import { CONTROLS, DRIVE_PRESETS } from './defs.js';
import * as units from './units.js';
import { oneComparison } from './runs.js';

const $ = (id) => document.getElementById(id);

/**
 * Wires the choices to main.js: `getState()` the state in effect, `applyState(next, changed)`
 * its edit of a whole state (the refusal's message, or null); `refuse(text)` says a switch of
 * the units the engine refused, `onNote(text)` what choosing one overlay did to the other.
 */
export function wireChoices({ defaults, getState, applyState, wasm, engine, refuse, onNote }) {
  // The unit system: a switch converts once (units.js), so the physical state is the same;
  // a switch back with nothing edited restores the fields left behind exactly (`memo`).
  let unitsMemo = null;
  $('units').addEventListener('change', (e) => {
    let switched;
    try {
      switched = units.switchUnits(getState(), e.target.value, unitsMemo, wasm);
    } catch (err) {
      refuse(`Switching the units was refused: ${engine.messageOf(err)}. The previous values stay in effect.`);
      return;
    }
    if (!applyState(switched.state, ['units'])) unitsMemo = switched.memo;
  });
  // One overlay at a time: "both" in one select ends the other's (runs.js), and says so.
  const overlayChoice = (field) => (e) => {
    const state = getState();
    const { state: next, note } = oneComparison({ ...state, [field]: e.target.value }, state);
    if (!applyState(next, [field])) onNote(note);
  };
  $('param-model').addEventListener('change', overlayChoice('model'));
  $('param-method').addEventListener('change', overlayChoice('method'));
  $('param-window').addEventListener('change', (e) => applyState({ ...getState(), window: e.target.value }, ['window']));

  // Presets: the paper's parameters keep the page's other choices; the figures set ω too.
  const paperParams = (s) => {
    const out = { ...s };
    for (const c of CONTROLS.filter((c) => c.kind === 'param')) out[c.name] = defaults[c.name];
    return { ...out, sameH: true };
  };
  $('preset-defaults').addEventListener('click', () => applyState(paperParams(getState()), ['mu']));
  $('preset-fig1').addEventListener('click', () => applyState({ ...paperParams(getState()), omega: 0.1 }, ['mu']));
  $('preset-fig2').addEventListener('click', () => applyState({ ...paperParams(getState()), omega: 3 }, ['mu']));
  // The real drives (defs.js, DRIVE_PRESETS) switch to SI and set the drive.
  for (const key of Object.keys(DRIVE_PRESETS)) {
    $(`preset-${key}`).addEventListener('click', () => {
      if (!applyState(units.presetState(getState(), DRIVE_PRESETS[key]), ['m1'])) unitsMemo = null;
    });
  }
}
