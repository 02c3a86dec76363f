// Using the page as a person would, in each backend: deep links, the keyboard, the address
// bar's fragment, dragging a 3D view, a phone-sized window; and the dark theme.

import { before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { DRAG_LESSON, FIGURES, MIN_SHADED_PIXELS, lessonIds } from './lessons.mjs';
import {
  BACKENDS,
  SHORT,
  SMALL,
  assertNoProblems,
  assertNonBlank,
  countColours,
  dataset,
  differingFraction,
  figureBounds,
  meanLuminance,
  openPage,
  screenshot,
  settle,
  useBrowser,
  useServer,
  waitUntilRunning,
  waitForLesson,
  withBrowser,
} from './helpers.mjs';

/** The lesson `step` places after `id` in the app's order `ids`, wrapping round. */
const after_ = (ids, id, step) => ids[(ids.indexOf(id) + step + ids.length) % ids.length];

/** Waits for the address bar's fragment (written at most every 250 ms). */
async function waitForHash(page, hash) {
  try {
    await page.waitForFunction((want) => location.hash === want, hash, { timeout: 5_000, polling: 20 });
  } catch {
    throw new Error(`expected the address to end in ${hash}, it is ${await page.evaluate(() => location.href)}`);
  }
}

const server = useServer();

for (const backend of BACKENDS) {
  describe(`${backend.name}: a person using the page`, () => {
    // Keys and the address are read by the same Rust whatever draws: the first backend checks
    // them; each backend checks what it draws (a drag, the keyboard's turn, the phone layout).
    const firstOnly = { skip: backend !== BACKENDS[0] && 'the first backend covers it' };
    const browser = useBrowser(backend.flags);
    let page;
    let problems;
    before(async () => {
      ({ page, problems } = await openPage(browser.context, server.url));
      await page.setViewportSize(SHORT);
    });

    test('a link to a lesson opens that lesson', async () => {
      await page.goto(`${server.url}?backend=${backend.query}#gimbal-lock`);
      const data = await waitUntilRunning(page);
      assert.equal(data.backend, backend.expect);
      assert.equal(data.lesson, 'gimbal-lock');
      assert.equal(await page.evaluate(() => location.hash), '#gimbal-lock', 'the fragment is kept');
    });

    test('Page Down, Page Up and the arrow keys change lesson, and the address follows', firstOnly, async () => {
      const ids = await lessonIds(page);
      await page.focus('#rotlab-canvas');
      const historyLength = await page.evaluate(() => history.length);
      let id = 'gimbal-lock';
      for (const [key, step] of [['PageDown', 1], ['PageDown', 1], ['PageUp', -1], ['ArrowRight', 1], ['ArrowLeft', -1]]) {
        await page.keyboard.press(key);
        id = after_(ids, id, step);
        await waitForLesson(page, id);
        await waitForHash(page, `#${id}`);
      }
      // Each change of lesson is a history entry (Back returns to the lesson before).
      assert.equal(await page.evaluate(() => history.length), historyLength + 5);
    });

    test('editing the fragment opens the lesson it names; a bad one opens the first lesson', firstOnly, async () => {
      await page.evaluate(() => {
        location.hash = '#slerp';
      });
      await waitForLesson(page, 'slerp');
      await page.evaluate(() => {
        location.hash = '#no-such-lesson';
      });
      const [first] = await lessonIds(page);
      await waitForLesson(page, first);
      await waitForHash(page, `#${first}`);
      assertNonBlank(await screenshot(page, `${backend.name}/bad-fragment`), 'after a bad fragment');
    });

    test(`dragging in the ${DRAG_LESSON} 3D view turns it`, async () => {
      const colours = FIGURES[DRAG_LESSON] ?? [];
      assert.ok(colours.length > 0, `${DRAG_LESSON} has a 3D figure in lessons.mjs`);
      await page.evaluate((id) => {
        location.hash = `#${id}`;
      }, DRAG_LESSON);
      await waitForLesson(page, DRAG_LESSON);
      const before = await screenshot(page, `${backend.name}/drag-before`);
      const bounds = figureBounds(countColours(before, colours));
      assert.ok(bounds, `the ${DRAG_LESSON} figure is on screen; see ${before.file}`);
      const cx = bounds.x + bounds.width / 2;
      const cy = bounds.y + bounds.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      // Few steps: each is a frame, and a software-rendered 3D frame takes most of a second.
      await page.mouse.move(cx + 80, cy + 25, { steps: 2 });
      await page.mouse.move(cx + 160, cy + 50, { steps: 2 });
      await page.mouse.up();
      await settle(page, 4);
      const afterDrag = await screenshot(page, `${backend.name}/drag-after`);
      const region = { x: bounds.x - 20, y: bounds.y - 20, width: bounds.width + 40, height: bounds.height + 40 };
      const changed = differingFraction(before, afterDrag, region);
      assert.ok(changed > 0.02, `the view changed (${(100 * changed).toFixed(1)}% of the figure's pixels differ); see ${before.file} and ${afterDrag.file}`);
      const found = countColours(afterDrag, colours);
      for (const colour of colours) {
        assert.ok(found[colour].shaded >= MIN_SHADED_PIXELS, `still drawn after the drag: ${colour} ${JSON.stringify(found[colour])}`);
      }
      assert.equal((await dataset(page)).lesson, DRAG_LESSON, 'a drag does not change lesson');
    });

    test(`the keyboard turns the ${DRAG_LESSON} 3D view, through its element in the parallel DOM`, async () => {
      await page.evaluate((id) => {
        location.hash = `#${id}`;
      }, DRAG_LESSON);
      await waitForLesson(page, DRAG_LESSON);
      // The figure's element, found by its role as a screen reader announces it (an
      // application region described as a figure), then focused as Tab would.
      const figure = page.locator('#a11y [aria-roledescription="figure"]').first();
      await figure.focus();
      await settle(page, 2);
      const yaw = async () => JSON.parse((await dataset(page)).lessonState).camera.yaw * (180 / Math.PI);
      const start = await yaw();
      await page.keyboard.press('ArrowLeft');
      await settle(page, 2);
      // ← as a drag to the left: the yaw snaps to a multiple of 15° and goes one step up.
      const turned = await yaw();
      const off = (((turned - (Math.round(start / 15) * 15 + 15)) % 360) + 360) % 360;
      assert.ok(Math.min(off, 360 - off) < 1e-3, `yaw ${start}° → ${turned}°`);
      assert.equal((await dataset(page)).lesson, DRAG_LESSON, 'the arrow turned the view, not the page');
      assert.match(await figure.getAttribute('aria-description'), /^R[xyz]\(/, 'the figure says what it shows');
    });

    test('a phone-sized window (390×844) gets the narrow layout', async () => {
      const wide = await screenshot(page, `${backend.name}/layout-wide`);
      await page.setViewportSize({ width: 390, height: 844 });
      await page.waitForFunction(
        () => {
          const c = document.getElementById('rotlab-canvas');
          return c.clientWidth === 390 && c.width === Math.round(390 * devicePixelRatio);
        },
        null,
        { timeout: 10_000 },
      );
      await settle(page, 4);
      const narrow = await screenshot(page, `${backend.name}/layout-narrow`);
      assert.equal(narrow.width, 390);
      assertNonBlank(narrow, 'narrow layout');
      // The wide layout's 230-pixel lesson list is gone: that strip now shows the lesson.
      const sidebar = { x: 0, y: 40, width: 230, height: 500 };
      const changed = differingFraction(wide, narrow, sidebar);
      assert.ok(changed > 0.1, `the sidebar strip changed (${(100 * changed).toFixed(1)}% differs); see ${wide.file}, ${narrow.file}`);
      assert.equal((await dataset(page)).lesson, DRAG_LESSON);
      // And back: the sidebar returns.
      await page.setViewportSize(SHORT);
      await page.waitForFunction((width) => document.getElementById('rotlab-canvas').clientWidth === width, SHORT.width, { timeout: 10_000 });
      await settle(page, 4);
      const wideAgain = await screenshot(page, `${backend.name}/layout-wide-again`);
      assert.ok(differingFraction(wide, wideAgain, sidebar) < 0.02, 'the lesson list is back at full width');
    });

    test('no console errors, uncaught errors or foreign requests', () => {
      assertNoProblems(problems, `${backend.name} interaction`);
    });
  });
}

test('the theme follows prefers-color-scheme at start', () =>
  withBrowser(BACKENDS[0].flags, async (context) => {
    const lum = {};
    for (const scheme of ['light', 'dark']) {
      const { page, problems } = await openPage(context, server.url);
      await page.emulateMedia({ colorScheme: scheme });
      await page.goto(`${server.url}#quaternions`);
      await waitUntilRunning(page);
      lum[scheme] = meanLuminance(await screenshot(page, `theme-${scheme}`));
      assertNoProblems(problems, `${scheme} theme`);
      await page.close();
    }
    assert.ok(lum.light > 180 && lum.dark < 80, `mean luminance light ${lum.light.toFixed(0)}, dark ${lum.dark.toFixed(0)}`);
  }, { viewport: SMALL }));
