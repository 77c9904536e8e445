/**
 * The read-outs of the characteristics at the current ω, the warnings in plain words with
 * one-click fixes, and the curves' progress. Each read-out's `data-value` holds the
 * full-precision number (String(x)) for scripts and tests; its text is rounded for people.
 */
import { el } from './controls.js';
import { MAIN_THREAD_STEPS } from './defs.js';
import { ERROR_FIELDS, curveRuns, historyRuns, namesOf, relativeErrors } from './runs.js';

/** A number's text with typographic minus signs (the exponent's too: "−1.2e−10"). */
const minus = (text) => text.replaceAll('-', '−');

/** Four significant digits, exponent form for very small or large magnitudes. */
export function fmt(x) {
  if (typeof x !== 'number') return String(x);
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'undefined (NaN)' : x > 0 ? '∞' : '−∞';
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return minus(x.toExponential(3));
  return minus(x.toPrecision(4));
}

/** A number to four significant digits without trailing zeros, as a control shows it. */
const short = (x) => minus(String(Number(x.toPrecision(4))));

function put(id, value, text = fmt(value)) {
  const node = document.getElementById(id);
  node.dataset.value = String(value);
  node.textContent = text;
}

/** A relative error's text: two significant digits, as an exponent. */
const errText = (e) => (Number.isFinite(e) ? minus(e.toExponential(1)) : fmt(e));

/**
 * Fills the read-outs from `result` = { summary, chars, overlayChars, exact, exactError }. The
 * main run's method decides what the time step read-outs say: the exact method has none.
 */
export function showReadouts(result, state) {
  const c = result.chars;
  const stepped = state.method !== 'exact';
  put('out-mean-v2', c.mean_v2);
  put('out-a-n', c.a_n);
  put('out-a-v', c.a_v);
  put('out-eta', c.eta);
  put('out-periods', c.periods, `${c.periods}${c.converged ? '' : ' (not steady)'}`);
  put('out-steps', c.steps, `${c.steps.toLocaleString('en')} ${stepped ? 'steps' : 'evaluations'}`);
  put('out-energy-residual', c.energy_residual, minus(c.energy_residual.toExponential(1)));
  put('out-dt', c.dt, stepped ? fmt(c.dt) : 'dt-free');
  put('out-chatter-bound', c.chatter_bound, stepped ? fmt(c.chatter_bound) : 'none (exact method)');
  showError(result, stepped);
  const o = result.overlayChars;
  const line = document.getElementById('out-overlay');
  line.hidden = !o;
  if (o) {
    const [, name] = namesOf(historyRuns(state));
    line.textContent = `In orange, at the same ω — ${name}: mean du₂/dt = ${fmt(o.mean_v2)}, A_n = ${fmt(o.a_n)}, A_v = ${fmt(o.a_v)}, η = ${fmt(o.eta)}, ${o.periods} periods to steady state.`;
  }
}

/**
 * The SI read-outs of a real drive (issue 12) from the engine's `performance` at the current
 * state: mean speed (m/s), useful and input power (W), each `data-value` in SI base units at
 * full precision; η is the paper's read-out (#out-eta), the same number in both systems.
 */
export function showPerformance(p) {
  put('out-speed', p.speed_m_s, `${fmt(p.speed_m_s)} m/s`);
  put('out-power', p.power_w, watts(p.power_w));
  put('out-input-power', p.input_power_w, watts(p.input_power_w));
}

/**
 * A power's text with an SI prefix (µW to kW), four significant digits: a drive's powers span
 * microwatts (a capsule) to watts, and "7.645 mW" reads at a glance where "0.007645 W" does
 * not (and fits the presentation mode's narrow read-outs). `data-value` stays in W.
 */
export function watts(x) {
  const a = Math.abs(x);
  if (!Number.isFinite(x) || a === 0) return `${fmt(x)} W`;
  const [scale, prefix] = a >= 1e3 ? [1e3, 'k'] : a >= 1 ? [1, ''] : a >= 1e-3 ? [1e-3, 'm'] : a >= 1e-6 ? [1e-6, 'µ'] : [1, ''];
  return `${fmt(x / scale)} ${prefix}W`;
}

/**
 * Newmark's relative error against the exact method at the current state (#box-newmark-error),
 * shown while Newmark's method gives the read-outs: the worst of v̄₂, A_v and η, and each.
 */
function showError(result, stepped) {
  const box = document.getElementById('box-newmark-error');
  box.hidden = !stepped;
  if (!stepped) return;
  const note = document.getElementById('out-err-note');
  if (!result.exact) {
    put('out-newmark-error', NaN, 'unavailable');
    for (const [f] of ERROR_FIELDS) put(`out-err-${f.replace('_', '-')}`, NaN, '–');
    note.textContent = ` (the exact method: ${result.exactError})`;
    return;
  }
  const e = relativeErrors(result.chars, result.exact);
  put('out-newmark-error', e.worst, errText(e.worst));
  for (const [f] of ERROR_FIELDS) put(`out-err-${f.replace('_', '-')}`, e[f], errText(e[f]));
  note.textContent = '';
}

/**
 * What the curves are computed with, in their heading (#curves-method): the exact method, or
 * with the integrator's "both" Newmark's under it. `data-methods` names them for scripts.
 */
export function showMethod(node, state) {
  const runs = curveRuns(state).filter(Boolean);
  const methods = [...new Set(runs.map((r) => r.method))];
  node.dataset.methods = methods.join(' ');
  node.textContent =
    methods.length > 1
      ? 'computed with Newmark’s method (the paper’s) and, drawn on top, the exact integrator'
      : 'computed with the exact, dt-free integrator';
}

/** The largest η at the current ω and on the curves (NaN, where A_v = 0, is passed over). */
function largestEta(c, curves) {
  let most = Number.isFinite(c.eta) ? c.eta : -Infinity;
  for (const r of [curves?.primary, curves?.overlay]) if (r) for (const eta of r.eta) if (eta > most) most = eta;
  return most;
}

/** Counts the ω points of a sweep result that did not reach the steady state. */
function unsteady(r) {
  let k = 0;
  if (r) for (const c of r.converged) if (c < 0.5) k++;
  return k;
}

/**
 * Rebuilds the warnings region. Each warning says what is wrong, why it matters, and offers
 * the fix as a button (`fix-dt-auto`, `fix-more-periods`, `fix-f2-load`).
 */
export function showWarnings(container, { result, state, curves, sweepError, refusal, poolNotice, problems = [], notes = [], fixes }) {
  const items = [];
  const c = result.chars;
  const button = (id, text, action) => el('button', { type: 'button', id, class: 'fix', text, onclick: action });
  if (c.dt_exceeds_chatter_bound) {
    items.push([
      `The time step dt = ${fmt(c.dt)} is larger than the chatter bound 2/(λ(1 + 1/μ) + h₁ + h₂/μ) = ${fmt(c.chatter_bound)}. ` +
        'With such a step the coupling switches on and off every step instead of holding the masses together, so the results are not trustworthy.',
      button('fix-dt-auto', 'Use the automatic time step', fixes.dtAuto),
    ]);
  }
  const notSteady = [c, result.overlayChars].filter((x) => x && !x.converged);
  const sweepMisses = curves ? unsteady(curves.primary) + unsteady(curves.overlay) : 0;
  if (notSteady.length || sweepMisses) {
    const parts = [];
    // Fewer periods than allowed were computed: the step budget, not the period cap, stopped
    // the run, and allowing more periods would change nothing.
    const computed = notSteady.length ? Math.max(...notSteady.map((x) => x.periods)) : 0;
    const byBudget = notSteady.length > 0 && computed < state['max-periods'];
    if (byBudget) {
      // The exact method's budget counts evaluations of the exact motion, not time steps.
      const spent = state.method === 'exact' ? `${MAIN_THREAD_STEPS.toLocaleString('en')} evaluations of the exact motion: ${computed} periods` : `${MAIN_THREAD_STEPS.toLocaleString('en')} steps: ${computed} periods at this time step`;
      parts.push(
        `At ω = ${fmt(state.omega)} the motion did not settle into a steady period within the page's step budget ` +
          `(${spent}), so the values shown are those of the last period computed. ` +
          'Light damping (small h₁, h₂) makes the motion settle slowly; without any it never does.',
      );
    } else if (notSteady.length) {
      parts.push(
        `At ω = ${fmt(state.omega)} the motion did not settle into a steady period in the ${computed} periods computed ` +
          `(at most ${state['max-periods']} are allowed), so the values shown are those of the last period computed.`,
      );
    }
    if (sweepMisses) parts.push(`${sweepMisses} point(s) of the curves did not reach the steady state either.`);
    const more = byBudget && !sweepMisses ? null : button('fix-more-periods', `Allow more periods (${Math.min(1000000, state['max-periods'] * 4)})`, fixes.morePeriods);
    items.push([parts.join(' '), more]);
  }
  // η above 1 looks like a broken engine; it is eq. (12) where f₂ does work on mass 2, and the
  // page says so. The text holds no number, so a drag does not make the live region repeat it.
  if (largestEta(c, sweepError ? null : curves) > 1) {
    items.push([
      'η exceeds 1 here. There A_n > 0: f₂ and the drift of mass 2 have the same sign, so A_n is work put in by f₂, not work delivered to a load, ' +
        'and η is not an efficiency. Work delivered against a load shows as A_n < 0 (f₂ opposing the drift), where η is negative, as eq. (12) is written.',
      state.f2 > 0 ? button('fix-f2-load', `Make f₂ a load (f₂ = ${short(-state.f2)})`, fixes.f2Load) : null,
      'ℹ',
    ]);
  }
  if (sweepError) items.push([`The curves could not be computed: ${sweepError}`]);
  if (refusal) items.push([refusal]);
  if (poolNotice) items.push([poolNotice]);
  for (const problem of problems) items.push([problem]);
  for (const note of notes) items.push([note, null, 'ℹ']);
  // The region is aria-live: rebuilding it with the same words on every slider step would
  // make a screen reader repeat them, so it changes only when the words (buttons' too) do.
  const key = items.map(([text, fix]) => `${text} ${fix?.textContent ?? ''}`).join('\n');
  if (container.dataset.key === key) return;
  container.dataset.key = key;
  container.replaceChildren(
    ...items.map(([text, fix, icon = '⚠']) => el('div', { class: 'warning' }, el('span', { class: 'icon', 'aria-hidden': 'true', text: icon }), el('p', { text }), fix ?? null)),
  );
  container.hidden = items.length === 0;
}

/** Entries of a link's notice listed one by one; the rest are counted. */
const NOTICE_ITEMS = 12;

/** A link's text as quoted in its notice: a long one is cut, it is only there to be recognised. */
const quoted = (raw) => (raw.length > 60 ? `${raw.slice(0, 57)}…` : raw);

/** Lists the values of a link that could not be used (`bad`: name, raw, reason), or hides. */
export function showLinkNotice(notice, bad, labelOf) {
  notice.hidden = bad.length === 0;
  if (!bad.length) return;
  const items = bad.slice(0, NOTICE_ITEMS).map((b) => el('li', { text: `${quoted(labelOf(b.name))} = “${quoted(b.raw)}”: ${b.reason}` }));
  if (bad.length > NOTICE_ITEMS) items.push(el('li', { text: `and ${bad.length - NOTICE_ITEMS} more` }));
  notice.replaceChildren(
    el('strong', { text: 'Some values in the link could not be used; the defaults stand in for them: ' }),
    el('ul', {}, ...items),
    el('button', { type: 'button', id: 'url-notice-close', text: 'Dismiss', onclick: () => (notice.hidden = true) }),
  );
}

/**
 * The curves' progress bar and text, and their state ('running', 'done', 'error') as the
 * `data-sweep-state` of their boxes. Progress within a running sweep is shown at most every
 * `interval` ms: any change to the page makes the browser re-composite every canvas, and the
 * workers report far more often than the eye needs. A change of state shows at once.
 */
export class SweepStatus {
  constructor({ progress, text, boxes }, interval) {
    Object.assign(this, { progress, text, boxes, interval });
    this.pending = null; // the latest state reported, not shown yet
    this.shown = { s: null, at: -Infinity };
  }

  /** Reports a state; the latest one wins. */
  set(s, text, fraction) {
    this.pending = { s, text, fraction };
  }

  /** Shows the state reported, unless it is progress come too soon (it then stays pending). */
  show() {
    if (!this.pending) return;
    const { s, text, fraction } = this.pending;
    const now = performance.now();
    if (s === this.shown.s && s === 'running' && now - this.shown.at < this.interval) return;
    this.shown = { s, at: now };
    this.pending = null;
    for (const box of this.boxes) box.dataset.sweepState = s;
    this.progress.value = fraction;
    this.progress.hidden = s !== 'running';
    this.text.textContent = text;
  }
}
