#!/usr/bin/env bash
# Installs what a fresh machine lacks to build and test the simulator. Idempotent and quick (about
# a second) when everything is already there. Everything comes from the package registries
# (crates.io, npm, Debian); ../shared/TOOLCHAIN.md says why each choice is made.
#
# Usage: scripts/setup.sh [build|test]
#   build: Rust wasm target, wasm-bindgen-cli, wasm-pack, npm packages (wasm-opt comes from npm).
#   test:  all of the above plus rustfmt, clippy, and Debian's chromium and chromium-driver.
set -euo pipefail
source "$(dirname "$0")/lib.sh"

need="${1:-build}"
case "$need" in build | test) ;; *) die "usage: scripts/setup.sh [build|test]" ;; esac

# wasm-bindgen-cli must equal the wasm-bindgen crate in Cargo.lock (pinned "=X" in
# crate/Cargo.toml), or wasm-pack tries to download one from outside the registries.
WASM_BINDGEN_VERSION="$(wasm_bindgen_version)"
[ -n "$WASM_BINDGEN_VERSION" ] || die "no wasm-bindgen in Cargo.lock"
WASM_PACK_VERSION=0.15.1

for tool in cargo rustup node npm; do
  command -v "$tool" >/dev/null || die "'$tool' is missing: this needs a Rust toolchain (rustup) and Node 20 with npm"
done
node_major="$(node -p 'process.versions.node.split(".")[0]')"
[ "$node_major" -ge 20 ] || die "Node $node_major found; Node 20 or newer is needed"

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown Rust target"
  rustup target add wasm32-unknown-unknown
fi

if [ "$need" = test ]; then
  for component in rustfmt clippy; do
    if ! rustup component list --installed 2>/dev/null | grep -q "^$component"; then
      say "adding the Rust component $component"
      rustup component add "$component"
    fi
  done
fi

if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (about 5 minutes, once)"
  # No --locked: its lock file names a webpki-roots version the registry lacks.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" != "$WASM_PACK_VERSION" ]; then
  say "installing wasm-pack $WASM_PACK_VERSION (about 3 minutes, once)"
  cargo install wasm-pack --version "$WASM_PACK_VERSION" --locked --force
fi

# npm's binaryen ships the wasm-opt we use; Debian's binaryen breaks the externref table.
# @playwright/test downloads no browser (we use Debian's chromium).
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/@playwright/test ] ||
  [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages"
  npm ci --no-audit --no-fund
fi
check_wasm_opt

if [ "$need" = test ]; then
  if ! [ -x /usr/bin/chromium ] || ! command -v chromedriver >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
      say "installing Debian's chromium and chromium-driver"
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
    else
      die "the tests need Chromium and ChromeDriver at /usr/bin: install Debian's 'chromium' and 'chromium-driver' (as root: apt-get install chromium chromium-driver), then run this again"
    fi
  fi
fi
say "ready ($need): wasm-bindgen $WASM_BINDGEN_VERSION, wasm-pack $WASM_PACK_VERSION, $(wasm-opt --version | head -1)"
