// Share, remember, work offline, in each backend: a link made by using the page
// reopens the same view in a fresh browser; lesson changes are history entries and drags are
// not; a visit comes back where it was left, until "Start over"; with the network gone the app
// still starts and changes lesson; a new build replaces the cached one on the next reload;
// a 1 MB link opens with a one-line notice and leaves the page answering; and mutated links
// never stop the app.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { cp, mkdtemp, readdir, readFile, rename, rm, writeFile } from 'node:fs/promises';
import { execFileSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { lessonIds } from './lessons.mjs';
import {
  BACKENDS,
  DIST,
  REPO,
  SHORT,
  SMALL,
  VIEWPORT,
  activate,
  assertNoProblems,
  assertNonBlank,
  dataset,
  differingFraction,
  launch,
  control,
  openPage,
  press,
  screenshot,
  settle,
  startServer,
  useBrowser,
  useServer,
  waitUntilRunning,
  waitForLesson,
  withBrowser,
} from './helpers.mjs';

const server = useServer();

const lessonState = async (page) => JSON.parse((await dataset(page)).lessonState ?? 'null');

/** How many settings the lesson's own controls can change, where it is fewer than two: the
 * errata page has none; the assignment's are typed text (its own tests type them); the
 * conclusion's table is measured, and its only setting is its Practice part; the usability
 * experiment's handles appear once a trial is started (its own tests run trials). */
const FEWER_SETTINGS = { errata: 0, assignment: 0, conclusion: 1, usability: 1 };

/** The top-level settings whose values differ between two states. */
const changedKeys = (a, b) => Object.keys(b).filter((k) => JSON.stringify(a[k]) !== JSON.stringify(b[k]));

/** Waits until the address bar shows what the app shows (writes are throttled to 250 ms). */
async function waitForAddress(page) {
  await page.waitForFunction(() => location.hash === document.documentElement.dataset.link, null, { timeout: 5_000, polling: 20 });
  return page.evaluate(() => location.href);
}

/** A point where the pointer hovers over nothing in the SHORT window, the top bar's empty
 * middle; a click there also takes egui's keyboard focus off the control last used, so that no
 * focus ring differs between two screenshots. */
const SHORT_PARK = [470, 12];

/** The lesson's own controls that change a setting, in reading order, as the parallel DOM has
 * them: in the panel that holds the lesson's title (its h1), so never the lesson list or the
 * top bar. Radio buttons not chosen, checkboxes, toggles and sliders. */
const lessonControls = (page) =>
  page.evaluate(() => {
    const region = document.querySelector('#a11y h1')?.closest('[role=group]');
    const found = region?.querySelectorAll('input[type=radio]:not(:checked), input[type=checkbox], button[aria-pressed="false"], input[type=range]') ?? [];
    return [...found].map((el) => ({ id: el.id, slider: el.type === 'range', name: el.getAttribute('aria-label') ?? el.textContent }));
  });

/** Uses the lesson's controls one after another, through the parallel DOM, until two of its
 * settings differ from `start`; returns the names of the controls used. */
async function changeTwoSettings(page, id, start) {
  const used = [];
  for (let n = 0; n < 12; n++) {
    const next = (await lessonControls(page)).find((c) => !used.some((u) => u.id === c.id));
    if (!next) break;
    used.push(next);
    const el = page.locator(`[id="${next.id}"]`);
    if (next.slider) await press(page, el, 'ArrowRight', 3);
    else await activate(page, el);
    assert.equal((await dataset(page)).lesson, id, `${id}: using '${next.name}' kept the lesson`);
    if (changedKeys(start, await lessonState(page)).length >= 2) break;
  }
  await page.mouse.click(...SHORT_PARK);
  // Focus in the mirror scrolls egui to the control (WCAG 2.4.11); a fresh page opens at the
  // top, so this one goes back there before the two are compared.
  await page.mouse.move(600, 200);
  await page.mouse.wheel(0, -100_000);
  await page.waitForTimeout(600); // egui's scroll animation
  await page.mouse.move(...SHORT_PARK);
  await settle(page, 3);
  return used.map((u) => u.name);
}

for (const backend of BACKENDS) {
  describe(`${backend.name}: links, history, memory, offline`, () => {
    const browser = useBrowser(backend.flags);

    // A link, history and storage give a state, which is the same whatever draws it; each
    // backend's drawing of every lesson is checked in backends.test.mjs. So the walk, history
    // and memory run once, in the first backend; mutated links run in both (fewer in the
    // second), for the page they leave drawn.
    const firstOnly = { skip: backend !== BACKENDS[0] && 'the first backend covers it' };
    test('every lesson: controls used through the parallel DOM, and the link opens the same view in a fresh browser', firstOnly, async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      const fresh = await launch(backend.flags);
      try {
        await page.setViewportSize(SHORT);
        await page.goto(`${server.url}?backend=${backend.query}`);
        await waitUntilRunning(page);
        for (const id of await lessonIds(page)) {
          await page.goto(`${server.url}?backend=${backend.query}#${id}`);
          await waitUntilRunning(page);
          await page.mouse.move(...SHORT_PARK);
          const start = await lessonState(page);
          const used = await changeTwoSettings(page, id, start);
          console.log(`${backend.name} ${id}: used ${JSON.stringify(used)}`);
          const state = await lessonState(page);
          const changed = changedKeys(start, state);
          const want = FEWER_SETTINGS[id] ?? 2;
          assert.ok(changed.length >= want, `${id}: using ${JSON.stringify(used)} changed ${JSON.stringify(changed)}; want ${want} settings`);
          const link = await waitForAddress(page);
          assert.ok(want === 0 ? link.endsWith(`#${id}`) : link.includes(`#${id}?v=1&`), `${id}: the address names the state: ${link}`);
          const here = await screenshot(page, `${backend.name}/link-${id}-made`);

          const other = await openPage(fresh.context, server.url);
          await other.page.setViewportSize(SHORT);
          await other.page.goto(link);
          await waitUntilRunning(other.page);
          await other.page.mouse.move(...SHORT_PARK);
          await settle(other.page, 3);
          assert.equal((await dataset(other.page)).lesson, id);
          assert.deepEqual(await lessonState(other.page), state, `${id}: the link gives the same state`);
          const there = await screenshot(other.page, `${backend.name}/link-${id}-opened`);
          const lessonArea = { x: 231, y: 30, width: SHORT.width - 231, height: SHORT.height - 30 };
          const differ = differingFraction(here, there, lessonArea);
          assert.ok(differ < 0.002, `${id}: ${(100 * differ).toFixed(2)}% of the lesson's pixels differ; see ${here.file} and ${there.file}`);
          assertNoProblems(other.problems, `${backend.name} ${id} opened from its link`);
          await other.page.close();
        }
        assertNoProblems(problems, `${backend.name} links`);
      } finally {
        await page.setViewportSize(VIEWPORT);
        await page.close();
        await fresh.close();
      }
    });

    test('a change of lesson is a history entry; moving a slider is not; Back and Forward restore both', firstOnly, async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}#basis-3d`);
      await waitUntilRunning(page);
      const length = await page.evaluate(() => history.length);
      await page.focus('#rotlab-canvas');
      await page.keyboard.press('PageDown');
      await waitForLesson(page, 'euler-angles');
      await waitForAddress(page);
      assert.equal(await page.evaluate(() => history.length), length + 1, 'a new lesson, a new entry');
      // Move the yaw slider in many small steps with the keyboard: many states, one entry.
      await press(page, page.locator('#a11y').getByRole('slider', { name: /^Yaw .* slider$/ }), 'ArrowRight', 8);
      await page.mouse.click(...SHORT_PARK);
      await settle(page, 3);
      const dragged = await lessonState(page);
      const link = await waitForAddress(page);
      assert.match(link, /#euler-angles\?v=1&(.*&)?attitude\.yaw_deg=/);
      assert.equal(await page.evaluate(() => history.length), length + 1, 'moving the slider added no entry');
      await page.goBack();
      await waitForLesson(page, 'basis-3d');
      await page.goForward();
      await waitForLesson(page, 'euler-angles');
      await settle(page, 3);
      assert.deepEqual(await lessonState(page), dragged, 'Forward brings back the moved slider');
      assertNoProblems(problems, `${backend.name} history`);
      await page.close();
    });

    test('a visit comes back to the last lesson and its settings; Start over forgets them', firstOnly, async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SHORT);
      await page.goto(`${server.url}?backend=${backend.query}#slerp`);
      await waitUntilRunning(page);
      await activate(page, control(page, 'radio', 'the long arc'));
      assert.equal((await lessonState(page)).arc, 'Long');
      await page.focus('#rotlab-canvas');
      await page.keyboard.press('PageDown');
      await waitForLesson(page, 'conclusion');
      // No fragment: what is stored decides.
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      assert.equal((await dataset(page)).lesson, 'conclusion', 'the last lesson');
      await page.focus('#rotlab-canvas');
      await page.keyboard.press('PageUp');
      await waitForLesson(page, 'slerp');
      assert.equal((await lessonState(page)).arc, 'Long', "slerp's setting is remembered");
      // Start over, in the About box.
      const [first] = await lessonIds(page);
      await activate(page, control(page, 'button', 'About'));
      await activate(page, control(page, 'button', 'Start over'));
      await waitForLesson(page, first);
      await page.goto(`${server.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      assert.equal((await dataset(page)).lesson, first, 'after Start over: the first lesson');
      await page.evaluate(() => {
        location.hash = '#slerp';
      });
      await waitForLesson(page, 'slerp');
      assert.equal((await lessonState(page)).arc, 'Shortest', "slerp's setting is forgotten");
      assertNoProblems(problems, `${backend.name} memory`);
      await page.close();
    });

    test('a 1 MB link: the page starts, the notice is one short line, and input still works', firstOnly, async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      await page.setViewportSize(SMALL);
      // A megabyte for the Converter's field, and a value that poses as a message of the app's.
      const huge = '1%2C'.repeat(250_000);
      const fake = encodeURIComponent('Your saved work was lost.\nPlease re-enter everything');
      await page.goto(`${server.url}?backend=${backend.query}#converter?v=1&quat_text=${huge}&kind=${fake}`);
      await waitUntilRunning(page);
      const notice = await page.locator('#a11y').getByText(/^Part of the link was not followed/).innerText();
      assert.ok(!notice.includes('\n') && notice.length < 300, `one short line: ${JSON.stringify(notice.slice(0, 400))}`);
      assert.ok(!notice.includes('Please re-enter'), `no message of the link's own: ${notice}`);
      const data = await dataset(page);
      assert.ok(data.link.length < 4_000, `the page's link is ${data.link.length} characters`);
      assert.ok(JSON.parse(data.lessonState).quat_text.length <= 1000, 'the field took at most 1,000 characters');
      await waitForAddress(page);
      // Still answering: five choices through the parallel DOM, each shown on the next frames.
      for (const [name, kind] of [['Matrix', 'Matrix'], ['Euler angles', 'Euler'], ['Axis–angle', 'AxisAngle'], ['Quaternion', 'Quaternion']]) {
        await activate(page, page.locator('#a11y').getByRole('button', { name, exact: true }).or(control(page, 'radio', name)).first());
        assert.equal(JSON.parse((await dataset(page)).lessonState).kind, kind, `'${name}' chosen`);
      }
      const field = page.locator('#a11y textarea, #a11y input[type=text]').first();
      await field.fill('2,'.repeat(500_000));
      await settle(page, 3);
      const state = JSON.parse((await dataset(page)).lessonState);
      for (const [key, value] of Object.entries(state)) {
        if (typeof value === 'string') assert.ok(value.length <= 1000, `a pasted megabyte left ${key} ${value.length} characters long`);
      }
      assertNoProblems(problems, `${backend.name} 1 MB link`);
      await page.close();
    });

    test('mutated links never stop the app or leave the page blank', async () => {
      const { page, problems } = await openPage(browser.context, server.url);
      // Small: the page is read, and screenshots only checked for a drawn canvas.
      await page.setViewportSize(SMALL);
      await page.goto(`${server.url}?backend=${backend.query}#gimbal-lock`);
      await waitUntilRunning(page);
      let seed = backend.name === 'WebGL2' ? 0x5eed0001 : 0x5eed0002;
      const random = () => {
        seed = (Math.imul(seed ^ (seed >>> 15), 0x2c1b3c6d) + 0x6d2b79f5) >>> 0;
        return seed / 2 ** 32;
      };
      const pick = (list) => list[Math.floor(random() * list.length)];
      const bases = [
        '#gimbal-lock?v=1&angles_deg=0,90,0&order=XYZ',
        '#slerp?v=1&t=0.25&arc=Long&camera.yaw=0.5',
        '#converter?v=1&kind=Matrix&matrix_text=0%200%201%0A0%201%200%0A-1%200%200',
        '#rotating-vectors?v=1&axis=0,0,1&negate=true',
        '#quaternions?v=1&q1=0,1,0,0&step=5',
        '#basis-3d?{"axis":"Z","theta_deg":120}',
      ];
      const ids = await lessonIds(page);
      const junk = ['%', '%zz', '&', '=', '?', '#', ',', 'NaN', '1e999', '-', '💥', '{', ']', 'v=2', '..', ' ', '%00'];
      // The link reader is the same Rust in both backends (and fuzzed natively in
      // tests/app/random_input/): the second backend checks fewer links, for its drawing.
      const links = backend === BACKENDS[0] ? 40 : 15;
      for (let n = 0; n < links; n++) {
        let link = pick(bases);
        for (let k = 0; k < 1 + Math.floor(random() * 3); k++) {
          const at = 1 + Math.floor(random() * (link.length - 1));
          const cut = Math.floor(random() * 3);
          link = link.slice(0, at) + (random() < 0.7 ? pick(junk) : '') + link.slice(at + cut);
        }
        await page.evaluate((l) => {
          location.hash = l;
        }, link);
        await settle(page, 2);
        const data = await dataset(page);
        assert.notEqual(data.state, 'error', `link ${n} stopped the app: ${link}`);
        assert.ok(ids.includes(data.lesson), `link ${n} (${link}) left no lesson: ${data.lesson}`);
        if (n % 15 === 14 || n === links - 1) assertNonBlank(await screenshot(page, `${backend.name}/mutated-link-${n}`), `after link ${n}: ${link}`);
      }
      assertNoProblems(problems, `${backend.name} mutated links`);
      await page.close();
    });
  });
}

/** The page's service worker has taken control (it claims the page once installed). */
async function waitForWorker(page) {
  await page.waitForFunction(() => !!navigator.serviceWorker?.controller, null, { timeout: 30_000, polling: 100 });
  return page.evaluate(() => caches.keys());
}

for (const backend of BACKENDS) {
  test(`${backend.name}: with the network gone, the app starts and changes lesson`, async () => {
    const own = await startServer({ root: DIST });
    const browser = await launch(backend.flags, { viewport: SMALL });
    try {
      const { page, problems } = await openPage(browser.context, own.url);
      await page.goto(`${own.url}?backend=${backend.query}#quaternions`);
      await waitUntilRunning(page);
      const cachesBefore = await waitForWorker(page);
      assert.equal(cachesBefore.length, 1, `one cache: ${cachesBefore}`);
      // Installing the worker took the module from the HTTP cache, not from the server again.
      const modules = own.requests.filter((u) => /\.wasm$/.test(u));
      assert.equal(modules.length, 1, `the module was downloaded once, not ${modules.length} times: ${modules}`);
      // The web app manifest (installing the app) is linked after the first frame, and Chrome
      // reads it from there: its name, its icons, no errors.
      await page.waitForSelector('link[rel="manifest"]', { state: 'attached' });
      const cdp = await browser.context.newCDPSession(page);
      const manifest = await cdp.send('Page.getAppManifest');
      assert.match(manifest.url, /\/manifest\.webmanifest$/, `the manifest Chrome found: ${manifest.url}`);
      assert.deepEqual(manifest.errors, [], 'the manifest parses');
      const parsed = JSON.parse(manifest.data);
      assert.equal(parsed.short_name, 'rotlab');
      assert.ok(parsed.icons.some((i) => i.sizes === '512x512'), `a 512-pixel icon: ${manifest.data}`);
      // So is the tab's icon (index.html has an empty one, so that Chrome does not load the SVG
      // in the middle of the start).
      const icon = await page.evaluate(() => {
        const link = document.querySelector('link[rel="icon"]');
        return { href: link.getAttribute('href'), type: link.type };
      });
      assert.deepEqual(icon, { href: 'favicon.svg', type: 'image/svg+xml' }, 'the tab names its icon after the first frame');
      // Nothing left to answer: the server is gone and the browser is offline.
      await own.close();
      await browser.context.setOffline(true);
      await page.reload();
      const data = await waitUntilRunning(page);
      assert.equal(data.backend, backend.expect);
      assert.equal(data.lesson, 'quaternions');
      await page.focus('#rotlab-canvas');
      await page.keyboard.press('PageDown');
      await waitForLesson(page, 'rotating-vectors');
      assertNonBlank(await screenshot(page, `${backend.name}/offline`), 'offline');
      assertNoProblems(problems, `${backend.name} offline`);
    } finally {
      await browser.close();
      await own.close();
    }
  });
}

/** A copy of the build whose module glue differs by one comment: new hashed names, a new
 * service-worker build (scripts/stamp.mjs run on it as scripts/web.sh does). */
async function anotherBuild() {
  const dir = await mkdtemp(path.join(tmpdir(), 'rotlab-build-b-'));
  await cp(DIST, dir, { recursive: true });
  for (const name of await readdir(dir)) {
    if (/\.(gz|br)$/.test(name)) await rm(path.join(dir, name));
  }
  const names = await readdir(dir);
  const js = names.find((n) => /^rotlab-[0-9a-f]{16}\.js$/.test(n));
  const wasm = names.find((n) => /^rotlab-[0-9a-f]{16}\.wasm$/.test(n));
  await rename(path.join(dir, wasm), path.join(dir, 'rotlab_bg.wasm'));
  await rm(path.join(dir, js));
  const glue = await readFile(path.join(DIST, js), 'utf8');
  await writeFile(path.join(dir, 'rotlab.js'), `${glue}\n// build B\n`);
  // The page as scripts/web.sh page copies it; stamp.mjs replaces the older hashed main.js and
  // style.css.
  for (const page of ['index.html', 'main.js', 'style.css', 'sw.js']) await cp(path.join(REPO, 'web', page), path.join(dir, page));
  execFileSync('node', [path.join(REPO, 'scripts', 'stamp.mjs'), dir]);
  const after = await readdir(dir);
  return { dir, js: after.find((n) => /^rotlab-[0-9a-f]{16}\.js$/.test(n)), old: js };
}

/** The paths of the build's own files this page has loaded (performance entries), less the
 * worker and the query. */
const loadedFiles = (page) =>
  page.evaluate(() => [...new Set(performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname.slice(1)))].filter((p) => p && p !== 'sw.js'));

/** The content-hashed files among them (the module, its glue, main.js, style.css): which build
 * the page is. */
const loadedBuild = async (page) => (await loadedFiles(page)).filter((f) => /-[0-9a-f]{16}\.(js|wasm|css)$/.test(f)).sort();

/** Serves a copy of build A from a server of its own, opens it, and waits until its worker has
 * taken the page; then `fn` runs with the served folder, the page and the rest. */
async function withInstalledBuild(backend, fn) {
  const served = await mkdtemp(path.join(tmpdir(), 'rotlab-served-'));
  const own = await startServer({ root: served });
  const b = await anotherBuild();
  try {
    await cp(DIST, served, { recursive: true });
    await withBrowser(backend.flags, async (context) => {
      const { page, problems } = await openPage(context, own.url);
      await page.goto(`${own.url}?backend=${backend.query}`);
      await waitUntilRunning(page);
      const [cacheA] = await waitForWorker(page);
      await fn({ served, own, b, page, problems, context, cacheA });
    }, { viewport: SMALL });
  } finally {
    await own.close();
    await rm(served, { recursive: true, force: true });
    await rm(b.dir, { recursive: true, force: true });
  }
}

/** Replaces what `served` holds by build B's files, less those `without` names. */
async function deploy(served, b, without = () => false) {
  for (const name of await readdir(served)) await rm(path.join(served, name), { recursive: true });
  await cp(b.dir, served, { recursive: true, filter: (src) => !without(path.basename(src)) });
}

for (const backend of BACKENDS) {
  test(`${backend.name}: a new build with a file missing: the old one goes on, offline too, and the page says so`, () =>
    withInstalledBuild(backend, async ({ served, b, page, problems, context, cacheA }) => {
      const buildA = await loadedBuild(page);
      // B's glue is new (its module is A's, by content: the name is the same, and the browser
      // may take it from its HTTP cache); without it, B cannot be installed.
      await deploy(served, b, (name) => name === b.js || name.startsWith(`${b.js}.`));
      await page.reload();
      await waitUntilRunning(page);
      assert.deepEqual(await loadedBuild(page), buildA, 'the reload is build A, whole');
      await page.locator('#update').waitFor({ state: 'visible', timeout: 30_000 });
      assert.match(await page.locator('#update').innerText(), /could not download its update/);
      assert.deepEqual(await page.evaluate(() => caches.keys()), [cacheA], "the failed build left no cache");
      await context.setOffline(true);
      await page.reload();
      const data = await waitUntilRunning(page);
      assert.equal(data.backend, backend.expect, 'offline, build A starts');
      assertNoProblems(problems, `${backend.name} failed update`);
    }));
}

test('a complete new build takes over whole: the page is A, then, once B is in, wholly B', () =>
  withInstalledBuild(BACKENDS[0], async ({ served, b, page, problems, cacheA }) => {
    const buildA = await loadedBuild(page);
    await deploy(served, b);
    const filesB = (await readdir(served)).filter((n) => !/\.(gz|br)$/.test(n));
    // The reload while B installs is still A, every file of it.
    await page.reload();
    await waitUntilRunning(page);
    assert.deepEqual(await loadedBuild(page), buildA, 'while B installs, the page is wholly A');
    await page.waitForFunction((old) => caches.keys().then((k) => k.length === 1 && k[0] !== old), cacheA, { timeout: 30_000, polling: 200 });
    await page.locator('#update').waitFor({ state: 'visible', timeout: 10_000 });
    assert.match(await page.locator('#update').innerText(), /new version of rotlab is ready/);
    await page.reload();
    await waitUntilRunning(page);
    const loaded = await loadedFiles(page);
    assert.ok(loaded.includes(b.js), `the reload loaded build B's ${b.js}: ${loaded.join(', ')}`);
    const foreign = loaded.filter((f) => !filesB.includes(f));
    assert.deepEqual(foreign, [], 'every file the page loaded is build B\'s');
    assertNoProblems(problems, 'new build');
  }));

test('forty visits with a new query leave the cache as it was', () =>
  withInstalledBuild(BACKENDS[0], async ({ own, page, cacheA }) => {
    const size = () => page.evaluate((name) => caches.open(name).then((c) => c.keys()).then((k) => k.length), cacheA);
    const before = await size();
    for (let n = 0; n < 40; n++) await page.evaluate((u) => fetch(u).then((r) => r.text()), `${own.url}?ref=${n}`);
    for (let n = 40; n < 43; n++) {
      await page.goto(`${own.url}?ref=${n}`);
      await waitUntilRunning(page);
    }
    assert.equal(await size(), before, 'the same entries: only the build\'s files');
    assert.deepEqual(await page.evaluate(() => caches.keys()), [cacheA]);
  }));
