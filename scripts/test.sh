#!/usr/bin/env bash
# `npm test`: everything that must pass, non-interactively, in this order:
#   setup → cargo fmt --check → source invariants (node --test tests/invariants.test.mjs) → the
#   page's unit tests (node --test tests/unit/: state, edits, engine adapter, pool, experiments) →
#   clippy (native, all targets; and the wasm32 library) →
#   native cargo test → wasm-pack test --node and --headless --chrome → release build of dist/ →
#   Playwright end-to-end tests in headless Chromium against dist/ served over HTTP.
# Each stage's output is also kept in test-results/logs/<stage>.log. The run ends with every
# runner's own summary lines and one total line.
#
# Usage: scripts/test.sh [stage ...]   (default: all; stages: setup fmt invariants unit clippy
#                                       cargo wasm-node wasm-chrome build e2e)
set -euo pipefail
source "$(dirname "$0")/lib.sh"

ALL=(setup fmt invariants unit clippy cargo wasm-node wasm-chrome build e2e)
if [ $# -gt 0 ]; then STAGES=("$@"); else STAGES=("${ALL[@]}"); fi
for s in "${STAGES[@]}"; do
  [[ " ${ALL[*]} " == *" $s "* ]] || die "unknown stage '$s' (stages: ${ALL[*]})"
done

LOGS="$ROOT/test-results/logs"
mkdir -p "$LOGS"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
SUMMARY=()

run_setup() { bash scripts/setup.sh test; }
run_fmt() { cargo fmt --all -- --check; }
run_invariants() { node --test --test-reporter=spec tests/invariants.test.mjs; }
# The page's DOM-free modules, with stand-ins for the engine and the workers: no build needed.
run_unit() { node --test --test-reporter=spec tests/unit/; }
run_clippy() {
  cargo clippy --all-targets -- -D warnings
  # The bindings and the canvas backend compile only for wasm32: the native pass never sees them.
  cargo clippy --target wasm32-unknown-unknown --lib -- -D warnings
}
run_cargo() { cargo test --workspace; }
run_wasm-node() { wasm-pack test --node crate; }
# The runner's Chromium gets the flags that keep it off the network (tests/webdriver.json);
# without them it looks up Google's update and sync hosts.
run_wasm-chrome() { WASM_BINDGEN_TEST_WEBDRIVER_JSON="$ROOT/tests/webdriver.json" wasm-pack test --headless --chrome crate; }
run_build() {
  bash scripts/build.sh dist
  # The e2e tests compare the page's read-outs with the native engine's CLI.
  cargo build --release --bin vibromotor
}
run_e2e() {
  [ -f dist/www/pkg/vibromotor_bg.wasm ] || die "no release build in dist/: run scripts/test.sh build first"
  [ -x target/release/vibromotor ] || die "no target/release/vibromotor: run scripts/test.sh build first"
  # A free port unless one is given, so a server left on the default cannot break the run.
  if [ -z "${E2E_PORT:-}" ]; then
    E2E_PORT="$(node -e '
      const net = require("net");
      const probe = (port, otherwise) => {
        const s = net.createServer();
        s.once("error", otherwise);
        s.listen(port, "127.0.0.1", () => { console.log(s.address().port); s.close(); });
      };
      probe(8765, () => probe(0, (e) => { throw e; }));')"
    export E2E_PORT
  fi
  playwright test -c tests/playwright.config.mjs
}

for stage in "${STAGES[@]}"; do
  printf '\n%s==> %s%s\n' "$B" "$stage" "$N" >&2
  start=$SECONDS
  set +e
  (set -e; "run_$stage") 2>&1 | tee "$LOGS/$stage.log"
  rc=${PIPESTATUS[0]}
  set -e
  SUMMARY+=("$(printf '%-12s %4ss  %s' "$stage" $((SECONDS - start)) "$([ "$rc" = 0 ] && echo ok || echo "FAILED (exit $rc)")")")
  if [ "$rc" != 0 ]; then
    printf '\n%s\n' "${SUMMARY[@]}" >&2
    die "stage '$stage' failed (log: test-results/logs/$stage.log)"
  fi
done

# The runners' own summary lines, then one total over all of them.
printf '\n%s==> summary%s\n' "$B" "$N"
printf '%s\n' "${SUMMARY[@]}"
passed=0 failed=0 skipped=0
for stage in cargo wasm-node wasm-chrome; do
  [ -f "$LOGS/$stage.log" ] && [[ " ${STAGES[*]} " == *" $stage "* ]] || continue
  while read -r p f i; do
    passed=$((passed + p)) failed=$((failed + f)) skipped=$((skipped + i))
  done < <(sed -nE 's/.*test result: [a-zA-Z]+\. ([0-9]+) passed; ([0-9]+) failed; ([0-9]+) ignored.*/\1 \2 \3/p' "$LOGS/$stage.log")
  grep -E 'test result:' "$LOGS/$stage.log" | sed "s/^/$stage: /"
done
for stage in invariants unit; do
  [[ " ${STAGES[*]} " == *" $stage "* ]] || continue
  p=$(sed -nE 's/^(ℹ|#) pass ([0-9]+)$/\2/p' "$LOGS/$stage.log" | tail -1)
  f=$(sed -nE 's/^(ℹ|#) fail ([0-9]+)$/\2/p' "$LOGS/$stage.log" | tail -1)
  passed=$((passed + ${p:-0})) failed=$((failed + ${f:-0}))
  echo "$stage: ${p:-0} passed, ${f:-0} failed"
done
if [[ " ${STAGES[*]} " == *" e2e "* ]] && [ -f test-results/e2e.json ]; then
  read -r p f s < <(node -e '
    const r = JSON.parse(require("fs").readFileSync("test-results/e2e.json", "utf8")).stats;
    console.log(r.expected + r.flaky, r.unexpected, r.skipped);')
  passed=$((passed + p)) failed=$((failed + f)) skipped=$((skipped + s))
  grep -E '^ +[0-9]+ (passed|failed|flaky|skipped)' "$LOGS/e2e.log" | sed 's/^ */e2e: /'
fi
echo "total: $passed passed, $failed failed, $skipped skipped"
[ "$failed" = 0 ]
