#!/usr/bin/env bash
# `npm start`: installs what is missing, builds the wasm in release mode into www/pkg, and serves
# the repository root on http://localhost:8080 (PORT=… to change it). Edits to www/*.js or
# index.html show on reload; edits to the Rust need this command again.
set -euo pipefail
source "$(dirname "$0")/lib.sh"

bash scripts/build.sh page
exec node scripts/serve.mjs --dir . --port "${PORT:-8080}"
