#!/usr/bin/env node
// What a frame caused by input costs in headless chromium, by window size: the pointer moves
// five times over a lesson, a frame is waited for after each, and the mean wall time of a move
// is printed per size, with a plain WebGL2 canvas cleared every frame at the same sizes as the
// floor. Headless chromium composites in software and reads the canvas back each frame, so
// this is the cost every browser test pays per frame (docs/benchmarks.md, "Frames in headless
// chromium"), not what a reader with a GPU sees.
//
//   bash scripts/web.sh build && node crates/bench/headless-frames.mjs [--lesson errata] [--backend webgl|webgpu]

import { parseArgs } from 'node:util';
import { BACKENDS, launch, openPage, settle, startServer, waitUntilRunning } from '../../tests/browser/helpers.mjs';

const { values: args } = parseArgs({
  options: { lesson: { type: 'string', default: 'errata' }, backend: { type: 'string', default: 'webgl' } },
});
const backend = BACKENDS.find((b) => b.query === args.backend);
if (!backend) {
  console.error(`headless-frames.mjs: --backend is webgl or webgpu, not '${args.backend}'`);
  process.exit(2);
}
const SIZES = [
  [1280, 400],
  [1280, 450],
  [640, 1000],
  [800, 600],
  [1280, 800],
];
const MOVES = 5;

const server = await startServer();
const browser = await launch(backend.flags, { serviceWorkers: 'block' });
try {
  const { page } = await openPage(browser.context, server.url);
  await page.goto(`${server.url}?backend=${backend.query}#${args.lesson}`);
  await waitUntilRunning(page);
  const rows = [];
  // Twice round the sizes: the first round warms the page up (a size's first frames lay out
  // and upload more), the second is reported.
  for (const [width, height] of [...SIZES, ...SIZES]) {
    await page.setViewportSize({ width, height });
    await settle(page, 5);
    const start = Date.now();
    for (let i = 0; i < MOVES; i++) {
      await page.mouse.move(width / 2 + 5 * i, height / 2);
      await settle(page, 1);
    }
    rows.push({ width, height, rotlab: (Date.now() - start) / MOVES });
  }
  rows.splice(0, SIZES.length);
  const plain = await openPage(browser.context, server.url);
  for (const row of rows) {
    await plain.page.setViewportSize({ width: row.width, height: row.height });
    await plain.page.setContent(`<body style="margin:0"><canvas id=c width=${row.width} height=${row.height}></canvas></body>`);
    row.canvas = await plain.page.evaluate(async (frames) => {
      const gl = document.getElementById('c').getContext('webgl2');
      const start = performance.now();
      for (let i = 0; i < frames; i++) {
        gl.clearColor(i / frames, 0.5, 0.5, 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
        await new Promise((resolve) => requestAnimationFrame(resolve));
      }
      return (performance.now() - start) / frames;
    }, 20);
  }
  console.log(`${backend.name}, lesson ${args.lesson}: ms per pointer move and its frame, and per frame of a plain WebGL2 canvas\n`);
  console.log('| window | rotlab | plain canvas |\n|---|---|---|');
  for (const r of rows) console.log(`| ${r.width}×${r.height} | ${r.rotlab.toFixed(0)} | ${r.canvas.toFixed(0)} |`);
} finally {
  await browser.close();
  await server.close();
}
