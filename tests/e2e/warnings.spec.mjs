// The numerics controls and the warnings region: a step above the chatter bound and a steady
// state not reached are explained, and so is an η above 1; their fix buttons work.
import { test, expect, open, readouts, readoutsChange, native, expectAgreement, typeInto, canvasInfo, canvasChanges, sweepDone } from './helpers.mjs';

test('a time step above the chatter bound is warned about, and the fix restores the automatic step', async ({ page }) => {
  await open(page);
  const warnings = page.locator('#warnings');
  await expect(warnings.locator('#fix-dt-auto')).toHaveCount(0);
  await page.locator('#param-dt-auto').uncheck();
  await typeInto(page, 'dt', 0.05); // the paper's chatter bound is 2·2/(100·3) ≈ 0.0133
  await expect(warnings).toContainText('chatter bound');
  const fix = warnings.locator('#fix-dt-auto');
  await expect(fix).toBeVisible();
  expectAgreement(await readouts(page), native(0.1, { dt: 0.05 }));
  await fix.click();
  await expect(page.locator('#param-dt-auto')).toBeChecked();
  await expect(warnings.locator('#fix-dt-auto')).toHaveCount(0);
  await expect(page.locator('#param-dt')).toBeDisabled();
  expectAgreement(await readouts(page), native(0.1));
});

test('too few periods allowed: the read-out says "not steady" and the fix allows more', async ({ page }) => {
  await open(page);
  await typeInto(page, 'max-periods', 3);
  const periods = page.locator('#out-periods');
  await expect(periods).toContainText('not steady');
  expect(Number(await periods.getAttribute('data-value'))).toBeLessThanOrEqual(3);
  const fix = page.locator('#warnings #fix-more-periods');
  await expect(fix).toBeVisible();
  await fix.click();
  await expect(page.locator('#param-max-periods')).toHaveValue('12');
  // The slider follows the field, and moving it takes effect too.
  const slider = page.locator('#slider-max-periods');
  const pos = Number(await slider.inputValue());
  await slider.fill(String(Math.min(1000, pos + 300)));
  await expect.poll(async () => Number(await page.locator('#param-max-periods').inputValue())).toBeGreaterThan(12);
  await expect(periods).not.toContainText('not steady');
  await expect(page.locator('#warnings #fix-more-periods')).toHaveCount(0);
  expectAgreement(await readouts(page), native(0.1));
});

test('the switching rule and the history window change what they should', async ({ page }) => {
  await open(page);
  await typeInto(page, 'omega', 3);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(3).a_v, 8);
  const before = await readouts(page);
  await page.locator('#param-switch-rule').selectOption('stepstart');
  const after = await readoutsChange(page, before, 'read-outs change with the switching rule');
  // Both rules approximate the same motion: they differ by discretisation error only.
  expect(Math.abs(after['out-eta'] - before['out-eta']) / before['out-eta']).toBeLessThan(1e-2);
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('rule'))).toBe('stepstart');

  const u1 = await canvasInfo(page, 'chart-u1');
  const out = await readouts(page);
  await page.locator('#param-window').selectOption('1');
  await canvasChanges(page, 'chart-u1', u1);
  expect(await readouts(page)).toEqual(out);
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('window'))).toBe('1');
});

test('η above 1 (f₂ doing work on mass 2) is explained, and for f₂ > 0 the fix makes it a load', async ({ page }) => {
  await open(page);
  await sweepDone(page);
  await expect(page.locator('#warnings #fix-f2-load')).toHaveCount(0); // the paper's curves stay below 1
  // Down to ω = 0.01 the drift is mostly f₂'s own push, v̄₂ → f₂/h₂, and η reaches about 8.
  await typeInto(page, 'omega-min', 0.01);
  await sweepDone(page);
  const peak = await page.evaluate(() => Math.max(...window.vibromotor.curves.primary.eta));
  expect(peak).toBeGreaterThan(1);
  const warnings = page.locator('#warnings');
  await expect(warnings).toContainText('η exceeds 1 here. There A_n > 0');
  const fix = warnings.locator('#fix-f2-load');
  await expect(fix).toHaveText('Make f₂ a load (f₂ = −0.001)');
  await fix.click();
  await expect(page.locator('#param-f2')).toHaveValue('-0.001');
  await sweepDone(page);
  await expect(warnings.locator('#fix-f2-load')).toHaveCount(0);
  expectAgreement(await readouts(page), native(0.1, { f2: -0.001 }));
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('f2'))).toBe('-0.001');
  // A load strong enough to push mass 2 backwards does work on it too: η ≈ 10 at ω = 0.01,
  // explained the same way, with no sign to flip.
  await typeInto(page, 'f2', -0.05);
  await sweepDone(page);
  await expect(warnings).toContainText('η exceeds 1 here');
  await expect(warnings.locator('#fix-f2-load')).toHaveCount(0);
});
