/**
 * How every headless run here starts Debian's Chromium: the end-to-end tests, the benchmark and
 * the pool check share these, so a flag fixed for one is fixed for all.
 */

/** Debian's Chromium, or $CHROMIUM. */
export const CHROMIUM_PATH = process.env.CHROMIUM ?? '/usr/bin/chromium';

/** The flags TOOLCHAIN.md found to work here, and no network beyond loopback. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--headless',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  // Even with the flags above Chromium looks up Google's update and sync hosts; resolve
  // nothing but the loopback servers, so no traffic leaves this machine.
  '--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1',
];
