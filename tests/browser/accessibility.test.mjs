// axe-core (the accessibility checker of Deque, pinned in scripts/package.json) on every
// lesson, in the page as it runs: the canvas with its parallel DOM. Every rule tagged for WCAG
// 2.0, 2.1 and 2.2, levels A and AA, must pass, in both backends (the DOM should be the same
// whatever draws; this shows it is).

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { lessonIds } from './lessons.mjs';
import { BACKENDS, BASE_FLAGS, FIRST_FRAME_TIMEOUT_MS, NO_GPU_FLAGS, REPO, SHORT, activate, assertNoProblems, control, openPage, showLesson, useBrowser, useServer, waitForLesson, waitUntilRunning, withBrowser } from './helpers.mjs';

const server = useServer();
const requireFromScripts = createRequire(path.join(REPO, 'scripts', 'package.json'));
const AXE = requireFromScripts.resolve('axe-core/axe.min.js');
const WCAG_AA = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];

/** axe-core's WCAG A/AA violations in the page as it is now, one line each. */
async function violations(page) {
  if (!(await page.evaluate(() => 'axe' in globalThis))) {
    // Through the devtools protocol: the page's CSP rightly refuses inline scripts.
    await page.evaluate(await readFile(AXE, 'utf8'));
  }
  return page.evaluate(async (tags) => {
    const result = await globalThis.axe.run(document, { runOnly: { type: 'tag', values: tags } });
    return result.violations.map((v) => `${v.id} (${v.impact}): ${v.help}; ${v.nodes.length} element(s), e.g. ${v.nodes[0]?.html.slice(0, 120)}`);
  }, WCAG_AA);
}

for (const backend of BACKENDS) {
  describe(`${backend.name}: accessibility`, () => {
    const browser = useBrowser(backend.flags);

    test('axe-core finds no WCAG 2.2 A or AA violation in any lesson', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      // The page reads the same in any wide window; a short one makes each frame cheaper.
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      const found = [];
      for (const id of await lessonIds(page)) {
        await showLesson(page, id);
        found.push(...(await violations(page)).map((v) => `${id}: ${v}`));
      }
      assert.deepEqual(found, [], `axe-core's violations:\n${found.join('\n')}`);
      assertNoProblems(problems, `${backend.name} accessibility`);
      await page.close();
    });

    test('axe-core finds none with an exercise answered, its hint and solution open, and in the About box', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}#basis-3d?v=1&practice.kind=0&practice.number=0`);
      await waitUntilRunning(page);
      await waitForLesson(page, 'basis-3d');
      const found = [];
      // A wrong answer checked (the verdict and the figure of yours), then Hint, then Show solution.
      const answer = control(page, 'textbox', 'column:');
      await answer.focus();
      await page.keyboard.type('1, 2, 3');
      await activate(page, control(page, 'button', 'Check'));
      found.push(...(await violations(page)).map((v) => `checked: ${v}`));
      await activate(page, control(page, 'button', 'Hint'));
      await activate(page, control(page, 'button', 'Show solution'));
      found.push(...(await violations(page)).map((v) => `solution: ${v}`));
      await activate(page, control(page, 'button', 'About'));
      found.push(...(await violations(page)).map((v) => `About: ${v}`));
      assert.deepEqual(found, [], `axe-core's violations:\n${found.join('\n')}`);
      assertNoProblems(problems, `${backend.name} accessibility, after input`);
      await page.close();
    });
  });
}

test('axe-core finds none on the error page', () =>
  withBrowser([...BASE_FLAGS, ...NO_GPU_FLAGS], async (context) => {
    // No GPU at all: the page explains in its error box (error-page.test.mjs checks the words;
    // the console line it logs is its own account, so problems are not asserted here).
    const { page } = await openPage(context, server.url);
    await page.goto(server.url);
    await page.locator('#error').waitFor({ state: 'visible', timeout: FIRST_FRAME_TIMEOUT_MS });
    const found = await violations(page);
    assert.deepEqual(found, [], `axe-core's violations:\n${found.join('\n')}`);
    await page.close();
  }, { viewport: SHORT }));
