/**
 * Load-free figures for issue 10's speed-up: the instructions Node's V8 executes for one
 * SWEEP-120 through `sweep_packed` (the exact method from the initial conditions, the exact
 * method warm-started, Newmark's) and for one sweep of the plain-JS baseline, counted by
 * valgrind's callgrind, and their ratios.
 *
 *   node bench/count.mjs [--pkg www/pkg] [--sweeps 10]   (at least 5)
 *
 * Why: this machine's speed swings by 2× from minute to minute, and not alike for the baseline
 * and the engine, so the timed ratio of bench/run.mjs moves with the load (33–40× in four runs
 * of one evening). An instruction count does not: two counts of the same build agree to 0.5 %
 * (3 % warm-started). It is not a time (instructions differ in cost), so it stands beside the
 * timed figure and never replaces it; it tells whether a change made the engine do less.
 *
 * How: each figure is the difference of two runs, `sweeps + 1` sweeps and one, so that Node's
 * start-up, the module's compilation and the first, unoptimised sweep cancel. The wasm is
 * compiled by TurboFan only (`--no-liftoff`) and Node runs single-threaded, so that what is
 * counted does not depend on when a background compiler finishes. valgrind must be installed
 * (it is not a dependency of the project: without it the script says so and exits 0).
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { option } from './options.mjs';

const HERE = dirname(fileURLToPath(import.meta.url));
const CASES = {
  exact: { method: 'exact' },
  warm: { method: 'exact', warm_start: true },
  newmark: { method: 'newmark' },
};

/** One run inside valgrind: `sweeps` sweeps of `what` ('baseline' or a key of CASES). */
async function child(pkg, what, sweeps) {
  const { baselineSweep, PAPER, sweep120 } = await import(pathToFileURL(join(HERE, 'baseline.js')).href);
  const omegas = sweep120();
  if (what === 'baseline') {
    for (let i = 0; i < sweeps; i++) baselineSweep(PAPER, omegas);
    return;
  }
  const mod = await import(pathToFileURL(join(pkg, 'vibromotor.js')).href);
  mod.initSync({ module: readFileSync(join(pkg, 'vibromotor_bg.wasm')) });
  for (let i = 0; i < sweeps; i++) mod.sweep_packed(PAPER, CASES[what], omegas);
}

/** Instructions of one run of `sweeps` sweeps of `what`, as callgrind counts them. */
function instructions(pkg, what, sweeps) {
  const run = spawnSync(
    'valgrind',
    ['--tool=callgrind', '--callgrind-out-file=/dev/null', process.execPath, '--no-liftoff', '--single-threaded', fileURLToPath(import.meta.url), '--child', what, String(sweeps), '--pkg', pkg],
    { encoding: 'utf8' },
  );
  const m = /I\s+refs:\s+([\d,]+)/.exec(run.stderr ?? '');
  if (run.status !== 0 || !m) throw new Error(`valgrind on ${what} failed (exit ${run.status}): ${(run.stderr ?? '').slice(-400)}`);
  return Number(m[1].replaceAll(',', ''));
}

async function main() {
  const pkg = resolve(option('pkg', join(HERE, '..', 'www', 'pkg')));
  if (process.argv.includes('--child')) {
    const i = process.argv.indexOf('--child');
    await child(pkg, process.argv[i + 1], Number(process.argv[i + 2]));
    return;
  }
  const wasm = join(pkg, 'vibromotor_bg.wasm');
  if (!existsSync(wasm)) {
    console.log(`bench/count.mjs: no ${wasm}; build it first (npm run build)`);
    process.exitCode = 1;
    return;
  }
  try {
    execFileSync('valgrind', ['--version'], { stdio: 'ignore' });
  } catch {
    console.log('bench/count.mjs: valgrind is not installed; no instruction counts');
    return;
  }
  // At least five: the second sweep of a run counts some 12 % fewer instructions than those
  // after it (46 M against 52 M, measured), so one or two would understate a sweep.
  const sweeps = Math.max(5, Number(option('sweeps', 10)));
  const per = {};
  for (const what of ['exact', 'warm', 'newmark', 'baseline']) {
    // The baseline's sweep is some 30 times the engine's: one more is enough to count it.
    const n = what === 'baseline' ? 1 : sweeps;
    per[what] = (instructions(pkg, what, n + 1) - instructions(pkg, what, 1)) / n;
  }
  const m = (x) => `${(x / 1e6).toFixed(1)} M`;
  console.log(`\nInstructions per SWEEP-120 in Node ${process.version} (V8, TurboFan), valgrind's callgrind; ${wasm}: ${statSync(wasm).size.toLocaleString('en')} bytes`);
  console.log(`| figure | instructions | baseline ÷ this |`);
  console.log(`|---|---|---|`);
  console.log(`| plain-JS baseline (bench/baseline.js) | ${m(per.baseline)} | 1 |`);
  for (const [what, name] of [['exact', 'exact, `sweep_packed`, each ω from the initial conditions'], ['warm', 'exact, `warm_start`'], ['newmark', "Newmark's, `sweep_packed`"]]) {
    console.log(`| ${name} | ${m(per[what])} | ${(per.baseline / per[what]).toFixed(1)}× |`);
  }
  console.log('(a count, not a time: issue 10\'s target, ≥ 60×, is the timed ratio of bench/run.mjs)');
}

await main();
