#!/usr/bin/env bash
# `npm run bench` (issue 5): builds the release page (`npm run build`: www/pkg and dist/), runs
# the native criterion benchmark, then the browser benchmark (bench/run.mjs) in headless
# Chromium, which prints the table.
#
# Usage: scripts/bench.sh [--no-native] [bench/run.mjs options, e.g. --runs 15 --json out.json]
#
# Benchmarks print figures and never fail on them: the exit code says only whether they ran.
# On a machine of 2 cores, anything else running (a build, a test suite) slows the figures;
# run it on a quiet machine for numbers worth recording.
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf 'bench: %s\n' "$*" >&2; }

native=1
if [ "${1:-}" = --no-native ]; then
  native=0
  shift
fi

# wasm-opt must be npm's binaryen (Debian's breaks the externref table; see TOOLCHAIN.md).
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ]; then
  say "installing npm packages (binaryen's wasm-opt, Playwright)"
  if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi
fi
export PATH="$PWD/node_modules/.bin:$PATH"

say "building the release page: scripts/build.sh (wasm-pack --release, npm's wasm-opt, dist/)"
bash scripts/build.sh dist >&2
# The native CLI: bench/run.mjs holds the browser's exact sweep to its answer.
cargo build --release --bin vibromotor >&2

native_log="$(mktemp)"
trap 'rm -f "$native_log"' EXIT
if [ "$native" = 1 ]; then
  say "native: cargo bench --bench engine"
  # Shown as it runs, and kept for the native rows of the table.
  cargo bench -p vibromotor --bench engine 2>&1 | tee "$native_log"
  set -- --native "$native_log" "$@"
fi

say "browser: bench/run.mjs"
node bench/run.mjs "$@"
