/**
 * The page: wires the controls to the engine (engine.js), owns the render loop
 * (requestAnimationFrame, on demand), and hands canvases to Rust for drawing. Every number
 * shown comes from the engine; this file only decides what to ask for and where to put it.
 *
 * Flow of an edit: a control reports a value → edit.js decides when it applies (a slider at
 * once, typing at a pause or on commit) → `attempt` runs the candidate state in the engine →
 * on success the state is kept and the charts are marked for redraw in the next frame; on a
 * refusal the previous state is run again and the engine's message is shown at the field.
 *
 * boot.js loads this module and calls `start()`; a failure to start is thrown to it, and it
 * shows the message.
 */
import init, * as wasm from './pkg/vibromotor.js';
import { CONTROLS, COARSE_POINTS, AUTO_HISTORY_STEPS, DRIVE_PRESETS, control, unitOf } from './defs.js';
import { settingsOf, paramsOf, encodeHash, linkState, linkStateByParts, pageCheck } from './state.js';
import { Engine, isTrap } from './engine.js';
import { Edits } from './edit.js';
import { compileEngine, workerOptions } from './assets.js';
import { buildControls, el } from './controls.js';
import { Curves } from './curves.js';
import { Schematic } from './schematic.js';
import { HistoryCursors } from './cursors.js';
import { addPngButtons } from './export.js';
import { fit, wireAnimation, wireExports, wireShare, watchPixelRatio, HashWriter } from './wiring.js';
import { showReadouts, showPerformance, watts, showWarnings, showLinkNotice, showMethod, fmt, SweepStatus } from './readouts.js';
import * as units from './units.js';
import { curveRuns, historyRuns, namesOf, oneComparison } from './runs.js';
import { Presentation } from './presentation.js';
import { MapPanel } from './map-panel.js';
import { wireGuide } from './guide.js';

const $ = (id) => document.getElementById(id);
const HISTORY_IDS = ['chart-u1', 'chart-u2', 'chart-v1', 'chart-v2', 'chart-w'];
const CURVE_IDS = { eta: 'chart-eta', mean_v2: 'chart-mean-v2', a_n: 'chart-a-n', a_v: 'chart-a-v' };
/** Fields whose change leaves the curves as they are (they depend on neither). */
const CURVE_NEUTRAL = new Set(['omega', 'periods', 'window']);
/** During a drag the URL hash is rewritten at most this often (ms); its end is written at once. */
const HASH_INTERVAL = 250;
/** The longest the phase portrait and the curves wait behind new time histories (ms). */
const DEFER_LIMIT = 100;
/** A running sweep's progress bar and text are updated at most this often (ms). */
const PROGRESS_INTERVAL = 100;
/** A failed drawing is tried again after this long (ms), doubled each time, this many times. */
const DRAW_RETRY_MS = 250;
const DRAW_RETRIES = 5;

/** Where a page being left keeps its state for its own reload (see the pagehide handler). */
const RELOAD_KEY = 'vibromotor:reload';

/** The state a reloaded page left in the session's storage, if this load is that reload. */
function reloadedHash() {
  try {
    const saved = sessionStorage.getItem(RELOAD_KEY);
    sessionStorage.removeItem(RELOAD_KEY);
    return performance.getEntriesByType('navigation')[0]?.type === 'reload' ? saved : null;
  } catch {
    return null;
  }
}

export async function start() {
  const module = await compileEngine();
  await init({ module_or_path: module });
  const engine = new Engine(wasm, {
    onTrap: (message) => {
      trapNotice = `The engine hit an internal error (${message}) and was restarted with the values in effect.`;
      dirty.warnings = true;
    },
  });
  const defaults = engine.defaults;
  let state = { ...defaults };
  let result = null; // { summary, chars, overlayChars, exact, exactError, periods }
  let curves = null;
  let sweepError = null; // the latest failure of the curves, shown with the warnings
  let refusal = null; // the latest refused preset or fix, shown with the warnings
  let poolNotice = null; // why the curves are computed on the page, if they are
  let trapNotice = null; // the latest trap of the engine, shown with the warnings
  let overlayNote = null; // what choosing one overlay did to the other (runs.js), until the next edit
  let drawFailure = null; // { attempts, text, hold } while drawing fails; hold: no frame of its own
  let sliding = false; // the edit being handled is a range slider's input (a drag)
  // What the next frame redraws. The time histories and read-outs come first; the phase
  // portrait, the schematic's data, the curves and the warnings follow in the frame after, so
  // the frame that answers an edit stays short.
  // The render loop runs on demand: marking anything dirty asks for a frame, and a frame asks
  // for the next only while something still waits (drawing deferred, a sweep state not shown
  // yet; a playing schematic asks for its own), so an idle page costs the browser nothing.
  let framePending = false;
  const schedule = () => {
    if (framePending) return;
    framePending = true;
    requestAnimationFrame(frame);
  };
  const dirty = new Proxy(
    { history: true, phase: true, readouts: true, curves: true, warnings: false, hash: false },
    {
      set(flags, key, on) {
        flags[key] = on;
        if (on) schedule();
        return true;
      },
    },
  );
  const redrawAll = () => {
    for (const k of ['history', 'phase', 'readouts', 'curves', 'warnings']) dirty[k] = true;
  };

  /** Runs a state in the engine, sampled for the width the histories are drawn at. */
  const run = (s) => engine.run(s, $('chart-u1').width || 1000);

  /**
   * Tries a candidate state; returns null when it took effect, else the refusal's message
   * (the previous state then stays in effect, in the simulator too).
   */
  function attempt(next, changed) {
    let r;
    try {
      // In SI the engine derives the paper's parameters from the drive (units.js): an
      // unphysical drive is refused here, with the quantity and its unit named.
      next = units.resolve(next, changed, wasm);
      r = run(next);
    } catch (e) {
      // The simulator drops its results with its inputs, so the state in effect is run
      // again: its history and orbit are what the charts and the exports read.
      try {
        result = run(state);
      } catch {
        // The state in effect was accepted before; should it fail now, the old charts stay.
      }
      if (isTrap(e)) redrawAll();
      return engine.refusalOf(e, next);
    }
    state = next.periods === r.periods ? next : { ...next, periods: r.periods };
    result = r;
    trapNotice = null; // the restarted engine has run a state of its own since
    overlayNote = null; // said once, for the edit that made it
    redrawAll();
    dirty.hash = true;
    // The target's load is F₂ shown again (units.js): an edit of one shows in the other.
    for (const [a, b] of [['F2', 'target-load'], ['target-load', 'F2']]) if (changed.includes(a)) edits.view?.show(b, state[b]);
    if (changed.some((n) => !CURVE_NEUTRAL.has(n))) startCurves();
    mapPanel.refresh({ patient: sliding });
    refreshPanel();
    return null;
  }

  const labelOf = (name) => {
    const c = control(name);
    if (!c) return name;
    const unit = unitOf(c, state.units);
    return `${c.sym}${unit ? ` (${unit})` : ''} — ${c.label}`;
  };

  // The page's own figure for the issue's "slider input → time histories redrawn": the
  // main-thread time of the input handler(s) plus that of the next frame up to the histories
  // drawn, as one performance measure per redraw. The wait for the frame in between (vsync,
  // idle) is left out; the browser's compositing of the canvases after the frame is not in it.
  const REDRAW_MEASURE = 'slider input → time histories redrawn (main-thread work)';
  let editWork = null; // { start, ms } of the edits since the last history redraw
  let frameStart = 0;
  let measures = 0;
  /** Runs an edit's handler, timing it for the measure above. */
  const timed = (f) => (...args) => {
    const t0 = performance.now();
    f(...args);
    editWork ??= { start: t0, ms: 0 };
    editWork.ms += performance.now() - t0;
  };

  // The control panel, with the page's own checkboxes and selects in their groups.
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
  const edits = new Edits({ getState: () => state, attempt, view: null, labelOf });
  const panel = buildControls($('controls'), defaults, {
    onSet: timed((name, value) => edits.set(name, value)),
    onType: (name, text) => edits.type(name, text),
    onCommit: timed((name) => edits.commit(name)),
    onLeave: (name) => edits.leave(name),
    onEscape: (name) => edits.escape(name),
    onReset: (name) => (name === 'periods' ? applyState({ ...state, periodsAuto: true }, ['periods']) : edits.set(name, defaults[name])),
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
  edits.view = panel;
  sameH.addEventListener('change', () => {
    const next = { ...state, sameH: sameH.checked };
    if (sameH.checked) next.h2 = next.h1;
    applyState(next, ['h2']);
  });
  dtAuto.addEventListener('change', () => applyState({ ...state, dtAuto: dtAuto.checked }, ['dt']));
  logX.addEventListener('change', () => applyState({ ...state, log: logX.checked }, ['log']));
  periodsAuto.addEventListener('change', () => applyState({ ...state, periodsAuto: periodsAuto.checked }, ['periods']));
  rule.addEventListener('change', () => applyState({ ...state, rule: rule.value }, ['rule']));
  targetBy.addEventListener('change', () => applyState({ ...state, targetBy: targetBy.value }, ['targetBy']));
  targetGo.addEventListener('click', () => {
    const freq = Number(targetGo.dataset.freq);
    if (freq > 0) applyState({ ...state, freq }, ['freq']);
  });
  // The unit system: a switch converts once (units.js), so the physical state is the same;
  // a switch back with nothing edited restores the fields left behind exactly (`memo`).
  let unitsMemo = null;
  $('units').addEventListener('change', (e) => {
    let switched;
    try {
      switched = units.switchUnits(state, e.target.value, unitsMemo, wasm);
    } catch (err) {
      refusal = `Switching the units was refused: ${engine.messageOf(err)}. The previous values stay in effect.`;
      dirty.warnings = true;
      syncAll();
      return;
    }
    if (!applyState(switched.state, ['units'])) unitsMemo = switched.memo;
  });
  // One overlay at a time: "both" in one select ends the other's (runs.js), and says so.
  const overlayChoice = (field) => (e) => {
    const { state: next, note } = oneComparison({ ...state, [field]: e.target.value }, state);
    if (!applyState(next, [field])) overlayNote = note;
  };
  $('param-model').addEventListener('change', overlayChoice('model'));
  $('param-method').addEventListener('change', overlayChoice('method'));
  $('param-window').addEventListener('change', (e) => applyState({ ...state, window: e.target.value }, ['window']));

  /** Applies a whole new state (presets, fixes, flags); shows a refusal in the warnings. */
  function applyState(next, changed) {
    edits.end();
    const err = attempt(next, changed);
    refusal = err ? `That change was refused: ${err}. The previous values stay in effect.` : null;
    dirty.warnings = true;
    syncAll();
    return err;
  }

  /** Shows every value of the state in its control. */
  function syncAll() {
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
    showSystem();
    mapPanel.sync();
    refreshPanel();
  }

  /**
   * Enables what applies: the time step and the switching rule only where Newmark's method
   * runs (the exact one has neither), the dt field only with a manual step, the rule only for
   * the penalty model.
   */
  function refreshPanel() {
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
  function showSystem() {
    document.documentElement.dataset.units = state.units;
    $('log-axis-symbol').textContent = state.units === 'si' ? 'f' : 'ω';
    panel.system(state.units);
    const preset = units.presetOf(state, DRIVE_PRESETS);
    $('units-note').textContent = preset
      ? DRIVE_PRESETS[preset].note
      : 'A real drive in SI: masses in kg, k in N/m, dampings in N·s/m, forces in N (F₂ < 0 resists the drive), f in Hz; the engine maps it exactly onto the paper’s model.';
  }

  // Presets: the paper's parameters keep the page's other choices; the figures set ω too.
  const paperParams = (s) => {
    const out = { ...s };
    for (const c of CONTROLS.filter((c) => c.kind === 'param')) out[c.name] = defaults[c.name];
    return { ...out, sameH: true };
  };
  $('preset-defaults').addEventListener('click', () => applyState(paperParams(state), ['mu']));
  $('preset-fig1').addEventListener('click', () => applyState({ ...paperParams(state), omega: 0.1 }, ['mu']));
  $('preset-fig2').addEventListener('click', () => applyState({ ...paperParams(state), omega: 3 }, ['mu']));
  // The real drives (defs.js, DRIVE_PRESETS) switch to SI and set the drive.
  for (const key of Object.keys(DRIVE_PRESETS)) {
    $(`preset-${key}`).addEventListener('click', () => {
      if (!applyState(units.presetState(state, DRIVE_PRESETS[key]), ['m1'])) unitsMemo = null;
    });
  }
  wireShare(() => state);
  const guide = wireGuide({ defaults, applyState, settings: engine.settings() });

  // The curves, computed by the worker pool.
  const sweepStatus = new SweepStatus({ progress: $('sweep-progress'), text: $('sweep-text'), boxes: [$('box-eta'), $('curves')] }, PROGRESS_INTERVAL);
  const curvesRunner = new Curves({
    sweepPacked: wasm.sweep_packed,
    mapPacked: wasm.map_packed,
    pool: { module, ...workerOptions() },
    onResult: (c) => {
      curves = c;
      dirty.curves = true;
      dirty.warnings = true;
      // For scripts that drive the page (the end-to-end tests): every result, none missed.
      document.dispatchEvent(new CustomEvent('vibromotor:curves', { detail: c }));
    },
    // Progress arrives with every chunk of every worker; the page shows the latest, at most
    // every PROGRESS_INTERVAL ms (SweepStatus).
    onState: (s, text, fraction) => {
      sweepStatus.set(s, text, fraction);
      schedule();
    },
    onError: (message) => {
      // The curves of the parameters before are no curves of these: they go, rather than
      // stand (and be exported) under the new parameters.
      sweepError = message;
      curves = null;
      dirty.curves = true;
      dirty.warnings = true;
    },
    onNotice: (message) => {
      poolNotice = message;
      dirty.warnings = true;
    },
  });
  function startCurves() {
    sweepError = null;
    const runs = curveRuns(state).filter(Boolean);
    const settings = runs.map((run) => settingsOf(state, { mainThread: false, run }));
    curvesRunner.start({
      params: paramsOf(state),
      settings,
      min: state['omega-min'],
      max: state['omega-max'],
      points: state['omega-points'],
      log: state.log,
      coarse: COARSE_POINTS,
      // What the curves are of, for their CSV: the state may have moved on when it is saved.
      label: { hash: encodeHash(state), names: namesOf(runs), runs, m1: state.m1 },
    }, { patient: sliding });
  }

  // Fixes offered by the warnings. The button goes with its warning, so the focus moves to
  // the control the fix changed rather than fall back to the document.
  const fix = (next, changed, focus) => () => {
    applyState(next(), changed);
    $(focus)?.focus();
  };
  const fixes = {
    dtAuto: fix(() => ({ ...state, dtAuto: true }), ['dt'], 'param-dt-auto'),
    f2Load: fix(() => ({ ...state, f2: -state.f2 }), ['f2'], 'param-f2'),
    morePeriods: fix(() => ({ ...state, 'max-periods': Math.min(1000000, state['max-periods'] * 4) }), ['max-periods'], 'param-max-periods'),
  };

  // Restore the state from the URL hash: each field checked on its own, bad ones reported.
  function restoreFromHash(text = location.hash) {
    edits.end();
    refusal = null;
    // A link in SI holds the drive: its values are checked, and the state run, as the
    // engine's conversion of the drive (units.js), which refuses an unphysical one.
    const engineCheck = (name, s) => {
      try {
        return engine.check(units.resolve(s, [name], wasm));
      } catch (e) {
        return engine.messageOf(e);
      }
    };
    const check = (name, s) => (name === 'map' ? mapPanel.check(s) : pageCheck(name, s[name], s) ?? engineCheck(name, s));
    const link = linkState(text, defaults, check);
    // A link sets a whole state: resolve takes it as an edit of one of its own system's fields
    // (m₁ in SI, μ in the paper's), as the presets are.
    const whole = (s) => (s.units === 'si' ? ['m1'] : ['mu']);
    if (attempt(link.next, whole(link.next))) {
      const runs = (s) => {
        try {
          run(units.resolve(s, whole(s), wasm));
          return null;
        } catch (e) {
          return engine.refusalOf(e, s);
        }
      };
      const parts = linkStateByParts(link, defaults, runs);
      attempt(parts, whole(parts));
    }
    showLinkNotice($('url-notice'), link.bad, labelOf);
    dirty.warnings = true;
  }

  // Canvases: fit to their boxes now and whenever their size or the pixel ratio changes.
  const allCanvases = [...document.querySelectorAll('canvas')];
  const presentation = new Presentation({ button: $('presentation'), onChange: () => refit() });
  const refit = () => {
    if (allCanvases.map((c) => fit(c, presentation.zoom)).some(Boolean)) {
      dirty.history = true;
      dirty.phase = true;
      dirty.curves = true;
      schematic.dirty = true;
      cursors.measure();
      mapPanel.dirty = true;
    }
  };
  const schematic = new Schematic($('schematic'));
  schematic.onChange = schedule;
  allCanvases.forEach((c) => fit(c, presentation.zoom));
  const resizes = new ResizeObserver(refit);
  for (const c of allCanvases) resizes.observe(c);
  watchPixelRatio(refit);
  addPngButtons(allCanvases); // each canvas in a positioned wrapper, which the cursors need
  const cursors = new HistoryCursors(HISTORY_IDS.map($));
  // The design map, on the curves' workers. Its own settings change the state without a run
  // of the engine (there is nothing to run for them); a click on a cell is an edit like any.
  const mapPanel = new MapPanel({
    wasm,
    engine,
    getState: () => state,
    setState: (next) => {
      state = next;
      dirty.hash = true;
    },
    applyState: (next, changed) => applyState(next, changed),
    pool: () => curvesRunner.pool,
    ready: curvesRunner.ready,
    schedule,
  });

  const animation = wireAnimation(schematic);

  wireExports({ sim: engine, conv: wasm, getState: () => state, getCurves: () => curves, getSummary: () => result?.summary });

  let curvesKey = null; // what the curves were last drawn from
  // The URL hash follows the state; during a drag it is rewritten at most every HASH_INTERVAL
  // ms, and at its end (the change event) at once.
  const hash = new HashWriter(() => encodeHash(state), HASH_INTERVAL);
  document.addEventListener('input', (ev) => (sliding = ev.target instanceof HTMLInputElement && ev.target.type === 'range'), true);
  document.addEventListener('change', () => {
    sliding = false;
    hash.flush();
    curvesRunner.settle();
    mapPanel.settle();
  });
  // A reload keeps what was typed and not yet applied: the reload's address is fixed before
  // the page hears of it, so the state, typing applied, is left in the session's storage for
  // the reloaded page to read (restoreFromHash) instead of its address.
  window.addEventListener('pagehide', () => {
    edits.flush();
    hash.flush();
    try {
      sessionStorage.setItem(RELOAD_KEY, encodeHash(state));
    } catch {
      // No storage (a private window's quota, a file:// page): the address's state is kept.
    }
  });

  let deferredSince = null; // when the rest first waited for a frame without new histories

  /**
   * Draws what is marked dirty; called from the animation frame. The time histories and the
   * read-outs go first; when they were drawn, the rest waits for the next frame (unless
   * `all`), so the frame that answers an edit does no more than it must. It waits at most
   * DEFER_LIMIT ms: in a steady drag every frame brings new histories, and the phase portrait,
   * the curves and the sweep's progress must follow the drag too.
   */
  function draw({ all = false } = {}) {
    let answered = false;
    let drew = false;
    if (dirty.history && result) {
      dirty.history = false;
      answered = true;
      const h = result.summary;
      const period = (2 * Math.PI) / state.omega;
      const from = state.window === 'all' ? 0 : Math.max(0, h.t_end - Number(state.window) * period);
      const [left, right] = engine.drawHistory(HISTORY_IDS.map($), from, h.t_end, state.units);
      drew = true;
      cursors.drawn({ left, right, from, to: h.t_end });
      const how = state.periodsAuto ? ' (automatic N)' : '';
      if (editWork) {
        if (++measures > 10000) {
          performance.clearMeasures(REDRAW_MEASURE);
          measures = 1;
        }
        performance.measure(REDRAW_MEASURE, { start: editWork.start, duration: editWork.ms + (performance.now() - frameStart) });
        editWork = null;
      }
      // The exact motion has no time step: its samples are evaluations at evenly spaced t.
      const step = state.method === 'exact' ? 'exact motion, no time step' : `time step ${fmt(h.dt)}`;
      // In SI the times are seconds (the engine's time is the drive's, unscaled).
      const [sec, T] = state.units === 'si' ? [' s', 'T = 1/f'] : ['', 'T = 2π/ω'];
      const stepped = state.method === 'exact' ? step : `${step}${sec}`;
      $('history-info').textContent = `simulated 0 ≤ t ≤ ${fmt(h.t_end)}${sec}: ${state.periods} periods${how} of ${T} = ${fmt(period)}${sec}, ${stepped}, ${h.samples} samples shown`;
    }
    if (dirty.readouts && result) {
      dirty.readouts = false;
      showReadouts(result, state);
      if (state.units === 'si') {
        const c = result.chars;
        showPerformance(wasm.performance(state.omega, c.mean_v2, c.a_n, c.a_v, c.eta, state.m1));
      }
    }
    if (dirty.hash) {
      dirty.hash = false;
      hash.write({ throttled: sliding });
    }
    sliding = false; // a drag's next input says so again
    if (answered && !all) {
      deferredSince ??= performance.now();
      if (performance.now() - deferredSince < DEFER_LIMIT) return; // frame() asks for the next frame anyway
    }
    deferredSince = null;
    if (dirty.phase && result) {
      dirty.phase = false;
      engine.drawPhase($('chart-phase'));
      drew = true;
      schematic.setData(engine.historySeries(), { omega: state.omega, a: state.a, f2: state.f2 });
    }
    if (dirty.curves && result) {
      dirty.curves = false;
      // The marker's values, the ω, the axis and the sweep: the curves change only with these.
      const c = result.chars;
      const o = result.overlayChars;
      const key = JSON.stringify([state.omega, state.log, state.model, state.method, c.mean_v2, c.a_n, c.a_v, c.eta, o?.mean_v2, o?.a_n, o?.a_v, o?.eta, state.units, state.m1, state['target-speed'], state.targetBy, state.F2]);
      const size = Object.values(CURVE_IDS).map((id) => `${$(id).width}x${$(id).height}`).join();
      if (key !== curvesKey?.key || curves !== curvesKey?.curves || size !== curvesKey?.size) {
        curvesKey = null; // set again only once all four are drawn
        $('export-sweep-csv').disabled = !curves;
        const canvases = Object.fromEntries(Object.entries(CURVE_IDS).map(([kind, id]) => [kind, $(id)]));
        const si = state.units === 'si' ? showTarget() : null;
        engine.drawCurves(state, canvases, curves, curves ? curves.log : state.log, si);
        curvesKey = { key, curves, size };
        drew = true;
      }
    }
    if (mapPanel.draw()) drew = true;
    sweepStatus.show();
    if (drawFailure && drew) {
      // What was asked for was drawn, to the end: the failure is over.
      drawFailure = null;
      dirty.warnings = true;
    }
    if (dirty.warnings && result) {
      dirty.warnings = false;
      warn();
    }
  }

  /**
   * The SI curves and the design target's answer (#target-result; `data-freq` the best
   * frequency at full precision, `data-met` whether any frequency meets it), for the curves in
   * hand; returns what engine.drawCurves draws in SI.
   */
  function showTarget() {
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

  function warn() {
    const problems = [trapNotice, drawFailure && drawFailure.text].filter(Boolean);
    showWarnings($('warnings'), { result, state, curves, sweepError, refusal, poolNotice, problems, notes: [overlayNote].filter(Boolean), fixes });
  }

  /**
   * A drawing that threw: said in the warnings and tried again a few times, later each time
   * (after a trap the engine has a new Simulator, which is given the state in effect first).
   */
  function drawFailed(e) {
    const attempts = (drawFailure?.attempts ?? 0) + 1;
    const gaveUp = attempts > DRAW_RETRIES;
    const message = engine.messageOf(e);
    const text = gaveUp
      ? `Drawing the charts failed ${attempts} times (${message}); the numbers above are still the engine's. Reloading the page may help.`
      : `Drawing the charts failed (${message}); trying again.`;
    // Until the retry (or, having given up, until an edit asks for a frame) no frame follows,
    // so a drawing that keeps failing does not fail sixty times a second.
    drawFailure = { attempts, text, hold: true };
    if (isTrap(e)) {
      try {
        result = run(state);
      } catch {
        // Drawn from the old results next time, if the state no longer runs.
      }
    }
    try {
      warn();
    } catch {
      // The warnings themselves could not be shown; the retry below still comes.
    }
    if (gaveUp) return;
    setTimeout(() => {
      if (drawFailure) drawFailure.hold = false;
      curvesKey = null;
      redrawAll();
      schematic.dirty = true;
    }, DRAW_RETRY_MS * 2 ** (attempts - 1));
  }

  function frame(now) {
    framePending = false;
    frameStart = performance.now();
    try {
      draw();
      schematic.tick(now);
    } catch (e) {
      drawFailed(e);
    }
    cursors.place(schematic.t, schematic.playing);
    animation.sync();
    // (A playing schematic asks for its own frames: its tick marks it dirty, see onChange.)
    if (!drawFailure?.hold && (Object.values(dirty).some(Boolean) || sweepStatus.pending || mapPanel.pending)) schedule();
  }

  window.vibromotor = {
    wasm,
    engine,
    get sim() {
      return engine.sim;
    },
    get state() {
      return state;
    },
    get curves() {
      return curves;
    },
    get pool() {
      return curvesRunner.pool;
    },
    get curvesWhere() {
      return curvesRunner.where;
    },
    map: mapPanel,
    defaults,
    applyState,
    schematic,
    presentation,
    guide,
  };

  const reloaded = reloadedHash();
  if (reloaded) restoreFromHash(reloaded);
  else if (location.hash.length > 1) restoreFromHash();
  // A link pasted into the address bar of this open page, or Back to an earlier hash, is
  // followed too (the page's own rewrites use replaceState, which fires no hashchange).
  window.addEventListener('hashchange', () => {
    restoreFromHash();
    syncAll();
  });
  const refused = result ? null : attempt({ ...state }, ['mu']);
  if (!result) throw new Error(`the engine refused the paper's own values: ${refused}`);
  syncAll();
  draw({ all: true });
  document.body.dataset.ready = '1';
  schedule();
}
