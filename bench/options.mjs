/**
 * The benchmark scripts' command-line options: `--name value` pairs read off process.argv,
 * shared by run.mjs and count.mjs.
 */

/** The value after `--name` on the command line, or `fallback` where it is not given. */
export function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}
