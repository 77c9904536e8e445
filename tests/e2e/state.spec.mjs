// Presets, the URL hash, bad input and the CSV exports.
import { readFileSync } from 'node:fs';
import { test, expect, open, readouts, readoutsChange, native, exact, expectAgreement, sweepDone, typeInto, PAPER, SHOTS } from './helpers.mjs';

/** The values shown in the parameter fields. */
async function fields(page, names) {
  const out = {};
  for (const n of names) out[n] = Number(await page.locator(`#param-${n}`).inputValue());
  return out;
}

test('the presets set the paper\'s values (13)-(14), and ω = 0.1 / 3 for Fig. 1 / Fig. 2', async ({ page }) => {
  await open(page);
  const away = { mu: 4, h1: 0.3, n1: 1.5, a: 0.9, f2: 0.004, lambda: 40, u1: 0.2, u2: 1, v1: -0.1, v2: 0.3, omega: 0.8 };
  const messUp = async () => {
    for (const [k, v] of Object.entries(away)) await typeInto(page, k, v);
    await expect(page.locator('#param-omega')).toHaveValue('0.8');
    expect(await fields(page, Object.keys(PAPER))).not.toEqual(PAPER);
  };

  await messUp();
  // The page's own choices stay: a lecture's overlay of the clutch survives the presets.
  await page.locator('#param-model').selectOption('both');
  await page.locator('#param-window').selectOption('2');
  let before = await readouts(page);
  await page.locator('#preset-fig2').click();
  await expect(page.locator('#param-omega')).toHaveValue('3');
  await expect(page.locator('#param-model')).toHaveValue('both');
  await expect(page.locator('#param-window')).toHaveValue('2');
  expect(await fields(page, Object.keys(PAPER))).toEqual(PAPER);
  await readoutsChange(page, before);
  expectAgreement(await readouts(page), native(3));
  await sweepDone(page);
  await page.screenshot({ path: `${SHOTS}/page-fig2.png`, fullPage: true });

  await messUp();
  before = await readouts(page);
  await page.locator('#preset-fig1').click();
  await expect(page.locator('#param-omega')).toHaveValue('0.1');
  expect(await fields(page, Object.keys(PAPER))).toEqual(PAPER);
  await readoutsChange(page, before);
  expectAgreement(await readouts(page), native(0.1));
  await sweepDone(page);
  await page.screenshot({ path: `${SHOTS}/page-fig1.png`, fullPage: true });

  await messUp();
  before = await readouts(page);
  await page.locator('#preset-defaults').click();
  await expect.poll(() => fields(page, Object.keys(PAPER))).toEqual(PAPER);
  await readoutsChange(page, before);
  const omega = Number(await page.locator('#param-omega').inputValue());
  expectAgreement(await readouts(page), native(omega));
});

test('a burst of slider inputs rewrites the URL sparingly and ends on the last value', async ({ page }) => {
  await open(page);
  const { writes, ms } = await page.evaluate(async () => {
    window.__writes = 0;
    const replace = history.replaceState.bind(history);
    history.replaceState = (...args) => (window.__writes++, replace(...args));
    const el = document.querySelector('#slider-mu');
    const t0 = performance.now();
    for (let i = 1; i <= 30; i++) {
      el.value = String(400 + 10 * i);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise(requestAnimationFrame);
    }
    return { writes: window.__writes, ms: performance.now() - t0 };
  });
  // At most one rewrite per 250 ms, and one at the start.
  expect(writes, `${writes} rewrites in ${ms.toFixed(0)} ms of 30 inputs`).toBeLessThanOrEqual(2 + Math.ceil(ms / 250));
  expect(writes).toBeLessThan(30);
  const last = await page.locator('#param-mu').inputValue();
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('mu'))).toBe(last);
});

test('a reload right after a drag ends, or right after typing, restores the last value', async ({ page }) => {
  await open(page);
  // The workers have loaded their module and wasm once a sweep is done: a reload while they
  // still fetch them aborts those requests, which the fixture reports as errors. So each page
  // is let finish loading before the drag (or the typing) and the reload that follows it.
  await sweepDone(page);
  const dragged = await page.evaluate(async () => {
    const el = document.querySelector('#slider-mu');
    for (let i = 1; i <= 4; i++) {
      el.value = String(Number(el.value) + 40);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise(requestAnimationFrame);
    }
    el.dispatchEvent(new Event('change', { bubbles: true })); // the pointer is released
    return document.querySelector('#param-mu').value;
  });
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  await expect(page.locator('#param-mu')).toHaveValue(dragged);
  await sweepDone(page);

  await page.locator('#param-h1').fill('0.3'); // input events only, no change (no blur)
  await page.evaluate(() => new Promise(requestAnimationFrame));
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  await expect(page.locator('#param-h1')).toHaveValue('0.3');
  await sweepDone(page); // nor is this page closed while its workers still load
});

test('the URL hash holds the state: a reload of the link restores it exactly', async ({ page, context }) => {
  await open(page);
  await page.locator('#param-same-h').uncheck();
  const values = { omega: 1.3, mu: 3, h2: 0.15, f2: -0.002, v1: 0.2 };
  for (const [k, v] of Object.entries(values)) await typeInto(page, k, v);
  await page.locator('#param-model').selectOption('clutch');
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('model'))).toBe('clutch');
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('v1'))).toBe('0.2');
  const hash = await page.evaluate(() => location.hash);
  const shown = await readouts(page);
  expectAgreement(shown, native(1.3, { mu: 3, h2: 0.15, f2: -0.002, v1: 0.2, model: 'clutch' }));

  const other = await context.newPage();
  const errors = [];
  other.on('pageerror', (e) => errors.push(e.message));
  other.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await open(other, hash);
  expect(await fields(other, Object.keys(values))).toEqual(values);
  await expect(other.locator('#param-model')).toHaveValue('clutch');
  await expect(other.locator('#param-same-h')).not.toBeChecked();
  expect(await readouts(other)).toEqual(shown);
  expect(await other.evaluate(() => location.hash)).toBe(hash);
  await expect(other.locator('#url-notice')).toBeHidden();
  expect(errors).toEqual([]);
  await other.close();
});

test('a hand-written link sets the parameters; its bad fields are reported, the rest used', async ({ page }) => {
  await open(page, '#omega=0.7&mu=2.5&lambda=-3&h1=abc&bogus=1');
  await expect(page.locator('#param-omega')).toHaveValue('0.7');
  await expect(page.locator('#param-mu')).toHaveValue('2.5');
  const notice = page.locator('#url-notice');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('λ');
  await expect(notice).toContainText('abc');
  await expect(notice).toContainText('bogus');
  // λ = −3 and h1 = "abc" were refused, so the defaults stand in for them.
  await expect(page.locator('#param-lambda')).toHaveValue('100');
  await expect(page.locator('#param-h1')).toHaveValue('0.1');
  expectAgreement(await readouts(page), native(0.7, { mu: 2.5 }));
});

test('bad input shows a message at the field, changes nothing, and the page stays alive', async ({ page }) => {
  await open(page);
  const good = await readouts(page);
  const hash = await page.evaluate(() => location.hash);

  await typeInto(page, 'mu', '-1');
  const msg = page.locator('#msg-mu');
  await expect(msg).toHaveAttribute('role', 'alert');
  await expect(msg).toContainText('mu must be > 0, got -1'); // the engine's own message
  await expect(page.locator('#param-mu')).toHaveAttribute('aria-invalid', 'true');
  await page.screenshot({ path: `${SHOTS}/bad-input.png` });
  expect(await readouts(page)).toEqual(good);

  await typeInto(page, 'omega', 'fast');
  await expect(page.locator('#msg-omega')).toContainText('not a number');
  await typeInto(page, 'omega', '0');
  await expect(page.locator('#msg-omega')).not.toHaveText('');
  await typeInto(page, 'lambda', 'NaN');
  await expect(page.locator('#msg-lambda')).not.toHaveText('');
  await typeInto(page, 'omega-points', '2.5');
  await expect(page.locator('#msg-omega-points')).toContainText('whole number');
  // A request far over the step budget is refused with the engine's message, not a freeze.
  await typeInto(page, 'omega', '1e-7');
  await expect(page.locator('#msg-omega')).not.toHaveText('');
  expect(await readouts(page)).toEqual(good);
  expect(await page.evaluate(() => location.hash)).toBe(hash);
  await expect(page.locator('[role=alert]').filter({ hasText: /\S/ })).not.toHaveCount(0);

  // Still alive: good values take effect and the messages go.
  await typeInto(page, 'mu', '3');
  await typeInto(page, 'omega', '0.9');
  await typeInto(page, 'lambda', '100');
  await readoutsChange(page, good);
  await expect(msg).toHaveText('');
  await expect(page.locator('#msg-omega')).toHaveText('');
  expectAgreement(await readouts(page), native(0.9, { mu: 3 }));
  await expect(page.locator('#fatal')).toBeHidden();
});

test('the time-history CSV downloads with its header and one row per sample', async ({ page }) => {
  await open(page);
  await typeInto(page, 'omega', 3);
  await expect(page.locator('#param-omega')).toHaveValue('3');
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(3).a_v, 8);
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-history-csv').click()]);
  expect(download.suggestedFilename()).toMatch(/\.csv$/);
  const text = readFileSync(await download.path(), 'utf8');
  const lines = text.trimEnd().split('\n');
  const comments = lines.filter((l) => l.startsWith('#'));
  const rows = lines.filter((l) => !l.startsWith('#'));
  expect(comments.join('\n')).toContain('omega=3');
  expect(rows[0]).toBe('t,u1,u2,v1,v2,engaged');
  const samples = await page.evaluate(() => window.vibromotor.sim.history_series().length / 6);
  expect(comments.join('\n')).toMatch(new RegExp(`# ${samples} samples, one every \\d+ time step`));
  expect(samples).toBeGreaterThan(100);
  expect(rows.length - 1).toBe(samples);
  const data = rows.slice(1).map((r) => r.split(',').map(Number));
  for (const r of data) expect(r.length === 6 && r.every(Number.isFinite), `row ${r}`).toBe(true);
  for (let i = 1; i < data.length; i++) expect(data[i][0]).toBeGreaterThan(data[i - 1][0]);
  expect(data[0].slice(0, 5)).toEqual([0, PAPER.u1, PAPER.u2, PAPER.v1, PAPER.v2]);
  const periods = Number(await page.locator('#param-periods').inputValue());
  expect(data.at(-1)[0]).toBeCloseTo((periods * 2 * Math.PI) / 3, 6);
});

test('the curves CSV downloads with its header and one row per ω point and model', async ({ page }) => {
  await open(page);
  await typeInto(page, 'omega-points', 37);
  await page.locator('#param-model').selectOption('both');
  await expect.poll(() => page.evaluate(() => window.vibromotor.curves?.omegas.length)).toBe(37);
  await sweepDone(page);
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sweep-csv').click()]);
  const text = readFileSync(await download.path(), 'utf8');
  const rows = text.trimEnd().split('\n').filter((l) => !l.startsWith('#'));
  expect(text).toContain('37 points of omega, refined grid');
  const header = rows[0].split(',');
  expect(header.slice(0, 2)).toEqual(['model', 'method']);
  for (const f of ['omega', 'mean_v2', 'a_n', 'a_v', 'eta']) expect(header).toContain(f);
  expect(rows.length - 1).toBe(2 * 37);
  const col = (name) => header.indexOf(name);
  // The curves are the exact method's, for both models.
  const runs = new Set(rows.slice(1).map((r) => r.split(',').slice(0, 2).join(' ')));
  expect([...runs].sort()).toEqual(['clutch exact', 'penalty exact']);
  expect(text).toContain('runs: penalty model, exact; drawn on top: ideal clutch, exact');
  // A row carries the engine's numbers: one of each model against the native CLI's exact answer.
  for (const k of [1 + 10, 1 + 37 + 10]) {
    const row = rows[k].split(',');
    const omega = Number(row[col('omega')]);
    const c = exact(omega, { model: row[0] });
    for (const f of ['mean_v2', 'a_v', 'eta']) {
      expect(Math.abs(Number(row[col(f)]) - c[f]) / Math.abs(c[f]), `${row[0]}: ${f} at ω = ${omega}`).toBeLessThan(1e-9);
    }
  }
});
