// The floor app's start, the same steps as rotlab's web/main.js without its progress display
// and error box: import the glue, instantiate the module, hand over the canvas.
const glue = await import('./floor.js');
await glue.default({ module_or_path: fetch(new URL('floor_bg.wasm', import.meta.url)) });
await glue.start(document.getElementById('rotlab-canvas'));
