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
 *
 * The controls are map-controls.js's, the pointer and the keyboard cursor map-pointer.js's,
 * and what a state's map asks of the engine map-request.js's.
 */
import { bestCell, composite, MAP_FIELDS } from './map-grid.js';
import { siCells, mapSiCsv, siWhere, SI_MAP_FIELD } from './map-si.js';
import { paperOf, bestFor } from './units.js';
import { MapRunner } from './map-runner.js';
import { MapControls } from './map-controls.js';
import { MapPointer } from './map-pointer.js';
import { axes, gridOf, paperSpec, requestOf } from './map-request.js';
import { paramsOf } from './state.js';
import { fmt, watts, SweepStatus } from './readouts.js';
import { download, mapCsv } from './export.js';

const $ = (id) => document.getElementById(id);

/** A partial map is redrawn at most this often while its rows come in (ms). */
const PARTIAL_INTERVAL = 120;

/** The progress bar and text are updated at most this often (ms). */
const PROGRESS_INTERVAL = 100;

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
    this.section = $('map-section');
    this.visible = false;
    this.key = null; // what the map asked for last depends on
    this.shown = null; // the map to draw: coarse, partial or refined
    this.drawn = null; // { map, placed, best } of the last drawing
    this.dirtyFlag = true;
    this.drawnAt = -Infinity;
    this.requestedAt = 0;
    this.requests = 0; // requests started, each map's `request.id` (for scripts that time them)
    this.status = new SweepStatus({ progress: $('map-progress'), text: $('map-status'), boxes: [this.section] }, PROGRESS_INTERVAL);
    this.error = null;
    this.runner = new MapRunner({
      pool,
      ready,
      axesOf: (request, spec) => gridOf(this.wasm, request, spec),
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
    this.pointer = new MapPointer(this);
    this.controls = new MapControls(this);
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

  /** Null if the engine accepts the map of state `s`, else its reason. */
  check(s) {
    try {
      // A link's state in SI may not have its paper fields derived from its drive yet.
      const p = s.units === 'si' ? paperOf(s, this.wasm) : s;
      const params = paramsOf(p);
      axes(this.wasm, params, p.omega, paperSpec(this.wasm, s, params, p.omega));
      return null;
    } catch (e) {
      return this.engine.messageOf(e);
    }
  }

  /** The state's map settings in the controls. */
  sync() {
    this.controls.sync();
  }

  /** A map from the runner: the newest is the one to draw. */
  show(map) {
    this.error = null;
    $('map-error').hidden = true;
    this.shown = map;
    this.dirty = true;
    if (map.stage !== 'partial') document.dispatchEvent(new CustomEvent('vibromotor:map', { detail: map }));
  }
  /**
   * The state changed (an edit, a click, a link): the map is redrawn (its marks move), and
   * recomputed if what it depends on changed and it is on screen. `patient`: a drag's input.
   */
  refresh({ patient = false } = {}) {
    this.controls.describe();
    if (!this.visible) {
      this.dirty = true;
      return;
    }
    let request;
    try {
      request = requestOf(this.wasm, this.getState());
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
        request = requestOf(this.wasm, s);
        axes = gridOf(this.wasm, request, request.spec);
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
    this.pointer.reread(map);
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
