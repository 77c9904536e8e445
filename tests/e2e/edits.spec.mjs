// The edit flow where it can go wrong: text typed keystroke by keystroke and then refused, a
// link with one costly value, a link pasted into the open page, curves that cannot be computed,
// and a run that the step budget stops.
import { readFileSync } from 'node:fs';
import { test, expect, open, readouts, native, expectAgreement, expectCurvePoint, sweepDone, PAPER } from './helpers.mjs';

/** Types into a field key by key, as a person does: every prefix is an input of its own. */
async function typeKeys(page, name, text) {
  const field = page.locator(`#param-${name}`);
  await field.click();
  await field.press('Control+A');
  await field.pressSequentially(String(text));
}

test('a typed value that is refused falls back to the value before the typing, not to its prefix', async ({ page }) => {
  await open(page);
  const good = await readouts(page);
  const samples = () => page.evaluate(() => window.vibromotor.sim.history_series().length);
  const before = await samples();
  // "1" is a valid λ, "1e9" is over the step budget: λ = 1 must not stay in effect.
  await typeKeys(page, 'lambda', '1e9');
  const msg = page.locator('#msg-lambda');
  await expect(msg).toContainText('Still using 100.');
  await expect(msg).toContainText('the automatic time step stays under the chatter bound'); // advice that fits the page
  await expect(page.locator('#param-lambda')).toHaveValue('1e9'); // the text stays, to be corrected
  expect(await page.evaluate(() => window.vibromotor.state.lambda)).toBe(100);
  expect(await readouts(page)).toEqual(good);
  // The simulator holds the old state's history again (the charts and the CSV read it).
  expect(await samples()).toBe(before);
  // "-0" is a valid h₁ (and h₂, the same friction), "-0.1" is not.
  await typeKeys(page, 'h1', '-0.1');
  await expect(page.locator('#msg-h1')).toContainText('Still using 0.1.');
  expect(await page.evaluate(() => [window.vibromotor.state.h1, window.vibromotor.state.h2])).toEqual([0.1, 0.1]);
  expect(await readouts(page)).toEqual(good);
  // Escape takes back what the typing did.
  await typeKeys(page, 'mu', '5');
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.mu)).toBe(5);
  await page.locator('#param-mu').press('Escape');
  await expect(page.locator('#param-mu')).toHaveValue(String(PAPER.mu));
  expect(await page.evaluate(() => window.vibromotor.state.mu)).toBe(PAPER.mu);
  expectAgreement(await readouts(page), native(0.1));
  // A typing session ends when the state changes by other means: Escape after a preset goes
  // back to the preset's value, not to the one before an earlier, unfinished typing.
  await page.locator('#param-omega').fill('0.1');
  await page.locator('#preset-fig2').click();
  await typeKeys(page, 'omega', '5');
  await page.locator('#param-omega').press('Escape');
  await expect(page.locator('#param-omega')).toHaveValue('3');
  await expect(page.locator('#fatal')).toBeHidden();
});

test('typing N turns "automatic N" off, and ticking it again turns it on', async ({ page }) => {
  await open(page);
  const auto = page.locator('#param-periods-auto');
  await expect(auto).toBeChecked();
  await typeKeys(page, 'periods', '9');
  await expect(page.locator('#history-info')).toContainText('9 periods of');
  await expect(auto).not.toBeChecked();
  await auto.check();
  await expect(page.locator('#history-info')).toContainText('(automatic N)');
});

test('a link with one value over the step budget keeps the rest of its values', async ({ page }) => {
  await open(page, '#h1=0.3&mu=3&lambda=1e9');
  const notice = page.locator('#url-notice');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('λ');
  await expect(notice).toContainText('“1e9”');
  await expect(notice).not.toContainText('the link as a whole');
  await expect(page.locator('#param-h1')).toHaveValue('0.3');
  await expect(page.locator('#param-mu')).toHaveValue('3');
  await expect(page.locator('#param-lambda')).toHaveValue('100');
  expectAgreement(await readouts(page), native(0.1, { h1: 0.3, h2: 0.1, mu: 3 }));
});

test('a refused link tried value by value keeps "same friction" when both frictions agree', async ({ page }) => {
  await open(page, '#h1=0.3&h2=0.3&same-h=1&lambda=1e9');
  await expect(page.locator('#url-notice')).toContainText('λ');
  await expect(page.locator('#param-h1')).toHaveValue('0.3');
  await expect(page.locator('#param-h2')).toHaveValue('0.3');
  await expect(page.locator('#param-same-h')).toBeChecked();
});

test('the curves CSV names the state the curves are of, while newer ones are computed', async ({ page }) => {
  // The integrator's "both" draws Newmark's curves too, whose cost grows with λ (the exact
  // ones' does not).
  await open(page, '#omega-min=0.01&mu=0.5&method=both');
  await sweepDone(page);
  // λ = 3000 here makes the next sweep take a second or more: the curves shown are still
  // λ = 100's for a while (on a busy machine the new coarse ones may be in by the click).
  await page.evaluate(() => window.vibromotor.applyState({ ...window.vibromotor.state, lambda: 3000 }, ['lambda']));
  await expect(page.locator('#sweep-text')).toContainText('computing the coarse curves');
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sweep-csv').click()]);
  const text = readFileSync(await download.path(), 'utf8');
  // Whichever curves were saved, the header says what they are of: a row checked natively at
  // the header's λ.
  const lambda = Number(/[#&]lambda=([^&]+)/.exec(text)[1]);
  const rows = text.trimEnd().split('\n').filter((l) => !l.startsWith('#'));
  const header = rows[0].split(',');
  expect(header.slice(0, 2)).toEqual(['model', 'method']);
  // Near the resonance (ω ≈ 1), where η depends on λ; a row of each method.
  for (const method of ['newmark', 'exact']) {
    const row = rows
      .slice(1)
      .map((r) => r.split(','))
      .filter((r) => r[1] === method)
      .reduce((a, b) => (Math.abs(Math.log(Number(b[header.indexOf('omega')]))) < Math.abs(Math.log(Number(a[header.indexOf('omega')]))) ? b : a));
    expectCurvePoint(Number(row[header.indexOf('omega')]), Number(row[header.indexOf('eta')]), { mu: 0.5, lambda, method }, `${method}: `);
  }
});

test('a link pasted into the open page, and Back, are followed', async ({ page }) => {
  await open(page);
  await page.evaluate(() => (location.hash = '#omega=3&mu=2.5'));
  await expect(page.locator('#param-omega')).toHaveValue('3');
  await expect(page.locator('#param-mu')).toHaveValue('2.5');
  expectAgreement(await readouts(page), native(3, { mu: 2.5 }));
  await page.evaluate(() => (location.hash = '#omega=0.7'));
  await expect(page.locator('#param-omega')).toHaveValue('0.7');
  await expect(page.locator('#param-mu')).toHaveValue('2'); // a link sets what it holds, the rest is default
  await page.goBack();
  await expect(page.locator('#param-omega')).toHaveValue('3');
  expectAgreement(await readouts(page), native(3, { mu: 2.5 }));
});

test('curves that cannot be computed are cleared, not left standing under the new parameters', async ({ page }) => {
  // Newmark's curves (the integrator's "both"); the exact ones are computed at n₁ = 0 too.
  await open(page, '#method=both');
  await sweepDone(page);
  await expect(page.locator('#export-sweep-csv')).toBeEnabled();
  // n₁ = 0 (no spring) at the lowest ω of the curves needs more steps than a sweep's budget.
  await typeKeys(page, 'n1', '0');
  await expect(page.locator('#warnings')).toContainText('The curves could not be computed', { timeout: 30_000 });
  await expect(page.locator('#box-eta')).toHaveAttribute('data-sweep-state', 'error');
  expect(await page.evaluate(() => window.vibromotor.curves)).toBeNull();
  await expect(page.locator('#export-sweep-csv')).toBeDisabled();
  // And they come back with parameters that work.
  await typeKeys(page, 'n1', '1');
  await sweepDone(page);
  await expect(page.locator('#export-sweep-csv')).toBeEnabled();
});

test('a run stopped by the step budget says so, rather than blame the period limit', async ({ page }) => {
  await open(page, '#h1=0&h2=0');
  const warnings = page.locator('#warnings');
  await expect(warnings).toContainText("within the page's step budget");
  await expect(warnings).not.toContainText('are allowed');
  await expect(page.locator('#out-periods')).toContainText('not steady');
});
