/**
 * Wiring of the page's smaller parts: canvas sizing, the animation buttons and keys, the
 * exports, the share link and the URL hash. Each takes what it needs as arguments, so
 * main.js stays about the flow of an edit.
 */
import { download, historyCsv, sweepCsv, sweepSiCsv } from './export.js';
import { encodeHash } from './state.js';
import { comparisonOf, historyRuns, namesOf } from './runs.js';

const $ = (id) => document.getElementById(id);

/**
 * Sizes a canvas's pixel buffer to its CSS box times the device pixel ratio, over `zoom`: the
 * charts size their texts in CSS pixels of that ratio, so a buffer `zoom` times coarser shows
 * them `zoom` times larger (the presentation mode's labels for the back of a room). A canvas
 * that is not laid out (hidden) keeps its buffer. Returns whether the size changed.
 */
export function fit(canvas, zoom = 1) {
  if (canvas.clientWidth === 0 || canvas.clientHeight === 0) return false;
  const dpr = (window.devicePixelRatio || 1) / zoom;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
    return true;
  }
  return false;
}

/**
 * Calls `onChange` whenever the device pixel ratio changes (a window dragged to another
 * screen, a browser zoom): no element's size changes then, so no ResizeObserver would tell.
 */
export function watchPixelRatio(onChange) {
  const listen = () => {
    const query = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    query.addEventListener(
      'change',
      () => {
        onChange();
        listen();
      },
      { once: true },
    );
  };
  listen();
}

/**
 * Play / pause, step and reset buttons, the speed select, and keys on the focused schematic.
 * Returns { sync() }, which puts the play button right after the playback stopped by itself.
 */
export function wireAnimation(schematic) {
  const showPlaying = () => {
    $('anim-play').textContent = schematic.playing ? '❚❚ Pause' : '▶ Play';
    $('anim-play').setAttribute('aria-pressed', String(schematic.playing));
  };
  const animate = {
    play: () => (schematic.play(), showPlaying()),
    step: () => (schematic.step(), showPlaying()),
    reset: () => schematic.reset(),
  };
  $('anim-play').addEventListener('click', animate.play);
  $('anim-step').addEventListener('click', animate.step);
  $('anim-reset').addEventListener('click', animate.reset);
  $('schematic').addEventListener('keydown', (ev) => {
    const action = { ' ': animate.play, ArrowRight: animate.step, Home: animate.reset }[ev.key];
    if (action) {
      ev.preventDefault();
      action();
    }
  });
  $('anim-speed').addEventListener('change', (e) => (schematic.speed = Number(e.target.value)));
  // A playback that ends by itself (reduced motion does not loop) says so on its button.
  return { sync: () => $('anim-play').getAttribute('aria-pressed') !== String(schematic.playing) && showPlaying() };
}

/** The CSV buttons of the history and of the curves; `sim` is the engine adapter. */
export function wireExports({ sim, conv, getState, getCurves, getSummary }) {
  const stamp = () => `state ${encodeHash(getState())}`;
  $('export-history-csv').addEventListener('click', () => {
    const state = getState();
    const names = namesOf(historyRuns(state));
    // The overlay's columns are named after what differs: the model, or the method.
    const suffix = comparisonOf(state) === 'method' ? (state.method === 'exact' ? 'newmark' : 'exact') : 'clutch';
    const { samples, stride, dt } = getSummary();
    const sampling = state.method === 'exact' ? 'evenly spaced evaluations of the exact motion (no time step)' : `one every ${stride} time step(s) of dt = ${dt}`;
    const text = historyCsv(sim.historySeries(), sim.overlaySeries(), {
      overlayName: suffix,
      header: [
        `vibromotor time history, run: ${names[0]}${names[1] ? `; columns suffixed _${suffix}: ${names[1]}` : ''}`,
        stamp(),
        `${samples} samples, ${sampling} (as drawn; the drawing's width sets the sampling)`,
        'v1 = du1/dt, v2 = du2/dt, engaged = 1 while the coupling acts',
      ],
    });
    download('vibromotor-history.csv', new Blob([text], { type: 'text/csv' }));
  });
  $('export-sweep-csv').addEventListener('click', () => {
    const curves = getCurves();
    if (!curves) return; // the button is disabled then
    // The curves' own state and model names: a newer sweep may still be running.
    const { hash, names, runs } = curves.label;
    const si = getState().units === 'si';
    const grid = `${curves.omegas.length} points of ${si ? 'f' : 'omega'}, ${curves.stage} grid${curves.stage === 'coarse' ? ' (the refined curves were still being computed)' : ''}`;
    const what = names.filter(Boolean).join('; drawn on top: ');
    const header = [`vibromotor characteristics against ${si ? 'f (Hz), SI' : 'omega'}`, `state ${hash}`, grid, `runs: ${what}`];
    // A real drive's curves in SI, for the m1 they were computed for (units.js' curvesSi).
    const m1 = curves.label.m1 ?? getState().m1;
    const text = si ? sweepSiCsv(curves, runs, m1, conv, { header: [...header, `a drive of m1 = ${m1} kg`] }) : sweepCsv(curves, runs, { header });
    download('vibromotor-curves.csv', new Blob([text], { type: 'text/csv' }));
  });
}

/** The "Copy link" button: the URL hash holds the whole state. */
export function wireShare(getState) {
  $('share-link').addEventListener('click', async () => {
    history.replaceState(null, '', encodeHash(getState()));
    try {
      await navigator.clipboard.writeText(location.href);
      $('share-link').textContent = 'Link copied';
    } catch {
      $('share-link').textContent = 'Link is in the address bar';
    }
    setTimeout(() => ($('share-link').textContent = 'Copy link'), 2000);
  });
}

/**
 * Keeps the URL hash on the state. Only a slider's stream of input (a drag) is throttled, to a
 * rewrite every `interval` ms: each rewrite is a same-document navigation of about a
 * millisecond, which the drag would otherwise pay on every input. Each edit of a field, a
 * select or a button is written at once, and so is the end of a drag (`flush`), so that a
 * reload or a copied address has the last state. A rewrite still waiting when the page is
 * left is done at once too, for the history entry that Back returns to.
 */
export class HashWriter {
  /** @param {() => string} encode  the hash of the state in effect */
  constructor(encode, interval) {
    this.encode = encode;
    this.interval = interval;
    this.at = -Infinity;
    this.timer = null;
    window.addEventListener('pagehide', () => this.flush());
  }

  /** The state changed: the hash is rewritten now, or within `interval` ms if `throttled`. */
  write({ throttled }) {
    const wait = throttled ? this.interval - (performance.now() - this.at) : 0;
    if (wait <= 0) this.now();
    else this.timer ??= setTimeout(() => this.now(), wait);
  }

  /** A rewrite still waiting is done now. */
  flush() {
    if (this.timer !== null) this.now();
  }

  now() {
    clearTimeout(this.timer);
    this.timer = null;
    this.at = performance.now();
    history.replaceState(null, '', this.encode());
  }
}
