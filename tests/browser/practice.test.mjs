// Practice on the web: the exercise a link names is the one the native build generates, for
// every lesson's kinds (each lesson's exercises.txt, in crates/rotlab/src/lessons/<id>/, is the
// committed list that the cargo tests check natively). Exercises are made by the same
// WebAssembly whatever draws them, so one backend is enough: the first, WebGL2.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { BACKENDS, REPO, SHORT_HEIGHT, assertNoProblems, dataset, openPage, settle, useBrowser, useServer, waitUntilRunning } from './helpers.mjs';

const server = useServer();

/** "lesson kind number: summary" lines, from every lesson folder that has exercises. */
async function instances() {
  const lessons = path.join(REPO, 'crates', 'rotlab', 'src', 'lessons');
  const lines = [];
  for (const entry of await readdir(lessons, { withFileTypes: true })) {
    if (!entry.isDirectory()) continue;
    const text = await readFile(path.join(lessons, entry.name, 'exercises.txt'), 'utf8').catch((e) => {
      if (e.code === 'ENOENT') return ''; // a tool: no exercises
      throw e;
    });
    lines.push(...text.split('\n').filter(Boolean));
  }
  return lines;
}

for (const backend of BACKENDS.slice(0, 1)) {
  describe(`${backend.name}: practice`, () => {
    const browser = useBrowser(backend.flags);

    test('a link to an exercise shows the same exercise as the native build', async () => {
      const lines = await instances();
      assert.ok(lines.length >= 72, `the committed list has every lesson's kinds: ${lines.length} lines`);
      const { page, problems } = await openPage(browser.context, server.url);
      // Small: only data-exercise is read (SHORT_HEIGHT).
      await page.setViewportSize({ width: 480, height: SHORT_HEIGHT });
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      // Every kind, two numbers each (number 0 is the start; 2 needs the link).
      const wanted = lines.filter((l) => / [02]: /.test(l));
      for (const line of wanted) {
        const [lesson, kind, number] = line.split(':')[0].split(' ');
        await page.evaluate((h) => {
          location.hash = h;
        }, `#${lesson}?v=1&practice.kind=${kind}&practice.number=${number}`);
        await page.waitForFunction((want) => document.documentElement.dataset.exercise === want, line, { timeout: 10_000, polling: 50 }).catch(async () => {
          throw new Error(`expected exercise '${line}', the page shows '${(await dataset(page)).exercise}'`);
        });
      }
      await settle(page, 2);
      assertNoProblems(problems, `${backend.name} practice`);
      await page.close();
    });
  });
}
