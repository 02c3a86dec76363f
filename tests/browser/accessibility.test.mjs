// axe-core (the accessibility checker of Deque, pinned in scripts/package.json) on every
// lesson, in the page as it runs: the canvas with its parallel DOM. Every rule tagged for WCAG
// 2.0, 2.1 and 2.2, levels A and AA, must pass. The rules read the DOM, which is the same
// whatever draws, so this runs in WebGL2 only.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { lessonIds } from './lessons.mjs';
import { BACKENDS, REPO, SHORT, assertNoProblems, openPage, useBrowser, useServer, waitForLesson, waitUntilRunning } from './helpers.mjs';

const server = useServer();
const requireFromScripts = createRequire(path.join(REPO, 'scripts', 'package.json'));
const AXE = requireFromScripts.resolve('axe-core/axe.min.js');
const WCAG_AA = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];

for (const backend of BACKENDS.slice(0, 1)) {
  describe(`${backend.name}: accessibility`, () => {
    const browser = useBrowser(backend.flags);

    test('axe-core finds no WCAG 2.2 A or AA violation in any lesson', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      // The page reads the same in any wide window; a short one makes each frame cheaper.
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      // Through the devtools protocol: the page's CSP rightly refuses inline scripts.
      await page.evaluate(await readFile(AXE, 'utf8'));
      const found = [];
      for (const id of await lessonIds(page)) {
        await page.evaluate((h) => {
          location.hash = h;
        }, `#${id}`);
        await waitForLesson(page, id);
        const violations = await page.evaluate(async (tags) => {
          const result = await globalThis.axe.run(document, { runOnly: { type: 'tag', values: tags } });
          return result.violations.map((v) => `${v.id} (${v.impact}): ${v.help}; ${v.nodes.length} element(s), e.g. ${v.nodes[0]?.html.slice(0, 120)}`);
        }, WCAG_AA);
        found.push(...violations.map((v) => `${id}: ${v}`));
      }
      assert.deepEqual(found, [], `axe-core's violations:\n${found.join('\n')}`);
      assertNoProblems(problems, `${backend.name} accessibility`);
      await page.close();
    });
  });
}
