// Every slider and numeric field changes what it should: its partner control, the URL hash,
// the read-outs, and the pixels of the charts that depend on it.
import { test, expect, open, readouts, readoutsChange, canvasInfo, canvasChanges, sweepDone, native, expectAgreement, typeInto } from './helpers.mjs';

const HISTORY = ['chart-u1', 'chart-u2', 'chart-v1', 'chart-v2', 'chart-w', 'chart-phase'];
const CURVES = ['chart-eta', 'chart-mean-v2', 'chart-a-n', 'chart-a-v'];

// What each control must change. readouts: the characteristics at ω; history: the time-history
// charts; curves: the characteristic curves (recomputed by the workers). Initial conditions
// change the transient only (the steady state forgets them), the number of periods only the
// length of the history, the ω range only the curves. `delta`: slider positions to move (of 1000).
const EFFECTS = {
  omega: { readouts: true, history: true, curves: true, delta: 120 },
  a: { readouts: true, history: true, curves: true, delta: 100 },
  n1: { readouts: true, history: true, curves: true, delta: 60 },
  h1: { readouts: true, history: true, curves: true, delta: 60 },
  mu: { readouts: true, history: true, curves: true, delta: 60 },
  h2: { readouts: true, history: true, curves: true, delta: -60 },
  f2: { readouts: true, history: true, curves: true, delta: 100 },
  lambda: { readouts: true, history: true, curves: true, delta: -150 },
  u1: { history: true, delta: 100 },
  // u2 has no spring: its initial value only shifts u2 and moves nothing else.
  u2: { history: ['chart-u2'], delta: 100 },
  v1: { history: true, delta: 100 },
  v2: { history: true, delta: -100 },
  periods: { history: true, delta: -100 },
  'omega-min': { curves: true, delta: 100 },
  'omega-max': { curves: true, delta: -100 },
  'omega-points': { curves: true, delta: -150 },
};

test('every control of the panel is covered by these tests', async ({ page }) => {
  await open(page);
  const sliders = await page.locator('#controls input[type=range]').evaluateAll((els) => els.map((e) => e.id.replace(/^slider-/, '')));
  const covered = new Set([...Object.keys(EFFECTS), 'dt', 'max-periods']);
  expect(sliders.filter((s) => !covered.has(s)), 'sliders without a test').toEqual([]);
  for (const name of sliders) await expect(page.locator(`#param-${name}`)).toHaveCount(1);
});

for (const [name, fx] of Object.entries(EFFECTS)) {
  test(`slider ${name} changes its field, the URL and ${['readouts', 'history', 'curves'].filter((k) => fx[k]).join(', ')}`, async ({ page }) => {
    await open(page);
    if (fx.curves) await sweepDone(page);
    const slider = page.locator(`#slider-${name}`);
    const field = page.locator(`#param-${name}`);
    await expect(slider).toBeEnabled();
    const fieldBefore = await field.inputValue();
    const hashBefore = await page.evaluate(() => location.hash);
    const outBefore = await readouts(page);
    const before = {};
    for (const id of [...HISTORY, ...CURVES]) before[id] = await canvasInfo(page, id);

    const pos = Number(await slider.inputValue());
    const target = Math.min(1000, Math.max(0, pos + fx.delta));
    expect(target).not.toBe(pos);
    await slider.fill(String(target)); // sets the value and fires input, as a drag does

    await expect(field).not.toHaveValue(fieldBefore);
    const value = Number(await field.inputValue());
    expect(Number.isFinite(value), `#param-${name} shows a number`).toBe(true);
    await expect.poll(() => page.evaluate(() => location.hash), { message: 'the URL hash follows' }).not.toBe(hashBefore);
    await expect.poll(() => page.evaluate((n) => new URLSearchParams(location.hash.slice(1)).get(n), name)).toBe(String(value));

    if (fx.readouts) await readoutsChange(page, outBefore, `read-outs change with ${name}`);
    if (fx.history) for (const id of fx.history === true ? HISTORY : fx.history) await canvasChanges(page, id, before[id]);
    if (Array.isArray(fx.history)) {
      // …and leaves the other history charts exactly as they were.
      for (const id of HISTORY.filter((id) => !fx.history.includes(id))) {
        expect((await canvasInfo(page, id)).digest, `#${id} after moving ${name}`).toBe(before[id].digest);
      }
    }
    if (fx.curves) {
      await sweepDone(page);
      for (const id of CURVES) await canvasChanges(page, id, before[id]);
    }
    if (!fx.readouts) {
      // Only the steady state is shown there; it does not depend on this control.
      const after = await readouts(page);
      for (const k of ['out-mean-v2', 'out-a-v', 'out-eta']) {
        expect(Math.abs(after[k] - outBefore[k]) / Math.abs(outBefore[k]), `${k} after moving ${name}`).toBeLessThan(1e-6);
      }
    }
  });
}

test('the keyboard moves the ω slider, and the read-outs follow the native engine', async ({ page }) => {
  await open(page);
  const before = await readouts(page);
  const slider = page.locator('#slider-omega');
  await slider.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await readoutsChange(page, before);
  const omega = Number(await page.locator('#param-omega').inputValue());
  expect(omega).toBeGreaterThan(0.1);
  expectAgreement(await readouts(page), native(omega));
});

test('typing in the numeric fields sets exactly the engine the CLI runs', async ({ page }) => {
  await open(page);
  const values = { omega: 0.7, mu: 3.5, h1: 0.2, n1: 1.3, a: 0.8, f2: -0.002, lambda: 250 };
  await page.locator('#param-same-h').uncheck();
  for (const [name, v] of Object.entries(values)) {
    const before = await readouts(page);
    await typeInto(page, name, v);
    await readoutsChange(page, before, `read-outs change after typing ${name} = ${v}`);
    await expect(page.locator(`#msg-${name}`)).toHaveText('');
  }
  const { omega, ...params } = values;
  expectAgreement(await readouts(page), native(omega, { ...params, h2: 0.1 }));
});

test('a manual time step: the dt field and slider take effect, and match the native engine', async ({ page }) => {
  await open(page);
  await expect(page.locator('#param-dt')).toBeDisabled();
  await page.locator('#param-dt-auto').uncheck();
  await expect(page.locator('#param-dt')).toBeEnabled();
  await typeInto(page, 'omega', 0.7);
  await expect.poll(async () => (await readouts(page))['out-mean-v2']).toBeCloseTo(native(0.7)['mean_v2'], 3);
  let before = await readouts(page);
  const u1 = await canvasInfo(page, 'chart-u1');
  await typeInto(page, 'dt', 0.004);
  await readoutsChange(page, before);
  expectAgreement(await readouts(page), native(0.7, { dt: 0.004 }));
  await canvasChanges(page, 'chart-u1', u1);
  before = await readouts(page);
  const slider = page.locator('#slider-dt');
  await slider.fill(String(Number(await slider.inputValue()) - 40));
  await readoutsChange(page, before);
  const dt = Number(await page.locator('#param-dt').inputValue());
  expect(dt).toBeLessThan(0.004);
  expectAgreement(await readouts(page), native(0.7, { dt }));
});

test('the model select switches to the ideal clutch and to both overlaid', async ({ page }) => {
  await open(page);
  await typeInto(page, 'omega', 0.5);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(0.5).a_v, 6);
  const penalty = await readouts(page);
  const curve = await canvasInfo(page, 'chart-eta');
  await page.locator('#param-model').selectOption('clutch');
  await readoutsChange(page, penalty);
  expectAgreement(await readouts(page), native(0.5, { model: 'clutch' }));
  await canvasChanges(page, 'chart-eta', curve);
  await page.locator('#param-model').selectOption('both');
  await expect(page.locator('#out-overlay')).toBeVisible();
  await expect(page.locator('#out-overlay')).toContainText('η');
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('model'))).toBe('both');
});

test('every numeric field moves its slider, updates the URL, and ↺ resets it', async ({ page }) => {
  await open(page);
  await page.locator('#param-dt-auto').uncheck();
  await page.locator('#param-same-h').uncheck();
  const names = await page.locator('#controls input[type=range]').evaluateAll((els) => els.map((e) => e.id.replace(/^slider-/, '')));
  expect(names.length).toBeGreaterThanOrEqual(16);
  const hashValue = async (name) => page.evaluate((n) => new URLSearchParams(location.hash.slice(1)).get(n), name);
  for (const name of names) {
    const slider = page.locator(`#slider-${name}`);
    const field = page.locator(`#param-${name}`);
    const original = await field.inputValue();
    const p0 = Number(await slider.inputValue());
    // A value the slider can show exactly: the one it gives at another position.
    const p1 = p0 > 500 ? p0 - 137 : p0 + 137;
    await slider.fill(String(p1));
    await expect(field).not.toHaveValue(original);
    const value = await field.inputValue();
    await page.locator(`#reset-${name}`).click();
    await expect(field, `↺ resets ${name}`).toHaveValue(original);
    await expect(slider).toHaveValue(String(p0));
    // Typing that value puts the slider where it gave it (to ±1 position: the field shows the
    // value rounded to 3 digits), and the value into the URL.
    await field.fill(value);
    await expect.poll(async () => Math.abs(Number(await slider.inputValue()) - p1), { message: `slider of ${name} follows its field` }).toBeLessThanOrEqual(1);
    await expect.poll(() => hashValue(name), { message: `URL holds ${name}` }).toBe(value);
    await expect(page.locator(`#msg-${name}`)).toHaveText('');
    await page.locator(`#reset-${name}`).click();
    await expect(field).toHaveValue(original);
  }
});
