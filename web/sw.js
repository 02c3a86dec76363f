// rotlab's service worker: after the first visit the app opens and every lesson works with no
// network. scripts/stamp.mjs writes this file into the build with BUILD (a hash of every file
// it lists) and FILES filled in; every file the page loads carries its content hash in its name,
// so a new build is a new cache, installed in one step, and the old one is deleted.
//
// - The page itself (index.html; the manifest and icons, read after the first frame): network
//   first, so a reload picks up a new build at once; the cached copy when the network is gone.
// - Hashed files (rotlab-<hash>.js and .wasm, main-<hash>.js, style-<hash>.css): from the cache
//   first; they never change under their name. Asking the network for main.js and style.css
//   too, as before they were hashed, made a repeat visit's start about 20 ms later.

const BUILD = '__BUILD__';
const FILES = __FILES__;
const CACHE = `rotlab-${BUILD}`;
const HASHED = /-[0-9a-f]{16}\.(js|wasm|css)$/;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      // A hashed file never changes under its name, so the copy the page has just downloaded
      // (HTTP cache, immutable) is taken; the rest is revalidated, so it matches this build.
      .then((cache) => cache.addAll(FILES.map((f) => new Request(f, { cache: HASHED.test(f) ? 'default' : 'no-cache' }))))
      .then(() => self.skipWaiting()),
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

/** The cached copy of `request`; for a page navigation (any fragment or query), index.html. */
async function cached(request) {
  const cache = await caches.open(CACHE);
  const hit = await cache.match(request, { ignoreSearch: request.mode === 'navigate' });
  if (hit) return hit;
  if (request.mode === 'navigate') return cache.match('./');
  return undefined;
}

async function networkFirst(request) {
  try {
    const response = await fetch(request);
    if (response.ok && request.method === 'GET') {
      const cache = await caches.open(CACHE);
      await cache.put(request, response.clone()).catch(() => {});
    }
    return response;
  } catch (err) {
    const hit = await cached(request);
    if (hit) return hit;
    throw err;
  }
}

async function cacheFirst(request) {
  const hit = await cached(request);
  return hit ?? fetch(request);
}

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || url.origin !== self.location.origin) return;
  event.respondWith(HASHED.test(url.pathname) ? cacheFirst(request) : networkFirst(request));
});
