// Physical units (issue 12): the page in SI against the native engine's `characteristics
// --units si`, the unit labels, paper → SI → paper keeping the state, the URL round trip, bad
// input at its field, the drive presets and the design target. UPDATE_DOCS=1 also writes the
// README's screenshot docs/units.png.
import { execFileSync } from 'node:child_process';
import { resolve } from 'node:path';
import { test, expect, open, close, cliPath, sweepDone, typeInto, ROOT, SHOTS } from './helpers.mjs';

/** The SI read-outs and the field of `characteristics --units si` each shows. */
const SI_READOUTS = { 'out-speed': 'speed_m_s', 'out-power': 'power_w', 'out-input-power': 'input_power_w', 'out-eta': 'eta' };

/** A drive that is none of the presets: 80 g on 25 Hz, a 0.1 N load. */
const DRIVE = { m1: 0.08, m2: 0.3, k: 2000, c1: 0.9, c2: 1.5, clambda: 900, F0: 0.4, F2: -0.1, freq: 23 };

/** The native engine's SI characteristics of a drive (the page's control names) at its f. */
function nativeSi(drive, extra = {}) {
  const args = ['characteristics', '--units', 'si', '--format', 'json'];
  for (const [k, v] of Object.entries({ ...drive, ...extra })) args.push(`--${k}`, String(v));
  const out = JSON.parse(execFileSync(cliPath(), args, { encoding: 'utf8' }));
  return Array.isArray(out) ? out[0] : out;
}

/** The SI read-outs' full-precision values. */
async function siReadouts(page) {
  return page.evaluate((ids) => Object.fromEntries(ids.map((id) => [id, Number(document.getElementById(id).dataset.value)])), Object.keys(SI_READOUTS));
}

/** Switches the unit system with the select, and waits for the state to follow. */
async function switchTo(page, units) {
  await page.selectOption('#units', units);
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.units)).toBe(units);
}

/** Types a whole drive into its fields (each committed with Enter) and waits for the last. */
async function setDrive(page, drive) {
  for (const [k, v] of Object.entries(drive)) await typeInto(page, k, v);
  await expect.poll(() => page.evaluate((d) => Object.entries(d).every(([k, v]) => window.vibromotor.state[k] === v), drive)).toBe(true);
}

test('in SI a typed drive gives the native engine’s speed, powers and η, with the units shown', async ({ page }) => {
  await open(page);
  // From a real drive (the preset), so that no drive typed half-way costs the step budget.
  await page.click('#preset-pipe');
  await setDrive(page, { ...DRIVE, u1: 0, u2: 0, v1: 0, v2: 0 });
  const c = nativeSi(DRIVE, { u1: 0, u2: 0, v1: 0, v2: 0 });
  await expect.poll(async () => (await siReadouts(page))['out-speed']).not.toBeNaN();
  const shown = await siReadouts(page);
  for (const [id, field] of Object.entries(SI_READOUTS)) {
    expect(close(shown[id], c[field], 1e-9), `${id} = ${shown[id]} on the page, ${field} = ${c[field]} natively`).toBe(true);
  }
  // The units: on the controls, in the read-outs, and the paper's own controls out of sight.
  for (const [name, unit] of [['m1', 'kg'], ['m2', 'kg'], ['k', 'N/m'], ['c1', 'N·s/m'], ['c2', 'N·s/m'], ['clambda', 'N·s/m'], ['F0', 'N'], ['F2', 'N'], ['freq', 'Hz'], ['u1', 'm'], ['v2', 'm/s']]) {
    await expect(page.locator(`#ctl-${name} .unit`)).toHaveText(`(${unit})`);
    await expect(page.locator(`#param-${name}`)).toBeVisible();
  }
  await expect(page.locator('#out-speed')).toContainText('m/s');
  await expect(page.locator('#out-power')).toContainText('W');
  await expect(page.locator('#out-input-power')).toContainText('W');
  for (const name of ['mu', 'h1', 'omega', 'lambda']) await expect(page.locator(`#param-${name}`)).toBeHidden();
  await expect(page.locator('#out-a-n')).toBeHidden();
  await sweepDone(page);
  await page.screenshot({ path: resolve(SHOTS, 'units-si.png'), fullPage: false });
});

test('paper → SI → paper keeps the physical state, and the paper’s values exactly', async ({ page }) => {
  await open(page);
  await typeInto(page, 'mu', 3);
  await typeInto(page, 'omega', 0.7);
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.omega)).toBe(0.7);
  const paper = await page.evaluate(() => ({ ...window.vibromotor.state }));
  const eta = Number(await page.locator('#out-eta').getAttribute('data-value'));
  await switchTo(page, 'si');
  const si = await page.evaluate(() => ({ ...window.vibromotor.state }));
  // The same drive: m₂ = μ·m₁, f = ω/2π, and the same motion (η is the same number).
  expect(close(si.m2, 3 * si.m1, 1e-15)).toBe(true);
  expect(close(si.freq, 0.7 / (2 * Math.PI), 1e-15)).toBe(true);
  expect(si.mu).toBe(3);
  await expect.poll(async () => Number(await page.locator('#out-eta').getAttribute('data-value'))).toBe(eta);
  const speed = Number(await page.locator('#out-speed').getAttribute('data-value'));
  expect(speed).toBe(Number(await page.locator('#out-mean-v2').getAttribute('data-value')));
  await switchTo(page, 'paper');
  const back = await page.evaluate(() => ({ ...window.vibromotor.state }));
  for (const k of ['mu', 'h1', 'h2', 'n1', 'a', 'f2', 'lambda', 'omega', 'omega-min', 'omega-max', 'sameH', 'u1', 'v1']) expect(back[k], k).toBe(paper[k]);
  await expect(page.locator('#param-mu')).toHaveValue('3');
  await expect(page.locator('#param-m1')).toBeHidden();
  await expect.poll(async () => Number(await page.locator('#out-eta').getAttribute('data-value'))).toBe(eta);
  // The paper's URL names no SI field.
  expect(await page.evaluate(() => location.hash)).not.toMatch(/units=|m1=|freq=/);
});

test('the URL holds the system and the drive: a reload with it gives the same state and read-outs', async ({ page }) => {
  await open(page);
  await page.click('#preset-pipe');
  await setDrive(page, DRIVE);
  await typeInto(page, 'target-speed', 0.01);
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('target-speed=0.01');
  const hash = await page.evaluate(() => location.hash);
  expect(hash).toContain('units=si');
  expect(hash).not.toMatch(/[#&]mu=/);
  const before = await siReadouts(page);
  const state = await page.evaluate(() => window.vibromotor.state);
  const fresh = await page.context().newPage();
  await open(fresh, hash);
  await expect(fresh.locator('#units')).toHaveValue('si');
  await expect(fresh.locator('#url-notice')).toBeHidden();
  const again = await fresh.evaluate(() => window.vibromotor.state);
  for (const k of [...Object.keys(DRIVE), 'units', 'target-speed', 'targetBy', 'freq-min', 'freq-max', 'mu', 'omega']) expect(again[k], k).toBe(state[k]);
  expect(await siReadouts(fresh)).toEqual(before);
  await fresh.close();
});

test('bad input in SI: a message at the field naming the quantity and its unit; nothing applied', async ({ page }) => {
  await open(page);
  await page.click('#preset-pipe');
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.units)).toBe('si');
  const before = await page.evaluate(() => ({ ...window.vibromotor.state }));
  const cases = [
    ['m1', '0', /m1 must be > 0 kg, got 0/],
    ['m2', '-1', /m2 must be > 0 kg, got -1/],
    ['k', '-5', /k must be ≥ 0 N\/m, got -5/],
    ['c2', '-0.1', /c2 must be ≥ 0 N·s\/m/],
    ['clambda', '-1', /clambda must be ≥ 0 N·s\/m/],
    ['freq', '0', /f must be > 0 Hz, got 0/],
    ['F0', 'abc', /F₀ \(N\).*“abc” is not a number/],
  ];
  for (const [name, text, message] of cases) {
    await typeInto(page, name, text);
    await expect(page.locator(`#msg-${name}`)).toHaveText(message);
    await expect(page.locator(`#ctl-${name}`)).toHaveClass(/invalid/);
    await expect(page.locator(`#param-${name}`)).toHaveValue(text); // kept to be corrected
    await page.keyboard.press('Escape');
    const now = await page.evaluate(() => ({ ...window.vibromotor.state }));
    for (const k of ['m1', 'm2', 'k', 'c1', 'c2', 'clambda', 'F0', 'F2', 'freq', 'mu', 'omega']) expect(now[k], `${k} after ${name} = ${text}`).toBe(before[k]);
  }
  await expect(page.locator('#param-m1')).toHaveValue(String(before.m1));
});

test('the drive presets and the design target: the best frequency meets it natively, and a target out of reach is said plainly', async ({ page }) => {
  await open(page);
  await page.click('#preset-capsule');
  await expect(page.locator('#units-note')).toContainText('Capsule robot');
  await page.click('#preset-pipe');
  await expect(page.locator('#units-note')).toContainText('In-pipe robot');
  await expect(page.locator('#units')).toHaveValue('si');
  const s = await page.evaluate(() => window.vibromotor.state);
  expect([s.m1, s.m2, s.freq]).toEqual([0.05, 0.15, 40]);
  await typeInto(page, 'target-speed', 0.02);
  await sweepDone(page);
  const result = page.locator('#target-result');
  await expect(result).toHaveAttribute('data-met', 'true');
  await expect(result).toContainText('Best frequency f =');
  await expect(result).not.toContainText('coarse');
  const freq = Number(await result.getAttribute('data-freq'));
  expect(freq).toBeGreaterThan(5);
  expect(freq).toBeLessThan(200);
  // The curves are the exact method's: at the frequency named the drive does reach 0.02 m/s.
  const drive = { m1: 0.05, m2: 0.15, k: 3160, c1: 1.26, c2: 2, clambda: 1260, F0: 0.3, F2: -0.05, u1: 0, u2: 0, v1: 0, v2: 0 };
  const c = nativeSi(drive, { freq, method: 'exact' });
  expect(c.speed_m_s).toBeGreaterThanOrEqual(0.02);
  // "Go to" sets f to it; the read-outs there are the native engine's.
  await page.click('#target-go');
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.freq)).toBe(freq);
  // The load of the target is F₂: a load of 0.1 N makes F₂ = −0.1 N.
  await typeInto(page, 'target-load', 0.1);
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.F2)).toBe(-0.1);
  await expect(page.locator('#param-F2')).toHaveValue('-0.1');
  await typeInto(page, 'target-speed', 5);
  await sweepDone(page);
  await expect(result).toHaveAttribute('data-met', 'false');
  await expect(result).toContainText('No frequency from 5 to 200 Hz reaches 5 m/s');
  await expect(page.locator('#target-go')).toBeHidden();
});

test('SI at 1280 × 720 and in the presentation mode', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await open(page);
  await page.click('#preset-pipe');
  await typeInto(page, 'target-speed', 0.02);
  await sweepDone(page);
  await expect(page.locator('#target-result')).toHaveAttribute('data-met', 'true');
  await page.screenshot({ path: resolve(SHOTS, 'units-1280.png') });
  await page.evaluate(() => document.activeElement?.blur());
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: resolve(SHOTS, 'units-1280-top.png') });
  if (process.env.UPDATE_DOCS) {
    // The README's picture: the whole first screen of a desktop window, nothing focused.
    await page.setViewportSize({ width: 1400, height: 1100 });
    // The panel scrolled to the design target and its answer, the window to the top.
    await page.evaluate(() => {
      document.activeElement?.blur();
      window.scrollTo(0, 0);
      const r = document.getElementById('target-result').getBoundingClientRect();
      document.getElementById('controls').scrollTop += r.bottom - innerHeight + 16;
    });
    await page.screenshot({ path: resolve(ROOT, 'docs/units.png') });
    await page.setViewportSize({ width: 1280, height: 720 });
  }
  await page.click('#presentation');
  await expect(page.locator('#param-freq')).toBeVisible();
  await expect(page.locator('#out-speed')).toBeVisible();
  await page.screenshot({ path: resolve(SHOTS, 'units-presentation.png') });
});
