/**
 * Where the engine and the sweep workers come from: the files beside the page, or the copies
 * the single-file build inlines (globalThis.VIBROMOTOR_EMBED = { wasm: base64, worker: script }).
 * The engine is compiled once here and the module handed to the page's instance and to every
 * worker, so the .wasm is fetched and compiled once, and the single file needs no URL for it.
 */

/** An error that stops the start, with what happened and what to do (boot.js shows both). */
export function startError(what, todo) {
  const err = new Error(what);
  err.what = what;
  err.todo = todo;
  return err;
}

const REBUILD = 'rebuild the engine and serve the page: run npm start in the project folder and open http://localhost:8080/ (or npm run build, then serve dist/); or open vibromotor.html, the single-file page';

/** Bytes of a base64 text. */
export function fromBase64(text) {
  const raw = atob(text);
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
  return bytes;
}

/** The compiled engine: inlined, or fetched from www/pkg/. Throws a startError saying why not. */
export async function compileEngine() {
  const embed = globalThis.VIBROMOTOR_EMBED;
  let bytes;
  let where = 'The engine inlined in this page';
  if (embed) {
    bytes = fromBase64(embed.wasm);
  } else {
    const url = new URL('./pkg/vibromotor_bg.wasm', import.meta.url);
    where = 'The engine (www/pkg/vibromotor_bg.wasm)';
    let response;
    try {
      response = await fetch(url);
    } catch (e) {
      throw startError(`${where} could not be fetched: ${e.message}.`, REBUILD);
    }
    if (!response.ok) throw startError(`${where} is missing: the server answered HTTP ${response.status}.`, REBUILD);
    bytes = await response.arrayBuffer();
  }
  try {
    return await WebAssembly.compile(bytes);
  } catch (e) {
    throw startError(`${where} is damaged and does not compile: ${e.message}.`, REBUILD);
  }
}

/** The sweep workers' script: beside this module (a module worker), or the inlined one. */
export function workerOptions() {
  const embed = globalThis.VIBROMOTOR_EMBED;
  if (!embed) return {};
  const workerUrl = URL.createObjectURL(new Blob([embed.worker], { type: 'text/javascript' }));
  return { workerUrl, workerType: 'classic' };
}
