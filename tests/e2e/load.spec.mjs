// The release page loads in a real browser: the wasm (after wasm-opt) instantiates, every chart
// is drawn, the read-outs are filled and agree with the native engine, and nothing is logged
// as an error. Screenshots of the main views go to test-results/screenshots/.
import { test, expect, open, readouts, native, expectAgreement, expectCurvePoint, countDraws, canvasInfo, sweepDone, typeInto, SHOTS, READOUTS, ROOT } from './helpers.mjs';

const CANVASES = ['chart-u1', 'chart-u2', 'chart-v1', 'chart-v2', 'chart-w', 'chart-phase', 'chart-eta', 'chart-mean-v2', 'chart-a-n', 'chart-a-v', 'schematic'];

test('the release build loads, draws every chart and matches the native engine', async ({ page }) => {
  const wasm = page.waitForResponse((r) => r.url().endsWith('.wasm'));
  await open(page);
  const response = await wasm;
  expect(response.status()).toBe(200);
  expect(response.headers()['content-type']).toBe('application/wasm');
  await expect(page.locator('#fatal')).toBeHidden();
  expect(await page.evaluate(() => typeof window.vibromotor?.sim?.characteristics)).toBe('function');

  // The read-outs are numbers, and exactly the native engine's at the paper's values, ω = 0.1.
  const shown = await readouts(page);
  for (const id of Object.keys(READOUTS)) expect(Number.isFinite(shown[id]), `${id} = ${shown[id]}`).toBe(true);
  expect(await page.locator('#param-omega').inputValue()).toBe('0.1');
  expectAgreement(shown, native(0.1));

  await sweepDone(page);
  for (const id of CANVASES) {
    const info = await canvasInfo(page, id);
    expect(info.width, `#${id} has a pixel buffer`).toBeGreaterThan(50);
    // Axes, labels and curves: a drawn chart has a good share of non-background pixels.
    expect(info.inked, `#${id} is drawn`).toBeGreaterThan(0.01 * info.width * info.height);
  }
  await page.screenshot({ path: `${SHOTS}/page.png` });
  await page.screenshot({ path: `${SHOTS}/page-defaults.png`, fullPage: true });
  await page.locator('#curves').screenshot({ path: `${SHOTS}/curves.png` });
  await page.locator('#chart-u1').locator('xpath=ancestor::section[1]').screenshot({ path: `${SHOTS}/histories.png` });
  await page.locator('#schematic').locator('xpath=ancestor::section[1]').screenshot({ path: `${SHOTS}/mechanism.png` });
  await page.locator('#controls').screenshot({ path: `${SHOTS}/controls.png` });
});

test('the curves come from the worker pool and end in the "done" state', async ({ page }) => {
  await open(page);
  const box = page.locator('#box-eta');
  await expect(box).toHaveAttribute('data-sweep-state', /running|done/);
  await sweepDone(page);
  const curves = await page.evaluate(() => {
    const c = window.vibromotor.curves;
    return c && { n: c.omegas.length, eta: Array.from(c.primary.eta), omegas: Array.from(c.omegas) };
  });
  expect(curves).not.toBeNull();
  const points = Number(await page.locator('#param-omega-points').inputValue());
  expect(curves.n).toBe(points);
  // One curve point checked against the native engine.
  const k = Math.floor(curves.n / 3);
  expectCurvePoint(curves.omegas[k], curves.eta[k]);
});

// λ = 1000 down to ω = 0.01 makes one coarse sweep (24 points) of Newmark's method take
// several frames, as any setting does on a slow machine: a drag's inputs then come faster than
// the curves complete. (The exact curves cost no more at λ = 1000, so the integrator's "both",
// whose curves are Newmark's, keeps the case; and ω = 3 keeps the main thread's own Newmark run
// short, which at ω = 0.1 would take the cores the two sweeps share.) A page that restarts the
// sweep on every input shows no curve there until the drag ends (0 in 1.5 s); this one shows a
// new coarse curve every few hundred ms (3–5 where this was written). The drag is made longer
// where this machine computes the refined curves slowly (below).
const DRAGS = [
  ['the defaults', ''],
  ['a coarse sweep longer than a frame', '#lambda=1000&omega-min=0.01&method=both&omega=3'],
];
for (const [name, hash] of DRAGS) {
  test(`in a steady drag (an input every frame) the phase portrait and the curves follow too: ${name}`, async ({ page }) => {
    await open(page, hash);
    await sweepDone(page);
    // The exact curves beside Newmark's read-outs are drawn by a Simulator of their own.
    await countDraws(page);
    // The drag lasts 1.5 s, or three times what the refined curves took on this machine if that
    // is longer: a loaded machine's coarse sweep can outlast 1.5 s, and then no curve can arrive
    // however patient the page is. A page that cancels at every input shows none at any length.
    const dragMs = await page.evaluate(() => {
      const { primary, overlay } = window.vibromotor.curves;
      return Math.max(1500, Math.min(6000, 3 * ((primary.ms ?? 0) + (overlay?.ms ?? 0))));
    });
    const drawn = await page.evaluate(async (dragMs) => {
      const n = { results: 0, frames: 0, dragMs };
      const el = document.querySelector('#slider-mu');
      let last = window.vibromotor.curves;
      const t0 = performance.now();
      for (let i = 0; performance.now() - t0 < dragMs; i++) {
        el.value = String(300 + 200 * Math.sin(i / 20));
        el.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise(requestAnimationFrame);
        n.frames++;
        if (window.vibromotor.curves !== last) (n.results++, (last = window.vibromotor.curves));
      }
      // The drag ends where it began, whatever its length: the low end of the swing (μ ≈ 0.03)
      // costs Newmark's refined curves at λ = 1000 more than the step budget.
      el.value = '300';
      el.dispatchEvent(new Event('input', { bubbles: true }));
      el.dispatchEvent(new Event('change', { bubbles: true })); // the pointer is released
      return { ...n, ...window.__draws };
    }, dragMs);
    expect(drawn.history, 'the histories answer every input').toBeGreaterThan(0.8 * drawn.frames);
    // At least every DEFER_LIMIT (100 ms) of the drag, with a wide margin for a slow machine;
    // and, where frames are slower than that (a loaded machine), at least every other frame:
    // the frame that answers an input defers the rest once, never twice.
    const follows = Math.min(3, Math.floor(drawn.frames / 2));
    expect(drawn.phase, JSON.stringify(drawn)).toBeGreaterThanOrEqual(follows);
    expect(drawn.curve, JSON.stringify(drawn)).toBeGreaterThanOrEqual(follows * 4);
    expect(drawn.results, `new curves arrive during the drag: ${JSON.stringify(drawn)}`).toBeGreaterThan(0);
    // The drag's last value is the one computed in full: a point of the refined curves against
    // the native engine at the final μ.
    await sweepDone(page);
    const end = await page.evaluate(() => {
      const { curves, state } = window.vibromotor;
      const k = Math.floor(curves.omegas.length / 3);
      return { stage: curves.stage, mu: state.mu, omega: curves.omegas[k], eta: curves.primary.eta[k] };
    });
    expect(end.stage).toBe('refined');
    expectCurvePoint(end.omega, end.eta, { mu: end.mu, ...(hash ? { lambda: 1000, method: 'newmark' } : {}) });
  });
}

test('a typed value does not wait for a slow sweep: a mistaken λ is corrected at once', async ({ page }) => {
  // Newmark's curves (the integrator's "both"): the exact ones cost no more at a large λ.
  await open(page, '#omega-min=0.01&mu=0.5&method=both');
  await sweepDone(page);
  // λ = 3000 here makes the coarse sweep take seconds (ω = 0.01 needs ~3·10⁶ steps a period).
  await typeInto(page, 'lambda', 3000);
  await expect(page.locator('#sweep-text')).toContainText('computing the coarse curves');
  await page.evaluate(() => {
    window.seen = [];
    document.addEventListener('vibromotor:curves', (e) => window.seen.push({ stage: e.detail.stage, omegas: Array.from(e.detail.omegas), eta: Array.from(e.detail.primary.eta) }));
  });
  await typeInto(page, 'lambda', 100);
  await sweepDone(page);
  // The curves that arrive after the correction are all λ = 100's: the slow coarse sweep was
  // dropped, not waited for. One point of each checked natively.
  const seen = await page.evaluate(() => window.seen);
  expect(seen.map((r) => r.stage)).toEqual(['coarse', 'refined']);
  for (const r of seen) {
    const k = Math.floor(r.omegas.length / 3);
    expectCurvePoint(r.omegas[k], r.eta[k], { mu: 0.5, lambda: 100, method: 'newmark' }, `${r.stage} `);
  }
});

test('an idle page asks for no animation frames; an edit or Play starts them again', async ({ page }) => {
  await open(page);
  await sweepDone(page);
  await page.waitForTimeout(300); // the last progress and warnings are shown
  const idle = await page.evaluate(async () => {
    window.__frames = 0;
    const request = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (f) => (window.__frames++, request(f));
    await new Promise((r) => setTimeout(r, 1000));
    return window.__frames;
  });
  expect(idle, 'frames asked for in 1 s of an idle page').toBe(0);
  const before = await readouts(page);
  await page.locator('#param-omega').fill('0.8');
  await expect.poll(async () => (await readouts(page))['out-eta']).not.toBe(before['out-eta']);
  expect(await page.evaluate(() => window.__frames)).toBeGreaterThan(0);
  const t0 = await page.evaluate(() => window.vibromotor.schematic.t);
  await page.locator('#anim-play').click();
  await expect.poll(() => page.evaluate(() => window.vibromotor.schematic.t)).not.toBe(t0);
});

test('the schematic animates when played (JS drives the render loop), and a cursor follows it over the histories', async ({ page }) => {
  await open(page);
  const cursors = page.locator('.canvas-wrap .cursor');
  await expect(cursors).toHaveCount(5);
  // Before any playback, at t = 0, there is no cursor to see.
  expect(await cursors.evaluateAll((lines) => lines.filter((l) => !l.hidden).length)).toBe(0);
  const before = await canvasInfo(page, 'schematic');
  await page.locator('#anim-play').click();
  await expect(page.locator('#anim-play')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await canvasInfo(page, 'schematic')).digest, { message: 'the schematic moves' }).not.toBe(before.digest);
  // All five lines stand at one x inside the plot of the history under them, and move on.
  const where = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.canvas-wrap .cursor')].map((l) => {
        const c = l.parentElement.querySelector('canvas').getBoundingClientRect();
        const x = l.getBoundingClientRect().left - c.left;
        return { shown: !l.hidden, x, width: c.width };
      }),
    );
  await expect.poll(async () => (await where()).every((w) => w.shown)).toBe(true);
  const first = await where();
  for (const w of first) {
    expect(w.x).toBeCloseTo(first[0].x, 0);
    expect(w.x).toBeGreaterThan(0.04 * w.width); // right of the y axis's labels
    expect(w.x).toBeLessThan(w.width);
  }
  await expect.poll(async () => (await where())[0].x, { message: 'the cursor moves' }).not.toBeCloseTo(first[0].x, 0);
  await page.locator('#anim-play').click();
  await expect(page.locator('#anim-play')).toHaveAttribute('aria-pressed', 'false');
});

test('dist/ is self-contained: a copy in a sub-folder of another host works as it is', async ({ page }) => {
  test.skip((process.env.E2E_DIR ?? 'dist') !== 'dist', 'only for the dist/ build');
  const { cpSync, mkdtempSync, rmSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { spawn } = await import('node:child_process');
  const host = mkdtempSync(`${tmpdir()}/vibromotor-host-`);
  cpSync(`${ROOT}/dist`, `${host}/some/sub/path`, { recursive: true });
  const server = spawn(process.execPath, [`${ROOT}/scripts/serve.mjs`, '--dir', host, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const port = await new Promise((ok, fail) => {
      server.stdout.on('data', (d) => {
        const m = String(d).match(/localhost:(\d+)\//);
        if (m) ok(Number(m[1]));
      });
      server.on('exit', (code) => fail(new Error(`serve.mjs exited with ${code}`)));
    });
    await page.goto(`http://127.0.0.1:${port}/some/sub/path/index.html`);
    await expect(page.locator('body')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
    await expect(page.locator('#fatal')).toBeHidden();
    expectAgreement(await readouts(page), native(0.1));
    await sweepDone(page);
  } finally {
    server.kill();
    rmSync(host, { recursive: true, force: true });
  }
});
