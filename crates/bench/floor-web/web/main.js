// The floor app's start, the same steps as rotlab's web/main.js without its progress display
// and error box: import the glue, instantiate the module, hand over the canvas. The same
// performance.mark()s as rotlab's, so scripts/web-bench.mjs compares the two step by step.
performance.mark('rotlab:main');
const glue = await import('./floor.js');
performance.mark('rotlab:fetch');
await glue.default({ module_or_path: fetch(new URL('floor_bg.wasm', import.meta.url)) });
performance.mark('rotlab:instantiated');
await glue.start(document.getElementById('rotlab-canvas'));
performance.mark('rotlab:started');
