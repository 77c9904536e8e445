/**
 * MAP-200×200 (issue 11) on the real page: ω 0.1–3 linear × μ 0.2–10 logarithmic, the paper's
 * other values, the exact integrator, computed by the page's own worker pool and drawn by the
 * page. Measured from the request to the first coarse picture on the canvas and to the full
 * map on it, with the longest main-thread task meanwhile; and the same after an edit of a
 * parameter the map depends on (a), when the curves are computed too. Natively, the CLI's
 * `vibromotor map` on every core (rayon), wall time.
 *
 * What the page offers and this relies on: the Map panel's `#map-canvas`, its
 * `vibromotor:map-drawn` events (`detail.stage`, `detail.id`: the request's number), and
 * `window.vibromotor.map.recompute()` and `.requests` (requests started).
 */
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';

/** The grid, as the page's URL holds it. */
export const MAP_HASH = '#map-x=omega&map-x-min=0.1&map-x-max=3&map-x-points=200&map-x-log=0&map-y=mu&map-y-min=0.2&map-y-max=10&map-y-points=200&map-y-log=1&map-quantity=eta';
const CLI_ARGS = ['map', '--method', 'exact', '--x', 'omega', '--x-min', '0.1', '--x-max', '3', '--x-points', '200', '--y', 'mu', '--y-min', '0.2', '--y-max', '10', '--y-points', '200', '--y-log'];

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  return s.length ? s[s.length >> 1] : NaN;
}

/** Installed before any page script: long tasks, for the longest one during each map. */
function instrument() {
  window.__mapBench = { longtasks: [] };
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__mapBench.longtasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    window.__mapBench.longtasks = null;
  }
}

/**
 * One map on the open page: `how` starts it ('recompute' the map alone, 'edit' a change of a);
 * resolves to { coarse, full, longest } in ms once the refined map is drawn.
 */
function oneMap(page, how, k) {
  return page.evaluate(
    ({ how, k }) =>
      new Promise((resolve, reject) => {
        const v = window.vibromotor;
        const t0 = performance.now();
        const out = { coarse: NaN, full: NaN };
        const timer = setTimeout(() => reject(new Error('no full map within 60 s')), 60_000);
        let id = null; // the request this map is, once it has started
        const on = (e) => {
          const now = performance.now();
          if (id === null || e.detail.id !== id) return;
          // The first picture of the new map: its coarse map, or (on a slow frame) already the
          // refined one filling in over it.
          if (e.detail.stage !== 'empty' && Number.isNaN(out.coarse)) out.coarse = now - t0;
          if (e.detail.stage === 'refined') {
            out.full = now - t0;
            document.removeEventListener('vibromotor:map-drawn', on);
            clearTimeout(timer);
            const tasks = window.__mapBench.longtasks;
            out.longest = tasks === null ? NaN : tasks.filter((t) => t.start + t.duration >= t0).reduce((m, t) => Math.max(m, t.duration), 0);
            out.cells = v.map.drawn.map.nx * v.map.drawn.map.ny;
            resolve(out);
          }
        };
        document.addEventListener('vibromotor:map-drawn', on);
        const before = v.map.requests;
        if (how === 'edit') v.applyState({ ...v.state, a: 0.5 + 0.001 * k }, ['a']);
        else v.map.recompute();
        if (v.map.requests === before) reject(new Error('no map was asked for (is the panel on screen?)'));
        id = v.map.requests;
      }),
    { how, k },
  );
}

/** The page figures: `runs` maps of each kind after a first one at load. */
export async function measureMap(browser, url, { runs = 5 } = {}) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await context.addInitScript(instrument);
  const page = await context.newPage();
  try {
    await page.goto(url + MAP_HASH);
    await page.waitForFunction(() => document.body?.dataset.ready === '1', null, { timeout: 30_000 });
    if (!(await page.$('#map-canvas'))) return { note: 'no #map-canvas on the page' };
    // The map computes while on screen: bring it there, and let the first one (which the
    // workers' start and the curves share) finish.
    await page.locator('#map-canvas').scrollIntoViewIfNeeded();
    await page.waitForSelector('#map-section[data-sweep-state="done"]', { timeout: 60_000 });
    await page.waitForTimeout(500);
    const alone = [];
    const edited = [];
    for (let k = 0; k < runs; k++) {
      alone.push(await oneMap(page, 'recompute', k));
      await page.waitForTimeout(300);
      edited.push(await oneMap(page, 'edit', k + 1));
      await page.waitForTimeout(300);
    }
    const sum = (list) => ({
      coarse: median(list.map((r) => r.coarse)),
      full: median(list.map((r) => r.full)),
      fullMin: Math.min(...list.map((r) => r.full)),
      fullMax: Math.max(...list.map((r) => r.full)),
      longest: Math.max(...list.map((r) => r.longest)),
      cells: list[0].cells,
      runs: list.length,
      workers: 0,
    });
    const workers = await page.evaluate(() => window.vibromotor.pool.slots?.length ?? 0);
    return { alone: { ...sum(alone), workers }, edited: { ...sum(edited), workers } };
  } finally {
    await context.close();
  }
}

/** The native CLI's MAP-200×200, wall time (median of `runs`), if the CLI is built. */
export function measureNativeMap(cli, runs = 3) {
  if (!existsSync(cli)) return { note: `no ${cli} (cargo build --release --bin vibromotor)` };
  const times = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    execFileSync(cli, CLI_ARGS, { maxBuffer: 64 << 20 });
    times.push(performance.now() - t0);
  }
  return { median: median(times), min: Math.min(...times), runs };
}
