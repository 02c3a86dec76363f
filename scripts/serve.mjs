#!/usr/bin/env node
// A small static server for rotlab's web build, with no dependencies.
//
//   node scripts/serve.mjs [--port N] [--host H] [--root DIR] [--quiet]
//
// Defaults: 127.0.0.1:8080 (or $PORT / $ROTLAB_HOST: not $HOST, which some shells set to the
// machine's name and would expose the server), serving dist/ (what scripts/web.sh builds). An
// empty host or port is an error, not "every interface" or "any port". Port 0 picks a free port;
// the line "rotlab: serving DIR at http://ADDRESS:PORT/" gives the address actually bound.
// Only GET and HEAD. Never served: anything whose real path (symbolic links followed) is outside
// the root, and any path with a segment that starts with a dot (.git/config, .env). A malformed
// request target gets 400 and one line on stderr, even with --quiet (which silences the log of
// ordinary requests). Where the build left FILE.br or FILE.gz beside FILE, a client that accepts
// them gets the compressed bytes. Every response carries a strict Content-Security-Policy and the
// other security headers below. Files named by their content hash (rotlab-<16 hex>.js|.wasm,
// see scripts/stamp.mjs) are sent as immutable; everything else as no-cache.
//
// Faults it survives: a client that goes away mid-download (the file is closed at once), one
// that stops reading (its connection is closed after SEND_TIMEOUT_MS without progress), and a
// file that changes while it is sent (exactly the length measured on the open file is sent; a
// file cut short ends the connection, never a short 200). A request line is logged to at most
// LOG_TARGET_CHARS characters.

import { createServer } from 'node:http';
import { open, realpath, stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

/** The build scripts/web.sh makes: dist/ at the top of the repository. */
export const DEFAULT_ROOT = path.join(here, '..', 'dist');

function parseArgs(argv, env = process.env) {
  const opts = {
    port: env.PORT ?? '8080',
    host: env.ROTLAB_HOST ?? '127.0.0.1',
    root: DEFAULT_ROOT,
    quiet: false,
  };
  const from = { port: env.PORT === undefined ? 'the port' : 'PORT', host: env.ROTLAB_HOST === undefined ? 'the host' : 'ROTLAB_HOST' };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${arg} needs a value`);
      return argv[++i];
    };
    if (arg === '--port') [opts.port, from.port] = [value(), '--port'];
    else if (arg === '--host') [opts.host, from.host] = [value(), '--host'];
    else if (arg === '--root') opts.root = path.resolve(value());
    else if (arg === '--quiet') opts.quiet = true;
    else if (arg === '-h' || arg === '--help') {
      console.log('usage: node scripts/serve.mjs [--port N] [--host H] [--root DIR] [--quiet]');
      process.exit(0);
    } else throw new Error(`unknown argument '${arg}' (try --help)`);
  }
  // Node reads an empty host as "every interface" and an empty port as "any free port": say so
  // instead of exposing the server or moving it.
  if (opts.host.trim() === '') {
    throw new Error(`${from.host} is empty: give the address to listen on (127.0.0.1, the default, for this machine only; 0.0.0.0 or :: for every interface)`);
  }
  const port = /^[0-9]+$/.test(opts.port) ? Number(opts.port) : NaN;
  if (!Number.isInteger(port) || port > 65535) {
    throw new Error(`${from.port} must be a whole number from 0 to 65535, not '${opts.port}'`);
  }
  return { ...opts, port };
}

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json; charset=utf-8',
};

/** A connection that takes no data for this long while a response is sent is closed (nginx's
 * send_timeout is 60 s). */
export const SEND_TIMEOUT_MS = 60_000;

/** The most of a request target that a log line quotes. */
const LOG_TARGET_CHARS = 200;

/** `target` as a log line quotes it: at most LOG_TARGET_CHARS characters. */
function quoted(target) {
  const t = String(target);
  return t.length > LOG_TARGET_CHARS ? `${t.slice(0, LOG_TARGET_CHARS)}… (${t.length} characters)` : t;
}

/** A file named by its content (scripts/stamp.mjs): it never changes under that name. */
const CONTENT_HASHED = /-[0-9a-f]{16}\.(js|wasm|css)$/;

export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' data:",
  "connect-src 'self'",
  "worker-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "frame-ancestors 'none'",
  "form-action 'none'",
].join('; ');

const SECURITY_HEADERS = {
  'Content-Security-Policy': CONTENT_SECURITY_POLICY,
  'X-Content-Type-Options': 'nosniff',
  'X-Frame-Options': 'DENY',
  'Referrer-Policy': 'no-referrer',
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'Permissions-Policy': 'camera=(), microphone=(), geolocation=(), usb=(), payment=()',
};

function send(res, status, text, extra = {}) {
  res.writeHead(status, {
    ...SECURITY_HEADERS,
    'Content-Type': 'text/plain; charset=utf-8',
    'Cache-Control': 'no-store',
    ...extra,
  });
  res.end(`${text}\n`);
}

/** Thrown for a request target that is not a valid path: answered 400. */
class BadTarget extends Error {}

/** The path a request target names, decoded and normalised ('/a/index.html'), with no '..'
 * left; throws BadTarget for a target that is not a path or does not decode. The target is read
 * as a path, never as a URL: `//host/file` is the path /host/file, not a file on a host. */
function targetPath(target) {
  if (!target.startsWith('/')) throw new BadTarget('the target is not a path');
  const pathname = target.split(/[?#]/, 1)[0];
  let decoded;
  try {
    decoded = decodeURIComponent(pathname);
  } catch {
    throw new BadTarget('bad percent-encoding');
  }
  if (decoded.includes('\0')) throw new BadTarget('a NUL byte in the path');
  if (decoded.endsWith('/')) decoded += 'index.html';
  return path.posix.normalize(`/${decoded}`);
}

/** Whether `file` is `root` or inside it, with no segment of the part below root (a file or a
 * folder) starting with a dot. Both are absolute and normalised. */
function servable(root, file) {
  if (file !== root && !file.startsWith(root + path.sep)) return false;
  return !path.relative(root, file).split(path.sep).some((segment) => segment.startsWith('.'));
}

/** The real path of `file` (every symbolic link followed) if that is a plain file that may be
 * served from `realRoot`, else null: a link inside the root to a file outside it is refused. */
async function servableFile(realRoot, file) {
  let real;
  try {
    real = await realpath(file);
  } catch {
    return null;
  }
  if (!servable(realRoot, real)) return null;
  try {
    const info = await stat(real);
    return info.isFile() ? { file: real, info } : null;
  } catch {
    return null;
  }
}

/** The compressed variant to send, if the build made one and the client accepts it. */
async function pickEncoding(realRoot, file, acceptEncoding) {
  const accepted = new Set();
  for (const part of acceptEncoding.split(',')) {
    const [name, ...params] = part.trim().toLowerCase().split(';');
    const q = params.map((p) => p.trim()).find((p) => p.startsWith('q='));
    if (name && !(q && Number(q.slice(2)) === 0)) accepted.add(name);
  }
  for (const [encoding, ext] of [['br', '.br'], ['gzip', '.gz']]) {
    if (!accepted.has(encoding)) continue;
    const variant = await servableFile(realRoot, file + ext);
    if (variant) return { encoding, file: variant.file, size: variant.info.size };
  }
  return null;
}

/** Sends `size` bytes of the open file `handle` (its length when opened): more if the file
 * grew is never sent, and if it was cut short the connection is ended, not the response. The
 * file is closed when the response ends or the client goes away. */
function sendFile(res, handle, size, sendTimeoutMs) {
  if (size === 0) {
    handle.close().catch(() => {});
    res.end();
    return;
  }
  const stream = handle.createReadStream({ start: 0, end: size - 1, autoClose: true });
  let sent = 0;
  // Progress is a chunk read (the stream reads only as the client takes what was sent); none
  // for sendTimeoutMs, and the client is cut off.
  let progressed = Date.now();
  const watchdog = setInterval(() => {
    if (Date.now() - progressed > sendTimeoutMs) res.destroy();
  }, Math.max(50, sendTimeoutMs / 4));
  stream.on('data', (chunk) => {
    sent += chunk.length;
    progressed = Date.now();
  });
  stream.on('error', () => res.destroy());
  stream.on('end', () => (sent === size ? res.end() : res.destroy()));
  res.on('close', () => {
    clearInterval(watchdog);
    stream.destroy();
  });
  stream.pipe(res, { end: false });
}

export function createRotlabServer({ root, quiet = true, sendTimeoutMs = SEND_TIMEOUT_MS }) {
  root = path.resolve(root);
  const server = createServer(async (req, res) => {
    const started = process.hrtime.bigint();
    let refused = null; // why a malformed request was answered 400: always logged, in one line
    res.on('finish', () => {
      if (quiet && !refused) return;
      const ms = Number(process.hrtime.bigint() - started) / 1e6;
      const line = `${req.method} ${quoted(req.url)} ${res.statusCode} ${ms.toFixed(1)} ms`;
      if (refused) console.error(`rotlab server: ${line}: ${refused}`);
      else console.log(line);
    });
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        send(res, 405, 'method not allowed', { Allow: 'GET, HEAD' });
        return;
      }
      let wanted;
      try {
        wanted = targetPath(req.url);
      } catch (err) {
        if (!(err instanceof BadTarget)) throw err;
        refused = `bad request target (${err.message})`;
        send(res, 400, 'bad request');
        return;
      }
      // Checked twice: the path as asked (no dot segment, inside the root), then the real
      // path once every symbolic link is followed (a link may lead out of the root).
      const file = path.join(root, wanted);
      const realRoot = await realpath(root).catch(() => null);
      const found = realRoot && servable(root, file) ? await servableFile(realRoot, file) : null;
      if (!found) {
        send(res, 404, 'not found');
        return;
      }
      // The file itself and then its variant are opened, and their lengths measured on the
      // open files: what is sent is what was measured, whatever happens to the names after.
      const variant = await pickEncoding(realRoot, file, String(req.headers['accept-encoding'] ?? ''));
      const handle = await open(variant ? variant.file : found.file, 'r');
      let info;
      try {
        info = await handle.stat();
      } catch (err) {
        await handle.close().catch(() => {});
        throw err;
      }
      const type = MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
      const etag = `"${info.size.toString(16)}-${Math.floor(info.mtimeMs).toString(16)}${variant ? `-${variant.encoding}` : ''}"`;
      const headers = {
        ...SECURITY_HEADERS,
        'Content-Type': type,
        // Hashed names never change: keep them a year without asking. The rest (the page,
        // sw.js, the manifest and icons) may change under its name: keep copies, but ask each
        // time.
        'Cache-Control': CONTENT_HASHED.test(file) ? 'public, max-age=31536000, immutable' : 'no-cache',
        ETag: etag,
        'Last-Modified': info.mtime.toUTCString(),
        Vary: 'Accept-Encoding',
        'Content-Length': String(info.size),
      };
      if (variant) headers['Content-Encoding'] = variant.encoding;
      if (req.headers['if-none-match'] === etag || req.method === 'HEAD') {
        await handle.close();
        if (req.method === 'HEAD') {
          res.writeHead(200, headers);
        } else {
          delete headers['Content-Length'];
          res.writeHead(304, headers);
        }
        res.end();
        return;
      }
      res.writeHead(200, headers);
      sendFile(res, handle, info.size, sendTimeoutMs);
    } catch (err) {
      if (!res.headersSent) send(res, 500, 'internal error');
      else res.destroy();
      console.error(`rotlab server: ${req.method} ${quoted(req.url)}: ${err?.stack ?? err}`);
    }
  });
  return server;
}

/** Whether `address` (as bound) is every interface: 0.0.0.0, ::, or 0.0.0.0 written as IPv6. */
export function isEveryInterface(address) {
  const plain = address.toLowerCase().replace(/^::ffff:/, '');
  return plain === '0.0.0.0' || plain === '::' || plain === '0:0:0:0:0:0:0:0';
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  let opts;
  try {
    opts = parseArgs(process.argv.slice(2));
  } catch (err) {
    console.error(`serve.mjs: ${err.message}`);
    process.exit(2);
  }
  try {
    const s = await stat(path.join(opts.root, 'index.html'));
    if (!s.isFile()) throw new Error();
  } catch {
    console.error(`serve.mjs: ${opts.root}/index.html is missing: build first with 'bash scripts/web.sh build'`);
    process.exit(2);
  }
  const server = createRotlabServer(opts);
  server.on('error', (err) => {
    console.error(`serve.mjs: cannot listen on ${opts.host}:${opts.port}: ${err.message}${err.code === 'EADDRINUSE' ? ' (choose another with --port N or PORT=N)' : ''}`);
    process.exit(1);
  });
  server.listen(opts.port, opts.host, () => {
    // The address bound, not the one asked for ('localhost' may be ::1 or 127.0.0.1).
    const { address, family, port } = server.address();
    const host = family === 'IPv6' || family === 6 ? `[${address}]` : address;
    console.log(`rotlab: serving ${opts.root} at http://${host}:${port}/`);
    if (isEveryInterface(address)) {
      console.log(`rotlab: that is every network interface: other machines can reach it; on this one open http://127.0.0.1:${port}/`);
    }
  });
  for (const signal of ['SIGINT', 'SIGTERM']) {
    process.on(signal, () => {
      server.close(() => process.exit(0));
      server.closeAllConnections();
    });
  }
}
