#!/usr/bin/env bash
# Runs rotlab's whole test suite, as CI does (.ci/run calls exactly this).
#
#   bash scripts/test.sh
#
# On a fresh Debian machine with Rust (rustup) it installs what is missing and says so:
# Mesa's lavapipe (software Vulkan: the image tests render on it, so no GPU is needed),
# poppler's pdftotext (the worksheet tests read PDFs back), rustfmt and clippy, the wasm
# target, and — through scripts/browser-tests.sh — chromium, Node packages and
# wasm-bindgen-cli. Then: formatting; every cargo test (math, CLI, shaders,
# kittest image and UI tests, each benchmark once), built with clippy's lints (warnings are
# errors); the web build, linted the same way; and the browser tests.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" # say, step, die, apt_install; cd "$ROOT"

# lavapipe, and force wgpu onto it: without WGPU_BACKEND=vulkan wgpu silently falls back to
# GL (llvmpipe) and renders different pixels.
LVP_ICD=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [ ! -f "$LVP_ICD" ] || ! ldconfig -p | grep -q libvulkan.so.1; then
  apt_install mesa-vulkan-drivers libvulkan1
fi
export WGPU_BACKEND=vulkan VK_ICD_FILENAMES="$LVP_ICD" NODEVICE_SELECT=1
# poppler's pdftotext reads the worksheets back (crates/rotlab/tests/app/worksheet.rs).
command -v pdftotext >/dev/null || apt_install poppler-utils
# crates/rotlab/tests/app/ui.rs (renders_on_the_expected_backend) fails unless the figures really run on Vulkan.
export ROTLAB_EXPECT_BACKEND=Vulkan

for component in rustfmt clippy; do
  if ! cargo "${component/rustfmt/fmt}" --version >/dev/null 2>&1; then
    step "adding the Rust component $component"
    rustup component add "$component"
  fi
done

step "cargo fmt --check"
cargo fmt --all -- --check

# clippy-driver compiles the workspace's own crates for the tests and the web build: the same
# code as rustc's plus clippy's lints, so each crate is compiled once, not checked again by
# `cargo clippy` (a clean clippy pass re-checked every dependency: 4.5 and 2 minutes here).
# Dependencies get --cap-lints allow from cargo, so only the project's own code is linted.
export RUSTC_WORKSPACE_WRAPPER
RUSTC_WORKSPACE_WRAPPER="$(command -v clippy-driver)" || die "clippy-driver is missing (rustup component add clippy)"
# A clean build gains nothing from incremental compilation's records, and pays for writing them.
[ -n "${CI:-}" ] && export CARGO_INCREMENTAL=0

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  step "adding the Rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
# The web build's Rust (web.rs only compiles for WebAssembly: linted as it is built), in a
# target folder of its own; `scripts/web.sh build`, run by browser-tests.sh, then finds it
# built. One build after the other: both are bound by the 2 cores, so running the browser
# tests beside the native build gained nothing (docs/benchmarks.md).
export WEB_TARGET_DIR="$ROOT/target/web"
step "the web build's Rust, with clippy's lints"
CARGO_TARGET_DIR="$WEB_TARGET_DIR" deny_warnings \
  cargo build -p rotlab --lib --target wasm32-unknown-unknown --profile wasm-release

step "cargo test: build every target with clippy's lints (warnings are errors)"
deny_warnings cargo test --workspace --all-targets --no-run

# Every target: math, command line, shaders, image and UI tests, and each criterion benchmark
# run once, unmeasured (criterion does that when started without --bench, as cargo test does).
step "cargo test (math, command line, shaders, image tests, UI tests, benchmarks once)"
cargo test --workspace --all-targets
step "cargo test --doc (the examples in the documentation)"
cargo test --workspace --doc

step "browser tests (headless chromium, WebGL2 and WebGPU)"
# Brotli at quality 9, not 11: the same bytes reach the browser, in 2 s instead of 38
# (scripts/compress.mjs). The shipped build, scripts/web.sh build, keeps 11.
export ROTLAB_BROTLI_QUALITY=9
CARGO_TARGET_DIR="$WEB_TARGET_DIR" bash scripts/browser-tests.sh
