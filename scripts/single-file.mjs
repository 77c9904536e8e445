#!/usr/bin/env node
// The single-file page, dist/vibromotor.html: index.html with the styles, every module, the
// wasm engine (base64) and the sweep worker's script inlined, so that it works opened from
// disk (file://), offline, by a double-click — where a browser refuses a page its modules.
//
//   node scripts/single-file.mjs [--out dist/vibromotor.html]   (after the wasm is in www/pkg)
//
// esbuild bundles boot.js (which loads main.js and all it imports) and sweep-worker.js into
// one classic script each. The page reads the engine and the worker from
// globalThis.VIBROMOTOR_EMBED (www/assets.js): the engine is compiled once and handed to the
// page's instance and to the workers, whose script runs from a Blob URL.
import { build } from 'esbuild';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const at = process.argv.indexOf('--out');
const out = resolve(root, at > 0 ? process.argv[at + 1] : 'dist/vibromotor.html');

/** One entry bundled into a single classic script (text). */
async function bundle(entry) {
  const result = await build({
    entryPoints: [resolve(root, entry)],
    bundle: true,
    format: 'iife',
    target: 'es2022',
    minify: true,
    write: false,
    legalComments: 'none',
    // The wasm-bindgen glue and the pool name files next to themselves with import.meta.url,
    // which a classic script lacks; those paths are only taken without an inlined engine.
    logOverride: { 'empty-import-meta': 'silent' },
  });
  return result.outputFiles[0].text;
}

/** Script text made safe inside <script>…</script>: no "</script" or "<!--" can end it early. */
function inScript(text) {
  return text.replace(/<\/(script)/gi, '<\\/$1').replace(/<!--/g, '<\\!--');
}

const worker = await bundle('www/sweep-worker.js');
const page = await bundle('www/boot.js');
const wasm = readFileSync(resolve(root, 'www/pkg/vibromotor_bg.wasm')).toString('base64');
const css = readFileSync(resolve(root, 'www/style.css'), 'utf8');
let html = readFileSync(resolve(root, 'index.html'), 'utf8');

/** Replaces `from` in the page, which must be there once (a function: no `$` patterns). */
function swap(from, to) {
  if (html.split(from).length !== 2) throw new Error(`single-file: index.html must hold ${JSON.stringify(from)} exactly once`);
  html = html.replace(from, () => to);
}
swap('<link rel="stylesheet" href="www/style.css">', `<style>\n${css.replace(/<\/style/gi, '<\\/style')}</style>`);
swap('<script src="www/boot.js" defer></script>\n', '');
// At the end of the body, where boot.js (deferred in index.html) finds the document parsed.
const embed = `globalThis.VIBROMOTOR_EMBED = ${JSON.stringify({ wasm, worker })};`;
swap('</body>', `<script>${inScript(embed)}</script>\n<script>${inScript(page)}</script>\n</body>`);

// Nothing may still point at a file beside the page: the single file has none.
const left = [...html.matchAll(/\s(?:src|href)="(?!data:|#|https?:)([^"]+)"/g)].map((m) => m[1]);
if (left.length) throw new Error(`single-file: still refers to ${left.join(', ')}`);

mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, html);
console.log(`single-file: ${out} (${Math.round(html.length / 1024)} KiB: engine ${Math.round(wasm.length / 1024)} KiB base64, page ${Math.round(page.length / 1024)} KiB, worker ${Math.round(worker.length / 1024)} KiB)`);
