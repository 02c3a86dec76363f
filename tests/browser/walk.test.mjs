// The whole app on one seeded random walk in chromium, each backend: controls of the parallel
// DOM clicked, keyed and typed into (NaN, ∞, 1e309, 5,000 characters), drags and the wheel
// over the canvas, lessons changed, Back and Forward, and reloads.
//
// After every step the app still runs (no error page, no console error or uncaught error),
// shows a lesson, and no slider or number field shows NaN or ∞. After Back or Forward the page shows what its address says, and after a
// reload what it showed before. Links picked up on the way reopen the same state in pages of
// their own. The long native walk (crates/rotlab/tests/app/random_input/walk.rs) also reads every
// text for NaN and ∞ and checks storage; here each step costs a software-rendered frame, so
// the walk is short, and the seed is printed with a failing step to replay it.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { lessonIds } from './lessons.mjs';
import {
  BACKENDS,
  SHORT,
  assertNoProblems,
  dataset,
  openPage,
  settle,
  useBrowser,
  useServer,
  waitUntilRunning,
} from './helpers.mjs';

const server = useServer();

const SIZE = SHORT;
const KEYS = ['Tab', 'Shift+Tab', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'Shift+ArrowDown', 'PageUp', 'PageDown', 'Home', 'End', 'Enter', ' ', 'Escape', '+', '-'];
const TYPED = ['NaN', 'inf', '-∞', '1e309', '-0', '1,2,3', '0 0 0 0', '', '12abc', '1e-320', 'x'.repeat(5_000)];
/** What the walk may use: every control the parallel DOM gives a keyboard path. */
const CONTROLS = '#a11y :is(button, input, textarea, a[href], [role=application], [tabindex="0"])';

const lessonState = async (page) => JSON.parse((await dataset(page)).lessonState ?? 'null');

/** Waits until the address bar has caught up with the app (its writes are throttled). */
const caughtUp = (page) =>
  page.waitForFunction(() => location.hash === document.documentElement.dataset.link, null, { timeout: 5_000, polling: 20 });

for (const backend of BACKENDS) {
  describe(`${backend.name}: a random walk through the whole app`, () => {
    const browser = useBrowser(backend.flags);

    test('a seeded walk of clicks, keys, typing, drags, Back, Forward and reloads', async () => {
      const seed0 = backend === BACKENDS[0] ? 0x5eed0001 : 0x5eed0002;
      // The Rust under both backends is the same and walked natively at length: the second
      // backend walks less, for what it draws and how its page starts.
      const steps = backend === BACKENDS[0] ? 30 : 10;
      let seed = seed0;
      const random = () => {
        seed = (Math.imul(seed ^ (seed >>> 15), 0x2c1b3c6d) + 0x6d2b79f5) >>> 0;
        return seed / 2 ** 32;
      };
      const below = (n) => Math.floor(random() * n);
      const pick = (list) => list[below(list.length)];

      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SIZE);
      const base = `${server.url}?backend=${backend.query}`;
      const ids = await (async () => {
        await page.goto(`${base}#rotation-2d`);
        await waitUntilRunning(page);
        return lessonIds(page);
      })();
      await page.goto(`${base}#${pick(ids)}`);
      await waitUntilRunning(page);

      const log = [];
      const links = [];
      const fail = (step, why) =>
        `${backend.name}, seed ${seed0.toString(16)}, step ${step}: ${why}\n  last actions:\n    ${log.slice(-15).join('\n    ')}`;

      for (let step = 0; step < steps; step++) {
        const roll = below(100);
        let expect = null; // what the lesson's state must be after this step
        if (roll < 45) {
          const controls = await page.$$(CONTROLS);
          if (controls.length === 0) continue;
          const el = pick(controls);
          const what = await el.evaluate((e) => `${e.tagName.toLowerCase()}${e.type ? `[${e.type}]` : ''} "${(e.getAttribute('aria-label') ?? e.textContent).slice(0, 40)}"`);
          const typed = await el.evaluate((e) => e.matches('textarea, input:not([type=range], [type=checkbox], [type=radio], [type=button])'));
          if (typed && random() < 0.7) {
            const text = pick(TYPED);
            log.push(`${step}: type ${JSON.stringify(text.slice(0, 20))}${text.length > 20 ? `… (${text.length})` : ''} into ${what}`);
            await el.fill(text).catch(() => {});
            await page.keyboard.press('Enter');
          } else if (random() < 0.5) {
            log.push(`${step}: click ${what}`);
            await el.evaluate((e) => e.click());
          } else {
            const key = pick(KEYS);
            log.push(`${step}: ${key} on ${what}`);
            await el.focus().catch(() => {});
            await page.keyboard.press(key);
          }
        } else if (roll < 60) {
          const [x0, y0, x1, y1] = [below(SIZE.width), below(SIZE.height), below(SIZE.width), below(SIZE.height)];
          if (random() < 0.6) {
            log.push(`${step}: drag (${x0}, ${y0}) → (${x1}, ${y1})`);
            await page.mouse.move(x0, y0);
            await page.mouse.down();
            await page.mouse.move(x1, y1, { steps: 3 });
            await page.mouse.up();
          } else {
            const dy = below(1200) - 600;
            log.push(`${step}: wheel ${dy} at (${x0}, ${y0})`);
            await page.mouse.move(x0, y0);
            await page.mouse.wheel(0, dy);
          }
        } else if (roll < 70) {
          const id = pick(ids);
          log.push(`${step}: open ${id} by its address`);
          await page.evaluate((l) => {
            location.hash = l;
          }, `#${id}`);
        } else if (roll < 85) {
          const back = random() < 0.7;
          // Only within the tab's entries of the app: Back from the first would leave it.
          const can = await page.evaluate((b) => (b ? navigation.canGoBack : navigation.canGoForward), back);
          log.push(`${step}: ${back ? 'Back' : 'Forward'}${can ? '' : ' (none: nothing)'}`);
          await caughtUp(page).catch(() => {});
          if (can && back) await page.goBack({ waitUntil: 'commit' });
          else if (can) await page.goForward({ waitUntil: 'commit' });
        } else if (roll < 92) {
          await caughtUp(page);
          const data = await dataset(page);
          log.push(`${step}: reload at ${data.link.slice(0, 80)}`);
          expect = { lesson: data.lesson, state: JSON.parse(data.lessonState) };
          await page.reload();
          try {
            await waitUntilRunning(page);
          } catch (e) {
            throw new Error(fail(step, e.message));
          }
        } else {
          const key = pick(KEYS);
          log.push(`${step}: ${key} on the page`);
          await page.keyboard.press(key);
        }
        await settle(page, 2);

        const data = await dataset(page);
        assert.notEqual(data.state, 'error', fail(step, `the page shows its error box: ${await page.locator('#error').innerText().catch(() => '')}`));
        assert.ok(ids.includes(data.lesson), fail(step, `no lesson shown: ${data.lesson}`));
        assert.deepEqual(problems, [], fail(step, 'the page reported problems'));
        // No control shows a non-finite value (what is typed into a text field is the
        // learner's own text, and left out, as the native walk leaves it out).
        const nonFinite = await page.$$eval('#a11y :is(input[type=range], input[type=number], [aria-valuenow], [aria-valuetext])', (els) =>
          els
            .map((e) => [e.getAttribute('aria-label') ?? '', e.value ?? '', e.getAttribute('value') ?? '', e.getAttribute('aria-valuenow') ?? '', e.getAttribute('aria-valuetext') ?? ''])
            .filter(([, ...values]) => values.some((v) => /NaN|Infinity|∞|(^|[^a-z])inf($|[^a-z])/i.test(v))),
        );
        assert.deepEqual(nonFinite, [], fail(step, 'a control shows a value that is not a number'));
        if (expect) {
          assert.equal(data.lesson, expect.lesson, fail(step, 'the reload opened another lesson'));
          assert.deepEqual(await lessonState(page), expect.state, fail(step, 'the reload changed the lesson'));
        }
        // After Back or Forward the page follows the address: the app's link is the address
        // (the app rewrites an address only when it left a part out, and its own never do).
        if (roll >= 70 && roll < 85) {
          await caughtUp(page).catch(() => {
            throw new Error(fail(step, `after ${log.at(-1)}, the address ${page.url()} and the app's link ${data.link} differ`));
          });
        }
        if (step % 10 === 9) links.push({ step, link: data.link, lesson: data.lesson, state: JSON.parse(data.lessonState) });
      }
      assertNoProblems(problems, `${backend.name} walk`);
      await page.close();

      // Every link picked up reopens its state in a page of its own. (What the browser
      // remembers cannot change that: what a link leaves out is the lesson's start.)
      for (const { step, link, lesson, state } of links) {
        const other = await openPage(browser.context, server.url);
        await other.page.setViewportSize(SIZE);
        await other.page.goto(`${base}${link}`);
        await waitUntilRunning(other.page);
        assert.equal((await dataset(other.page)).lesson, lesson, `the link of step ${step} opens another lesson: ${link}`);
        assert.deepEqual(await lessonState(other.page), state, `the link of step ${step} opens another state: ${link}`);
        assertNoProblems(other.problems, `the link of step ${step}`);
        await other.page.close();
      }
    });
  });
}
