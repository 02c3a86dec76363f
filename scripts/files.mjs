// Writing a build's files so that a server reading the folder meanwhile never sees half of one.

import { open, rename, rm } from 'node:fs/promises';
import path from 'node:path';

/** Writes `data` to `file` whole or not at all: into a hidden temporary file beside it (the
 * server never serves a name that starts with a dot), flushed to disk, then renamed over
 * `file`, which a reader sees as the old file or the new one, never a part. */
export async function writeAtomically(file, data) {
  const temporary = path.join(path.dirname(file), `.${path.basename(file)}.${process.pid}.tmp`);
  const handle = await open(temporary, 'w');
  try {
    await handle.writeFile(data);
    await handle.sync();
  } catch (err) {
    await handle.close().catch(() => {});
    await rm(temporary, { force: true });
    throw err;
  }
  await handle.close();
  await rename(temporary, file);
}
