/**
 * The page: wires the controls to the engine's Simulator handle, owns the render loop
 * (requestAnimationFrame, on demand), and hands canvases to Rust for drawing. Every number
 * shown comes from the engine; this file only decides what to ask for and where to put it.
 *
 * Flow of an edit: a control reports a value → `attempt` pushes the candidate state into the
 * Simulator and runs it (history and characteristics at the current ω) → on success the
 * state is kept and the charts are marked for redraw in the next frame; on a refusal the
 * previous state is pushed back and the engine's message is shown at the field.
 */
import init, * as wasm from './pkg/vibromotor.js';
import { CONTROLS, COARSE_POINTS, AUTO_HISTORY_STEPS, control } from './defs.js';
import { defaultState, paramsOf, settingsOf, encodeHash, linkState, linkStateByParts, pageCheck } from './state.js';
import { buildControls, el } from './controls.js';
import { Curves } from './curves.js';
import { Schematic } from './schematic.js';
import { HistoryCursors } from './cursors.js';
import { addPngButtons } from './export.js';
import { fit, wireAnimation, wireExports, wireShare, HashWriter } from './wiring.js';
import { showReadouts, showWarnings, showLinkNotice, modelNames, fmt, SweepStatus } from './readouts.js';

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

/**
 * The text of anything thrown: the engine throws Errors with its message; a panic in Rust
 * arrives as an opaque trap, whose real message the engine keeps for `last_panic()`.
 */
const messageOf = (e) => {
  const panic = e instanceof WebAssembly.RuntimeError ? wasm.last_panic?.() : undefined;
  if (panic) return `internal error in the engine: ${panic}`;
  return typeof e === 'string' ? e : e?.message ?? String(e);
};

/** Shows a message that replaces the page when the engine cannot even load. */
function fatal(text) {
  const box = $('fatal');
  box.hidden = false;
  box.textContent = text;
}

async function main() {
  try {
    await init();
  } catch (e) {
    fatal(`The simulator could not start: ${messageOf(e)}. Serve the page over HTTP (e.g. python3 -m http.server) after building www/pkg.`);
    return;
  }
  const sim = new wasm.Simulator();
  const defaults = defaultState(sim.params(), sim.settings(), sim.omega());
  let state = { ...defaults };
  let result = null; // { summary, chars, overlayChars }
  let curves = null;
  let sweepError = null; // the latest failure of the curves, shown with the warnings
  let refusal = null; // the latest refused preset or fix, shown with the warnings
  let poolNotice = null; // why the curves are computed on the page, if they are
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

  /**
   * The periods of the time history: the state's N, or when automatic the default N, fewer
   * where that would take over AUTO_HISTORY_STEPS steps, but at least the periods to the
   * steady state plus one (see defs.js).
   */
  function historyPeriods(s, chars) {
    if (!s.periodsAuto) return s.periods;
    const most = control('periods').def;
    const affordable = Math.max(1, Math.floor(AUTO_HISTORY_STEPS / Math.max(1, chars.steps_per_period)));
    const steady = chars.converged ? Math.min(most, chars.periods + 1) : most;
    return Math.min(most, Math.max(affordable, steady));
  }

  /** Pushes a state's inputs into the simulator; throws the engine's Error if one is bad. */
  function pushInputs(s) {
    sim.set_params(paramsOf(s));
    sim.set_settings(settingsOf(s));
    sim.set_omega(s.omega);
    sim.set_overlay(s.model === 'both');
  }

  /** Pushes a state into the simulator and runs it; throws the engine's Error on refusal. */
  function run(s) {
    pushInputs(s);
    const chars = sim.characteristics();
    const periods = historyPeriods(s, chars);
    const period = (2 * Math.PI) / s.omega;
    const width = $('chart-u1').width || 1000;
    const shown = s.window === 'all' ? periods : Math.min(periods, Number(s.window));
    const samples = Math.min(200000, Math.max(500, Math.ceil((2 * width * periods) / shown)));
    const summary = sim.run_history(periods * period, samples);
    return { summary, chars, overlayChars: sim.overlay_characteristics(), periods };
  }

  /**
   * A refusal of state `s` in the page's words: the engine's message, except that a step
   * budget's advice names what the page lets one change (with the automatic time step "use a
   * larger time step" is no advice: the chatter bound sets it).
   */
  function refusalOf(e, s) {
    if (e?.name !== 'StepBudget') return messageOf(e);
    const steps = (x) => Math.round(x).toLocaleString('en');
    const advice = s.dtAuto
      ? 'the automatic time step stays under the chatter bound 2/(λ(1 + 1/μ) + h₁ + h₂/μ), so a smaller λ, a larger μ or a higher ω needs fewer (the ideal clutch model has no such bound)'
      : 'a larger time step needs fewer';
    const periods = s.periodsAuto ? '' : ', and so do fewer periods N';
    return `this needs about ${steps(e.needed)} integration steps, over the page's budget of ${steps(e.budget)}: ${advice}${periods}`;
  }

  /** Validates one field of a candidate without running it; returns an error text or null. */
  function check(name, s) {
    const own = pageCheck(name, s[name], s);
    if (own) return own;
    try {
      pushInputs(s);
      return null;
    } catch (e) {
      return messageOf(e);
    }
  }

  /**
   * Tries a candidate state; returns null when it took effect, else the refusal's message
   * (the previous state then stays in effect, in the simulator too).
   */
  function attempt(next, changed) {
    let r;
    try {
      r = run(next);
    } catch (e) {
      // The simulator drops its results with its inputs, so the state in effect is run
      // again: its history and orbit are what the charts and the exports read.
      try {
        result = run(state);
      } catch {
        // The state in effect was accepted before; should it fail now, the old charts stay.
      }
      return refusalOf(e, next);
    }
    state = next.periods === r.periods ? next : { ...next, periods: r.periods };
    result = r;
    for (const k of ['history', 'phase', 'readouts', 'curves', 'warnings', 'hash']) dirty[k] = true;
    if (changed.some((n) => !CURVE_NEUTRAL.has(n))) startCurves();
    refreshPanel();
    return null;
  }

  const labelOf = (name) => {
    const c = control(name);
    return c ? `${c.sym} — ${c.label}` : name;
  };

  // The page's own figure for the "slider input → time histories redrawn": the
  // main-thread time of the input handler(s) plus that of the next frame up to the histories
  // drawn, as one performance measure per redraw. The wait for the frame in between (vsync,
  // idle) is left out; the browser's compositing of the canvases after the frame is not in it.
  const REDRAW_MEASURE = 'slider input → time histories redrawn (main-thread work)';
  let editWork = null; // { start, ms } of the edits since the last history redraw
  let frameStart = 0;
  let measures = 0;

  /** A control's edit: a parsed number, null for text that is not one, undefined for Escape. */
  function onEdit(name, value, raw) {
    const t0 = performance.now();
    applyEdit(name, value, raw);
    editWork ??= { start: t0, ms: 0 };
    editWork.ms += performance.now() - t0;
  }

  // A typed value takes effect keystroke by keystroke, so `typedFrom` keeps the state from
  // before the field's typing began: a text refused or unreadable falls back to it, and so does
  // Escape. Else the prefix typed so far would stay in effect ("1e9", over the step budget,
  // would leave λ = 1; "-0.1" for h₁ would leave h₁ = 0).
  let typedFrom = null; // { name, state }
  // The typing ends when the field is left or Entered (no change event fires when its text is
  // back to what it was), and whenever the state changes by other means.
  document.addEventListener('change', () => (typedFrom = null));
  document.addEventListener('focusout', () => (typedFrom = null));

  /** The fields an edit of `name` changes: h₂ follows h₁ (and back) under "same friction". */
  const fieldsOf = (name) => (state.sameH && (name === 'h1' || name === 'h2') ? [name, name === 'h1' ? 'h2' : 'h1'] : [name]);

  /** Puts `value` into `name` (and its twin); null when it took effect, else why not. */
  function tryValue(name, value) {
    const next = { ...state };
    for (const n of fieldsOf(name)) next[n] = value;
    // A number of periods typed or slid is the user's choice, no longer the automatic one.
    if (name === 'periods') next.periodsAuto = false;
    return pageCheck(name, value, next) ?? attempt(next, fieldsOf(name));
  }

  /** Back to the state before this field's typing, if the typing changed it. */
  function untype(name) {
    if (typedFrom?.name !== name) return;
    const back = { ...state };
    if (name === 'periods') back.periodsAuto = typedFrom.state.periodsAuto;
    for (const n of fieldsOf(name)) back[n] = typedFrom.state[n];
    if (fieldsOf(name).some((n) => back[n] !== state[n]) || back.periodsAuto !== state.periodsAuto) attempt(back, fieldsOf(name));
    for (const n of fieldsOf(name)) panel.show(n, state[n], { keepField: n === name });
  }

  function applyEdit(name, value, raw) {
    if (value === undefined) {
      // Escape.
      untype(name);
      typedFrom = null;
      panel.show(name, state[name]);
      panel.message(name, '');
      return;
    }
    if (raw === null) typedFrom = null; // a slider, a reset
    else if (typedFrom?.name !== name) typedFrom = { name, state };
    const err = value === null ? `“${raw}” is not a number` : tryValue(name, value);
    if (err) {
      untype(name);
      panel.message(name, `${labelOf(name)}: ${err}. Still using ${state[name]}.`);
      panel.show(name, state[name], { keepField: raw !== null });
      return;
    }
    for (const n of fieldsOf(name)) {
      panel.message(n, '');
      panel.show(n, state[n], { keepField: n === name && raw !== null });
    }
  }

  /** Applies a whole new state (presets, fixes, flags); shows a refusal in the warnings. */
  function applyState(next, changed) {
    typedFrom = null;
    const err = attempt(next, changed);
    refusal = err ? `That change was refused: ${err}. The previous values stay in effect.` : null;
    dirty.warnings = true;
    syncAll();
  }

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
  const panel = buildControls($('controls'), defaults, {
    onEdit,
    onReset: (name) => (name === 'periods' ? applyState({ ...state, periodsAuto: true }, ['periods']) : onEdit(name, defaults[name], null)),
    extras: {
      mass1: [el('label', { class: 'check' }, sameH, ' same friction h₁ = h₂ = h (as in the paper)')],
      numerics: [
        el('label', { class: 'check' }, dtAuto, ' automatic time step (recommended)'),
        el('label', { class: 'check' }, periodsAuto, ` automatic N: ${control('periods').def} periods, fewer at low ω (at most ${AUTO_HISTORY_STEPS.toLocaleString('en')} steps, never short of the steady state)`),
        el('label', { class: 'select' }, 'Switching rule ', rule),
      ],
      sweep: [el('label', { class: 'check' }, logX, ' logarithmic ω axis and spacing')],
    },
  });
  sameH.addEventListener('change', () => {
    const next = { ...state, sameH: sameH.checked };
    if (sameH.checked) next.h2 = next.h1;
    applyState(next, ['h2']);
  });
  dtAuto.addEventListener('change', () => applyState({ ...state, dtAuto: dtAuto.checked }, ['dt']));
  logX.addEventListener('change', () => applyState({ ...state, log: logX.checked }, ['log']));
  periodsAuto.addEventListener('change', () => applyState({ ...state, periodsAuto: periodsAuto.checked }, ['periods']));
  rule.addEventListener('change', () => applyState({ ...state, rule: rule.value }, ['rule']));
  $('param-model').addEventListener('change', (e) => applyState({ ...state, model: e.target.value }, ['model']));
  $('param-window').addEventListener('change', (e) => applyState({ ...state, window: e.target.value }, ['window']));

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
    $('param-window').value = String(state.window);
    refreshPanel();
  }

  /** Enables what applies: the dt field only with a manual step, the rule only for penalty. */
  function refreshPanel() {
    periodsAuto.checked = state.periodsAuto; // typing N turns it off
    panel.enable('dt', !state.dtAuto);
    if (state.dtAuto && result) panel.show('dt', result.summary.dt);
    if (state.periodsAuto) panel.show('periods', state.periods);
    rule.disabled = state.model === 'clutch';
    // The ideal clutch is the λ → ∞ limit: λ means nothing to it.
    panel.enable('lambda', state.model !== 'clutch');
    const names = modelNames(state);
    for (const legend of document.querySelectorAll('[data-overlay-legend]')) {
      legend.hidden = state.model !== 'both';
      legend.querySelector('[data-name="primary"]').textContent = names[0];
      legend.querySelector('[data-name="overlay"]').textContent = names[1];
    }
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
  wireShare(() => state);

  // The curves, computed by the worker pool.
  const sweepStatus = new SweepStatus({ progress: $('sweep-progress'), text: $('sweep-text'), boxes: [$('box-eta'), $('curves')] }, PROGRESS_INTERVAL);
  const curvesRunner = new Curves({
    sweepPacked: wasm.sweep_packed,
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
    const settings = [settingsOf(state, { mainThread: false })];
    if (state.model === 'both') settings.push({ ...settings[0], model: 'clutch' });
    curvesRunner.start({
      params: paramsOf(state),
      settings,
      min: state['omega-min'],
      max: state['omega-max'],
      points: state['omega-points'],
      log: state.log,
      coarse: COARSE_POINTS,
      // What the curves are of, for their CSV: the state may have moved on when it is saved.
      label: { hash: encodeHash(state), names: modelNames(state) },
    }, { patient: sliding });
  }

  // Fixes offered by the warnings.
  const fixes = {
    dtAuto: () => applyState({ ...state, dtAuto: true }, ['dt']),
    f2Load: () => applyState({ ...state, f2: -state.f2 }, ['f2']),
    morePeriods: () => applyState({ ...state, 'max-periods': Math.min(1000000, state['max-periods'] * 4) }, ['max-periods']),
  };

  // Restore the state from the URL hash: each field checked on its own, bad ones reported.
  function restoreFromHash() {
    typedFrom = null;
    refusal = null;
    const link = linkState(location.hash, defaults, check);
    if (attempt(link.next, ['mu'])) {
      const runs = (s) => {
        try {
          run(s);
          return null;
        } catch (e) {
          return refusalOf(e, s);
        }
      };
      attempt(linkStateByParts(link, defaults, runs), ['mu']);
    }
    showLinkNotice($('url-notice'), link.bad, labelOf);
    dirty.warnings = true;
  }

  // Canvases: fit to their boxes now and whenever the layout changes.
  const allCanvases = [...document.querySelectorAll('canvas')];
  const refit = () => {
    if (allCanvases.map(fit).some(Boolean)) {
      dirty.history = true;
      dirty.phase = true;
      dirty.curves = true;
      schematic.dirty = true;
      cursors.measure();
    }
  };
  const schematic = new Schematic($('schematic'));
  schematic.onChange = schedule;
  allCanvases.forEach(fit);
  new ResizeObserver(refit).observe(document.querySelector('main'));
  addPngButtons(allCanvases); // each canvas in a positioned wrapper, which the cursors need
  const cursors = new HistoryCursors(HISTORY_IDS.map($));

  wireAnimation(schematic);

  wireExports({ sim, getState: () => state, getCurves: () => curves, getSummary: () => result?.summary });

  let curvesKey = null; // what the curves were last drawn from
  // The URL hash follows the state; during a drag it is rewritten at most every HASH_INTERVAL
  // ms, and at its end (the change event) at once.
  const hash = new HashWriter(() => encodeHash(state), HASH_INTERVAL);
  document.addEventListener('input', (ev) => (sliding = ev.target instanceof HTMLInputElement && ev.target.type === 'range'), true);
  document.addEventListener('change', () => {
    sliding = false;
    hash.flush();
    curvesRunner.settle();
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
    if (dirty.history && result) {
      dirty.history = false;
      answered = true;
      const h = result.summary;
      const period = (2 * Math.PI) / state.omega;
      const from = state.window === 'all' ? 0 : Math.max(0, h.t_end - Number(state.window) * period);
      const [left, right] = sim.draw_history(...HISTORY_IDS.map($), from, h.t_end);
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
      $('history-info').textContent = `simulated 0 ≤ t ≤ ${fmt(h.t_end)}: ${state.periods} periods${how} of T = 2π/ω = ${fmt(period)}, time step ${fmt(h.dt)}, ${h.samples} samples shown`;
    }
    if (dirty.readouts && result) {
      dirty.readouts = false;
      showReadouts(result, state);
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
      sim.draw_phase($('chart-phase'));
      schematic.setData(sim.history_series(), { omega: state.omega, a: state.a, f2: state.f2 });
    }
    if (dirty.curves && result) {
      dirty.curves = false;
      // The marker's values, the ω, the axis and the sweep: the curves change only with these.
      const c = result.chars;
      const o = result.overlayChars;
      const key = JSON.stringify([state.omega, state.log, state.model, c.mean_v2, c.a_n, c.a_v, c.eta, o?.mean_v2, o?.a_n, o?.a_v, o?.eta]);
      const size = Object.values(CURVE_IDS).map((id) => `${$(id).width}x${$(id).height}`).join();
      if (key !== curvesKey?.key || curves !== curvesKey?.curves || size !== curvesKey?.size) {
        curvesKey = { key, curves, size };
        $('export-sweep-csv').disabled = !curves;
        const empty = new Float64Array(0);
        const cv = curves;
        for (const [kind, id] of Object.entries(CURVE_IDS)) {
          sim.draw_curve($(id), kind, cv ? cv.omegas : empty, cv ? cv.primary[kind] : empty, cv?.overlay ? cv.overlay[kind] : empty, cv ? cv.log : state.log);
        }
      }
    }
    sweepStatus.show();
    if (dirty.warnings && result) {
      dirty.warnings = false;
      showWarnings($('warnings'), { result, state, curves, sweepError, refusal, poolNotice, fixes });
    }
  }

  function frame(now) {
    framePending = false;
    frameStart = performance.now();
    try {
      draw();
    } catch (e) {
      fatal(`Drawing failed: ${messageOf(e)}`);
    }
    schematic.tick(now);
    cursors.place(schematic.t, schematic.playing);
    // (A playing schematic asks for its own frames: its tick marks it dirty, see onChange.)
    if (Object.values(dirty).some(Boolean) || sweepStatus.pending) schedule();
  }

  window.vibromotor = { wasm, sim, get state() { return state; }, get curves() { return curves; }, defaults, applyState, schematic };

  if (location.hash.length > 1) restoreFromHash();
  // A link pasted into the address bar of this open page, or Back to an earlier hash, is
  // followed too (the page's own rewrites use replaceState, which fires no hashchange).
  window.addEventListener('hashchange', () => {
    restoreFromHash();
    syncAll();
  });
  if (!result) attempt({ ...state }, ['mu']);
  syncAll();
  draw({ all: true });
  document.body.dataset.ready = '1';
  schedule();
}

main();
