# Helpers shared by the scripts in this folder. Source it, do not run it:
#
#   source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
#
# It sets ROOT (the repository) and changes into it; messages carry the calling script's name.
# shellcheck shell=bash

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
ROTLAB_SCRIPT="$(basename "$0")"

# A message on stderr, prefixed with the script's name.
say() { printf '%s: %s\n' "$ROTLAB_SCRIPT" "$*" >&2; }
# The same after a blank line: a heading between long outputs (cargo's, npm's).
step() { printf '\n' >&2; say "$@"; }
# An error message, then exit 1.
die() {
  say "error: $*"
  exit 1
}

# apt-get install -y PACKAGE..., non-interactively, as root or through sudo. The package lists
# are fetched once per run: ROTLAB_APT_UPDATED tells the scripts this one starts.
apt_install() {
  command -v apt-get >/dev/null || die "$* needed, and there is no apt-get to install it: install it, then run this again"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "$* needed: run this as root, or install sudo, or install it yourself (apt-get install $*)"
    sudo=(sudo)
  fi
  if [ "${ROTLAB_APT_UPDATED:-}" != 1 ]; then
    say "updating the package lists (apt-get update)"
    "${sudo[@]}" apt-get update -qq
    export ROTLAB_APT_UPDATED=1
  fi
  say "installing $* (apt-get install -y $*)"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
}

# Node.js and npm, at least major version MIN (default 20, what playwright-core needs):
# installed with apt when missing (Debian 12's package is 18, so this may not be enough).
need_node() {
  local min="${1:-20}" major
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    apt_install nodejs npm
    hash -r
  fi
  major="$(node -p 'process.versions.node.split(".")[0]')"
  [ "$major" -ge "$min" ] \
    || die "Node.js $min or newer is needed, found $(node --version) at $(command -v node) (Debian 12's apt package is 18: install a newer Node.js, e.g. from nodejs.org, then run this again)"
}

# The dev tools pinned in scripts/package-lock.json (binaryen's wasm-opt, playwright-core) in
# scripts/node_modules: npm ci only when they do not match the lock file.
need_npm_packages() {
  local modules="$ROOT/scripts/node_modules"
  if [ ! -f "$modules/.package-lock.json" ] || [ "$ROOT/scripts/package-lock.json" -nt "$modules/.package-lock.json" ] \
    || [ ! -x "$modules/.bin/wasm-opt" ] || [ ! -f "$modules/playwright-core/package.json" ]; then
    say "installing the dev tools pinned in scripts/package-lock.json (npm ci in scripts/)"
    (cd "$ROOT/scripts" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

# Runs a command (a cargo build) and fails when it printed a warning: cargo and rustc replay a
# cached crate's warnings, so a warning cannot pass unseen because its crate was built before.
deny_warnings() {
  local log status=0
  log="$(mktemp -t rotlab-build.XXXXXX)"
  "$@" 2>&1 | tee "$log" || status=$?
  if [ "$status" -ne 0 ]; then
    rm -f "$log"
    die "$* failed (status $status)"
  fi
  if grep -qE '^warning' "$log"; then
    grep -E '^warning' "$log" | sort | uniq -c >&2
    rm -f "$log"
    die "$* printed the warnings above; the suite treats warnings as errors"
  fi
  rm -f "$log"
}
