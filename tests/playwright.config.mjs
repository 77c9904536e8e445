// Playwright end-to-end tests of the page, in Debian's headless Chromium (no browser download:
// only @playwright/test / playwright-core, executablePath /usr/bin/chromium; TOOLCHAIN.md).
// They run against the release build in dist/ (scripts/build.sh), served over HTTP by
// scripts/serve.mjs, because a broken wasm-opt shows only in a real page load of that build.
//
//   npx playwright test -c tests/playwright.config.mjs      (after scripts/test.sh build)
//   E2E_DIR=. …   to test the repository root (www/pkg) instead of dist/
import { defineConfig } from '@playwright/test';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './chromium.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const port = Number(process.env.E2E_PORT ?? 8765);
const dir = process.env.E2E_DIR ?? 'dist';

export default defineConfig({
  testDir: 'e2e',
  outputDir: resolve(root, 'test-results/playwright'),
  timeout: 90_000,
  expect: { timeout: 20_000 },
  // Two cores: the page's sweep workers use them both, so one page at a time.
  workers: 1,
  fullyParallel: false,
  retries: 0,
  forbidOnly: Boolean(process.env.CI),
  reporter: [['list'], ['json', { outputFile: resolve(root, 'test-results/e2e.json') }]],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1400, height: 1000 },
    acceptDownloads: true,
    trace: 'off',
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: CHROMIUM_PATH,
      args: CHROMIUM_ARGS,
    },
  },
  projects: [{ name: 'chromium', use: { browserName: 'chromium' } }],
  webServer: {
    command: `node scripts/serve.mjs --dir ${dir} --port ${port}`,
    cwd: root,
    url: `http://127.0.0.1:${port}/index.html`,
    reuseExistingServer: false,
    timeout: 20_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
