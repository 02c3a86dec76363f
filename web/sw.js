// rotlab's service worker: after the first visit the app opens and every lesson works with no
// network. scripts/stamp.mjs writes this file into the build with BUILD (a hash of every file
// it lists) and FILES filled in; every file the page loads but the page itself carries its
// content hash in its name.
//
// A build changes only whole, as Workbox's precache does (README, "Offline"):
// - install: every file of the build into its own cache; the files without a hash in their
//   name (index.html, the manifest, icons) fetched past the HTTP cache, which could hold another
//   build's; a hashed name is one content, so its copy may come from the HTTP cache (the page
//   has just downloaded the module: not twice), as Workbox does for URLs with their revision in
//   them. If one fails, the install fails, its cache is deleted, and the build before stays in
//   charge (the page says the update failed);
// - activate: only then does the new build take over, and older builds' caches go;
// - navigations (any query or fragment) are answered with the active build's own index.html,
//   never one fetched for a newer build; hashed files from its cache; nothing fetched at run
//   time is put in the cache, so it holds exactly the build's files, however many URLs are
//   visited.
// A new build is installed in the background while the old one runs; the reload after it has
// taken over is wholly the new one.

const BUILD = '__BUILD__';
const FILES = __FILES__;
const CACHE = `rotlab-${BUILD}`;
const HASHED = /-[0-9a-f]{16}\.(js|wasm|css)$/;

self.addEventListener('install', (event) => {
  event.waitUntil(
    (async () => {
      const cache = await caches.open(CACHE);
      try {
        await cache.addAll(FILES.map((f) => new Request(f, { cache: HASHED.test(f) ? 'default' : 'reload' })));
      } catch (err) {
        await caches.delete(CACHE); // no half of a build left behind
        // The pages open now say so (main.js); the build before goes on serving them.
        const pages = await self.clients.matchAll({ type: 'window', includeUncontrolled: true });
        for (const page of pages) page.postMessage({ rotlab: 'install-failed', reason: String(err?.message ?? err) });
        throw err;
      }
      await self.skipWaiting();
    })(),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('rotlab-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

/** This build's copy of `request`: for a page navigation (any query or fragment), its
 * index.html; for a file of the build, that file. */
async function fromBuild(request) {
  const cache = await caches.open(CACHE);
  if (request.mode === 'navigate') return cache.match('./');
  return cache.match(request, { ignoreSearch: false });
}

async function respond(request) {
  const hit = await fromBuild(request);
  // Anything else (or a build whose cache the browser evicted) goes to the network, and stays
  // out of the cache.
  return hit ?? fetch(request);
}

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || url.origin !== self.location.origin) return;
  event.respondWith(respond(request));
});
