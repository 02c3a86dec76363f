#!/usr/bin/env node
// Measures rotlab's web build: download sizes, time from navigation to the first frame in each
// backend (headless chromium, from localhost), and memory after visiting every lesson; and the
// same first frame and sizes for an empty eframe + wgpu app (crates/bench/floor-web: a heading and a
// side panel of ten labels, built with the same profile and wasm-bindgen settings, once, into
// target/floor-web-dist/), interleaved with rotlab run by run, as ratios.
//
//   bash scripts/web.sh build && node crates/bench/web-bench.mjs [--runs 5] [--json FILE] [--starts-only]
//     [--without-service-worker] [--settle-ms 1000]
//
// A cold load is a visit with nothing cached, in a browser that is already running, as a
// reader's first visit is: chromium starts with a fresh profile, and the page is opened
// --settle-ms after it (default 1000; 0 opens it at once, as this script did before
// 2026-12-17). Chromium's own start (its GPU process with SwiftShader) runs for a few hundred
// milliseconds after launch here, and a page opened during it began loading 60 to 475 ms after
// its navigation, by chance, in either app (docs/benchmarks-history.md).
//
// ROTLAB_CHROMIUM_FLAGS adds chromium flags to every launch, both apps (e.g.
// --js-flags=--no-wasm-lazy-compilation, to tell how much of a step is V8 compiling code on
// its first call).
//
// Prints Markdown tables (for docs/benchmarks.md) and, with --json, writes the raw
// figures. Every run uses a fresh chromium profile, so nothing is cached between runs.

import { execFileSync } from 'node:child_process';
import { readdir, readFile, stat, writeFile } from 'node:fs/promises';
import { cpus, loadavg, totalmem } from 'node:os';
import path from 'node:path';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';
import { FLOOR_DIST, buildFloor } from './floor.mjs';
import {
  BACKENDS,
  CHROMIUM,
  DIST,
  REPO,
  dataset,
  launch,
  openPage,
  startServer,
  waitUntilRunning,
  waitForLesson,
} from '../../tests/browser/helpers.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
function usage(message) {
  console.error(`web-bench.mjs: ${message}`);
  process.exit(2);
}
const RUNS = Number(opt('--runs', '5'));
const SETTLE_MS = Number(opt('--settle-ms', '1000'));
if (!Number.isInteger(RUNS) || RUNS < 1) usage(`--runs takes a whole number, 1 or more (got ${opt('--runs')})`);
if (!Number.isFinite(SETTLE_MS) || SETTLE_MS < 0) usage(`--settle-ms takes milliseconds, 0 or more (got ${opt('--settle-ms')})`);
const JSON_OUT = opt('--json', null);
// --starts-only: only the first frames (cold and repeat visits) and sizes: no drag, no walk.
const STARTS_ONLY = args.includes('--starts-only');
// --without-service-worker: rotlab's page may not register its service worker (the empty app
// has none), to tell what working offline costs a repeat visit.
const ROTLAB_LAUNCH = args.includes('--without-service-worker') ? { serviceWorkers: 'block' } : {};
const EXTRA_FLAGS = (process.env.ROTLAB_CHROMIUM_FLAGS ?? '').split(/\s+/).filter(Boolean);
// Cold loads of both apps run in the same browser set-up (the walk reads precise memory).
const COLD_FLAGS = [...EXTRA_FLAGS, '--enable-precise-memory-info'];

const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  if (!s.length) return NaN; // a mark the page did not set
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
/** A 95 % interval for median(a) / median(b): each app's runs resampled with replacement on
 * their own (the repeat visits are not interleaved run by run, so not as pairs), 2,000 times,
 * from a fixed seed (the same times print the same interval). With 15 runs a side, a cold
 * first frame's interval was 0.11–0.23 wide: a ratio that close to a target is neither met nor
 * missed by one run. */
function ratioInterval(a, b, draws = 2000) {
  let state = 0x2545f491; // xorshift32
  const random = () => {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    return (state >>> 0) / 2 ** 32;
  };
  const resample = (xs) => xs.map(() => xs[Math.floor(random() * xs.length)]);
  const ratios = Array.from({ length: draws }, () => median(resample(a)) / median(resample(b)));
  ratios.sort((p, q) => p - q);
  return [ratios[Math.floor(0.025 * draws)], ratios[Math.ceil(0.975 * draws) - 1]];
}
const interval = (a, b) => ratioInterval(a, b).map((x) => x.toFixed(2)).join('–');
const mb = (n) => (n / 1e6).toFixed(2);
const kb = (n) => (n / 1e3).toFixed(1);

/** Raw, gzip -9 and brotli q11 sizes of every file the page in `dir` loads. */
async function sizes(dir = DIST) {
  const rows = [];
  for (const name of (await readdir(dir)).sort()) {
    if (name.endsWith('.gz') || name.endsWith('.br')) continue;
    const raw = await readFile(path.join(dir, name));
    const variant = async (ext, make) => {
      try {
        return (await stat(path.join(dir, name + ext))).size;
      } catch {
        return make(raw).length;
      }
    };
    rows.push({
      name,
      raw: raw.length,
      gzip: await variant('.gz', (b) => gzipSync(b, { level: 9 })),
      brotli: await variant('.br', (b) => brotliCompressSync(b, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } })),
    });
  }
  const total = { name: 'total', raw: 0, gzip: 0, brotli: 0 };
  for (const r of rows) for (const k of ['raw', 'gzip', 'brotli']) total[k] += r[k];
  return [...rows, total];
}

/** A page of a chromium just launched, once chromium's own start is over (--settle-ms). */
async function settledPage(browser, url) {
  const opened = await openPage(browser.context, url);
  await opened.page.waitForTimeout(SETTLE_MS);
  return opened;
}

/** One cold load: fresh profile, navigation to first frame; then, once, every lesson. */
async function coldLoad(server, backend, { walk }) {
  const browser = await launch([...backend.flags, ...COLD_FLAGS], ROTLAB_LAUNCH);
  try {
    const { page, problems } = await settledPage(browser, server.url);
    await page.goto(`${server.url}?backend=${backend.query}`);
    const data = await waitUntilRunning(page);
    if (data.backend !== backend.expect) throw new Error(`${backend.name}: got backend ${data.backend}`);
    const timing = await page.evaluate(() => {
      const nav = performance.getEntriesByType('navigation')[0];
      const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
      const transferred = [nav, ...performance.getEntriesByType('resource')].reduce((s, e) => s + (e.transferSize || 0), 0);
      const marks = Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name.replace('rotlab:', ''), m.startTime]));
      return {
        marks,
        domContentLoaded: nav.domContentLoadedEventEnd,
        wasmDownloaded: wasm?.responseEnd,
        wasmEncodedBytes: wasm?.encodedBodySize,
        transferred,
      };
    });
    const result = { firstFrameMs: Number(data.firstFrameMs), ...timing };
    if (walk) {
      await page.focus('#rotlab-canvas');
      const first = data.lesson;
      let lessons = 1;
      for (;;) {
        const was = (await dataset(page)).lesson;
        await page.keyboard.press('PageDown');
        await page.waitForFunction((w) => document.documentElement.dataset.lesson !== w, was);
        const now = (await dataset(page)).lesson;
        await waitForLesson(page, now);
        if (now === first) break;
        lessons++;
      }
      const cdp = await browser.context.newCDPSession(page);
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('Performance.enable');
      const { metrics } = await cdp.send('Performance.getMetrics');
      const metric = (n) => metrics.find((m) => m.name === n)?.value;
      result.lessonsVisited = lessons;
      result.jsHeapUsed = metric('JSHeapUsedSize');
      result.jsHeapTotal = metric('JSHeapTotalSize');
      result.wasmMemory = Number((await dataset(page)).wasmMemoryBytes);
      result.performanceMemoryUsed = await page.evaluate(() => performance.memory?.usedJSHeapSize);
    }
    if (problems.length) throw new Error(`${backend.name}: ${problems.join('; ')}`);
    return result;
  } finally {
    await browser.close();
  }
}

/** Waits until what a page does once it runs is done (rotlab installs its service worker
 * when the browser is idle after the first frame), as a visit on a later day would find it. */
async function settle(page) {
  await page.waitForTimeout(1500);
  await page.evaluate(async () => {
    const registration = await navigator.serviceWorker?.getRegistration();
    if (registration) await Promise.race([navigator.serviceWorker.ready, new Promise((r) => setTimeout(r, 10_000))]);
  });
}

/** Repeat visits: one browser, a first load to fill the HTTP cache and V8's compiled-wasm
 * cache, then `n` more navigations, each after the one before has settled. Returns each one's
 * first-frame time. */
async function warmLoads(server, backend, n, options = {}) {
  const browser = await launch([...backend.flags, ...EXTRA_FLAGS], options);
  try {
    const { page } = await openPage(browser.context, server.url);
    const times = [];
    for (let i = 0; i <= n; i++) {
      await page.goto(`${server.url}?backend=${backend.query}&visit=${i}`);
      const data = await waitUntilRunning(page);
      if (i > 0) times.push(Number(data.firstFrameMs));
      await settle(page);
    }
    return times;
  } finally {
    await browser.close();
  }
}

/** The empty app's cold load: fresh profile, navigation to the end of its first frame. */
async function floorLoad(server, backend) {
  const browser = await launch([...backend.flags, ...COLD_FLAGS]);
  try {
    const { page, problems } = await settledPage(browser, server.url);
    await page.goto(`${server.url}?backend=${backend.query}`);
    const data = await waitUntilRunning(page);
    if (data.backend !== backend.expect) throw new Error(`floor ${backend.name}: got backend ${data.backend}`);
    if (problems.length) throw new Error(`floor ${backend.name}: ${problems.join('; ')}`);
    const timing = await page.evaluate(() => {
      const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
      const marks = Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name.replace('rotlab:', ''), m.startTime]));
      return { marks, wasmDownloaded: wasm?.responseEnd };
    });
    return { firstFrameMs: Number(data.firstFrameMs), ...timing };
  } finally {
    await browser.close();
  }
}

/** Frame time while something changes every frame, in a fresh browser at 1280×800: `lesson`
 * opened, then for `ms` milliseconds the mouse moves back and forth by 40 px at (x, y), with
 * the button held when `drag` (turning a 3D figure) or not (a hover over text). Returns the
 * milliseconds per frame: elapsed time over the frames the app ran (`window.rotlabFrames`). */
async function frameTime(server, backend, { lesson, x, y, drag, ms = 4000 }) {
  const browser = await launch([...backend.flags, ...EXTRA_FLAGS]);
  try {
    const { page, problems } = await openPage(browser.context, server.url);
    await page.goto(`${server.url}?backend=${backend.query}#${lesson}`);
    await waitUntilRunning(page);
    await waitForLesson(page, lesson);
    await page.mouse.move(x, y);
    if (drag) await page.mouse.down();
    const frames = () => page.evaluate(() => window.rotlabFrames);
    const [f0, t0] = [await frames(), performance.now()];
    for (let i = 0; performance.now() - t0 < ms; i++) {
      await page.mouse.move(x + (i % 2 ? 40 : 0), y + (i % 2 ? 10 : 0));
      await new Promise((r) => setTimeout(r, 5));
    }
    const [f1, t1] = [await frames(), performance.now()];
    if (drag) await page.mouse.up();
    if (problems.length) throw new Error(`${backend.name} ${lesson}: ${problems.join('; ')}`);
    return { msPerFrame: (t1 - t0) / Math.max(1, f1 - f0), frames: f1 - f0 };
  } finally {
    await browser.close();
  }
}

// The drag comparison: basis-3d's figure (its centre at 1280×800) against the errata page,
// text only, hovered at the same window size.
const DRAG = { lesson: 'basis-3d', x: 495, y: 395, drag: true };
const TEXT = { lesson: 'errata', x: 700, y: 330, drag: false };

await buildFloor();
const loadAtStart = loadavg()[0];
const server = await startServer();
const floorServer = await startServer({ root: FLOOR_DIST });
try {
  const files = await sizes();
  const floorFiles = await sizes(FLOOR_DIST);
  const backends = {};
  const floors = {};
  const warm = {};
  const floorWarm = {};
  const drags = {};
  for (const backend of BACKENDS) {
    const runs = [];
    floors[backend.name] = [];
    for (let i = 0; i < RUNS; i++) {
      // Interleaved run by run, and which goes first alternates, so neither always starts
      // while the other's browser is still closing.
      const rotlabRun = async () => runs.push(await coldLoad(server, backend, { walk: !STARTS_ONLY && i === RUNS - 1 }));
      const floorRun = async () => floors[backend.name].push(await floorLoad(floorServer, backend));
      for (const run of i % 2 ? [floorRun, rotlabRun] : [rotlabRun, floorRun]) await run();
      process.stderr.write(`${backend.name} run ${i + 1}/${RUNS}: first frame ${runs.at(-1).firstFrameMs} ms, empty app ${floors[backend.name].at(-1).firstFrameMs} ms\n`);
    }
    backends[backend.name] = runs;
    drags[backend.name] = [];
    for (let i = 0; i < (STARTS_ONLY ? 0 : Math.min(RUNS, 3)); i++) {
      // Interleaved too: the figure dragged, then the text page hovered.
      const pair = { drag: await frameTime(server, backend, DRAG), text: await frameTime(server, backend, TEXT) };
      drags[backend.name].push(pair);
      process.stderr.write(`${backend.name} frame times ${i + 1}: figure dragged ${pair.drag.msPerFrame.toFixed(0)} ms (${pair.drag.frames} frames), text page ${pair.text.msPerFrame.toFixed(0)} ms (${pair.text.frames} frames)\n`);
    }
    warm[backend.name] = await warmLoads(server, backend, RUNS, ROTLAB_LAUNCH);
    floorWarm[backend.name] = await warmLoads(floorServer, backend, RUNS);
    process.stderr.write(`${backend.name} repeat visits: ${warm[backend.name].join(', ')} ms; empty app ${floorWarm[backend.name].join(', ')} ms\n`);
  }
  const version = execFileSync(CHROMIUM, ['--version'], { encoding: 'utf8' }).trim();

  const machine = `${cpus().length} × ${cpus()[0]?.model?.trim()}, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, load average ${loadAtStart.toFixed(1)} at the start (the machine is shared); ${version}`;
  console.log(`Measured ${new Date().toISOString().slice(0, 10)} on ${machine}; node ${process.version}.\n`);
  console.log('| file | raw kB | gzip kB | brotli kB |\n|---|---:|---:|---:|');
  for (const f of files) console.log(`| ${f.name} | ${kb(f.raw)} | ${kb(f.gzip)} | ${kb(f.brotli)} |`);
  console.log(`\nFirst frame (performance.now() at the end of the first frame, i.e. ms since navigation): ${RUNS} cold loads (fresh profile, page opened ${SETTLE_MS} ms after chromium's launch) and ${RUNS} repeat visits (same browser) each:\n`);
  console.log('| backend | cold: median ms | min | max | repeat visit: median ms | min | max | bytes transferred (cold) |\n|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const [name, runs] of Object.entries(backends)) {
    const ff = runs.map((r) => r.firstFrameMs);
    const w = warm[name];
    console.log(
      `| ${name} | ${median(ff).toFixed(0)} | ${Math.min(...ff).toFixed(0)} | ${Math.max(...ff).toFixed(0)} | ${median(w).toFixed(0)} | ${Math.min(...w).toFixed(0)} | ${Math.max(...w).toFixed(0)} | ${runs[0].transferred} |`,
    );
  }
  const total = (rows) => rows.at(-1);
  const [rt, ft] = [total(files), total(floorFiles)];
  console.log('\nAgainst the empty eframe + wgpu app (crates/bench/floor-web), same run, interleaved:\n');
  console.log('| measure | rotlab | empty app | ratio | 95 % interval | difference |\n|---|---:|---:|---:|---:|---:|');
  const row = (measure, own, floor) => {
    const [r, f] = [median(own), median(floor)];
    console.log(`| ${measure}, median ms | ${r.toFixed(0)} | ${f.toFixed(0)} | ${(r / f).toFixed(2)} | ${interval(own, floor)} | ${(r - f).toFixed(0)} ms |`);
  };
  for (const [name, runs] of Object.entries(backends)) {
    row(`${name} first frame, cold`, runs.map((x) => x.firstFrameMs), floors[name].map((x) => x.firstFrameMs));
    // The same from the moment main.js runs: without what a fresh chromium does before any of
    // the page's scripts (its processes starting), which moves by hundreds of ms between runs.
    const fromMain = (xs) => xs.map((x) => x.firstFrameMs - x.marks.main);
    row(`${name} first frame, cold, after main.js starts`, fromMain(runs), fromMain(floors[name]));
    row(`${name} first frame, repeat visit`, warm[name], floorWarm[name]);
  }
  for (const k of ['gzip', 'brotli']) {
    console.log(`| download, ${k} MB | ${mb(rt[k])} | ${mb(ft[k])} | ${(rt[k] / ft[k]).toFixed(2)} | | ${mb(rt[k] - ft[k])} MB |`);
  }
  const moduleOf = (rows) => rows.find((f) => f.name.endsWith('.wasm'));
  const [ours, theirs] = [moduleOf(files).gzip, moduleOf(floorFiles).gzip];
  console.log(`| the module alone, gzip MB | ${mb(ours)} | ${mb(theirs)} | ${(ours / theirs).toFixed(2)} | | ${mb(ours - theirs)} MB |`);
  if (ROTLAB_LAUNCH.serviceWorkers) console.log('\n(rotlab without its service worker: --without-service-worker)');
  if (EXTRA_FLAGS.length) console.log(`\n(chromium flags added to both apps: ${EXTRA_FLAGS.join(' ')})`);
  if (!STARTS_ONLY) {
    console.log(`\nFrame time while something changes every frame (1280×800, a fresh browser each; ms per frame = elapsed time / frames the app ran, median of ${Math.min(RUNS, 3)}): ${DRAG.lesson}'s figure dragged back and forth, against ${TEXT.lesson} (text only) hovered:\n`);
    console.log('| backend | figure dragged: ms per frame | text page hovered: ms per frame | ratio |\n|---|---:|---:|---:|');
    for (const [name, pairs] of Object.entries(drags)) {
      const [d, t] = [median(pairs.map((p) => p.drag.msPerFrame)), median(pairs.map((p) => p.text.msPerFrame))];
      console.log(`| ${name} | ${d.toFixed(0)} | ${t.toFixed(0)} | ${(d / t).toFixed(2)} |`);
    }
  }
  const STEPS = ['main', 'fetch', 'wasm downloaded', 'instantiated', 'painter-ready', 'app-created', 'started', 'first-ui', 'first-frame'];
  console.log('\nWhere the time goes (median ms since navigation; wasm downloaded = the last byte of the module; the empty app sets the same marks):\n');
  console.log(`| backend | app | ${STEPS.join(' | ')} |\n|---|---|${STEPS.map(() => '---:').join('|')}|`);
  const at = (loads, step) => median(loads.map((r) => (step === 'wasm downloaded' ? r.wasmDownloaded : r.marks[step]))).toFixed(0);
  for (const [name, runs] of Object.entries(backends)) {
    console.log(`| ${name} | rotlab | ${STEPS.map((s) => at(runs, s)).join(' | ')} |`);
    console.log(`| ${name} | empty app | ${STEPS.map((s) => at(floors[name], s)).join(' | ')} |`);
  }
  // Each step's own duration (from the step before), rotlab against the empty app.
  console.log(`\nEach step's own time (median ms from the step before):\n\n| backend | app | ${STEPS.slice(1).join(' | ')} |\n|---|---|${STEPS.slice(1).map(() => '---:').join('|')}|`);
  const step = (loads, i) => median(loads.map((r) => {
    const t = (k) => (k === 'wasm downloaded' ? r.wasmDownloaded : r.marks[k]);
    return t(STEPS[i]) - t(STEPS[i - 1]);
  })).toFixed(0);
  for (const [name, runs] of Object.entries(backends)) {
    for (const [label, loads] of [['rotlab', runs], ['empty app', floors[name]]]) {
      console.log(`| ${name} | ${label} | ${STEPS.slice(1).map((_, i) => step(loads, i + 1)).join(' | ')} |`);
    }
  }
  if (!STARTS_ONLY) {
    console.log('\nMemory after visiting every lesson once (after a forced GC):\n');
    console.log('| backend | lessons | JS heap used MB | JS heap total MB | wasm linear memory MB |\n|---|---:|---:|---:|---:|');
    for (const [name, runs] of Object.entries(backends)) {
      const r = runs.at(-1);
      console.log(`| ${name} | ${r.lessonsVisited} | ${mb(r.jsHeapUsed)} | ${mb(r.jsHeapTotal)} | ${mb(r.wasmMemory)} |`);
    }
  }
  if (JSON_OUT) {
    await writeFile(JSON_OUT, JSON.stringify({ date: new Date().toISOString(), machine, settleMs: SETTLE_MS, files, floorFiles, backends, floors, warm, floorWarm, drags }, null, 2));
    console.error(`wrote ${JSON_OUT}`);
  }
} finally {
  await server.close();
  await floorServer.close();
}
