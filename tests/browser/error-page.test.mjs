// When rotlab cannot start, the page says why in words: never a blank page. When it starts
// slowly, the page says that it is loading. Small windows: the words are read, not the look.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  BASE_FLAGS,
  FIRST_FRAME_TIMEOUT_MS,
  NO_GPU_FLAGS,
  SMALL,
  openPage,
  screenshot,
  useServer,
  waitUntilRunning,
  withBrowser,
} from './helpers.mjs';

const server = useServer();

/** The one console.error a failure may cause: the page's own account of it, as main.js's
 * fail() logs it (`rotlab: MESSAGE (DETAIL)`), from what the error box shows. Anything else
 * in openPage's list (another console error, an uncaught error, a request to another origin,
 * a failed request, an HTTP error) fails the test. */
async function expectedProblems(page) {
  const [message, detail] = await page.evaluate(() => [
    document.getElementById('error-message').textContent,
    document.getElementById('error-detail').textContent,
  ]);
  return [`console.error: rotlab: ${message}${detail ? ` (${detail})` : ''}`];
}

/** Loads `url` and returns the error box's text once it shows; fails on any problem the page
 * reports beyond its own account of the failure. */
async function errorText(context, url, name) {
  const { page, problems } = await openPage(context, server.url);
  await page.goto(url);
  await page.locator('#error').waitFor({ state: 'visible', timeout: FIRST_FRAME_TIMEOUT_MS });
  const message = (await page.locator('#error-message').innerText()).trim();
  const text = await page.locator('#error').innerText();
  assert.equal(await page.locator('#loading').isHidden(), true, 'the loading screen is gone');
  assert.equal(await page.evaluate(() => document.documentElement.dataset.state), 'error');
  assert.equal(await page.evaluate(() => document.documentElement.dataset.firstFrameMs), undefined, 'no frame was drawn');
  // The loading screen's timer (a second after the navigation) does not bring it back over the box.
  await page.waitForFunction(() => performance.now() > 1200);
  assert.equal(await page.locator('#loading').isHidden(), true, 'the loading screen stays away after a second');
  await screenshot(page, `error/${name}`);
  assert.deepEqual(problems, await expectedProblems(page), `${name}: the page reports its own account of the failure and nothing else`);
  await page.close();
  return { message, text };
}

test('with WebGPU and WebGL2 both unavailable the error page explains', () =>
  withBrowser([...BASE_FLAGS, ...NO_GPU_FLAGS], async (context) => {
    const { message, text } = await errorText(context, server.url, 'no-gpu');
    assert.match(text, /rotlab could not start/);
    assert.ok(message.length > 20, `a message in words, got '${message}'`);
    assert.match(text, /WebGPU/);
    assert.match(text, /WebGL2/);
  }, { viewport: SMALL }));

test('a forced backend the browser lacks, or an unknown one, is explained', () =>
  withBrowser(BASE_FLAGS, async (context) => {
    // BASE_FLAGS: WebGL2 only, no WebGPU adapter
    const gpu = await errorText(context, `${server.url}?backend=webgpu`, 'no-webgpu');
    assert.match(gpu.text, /WebGPU/);
    assert.ok(gpu.message.length > 20, `a message in words, got '${gpu.message}'`);
    const bogus = await errorText(context, `${server.url}?backend=bogus`, 'unknown-backend');
    assert.match(bogus.text, /unknown backend 'bogus'/);
  }, { viewport: SMALL }));

test('a lost WebGL context stops the app with a message, not a frozen canvas', () =>
  withBrowser(BASE_FLAGS, async (context) => {
    const { page, problems } = await openPage(context, server.url);
    await page.goto(`${server.url}?backend=webgl`);
    await waitUntilRunning(page);
    assert.deepEqual(problems, [], 'no problem before the context is lost');
    await page.evaluate(() =>
      document.getElementById('rotlab-canvas').getContext('webgl2').getExtension('WEBGL_lose_context').loseContext(),
    );
    await page.locator('#error').waitFor({ state: 'visible', timeout: 10_000 });
    assert.match(await page.locator('#error-title').innerText(), /rotlab stopped/);
    assert.match(await page.locator('#error-message').innerText(), /graphics context/);
    await screenshot(page, 'error/context-lost');
    assert.deepEqual(problems, await expectedProblems(page), 'the page reports its own account of the loss and nothing else');
  }, { viewport: SMALL }));

test('a browser whose WebAssembly lacks SIMD is told so before the download fails', () =>
  withBrowser(BASE_FLAGS, async (context) => {
    // No flag turns SIMD off in this chromium, so the page is given a WebAssembly.validate that
    // refuses every module, as an engine without SIMD refuses main.js's probe. The probe itself
    // is real: every other test starts the app, which means it validated.
    await context.addInitScript(() => {
      WebAssembly.validate = () => false;
    });
    const { message, text } = await errorText(context, server.url, 'no-simd');
    assert.match(text, /rotlab could not start/);
    assert.match(message, /WebAssembly without its SIMD instructions/);
    assert.match(message, /Safari 16\.4/);
  }, { viewport: SMALL }));

test('a slow download shows the loading screen after a second, then the app replaces it', () =>
  withBrowser(BASE_FLAGS, async (context) => {
    const { page, problems } = await openPage(context, server.url);
    let release;
    const held = new Promise((resolve) => {
      release = resolve;
    });
    await page.route(/\.wasm$/, async (route) => {
      await held;
      await route.continue();
    });
    await page.goto(`${server.url}?backend=webgl`, { waitUntil: 'commit' });
    const loading = page.locator('#loading');
    await page.waitForLoadState('domcontentloaded'); // main.js is running
    // A load that takes under a second shows no flash of it (main.js shows it after 1 s): at
    // DOMContentLoaded it is hidden and not laid out...
    const early = await page.evaluate(() => ({
      elapsed: performance.now(),
      hidden: document.getElementById('loading').hidden,
      display: getComputedStyle(document.getElementById('loading')).display,
    }));
    if (early.elapsed < 900) {
      assert.equal(early.hidden, true, `the loading screen waits a second to appear: ${JSON.stringify(early)}`);
      assert.equal(early.display, 'none', `hidden means not laid out: ${JSON.stringify(early)}`);
    } else {
      console.log(`# skipped the check of the first second: the page took ${early.elapsed.toFixed(0)} ms to start`);
    }
    // ...a longer one shows it a second after the navigation, and says what is happening.
    await loading.waitFor({ state: 'visible', timeout: 10_000 });
    const shownAt = await page.evaluate(() => performance.getEntriesByName('rotlab:loading-shown')[0]?.startTime);
    assert.ok(shownAt >= 1000 && shownAt < 2000, `the loading screen appeared ${shownAt} ms after the navigation, not a second`);
    assert.match(await page.locator('#loading-text').innerText(), /Downloading/);
    await screenshot(page, 'error/slow-download');
    release();
    await waitUntilRunning(page);
    assert.equal(await loading.isHidden(), true, 'the loading screen is gone');
    assert.deepEqual(problems, [], 'a slow download is not a problem');
  }, { viewport: SMALL }));
