#!/usr/bin/env node
// Writes FILE.gz (gzip -9) and FILE.br (brotli, quality 11) beside each text or wasm file in a
// folder and its subfolders, for scripts/serve.mjs to send to browsers that accept them, and
// prints the sizes.
//
//   node scripts/compress.mjs [DIR]        (default dist/, what scripts/web.sh builds)
//
// ROTLAB_BROTLI_QUALITY=N (0-11) trades size for time: quality 11 took 38 CPU-seconds for the
// 6 MB module here, quality 9 two; the test suite uses 9, as the bytes a browser gets back
// are the same at any quality (docs/decisions.md).

import { readdir, readFile, rm } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { constants, gzipSync, brotliCompressSync } from 'node:zlib';
import { writeAtomically } from './files.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const dir = path.resolve(process.argv[2] ?? path.join(here, '..', 'dist'));
const COMPRESSIBLE = new Set(['.wasm', '.js', '.html', '.css', '.svg', '.json', '.webmanifest']);

/** Every plain file below `folder`, as paths relative to `dir`, sorted. */
async function files(folder) {
  const found = [];
  for (const entry of await readdir(folder, { withFileTypes: true })) {
    const full = path.join(folder, entry.name);
    if (entry.isDirectory()) found.push(...(await files(full)));
    else if (entry.isFile()) found.push(path.relative(dir, full));
  }
  return found.sort();
}

const QUALITY = Number(process.env.ROTLAB_BROTLI_QUALITY ?? 11);
if (!Number.isInteger(QUALITY) || QUALITY < 0 || QUALITY > 11) {
  console.error(`compress.mjs: ROTLAB_BROTLI_QUALITY is a whole number from 0 to 11, not '${process.env.ROTLAB_BROTLI_QUALITY}'`);
  process.exit(2);
}

const kb = (n) => `${(n / 1024).toFixed(1)} KiB`;
const names = await files(dir);
const plain = names.filter((n) => !n.endsWith('.gz') && !n.endsWith('.br'));
const written = new Set();
for (const name of plain) {
  if (!COMPRESSIBLE.has(path.extname(name))) continue;
  const file = path.join(dir, name);
  const raw = await readFile(file);
  if (raw.length < 1024) continue; // not worth a second request path
  const gz = gzipSync(raw, { level: 9 });
  const br = brotliCompressSync(raw, {
    params: {
      [constants.BROTLI_PARAM_QUALITY]: QUALITY,
      [constants.BROTLI_PARAM_SIZE_HINT]: raw.length,
      [constants.BROTLI_PARAM_MODE]: name.endsWith('.wasm') ? constants.BROTLI_MODE_GENERIC : constants.BROTLI_MODE_TEXT,
    },
  });
  // Each replaces the earlier build's copy in one rename: a server never sees a part of one.
  await writeAtomically(`${file}.gz`, gz);
  await writeAtomically(`${file}.br`, br);
  written.add(`${name}.gz`).add(`${name}.br`);
  console.log(`  ${name}: ${kb(raw.length)} raw, ${kb(gz.length)} gzip, ${kb(br.length)} brotli`);
}
// Variants of files that are gone or too small now, from an earlier build.
for (const name of names.filter((n) => (n.endsWith('.gz') || n.endsWith('.br')) && !written.has(n))) {
  await rm(path.join(dir, name));
}
