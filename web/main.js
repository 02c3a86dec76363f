// Starts rotlab: downloads the module with a progress display and hands the canvas to Rust
// (crates/rotlab/src/web.rs). Every failure ends in the page's error box, never a blank page;
// when starting fails, the box says what the browser lacks (WebAssembly, WebGPU, WebGL2).
// After the first frame, when the browser is idle, it names the tab's icon, links the web app
// manifest and registers the service worker (sw.js: offline copies). The loading screen shows
// only when loading takes over a second (showLoadingLater).
// performance.mark()s: rotlab:main, rotlab:instantiated, rotlab:started (and
// rotlab:loading-shown, when the loading screen appears) here; web.rs adds
// rotlab:painter-ready (eframe has its GPU device), rotlab:app-created and rotlab:first-frame
// (scripts/web-bench.mjs reads them).

const $ = (id) => document.getElementById(id);

/** The module's JavaScript glue (wasm-bindgen's), once imported. */
let glue = null;

/** The smallest module that needs WebAssembly SIMD (rotlab is built with simd128, see
 * .cargo/config.toml): one function returning a v128, `i32.const 0; i8x16.splat`. Bytes: the
 * header; a type section (one type, () -> v128); a function section (one function of type 0);
 * a code section (one 6-byte body: no locals, 0x41 0x00, 0xfd 0x0f, end). */
const SIMD_PROBE = new Uint8Array([
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00,
  0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7b,
  0x03, 0x02, 0x01, 0x00,
  0x0a, 0x08, 0x01, 0x06, 0x00, 0x41, 0x00, 0xfd, 0x0f, 0x0b,
]);

function fail(message, detail = '', title = 'rotlab could not start') {
  if (document.documentElement.dataset.state === 'error') return; // keep the first cause
  document.documentElement.dataset.state = 'error';
  $('loading').hidden = true;
  $('error-title').textContent = title;
  $('error-message').textContent = message;
  $('error-detail').textContent = detail;
  $('error').hidden = false;
  console.error(`rotlab: ${message}${detail ? ` (${detail})` : ''}`);
}

/** Shows the loading screen (index.html has it hidden) once a second has passed since the
 * navigation, unless the module is instantiated (main() clears the timer) or the start failed
 * (the error box shows instead): a fast load shows no flash of it, and under a software GPU any
 * page content drawn while the module loads made WebGPU's start about 140 ms slower
 * (docs/decisions.md). Returns the timer. */
function showLoadingLater() {
  return setTimeout(() => {
    if (document.documentElement.dataset.state === 'error') return;
    $('loading').hidden = false;
    performance.mark('rotlab:loading-shown');
    // A millisecond to spare: a timer may fire a fraction of one before its delay by the clock
    // performance.now() reads (999.8 ms was seen).
  }, Math.max(0, Math.ceil(1000 - performance.now()) + 1));
}

function webgl2Available() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    gl.getExtension('WEBGL_lose_context')?.loseContext(); // give the context back
    return true;
  } catch {
    return false;
  }
}

async function webgpuAdapterAvailable() {
  try {
    return !!navigator.gpu && !!(await navigator.gpu.requestAdapter());
  } catch {
    return false;
  }
}

/** What the browser lacks for `backend` (null: let rotlab choose), as a sentence, or null.
 * Asked only after a failed start: probing costs time (a WebGL2 context, a WebGPU adapter). */
async function missingGraphics(backend) {
  if (backend === 'webgpu' && !(await webgpuAdapterAvailable())) {
    return 'The address asks for WebGPU (?backend=webgpu), but this browser offers no WebGPU adapter. Leave out ?backend= to let rotlab choose.';
  }
  if (backend === 'webgl' && !webgl2Available()) {
    return 'The address asks for WebGL2 (?backend=webgl), but this browser cannot create a WebGL2 context. Leave out ?backend= to let rotlab choose.';
  }
  if (!backend && !webgl2Available() && !(await webgpuAdapterAvailable())) {
    return 'This browser offers neither WebGPU nor WebGL2 (is hardware acceleration turned off?), and rotlab draws with one of them.';
  }
  return null;
}

function megabytes(bytes) {
  return `${(bytes / 1e6).toFixed(1)} MB`;
}

/** Shows download progress by reading a copy of the wasm response (the original goes to
 * WebAssembly.instantiateStreaming untouched, so the browser can cache the compiled code). */
async function showProgress(response) {
  // With Content-Encoding the length is of the compressed bytes, the stream gives decoded ones.
  const total = response.headers.get('Content-Encoding')
    ? 0
    : Number(response.headers.get('Content-Length')) || 0;
  const text = $('loading-text');
  const bar = $('loading-bar');
  let received = 0;
  const reader = response.body.getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    received += value.byteLength;
    text.textContent = total
      ? `Downloading… ${megabytes(received)} of ${megabytes(total)}`
      : `Downloading… ${megabytes(received)}`;
    bar.style.width = total ? `${Math.min(100, (100 * received) / total)}%` : '50%';
  }
  text.textContent = 'Starting…';
  bar.style.width = '100%';
}

/** Touches local storage while the module downloads and compiles, off this thread. A page's
 * first use of its storage waits for the browser to load it: 8.5 ms (median of 7 cold WebGL2
 * loads) that eframe paid in the middle of the start, reading what the app remembers. */
function warmStorage() {
  try {
    void localStorage.length;
  } catch {
    // No storage (a sandboxed frame, or the user blocked it): eframe copes, and so does rotlab.
  }
}

async function fetchWasm(url) {
  performance.mark('rotlab:fetch');
  const response = await fetch(url);
  if (!response.ok) {
    throw new Error(`could not download ${url}: HTTP ${response.status} ${response.statusText}`);
  }
  showProgress(response.clone()).catch(() => {}); // progress is cosmetic: never fail on it
  return response;
}

async function main() {
  performance.mark('rotlab:main');
  const loadingTimer = showLoadingLater();
  if (typeof WebAssembly !== 'object') {
    fail('This browser does not run WebAssembly, which rotlab is written in.');
    return;
  }
  if (!WebAssembly.validate(SIMD_PROBE)) {
    fail('This browser runs WebAssembly without its SIMD instructions, which rotlab is built with (Chrome and Edge 91+, Firefox 89+ and Safari 16.4+ have them). Updating the browser fixes it.');
    return;
  }
  const param = new URLSearchParams(location.search).get('backend')?.toLowerCase();
  const backend = param === 'webgl2' ? 'webgl' : param;
  $('loading-text').textContent = 'Downloading…';
  glue = await import('./rotlab.js');
  const instantiated = glue.default({ module_or_path: fetchWasm(new URL('rotlab_bg.wasm', import.meta.url)) });
  warmStorage();
  await instantiated;
  performance.mark('rotlab:instantiated');
  // The download is done: the loading screen goes before eframe starts. Measured with the
  // empty app's module in this page, 8 cold WebGPU loads each: with the screen drawn, making
  // eframe's painter (adapter, device, surface) took about 260 ms, against 120 with nothing of
  // the page drawn.
  clearTimeout(loadingTimer);
  $('loading').hidden = true;
  try {
    await glue.start($('rotlab-canvas'));
  } catch (err) {
    const missing = backend === 'webgl' || backend === 'webgpu' || !backend ? await missingGraphics(backend) : null;
    if (missing) {
      fail(missing, String(err?.message ?? err));
      return;
    }
    throw err;
  }
  performance.mark('rotlab:started');
  afterFirstFrame(() => {
    // Both are named here, not in index.html, to keep Chrome's work on them out of the start:
    // - the tab's icon (index.html has an empty one): Chrome turns an SVG icon into a document
    //   of its own on this thread, which was 3.3 ms of CPU and 7.7 ms in all in the middle of
    //   making eframe's painter (a trace on the 2-core test machine);
    // - the web app manifest (installing rotlab as an app): Chrome fetched it and its icons
    //   while the module loaded and compiled, and making eframe's painter took 196-208 ms
    //   against 98.
    // Chrome reads both the same way when they are named later.
    setLink('icon', 'favicon.svg', 'image/svg+xml');
    setLink('manifest', 'manifest.webmanifest');
    registerWorker();
  });
}

/** Runs `then` once the app has drawn its first frame (web.rs's rotlab:first-frame mark) and
 * the browser is next idle. */
function afterFirstFrame(then) {
  const idle = () => (window.requestIdleCallback ? requestIdleCallback(then, { timeout: 3000 }) : setTimeout(then, 500));
  if (performance.getEntriesByName('rotlab:first-frame').length) {
    idle();
    return;
  }
  const observer = new PerformanceObserver((list) => {
    if (list.getEntriesByName('rotlab:first-frame').length) {
      observer.disconnect();
      idle();
    }
  });
  observer.observe({ type: 'mark' });
}

/** Points the page's `<link rel="${rel}">` at `href` (of MIME type `type`, if given), adding
 * the link when the page has none. */
function setLink(rel, href, type) {
  const link = document.querySelector(`link[rel="${rel}"]`) ?? document.createElement('link');
  link.rel = rel;
  if (type) link.type = type;
  link.href = href;
  if (!link.isConnected) document.head.append(link);
}

/** The service worker (sw.js) keeps a copy of the app for visits with no network. Registered
 * after the first frame, when the browser is idle: installing it reads every file into its
 * cache (measured: registering it before the first frame slowed that frame by about 80 ms), and
 * without it the app still works online, so a failure is only a warning. An install that fails
 * (a file of the new build missing, the network gone midway) leaves the build before in
 * charge, and the page says so in one line (#update); so it does when a new build has taken
 * over and a reload would show it. */
function registerWorker() {
  if (!('serviceWorker' in navigator)) return;
  const hadController = !!navigator.serviceWorker.controller;
  navigator.serviceWorker
    .register('sw.js')
    .then((registration) => {
      const watch = (worker) => {
        if (!worker) return;
        let installed = false;
        worker.addEventListener('statechange', () => {
          if (worker.state !== 'redundant') installed ||= worker.state !== 'installing';
          else if (!installed) installFailed();
        });
      };
      watch(registration.installing);
      registration.addEventListener('updatefound', () => watch(registration.installing));
    })
    .catch((err) => {
      console.warn(`rotlab: no offline copy (the service worker did not register: ${err?.message ?? err})`);
    });
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (hadController) say('A new version of rotlab is ready: reload the page to use it.');
  });
}

/** Said when a new build's install failed: seen by the page as its worker turning redundant,
 * or told by the worker (it may fail before this page is watching). */
function installFailed() {
  say(
    navigator.serviceWorker.controller
      ? 'rotlab could not download its update (a file was missing or the network dropped). This copy keeps working, offline too; reloading tries again.'
      : 'rotlab could not keep a copy for use offline (a file was missing or the network dropped). It works online; reloading tries again.',
  );
}

if ('serviceWorker' in navigator) {
  navigator.serviceWorker.addEventListener('message', (event) => {
    if (event.data?.rotlab === 'install-failed') installFailed();
  });
}

/** One line at the foot of the page (#update), for news about the offline copy. */
function say(text) {
  const line = $('update');
  line.textContent = text;
  line.hidden = false;
}

window.addEventListener('error', (event) => {
  // A panic in Rust traps, and the trap arrives here; eframe's panic handler kept its message.
  const panic = glue?.panic_message?.();
  if (panic) {
    fail('rotlab stopped because of a bug. Reloading the page starts it again; if it happens again, please report the text below.', panic, 'rotlab stopped');
  } else {
    fail('rotlab stopped because of an error.', String(event.error ?? event.message), 'rotlab stopped');
  }
});
window.addEventListener('unhandledrejection', (event) => {
  fail('rotlab stopped because of an error.', String(event.reason), 'rotlab stopped');
});
// A lost WebGL context (GPU reset, driver update, too many pages using the GPU) leaves the
// canvas blank for good: say so instead.
$('rotlab-canvas').addEventListener('webglcontextlost', () => {
  fail(
    'The browser took the graphics context away (the GPU was reset, or too many pages use it). Reloading the page starts rotlab again.',
    '',
    'rotlab stopped',
  );
});

main().catch((err) => {
  fail('Starting rotlab failed; the browser gave this reason:', String(err?.message ?? err));
});
