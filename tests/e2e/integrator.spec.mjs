// The integrator (issue 10's page side): the exact method's read-outs equal the native
// engine's `--method exact`, the choice reaches the read-outs and the URL, the overlay draws
// both motions, Newmark's error is what the native engine says it is, a stiff λ costs the
// exact method nothing while Newmark is refused, a stiff spring's many evaluations are refused
// by the budget, and the curves say they are exact.
import { test, expect, open, readouts, readoutsChange, native, exact, expectAgreement, canvasInfo, sweepDone, close, SHOTS } from './helpers.mjs';

/** The full-precision value of a read-out. */
const value = (page, id) => page.locator(`#${id}`).evaluate((e) => Number(e.dataset.value));

/** The URL hash's value of a key. */
const inHash = (page, key) => page.evaluate((k) => new URLSearchParams(location.hash.slice(1)).get(k), key);

/**
 * Pixels of a canvas near the overlay's orange (the charts' OVERLAY colour, 214, 96, 20) and
 * near the primary blue (31, 97, 180): a line of either colour drawn counts its pixels.
 */
function colours(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const copy = document.createElement('canvas');
    [copy.width, copy.height] = [c.width, c.height];
    const ctx = copy.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const near = (i, [r, g, b]) => Math.abs(d[i] - r) + Math.abs(d[i + 1] - g) + Math.abs(d[i + 2] - b) < 60;
    let orange = 0;
    let blue = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (near(i, [214, 96, 20])) orange++;
      else if (near(i, [31, 97, 180])) blue++;
    }
    return { orange, blue };
  }, id);
}

test('the exact integrator: read-outs equal the native --method exact to 1e-9, dt-free, and the URL keeps it', async ({ page }) => {
  await open(page, '#omega=0.5');
  const newmark = await readouts(page);
  expectAgreement(newmark, native(0.5));
  await expect(page.locator('#numerics-exact-note')).toBeHidden();
  await page.locator('#param-method').selectOption('exact');
  const shown = await readoutsChange(page, newmark, 'the exact method changes the read-outs');
  expectAgreement(shown, exact(0.5));
  await expect.poll(() => inHash(page, 'method')).toBe('exact');
  // No time step: none used, no chatter bound, nothing to set, and the cost in evaluations.
  await expect(page.locator('#out-dt')).toHaveText('dt-free');
  await expect(page.locator('#out-chatter-bound')).toContainText('none');
  await expect(page.locator('#param-dt-auto')).toBeDisabled();
  await expect(page.locator('#param-switch-rule')).toBeDisabled();
  await expect(page.locator('#numerics-exact-note')).toBeVisible();
  await expect(page.locator('#history-info')).toContainText('exact motion, no time step');
  expect(await value(page, 'out-steps')).toBe(exact(0.5).steps);
  await expect(page.locator('#out-steps')).toContainText('evaluations');
  await expect(page.locator('#box-newmark-error')).toBeHidden();

  // Other values and the clutch, through the fields and the model select.
  await page.locator('#param-omega').fill('3');
  await page.locator('#param-omega').press('Enter');
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(exact(3).a_v, 12);
  expectAgreement(await readouts(page), exact(3));
  await page.locator('#param-model').selectOption('clutch');
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(exact(3, { model: 'clutch' }).a_v, 12);
  expectAgreement(await readouts(page), exact(3, { model: 'clutch' }));

  // A reload of the link restores the integrator, and its numbers.
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', '1');
  await expect(page.locator('#param-method')).toHaveValue('exact');
  expectAgreement(await readouts(page), exact(3, { model: 'clutch' }));
  // Back to the paper's method: Newmark's numbers again.
  await page.locator('#param-method').selectOption('newmark');
  await expect.poll(() => inHash(page, 'method')).toBe('newmark');
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(3, { model: 'clutch' }).a_v, 12);
  expectAgreement(await readouts(page), native(3, { model: 'clutch' }));
});

test('Newmark\'s error read-out: small at the paper\'s values, and |newmark/exact − 1| of the native engine', async ({ page }) => {
  for (const omega of [0.1, 1, 3]) {
    await open(page, `#omega=${omega}`);
    await expect(page.locator('#box-newmark-error')).toBeVisible();
    const [n, e] = [native(omega), exact(omega)];
    let worst = 0;
    for (const [f, id] of [['mean_v2', 'out-err-mean-v2'], ['a_v', 'out-err-a-v'], ['eta', 'out-err-eta']]) {
      const want = Math.abs(n[f] / e[f] - 1);
      const shown = await value(page, id);
      // Each number agrees with the native one to round-off, so their difference does too.
      expect(close(shown, want, 1e-6, 1e-12), `${f} at ω = ${omega}: ${shown} on the page, ${want} natively`).toBe(true);
      expect(shown, `Newmark's ${f} error at ω = ${omega}`).toBeLessThan(1e-4);
      worst = Math.max(worst, want);
    }
    expect(close(await value(page, 'out-newmark-error'), worst, 1e-6, 1e-12)).toBe(true);
    expect(worst).toBeGreaterThan(1e-9); // an error that is there, not a comparison with itself
  }
  await page.screenshot({ path: `${SHOTS}/newmark-error.png`, clip: await page.locator('.readouts').boundingBox() });
});

test('both integrators overlaid: two lines on the histories, the legend, the exact numbers beside, and the URL', async ({ page }) => {
  // A stiff λ with a manual step over the chatter bound: Newmark's motion parts from the exact one.
  await open(page, '#omega=1&window=2&lambda=1000&dt-auto=0&dt=0.0125');
  const alone = await colours(page, 'chart-v2');
  expect(alone.orange, 'no overlay yet').toBe(0);
  expect(alone.blue).toBeGreaterThan(100);
  await page.locator('#param-method').selectOption('both');
  await expect.poll(async () => (await colours(page, 'chart-v2')).orange, { message: 'the exact motion is drawn on top' }).toBeGreaterThan(100);
  expect((await colours(page, 'chart-v2')).blue, 'Newmark\'s line is still there').toBeGreaterThan(20);
  const legend = page.locator('[data-overlay-legend="history"]');
  await expect(legend).toBeVisible();
  await expect(legend).toContainText('penalty model (paper)');
  await expect(legend).toContainText('penalty model, exact');
  // The read-outs stay Newmark's (the paper's); the exact ones are said beside them.
  expectAgreement(await readouts(page), native(1, { lambda: 1000, dt: 0.0125 }));
  await expect(page.locator('#out-overlay')).toContainText('penalty model, exact');
  await expect(page.locator('#box-newmark-error')).toBeVisible();
  await expect.poll(() => inHash(page, 'method')).toBe('both');
  // The curves are Newmark's and the exact ones, each drawn, and say so.
  await sweepDone(page);
  await expect(page.locator('#curves-method')).toHaveAttribute('data-methods', 'newmark exact');
  await expect.poll(async () => (await colours(page, 'chart-eta')).orange).toBeGreaterThan(100);
  await expect(page.locator('[data-overlay-legend="curves"]')).toContainText('penalty model, exact');
  await page.screenshot({ path: `${SHOTS}/integrator-both.png` });
  await page.locator('.history-section').screenshot({ path: `${SHOTS}/integrator-both-histories.png` });
  // The presentation mode keeps the choice, the error and the overlaid history in one screen.
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/presenting/);
  for (const id of ['param-method', 'out-newmark-error', 'chart-eta', 'chart-u2']) await expect(page.locator(`#${id}`), `#${id} in view`).toBeInViewport({ ratio: 1 });
  expect(await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight])).toEqual([1280, 720]);
  await expect.poll(async () => (await colours(page, 'chart-u2')).orange).toBeGreaterThan(50);
  await page.waitForTimeout(300); // the last frames
  await page.screenshot({ path: `${SHOTS}/integrator-both-presentation.png` });
});

test('one overlay at a time: "both" in one select ends the other\'s, says so, and a link asking for both keeps the models\'', async ({ page }) => {
  await open(page);
  await page.locator('#param-model').selectOption('both');
  await page.locator('#param-method').selectOption('both');
  await expect(page.locator('#param-model')).toHaveValue('penalty');
  await expect(page.locator('#warnings')).toContainText('One overlay at a time');
  await expect.poll(() => inHash(page, 'model')).toBe('penalty');
  await page.locator('#param-model').selectOption('both');
  await expect(page.locator('#param-method')).toHaveValue('newmark');
  await expect(page.locator('#warnings')).toContainText('integrator went back to Newmark');
  // The note goes with the next edit.
  await page.locator('#param-omega').fill('0.3');
  await page.locator('#param-omega').press('Enter');
  await expect(page.locator('#warnings')).not.toContainText('One overlay at a time');
  await open(page, '#model=both&method=both');
  await expect(page.locator('#url-notice')).toContainText('one overlay at a time');
  await expect(page.locator('#param-model')).toHaveValue('both');
  await expect(page.locator('#param-method')).toHaveValue('newmark');
});

test('λ = 10⁶ at μ = 0.1: the exact integrator computes it at about λ = 100\'s cost, Newmark is refused by its step budget', async ({ page }) => {
  await open(page);
  await page.locator('#exp-stiff').click();
  await expect(page.locator('#param-method')).toHaveValue('exact');
  await expect(page.locator('#param-lambda')).toHaveValue('1000000');
  const stiff = exact(1, { mu: 0.1, lambda: 1e6 });
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(stiff.a_v, 12);
  expectAgreement(await readouts(page), stiff);
  // The cost: about the evaluations of the exact motion at the paper's λ = 100 (160 against
  // 158: the stiff decay's two instants where a period starts just off the orbit; the native
  // tests hold it within 1.3 times).
  const soft = exact(1, { mu: 0.1, lambda: 100 });
  expect(stiff.steps).toBeLessThanOrEqual(1.3 * soft.steps);
  expect(await value(page, 'out-steps')).toBe(stiff.steps);
  // The penalty model lies on the ideal clutch (drawn on top): within 1e-5 of it.
  const clutch = exact(1, { mu: 0.1, model: 'clutch' });
  expect(Math.abs(stiff.mean_v2 - clutch.mean_v2) / clutch.mean_v2).toBeLessThan(1e-5);
  await expect(page.locator('#guide-text')).toContainText('70 million steps');
  // Newmark's method: refused, with the budget's numbers and the way out; the exact state stays.
  const before = await readouts(page);
  await page.locator('#param-method').selectOption('newmark');
  const warnings = page.locator('#warnings');
  await expect(warnings).toContainText('That change was refused: this needs about');
  await expect(warnings).toContainText("integration steps, over the page's budget of 5,000,000");
  await expect(warnings).toContainText('choose the exact integrator');
  await expect(page.locator('#param-method')).toHaveValue('exact');
  expect(await readouts(page)).toEqual(before);
  await expect.poll(() => inHash(page, 'method')).toBe('exact');
});

test('the λ slider reaches 10⁹ (issue 10: λ up to 1e9 at no extra cost): its end is computed exactly and nears the ideal clutch; Newmark refuses it with the budget\'s reason', async ({ page }) => {
  await open(page, '#omega=1');
  const slider = page.locator('#slider-lambda');
  // With Newmark's method (the read-outs' default) the slider's end is refused, and says why.
  const before = await readouts(page);
  await slider.focus();
  await page.keyboard.press('End');
  await expect(page.locator('#msg-lambda')).toContainText('1000000000 is not applied');
  await expect(page.locator('#msg-lambda')).toContainText('choose the exact integrator');
  await expect(page.locator('#param-lambda')).toHaveValue('100');
  expect(await readouts(page)).toEqual(before);
  // With the exact integrator the same key takes λ to 10⁹, computed as the native engine does.
  await page.locator('#param-method').selectOption('exact');
  await slider.focus();
  await page.keyboard.press('End');
  await expect(page.locator('#param-lambda')).toHaveValue('1000000000');
  const stiff = exact(1, { lambda: 1e9 });
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(stiff.a_v, 12);
  expectAgreement(await readouts(page), stiff);
  expect(await value(page, 'out-steps')).toBe(stiff.steps);
  // The penalty model at λ = 10⁹ is the ideal clutch to some 1/λ (1.7e-10 relative).
  const clutch = exact(1, { model: 'clutch' });
  expect(Math.abs(stiff.mean_v2 - clutch.mean_v2) / clutch.mean_v2).toBeLessThan(1e-8);
});

test('a stiff spring against a slow load: the exact integrator refuses it with the evaluations it needs, and the page goes on', async ({ page }) => {
  // n₁ = 30000 at ω = 0.1: mass 1 rings some 3.8e6 times a period of the load, and the switch
  // search samples each ring. The budget counts those samples: this was taken after seconds
  // with the main thread blocked (a history of 2.3e7 evaluations), and is now refused.
  await open(page, '#method=exact&omega=0.1');
  await expect(page.locator('#param-method')).toHaveValue('exact');
  const before = await readouts(page);
  const field = page.locator('#param-n1');
  await field.fill('30000');
  await field.press('Enter');
  const message = page.locator('#msg-n1');
  await expect(message).toContainText('30000 is not applied');
  await expect(message).toContainText("evaluations of the exact motion, over the page's budget of 5,000,000");
  await expect(message).toContainText('a softer spring (smaller n₁)');
  // The typed value stays to be corrected, marked invalid; the value in effect is kept.
  await expect(message).toContainText('Still using 1');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  expect(await readouts(page)).toEqual(before);
  // The page goes on: the next value is computed as the native engine computes it.
  await field.fill('2');
  await field.press('Enter');
  await readoutsChange(page, before);
  expectAgreement(await readouts(page), exact(0.1, { n1: 2 }));
});

test('the curves are computed exactly by default and say so', async ({ page }) => {
  await open(page);
  await expect(page.locator('#param-method')).toHaveValue('newmark'); // the paper's, for the read-outs
  await expect(page.locator('#curves-method')).toHaveText(/exact, dt-free integrator/);
  await expect(page.locator('#curves-method')).toHaveAttribute('data-methods', 'exact');
  await sweepDone(page);
  const c = await page.evaluate(() => {
    const { curves } = window.vibromotor;
    const k = 40;
    return { omega: curves.omegas[k], eta: curves.primary.eta[k], v2: curves.primary.mean_v2[k], overlay: curves.overlay };
  });
  expect(c.overlay).toBeNull();
  const e = exact(c.omega);
  expect(close(c.eta, e.eta, 1e-9) && close(c.v2, e.mean_v2, 1e-9), `η, v̄₂ at ω = ${c.omega}`).toBe(true);
  // Not Newmark's: those differ from the exact ones by its discretisation error.
  expect(Math.abs(c.eta / native(c.omega).eta - 1)).toBeGreaterThan(1e-9);
  // With both models overlaid, both curves are exact, named so in the chart's legend.
  await page.locator('#param-model').selectOption('both');
  await expect(page.locator('[data-overlay-legend="curves"]')).toContainText('ideal clutch, exact');
  await sweepDone(page);
  await expect.poll(() => page.evaluate(() => Boolean(window.vibromotor.curves?.overlay))).toBe(true);
  const info = await canvasInfo(page, 'chart-eta');
  expect(info.inked).toBeGreaterThan(0.01 * info.width * info.height);
});

test('the time step experiment shows the truth: the exact motion over Newmark\'s chatter, and its error', async ({ page }) => {
  await open(page);
  await page.locator('#exp-time-step').click();
  await expect(page.locator('#param-method')).toHaveValue('both');
  await expect(page.locator('#guide-text')).toContainText('true motion, from the exact integrator');
  await expect(page.locator('#warnings')).toContainText('larger than the chatter bound');
  // The exact overlay's energy balance closes where Newmark's fails, and Newmark is far off.
  const overlay = await page.evaluate(() => window.vibromotor.sim.overlay_characteristics());
  expect(Math.abs(overlay.energy_residual)).toBeLessThan(1e-9);
  expect(Math.abs((await readouts(page))['out-energy-residual'])).toBeGreaterThan(1e-2);
  expect(await value(page, 'out-newmark-error')).toBeGreaterThan(1e-3);
  const truth = exact(1, { lambda: 1000 });
  expect(close(overlay.eta, truth.eta, 1e-9), `exact η ${overlay.eta} against ${truth.eta}`).toBe(true);
  await expect.poll(async () => (await colours(page, 'chart-w')).orange).toBeGreaterThan(50);
});
