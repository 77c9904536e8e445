#!/usr/bin/env bash
# Installs what a fresh machine lacks to build and test the simulator. Idempotent and quick when
# everything is already there. Everything comes from the package registries (crates.io, npm,
# Debian); see ../shared/TOOLCHAIN.md for why each choice is made.
#
# Usage: scripts/setup.sh [build|test]
#   build: Rust wasm target, wasm-bindgen-cli, wasm-pack, npm packages (wasm-opt comes from npm).
#   test:  all of the above plus Debian's chromium and chromium-driver.
set -euo pipefail
cd "$(dirname "$0")/.."

need="${1:-build}"
# The CLI must match the wasm-bindgen crate pinned in crate/Cargo.toml exactly, or wasm-pack
# tries to download one from outside the registries.
WASM_BINDGEN_VERSION=0.2.130
WASM_PACK_VERSION=0.15.1

say() { printf 'setup: %s\n' "$*" >&2; }

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown Rust target"
  rustup target add wasm32-unknown-unknown
fi

if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (a few minutes, once)"
  # No --locked: its lock file names a webpki-roots version the registry lacks.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" != "$WASM_PACK_VERSION" ]; then
  say "installing wasm-pack $WASM_PACK_VERSION (a few minutes, once)"
  cargo install wasm-pack --version "$WASM_PACK_VERSION" --locked --force
fi

# npm's binaryen ships the wasm-opt we use; Debian's binaryen breaks the externref table.
if [ ! -x node_modules/.bin/wasm-opt ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages"
  if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi
fi

if [ "$need" = test ]; then
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
      say "installing Debian's chromium and chromium-driver"
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
    else
      say "the tests need Chromium and ChromeDriver: install Debian's 'chromium' and 'chromium-driver' (as root: apt-get install chromium chromium-driver)"
      exit 1
    fi
  fi
fi
