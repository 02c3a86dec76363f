// Each backend (WebGL2 and WebGPU, forced with ?backend= and chosen automatically): the first
// frame comes, the backend is the expected one, every lesson is reached with Page Down and
// draws (3D figures counted by their axis colours), and the page logs no error.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { FIGURES, MIN_SHADED_PIXELS, lessonIds } from './lessons.mjs';
import {
  BACKENDS,
  assertNoProblems,
  assertNonBlank,
  countColours,
  dataset,
  openPage,
  screenshot,
  useBrowser,
  useServer,
  waitUntilRunning,
  waitForLesson,
} from './helpers.mjs';

const server = useServer();

for (const backend of BACKENDS) {
  describe(backend.name, () => {
    const browser = useBrowser(backend.flags);

    test(`?backend=${backend.query} starts on ${backend.expect} and draws every lesson`, async () => {
      const { page, problems, info } = await openPage(browser.context, server.url);
      await page.goto(`${server.url}?backend=${backend.query}`);
      const data = await waitUntilRunning(page);
      assert.equal(data.backend, backend.expect, `backend in use (About box says ${data.backend})`);
      assert.ok(
        info.some((line) => line.startsWith(`rotlab: backend=${backend.expect} `)),
        `console.info names the backend; got ${JSON.stringify(info)}`,
      );
      assert.equal(await page.locator('#loading').isHidden(), true, 'the loading screen is gone');

      // Walk the lessons in the app's order with the keyboard until it wraps round.
      const ids = await lessonIds(page);
      await page.focus('#rotlab-canvas');
      const seen = [];
      let id = data.lesson;
      assert.equal(id, ids[0], 'with no fragment the first lesson opens');
      while (!seen.includes(id)) {
        seen.push(id);
        const img = await screenshot(page, `${backend.name}/${String(seen.length).padStart(2, '0')}-${id}`);
        assertNonBlank(img, `${backend.name} ${id}`);
        const colours = FIGURES[id] ?? [];
        if (colours.length > 0) {
          const found = countColours(img, colours);
          for (const colour of colours) {
            assert.ok(
              found[colour].shaded >= MIN_SHADED_PIXELS,
              `${backend.name} ${id}: the 3D figure did not draw its ${colour} parts (${found[colour].shaded} shaded pixels of that colour, want ≥ ${MIN_SHADED_PIXELS}; ${JSON.stringify(found)}); see ${img.file}`,
            );
          }
        }
        await page.keyboard.press('PageDown');
        const before = id;
        await page.waitForFunction((was) => document.documentElement.dataset.lesson !== was, before, { timeout: 10_000 });
        id = (await dataset(page)).lesson;
        await waitForLesson(page, id);
      }
      assert.equal(id, ids[0], 'Page Down after the last lesson wraps to the first');
      assert.deepEqual(seen, ids, 'Page Down visits every lesson the page lists, in its order');
      assertNoProblems(problems, `${backend.name} lesson walk`);
      await page.close();
    });

    test(`with no ?backend= the browser's ${backend.expect} is chosen`, async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.goto(server.url);
      const data = await waitUntilRunning(page);
      assert.equal(data.backend, backend.expect);
      assertNonBlank(await screenshot(page, `${backend.name}/auto`), `${backend.name} automatic`);
      assertNoProblems(problems, `${backend.name} automatic choice`);
      await page.close();
    });
  });
}
