// Shared by the browser tests: the server, chromium with each backend's flags, waiting for
// the first frame, screenshots and the pixel checks.

import { createRequire } from 'node:module';
import { after, before } from 'node:test';
import { mkdtemp, mkdir, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePng } from './png.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const REPO = path.resolve(here, '..', '..');
/** The web build (scripts/web.sh build). */
export const DIST = path.join(REPO, 'dist');
/** The static server, scripts/serve.mjs. */
export const SERVER = path.join(REPO, 'scripts', 'serve.mjs');
// playwright-core is pinned in scripts/package.json (with binaryen); resolve it from there.
const requireFromScripts = createRequire(path.join(REPO, 'scripts', 'package.json'));
export const { chromium } = requireFromScripts('playwright-core');

export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const RESULTS = process.env.ROTLAB_TEST_RESULTS ?? path.join(REPO, 'test-results', 'browser');
export const FIRST_FRAME_TIMEOUT_MS = 60_000;
export const VIEWPORT = { width: 1280, height: 800 };
/** The height of the windows of tests that read the page, not its look. Headless chromium
 * composites in software, and a frame of rotlab caused by input costs about 0.7 s at 1280×800
 * and half that at 1280×400 (docs/benchmarks.md, "Frames in headless chromium"). A test that
 * presses keys or opens links by the dozen spends most of its time in those frames. */
export const SHORT_HEIGHT = 400;
/** The window of tests that press keys and open links by the dozen: the wide layout at its
 * narrow end, and short. A frame costs two thirds of one at 1280×400 here. */
export const SHORT = { width: 900, height: SHORT_HEIGHT };
/** The window of tests that read the page and check only that it drew: a frame costs a third
 * of one at 1280×800 here. */
export const SMALL = { width: 640, height: SHORT_HEIGHT };

export const BASE_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
];
// The one mix that gives headless chromium a working WebGPU adapter (SwiftShader) here;
// others give an adapter that draws nothing (see shared/FACTS.md).
export const WEBGPU_FLAGS = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];
export const NO_GPU_FLAGS = ['--disable-gpu', '--disable-software-rasterizer'];

export const BACKENDS = [
  { name: 'WebGL2', query: 'webgl', expect: 'Gl', flags: BASE_FLAGS },
  { name: 'WebGPU', query: 'webgpu', expect: 'BrowserWebGpu', flags: [...BASE_FLAGS, ...WEBGPU_FLAGS] },
];

/** The page's base URL: $ROTLAB_URL (scripts/browser-tests.sh starts the server), or a server
 * on a free port started here, in this process, from `root` (default dist/). `root` given,
 * $ROTLAB_URL is not used. `.requests`: the paths asked of a server started here. */
export async function startServer({ root } = {}) {
  if (process.env.ROTLAB_URL && root === undefined) {
    return { url: process.env.ROTLAB_URL.replace(/\/?$/, '/'), close: async () => {} };
  }
  const { createRotlabServer } = await import(SERVER);
  const server = createRotlabServer({ root: root ?? DIST });
  // Every path asked of this server, in order (a test can count what the browser fetched).
  const requests = [];
  server.on('request', (req) => requests.push(req.url));
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', resolve);
  });
  return {
    url: `http://127.0.0.1:${server.address().port}/`,
    requests,
    close: () =>
      new Promise((resolve) => {
        server.close(resolve);
        server.closeAllConnections();
      }),
  };
}

/** The server for the tests of this file (see startServer): started before them, closed
 * after them. Read `.url` inside a test, once it is set. */
export function useServer() {
  const server = { url: undefined, close: async () => {} };
  before(async () => {
    Object.assign(server, await startServer());
  });
  after(async () => {
    await server.close();
  });
  return server;
}

/** A fresh chromium profile with `flags`; `serviceWorkers: 'block'` keeps pages from
 * registering service workers (crates/bench/web-bench.mjs --without-service-worker). */
export async function launch(flags, { viewport = VIEWPORT, serviceWorkers = 'allow' } = {}) {
  const profile = await mkdtemp(path.join(tmpdir(), 'rotlab-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    args: flags,
    headless: true,
    viewport,
    serviceWorkers,
  });
  return {
    context,
    async close() {
      await context.close().catch(() => {});
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** Chromium with `flags` (see launch) for the tests of the enclosing describe(), or of the
 * file: launched before them, closed after them. Read `.context` inside a test. */
export function useBrowser(flags) {
  const browser = { context: undefined, close: async () => {} };
  before(async () => {
    Object.assign(browser, await launch(flags));
  });
  after(async () => {
    await browser.close();
  });
  return browser;
}

/** Runs `fn(context)` in a chromium of its own with `flags` (and launch's `options`), and
 * closes it whatever happens. */
export async function withBrowser(flags, fn, options) {
  const browser = await launch(flags, options);
  try {
    return await fn(browser.context);
  } finally {
    await browser.close();
  }
}

/** A new page that records console errors, uncaught errors and requests to other origins. */
export async function openPage(context, baseUrl) {
  const page = await context.newPage();
  const problems = [];
  const origin = new URL(baseUrl).origin;
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console.error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
  page.on('request', (req) => {
    const url = req.url();
    if (!url.startsWith(`${origin}/`) && !url.startsWith('data:')) problems.push(`request to another origin: ${url}`);
  });
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()} ${req.failure()?.errorText}`));
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()} for ${res.url()}`);
  });
  const info = [];
  page.on('console', (msg) => {
    if (msg.type() === 'info') info.push(msg.text());
  });
  return { page, problems, info };
}

export const dataset = (page) => page.evaluate(() => ({ ...document.documentElement.dataset }));

/** Waits until rotlab is running: it has drawn its first frame and told the page what it
 * shows (lesson, link and backend, which web.rs writes on the second frame, then
 * `data-state="running"`); throws with the page's error box otherwise. Returns the `data-*`
 * attributes then. */
export async function waitUntilRunning(page) {
  await page.waitForFunction(
    () => ['running', 'error'].includes(document.documentElement.dataset.state),
    null,
    { timeout: FIRST_FRAME_TIMEOUT_MS, polling: 50 },
  );
  const data = await dataset(page);
  if (data.state === 'error') {
    const text = await page.locator('#error').innerText();
    throw new Error(`rotlab showed its error page instead of starting:\n${text}`);
  }
  await settle(page);
  return data;
}

/** Lets the frames that an input or a resize caused reach the screen. */
export async function settle(page, frames = 3) {
  await page.evaluate(
    (n) =>
      new Promise((resolve) => {
        const step = (left) => (left === 0 ? resolve() : requestAnimationFrame(() => step(left - 1)));
        step(n);
      }),
    frames,
  );
}

/** Waits until `data-lesson` is `id`. */
export async function waitForLesson(page, id, timeout = 10_000) {
  try {
    await page.waitForFunction((want) => document.documentElement.dataset.lesson === want, id, { timeout, polling: 20 });
  } catch {
    throw new Error(`expected lesson '${id}', the page shows '${(await dataset(page)).lesson}'`);
  }
  await settle(page);
}

/** Opens lesson `id` in the running page as a link does (the fragment changed: `#basis-3d` or
 * `#basis-3d?v=1&…`), and waits until it shows. */
export async function showLesson(page, id, fragment = `#${id}`) {
  await page.evaluate((h) => {
    location.hash = h;
  }, fragment);
  await waitForLesson(page, id);
}

/** A screenshot of the viewport, saved as RESULTS/NAME.png, decoded to RGBA. */
export async function screenshot(page, name) {
  const png = await page.screenshot({ type: 'png' });
  const file = path.join(RESULTS, `${name}.png`);
  await mkdir(path.dirname(file), { recursive: true });
  await writeFile(path.join(RESULTS, '.gitignore'), '# screenshots of the browser tests: never committed\n*\n');
  await writeFile(file, png);
  return { ...decodePng(png), file };
}

/** Clips a rectangle to the image. */
function clip(img, rect = {}) {
  const x0 = Math.max(0, Math.floor(rect.x ?? 0));
  const y0 = Math.max(0, Math.floor(rect.y ?? 0));
  const x1 = Math.min(img.width, Math.ceil((rect.x ?? 0) + (rect.width ?? img.width)));
  const y1 = Math.min(img.height, Math.ceil((rect.y ?? 0) + (rect.height ?? img.height)));
  return { x0, y0, x1, y1 };
}

/** How much of the image is something other than its commonest colour, and how many colours
 * it has: a blank canvas (the page background, or one flat clear colour) has ~0 and 1. */
export function blankness(img, rect) {
  const { x0, y0, x1, y1 } = clip(img, rect);
  const counts = new Map();
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const key = (img.data[i] << 16) | (img.data[i + 1] << 8) | img.data[i + 2];
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
  }
  const total = (x1 - x0) * (y1 - y0);
  const top = Math.max(...counts.values());
  return { otherFraction: 1 - top / total, colours: counts.size };
}

export function assertNonBlank(img, what) {
  const b = blankness(img);
  if (b.otherFraction < 0.01 || b.colours < 16) {
    throw new Error(
      `${what}: the canvas looks blank (${(100 * b.otherFraction).toFixed(2)}% of pixels differ from the commonest colour, ${b.colours} colours); see ${img.file}`,
    );
  }
  return b;
}

// rotrender's figure colours (crates/rotrender/src/scene.rs `colors`) in 8-bit sRGB.
export const FIGURE_COLOURS = {
  x: [227, 41, 43], // colors::X, the x axis
  y: [38, 158, 54], // colors::Y
  z: [38, 97, 235], // colors::Z
  vector: [199, 77, 217], // colors::VECTOR, a vector being transformed
  result: [204, 117, 20], // colors::VECTOR_RESULT
};
// shaders/scene.wgsl lights a face at 65% (turned away) to 100% (facing the light) of its
// colour. egui's text and lines in these colours sit at 100% and fade towards the (light)
// background, never darker, so the darker shades show that the 3D pass itself drew.
const SHADE_MIN = 0.62;
const SHADE_MAX = 1.03;
const SHADED_MAX = 0.92;
const TOLERANCE = 12;

/** For each named colour: pixels of it at any shade the scene shader gives (`total`), those
 * darker than egui would draw it (`shaded`), and the box around the shaded ones. */
export function countColours(img, names = Object.keys(FIGURE_COLOURS), rect) {
  const { x0, y0, x1, y1 } = clip(img, rect);
  const found = Object.fromEntries(names.map((n) => [n, { total: 0, shaded: 0, box: null }]));
  const entries = names.map((n) => {
    const c = FIGURE_COLOURS[n];
    if (!c) throw new Error(`unknown figure colour '${n}' (known: ${Object.keys(FIGURE_COLOURS).join(', ')})`);
    return [found[n], c, c[0] * c[0] + c[1] * c[1] + c[2] * c[2]];
  });
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const r = img.data[i];
      const g = img.data[i + 1];
      const b = img.data[i + 2];
      for (const [f, c, cc] of entries) {
        const s = (r * c[0] + g * c[1] + b * c[2]) / cc;
        if (s < SHADE_MIN || s > SHADE_MAX) continue;
        if (Math.abs(r - s * c[0]) > TOLERANCE || Math.abs(g - s * c[1]) > TOLERANCE || Math.abs(b - s * c[2]) > TOLERANCE) continue;
        f.total++;
        if (s <= SHADED_MAX) {
          f.shaded++;
          const box = (f.box ??= { x0: x, y0: y, x1: x, y1: y });
          box.x0 = Math.min(box.x0, x);
          box.y0 = Math.min(box.y0, y);
          box.x1 = Math.max(box.x1, x);
          box.y1 = Math.max(box.y1, y);
        }
        break;
      }
    }
  }
  return found;
}

/** The smallest rectangle around every shaded figure pixel found, or null. */
export function figureBounds(found) {
  const boxes = Object.values(found).map((f) => f.box).filter(Boolean);
  if (boxes.length === 0) return null;
  const x = Math.min(...boxes.map((b) => b.x0));
  const y = Math.min(...boxes.map((b) => b.y0));
  return { x, y, width: Math.max(...boxes.map((b) => b.x1)) - x + 1, height: Math.max(...boxes.map((b) => b.y1)) - y + 1 };
}

/** Fraction of pixels in a region that differ (any channel by more than 16) between two images. */
export function differingFraction(a, b, rect) {
  const { x0, y0, x1, y1 } = clip({ width: Math.min(a.width, b.width), height: Math.min(a.height, b.height) }, rect);
  let differing = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      const j = (y * b.width + x) * 4;
      if (
        Math.abs(a.data[i] - b.data[j]) > 16 ||
        Math.abs(a.data[i + 1] - b.data[j + 1]) > 16 ||
        Math.abs(a.data[i + 2] - b.data[j + 2]) > 16
      ) {
        differing++;
      }
    }
  }
  return differing / ((x1 - x0) * (y1 - y0));
}

/** Mean luminance (0–255) of an image. */
export function meanLuminance(img) {
  let sum = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    sum += 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2];
  }
  return sum / (img.data.length / 4);
}

/** Fails with every console error, uncaught error and foreign request the page had. */
export function assertNoProblems(problems, what) {
  if (problems.length > 0) {
    throw new Error(`${what}: the page reported problems:\n  ${problems.join('\n  ')}`);
  }
}

/** The parallel DOM (crates/rotlab/src/parallel_dom/): the page's controls as a screen reader
 * and the keyboard reach them. `control(page, 'radio', 'the long arc')` is the element with
 * that role and accessible name. */
export const control = (page, role, name) => page.locator('#a11y').getByRole(role, { name, exact: true });

/** Activates a control as assistive technology does: a click on the element itself (not a
 * pointer at a place on the canvas), then the frames that follow. */
export async function activate(page, locator) {
  await locator.evaluate((el) => el.click());
  await settle(page, 2);
}

/** Presses `key` `times` times with the keyboard focus on a control (a slider's arrow keys). */
export async function press(page, locator, key, times = 1) {
  await locator.focus();
  for (let i = 0; i < times; i++) await page.keyboard.press(key);
  await settle(page, 2);
}
