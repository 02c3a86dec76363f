#!/usr/bin/env bash
# Builds rotlab for the browser and serves it.
#
#   bash scripts/web.sh            build, then serve at http://127.0.0.1:8080/ (Ctrl-C stops)
#   bash scripts/web.sh serve      the same
#   bash scripts/web.sh build      only build, into dist/ (ignored by git)
#   bash scripts/web.sh page       only copy web/ into the dist/ already built, and compress it
#                                  (after editing the page: no compiling)
#
# The build is wasm-bindgen's output and a copy of the page folder web/ (every file in it but
# hidden ones). scripts/stamp.mjs then names every file the page loads by its content
# (rotlab-<hash>.wasm, rotlab-<hash>.js, main-<hash>.js, style-<hash>.css), points index.html and
# main.js at them, and writes the service worker's file list and build hash into sw.js (the app
# works offline after one visit).
# Each text or wasm file of 1 KiB or more also gets a gzip and a brotli copy
# (scripts/compress.mjs).
#
# Environment: PORT (default 8080) and ROTLAB_HOST (default 127.0.0.1) for scripts/serve.mjs;
# CARGO_TARGET_DIR as cargo reads it; WASM_PROFILE (default wasm-release, see Cargo.toml);
# WASM_OPT=-Oz (or -Os, ...) also runs binaryen's wasm-opt at that level. It is off by default:
# measured on this app it makes the module 10% smaller raw but 4-5% LARGER after gzip and brotli
# (what is downloaded), and takes about 9 minutes (npm's binaryen runs as wasm, on one core).
#
# On a fresh Debian machine with Rust (rustup) installed it fetches what is missing and says so:
# the wasm32-unknown-unknown target, wasm-bindgen-cli at the exact wasm-bindgen version in
# Cargo.lock, Node.js (apt) and the npm packages in scripts/package-lock.json (binaryen's
# wasm-opt, playwright-core for the browser tests).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" # say, die, need_node, need_npm_packages; cd "$ROOT"

TARGET=wasm32-unknown-unknown
PROFILE="${WASM_PROFILE:-wasm-release}"
DIST="$ROOT/dist"
WASM_OPT_BIN="$ROOT/scripts/node_modules/.bin/wasm-opt"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"

need_rust() {
  command -v cargo >/dev/null || die "cargo is missing: install Rust from https://rustup.rs, then run this again"
  if command -v rustup >/dev/null; then
    if ! rustup target list --installed | grep -qx "$TARGET"; then
      say "adding the Rust target $TARGET (rustup target add $TARGET)"
      rustup target add "$TARGET"
    fi
  elif ! rustc --print target-libdir --target "$TARGET" >/dev/null 2>&1 \
    || [ ! -d "$(rustc --print target-libdir --target "$TARGET")" ]; then
    die "the Rust target $TARGET is missing and rustup is not installed to add it"
  fi
}

# wasm-bindgen's CLI must match the wasm-bindgen crate in Cargo.lock exactly.
need_wasm_bindgen() {
  local want have
  want="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)"
  [ -n "$want" ] || die "could not read wasm-bindgen's version from Cargo.lock"
  have="$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)"
  if [ "$have" != "$want" ]; then
    say "installing wasm-bindgen-cli $want${have:+ (found $have)}: cargo install wasm-bindgen-cli --version $want (a few minutes, once)"
    # Not linted: a workspace wrapper (test.sh's clippy-driver) would lint wasm-bindgen's own code.
    env -u RUSTC_WORKSPACE_WRAPPER cargo install wasm-bindgen-cli --version "$want"
    hash -r
  fi
  WASM_BINDGEN="$(command -v wasm-bindgen || echo "${CARGO_HOME:-$HOME/.cargo}/bin/wasm-bindgen")"
  [ "$("$WASM_BINDGEN" --version | awk '{ print $2 }')" = "$want" ] \
    || die "wasm-bindgen $want is installed but another one comes first on PATH: $WASM_BINDGEN"
}

# The build's own tools (scripts/compress.mjs, scripts/serve.mjs, npm's binaryen) run on Node 18,
# Debian 12's: only the browser tests (playwright-core) need 20.
NODE_MIN=18

# The page folder, web/, into the build: every entry but hidden ones, so a new file there ships
# without a list to keep. Old build layouts left web/dist and web/node_modules (both ignored by
# git): they are skipped, with a warning.
copy_page() {
  local entry name
  for entry in web/*; do
    name="${entry#web/}"
    case "$name" in
      dist | node_modules)
        say "warning: not copying web/$name/, left from the old layout (builds go to dist/, npm packages to scripts/node_modules/ now): delete it with rm -rf web/$name"
        continue
        ;;
      rotlab.js | rotlab_bg.wasm | rotlab-*.js | rotlab-*.wasm) die "web/$name would be taken for the module or its glue in the build: rename it" ;;
      main-*.js | style-*.css) die "web/$name would be taken for an older hashed copy of main.js or style.css in the build (scripts/stamp.mjs deletes those): rename it" ;;
    esac
    cp -R "$entry" "$DIST/"
  done
}

# A build is made in a folder beside dist/ and then renamed into its place, so that a server
# running on dist/ meanwhile (scripts/serve.mjs) serves the old build or the new one, never a
# half-written file or a page that names files not yet there. The two renames leave dist/
# missing for an instant (Linux's atomic exchange of two folders has no portable command).
staging() {
  local folder="$1.staging"
  rm -rf "$folder"
  mkdir -p "$folder"
  echo "$folder"
}

swap_in() {
  local staged="$1" live="$2"
  rm -rf "$live.old"
  if [ -e "$live" ]; then mv "$live" "$live.old"; fi
  mv "$staged" "$live"
  rm -rf "$live.old"
  echo "$live"
}

stamp() {
  say "naming the module by its content and writing the service worker's list (scripts/stamp.mjs)"
  node scripts/stamp.mjs "$DIST"
}

compress() {
  say "compressing (gzip and brotli copies for the server)"
  node scripts/compress.mjs "$DIST"
}

build() {
  need_rust
  need_wasm_bindgen
  need_node "$NODE_MIN"
  need_npm_packages

  say "compiling rotlab for $TARGET (cargo build --profile $PROFILE)"
  cargo build -p rotlab --lib --target "$TARGET" --profile "$PROFILE"
  local wasm="$TARGET_DIR/$TARGET/$PROFILE/rotlab.wasm"
  [ -f "$wasm" ] || die "cargo did not produce $wasm"

  say "generating the JavaScript glue (wasm-bindgen --target web)"
  local live="$DIST"
  DIST="$(staging "$live")"
  "$WASM_BINDGEN" --target web --no-typescript --remove-name-section --remove-producers-section \
    --out-dir "$DIST" --out-name rotlab "$wasm"

  if [ -n "${WASM_OPT:-}" ]; then
    say "optimizing the module (binaryen's wasm-opt $WASM_OPT, $("$WASM_OPT_BIN" --version); several minutes)"
    "$WASM_OPT_BIN" "$WASM_OPT" --enable-bulk-memory --enable-nontrapping-float-to-int \
      --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
      "$DIST/rotlab_bg.wasm" -o "$DIST/rotlab_bg.opt.wasm"
    mv "$DIST/rotlab_bg.opt.wasm" "$DIST/rotlab_bg.wasm"
  fi

  say "copying the page folder web/ into the build"
  copy_page
  stamp
  compress
  DIST="$(swap_in "$DIST" "$live")"
  say "built $DIST"
}

# Only the page: after editing web/, without compiling again.
page() {
  compgen -G "$DIST/rotlab-*.js" >/dev/null && compgen -G "$DIST/rotlab-*.wasm" >/dev/null \
    || die "no build in $DIST to copy the page into: run bash scripts/web.sh build first"
  need_node "$NODE_MIN"
  say "replacing the page in $DIST with web/ (the module stays)"
  local live="$DIST"
  DIST="$(staging "$live")"
  cp -p "$live"/rotlab-*.js "$live"/rotlab-*.wasm "$DIST/"
  copy_page
  stamp
  compress
  DIST="$(swap_in "$DIST" "$live")"
  say "updated $DIST"
}

# Before building, so that a bad setting fails at once rather than after the compile.
check_server_env() {
  if [ "${ROTLAB_HOST+set}" = set ] && [ -z "${ROTLAB_HOST//[[:space:]]/}" ]; then
    die "ROTLAB_HOST is set but empty: give the address to listen on (127.0.0.1, the default, for this machine only; 0.0.0.0 for every interface), or unset it"
  fi
}

serve() {
  need_node "$NODE_MIN"
  say "serving $DIST (Ctrl-C stops); the server prints the address it listens on"
  say "the same app natively: cargo run --release -p rotlab (a window; see the README for machines without a GPU)"
  exec node scripts/serve.mjs --root "$DIST"
}

case "${1:-serve}" in
  build) build ;;
  page) page ;;
  serve)
    # Not `build && serve`: set -e does not apply inside a function called left of &&.
    check_server_env
    build
    serve
    ;;
  -h | --help | help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" ;;
  *) die "unknown command '$1': use build, page or serve (default)" ;;
esac
