#!/usr/bin/env node
// What a frame caused by input costs in headless chromium, by window size: the pointer moves
// five times over a lesson, a frame is waited for after each, and the mean wall time of a move
// is printed per size. Beside rotlab, in the same run:
// - rotlab with its canvas hidden (`visibility: hidden`): the app still runs and renders each
//   frame, but the compositor has no canvas to read back;
// - the empty eframe + wgpu app (crates/bench/floor-web, built once by floor.mjs);
// - the floor: a plain WebGL2 canvas, cleared on each move.
// Headless chromium composites in software and reads the canvas back each frame, so this is
// the cost every browser test pays per frame (docs/benchmarks.md, "Frames in headless
// chromium"), not what a reader with a GPU sees.
//
//   bash scripts/web.sh build && node crates/bench/headless-frames.mjs [--lesson errata] [--backend webgl|webgpu]

import { parseArgs } from 'node:util';
import { writeFile } from 'node:fs/promises';
import path from 'node:path';
import { FLOOR_DIST, buildFloor } from './floor.mjs';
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

await buildFloor();
// The plain canvas, served beside the empty app (its page's CSP allows no inline script).
await writeFile(
  path.join(FLOOR_DIST, 'plain-canvas.html'),
  `<!DOCTYPE html><html><head><meta charset="utf-8"><link rel="stylesheet" href="style.css"></head>
<body><canvas id="rotlab-canvas"></canvas><script src="plain-canvas.js"></script></body></html>`,
);
await writeFile(
  path.join(FLOOR_DIST, 'plain-canvas.js'),
  `const c = document.getElementById('rotlab-canvas');
c.width = innerWidth;
c.height = innerHeight;
const gl = c.getContext('webgl2', { antialias: false });
let i = 0;
addEventListener('mousemove', () => requestAnimationFrame(() => {
  gl.clearColor((i++ % 10) / 10, 0.5, 0.5, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
}));
document.documentElement.dataset.state = 'running';`,
);

/** Milliseconds per pointer move and the frame it causes, at each size (twice round: the first
 * warms the page up, as a size's first frames lay out and upload more; the second counts). */
async function perMove(page, before = async () => {}) {
  const out = [];
  await before();
  for (const [width, height] of [...SIZES, ...SIZES]) {
    await page.setViewportSize({ width, height });
    await settle(page, 5);
    const start = Date.now();
    for (let i = 0; i < MOVES; i++) {
      await page.mouse.move(width / 2 + 5 * i, height / 2);
      await settle(page, 1);
    }
    out.push((Date.now() - start) / MOVES);
  }
  return out.slice(SIZES.length);
}

const server = await startServer();
const floor = await startServer({ root: FLOOR_DIST });
const browser = await launch(backend.flags, { serviceWorkers: 'block' });
try {
  const open = async (url) => {
    const { page } = await openPage(browser.context, url);
    await page.goto(url);
    await waitUntilRunning(page);
    return page;
  };
  const rotlab = await open(`${server.url}?backend=${backend.query}#${args.lesson}`);
  const columns = { rotlab: await perMove(rotlab) };
  columns.hidden = await perMove(rotlab, () =>
    rotlab.evaluate(() => {
      document.getElementById('rotlab-canvas').style.visibility = 'hidden';
    }),
  );
  await rotlab.close();
  const empty = await open(`${floor.url}?backend=${backend.query}`);
  columns.empty = await perMove(empty);
  await empty.close();
  const plain = await open(`${floor.url}plain-canvas.html`);
  columns.plain = await perMove(plain);
  await plain.close();
  console.log(`${backend.name}, lesson ${args.lesson}: ms per pointer move and the frame it causes\n`);
  console.log('| window | rotlab | rotlab, canvas hidden | empty eframe app | plain canvas |\n|---|---|---|---|---|');
  SIZES.forEach(([w, h], i) => {
    const cells = ['rotlab', 'hidden', 'empty', 'plain'].map((k) => columns[k][i].toFixed(0));
    console.log(`| ${w}×${h} | ${cells.join(' | ')} |`);
  });
} finally {
  await browser.close();
  await server.close();
  await floor.close();
}
