#!/usr/bin/env bash
# Release build of the page.
#
# Usage: scripts/build.sh [dist|page]
#   dist (default, `npm run build`): the wasm into www/pkg, then a self-contained static folder
#        dist/ (index.html, www/ with pkg/) that any static web host can serve as it is, and
#        dist/vibromotor.html, the whole page in one file that works opened from disk.
#   page: only the wasm into www/pkg, for serving the repository root (`npm start`).
# wasm-opt is npm's binaryen from node_modules/.bin (never Debian's; see TOOLCHAIN.md).
set -euo pipefail
source "$(dirname "$0")/lib.sh"

what="${1:-dist}"
case "$what" in dist | page) ;; *) die "usage: scripts/build.sh [dist|page]" ;; esac

bash scripts/setup.sh build
check_wasm_opt

# The wasm build's own optimisation level (the native CLI keeps the workspace's opt-level 3).
# Measured 2026-12-15 (README, Benchmarks): s makes the .wasm 11 % smaller (309,580 bytes against
# 348,612) but SWEEP-120 17-26 % slower with the exact method (10.9-11.7 ms against 9.2-9.3, one
# thread) and 25-35 % slower with Newmark's (14.7-15.7 against 11.6-11.8), so 3 stays the
# default; WASM_OPT_LEVEL=s builds the small one, should the size limit (350,000 bytes) need it.
level="${WASM_OPT_LEVEL:-3}"
say "building the wasm (release, opt-level $level, wasm-opt $(wasm-opt --version | awk '{print $3}')) into www/pkg"
# (wasm-pack's "failed to get wasm-pack version" is harmless: it cannot reach the crates.io web API.)
CARGO_PROFILE_RELEASE_OPT_LEVEL="$level" wasm-pack build crate --target web --release --out-dir ../www/pkg --no-pack
[ -f www/pkg/vibromotor_bg.wasm ] && [ -f www/pkg/vibromotor.js ] || die "wasm-pack left no www/pkg/vibromotor{.js,_bg.wasm}"
say "www/pkg/vibromotor_bg.wasm: $(wc -c <www/pkg/vibromotor_bg.wasm) bytes"

[ "$what" = dist ] || exit 0

# dist/: only what the page loads. index.html and www/ (the page's modules, styles and pkg/).
rm -rf dist
mkdir -p dist
cp index.html dist/
cp -R www dist/www
rm -f dist/www/pkg/.gitignore dist/www/pkg/package.json dist/www/pkg/README.md
# Every local file index.html refers to must be in dist/.
missing=0
for ref in $(grep -oE '(src|href)="[^"#?]+' index.html | sed -E 's/^(src|href)="//' | grep -vE '^(https?:|data:|mailto:|//)'); do
  ref="${ref#./}"
  if [ ! -e "dist/$ref" ]; then
    say "index.html refers to '$ref', which dist/ lacks"
    missing=1
  fi
done
[ "$missing" = 0 ] || die "dist/ is incomplete"
# The single file: page, modules, engine and worker inlined (esbuild from node_modules).
node scripts/single-file.mjs --out dist/vibromotor.html
say "dist/ is ready ($(du -sh dist | cut -f1)): copy it to any static host, or: node scripts/serve.mjs --dir dist"
