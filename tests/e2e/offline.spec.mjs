// Opened from disk, and failing to start: the single file dist/vibromotor.html works from
// file:// with nothing but itself (engine, workers, curves and all); index.html from disk, a
// missing or broken engine, a browser without WebAssembly and one without JavaScript each get
// a message that says what happened and what to do — never a page of "…".
import { test as base } from '@playwright/test';
import { pathToFileURL } from 'node:url';
import { existsSync } from 'node:fs';
import { test, expect, readouts, native, expectAgreement, expectCurvePoint, canvasInfo, sweepDone, ROOT, SHOTS } from './helpers.mjs';

const CANVASES = ['chart-u1', 'chart-u2', 'chart-v1', 'chart-v2', 'chart-w', 'chart-phase', 'chart-eta', 'chart-mean-v2', 'chart-a-n', 'chart-a-v', 'schematic'];
const DIST = `${ROOT}/dist`;
const onlyDist = () => base.skip((process.env.E2E_DIR ?? 'dist') !== 'dist' || !existsSync(`${DIST}/vibromotor.html`), 'needs the dist/ build');

test('the single file opened from disk computes η and draws every chart, its workers included, offline', async ({ page, context }) => {
  onlyDist();
  // Offline: any request that is not the file itself, data: or blob: would fail the test.
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await context.setOffline(true);
  await page.goto(pathToFileURL(`${DIST}/vibromotor.html`).href);
  await expect(page.locator('body')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
  await expect(page.locator('#fatal')).toBeHidden();
  expectAgreement(await readouts(page), native(0.1));
  await sweepDone(page);
  // The curves came from Web Workers (from Blob URLs), not from the page's fallback.
  expect(await page.evaluate(() => window.vibromotor.curvesWhere)).toBe('workers');
  expect(page.workers().length).toBeGreaterThan(0);
  const { omega, eta } = await page.evaluate(() => {
    const c = window.vibromotor.curves;
    const k = Math.floor(c.omegas.length / 2);
    return { omega: c.omegas[k], eta: c.primary.eta[k] };
  });
  expectCurvePoint(omega, eta);
  for (const id of CANVASES) {
    const info = await canvasInfo(page, id);
    expect(info.inked, `#${id} is drawn`).toBeGreaterThan(0.01 * info.width * info.height);
  }
  const foreign = requests.filter((u) => !/^(file|data|blob):/.test(u));
  expect(foreign, 'requests besides the file itself').toEqual([]);
  await page.screenshot({ path: `${SHOTS}/single-file.png` });
});

/** Loads `url` and returns the page's #fatal text once it shows, and the page's errors. */
async function fatalOf(page, url) {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  const fatal = page.locator('#fatal');
  await expect(fatal).toBeVisible({ timeout: 20_000 });
  await expect(fatal).toHaveAttribute('role', 'alert');
  expect(await page.locator('body').getAttribute('data-ready')).toBeNull();
  return { text: await fatal.innerText(), errors };
}

base('index.html opened from disk says why it cannot start and what to open instead', async ({ page }) => {
  onlyDist();
  const { text, errors } = await fatalOf(page, pathToFileURL(`${DIST}/index.html`).href);
  expect(text).toContain('opened from disk');
  expect(text).toContain('vibromotor.html');
  expect(text).toContain('npm start');
  expect(errors).toEqual([]);
  await page.screenshot({ path: `${SHOTS}/fatal-file.png` });
});

base('a missing engine (HTTP 404 for the .wasm) shows the message, not a dead page', async ({ page }) => {
  await page.route('**/*.wasm', (route) => route.fulfill({ status: 404, body: 'not found' }));
  const { text } = await fatalOf(page, 'index.html');
  expect(text).toMatch(/The engine \(www\/pkg\/vibromotor_bg\.wasm\) is missing: the server answered HTTP 404/);
  // Nothing that would answer nothing is left to click.
  await expect(page.locator('#controls')).toBeHidden();
  await expect(page.locator('#preset-fig1')).toBeHidden();
  expect(text).toContain('npm start');
  expect(text).toContain('vibromotor.html');
  await page.screenshot({ path: `${SHOTS}/fatal-missing-wasm.png` });
});

base('a damaged engine says it does not compile', async ({ page }) => {
  await page.route('**/*.wasm', (route) => route.fulfill({ status: 200, contentType: 'application/wasm', body: Buffer.from('this is not wasm') }));
  const { text } = await fatalOf(page, 'index.html');
  expect(text).toMatch(/is damaged and does not compile/);
});

base('a missing wasm package (its JavaScript gone) is reported too', async ({ page }) => {
  await page.route('**/pkg/vibromotor.js', (route) => route.fulfill({ status: 404, body: 'not found' }));
  const { text } = await fatalOf(page, 'index.html');
  expect(text).toMatch(/could not be loaded/);
  expect(text).toContain('npm start');
});

base('a browser without WebAssembly is told so', async ({ page }) => {
  await page.addInitScript(() => delete globalThis.WebAssembly);
  const { text } = await fatalOf(page, 'index.html');
  expect(text).toContain('does not run WebAssembly');
});

base('without JavaScript the <noscript> message says the same', async ({ browser }) => {
  const context = await browser.newContext({ javaScriptEnabled: false });
  const page = await context.newPage();
  await page.goto('index.html');
  const note = page.locator('noscript .fatal, .fatal:has-text("needs JavaScript")');
  await expect(note.first()).toBeVisible();
  await expect(note.first()).toContainText('vibromotor.html');
  await context.close();
});
