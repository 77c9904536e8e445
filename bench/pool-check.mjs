/**
 * Runs the worker pool's functional checks (bench/pool-check.html) in headless Chromium and
 * prints one line per check and a closing "N passed, N failed"; exits 1 if any failed.
 * Needs the build in www/pkg (`npm run build`). Usage: node bench/pool-check.mjs
 */
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { serve } from './serve.mjs';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../tests/chromium.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const { chromium } = await import('playwright-core');
const server = await serve(ROOT);
const browser = await chromium.launch({
  executablePath: CHROMIUM_PATH,
  args: CHROMIUM_ARGS,
});
let checks = [];
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`http://127.0.0.1:${server.address().port}/bench/pool-check.html`);
  await page.waitForFunction(() => document.body && document.body.dataset.done === '1', null, { timeout: 120_000 });
  checks = await page.evaluate(() => window.checks);
  // An unhandled rejection (a cancelled job nobody awaited) would reach the console as an error.
  checks.push({ ok: errors.length === 0, text: `no uncaught page errors${errors.length ? `: ${errors.join('; ')}` : ''}` });
} finally {
  await browser.close();
  server.close();
}
for (const c of checks) console.log(`${c.ok ? 'ok  ' : 'FAIL'} ${c.text}`);
const failed = checks.filter((c) => !c.ok).length;
console.log(`${checks.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
