/**
 * Measurements on the real page (index.html) for the benchmark: cold load to the first
 * drawn chart, slider input → time-history redraw latency, and the longest main-thread task
 * while sweeps run. Each returns `undefined` with a note when the page lacks what it needs, so
 * the table says "n/a" instead of a made-up figure.
 *
 * What the page offers and this relies on: `document.body.dataset.ready = "1"` once the first
 * chart is drawn; a range input for μ (#slider-mu, else #param-mu, else the first range input);
 * and, where it makes them, performance measures whose name mentions the history redraw.
 */

/** Installed before any page script: records when the page says it is ready, and long tasks. */
function instrument() {
  window.__bench = { readyAt: NaN, longtasks: [] };
  new MutationObserver(() => {
    if (Number.isNaN(window.__bench.readyAt) && document.body?.dataset.ready === '1') {
      window.__bench.readyAt = performance.now();
    }
    // The document itself: an init script runs before <html> exists, and body comes later.
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-ready'] });
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__bench.longtasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    window.__bench.longtasks = null;
  }
}

function quantile(values, q) {
  const s = [...values].sort((x, y) => x - y);
  if (s.length === 0) return NaN;
  const i = Math.min(s.length - 1, Math.max(0, Math.round(q * (s.length - 1))));
  return s[i];
}

/** Opens the page in a fresh context (cold HTTP cache) and waits for the first drawn chart. */
async function openCold(browser, url) {
  const context = await browser.newContext();
  await context.addInitScript(instrument);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const response = await page.goto(url);
  if (!response || !response.ok()) {
    await context.close();
    return { note: `${url} answered ${response ? response.status() : 'nothing'}` };
  }
  try {
    await page.waitForFunction(() => !Number.isNaN(window.__bench.readyAt), null, { timeout: 20_000, polling: 50 });
  } catch {
    await context.close();
    return { note: `body.dataset.ready never became "1"${errors.length ? `; page error: ${errors[0]}` : ''}` };
  }
  return { context, page, readyAt: await page.evaluate(() => window.__bench.readyAt) };
}

/**
 * Sends `inputs` programmatic input events to the μ slider, one every `gap` ms (a drag), and
 * measures each one's redraw: from the event to the end of the page's work for it on the main
 * thread: the input handler, then the next animation frame's callbacks and its style, layout
 * and paint (up to a message posted from a frame callback registered after the page's). The
 * wait for the frame itself (vsync) is left out. The page's own performance measures of the
 * history redraw are collected too, and both figures are reported.
 */
async function dragSlider(page, inputs, gap) {
  return page.evaluate(
    async ({ inputs, gap }) => {
      const el =
        document.querySelector('#slider-mu') ||
        document.querySelector('#param-mu') ||
        document.querySelector('input[type=range]');
      if (!el) return { note: 'no μ slider (#slider-mu, #param-mu) on the page' };
      const control = el.id ? `#${el.id}` : 'input[type=range]';
      const min = Number(el.min || 0.5);
      const max = Number(el.max || 4);
      const start = Number(el.value);
      const measuresBefore = new Set(performance.getEntriesByType('measure'));
      const sweepStart = performance.now();
      const latencies = [];
      const syncs = [];
      const frames = [];
      const paints = [];
      for (let i = 0; i < inputs; i++) {
        // A back-and-forth drag of ±20 % of the range around the starting value.
        const phase = Math.sin((2 * Math.PI * i) / 30);
        el.value = String(Math.min(max, Math.max(min, start + 0.2 * (max - min) * phase)));
        const t0 = performance.now();
        el.dispatchEvent(new Event('input', { bubbles: true }));
        const sync = performance.now() - t0;
        const [framework, rendered] = await new Promise((resolve) =>
          requestAnimationFrame((frameStart) => {
            // Registered after the input, so it runs after the page's callbacks for this frame;
            // a message posted from here runs once the frame's style, layout and paint are done.
            const from = Math.max(frameStart, t0 + sync);
            const callbacks = performance.now() - from;
            const channel = new MessageChannel();
            channel.port1.onmessage = () => resolve([Math.max(0, callbacks), Math.max(0, performance.now() - from)]);
            channel.port2.postMessage(null);
          }),
        );
        latencies.push(sync + rendered);
        syncs.push(sync);
        frames.push(framework);
        paints.push(rendered - framework);
        await new Promise((r) => setTimeout(r, gap));
      }
      el.value = String(start);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      const sweepEnd = performance.now();
      const measures = performance
        .getEntriesByType('measure')
        .filter((m) => !measuresBefore.has(m) && /history|redraw/i.test(m.name));
      return { control, latencies, syncs, frames, paints, measures: measures.map((m) => ({ name: m.name, duration: m.duration })), sweepStart, sweepEnd };
    },
    { inputs, gap },
  );
}

/** All the page figures; see the module comment. */
export async function measurePage(browser, url, { loads = 5, inputs = 60, gap = 40 } = {}) {
  const out = {};
  const times = [];
  for (let i = 0; i < loads; i++) {
    const opened = await openCold(browser, url);
    if (opened.note) {
      out.loadNote = out.redrawNote = out.longtaskNote = opened.note;
      return out;
    }
    times.push(opened.readyAt);
    if (i < loads - 1) await opened.context.close();
    else out.last = opened;
  }
  out.load = { median: quantile(times, 0.5), max: Math.max(...times), count: times.length, times };

  const { context, page } = out.last;
  delete out.last;
  // Let the first sweep finish before dragging, so that the drag measures its own sweeps.
  await page.waitForTimeout(1500);
  const drag = await dragSlider(page, inputs, gap);
  await page.waitForTimeout(1500);
  if (drag.note) {
    out.redrawNote = out.longtaskNote = drag.note;
  } else {
    const byName = new Map();
    for (const m of drag.measures) byName.set(m.name, [...(byName.get(m.name) ?? []), m.duration]);
    const [name, durations] = [...byName].sort((a, b) => b[1].length - a[1].length)[0] ?? [];
    const stats = (values) => ({ median: quantile(values, 0.5), p90: quantile(values, 0.9), count: values.length, control: drag.control });
    // The benchmark's own figure, always: the input handler, then the next frame's callbacks
    // and its style, layout and paint (which, in headless Chromium without a GPU, includes
    // rasterising every changed canvas on the main thread).
    out.redrawFrame = {
      ...stats(drag.latencies),
      method: 'input handler, frame callbacks, style/layout/paint',
      handler: quantile(drag.syncs, 0.5),
      frame: quantile(drag.frames, 0.5),
      paint: quantile(drag.paints, 0.5),
    };
    // The issue's wording, "slider input → time histories redrawn (performance marks)": the
    // page's own measure, where it makes one.
    out.redraw = name ? { ...stats(durations), method: `page measure "${name}"` } : out.redrawFrame;
    const longtasks = await page.evaluate(() => window.__bench.longtasks);
    if (longtasks === null) {
      out.longtaskNote = 'no longtask observer in this browser';
    } else {
      // Long tasks from the moment the drag began (every input asks for new curves) to the end.
      const during = longtasks.filter((t) => t.start + t.duration >= drag.sweepStart);
      out.longtask = {
        longest: during.reduce((m, t) => Math.max(m, t.duration), 0),
        count: during.length,
        sweeps: inputs + 1,
        all: longtasks,
      };
    }
  }
  await context.close();
  return out;
}
