// The Map panel (issue 11): the map draws, coarse then refined; the cell under the pointer
// reads the native engine's `vibromotor map` cell; a click (and Enter on the keyboard cursor)
// sets the state and the read-outs follow the native engine; a drag of another slider
// recomputes the map; bad ranges are refused at their field and change nothing; the settings
// round-trip through the URL; a worker killed mid-map has its rows redone; CSV and PNG export.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { test, expect, open, readouts, native, expectAgreement, canvasInfo, close, cliPath, SHOTS } from './helpers.mjs';

/** The native CLI's map (JSON) of `spec` at `params` (the page's control names). */
function nativeMap(spec, params = {}) {
  const args = ['map', '--method', 'exact', '--format', 'json'];
  for (const k of ['x', 'y']) {
    const a = spec[k];
    args.push(`--${k}`, a.axis, `--${k}-min`, String(a.min), `--${k}-max`, String(a.max), `--${k}-points`, String(a.points));
    if (a.log) args.push(`--${k}-log`);
  }
  for (const [k, v] of Object.entries(params)) args.push(`--${k}`, String(v));
  return JSON.parse(execFileSync(cliPath(), args, { encoding: 'utf8', maxBuffer: 64 << 20 })).map;
}

/** Scrolls the map into view (it computes only while on screen) and waits for it to be done. */
async function mapDone(page, timeout = 60_000) {
  await page.locator('#map-canvas').scrollIntoViewIfNeeded();
  await expect(page.locator('#map-section')).toHaveAttribute('data-sweep-state', 'done', { timeout });
}

/** Records the maps the page reports (`vibromotor:map`), from now on. */
async function recordMaps(page) {
  await page.evaluate(() => {
    window.__maps = [];
    document.addEventListener('vibromotor:map', (e) => window.__maps.push({ stage: e.detail.stage, nx: e.detail.nx, ny: e.detail.ny, params: e.detail.request.params }));
  });
}

/** Moves the pointer to a fraction (fx, fy) of the map's cells; returns what #map-hover holds. */
async function hoverAt(page, fx, fy) {
  const placed = await page.evaluate(() => {
    const { placed } = window.vibromotor.map.drawn;
    const c = document.getElementById('map-canvas');
    const r = c.width / c.clientWidth;
    return { left: placed.left / r, top: placed.top / r, right: placed.right / r, bottom: placed.bottom / r };
  });
  const box = await page.locator('#map-canvas').boundingBox();
  await page.mouse.move(box.x + placed.left + fx * (placed.right - placed.left), box.y + placed.top + fy * (placed.bottom - placed.top));
  await expect(page.locator('#map-hover')).toHaveAttribute('data-eta', /./);
  return page.locator('#map-hover').evaluate((e) => ({ ...e.dataset }));
}

/** Asserts a hovered cell equals the native map's cell (i, j) to 1e-9. */
function expectCell(cell, map, what) {
  const [i, j] = [Number(cell.i), Number(cell.j)];
  const k = j * map.x.length + i;
  expect(Number(cell.x), `${what}: x`).toBe(map.x[i]);
  expect(Number(cell.y), `${what}: y`).toBe(map.y[j]);
  for (const f of ['mean_v2', 'a_n', 'a_v', 'eta']) {
    expect(close(Number(cell[f]), map[f][k], 1e-9), `${what}: ${f} = ${cell[f]} on the page, ${map[f][k]} natively at (${i}, ${j})`).toBe(true);
  }
  expect(close(Number(cell.energy_residual), map.energy_residual[k], 0, 1e-12), `${what}: energy residual`).toBe(true);
  expect(Number(cell.periods), `${what}: periods`).toBe(map.periods[k]);
  expect(cell.converged, `${what}: converged`).toBe(map.converged[k] ? '1' : '0');
}

const SMALL = '#map-x-points=40&map-y-points=30';
const SPEC = { x: { axis: 'omega', min: 0.1, max: 3, points: 40, log: false }, y: { axis: 'mu', min: 0.2, max: 10, points: 30, log: true } };

test('the map draws: a coarse map first, then the refined one, with the best cell in words', async ({ page }) => {
  await open(page, '#map-x-points=100&map-y-points=80');
  await recordMaps(page);
  const blank = await canvasInfo(page, 'map-canvas');
  await mapDone(page);
  const maps = await page.evaluate(() => window.__maps.map((m) => `${m.stage} ${m.nx}x${m.ny}`));
  expect(maps).toEqual(['coarse 24x24', 'refined 100x80']);
  const drawn = await canvasInfo(page, 'map-canvas');
  expect(drawn.digest).not.toBe(blank.digest);
  expect(drawn.inked, 'the cells are painted').toBeGreaterThan(0.3 * drawn.width * drawn.height);
  // The best cell the chart marks is the largest η of the map, and the button goes there.
  const best = await page.evaluate(() => {
    const { best, map } = window.vibromotor.map.drawn;
    return { best, most: Math.max(...map.values.eta.filter(Number.isFinite)), x: map.x[best.index % map.nx], y: map.y[Math.floor(best.index / map.nx)] };
  });
  expect(best.best.value).toBe(best.most);
  await page.locator('#map-best').click();
  await expect.poll(() => page.evaluate(() => [window.vibromotor.state.omega, window.vibromotor.state.mu])).toEqual([best.x, best.y]);
  await page.locator('#map-section').screenshot({ path: `${SHOTS}/map-desktop.png` });
});

test('hover reads the cell under the pointer, equal to the native map CLI\'s cells to 1e-9', async ({ page }) => {
  await open(page, SMALL);
  await mapDone(page);
  const native = nativeMap(SPEC);
  for (const [fx, fy] of [[0.02, 0.98], [0.5, 0.5], [0.13, 0.31], [0.97, 0.03]]) {
    const cell = await hoverAt(page, fx, fy);
    expectCell(cell, native, `ω × μ at (${fx}, ${fy})`);
    await expect(page.locator('#map-hover')).toContainText(`ω = `);
  }
  // Axes that are not ω take the state's ω; λ on a log axis, a load f₂ < 0 with both signs of η.
  await open(page, '#omega=0.5&f2=-0.002&map-x=a&map-x-min=0.1&map-x-max=1&map-x-points=12&map-x-log=0&map-y=lambda&map-y-min=10&map-y-max=1000&map-y-points=9&map-y-log=1');
  await mapDone(page);
  const other = nativeMap({ x: { axis: 'a', min: 0.1, max: 1, points: 12 }, y: { axis: 'lambda', min: 10, max: 1000, points: 9, log: true } }, { omega: 0.5, f2: -0.002 });
  for (const [fx, fy] of [[0.1, 0.9], [0.6, 0.2]]) expectCell(await hoverAt(page, fx, fy), other, `a × λ at (${fx}, ${fy})`);
});

test('a click sets the state to the cell, and the read-outs, curves and URL follow the native engine', async ({ page }) => {
  await open(page, SMALL);
  await mapDone(page);
  await recordMaps(page);
  const cell = await hoverAt(page, 0.62, 0.35);
  await page.mouse.down();
  await page.mouse.up();
  const [omega, mu] = [Number(cell.x), Number(cell.y)];
  await expect.poll(() => page.evaluate(() => [window.vibromotor.state.omega, window.vibromotor.state.mu])).toEqual([omega, mu]);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(omega, { mu }).a_v, 9);
  expectAgreement(await readouts(page), native(omega, { mu }));
  await expect(page.locator('#param-mu')).toHaveValue(String(mu));
  await expect.poll(() => page.evaluate(() => location.hash)).toContain(`mu=${mu}`);
  // The map's own two parameters changed: it is not recomputed (only its ring moves).
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.__maps.length)).toBe(0);
  // The keyboard: Tab to the map, move the cursor, Enter.
  await page.locator('#map-swap').focus();
  await page.keyboard.press('Tab');
  await expect(page.locator('#map-canvas')).toBeFocused();
  await expect(page.locator('.map-cursor')).toBeVisible();
  const start = await page.locator('#map-hover').evaluate((e) => ({ ...e.dataset }));
  expect([Number(start.x), Number(start.y)], 'the cursor starts at the state\'s cell').toEqual([omega, mu]);
  for (const key of ['ArrowLeft', 'ArrowLeft', 'ArrowLeft', 'ArrowDown']) await page.keyboard.press(key);
  const moved = await page.locator('#map-hover').evaluate((e) => ({ ...e.dataset }));
  expect([Number(moved.i), Number(moved.j)]).toEqual([Number(start.i) - 3, Number(start.j) - 1]);
  await expect(page.locator('#map-hover')).toContainText('press Enter');
  await page.keyboard.press('Enter');
  const [o2, m2] = [Number(moved.x), Number(moved.y)];
  await expect.poll(() => page.evaluate(() => [window.vibromotor.state.omega, window.vibromotor.state.mu])).toEqual([o2, m2]);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(o2, { mu: m2 }).a_v, 9);
  expectAgreement(await readouts(page), native(o2, { mu: m2 }));
});

test('with the exact integrator chosen, the read-outs after a click equal the clicked cell to 1e-9', async ({ page }) => {
  // A cell is computed by continuation along its row, the read-outs by a lone call: the same
  // steady state, to the steady-state tolerance.
  await open(page, `${SMALL}&method=exact`);
  await mapDone(page);
  for (const [fx, fy] of [[0.3, 0.7], [0.8, 0.2]]) {
    const cell = await hoverAt(page, fx, fy);
    await page.mouse.down();
    await page.mouse.up();
    await expect.poll(() => page.evaluate(() => window.vibromotor.state.omega)).toBe(Number(cell.x));
    await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(Number(cell.a_v), 9);
    const shown = await readouts(page);
    for (const [id, f] of [['out-mean-v2', 'mean_v2'], ['out-a-n', 'a_n'], ['out-a-v', 'a_v'], ['out-eta', 'eta']]) {
      expect(close(shown[id], Number(cell[f]), 1e-9), `${id} = ${shown[id]}, the cell's ${f} = ${cell[f]}`).toBe(true);
    }
  }
});

test('a drag of another slider recomputes the map, coarse while dragging, refined at the end', async ({ page }) => {
  await open(page, '#map-x-points=60&map-y-points=50');
  await mapDone(page);
  const before = await canvasInfo(page, 'map-canvas');
  await recordMaps(page);
  const slider = page.locator('#slider-a');
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  await page.mouse.move(box.x + box.width * 0.17, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) {
    await page.mouse.move(box.x + box.width * (0.17 + 0.04 * k), box.y + box.height / 2);
    await page.waitForTimeout(60);
  }
  // While the pointer is down, only coarse maps come.
  await expect.poll(() => page.evaluate(() => window.__maps.length)).toBeGreaterThan(0);
  const during = await page.evaluate(() => window.__maps.map((m) => m.stage));
  expect(new Set(during), 'coarse while dragging').toEqual(new Set(['coarse']));
  await page.mouse.up();
  const a = await page.evaluate(() => window.vibromotor.state.a);
  expect(a).not.toBe(0.5);
  await expect.poll(() => page.evaluate(() => window.__maps.at(-1)), { timeout: 30_000 }).toMatchObject({ stage: 'refined', nx: 60, ny: 50, params: { a } });
  await expect(page.locator('#map-section')).toHaveAttribute('data-sweep-state', 'done');
  expect((await canvasInfo(page, 'map-canvas')).digest).not.toBe(before.digest);
  // The refined map is the native engine's at the new a.
  await page.locator('#map-canvas').scrollIntoViewIfNeeded();
  expectCell(await hoverAt(page, 0.3, 0.6), nativeMap({ ...SPEC, x: { ...SPEC.x, points: 60 }, y: { ...SPEC.y, points: 50 } }, { a }), `after the drag, a = ${a}`);
});

test('bad ranges are refused at their field: nothing applied, the map shown stays', async ({ page }) => {
  await open(page, SMALL);
  await mapDone(page);
  await recordMaps(page);
  const hash = await page.evaluate(() => location.hash);
  const pixels = await canvasInfo(page, 'map-canvas');
  const cases = [
    ['#map-y-min', '0', '#msg-map-y', 'a logarithmic y axis must stay above 0'],
    ['#map-x-max', '0.05', '#msg-map-x', 'must run from a smaller value to a larger one'],
    ['#map-x-points', '500', '#msg-map-x', 'x-points must be at most 400'],
    ['#map-y-points', '2.5', '#msg-map-y', 'must be a whole number'],
    ['#map-x-min', 'abc', '#msg-map-x', '“abc” is not a number'],
  ];
  for (const [field, text, msg, words] of cases) {
    await page.locator(field).fill(text);
    await page.locator(field).press('Enter');
    await expect(page.locator(msg)).toContainText(words);
    await expect(page.locator(msg)).toContainText('Nothing is applied');
    await expect(page.locator(field), 'the refused text stays, marked, while the field has the focus').toHaveValue(text);
    await expect(page.locator(field)).toHaveAttribute('aria-invalid', 'true');
    await page.locator(field).blur();
    await expect(page.locator(field), 'and gives way to the value in effect').not.toHaveValue(text);
  }
  // x = y, and a log axis through 0 (f₂ spans 0), from the selects and the checkbox.
  await page.locator('#map-x').selectOption('mu');
  await expect(page.locator('#msg-map-x')).toContainText('two different parameters');
  await expect(page.locator('#map-x')).toHaveValue('omega');
  await page.locator('#map-y').selectOption('f2');
  await expect(page.locator('#msg-map-y')).toHaveText('');
  // (A click, not check(): the checkbox is refused and does not stay checked.)
  await page.locator('#map-y-log').click();
  await expect(page.locator('#msg-map-y')).toContainText('logarithmic y axis must stay above 0');
  await expect(page.locator('#map-y-log')).not.toBeChecked();
  await page.locator('#map-y').selectOption('mu');
  await expect(page.locator('#map-y-log')).toBeChecked();
  await expect(page.locator('#map-section')).toHaveAttribute('data-sweep-state', 'done');
  // Back where it started: the refused edits applied nothing, so the hash and the map are the
  // ones from before (the f₂ axis in between was a good edit, undone).
  expect(await page.evaluate(() => location.hash)).toBe(hash);
  expect(await page.evaluate(() => window.vibromotor.state['map-y-min'])).toBe(0.2);
  await expect.poll(async () => (await canvasInfo(page, 'map-canvas')).digest).toBe(pixels.digest);
});

test('the map settings round-trip through the URL, a bad one is named, a reload keeps them', async ({ page }) => {
  const link = '#map-x=lambda&map-x-min=1&map-x-max=10000&map-x-points=20&map-x-log=1&map-y=h&map-y-min=0.02&map-y-max=0.5&map-y-points=15&map-y-log=1&map-quantity=mean_v2&map-contours=0&omega=1.2';
  await open(page, link);
  for (const [id, value] of [['map-x', 'lambda'], ['map-x-min', '1'], ['map-x-max', '10000'], ['map-x-points', '20'], ['map-y', 'h'], ['map-y-max', '0.5'], ['map-quantity', 'mean_v2']]) {
    await expect(page.locator(`#${id}`)).toHaveValue(value);
  }
  await expect(page.locator('#map-x-log')).toBeChecked();
  await expect(page.locator('#map-contours')).not.toBeChecked();
  await mapDone(page);
  const nat = nativeMap({ x: { axis: 'lambda', min: 1, max: 10000, points: 20, log: true }, y: { axis: 'h', min: 0.02, max: 0.5, points: 15, log: true } }, { omega: 1.2 });
  expectCell(await hoverAt(page, 0.4, 0.4), nat, 'λ × h from a link');
  // An edit of the map goes into the URL; a reload brings it back.
  await page.locator('#map-quantity').selectOption('a_v');
  await page.locator('#map-y-points').fill('16');
  await page.locator('#map-y-points').press('Enter');
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('map-y-points=16');
  expect(await page.evaluate(() => location.hash)).toContain('map-quantity=a_v');
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', '1');
  await expect(page.locator('#map-y-points')).toHaveValue('16');
  await expect(page.locator('#map-quantity')).toHaveValue('a_v');
  // A link whose grid the engine refuses keeps the map's defaults, and says why.
  await open(page, '#map-y=mu&map-y-min=-1&map-y-log=0&mu=3');
  await expect(page.locator('#url-notice')).toContainText('mu must be > 0');
  await expect(page.locator('#map-y-min')).toHaveValue('0.2');
  expect(await page.evaluate(() => window.vibromotor.state.mu)).toBe(3);
});

test('a worker killed in the middle of a map: its rows are redone, the map completes and agrees', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page, '#map-x-points=200&map-y-points=200');
  await page.locator('#map-canvas').scrollIntoViewIfNeeded();
  await expect(page.locator('#map-status')).toContainText('computing the map', { timeout: 30_000 });
  const workers = await page.evaluate(() => {
    window.__workers = window.vibromotor.pool.slots.map((s) => s.worker);
    return window.__workers.length;
  });
  await page.workers()[0].evaluate(() => self.close());
  await expect(page.locator('#map-section')).toHaveAttribute('data-sweep-state', 'done', { timeout: 90_000 });
  const after = await page.evaluate(() => {
    const { pool, map } = window.vibromotor;
    const m = map.drawn.map;
    return { size: pool.slots.length, replaced: pool.slots.filter((s) => !window.__workers.includes(s.worker)).length, stage: m.stage, all: m.values.converged.every((c) => c === 1 || c === 0) };
  });
  expect(after).toEqual({ size: workers, replaced: 1, stage: 'refined', all: true });
  const nat = nativeMap({ x: { ...SPEC.x, points: 200 }, y: { ...SPEC.y, points: 200 } });
  for (const [fx, fy] of [[0.25, 0.25], [0.75, 0.75], [0.5, 0.1]]) expectCell(await hoverAt(page, fx, fy), nat, `after the kill at (${fx}, ${fy})`);
});

test('the map exports as CSV with the CLI\'s columns and as PNG', async ({ page }) => {
  await open(page, '#map-x-points=12&map-y-points=7');
  await mapDone(page);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.locator('#export-map-csv').click()]);
  expect(csv.suggestedFilename()).toBe('vibromotor-map.csv');
  const lines = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  const header = lines.findIndex((l) => !l.startsWith('#'));
  expect(lines.slice(0, header).join('\n')).toContain('state #omega=');
  expect(lines[header]).toBe('omega,mu,mean_v2,a_n,a_v,eta,energy_residual,periods,converged');
  const rows = lines.slice(header + 1);
  expect(rows).toHaveLength(12 * 7);
  const cli = execFileSync(cliPath(), ['map', '--method', 'exact', '--x', 'omega', '--x-min', '0.1', '--x-max', '3', '--x-points', '12', '--y', 'mu', '--y-min', '0.2', '--y-max', '10', '--y-points', '7', '--y-log'], { encoding: 'utf8' }).trim().split('\n');
  expect(cli[0]).toBe(lines[header]);
  rows.forEach((row, r) => {
    const [a, b] = [row.split(','), cli[r + 1].split(',')];
    a.forEach((v, c) => {
      const ok = c === 8 ? v === b[c] : c === 6 ? close(Number(v), Number(b[c]), 0, 1e-12) : close(Number(v), Number(b[c]), 1e-9);
      expect(ok, `row ${r} column ${c}: ${v} on the page, ${b[c]} natively`).toBe(true);
    });
  });
  const [png] = await Promise.all([page.waitForEvent('download'), page.locator('#png-map-canvas').click()]);
  expect(png.suggestedFilename()).toBe('vibromotor-map-canvas.png');
  expect(readFileSync(await png.path()).subarray(1, 4).toString()).toBe('PNG');
});

test('on a phone the map panel fits, draws and reads; in presentation mode it steps aside', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page, SMALL);
  await mapDone(page);
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  const info = await canvasInfo(page, 'map-canvas');
  expect(info.inked).toBeGreaterThan(0.3 * info.width * info.height);
  expectCell(await hoverAt(page, 0.5, 0.5), nativeMap(SPEC), 'on a phone');
  await page.locator('#map-section').screenshot({ path: `${SHOTS}/map-phone.png` });
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.locator('#presentation').click();
  await expect(page.locator('#map-section')).toBeHidden();
});
