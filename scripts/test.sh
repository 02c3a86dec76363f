#!/usr/bin/env bash
# Runs rotlab's whole test suite, as CI does (.ci/run calls exactly this).
#
#   bash scripts/test.sh
#
# On a fresh Debian machine with Rust (rustup) it installs what is missing and says so:
# Mesa's lavapipe (software Vulkan: the image tests render on it, so no GPU is needed),
# rustfmt and clippy, the wasm target, and — through scripts/browser-tests.sh — chromium, Node
# packages and wasm-bindgen-cli. Then: formatting, clippy (native and WebAssembly; warnings
# are errors),
# every cargo test (math, CLI, shaders, kittest image and UI tests), each benchmark once, and
# the browser tests.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" # say, step, die, apt_install; cd "$ROOT"

# lavapipe, and force wgpu onto it: without WGPU_BACKEND=vulkan wgpu silently falls back to
# GL (llvmpipe) and renders different pixels.
LVP_ICD=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [ ! -f "$LVP_ICD" ] || ! ldconfig -p | grep -q libvulkan.so.1; then
  apt_install mesa-vulkan-drivers libvulkan1
fi
export WGPU_BACKEND=vulkan VK_ICD_FILENAMES="$LVP_ICD" NODEVICE_SELECT=1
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

step "cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets -- -D warnings

# The web build's own code (web.rs, the empty app) only compiles for WebAssembly.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  step "adding the Rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
step "cargo clippy for WebAssembly (the web build, warnings are errors)"
cargo clippy --target wasm32-unknown-unknown -p rotlab -p rotlab-floor-web --lib -- -D warnings

step "cargo test (math, command line, shaders, image tests, UI tests)"
cargo test --workspace

# criterion runs each benchmark once, unmeasured, when started without --bench (as cargo test
# does): ~6 s here on top of the build above. (`cargo bench -- --test` does the same in the
# bench profile, release with fat LTO: ~2 min to compile on 2 cores.)
step "benchmarks, each run once (cargo test -p rotmath --bench rotate)"
cargo test -p rotmath --bench rotate

step "browser tests (headless chromium, WebGL2 and WebGPU)"
bash scripts/browser-tests.sh
