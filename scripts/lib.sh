# Sourced by the other scripts: the repository root, PATH, and small helpers.
# shellcheck shell=bash

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# cargo-installed tools (wasm-bindgen, wasm-pack) and npm's binaries (wasm-opt from npm's
# binaryen, playwright) first, whether or not we were started by npm. node_modules/.bin must come
# before /usr/bin: Debian's binaryen ships a wasm-opt that breaks the page (TOOLCHAIN.md).
export HOME="${HOME:-$(getent passwd "$(id -u)" | cut -d: -f6)}"
export PATH="$ROOT/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

# Bold only on a terminal, so CI logs stay plain text.
if [ -t 2 ] && [ -z "${NO_COLOR:-}" ]; then B=$'\033[1m' N=$'\033[0m'; else B='' N=''; fi
say() { printf '%s%s:%s %s\n' "$B" "$(basename "$0" .sh)" "$N" "$*" >&2; }
die() { say "error: $*"; exit 1; }

# The wasm-bindgen version the crate is locked to; the CLI must match it exactly.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' "$ROOT/Cargo.lock"
}

# Refuses any wasm-opt but npm's: wasm-pack picks the first one on PATH.
check_wasm_opt() {
  local found
  found="$(command -v wasm-opt || true)"
  [ "$found" = "$ROOT/node_modules/.bin/wasm-opt" ] ||
    die "wasm-opt must be npm's binaryen (node_modules/.bin/wasm-opt), found '${found:-none}'; run scripts/setup.sh"
}
