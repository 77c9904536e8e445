// Every failure visible, nothing frozen: a worker killed in the middle of a sweep, a drawing
// that throws, a trap in the engine, and a browser whose Web Workers cannot start.
import { test, expect, open, readouts, native, expectAgreement, expectCurvePoint, canvasInfo, sweepDone, typeInto } from './helpers.mjs';

/** Waits for the read-outs of ω (they are written in the next frame), then checks them all. */
async function agreesAt(page, omega) {
  const c = native(omega);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(c.a_v, 9);
  expectAgreement(await readouts(page), c);
}

test('a worker killed in the middle of a sweep: its chunks go to another, the pool refills, the curves complete', async ({ page }) => {
  test.setTimeout(120_000);
  // 2000 points down to ω = 0.02 with the integrator's "both" (Newmark's curves under the
  // exact ones): a refined sweep of a second or more, so the kill lands in it. The exact
  // curves alone now take some 200 ms, which a kill could miss.
  await open(page, '#omega-min=0.02&omega-points=2000&method=both');
  await expect(page.locator('#sweep-text')).toContainText('computing the refined curves', { timeout: 30_000 });
  const before = await page.evaluate(() => {
    window.__workers = window.vibromotor.pool.slots.map((s) => s.worker);
    return window.__workers.length;
  });
  expect(before).toBeGreaterThan(0);
  // The worker closes itself, as one that crashed or was killed: it sends no word of it.
  const victim = page.workers()[0];
  await victim.evaluate(() => self.close());
  expect(await page.locator('#box-eta').getAttribute('data-sweep-state'), 'the kill landed while the sweep ran').toBe('running');
  await sweepDone(page, 90_000);
  const after = await page.evaluate(() => {
    const { pool, curves } = window.vibromotor;
    const k = Math.floor(curves.omegas.length / 3);
    return {
      size: pool.slots.length,
      replaced: pool.slots.filter((s) => !window.__workers.includes(s.worker)).length,
      n: curves.omegas.length,
      finite: [curves.primary, curves.overlay].every((run) => run.eta.every(Number.isFinite)),
      omega: curves.omegas[k],
      // The exact run (drawn over Newmark's), which the native exact method answers.
      eta: curves.overlay.eta[k],
    };
  });
  expect(after.size, 'the pool is full again').toBe(before);
  expect(after.replaced, 'one worker was replaced').toBe(1);
  expect(after.n).toBe(2000);
  expect(after.finite, 'every point computed').toBe(true);
  expectCurvePoint(after.omega, after.eta);
  await expect(page.locator('#warnings')).not.toContainText('could not be computed');
});

test('a drawing that throws is reported, tried again, and the report goes once it draws', async ({ page }) => {
  await open(page);
  await sweepDone(page);
  // On the class: the exact curves beside Newmark's read-outs have a Simulator of their own.
  await page.evaluate(() => {
    const proto = window.vibromotor.wasm.Simulator.prototype;
    const draw = proto.draw_curve;
    let fail = 2; // the first retry fails as well
    proto.draw_curve = function (...args) {
      if (fail > 0) {
        fail--;
        throw new Error('canvas lost');
      }
      return draw.apply(this, args);
    };
  });
  const eta = await canvasInfo(page, 'chart-eta');
  await typeInto(page, 'omega', 0.5);
  const warnings = page.locator('#warnings');
  await expect(warnings).toContainText('Drawing the charts failed (canvas lost); trying again.');
  await expect(warnings).not.toContainText('Drawing the charts failed', { timeout: 20_000 });
  await expect.poll(async () => (await canvasInfo(page, 'chart-eta')).digest).not.toBe(eta.digest);
  await agreesAt(page, 0.5);
});

test('after a trap in the engine the Simulator is made anew and the page goes on', async ({ page }) => {
  await open(page);
  await sweepDone(page);
  const trapped = await page.evaluate(() => {
    const sim = window.vibromotor.sim;
    window.__old = sim;
    sim.draw_history = () => {
      throw new WebAssembly.RuntimeError('unreachable');
    };
    return true;
  });
  expect(trapped).toBe(true);
  await typeInto(page, 'omega', 0.7);
  await expect(page.locator('#warnings')).toContainText('The engine hit an internal error (unreachable) and was restarted');
  await expect.poll(() => page.evaluate(() => window.vibromotor.sim !== window.__old)).toBe(true);
  expect(await page.evaluate(() => window.vibromotor.engine.traps)).toBe(1);
  // The new Simulator holds the state in effect: the histories are drawn from it again.
  await expect(page.locator('#warnings')).not.toContainText('Drawing the charts failed', { timeout: 20_000 });
  const info = await canvasInfo(page, 'chart-u1');
  expect(info.inked).toBeGreaterThan(0.01 * info.width * info.height);
  await agreesAt(page, 0.7);
  await typeInto(page, 'omega', 0.9);
  await agreesAt(page, 0.9);
});

test('without Web Workers the curves are computed on the page, one ω per task under the step budget', async ({ page }) => {
  await page.addInitScript(() => {
    delete globalThis.Worker;
  });
  await open(page);
  await expect(page.locator('#warnings')).toContainText('computed on the page');
  await sweepDone(page);
  expect(await page.evaluate(() => window.vibromotor.curvesWhere)).toBe('page');
  const calls = await page.evaluate(async () => {
    const pool = window.vibromotor.pool;
    const sweep = pool.sweepPacked;
    const seen = [];
    pool.sweepPacked = (params, settings, omegas) => (seen.push({ n: omegas.length, max: settings.max_steps }), sweep(params, settings, omegas));
    window.__seen = seen;
    return seen.length;
  });
  expect(calls).toBe(0);
  await typeInto(page, 'mu', 3);
  await expect.poll(() => page.evaluate(() => window.vibromotor.curves?.stage === 'refined' && window.vibromotor.curves.label.hash.includes('&mu=3&'))).toBe(true);
  const seen = await page.evaluate(() => window.__seen);
  expect(seen.length).toBeGreaterThan(24);
  for (const s of seen) {
    expect(s.n).toBe(1);
    expect(s.max).toBeLessThanOrEqual(5_000_000);
  }
  const { omega, eta } = await page.evaluate(() => {
    const c = window.vibromotor.curves;
    return { omega: c.omegas[40], eta: c.primary.eta[40] };
  });
  expectCurvePoint(omega, eta, { mu: 3 });
});
