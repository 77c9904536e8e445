// Shared pieces of the end-to-end tests: a `page` fixture that fails the test on any console
// error or uncaught exception, the native engine's numbers from the CLI, and canvas pixels.
import { test as base, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const SHOTS = resolve(ROOT, 'test-results/screenshots');
mkdirSync(SHOTS, { recursive: true });

/** The read-outs and the field of the characteristics each shows. */
export const READOUTS = {
  'out-mean-v2': 'mean_v2',
  'out-a-n': 'a_n',
  'out-a-v': 'a_v',
  'out-eta': 'eta',
  'out-periods': 'periods',
  'out-energy-residual': 'energy_residual',
};

/** The paper's parameters (13) and initial conditions (14), as the page's control names. */
export const PAPER = { mu: 2, h1: 0.1, h2: 0.1, n1: 1, a: 0.5, f2: 0.001, lambda: 100, u1: 0, u2: 0, v1: 0.05, v2: 0.15 };

export const test = base.extend({
  page: async ({ page }, use, testInfo) => {
    const errors = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
    });
    page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
    page.on('response', (r) => {
      if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) errors.push(`HTTP ${r.status()}: ${r.url()}`);
    });
    await use(page);
    expect(errors, `console errors during "${testInfo.title}"`).toEqual([]);
  },
});
export { expect };

/** Opens the page (with an optional hash) and waits for its first draw. */
export async function open(page, hash = '') {
  await page.goto(`index.html${hash}`);
  await expect(page.locator('body')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
}

/** Every read-out's full-precision value, as numbers. */
export async function readouts(page) {
  return page.evaluate((ids) => {
    const out = {};
    for (const id of ids) {
      const v = document.getElementById(id)?.dataset.value;
      out[id] = v === undefined ? null : Number(v);
    }
    return out;
  }, Object.keys(READOUTS));
}

/** Waits until the read-outs differ from `before` (they are written in the next frame). */
export async function readoutsChange(page, before, message) {
  await expect
    .poll(async () => JSON.stringify(await readouts(page)), { message: message ?? 'read-outs change' })
    .not.toBe(JSON.stringify(before));
  return readouts(page);
}

/** Path of the native CLI built by scripts/test.sh (cargo build --release --bin vibromotor). */
export function cliPath() {
  const p = process.env.VIBROMOTOR_CLI ?? resolve(ROOT, 'target/release/vibromotor');
  if (!existsSync(p)) throw new Error(`no native CLI at ${p}: run cargo build --release --bin vibromotor`);
  return p;
}

/** The native engine's characteristics at one ω, from `vibromotor characteristics … --format json`. */
export function native(omega, params = {}) {
  const args = ['characteristics', '--omega', String(omega), '--format', 'json'];
  for (const [k, v] of Object.entries(params)) args.push(`--${k}`, String(v));
  const out = JSON.parse(execFileSync(cliPath(), args, { encoding: 'utf8' }));
  return Array.isArray(out) ? out[0] : out;
}

/** The native engine's exact characteristics at one ω (`--method exact`). */
export function exact(omega, params = {}) {
  return native(omega, { ...params, method: 'exact' });
}

/**
 * Asserts a point of the curves, η at ω, equals the native engine's with `params`. The curves
 * are the exact method's unless `params.method` says 'newmark' (the integrator's "both"). An
 * exact point agrees to 1e-9; a Newmark sweep may start Newton from its neighbour, so there
 * agreement is to the steady-state tolerance (1e-6 relative) rather than to rounding.
 */
export function expectCurvePoint(omega, eta, params = {}, what = '') {
  const method = params.method ?? 'exact';
  const c = native(omega, { ...params, method });
  const tolerance = method === 'exact' ? 1e-9 : 1e-6;
  expect(Math.abs(eta - c.eta) / Math.abs(c.eta), `${what}η at ω = ${omega} ${JSON.stringify(params)}`).toBeLessThan(tolerance);
}

/**
 * Counts the engine's drawing calls of every Simulator (the page's and the curves' own), by
 * wrapping the methods on the class; returns the counts, read later in the page as
 * `window.__draws`.
 */
export async function countDraws(page) {
  await page.evaluate(() => {
    const proto = window.vibromotor.wasm.Simulator.prototype;
    window.__draws = { history: 0, phase: 0, curve: 0 };
    for (const [k, key] of [['draw_history', 'history'], ['draw_phase', 'phase'], ['draw_curve', 'curve']]) {
      const f = proto[k];
      proto[k] = function (...a) {
        window.__draws[key]++;
        return f.apply(this, a);
      };
    }
  });
}

/** |a − b| ≤ rel·max(|a|, |b|) + abs. */
export function close(a, b, rel, abs = 0) {
  return Math.abs(a - b) <= rel * Math.max(Math.abs(a), Math.abs(b)) + abs;
}

/** Asserts the page's read-outs equal the native engine's characteristics. */
export function expectAgreement(shown, c, rel = 1e-9) {
  for (const [id, field] of Object.entries(READOUTS)) {
    const ok =
      field === 'periods'
        ? shown[id] === c.periods
        : field === 'energy_residual'
          ? close(shown[id], c.energy_residual, 0, 1e-12)
          : close(shown[id], c[field], rel);
    expect(ok, `${id} = ${shown[id]} on the page, ${field} = ${c[field]} natively (ω = ${c.omega})`).toBe(true);
  }
}

/** A digest of a canvas's pixels (cheap to compare), and how many pixels are not background. */
export async function canvasInfo(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    if (!c || !c.width || !c.height) return { digest: 'missing', inked: 0, width: 0, height: 0 };
    // Copy through a 2d canvas so this works whatever context the chart uses.
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let h1 = 0x811c9dc5;
    let h2 = 0;
    const bg = [d[0], d[1], d[2], d[3]];
    let inked = 0;
    for (let i = 0; i < d.length; i += 4) {
      const px = (d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3];
      h1 = Math.imul(h1 ^ px, 16777619);
      h2 = (h2 + px * (i + 1)) % 2147483647;
      if (d[i] !== bg[0] || d[i + 1] !== bg[1] || d[i + 2] !== bg[2] || d[i + 3] !== bg[3]) inked++;
    }
    return { digest: `${h1 >>> 0}-${h2}`, inked, width: c.width, height: c.height };
  }, id);
}

/** Waits until a canvas's pixels differ from `before` (a digest from canvasInfo). */
export async function canvasChanges(page, id, before) {
  await expect
    .poll(async () => (await canvasInfo(page, id)).digest, { message: `pixels of #${id} change` })
    .not.toBe(before.digest);
}

/** Waits for the curves (the worker pool's sweep) to finish. */
export async function sweepDone(page, timeout = 60_000) {
  await expect(page.locator('#box-eta')).toHaveAttribute('data-sweep-state', 'done', { timeout });
}

/**
 * Types a value into a numeric field as a person would (select all, type) and commits it with
 * Enter, so it applies now rather than when the typing pauses (edit.js).
 */
export async function typeInto(page, name, text) {
  const field = page.locator(`#param-${name}`);
  await field.fill(String(text));
  await field.press('Enter');
}
