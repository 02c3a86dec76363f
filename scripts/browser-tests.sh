#!/usr/bin/env bash
# The browser tests: builds the web app, serves it on a free port and drives Debian's headless
# chromium through it with playwright-core (node's built-in test runner, tests/browser/).
#
#   bash scripts/browser-tests.sh
#
# Installs what is missing, non-interactively: chromium (apt), the npm packages pinned in
# scripts/package-lock.json (npm ci), and whatever scripts/web.sh needs to build. Needs Node.js
# 20 or newer (playwright-core). Exits non-zero when a test fails. Screenshots land in
# test-results/browser/ (ignored by git).
#
# Environment: CHROMIUM (default /usr/bin/chromium); ROTLAB_SKIP_BUILD=1 tests the dist/
# already built; ROTLAB_TEST_RESULTS moves the screenshots.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" # say, die, apt_install, need_node, ...; cd "$ROOT"

DIST="$ROOT/dist"

export CHROMIUM="${CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$CHROMIUM" ]; then
  [ "$CHROMIUM" = /usr/bin/chromium ] || die "no chromium at $CHROMIUM (CHROMIUM=$CHROMIUM)"
  apt_install chromium
fi
say "using $("$CHROMIUM" --version 2>/dev/null | head -n 1)"

if [ "${ROTLAB_SKIP_BUILD:-}" = 1 ]; then
  [ -f "$DIST/index.html" ] || die "ROTLAB_SKIP_BUILD=1 but $DIST is not built (bash scripts/web.sh build)"
  say "testing the $DIST already built (ROTLAB_SKIP_BUILD=1)"
else
  bash scripts/web.sh build # also installs Node.js when it is missing
fi

need_node 20
need_npm_packages

log="$(mktemp -t rotlab-server.XXXXXX)"
node scripts/serve.mjs --root "$DIST" --port 0 --quiet >"$log" 2>&1 &
server=$!
cleanup() {
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
  rm -f "$log"
}
trap cleanup EXIT

url=""
for _ in $(seq 100); do
  url="$(sed -n 's/^rotlab: serving .* at \(http:[^ ]*\)$/\1/p' "$log")"
  [ -n "$url" ] && break
  kill -0 "$server" 2>/dev/null || { cat "$log" >&2; die "the server did not start"; }
  sleep 0.1
done
[ -n "$url" ] || { cat "$log" >&2; die "the server did not say where it listens"; }

# The files, not the folder: Node 21 and later read `node --test DIR` as a glob and find nothing.
tests=(tests/browser/*.test.mjs)
# Two files at a time (node's default on 2 cores is one): much of a browser test is waiting on
# frames and page loads, and the suite took 366 s instead of 421 s (docs/benchmarks.md).
say "server at $url; running node --test --test-concurrency=2 ${tests[*]}"
# --test-force-exit: a file whose tests have all ended exits even if a handle is still open (a
# browser's pipe closing late once kept one alive and the run never ended, 2026-12-24).
ROTLAB_URL="$url" node --test --test-concurrency=2 --test-force-exit "${tests[@]}"
