/**
 * The page's render loop (ARCHITECTURE.md: JavaScript owns it): what the next frame redraws
 * (`dirty`), the animation frame that draws it, Rust drawing on the canvases, and a drawing
 * that throws reported and retried. main.js marks what an edit changed and hands the loop
 * the page's parts once they are built (`parts`); nothing is computed here but drawing.
 */
import { isTrap } from './engine.js';
import { showReadouts, showPerformance, fmt } from './readouts.js';

const $ = (id) => document.getElementById(id);
export const HISTORY_IDS = ['chart-u1', 'chart-u2', 'chart-v1', 'chart-v2', 'chart-w'];
const CURVE_IDS = { eta: 'chart-eta', mean_v2: 'chart-mean-v2', a_n: 'chart-a-n', a_v: 'chart-a-v' };
/** The longest the phase portrait and the curves wait behind new time histories (ms). */
const DEFER_LIMIT = 100;
/** A failed drawing is tried again after this long (ms), doubled each time, this many times. */
const DRAW_RETRY_MS = 250;
const DRAW_RETRIES = 5;

// The page's own figure for the "slider input → time histories redrawn": the
// main-thread time of the input handler(s) plus that of the next frame up to the histories
// drawn, as one performance measure per redraw. The wait for the frame in between (vsync,
// idle) is left out; the browser's compositing of the canvases after the frame is not in it.
const REDRAW_MEASURE = 'slider input → time histories redrawn (main-thread work)';

export class RenderLoop {
  constructor() {
    // What the next frame redraws. The time histories and read-outs come first; the phase
    // portrait, the schematic's data, the curves and the warnings follow in the frame after, so
    // the frame that answers an edit stays short.
    // The render loop runs on demand: marking anything dirty asks for a frame, and a frame asks
    // for the next only while something still waits (drawing deferred, a sweep state not shown
    // yet; a playing schematic asks for its own), so an idle page costs the browser nothing.
    this.framePending = false;
    this.schedule = () => {
      if (this.framePending) return;
      this.framePending = true;
      requestAnimationFrame((now) => this.frame(now));
    };
    this.dirty = new Proxy(
      { history: true, phase: true, readouts: true, curves: true, warnings: false, hash: false },
      {
        set: (flags, key, on) => {
          flags[key] = on;
          if (on) this.schedule();
          return true;
        },
      },
    );
    this.drawFailure = null; // { attempts, text, hold } while drawing fails; hold: no frame of its own
    this.curvesKey = null; // what the curves were last drawn from
    this.deferredSince = null; // when the rest first waited for a frame without new histories
    this.editWork = null; // { start, ms } of the edits since the last history redraw
    this.frameStart = 0;
    this.measures = 0;
    // The page's parts the frames draw with, from main.js once they are built: { page (its
    // state, result, curves and sliding; rerun()), engine, wasm, cursors, hash, schematic,
    // animation, mapPanel, sweepStatus, showTarget(), warn() }.
    this.parts = null;
  }

  /** Marks the charts, the read-outs and the warnings for the next frame. */
  redrawAll() {
    for (const k of ['history', 'phase', 'readouts', 'curves', 'warnings']) this.dirty[k] = true;
  }

  /** Runs an edit's handler, timing it for the measure above. */
  timed(f) {
    return (...args) => {
      const t0 = performance.now();
      f(...args);
      this.editWork ??= { start: t0, ms: 0 };
      this.editWork.ms += performance.now() - t0;
    };
  }

  /**
   * Draws what is marked dirty; called from the animation frame. The time histories and the
   * read-outs go first; when they were drawn, the rest waits for the next frame (unless
   * `all`), so the frame that answers an edit does no more than it must. It waits at most
   * DEFER_LIMIT ms: in a steady drag every frame brings new histories, and the phase portrait,
   * the curves and the sweep's progress must follow the drag too.
   */
  draw({ all = false } = {}) {
    const { page, engine, wasm, cursors, hash, schematic, mapPanel, sweepStatus, showTarget, warn } = this.parts;
    const { state, result, curves } = page;
    const { dirty } = this;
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
      if (this.editWork) {
        if (++this.measures > 10000) {
          performance.clearMeasures(REDRAW_MEASURE);
          this.measures = 1;
        }
        performance.measure(REDRAW_MEASURE, { start: this.editWork.start, duration: this.editWork.ms + (performance.now() - this.frameStart) });
        this.editWork = null;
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
      hash.write({ throttled: page.sliding });
    }
    page.sliding = false; // a drag's next input says so again
    if (answered && !all) {
      this.deferredSince ??= performance.now();
      if (performance.now() - this.deferredSince < DEFER_LIMIT) return; // frame() asks for the next frame anyway
    }
    this.deferredSince = null;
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
      if (key !== this.curvesKey?.key || curves !== this.curvesKey?.curves || size !== this.curvesKey?.size) {
        this.curvesKey = null; // set again only once all four are drawn
        $('export-sweep-csv').disabled = !curves;
        const canvases = Object.fromEntries(Object.entries(CURVE_IDS).map(([kind, id]) => [kind, $(id)]));
        const si = state.units === 'si' ? showTarget() : null;
        engine.drawCurves(state, canvases, curves, curves ? curves.log : state.log, si);
        this.curvesKey = { key, curves, size };
        drew = true;
      }
    }
    if (mapPanel.draw()) drew = true;
    sweepStatus.show();
    if (this.drawFailure && drew) {
      // What was asked for was drawn, to the end: the failure is over.
      this.drawFailure = null;
      dirty.warnings = true;
    }
    if (dirty.warnings && result) {
      dirty.warnings = false;
      warn();
    }
  }

  /**
   * A drawing that threw: said in the warnings and tried again a few times, later each time
   * (after a trap the engine has a new Simulator, which is given the state in effect first).
   */
  drawFailed(e) {
    const { page, engine, schematic, warn } = this.parts;
    const attempts = (this.drawFailure?.attempts ?? 0) + 1;
    const gaveUp = attempts > DRAW_RETRIES;
    const message = engine.messageOf(e);
    const text = gaveUp
      ? `Drawing the charts failed ${attempts} times (${message}); the numbers above are still the engine's. Reloading the page may help.`
      : `Drawing the charts failed (${message}); trying again.`;
    // Until the retry (or, having given up, until an edit asks for a frame) no frame follows,
    // so a drawing that keeps failing does not fail sixty times a second.
    this.drawFailure = { attempts, text, hold: true };
    if (isTrap(e)) {
      try {
        page.rerun();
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
      if (this.drawFailure) this.drawFailure.hold = false;
      this.curvesKey = null;
      this.redrawAll();
      schematic.dirty = true;
    }, DRAW_RETRY_MS * 2 ** (attempts - 1));
  }

  /** The animation frame: draws, moves the schematic and the cursors, and asks for the next while something waits. */
  frame(now) {
    const { schematic, cursors, animation, mapPanel, sweepStatus } = this.parts;
    this.framePending = false;
    this.frameStart = performance.now();
    try {
      this.draw();
      schematic.tick(now);
    } catch (e) {
      this.drawFailed(e);
    }
    cursors.place(schematic.t, schematic.playing);
    animation.sync();
    // (A playing schematic asks for its own frames: its tick marks it dirty, see onChange.)
    if (!this.drawFailure?.hold && (Object.values(this.dirty).some(Boolean) || sweepStatus.pending || mapPanel.pending)) this.schedule();
  }
}
