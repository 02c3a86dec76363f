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
//     [--sizes 1280x400,800x600] [--only rotlab,hidden,empty,plain]

import { parseArgs } from 'node:util';
import { writeFile } from 'node:fs/promises';
import path from 'node:path';
import { FLOOR_DIST, buildFloor } from './floor.mjs';
import { BACKENDS, launch, openPage, settle, startServer, waitUntilRunning } from '../../tests/browser/helpers.mjs';

const { values: args } = parseArgs({
  options: {
    lesson: { type: 'string', default: 'errata' },
    backend: { type: 'string', default: 'webgl' },
    sizes: { type: 'string', default: '1280x400,1280x450,640x1000,800x600,1280x800' },
    only: { type: 'string', default: 'rotlab,hidden,empty,plain' },
  },
});
const backend = BACKENDS.find((b) => b.query === args.backend);
if (!backend) {
  console.error(`headless-frames.mjs: --backend is webgl or webgpu, not '${args.backend}'`);
  process.exit(2);
}
const SIZES = args.sizes.split(',').map((size) => {
  const [w, h] = size.split('x').map(Number);
  if (!(w > 0 && h > 0)) {
    console.error(`headless-frames.mjs: --sizes is a list such as 1280x400,800x600, not '${args.sizes}'`);
    process.exit(2);
  }
  return [w, h];
});
const COLUMNS = args.only.split(',');
const MOVES = 5;

const COLUMN_NAMES = { rotlab: 'rotlab', hidden: 'rotlab, canvas hidden', empty: 'empty eframe app', plain: 'plain canvas' };
for (const c of COLUMNS) {
  if (!(c in COLUMN_NAMES)) {
    console.error(`headless-frames.mjs: --only takes ${Object.keys(COLUMN_NAMES).join(', ')}, not '${c}'`);
    process.exit(2);
  }
}
const floorNeeded = COLUMNS.includes('empty') || COLUMNS.includes('plain');
if (floorNeeded) {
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
}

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
const floor = floorNeeded ? await startServer({ root: FLOOR_DIST }) : null;
const browser = await launch(backend.flags, { serviceWorkers: 'block' });
try {
  const open = async (url) => {
    const { page } = await openPage(browser.context, url);
    await page.goto(url);
    await waitUntilRunning(page);
    return page;
  };
  const columns = {};
  if (COLUMNS.includes('rotlab') || COLUMNS.includes('hidden')) {
    const rotlab = await open(`${server.url}?backend=${backend.query}#${args.lesson}`);
    if (COLUMNS.includes('rotlab')) columns.rotlab = await perMove(rotlab);
    if (COLUMNS.includes('hidden')) {
      columns.hidden = await perMove(rotlab, () =>
        rotlab.evaluate(() => {
          document.getElementById('rotlab-canvas').style.visibility = 'hidden';
        }),
      );
    }
    await rotlab.close();
  }
  if (COLUMNS.includes('empty')) {
    const empty = await open(`${floor.url}?backend=${backend.query}`);
    columns.empty = await perMove(empty);
    await empty.close();
  }
  if (COLUMNS.includes('plain')) {
    const plain = await open(`${floor.url}plain-canvas.html`);
    columns.plain = await perMove(plain);
    await plain.close();
  }
  console.log(`${backend.name}, lesson ${args.lesson}: ms per pointer move and the frame it causes\n`);
  console.log(`| window | ${COLUMNS.map((c) => COLUMN_NAMES[c]).join(' | ')} |\n|---|${COLUMNS.map(() => '---|').join('')}`);
  SIZES.forEach(([w, h], i) => {
    console.log(`| ${w}×${h} | ${COLUMNS.map((k) => columns[k][i].toFixed(0)).join(' | ')} |`);
  });
} finally {
  await browser.close();
  await server.close();
  await floor?.close();
}
