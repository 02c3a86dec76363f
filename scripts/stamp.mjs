#!/usr/bin/env node
// Gives the web build its content hashes and its service worker's list, after wasm-bindgen and
// the copy of web/ (scripts/web.sh runs it):
//
//   node scripts/stamp.mjs [DIR]        (default dist/)
//
// - rotlab.js and rotlab_bg.wasm become rotlab-<hash>.js and rotlab-<hash>.wasm (16 hex digits
//   of their SHA-256), and index.html and main.js are rewritten to name them; then main.js and
//   style.css become main-<hash>.js and style-<hash>.css, and index.html names them. Every file
//   the page loads but the page itself is hashed: the server sends hashed files as immutable,
//   the service worker answers them from its cache without asking the network, and a new build
//   never meets an old file under the same name;
// - sw.js gets FILES (everything the page needs offline) and BUILD (a hash over those files'
//   names and contents), so a new build is a new cache.
// Run again on a build already stamped (scripts/web.sh page), it keeps the hashed module and
// stamps the freshly copied page (an older hashed copy of main.js or style.css is deleted).

import { createHash } from 'node:crypto';
import { readdir, readFile, rename, rm } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeAtomically } from './files.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const dir = path.resolve(process.argv[2] ?? path.join(here, '..', 'dist'));

const sha = (bytes) => createHash('sha256').update(bytes).digest('hex').slice(0, 16);
/** `<stem>-<16 hex digits><ext>`: a file named by its content. */
const hashedName = (stem, ext) => new RegExp(`^${stem}-[0-9a-f]{16}\\${ext}$`);

function fail(message) {
  console.error(`stamp.mjs: ${message}`);
  process.exit(1);
}

/** Renames `plain` to `<stem>-<hash><ext>`, deleting any older hashed copy (and its compressed
 * copies), and returns the new name; with no `plain` there, the one hashed copy already there. */
async function hashed(plain, stem, ext) {
  const names = await readdir(dir);
  const older = names.filter((n) => hashedName(stem, ext).test(n));
  if (names.includes(plain)) {
    const name = `${stem}-${sha(await readFile(path.join(dir, plain)))}${ext}`;
    for (const old of older) {
      for (const copy of [old, `${old}.gz`, `${old}.br`]) await rm(path.join(dir, copy), { force: true });
    }
    await rename(path.join(dir, plain), path.join(dir, name));
    return name;
  }
  if (older.length !== 1) fail(`expected ${plain} or one ${stem}-<hash>${ext} in ${dir}, found ${older.length ? older.join(', ') : 'none'}`);
  return older[0];
}

/** Replaces each `from` in `file` by its `to`; every `from` must be there. */
async function rewrite(file, replacements) {
  let text = await readFile(path.join(dir, file), 'utf8');
  for (const [from, to] of replacements) {
    if (!text.includes(from)) fail(`${file} does not name ${from}`);
    text = text.split(from).join(to);
  }
  await writeAtomically(path.join(dir, file), text);
}

const js = await hashed('rotlab.js', 'rotlab', '.js');
const wasm = await hashed('rotlab_bg.wasm', 'rotlab', '.wasm');
// main.js names the module, so it is hashed after it is rewritten.
await rewrite('main.js', [["'./rotlab.js'", `'./${js}'`], ["'rotlab_bg.wasm'", `'${wasm}'`]]);
const main = await hashed('main.js', 'main', '.js');
const style = await hashed('style.css', 'style', '.css');
await rewrite('index.html', [
  ['"rotlab.js"', `"${js}"`],
  ['"rotlab_bg.wasm"', `"${wasm}"`],
  ['"main.js"', `"${main}"`],
  ['"style.css"', `"${style}"`],
]);

// Everything but the worker itself and the compressed copies (made after this, from these).
const entries = await readdir(dir, { withFileTypes: true });
const files = entries
  .filter((e) => e.isFile() && e.name !== 'sw.js' && !/\.(gz|br)$/.test(e.name))
  .map((e) => e.name)
  .sort();
const build = createHash('sha256');
for (const name of files) build.update(`${name}\0${sha(await readFile(path.join(dir, name)))}\0`);
const version = build.digest('hex').slice(0, 16);
await rewrite('sw.js', [["'__BUILD__'", `'${version}'`], ['__FILES__', JSON.stringify(['./', ...files])]]);
console.log(`stamp.mjs: ${js}, ${wasm}, ${main}, ${style}; service worker build ${version}, ${files.length + 1} files`);
