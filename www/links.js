/**
 * The state a link asks for, as the page follows it (main.js's restoreFromHash): each field
 * of the URL hash checked on its own, the whole run, and field by field when the whole is
 * refused; and the state a page being reloaded leaves in the session's storage for its reload.
 */
import { linkState, linkStateByParts, pageCheck } from './state.js';
import * as units from './units.js';

/** Where a page being left keeps its state for its own reload (`keepForReload`). */
const RELOAD_KEY = 'vibromotor:reload';

/** The state a reloaded page left in the session's storage, if this load is that reload. */
export function reloadedHash() {
  try {
    const saved = sessionStorage.getItem(RELOAD_KEY);
    sessionStorage.removeItem(RELOAD_KEY);
    return performance.getEntriesByType('navigation')[0]?.type === 'reload' ? saved : null;
  } catch {
    return null;
  }
}

/**
 * Keeps `hash` (the state, typing applied) for the page's reload: the reload's address is
 * fixed before the page hears of it (see main.js's pagehide handler).
 */
export function keepForReload(hash) {
  try {
    sessionStorage.setItem(RELOAD_KEY, hash);
  } catch {
    // No storage (a private window's quota, a file:// page): the address's state is kept.
  }
}

/**
 * Follows the link in `text` (a URL hash): `attempt(next, changed)` and `run(s)` are main.js's,
 * `checkMap(s)` the map panel's check; returns the fields the link had wrong (`link.bad`).
 */
export function followLink(text, { defaults, engine, wasm, checkMap, attempt, run }) {
  // A link in SI holds the drive: its values are checked, and the state run, as the
  // engine's conversion of the drive (units.js), which refuses an unphysical one.
  const engineCheck = (name, s) => {
    try {
      return engine.check(units.resolve(s, [name], wasm));
    } catch (e) {
      return engine.messageOf(e);
    }
  };
  const check = (name, s) => (name === 'map' ? checkMap(s) : pageCheck(name, s[name], s) ?? engineCheck(name, s));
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
  return link.bad;
}
