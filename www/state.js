/**
 * The page's state as one flat object of control values and flags, its translation into the
 * engine's `Params` / `Settings` objects, and its encoding in the URL hash.
 *
 * The state holds only values the engine has accepted (the last good ones); a rejected edit
 * never reaches it, which is what keeps bad input from taking effect.
 */
import { CONTROLS, FLAGS, MAIN_THREAD_STEPS, WINDOWS, inSystem } from './defs.js';
import { MAP_DEFAULTS, MAP_DEFAULTS_SI, MAP_KEYS, encodeMap, decodeMap, mapValuesOf, mapInSystem } from './map-grid.js';
import { METHODS, mainRun } from './runs.js';

/** The default state: the engine's parameters and settings, ω = 0.1, and the page's own. */
export function defaultState(engineParams, engineSettings, engineOmega) {
  const s = { ...FLAGS };
  for (const c of CONTROLS) {
    if (c.kind === 'param') s[c.name] = c.path.reduce((o, k) => o[k], engineParams);
    else if (c.kind === 'omega') s[c.name] = engineOmega;
    else if ('def' in c) s[c.name] = c.def; // the page's own values, and the SI drive's (defs.js)
  }
  // A manual dt starts from a value safely under the paper's chatter bound (about 0.013).
  s.dt = 0.005;
  s['max-periods'] = engineSettings.max_periods;
  return { ...s, ...MAP_DEFAULTS };
}

/** The engine's Params object for a state. */
export function paramsOf(s) {
  return {
    mu: s.mu,
    h1: s.h1,
    h2: s.h2,
    n1: s.n1,
    a: s.a,
    f2: s.f2,
    lambda: s.lambda,
    initial: initialOf(s),
  };
}

/** The initial conditions (eq. 14) of a state, as the engine's Params and Drive hold them. */
export const initialOf = (s) => ({ u1: s.u1, u2: s.u2, v1: s.v1, v2: s.v2 });

/**
 * The engine's Settings object for a state's `run` (its model and method; the main run's by
 * default). The main thread gets a smaller step budget than the workers, so a request that
 * would freeze the page is refused with the engine's message.
 */
export function settingsOf(s, { mainThread = true, run = mainRun(s) } = {}) {
  const out = {
    ...run,
    switch_rule: s.rule,
    // The exact method takes no time step: given one, it would only bracket the switches on
    // that grid, at a cost of up to a hundred times its own (and round-off's worth apart).
    dt: s.dtAuto || run.method === 'exact' ? null : s.dt,
    periods: null,
    max_periods: s['max-periods'],
  };
  if (mainThread) out.max_steps = MAIN_THREAD_STEPS;
  return out;
}

/**
 * Whether a control's value is the state's own in its unit system, and so linked: each system
 * links only its own fields (the other system's are derived from them, or wait unused), and
 * the target's load is F₂ shown again. A paper link is thus exactly what it was before SI.
 */
export const linked = (c, s) => c.kind !== 'mirror' && inSystem(c, s.units ?? 'paper');

/** The state as a URL hash, e.g. "#omega=0.1&mu=2&…&model=penalty" (with "&units=si…" in SI). */
export function encodeHash(s) {
  const q = new URLSearchParams();
  for (const c of CONTROLS) if (linked(c, s)) q.set(c.name, String(s[c.name]));
  if (s.units === 'si') {
    q.set('units', 'si');
    q.set('target-by', s.targetBy);
  }
  q.set('model', s.model);
  q.set('method', s.method);
  q.set('dt-auto', s.dtAuto ? '1' : '0');
  q.set('same-h', s.sameH ? '1' : '0');
  q.set('periods-auto', s.periodsAuto ? '1' : '0');
  q.set('window', String(s.window));
  q.set('log', s.log ? '1' : '0');
  q.set('rule', s.rule);
  encodeMap(s, q);
  return '#' + q.toString();
}

/**
 * The longest hash read (characters): the page's own links are under 400, so a longer one is no
 * link of this page, and reading it whole (a pasted megabyte) would only cost time.
 */
export const MAX_HASH_LENGTH = 4000;

/** Link keys besides the controls' names. */
const FLAG_FIELDS = ['model', 'method', 'rule', 'dt-auto', 'same-h', 'log', 'window', 'periods-auto', 'units', 'target-by'];

/**
 * Reads a hash into { values, texts, bad }: `values` holds each well-formed field, `bad` lists
 * the fields that are not (name, raw text, reason). Unknown keys are reported too, so a
 * mistyped link does not fail silently, and so is a key given twice (which one was meant is
 * unknown, so neither is used). Range checks are the engine's, done by the caller.
 */
export function decodeHash(hash) {
  const values = {};
  const texts = {}; // each value's text in the link, for messages
  const bad = [];
  const text = String(hash ?? '');
  if (text.length > MAX_HASH_LENGTH) {
    bad.push({ name: 'link', raw: `${text.length.toLocaleString('en')} characters`, reason: `longer than any link of this page (${MAX_HASH_LENGTH.toLocaleString('en')}); ignored` });
    return { values, texts, bad };
  }
  const q = new URLSearchParams(text.replace(/^#/, ''));
  const known = new Set([...CONTROLS.map((c) => c.name), ...FLAG_FIELDS, ...MAP_KEYS]);
  const twice = new Set();
  for (const key of new Set(q.keys())) {
    const all = q.getAll(key);
    if (!known.has(key)) bad.push({ name: key, raw: all.join(', '), reason: 'unknown field, ignored' });
    else if (all.length > 1) {
      twice.add(key);
      bad.push({ name: key, raw: all.join(', '), reason: `given ${all.length} times; none is used` });
    }
  }
  const has = (key) => q.has(key) && !twice.has(key);
  const choice = (key, field, allowed) => {
    if (!has(key)) return;
    const raw = q.get(key);
    if (allowed.includes(raw)) values[field] = raw;
    else bad.push({ name: key, raw, reason: `expected one of ${allowed.join(', ')}` });
  };
  const bool = (key, field) => {
    if (!has(key)) return;
    const raw = q.get(key);
    if (raw === '1' || raw === '0') values[field] = raw === '1';
    else bad.push({ name: key, raw, reason: 'expected 1 or 0' });
  };
  for (const c of CONTROLS) {
    if (!has(c.name)) continue;
    const raw = q.get(c.name);
    const x = parseNumber(raw);
    if (x === null) bad.push({ name: c.name, raw, reason: 'not a number' });
    else values[c.name] = x;
    texts[c.name] = raw;
  }
  choice('model', 'model', ['penalty', 'clutch', 'both']);
  choice('method', 'method', METHODS);
  choice('rule', 'rule', ['located', 'stepstart']);
  choice('units', 'units', ['paper', 'si']);
  choice('target-by', 'targetBy', ['power', 'eta']);
  bool('dt-auto', 'dtAuto');
  bool('same-h', 'sameH');
  bool('log', 'log');
  bool('periods-auto', 'periodsAuto');
  // A link from before the automatic length names its N: that N is then the user's choice.
  if (has('periods') && !q.has('periods-auto')) values.periodsAuto = false;
  // Only the windows the page offers: any other (window=1e-9 would ask for a history sampled
  // a billion times over) is reported, not applied.
  if (has('window')) {
    const raw = q.get('window');
    const k = parseNumber(raw);
    if (WINDOWS.includes(raw)) values.window = raw;
    else if (k !== null && WINDOWS.includes(String(k))) values.window = String(k);
    else bad.push({ name: 'window', raw, reason: `expected ${WINDOWS.join(', ')} (periods shown)` });
  }
  decodeMap(q, has, values, bad, parseNumber);
  return { values, texts, bad };
}

/** How long a refused link's values may take to be tried one at a time (ms). */
const PARTS_TIME = 1500;

/** The page's flags that a link may hold, besides the controls' values. */
const FLAG_KEYS = ['model', 'method', 'rule', 'dtAuto', 'sameH', 'log', 'window', 'periodsAuto', 'units', 'targetBy'];

/**
 * The state with a map of its own unit system: a link in SI starts from an SI map (the
 * defaults' is the paper's), and a state that falls back to the defaults' system takes theirs.
 */
const withSystemMap = (s) => (mapInSystem(s) ? s : { ...s, ...(s.units === 'si' ? MAP_DEFAULTS_SI : MAP_DEFAULTS) });

/** Two frictions that differ cannot be "the same friction". */
const sameness = (s) => (s.h1 === s.h2 ? s : { ...s, sameH: false });

/**
 * The state a link asks for: `defaults` with the link's flags and each of its values that
 * `check(name, candidate)` (null or a reason) accepts on its own. Returns { next, values,
 * texts, bad }, `bad` listing what was refused and why.
 */
export function linkState(hash, defaults, check) {
  const { values, texts, bad } = decodeHash(hash);
  let next = { ...defaults };
  for (const k of FLAG_KEYS) if (k in values) next[k] = values[k];
  next = withSystemMap(next);
  // One overlay at a time (runs.js): a link asking for both keeps the models'.
  if (next.model === 'both' && next.method === 'both') {
    next.method = defaults.method;
    bad.push({ name: 'method', raw: 'both', reason: 'one overlay at a time: the link also overlays the two models, which is kept' });
  }
  for (const c of CONTROLS) {
    if (!(c.name in values)) continue;
    const cand = { ...next, [c.name]: values[c.name] };
    const err = check(c.name, cand);
    if (err) bad.push({ name: c.name, raw: texts[c.name], reason: err });
    else next = cand;
  }
  // The map's settings are one grid, checked as a whole (`check('map', …)`) against the
  // parameters the link leaves: a grid refused leaves the map's defaults.
  const map = mapValuesOf(values);
  if (Object.keys(map).length > 0) {
    const cand = { ...next, ...map };
    const err = check('map', cand);
    if (err) bad.push({ name: 'map', raw: Object.entries(map).map(([k, v]) => `${k}=${v}`).join('&'), reason: `${err}; the map keeps its defaults` });
    else next = cand;
  }
  return { next: sameness(next), values, texts, bad };
}

/**
 * For a link whose values pass one by one but are refused together (mostly by the step
 * budget): its values added to `defaults` one at a time, each kept if `runs(state)` (null or a
 * reason) accepts the whole, so that one costly value does not throw the rest away. The
 * refused ones are added to `bad`; returns the state kept.
 */
export function linkStateByParts({ next, values, texts, bad }, defaults, runs) {
  const start = performance.now();
  let kept = { ...defaults };
  for (const k of FLAG_KEYS) kept[k] = next[k];
  if (runs(kept)) kept = { ...defaults };
  // The map's settings run nothing here (they were checked with the link's parameters).
  for (const k of MAP_KEYS) kept[k] = next[k];
  kept = withSystemMap(kept);
  for (const c of CONTROLS) {
    if (!(c.name in values) || next[c.name] === kept[c.name]) continue;
    const cand = sameness({ ...kept, [c.name]: next[c.name] });
    const err = runs(cand);
    if (err) bad.push({ name: c.name, raw: texts[c.name], reason: err });
    else kept = cand;
    if (performance.now() - start > PARTS_TIME) {
      // A link of many costly values would hold the page for seconds: the rest is reported.
      for (const rest of CONTROLS.slice(CONTROLS.indexOf(c) + 1)) {
        if (rest.name in values && next[rest.name] !== kept[rest.name]) {
          bad.push({ name: rest.name, raw: texts[rest.name], reason: 'not tried: the link\'s other values took too long to check' });
        }
      }
      break;
    }
  }
  // h₁ and h₂ are added one after the other, so "same friction" is decided at the end.
  return { ...kept, sameH: next.sameH && kept.h1 === kept.h2 };
}

/** A number typed by a person, or null: blank text is not zero, and "1e-3" is allowed. */
export function parseNumber(text) {
  const t = String(text).trim().replace(/\u2212/g, '-');
  if (t === '') return null;
  const x = Number(t);
  return Number.isFinite(x) ? x : null;
}

/** Page-side checks of the values only the page uses (whole numbers, an ordered range). */
export function pageCheck(name, v, s) {
  const whole = (lo, hi) => (Number.isInteger(v) && v >= lo && v <= hi ? null : `must be a whole number from ${lo} to ${hi}, got ${v}`);
  switch (name) {
    case 'periods':
      return whole(1, 10000);
    case 'max-periods':
      return whole(1, 1000000);
    case 'omega-points':
      return whole(2, 2000);
    case 'omega-min':
      return v > 0 ? (v < s['omega-max'] ? null : `must be below ω_max = ${s['omega-max']}, got ${v}`) : `must be > 0, got ${v}`;
    case 'omega-max':
      return v > s['omega-min'] ? null : `must be above ω_min = ${s['omega-min']}, got ${v}`;
    case 'freq-min':
      return v > 0 ? (v < s['freq-max'] ? null : `must be below f_max = ${s['freq-max']} Hz, got ${v} Hz`) : `must be > 0 Hz, got ${v} Hz`;
    case 'freq-max':
      return v > s['freq-min'] ? null : `must be above f_min = ${s['freq-min']} Hz, got ${v} Hz`;
    case 'target-speed':
      return v >= 0 ? null : `must be ≥ 0 m/s (0: no target), got ${v} m/s`;
    default:
      return null;
  }
}
