// Architectural invariants and toolchain pins, checked on the source (node --test; no build).
// ARCHITECTURE.md states the invariants; TOOLCHAIN.md explains the pins.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { dependencyGraph, findCycle } from './rust-modules.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const read = (p) => readFileSync(join(ROOT, p), 'utf8');

/** Every .rs file under a directory of the repository. */
function rustFiles(dir) {
  const out = [];
  for (const name of readdirSync(join(ROOT, dir))) {
    const p = join(dir, name);
    if (statSync(join(ROOT, p)).isDirectory()) out.push(...rustFiles(p));
    else if (name.endsWith('.rs')) out.push(p);
  }
  return out;
}

/** Source without comments, so documentation may name what the code must not use. */
const code = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');

const WEB = ['crate/src/wasm/', 'crate/src/charts/'];

/** The crates of the browser, which only the bindings and the canvas backend may use. */
const BROWSER_CRATES = ['wasm_bindgen', 'js_sys', 'web_sys', 'plotters_canvas', 'serde_wasm_bindgen', 'console_error_panic_hook'];

/** The browser crates a Rust source (comments ignored) names. */
const browserCrates = (src) => BROWSER_CRATES.filter((c) => new RegExp(`\\b${c}\\b`).test(code(src)));

test('the physics modules never import wasm-bindgen, js-sys, web-sys or plotters', () => {
  const physics = rustFiles('crate/src').filter((p) => !WEB.some((w) => p.startsWith(w)) && !p.startsWith('crate/src/bin/'));
  assert.ok(physics.length >= 8, `found only ${physics.length} physics modules`);
  for (const p of physics) {
    const src = code(read(p));
    for (const web of [...BROWSER_CRATES, 'plotters', 'plotters_backend']) {
      assert.ok(!new RegExp(`\\b${web}\\b`).test(src), `${p} uses ${web}`);
    }
  }
});

test('the bindings and the canvas backend are compiled only for wasm32, the SVG backend only natively', () => {
  const lib = code(read('crate/src/lib.rs'));
  assert.match(lib, /#\[cfg\(target_arch = "wasm32"\)\]\s*pub mod wasm;/, 'lib.rs: mod wasm without the wasm32 gate');
  const charts = code(read('crate/src/charts/mod.rs'));
  assert.match(charts, /#\[cfg\(target_arch = "wasm32"\)\]\s*mod backend;/, 'charts/mod.rs: mod backend without the wasm32 gate');
  assert.match(charts, /#\[cfg\(not\(target_arch = "wasm32"\)\)\]\s*pub mod svg;/, 'charts/mod.rs: mod svg without the native gate');
});

test('the charts use no browser crate but in their wasm-only canvas backend', () => {
  const charts = rustFiles('crate/src/charts');
  assert.ok(charts.length >= 8, `found only ${charts.length} chart files`);
  assert.ok(browserCrates(read('crate/src/charts/backend.rs')).length > 0, 'the canvas backend names no browser crate: the check is broken');
  for (const p of charts.filter((f) => f !== 'crate/src/charts/backend.rs')) {
    assert.deepEqual(browserCrates(read(p)), [], `${p} uses the browser`);
  }
  // The check sees a use, and not a mention in a comment.
  assert.deepEqual(browserCrates('use web_sys::HtmlCanvasElement;\n// wasm_bindgen'), ['web_sys']);
});

test('JavaScript owns the render loop: no Rust code schedules frames or timers', () => {
  for (const p of rustFiles('crate/src')) {
    const src = code(read(p));
    for (const api of ['request_animation_frame', 'set_interval', 'set_timeout', 'Closure::']) {
      assert.ok(!src.includes(api), `${p} uses ${api}`);
    }
  }
  assert.match(read('www/render.js'), /requestAnimationFrame\(/);
});

test('wasm-bindgen is pinned with "=" to the version in Cargo.lock', () => {
  const pin = read('crate/Cargo.toml').match(/^wasm-bindgen\s*=\s*"=([0-9.]+)"/m);
  assert.ok(pin, 'crate/Cargo.toml must pin wasm-bindgen = "=X"');
  const locked = read('Cargo.lock').match(/name = "wasm-bindgen"\nversion = "([0-9.]+)"/);
  assert.ok(locked, 'Cargo.lock has no wasm-bindgen');
  assert.equal(locked[1], pin[1]);
});

/**
 * The packages whose install scripts may run, each for a reason checked by hand: an install
 * script is where a package would download something from outside the registry.
 * - binaryen: its script only marks the bundled wasm-opt executable.
 * - esbuild (the single-file build): its postinstall checks that the binary of the optional
 *   package @esbuild/linux-x64, which npm installs from the registry, is in place (and else
 *   fetches that same package from the registry); npm may leave it unapproved, and esbuild
 *   works regardless (TOOLCHAIN.md).
 */
const INSTALL_SCRIPTS_ALLOWED = ['binaryen', 'esbuild'];

test('npm dependencies download no browser and bring npm\'s wasm-opt', () => {
  const pkg = JSON.parse(read('package.json'));
  const deps = { ...pkg.dependencies, ...pkg.devDependencies };
  for (const bad of ['playwright', 'puppeteer', 'chromium', 'chromedriver']) assert.ok(!(bad in deps), `${bad} downloads a browser`);
  assert.match(deps.binaryen ?? '', /^\^?~?132\./, 'binaryen 132.x provides node_modules/.bin/wasm-opt');
  const lock = JSON.parse(read('package-lock.json'));
  for (const [path, entry] of Object.entries(lock.packages ?? {})) {
    if (entry.resolved) assert.match(entry.resolved, /^https:\/\/registry\.npmjs\.org\//, `${path} resolves outside the npm registry`);
    assert.ok(!entry.hasInstallScript || INSTALL_SCRIPTS_ALLOWED.some((name) => path.endsWith(`node_modules/${name}`)), `${path} runs an install script`);
  }
  for (const script of ['start', 'test', 'build']) assert.ok(pkg.scripts?.[script], `npm run ${script} is missing`);
});

test('the release build uses wasm-opt from node_modules, never a system one', () => {
  const lib = read('scripts/lib.sh');
  assert.match(lib, /export PATH="\$ROOT\/node_modules\/\.bin:/);
  assert.match(read('scripts/build.sh'), /check_wasm_opt/);
  assert.match(read('crate/Cargo.toml'), /\[package\.metadata\.wasm-pack\.profile\.release\]\s*\n(#.*\n)*wasm-opt = \[/);
});

/** The crates each dependency table of crate/Cargo.toml lists, by table name. */
function dependencyTables(toml) {
  const tables = {};
  let current = null;
  for (const line of toml.split('\n')) {
    const header = line.match(/^\[(.+)\]\s*$/);
    if (header) {
      current = /dependencies$/.test(header[1]) ? header[1] : null;
      if (current) tables[current] ??= [];
    } else if (current) {
      const dep = line.match(/^([A-Za-z0-9_-]+)\s*=/);
      if (dep) tables[current].push(dep[1].replace(/-/g, '_'));
    }
  }
  return tables;
}

test('native-only integration tests are gated off wasm32 (wasm-pack test compiles them all)', () => {
  const tables = dependencyTables(read('crate/Cargo.toml'));
  const native = `target.'cfg(not(target_arch = "wasm32"))'`;
  const wasm = `target.'cfg(target_arch = "wasm32")'`;
  const onWasm = new Set([...(tables.dependencies ?? []), ...(tables['dev-dependencies'] ?? []), ...(tables[`${wasm}.dependencies`] ?? []), ...(tables[`${wasm}.dev-dependencies`] ?? [])]);
  const nativeOnly = [...(tables[`${native}.dependencies`] ?? []), ...(tables[`${native}.dev-dependencies`] ?? [])].filter((d) => !onWasm.has(d));
  assert.ok(nativeOnly.length > 0, 'expected some native-only dependencies (clap, proptest, criterion)');
  for (const p of rustFiles('crate/tests')) {
    if (relative('crate/tests', p).includes('/')) continue; // modules of a test, not test targets
    const src = read(p);
    const uses = nativeOnly.filter((d) => new RegExp(`\\b${d}\\b`).test(code(src)));
    const gated = /^\s*#!\[cfg\(not\(target_arch = "wasm32"\)\)\]/m.test(src);
    assert.ok(!uses.length || gated, `${p} uses ${uses.join(', ')} (native-only) without #![cfg(not(target_arch = "wasm32"))]`);
  }
});

/** The crate's library sources (the CLI under src/bin is a crate of its own), relative to src/. */
function crateSources() {
  const out = {};
  for (const p of rustFiles('crate/src')) {
    const rel = relative('crate/src', p);
    if (!rel.startsWith('bin/')) out[rel] = read(p);
  }
  return out;
}

test('no two source files of the engine depend on each other, directly or round a cycle', () => {
  const graph = dependencyGraph(crateSources());
  assert.ok(graph.size >= 20, `found only ${graph.size} source files`);
  const edges = [...graph.values()].reduce((n, s) => n + s.size, 0);
  assert.ok(edges >= 40, `found only ${edges} dependencies: the reader is broken`);
  const cycle = findCycle(graph);
  assert.equal(cycle, null, `import cycle: ${cycle?.join(' → ')}`);
  // The layers: the model depends on nothing else of the crate, the integrators not on the
  // analysis, and no physics file on the bindings or the charts.
  for (const [file, deps] of graph) {
    for (const dep of deps) {
      if (file.startsWith('model/')) assert.ok(dep.startsWith('model/') || dep === 'math.rs', `${file} → ${dep}`);
      if (file.startsWith('integrators/')) assert.ok(!dep.startsWith('analysis/'), `${file} → ${dep}`);
      if (!WEB.some((w) => `crate/src/${file}`.startsWith(w))) assert.ok(!WEB.some((w) => `crate/src/${dep}`.startsWith(w)), `${file} → ${dep}`);
      // The charts sit below the bindings: drawn by them, never calling them.
      if (file.startsWith('charts/')) assert.ok(!dep.startsWith('wasm/'), `${file} → ${dep}`);
    }
  }
});

test('the cycle check finds a cycle, follows re-exports and ignores mod declarations', () => {
  const cyclic = dependencyGraph({
    'lib.rs': 'mod a;\nmod b;\npub use b::Thing;',
    'a.rs': 'use crate::Thing; // through the re-export, to b.rs\npub struct Other;',
    'b.rs': 'pub struct Thing;\nfn f() -> crate::a::Other { todo!() }',
  });
  assert.deepEqual([...cyclic.get('a.rs')], ['b.rs']);
  assert.deepEqual([...cyclic.get('lib.rs')], ['b.rs']);
  assert.deepEqual(new Set(findCycle(cyclic)), new Set(['a.rs', 'b.rs']));
  const tree = dependencyGraph({
    'lib.rs': 'mod m;',
    'm/mod.rs': 'mod x;\nmod y;\npub(crate) use y::Y;',
    'm/x.rs': 'use super::y::{self, Y as Why};\nconst S: &str = "crate::m::mod"; // crate::lib',
    'm/y.rs': 'pub struct Y;\n#[cfg(test)]\nmod tests;',
    'm/y/tests.rs': 'use super::*;',
  });
  assert.equal(findCycle(tree), null);
  assert.deepEqual([...tree.get('m/x.rs')], ['m/y.rs']);
  assert.deepEqual([...tree.get('m/y/tests.rs')], ['m/y.rs']);
  assert.deepEqual([...tree.get('m/y.rs')], []);
});
