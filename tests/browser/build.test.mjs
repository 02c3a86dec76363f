// The build's scripts write every file whole, so that a server running on the folder meanwhile
// never sends half of one: scripts/stamp.mjs and scripts/compress.mjs put each file they write
// under a hidden temporary name and rename it into place (scripts/files.mjs). A rename gives
// the name a new file; a rewrite in place keeps the old one, which is what is checked here.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cp, mkdtemp, readdir, readFile, rm, stat, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { gunzipSync } from 'node:zlib';
import { DIST, REPO } from './helpers.mjs';

const inode = async (file) => (await stat(file)).ino;

test('stamp.mjs and compress.mjs replace the files they write, never rewrite them in place', async () => {
  const dir = await mkdtemp(path.join(tmpdir(), 'rotlab-build-'));
  try {
    await cp(DIST, dir, { recursive: true });
    // The module's first 64 KiB stand in for it: brotli at quality 11 takes half a minute over
    // the whole 6 MB, and what is checked is how files are written, not what they hold.
    for (const name of (await readdir(dir)).filter((n) => /^rotlab-[0-9a-f]{16}\.wasm$/.test(n))) {
      await writeFile(path.join(dir, name), (await readFile(path.join(dir, name))).subarray(0, 64 * 1024));
    }
    // The page again, as `scripts/web.sh page` copies it: stamp.mjs rewrites index.html.
    for (const page of ['index.html', 'main.js', 'style.css', 'sw.js']) await cp(path.join(REPO, 'web', page), path.join(dir, page));
    const before = { index: await inode(path.join(dir, 'index.html')) };
    execFileSync('node', [path.join(REPO, 'scripts', 'stamp.mjs'), dir]);
    assert.notEqual(await inode(path.join(dir, 'index.html')), before.index, 'index.html was replaced, not rewritten');

    const variants = (await readdir(dir)).filter((n) => /\.(gz|br)$/.test(n));
    assert.ok(variants.length >= 4, `the build has compressed copies: ${variants}`);
    const inodes = Object.fromEntries(await Promise.all(variants.map(async (n) => [n, await inode(path.join(dir, n))])));
    execFileSync('node', [path.join(REPO, 'scripts', 'compress.mjs'), dir]);
    for (const name of variants.filter((n) => n.endsWith('.gz'))) {
      const file = path.join(dir, name);
      if (!(await stat(file).catch(() => null))) continue; // an old hashed page file's copy
      assert.notEqual(await inode(file), inodes[name], `${name} was replaced, not rewritten`);
      const plain = await readFile(file.slice(0, -3));
      assert.ok(gunzipSync(await readFile(file)).equals(plain), `${name} is the gzip of its file`);
    }
    const left = (await readdir(dir)).filter((n) => n.startsWith('.'));
    assert.deepEqual(left, [], 'no temporary file is left');
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
});
