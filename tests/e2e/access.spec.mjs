// Accessibility and calm input: axe-core finds nothing at desktop and phone widths; a phone
// scrolls only down; typing announces nothing before it is done; a refused value does not
// stay in its field; the focus ring stands out; rem sizes follow the reader's font size; the
// charts follow a change of pixel ratio; the animation honours reduced motion; a skip link.
import AxeBuilder from '@axe-core/playwright';
import { test, expect, open, readouts, native, expectAgreement, canvasInfo, canvasChanges, sweepDone, typeInto, SHOTS } from './helpers.mjs';

/** axe-core's violations on the page as it is, as readable lines. */
async function violations(page) {
  const { violations, passes } = await new AxeBuilder({ page }).analyze();
  // It looked: the contrast of the text among the rules it passed.
  expect(passes.map((p) => p.id)).toContain('color-contrast');
  return violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}`);
}

for (const [name, size] of [['desktop', { width: 1400, height: 1000 }], ['phone', { width: 390, height: 844 }]]) {
  test(`axe-core finds no violation at ${name} width, with a warning, a refused value and an experiment shown`, async ({ page }) => {
    await page.setViewportSize(size);
    await open(page);
    await sweepDone(page);
    expect(await violations(page), 'as loaded').toEqual([]);
    await page.locator('#exp-time-step').click(); // a warning with its fix, the experiment's text
    await expect(page.locator('#warnings')).toContainText('chatter bound');
    await typeInto(page, 'mu', '-1'); // a refused value, its message
    await expect(page.locator('#msg-mu')).not.toHaveText('');
    await sweepDone(page);
    expect(await violations(page), 'with a warning, a message and an experiment').toEqual([]);
    if (name === 'desktop') {
      await page.locator('#presentation').click();
      expect(await violations(page), 'in presentation mode').toEqual([]);
    }
  });
}

test('a phone (390 px): no horizontal scroll, the charts fit and are drawn, the controls work', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page);
  await sweepDone(page);
  expect(await page.evaluate(() => document.documentElement.scrollWidth), 'page width').toBeLessThanOrEqual(390);
  const boxes = await page.locator('canvas').evaluateAll((cs) => cs.map((c) => ({ id: c.id, ...c.getBoundingClientRect().toJSON() })));
  for (const b of boxes) {
    expect(b.left, `#${b.id} left`).toBeGreaterThanOrEqual(0);
    expect(b.right, `#${b.id} right`).toBeLessThanOrEqual(390);
  }
  for (const id of ['chart-eta', 'chart-u1', 'chart-phase', 'schematic']) {
    const info = await canvasInfo(page, id);
    expect(info.inked, `#${id} drawn`).toBeGreaterThan(0.01 * info.width * info.height);
    // Scrolled to, nothing lies over it (a panel that stuck to the top once covered them).
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    const top = await page.locator(`#${id}`).evaluate((c) => {
      const r = c.getBoundingClientRect();
      return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2)?.id;
    });
    expect(top, `what is seen at the middle of #${id}`).toBe(id);
  }
  // A slider and a field, as a thumb and a keyboard would use them; big enough to hit.
  const slider = page.locator('#slider-omega');
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  expect(box.width).toBeGreaterThan(150);
  const before = await readouts(page);
  await slider.fill('500');
  await expect.poll(async () => (await readouts(page))['out-eta']).not.toBe(before['out-eta']);
  await typeInto(page, 'omega', 3);
  await expect.poll(async () => (await readouts(page))['out-a-v']).toBeCloseTo(native(3).a_v, 9);
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  await page.screenshot({ path: `${SHOTS}/phone.png`, fullPage: true });
});

test('typing 1e-3 or -0.002 key by key announces nothing and runs nothing before it is done', async ({ page }) => {
  await open(page);
  await sweepDone(page);
  await page.evaluate(() => {
    window.__said = [];
    const watch = new MutationObserver(() => {
      for (const m of document.querySelectorAll('[role=alert]')) if (m.textContent.trim()) window.__said.push(m.textContent);
    });
    watch.observe(document.getElementById('controls'), { subtree: true, childList: true, characterData: true });
    window.__runs = 0;
    const run = window.vibromotor.engine.run.bind(window.vibromotor.engine);
    window.vibromotor.engine.run = (...a) => (window.__runs++, run(...a));
    window.__sweeps = 0;
    const start = window.vibromotor.pool.run.bind(window.vibromotor.pool);
    window.vibromotor.pool.run = (...a) => (window.__sweeps++, start(...a));
  });
  await page.locator('#param-same-h').uncheck();
  for (const [name, text, value] of [['h1', '1e-3', 0.001], ['f2', '-0.002', -0.002]]) {
    const field = page.locator(`#param-${name}`);
    await field.click();
    await field.press('Control+A');
    await page.evaluate(() => ((window.__runs = 0), (window.__sweeps = 0)));
    // Keys a tenth of a second apart: typing, not pausing (edit.js waits 600 ms).
    await field.pressSequentially(text, { delay: 100 });
    const during = await page.evaluate(() => ({ said: window.__said.length, runs: window.__runs, sweeps: window.__sweeps }));
    expect(during, `while typing ${text}`).toEqual({ said: 0, runs: 0, sweeps: 0 });
    // Then the pause applies it: one run, one sweep (its coarse and refined stages), no message.
    await expect.poll(() => page.evaluate((n) => window.vibromotor.state[n], name)).toBe(value);
    await sweepDone(page);
    const after = await page.evaluate(() => ({ said: window.__said.length, runs: window.__runs }));
    expect(after).toEqual({ said: 0, runs: 1 });
    await expect(field).toHaveValue(text);
  }
  const sweeps = await page.evaluate(() => window.__sweeps);
  expect(sweeps, 'the last value\'s coarse and refined sweeps, not one per keystroke').toBeLessThanOrEqual(2);
  expectAgreement(await readouts(page), native(0.1, { h1: 0.001, f2: -0.002 }));
});

test('a refused value is announced once and gives way to the value in effect when the field is left', async ({ page }) => {
  await open(page);
  const field = page.locator('#param-lambda');
  await field.fill('1e9');
  await field.press('Enter');
  const msg = page.locator('#msg-lambda');
  await expect(msg).toContainText('Still using 100.');
  await expect(field).toHaveValue('1e9');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  const writes = await msg.evaluate((m) => {
    window.__writes = 0;
    new MutationObserver(() => window.__writes++).observe(m, { childList: true, characterData: true, subtree: true });
    return true;
  });
  expect(writes).toBe(true);
  await page.keyboard.press('Tab');
  await expect(field).toHaveValue('100');
  await expect(field).toHaveAttribute('aria-invalid', 'false');
  await expect(msg).toContainText('1e9 is not applied'); // the message still says what was refused
  expect(await page.evaluate(() => window.__writes), 'leaving does not announce it again').toBe(0);
  expect(await page.evaluate(() => window.vibromotor.state.lambda)).toBe(100);
});

test('the focus ring has 3:1 contrast or more, and a skip link leads to the charts', async ({ page }) => {
  await open(page);
  await page.keyboard.press('Tab');
  const skip = page.locator('.skip-link');
  await expect(skip).toBeFocused();
  await expect(skip).toBeInViewport();
  const ring = await skip.evaluate((e) => getComputedStyle(e).outlineColor);
  const [r, g, b] = ring.match(/\d+/g).map(Number);
  const lin = (c) => ((c /= 255) <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
  const contrast = (1.05) / (0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b) + 0.05);
  expect(contrast, `focus ring ${ring} on white`).toBeGreaterThanOrEqual(3);
  await page.keyboard.press('Enter');
  await expect(page.locator('#h-curves')).toBeFocused();
  await expect(page.locator('#chart-eta')).toBeInViewport();
});

test('sizes are in rem: a larger default font size makes the text larger', async ({ page }) => {
  await open(page);
  const sizes = () => page.evaluate(() => [document.documentElement, document.querySelector('#ctl-mu .sym'), document.getElementById('out-eta')].map((e) => parseFloat(getComputedStyle(e).fontSize)));
  const normal = await sizes();
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Page.setFontSizes', { fontSizes: { standard: 24 } });
  await expect.poll(async () => (await sizes())[0]).toBeGreaterThan(normal[0] * 1.4);
  const large = await sizes();
  for (let i = 0; i < normal.length; i++) expect(large[i] / normal[i]).toBeCloseTo(24 / 16, 1);
});

test('the charts are refitted and redrawn when the device pixel ratio changes', async ({ page }) => {
  // A window moved to a denser screen: devicePixelRatio changes and the resolution media query
  // the page watches reports it (headless Chromium's emulation changes the ratio silently, so
  // the test plays the screen's part: the ratio, then the query's change event).
  await page.addInitScript(() => {
    const match = window.matchMedia.bind(window);
    window.__resolutionQueries = [];
    window.matchMedia = (q) => {
      const mql = match(q);
      if (q.includes('resolution')) window.__resolutionQueries.push(mql);
      return mql;
    };
  });
  await open(page);
  await sweepDone(page);
  const before = await canvasInfo(page, 'chart-eta');
  const css = await page.locator('#chart-eta').evaluate((c) => c.clientWidth);
  expect(before.width).toBe(css);
  await page.evaluate(() => {
    Object.defineProperty(window, 'devicePixelRatio', { configurable: true, get: () => 2 });
    window.__resolutionQueries.at(-1).dispatchEvent(new Event('change'));
  });
  await expect.poll(() => page.evaluate(() => document.getElementById('chart-eta').width)).toBe(2 * css);
  await canvasChanges(page, 'chart-eta', before);
  for (const id of ['chart-eta', 'chart-u1', 'schematic']) {
    const info = await canvasInfo(page, id);
    expect(info.width, `#${id} at the new ratio`).toBeGreaterThan(1.9 * (await page.locator(`#${id}`).evaluate((c) => c.clientWidth)));
    expect(info.inked, `#${id} drawn at the new ratio`).toBeGreaterThan(0.01 * info.width * info.height);
  }
  // And it goes on watching, at the new ratio.
  expect(await page.evaluate(() => window.__resolutionQueries.at(-1).media)).toContain('2dppx');
});

test('with reduced motion the playback shows still pictures, and ends instead of looping', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await open(page);
  await expect(page.locator('#anim-reduced-note')).toBeVisible();
  await page.locator('#anim-speed').selectOption('2');
  const drawn = await page.evaluate(() => {
    const s = window.vibromotor.schematic;
    window.__draws = 0;
    const draw = s.draw.bind(s);
    s.draw = () => (window.__draws++, draw());
    return s.reduced;
  });
  expect(drawn).toBe(true);
  await page.locator('#anim-play').click();
  await page.waitForTimeout(2000);
  // At most one picture per 400 ms (and one at the start); a smooth playback draws every frame.
  expect(await page.evaluate(() => window.__draws)).toBeLessThanOrEqual(2000 / 400 + 2);
  expect(await page.evaluate(() => window.vibromotor.schematic.t)).toBeGreaterThan(0);
  await expect(page.locator('#anim-play')).toHaveAttribute('aria-pressed', 'false', { timeout: 30_000 });
  const { t, end } = await page.evaluate(() => ({ t: window.vibromotor.schematic.t, end: window.vibromotor.schematic.data.tEnd }));
  expect(t).toBe(end);
});
