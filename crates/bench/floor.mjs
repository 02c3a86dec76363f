// The empty eframe + wgpu app that rotlab's web build is measured against (crates/bench/floor-web),
// built once into target/floor-web-dist/ with rotlab's profile and wasm-bindgen settings. Used by
// web-bench.mjs (first frame, sizes) and headless-frames.mjs (the cost of a frame).

import { execFileSync } from 'node:child_process';
import { cp, mkdir, readdir, rm, stat } from 'node:fs/promises';
import path from 'node:path';
import { REPO } from '../../tests/browser/helpers.mjs';

/** The empty app's build (crates/bench/floor-web), made once: kept while no source is newer, nor
 * the workspace's build settings (its profile, the SIMD flag), which it must share with rotlab's. */
export const FLOOR_DIST = path.join(REPO, 'target', 'floor-web-dist');
export async function buildFloor() {
  const crate = path.join(REPO, 'crates', 'bench', 'floor-web');
  const newest = async (dir) => {
    let t = 0;
    for (const e of await readdir(dir, { withFileTypes: true })) {
      const p = path.join(dir, e.name);
      t = Math.max(t, e.isDirectory() ? await newest(p) : (await stat(p)).mtimeMs);
    }
    return t;
  };
  const built = await stat(path.join(FLOOR_DIST, 'floor_bg.wasm')).then((s) => s.mtimeMs, () => 0);
  const shared = ['web/style.css', 'Cargo.toml', 'Cargo.lock', '.cargo/config.toml'];
  const sharedTimes = await Promise.all(shared.map(async (f) => (await stat(path.join(REPO, f))).mtimeMs));
  if (built > Math.max(await newest(crate), ...sharedTimes)) return;
  process.stderr.write('building the empty app (crates/bench/floor-web) for the floor, once\n');
  const profile = process.env.WASM_PROFILE ?? 'wasm-release';
  execFileSync('cargo', ['build', '-p', 'rotlab-floor-web', '--lib', '--target', 'wasm32-unknown-unknown', '--profile', profile], { stdio: 'inherit', cwd: REPO });
  const targetDir = process.env.CARGO_TARGET_DIR ?? path.join(REPO, 'target');
  await rm(FLOOR_DIST, { recursive: true, force: true });
  await mkdir(FLOOR_DIST, { recursive: true });
  execFileSync('wasm-bindgen', ['--target', 'web', '--no-typescript', '--remove-name-section', '--remove-producers-section', '--out-dir', FLOOR_DIST, '--out-name', 'floor', path.join(targetDir, 'wasm32-unknown-unknown', profile, 'rotlab_floor_web.wasm')], { stdio: 'inherit' });
  await cp(path.join(crate, 'web'), FLOOR_DIST, { recursive: true });
  // The same page style as rotlab's (one file, not a copy that drifts).
  await cp(path.join(REPO, 'web', 'style.css'), path.join(FLOOR_DIST, 'style.css'));
  execFileSync('node', [path.join(REPO, 'scripts', 'compress.mjs'), FLOOR_DIST], { stdio: 'ignore' });
}

