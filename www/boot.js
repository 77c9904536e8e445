/*
 * The page's first script, a classic one, so that it runs where a module cannot: a page opened
 * from disk (file://) may run classic scripts, but the browser refuses it every module. It
 * checks what the simulator needs, then loads main.js; whatever stops the start — no
 * WebAssembly, a page opened from disk, a module or the engine missing or broken — ends in a
 * visible message (#fatal, role=alert) that says what happened and what to do, never in a page
 * of "…" that answers nothing.
 *
 * The single-file build (dist/vibromotor.html) bundles this script with everything it loads,
 * and sets globalThis.VIBROMOTOR_EMBED (the engine and the worker inlined) before it.
 */
(function boot() {
  const RUN = 'run npm start in the project folder and open http://localhost:8080/';
  const SINGLE = 'open vibromotor.html instead (made by npm run build, in dist/ next to this page): it works opened from disk, offline';

  /** Shows what went wrong and what to do, in place of the page's dead controls. */
  function fatal(what, todo) {
    const box = document.getElementById('fatal');
    if (!box) return;
    const p = (text, cls) => {
      const node = document.createElement('p');
      node.textContent = text;
      if (cls) node.className = cls;
      return node;
    };
    box.replaceChildren(p('The simulator could not start.', 'fatal-title'), p(what), p(`What to do: ${todo}.`));
    box.hidden = false;
    document.body.dataset.fatal = '1';
  }

  if (typeof WebAssembly !== 'object' || typeof WebAssembly.instantiate !== 'function') {
    fatal('This browser does not run WebAssembly (or it is turned off), and the simulator’s engine is WebAssembly.', 'use a current Firefox, Chrome, Edge or Safari with WebAssembly enabled');
    return;
  }
  if (location.protocol === 'file:' && !globalThis.VIBROMOTOR_EMBED) {
    fatal('This page was opened from disk (a file:// address), and browsers do not let such a page load its modules and engine.', `${SINGLE}; or ${RUN}`);
    return;
  }
  import('./main.js')
    .then((page) => page.start())
    .catch((err) => {
      const what = err?.what ?? `A part of the page could not be loaded or run: ${err?.message ?? err}.`;
      fatal(what, err?.todo ?? `rebuild and serve it: ${RUN}; or ${SINGLE}`);
    });
})();
