import { chromium } from 'playwright';
import { CHROMIUM_PATH, CHROMIUM_ARGS } from '../tests/chromium.mjs';
import { serve } from './serve.mjs';
const server = await serve('/work/main/dist');
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(`http://127.0.0.1:${server.address().port}/index.html#omega-min=0.01&mu=0.5`);
await page.waitForSelector('#box-eta[data-sweep-state="done"]', { timeout: 60000 });
for (const v of process.argv.slice(2)) {
await page.locator('#param-lambda').fill(v);
await page.waitForTimeout(300);
console.log(v, await page.evaluate(() => ({ lambda: window.vibromotor.state.lambda, s: document.querySelector('#box-eta').dataset.sweepState, text: document.querySelector('#sweep-text').textContent, msg: document.querySelector('#controls').innerText.split('\n').filter((l) => /Still|refused/.test(l)) })));
}
await browser.close(); server.close();
