// The classroom: the presentation mode at a projector's 1280 × 720, and the guided
// experiments, each one click, saying what the engine then shows.
import { test, expect, open, readouts, native, expectAgreement, expectCurvePoint, canvasInfo, sweepDone, SHOTS } from './helpers.mjs';

const IN_VIEW = ['slider-omega', 'slider-mu', 'slider-h1', 'slider-lambda', 'chart-eta', 'chart-u2'];

/** Waits until the refined curves are those of the state in effect. */
async function currentCurves(page) {
  await expect
    .poll(() => page.evaluate(() => {
      const { curves, state } = window.vibromotor;
      return curves?.stage === 'refined' && curves.label.hash === location.hash && Boolean(state);
    }), { timeout: 60_000, message: 'the refined curves of the state in effect' })
    .toBe(true);
  await sweepDone(page);
  return page.evaluate(() => {
    const c = window.vibromotor.curves;
    return { omegas: Array.from(c.omegas), eta: Array.from(c.primary.eta), v2: Array.from(c.primary.mean_v2), overlay: Boolean(c.overlay) };
  });
}

test('presentation mode: at 1280 × 720 the main sliders, the η curve and a time history are all in view', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await open(page);
  await sweepDone(page);
  // Before: most of it is below the fold.
  const hiddenBefore = [];
  for (const id of IN_VIEW) if (!(await isFullyInView(page, id))) hiddenBefore.push(id);
  expect(hiddenBefore.length, 'the ordinary layout does not show all of them').toBeGreaterThan(0);

  await page.locator('#presentation').click();
  await expect(page.locator('html')).toHaveClass(/presenting/);
  await expect(page.locator('#presentation')).toHaveAttribute('aria-pressed', 'true');
  for (const id of IN_VIEW) await expect(page.locator(`#${id}`), `#${id} in view`).toBeInViewport({ ratio: 1 });
  expect(await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight])).toEqual([1280, 720]);
  // Large labels: the symbols and the read-outs grow, and the charts' texts with the zoom.
  const size = (sel) => page.locator(sel).first().evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
  expect(await size('#ctl-omega .sym')).toBeGreaterThanOrEqual(24);
  expect(await size('#out-eta')).toBeGreaterThanOrEqual(18);
  // Secondary controls step aside.
  for (const id of ['slider-u1', 'slider-dt', 'slider-omega-points', 'chart-mean-v2', 'schematic', 'preset-fig1']) await expect(page.locator(`#${id}`)).toBeHidden();
  // The charts were refitted to their new boxes and drawn there.
  await expect.poll(async () => {
    const { width, inked, height } = await canvasInfo(page, 'chart-eta');
    const css = await page.locator('#chart-eta').evaluate((c) => c.clientWidth);
    return Math.abs(width - Math.round(css / 1.35)) <= 1 && inked > 0.01 * width * height;
  }).toBe(true);
  await page.waitForTimeout(300); // the last frames
  await page.screenshot({ path: `${SHOTS}/presentation.png` });
  // The sliders still work in it.
  const before = await readouts(page);
  await page.locator('#slider-mu').fill('700');
  await expect.poll(async () => (await readouts(page))['out-eta']).not.toBe(before['out-eta']);

  // P leaves, P enters, Escape leaves; Escape in a field stays the field's.
  await page.locator('body').press('p');
  await expect(page.locator('html')).not.toHaveClass(/presenting/);
  await page.keyboard.press('P');
  await expect(page.locator('html')).toHaveClass(/presenting/);
  await page.locator('#param-omega').fill('0.2');
  await page.locator('#param-omega').press('Escape');
  await expect(page.locator('html')).toHaveClass(/presenting/);
  await page.locator('#presentation').focus();
  await page.keyboard.press('Escape');
  await expect(page.locator('html')).not.toHaveClass(/presenting/);
  await expect(page.locator('#presentation')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#slider-u1')).toBeVisible();
});

/** Whether an element lies wholly inside the viewport. */
function isFullyInView(page, id) {
  return page.locator(`#${id}`).evaluate((e) => {
    const r = e.getBoundingClientRect();
    return r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth && r.height > 0;
  });
}

test('presentation mode with an experiment shows the history it asks to watch, still on one screen', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await open(page);
  await page.keyboard.press('p');
  await page.locator('#exp-time-step').click();
  await expect(page.locator('#chart-w')).toBeInViewport({ ratio: 1 });
  await expect(page.locator('#chart-u2')).toBeHidden();
  for (const id of ['slider-omega', 'slider-mu', 'slider-h1', 'slider-lambda', 'chart-eta']) await expect(page.locator(`#${id}`)).toBeInViewport({ ratio: 1 });
  await sweepDone(page);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${SHOTS}/presentation-time-step.png` });
});

test('slow and fast shaking: Fig. 1 and Fig. 2, and mass 2 drifts faster when shaken fast', async ({ page }) => {
  await open(page, '#omega=0.7&mu=5');
  await page.locator('#exp-slow').click();
  await expect(page.locator('#exp-slow')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#guide-text')).toContainText('Slow shaking');
  await expect(page.locator('#param-omega')).toHaveValue('0.1');
  await expect(page.locator('#param-mu')).toHaveValue('2');
  const slow = native(0.1);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(slow.a_v, 9);
  await page.locator('#exp-fast').click();
  await expect(page.locator('#exp-slow')).toHaveAttribute('aria-pressed', 'false');
  const fast = native(3);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(fast.a_v, 9);
  expectAgreement(await readouts(page), fast);
  expect(fast.mean_v2, 'what the text claims').toBeGreaterThan(2 * slow.mean_v2);
});

test('resonance: the speed peaks and η is smallest near ω = n₁ = 1, as the text says', async ({ page }) => {
  await open(page);
  await page.locator('#exp-resonance').click();
  await expect(page.locator('#param-omega')).toHaveValue('1');
  const c = await currentCurves(page);
  const argmin = c.omegas[c.eta.indexOf(Math.min(...c.eta))];
  const argmax = c.omegas[c.v2.indexOf(Math.max(...c.v2))];
  expect(argmin).toBeGreaterThan(0.85);
  expect(argmin).toBeLessThan(1.2);
  expect(argmax).toBeGreaterThan(0.85);
  expect(argmax).toBeLessThan(1.2);
  expectCurvePoint(argmin, Math.min(...c.eta));
  expectAgreement(await readouts(page), native(1));
});

test('the time step limits λ: past the chatter bound a warning, a broken energy balance, and a fix that keeps the focus', async ({ page }) => {
  await open(page);
  await page.locator('#exp-time-step').click();
  await expect(page.locator('#param-dt-auto')).not.toBeChecked();
  await expect(page.locator('#param-lambda')).toHaveValue('1000');
  await expect(page.locator('#param-switch-rule')).toHaveValue('stepstart');
  const warnings = page.locator('#warnings');
  await expect(warnings).toContainText('larger than the chatter bound');
  await expect.poll(async () => Math.abs((await readouts(page))['out-energy-residual'])).toBeGreaterThan(1e-2);
  expect((await readouts(page))['out-periods']).toBeGreaterThan(20); // "dozens of periods"
  // The fix: the automatic step; the focus goes to the control it changed, not to the page.
  await warnings.locator('#fix-dt-auto').click();
  await expect(page.locator('#param-dt-auto')).toBeChecked();
  await expect(page.locator('#param-dt-auto')).toBeFocused();
  await expect.poll(async () => Math.abs((await readouts(page))['out-energy-residual'])).toBeLessThan(1e-6);
});

test('penalty or clutch: both drawn; nearly equal at λ = 100, apart at λ = 1', async ({ page }) => {
  await open(page);
  await page.locator('#exp-clutch').click();
  await expect(page.locator('#param-model')).toHaveValue('both');
  await expect(page.locator('#out-overlay')).toBeVisible();
  const c = await currentCurves(page);
  expect(c.overlay).toBe(true);
  const at = (o, params) => native(o, params).mean_v2;
  expect(Math.abs(at(0.5) - at(0.5, { model: 'clutch' })) / at(0.5)).toBeLessThan(0.01);
  expect((at(0.5, { model: 'clutch' }) - at(0.5, { lambda: 1 })) / at(0.5)).toBeGreaterThan(0.1);
});

test('against a load: mass 2 moves forward, A_n < 0 and η < 0; below ω ≈ 0.1 it slides back', async ({ page }) => {
  await open(page);
  await page.locator('#exp-load').click();
  await expect(page.locator('#param-f2')).toHaveValue('-0.01');
  const c = native(3, { f2: -0.01 });
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(c.a_v, 9);
  const shown = await readouts(page);
  expectAgreement(shown, c);
  expect(shown['out-mean-v2']).toBeGreaterThan(0);
  expect(shown['out-a-n']).toBeLessThan(0);
  expect(shown['out-eta']).toBeLessThan(0);
  const curves = await currentCurves(page);
  const below = curves.omegas.map((o, i) => [o, curves.v2[i]]).filter(([o]) => o < 0.09);
  expect(below.length).toBeGreaterThan(0);
  for (const [o, v] of below) expect(v, `mean du₂/dt at ω = ${o}`).toBeLessThan(0);
  // Near resonance the share reaching the load is smallest (|η| least).
  const abs = curves.eta.map(Math.abs).map((x, i) => (curves.omegas[i] > 0.15 ? x : Infinity));
  const least = curves.omegas[abs.indexOf(Math.min(...abs))];
  expect(least).toBeGreaterThan(0.8);
  expect(least).toBeLessThan(1.25);
});
