// The design map of a real drive (issue 12): in SI the map is over the drive's quantities
// (f in Hz, m₂ in kg, …) with SI values; every cell equals the native `vibromotor map --units
// si` cell, a cell sets the drive, the design target marks the map and names its best cell,
// a switch of systems takes the map's ranges along, and a linear k axis is refused at its field;
// the curves export in SI too.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { test, expect, open, close, cliPath, typeInto, sweepDone, SHOTS } from './helpers.mjs';

/** The in-pipe robot preset (www/defs.js), as the CLI's flags, at rest. */
const PIPE = { m1: 0.05, m2: 0.15, k: 3160, c1: 1.26, c2: 2, clambda: 1260, F0: 0.3, F2: -0.05, freq: 40, u1: 0, u2: 0, v1: 0, v2: 0 };

/** The map the preset's state asks for: f 5–200 Hz (12 points) by m₂ 0.01–0.5 kg (7, log). */
const GRID = ['--x', 'freq', '--x-min', '5', '--x-max', '200', '--x-points', '12', '--y', 'm2', '--y-min', '0.01', '--y-max', '0.5', '--y-points', '7', '--y-log'];

/** The native CLI's SI map of the preset as CSV lines (header first). */
function nativeCsv() {
  const args = ['map', '--units', 'si', '--method', 'exact', ...GRID];
  for (const [k, v] of Object.entries(PIPE)) args.push(`--${k}`, String(v));
  return execFileSync(cliPath(), args, { encoding: 'utf8' }).trim().split('\n');
}

/** Opens the page on the in-pipe robot with a small map, scrolled to it, and waits for it. */
async function pipeMap(page) {
  await open(page, '#map-x-points=12&map-y-points=7');
  await page.click('#preset-pipe');
  await page.locator('#map-canvas').scrollIntoViewIfNeeded();
  await expect(page.locator('#map-section')).toHaveAttribute('data-sweep-state', 'done', { timeout: 60_000 });
}

test('in SI every map cell is the native engine’s SI cell, in the CLI’s SI columns', async ({ page }) => {
  await pipeMap(page);
  await expect(page.locator('#map-x option:checked')).toHaveText('f — excitation frequency (Hz)');
  await expect(page.locator('#map-y option:checked')).toHaveText('m₂ — driven body (kg)');
  await expect(page.locator('#map-quantity option[value="a_v"]')).toHaveText('P_in (input power, W)');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.locator('#export-map-csv').click()]);
  const lines = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  const header = lines.findIndex((l) => !l.startsWith('#'));
  expect(lines.slice(0, header).join('\n')).toContain('m1 = 0.05 kg');
  const cli = nativeCsv();
  expect(lines[header]).toBe(cli[0]);
  expect(lines[header]).toBe('freq,m2,speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged');
  const rows = lines.slice(header + 1);
  expect(rows).toHaveLength(12 * 7);
  rows.forEach((row, r) => {
    const [a, b] = [row.split(','), cli[r + 1].split(',')];
    a.forEach((v, c) => {
      // The coordinates exactly; the SI values to 1e-9; the residual absolutely; the rest as text.
      const ok = c < 2 ? Number(v) === Number(b[c]) : c < 7 ? close(Number(v), Number(b[c]), 1e-9, 1e-300) : c === 7 ? close(Number(v), Number(b[c]), 0, 1e-12) : v === b[c];
      expect(ok, `row ${r} column ${c}: ${v} on the page, ${b[c]} natively`).toBe(true);
    });
  });
});

test('in SI a cell reads in SI units and a click sets the drive to it', async ({ page }) => {
  await pipeMap(page);
  const placed = await page.evaluate(() => {
    const { placed } = window.vibromotor.map.drawn;
    const r = document.getElementById('map-canvas').width / document.getElementById('map-canvas').clientWidth;
    return { left: placed.left / r, top: placed.top / r, right: placed.right / r, bottom: placed.bottom / r };
  });
  const box = await page.locator('#map-canvas').boundingBox();
  const at = { x: box.x + placed.left + 0.3 * (placed.right - placed.left), y: box.y + placed.top + 0.4 * (placed.bottom - placed.top) };
  await page.mouse.move(at.x, at.y);
  const hover = page.locator('#map-hover');
  await expect(hover).toHaveAttribute('data-speed_m_s', /./);
  await expect(hover).toContainText(' Hz, m₂ = ');
  await expect(hover).toContainText(' kg: v̄₂ = ');
  await expect(hover).toContainText(' m/s, P = ');
  const cell = await hover.evaluate((e) => ({ ...e.dataset }));
  const cli = nativeCsv();
  const row = cli[1 + Number(cell.j) * 12 + Number(cell.i)].split(',').map(Number);
  expect(Number(cell.x)).toBe(row[0]);
  expect(Number(cell.y)).toBe(row[1]);
  expect(close(Number(cell.speed_m_s), row[2], 1e-9)).toBe(true);
  expect(close(Number(cell.input_power_w), row[5], 1e-9)).toBe(true);
  await page.mouse.click(at.x, at.y);
  await expect.poll(() => page.evaluate(() => [window.vibromotor.state.freq, window.vibromotor.state.m2])).toEqual([row[0], row[1]]);
  await expect(page.locator('#param-freq')).toHaveValue(String(row[0]));
});

test('a design target washes out the cells short of it and names the best cell that meets it', async ({ page }) => {
  await pipeMap(page);
  await expect(page.locator('#map-target')).toContainText('Set a required speed v*');
  const before = await page.evaluate(() => window.vibromotor.map.drawn.best?.index);
  await typeInto(page, 'target-speed', '0.03');
  await expect(page.locator('#map-target')).toContainText('Best cell for v* = 0.03000 m/s: f = ');
  // The best cell is, of the native cells reaching 0.03 m/s, the one of least input power.
  const cells = nativeCsv().slice(1).map((l) => l.split(',').map(Number));
  let best = -1;
  cells.forEach((c, k) => {
    if (c[2] >= 0.03 && (best < 0 || c[5] < cells[best][5])) best = k;
  });
  expect(best).toBeGreaterThanOrEqual(0);
  await expect.poll(() => page.evaluate(() => window.vibromotor.map.drawn.best?.index)).toBe(best);
  expect(best, 'the target picks another cell than the largest η').not.toBe(before);
  await expect(page.locator('#map-info')).toContainText('washed out');
  await page.locator('#map-section').screenshot({ path: resolve(SHOTS, 'units-map-target.png') });
  // Out of reach: said plainly, with the fastest cell.
  await typeInto(page, 'target-speed', '5');
  await expect(page.locator('#map-target')).toContainText('No cell of this map reaches v* = 5.000 m/s; the fastest cell is');
  // "Go to the best cell" goes to the target's cell.
  await typeInto(page, 'target-speed', '0.03');
  await expect(page.locator('#map-target')).toContainText('Best cell');
  await page.click('#map-best');
  await expect.poll(() => page.evaluate(() => window.vibromotor.state.freq)).toBe(cells[best][0]);
});

test('a switch of systems takes the map’s ranges along; SI refuses a linear k axis at its field', async ({ page }) => {
  await pipeMap(page);
  await page.selectOption('#units', 'paper');
  await expect(page.locator('#map-x')).toHaveValue('omega');
  await expect(page.locator('#map-y')).toHaveValue('mu');
  await expect.poll(() => page.evaluate(() => [window.vibromotor.state['map-x-min'], window.vibromotor.state['map-y-max']])).toEqual([5 * 2 * Math.PI, 0.5 / 0.05]);
  await page.selectOption('#units', 'si');
  await expect(page.locator('#map-x')).toHaveValue('freq');
  await expect(page.locator('#map-x-min')).toHaveValue('5');
  await expect(page.locator('#map-y-max')).toHaveValue('0.5');
  // The URL holds the SI map, and a reload restores it.
  const hash = await page.evaluate(() => location.hash);
  expect(hash).toContain('map-x=freq');
  // k: logarithmic by default; made linear, refused at its field, and nothing changes.
  await page.selectOption('#map-y', 'k');
  await expect(page.locator('#map-y-log')).toBeChecked();
  await page.locator('#map-y-log').click(); // refused: it stays checked
  await expect(page.locator('#msg-map-y')).toContainText('must be logarithmic');
  await expect(page.locator('#map-y-log')).toBeChecked();
  expect(await page.evaluate(() => window.vibromotor.state['map-y-log'])).toBe(true);
  await open(page, hash);
  await expect(page.locator('#map-x')).toHaveValue('freq');
  expect(await page.evaluate(() => window.vibromotor.state.units)).toBe('si');
});

test('in SI the curves export with the CLI’s SI columns, each row the native engine’s', async ({ page }) => {
  await open(page);
  await page.click('#preset-pipe');
  await sweepDone(page);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sweep-csv').click()]);
  const lines = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  const header = lines.findIndex((l) => !l.startsWith('#'));
  expect(lines.slice(0, header).join('\n')).toContain('against f (Hz), SI');
  expect(lines[header]).toBe('model,method,freq_hz,speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged');
  const rows = lines.slice(header + 1).map((l) => l.split(','));
  expect(rows.length).toBeGreaterThan(20);
  for (const r of [rows[0], rows[Math.floor(rows.length / 2)], rows.at(-1)]) {
    const args = ['characteristics', '--units', 'si', '--method', 'exact', '--format', 'json'];
    for (const [k, v] of Object.entries({ ...PIPE, freq: Number(r[2]) })) args.push(`--${k}`, String(v));
    const out = JSON.parse(execFileSync(cliPath(), args, { encoding: 'utf8' }));
    const c = Array.isArray(out) ? out[0] : out;
    ['speed_m_s', 'useful_work_j', 'power_w', 'input_power_w', 'eta'].forEach((f, k) => {
      expect(close(Number(r[3 + k]), c[f], 1e-9), `${f} at f = ${r[2]} Hz: ${r[3 + k]} on the page, ${c[f]} natively`).toBe(true);
    });
  }
});
