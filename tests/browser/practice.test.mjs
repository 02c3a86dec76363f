// Practice on the web: the exercise a link names is the one the native build generates, for
// every lesson's kinds (each lesson's exercises.txt, in crates/rotlab/src/lessons/<id>/, is the
// committed list that the cargo tests check natively). Exercises are made by the same
// WebAssembly whatever draws them, so one backend is enough: the first, WebGL2.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { mkdtemp, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { promisify } from 'node:util';
import { BACKENDS, REPO, SHORT, SHORT_HEIGHT, activate, assertNoProblems, control, dataset, openPage, settle, useBrowser, useServer, waitUntilRunning } from './helpers.mjs';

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

    // The app's worksheet in the browser: the same sheet as `rotlab worksheet` (every kind
    // twice, seed 0), printed from the page; on paper only the sheet. Read back from the PDF
    // the browser prints (pdftotext, which scripts/test.sh installs).
    test('"Worksheet (print)" prints the exercises, then the answer key, and nothing else', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}#rotation-2d`);
      await waitUntilRunning(page);
      // The print dialog would wait for a person: count the calls instead.
      await page.evaluate(() => {
        globalThis.printed = 0;
        globalThis.print = () => {
          globalThis.printed += 1;
        };
      });
      // The kinds as the Practice part names them ("1. read the angle", …).
      const kinds = await page.evaluate(() =>
        [...document.querySelectorAll('#a11y button')].map((b) => b.textContent).filter((t) => /^\d+\. /.test(t)),
      );
      assert.ok(kinds.length >= 5, `the kinds of §2.1: ${kinds}`);
      await activate(page, control(page, 'button', 'Worksheet (print)'));
      await page.waitForFunction(() => globalThis.printed === 1, null, { timeout: 10_000 });
      assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById('print')).display), 'none', 'not on screen');
      await page.emulateMedia({ media: 'print' });
      assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById('rotlab-canvas')).display), 'none', 'on paper, not the app');
      const dir = await mkdtemp(path.join(os.tmpdir(), 'rotlab-print-'));
      try {
        await writeFile(path.join(dir, 'sheet.pdf'), await page.pdf({ format: 'A4' }));
        const { stdout } = await promisify(execFile)('pdftotext', ['-layout', path.join(dir, 'sheet.pdf'), '-']);
        const text = stdout.replace(/[ \t]+/g, ' ');
        const sheetAt = text.indexOf('rotlab worksheet: §2.1 Rotation in two dimensions');
        const keyAt = text.indexOf('Answer key: §2.1 Rotation in two dimensions');
        assert.ok(sheetAt >= 0 && keyAt > sheetAt, `the sheet, then its key:\n${text.slice(0, 600)}`);
        assert.match(text, new RegExp(`${2 * kinds.length} exercises, seed 0`));
        // Every kind twice, taken in turn, numbered, on the sheet and again in the key.
        for (const part of [text.slice(sheetAt, keyAt), text.slice(keyAt)]) {
          let at = 0;
          for (let i = 0; i < 2 * kinds.length; i++) {
            const heading = `${i + 1}. ${kinds[i % kinds.length].replace(/^\d+\. /, '')}`;
            const found = part.indexOf(heading, at);
            assert.ok(found >= at, `'${heading}' in order`);
            at = found + heading.length;
          }
        }
        // Exercise 1 is number 0 of "read the angle", θ = 90° (exercises.txt): its link, and
        // its key's answer.
        assert.ok(text.includes('In rotlab: #rotation-2d?v=1&practice.kind=0&practice.number=0'));
        assert.match(text.slice(keyAt), /= 90°/);
      } finally {
        await rm(dir, { recursive: true, force: true });
      }
      assertNoProblems(problems, `${backend.name} worksheet`);
      await page.close();
    });
  });
}
