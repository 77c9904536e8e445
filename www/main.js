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
 *
 * The render loop is render.js's, the control panel panel.js's, following a link links.js's.
 */
import init, * as wasm from './pkg/vibromotor.js';
import { control, unitOf } from './defs.js';
import { encodeHash } from './state.js';
import { Engine, isTrap } from './engine.js';
import { Edits } from './edit.js';
import { compileEngine, workerOptions } from './assets.js';
import { Curves, curvesRequest } from './curves.js';
import { Schematic } from './schematic.js';
import { HistoryCursors } from './cursors.js';
import { addPngButtons } from './export.js';
import { fit, wireAnimation, wireExports, wireShare, watchPixelRatio, HashWriter } from './wiring.js';
import { showWarnings, showLinkNotice, SweepStatus } from './readouts.js';
import * as units from './units.js';
import { Presentation } from './presentation.js';
import { wireChoices } from './choices.js';
import { MapPanel } from './map-panel.js';
import { wireGuide } from './guide.js';
import { RenderLoop, HISTORY_IDS } from './render.js';
import { controlPanel } from './panel.js';
import { reloadedHash, keepForReload, followLink } from './links.js';

const $ = (id) => document.getElementById(id);
/** Fields whose change leaves the curves as they are (they depend on neither). */
const CURVE_NEUTRAL = new Set(['omega', 'periods', 'window']);
/** During a drag the URL hash is rewritten at most this often (ms); its end is written at once. */
const HASH_INTERVAL = 250;
/** A running sweep's progress bar and text are updated at most this often (ms). */
const PROGRESS_INTERVAL = 100;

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
  let sliding = false; // the edit being handled is a range slider's input (a drag)
  const loop = new RenderLoop();
  const { dirty, schedule } = loop;
  const redrawAll = () => loop.redrawAll();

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

  const edits = new Edits({ getState: () => state, attempt, view: null, labelOf });
  const controls = controlPanel({
    defaults,
    handlers: {
      onSet: loop.timed((name, value) => edits.set(name, value)),
      onType: (name, text) => edits.type(name, text),
      onCommit: loop.timed((name) => edits.commit(name)),
      onLeave: (name) => edits.leave(name),
      onEscape: (name) => edits.escape(name),
      onReset: (name) => (name === 'periods' ? applyState({ ...state, periodsAuto: true }, ['periods']) : edits.set(name, defaults[name])),
    },
    getState: () => state,
    applyState: (next, changed) => applyState(next, changed),
    wasm,
  });
  const { panel } = controls;
  edits.view = panel;
  wireChoices({
    defaults,
    getState: () => state,
    applyState: (next, changed) => applyState(next, changed),
    wasm,
    engine,
    refuse: (text) => {
      refusal = text;
      dirty.warnings = true;
      syncAll();
    },
    onNote: (note) => (overlayNote = note),
  });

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
    controls.sync(state);
    mapPanel.sync();
    refreshPanel();
  }

  /** Enables what applies to the state (panel.js). */
  function refreshPanel() {
    controls.refresh(state, result);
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
    curvesRunner.start(curvesRequest(state), { patient: sliding });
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
    const bad = followLink(text, { defaults, engine, wasm, checkMap: (s) => mapPanel.check(s), attempt, run });
    showLinkNotice($('url-notice'), bad, labelOf);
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
    keepForReload(encodeHash(state));
  });

  loop.parts = {
    // The page as the frames read it, when they draw.
    page: {
      get state() {
        return state;
      },
      get result() {
        return result;
      },
      get curves() {
        return curves;
      },
      get sliding() {
        return sliding;
      },
      set sliding(on) {
        sliding = on;
      },
      rerun() {
        result = run(state);
      },
    },
    engine,
    wasm,
    cursors,
    hash,
    schematic,
    animation,
    mapPanel,
    sweepStatus,
    showTarget: () => controls.showTarget(curves, state),
    warn,
  };

  /** Shows the warnings of the state in effect, and a drawing's failure while there is one. */
  function warn() {
    const problems = [trapNotice, loop.drawFailure && loop.drawFailure.text].filter(Boolean);
    showWarnings($('warnings'), { result, state, curves, sweepError, refusal, poolNotice, problems, notes: [overlayNote].filter(Boolean), fixes });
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
  loop.draw({ all: true });
  document.body.dataset.ready = '1';
  schedule();
}
