// scripts/serve.mjs: types, compression, caching and security headers; nothing outside the root
// (symbolic links followed), no hidden paths, 400 for malformed targets, no empty host.

import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdir, mkdtemp, readdir, readFile, rm, symlink, writeFile } from 'node:fs/promises';
import { Agent, request } from 'node:http';
import { appendFile, truncate } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { DIST, REPO, SERVER, startServer, useServer } from './helpers.mjs';

/** The build's content-hashed module and glue (scripts/stamp.mjs), as paths on the server. */
async function hashedFiles() {
  const names = await readdir(DIST);
  const one = (re) => {
    const found = names.filter((n) => re.test(n));
    assert.equal(found.length, 1, `the build has one ${re}: ${names.join(', ')}`);
    return `/${found[0]}`;
  };
  return {
    wasm: one(/^rotlab-[0-9a-f]{16}\.wasm$/),
    js: one(/^rotlab-[0-9a-f]{16}\.js$/),
    main: one(/^main-[0-9a-f]{16}\.js$/),
    style: one(/^style-[0-9a-f]{16}\.css$/),
  };
}

const server = useServer();
let scratch; // temporary folders for the roots made here
before(async () => {
  scratch = await mkdtemp(path.join(tmpdir(), 'rotlab-server-test-'));
});
after(async () => {
  if (scratch) await rm(scratch, { recursive: true, force: true });
});

/** A raw request (fetch would decode and normalise), returning status, headers, length and body. */
function get(pathname, { method = 'GET', headers = {}, base = server.url } = {}) {
  const url = new URL(base);
  return new Promise((resolve, reject) => {
    const host = url.hostname.replace(/^\[(.*)\]$/, '$1'); // [::1] → ::1
    const req = request({ host, port: url.port, path: pathname, method, headers }, (res) => {
      const chunks = [];
      res.on('data', (chunk) => chunks.push(chunk));
      res.on('end', () => {
        const body = Buffer.concat(chunks);
        resolve({ status: res.statusCode, headers: res.headers, bytes: body.length, body: body.toString() });
      });
    });
    req.on('error', reject);
    req.end();
  });
}

/** Makes the files (name → text; a `{ link }` value makes a symbolic link) under a new folder. */
async function makeTree(name, files) {
  const dir = path.join(scratch, name);
  for (const [file, content] of Object.entries(files)) {
    const full = path.join(dir, file);
    await mkdir(path.dirname(full), { recursive: true });
    if (typeof content === 'string') await writeFile(full, content);
    else await symlink(content.link, full);
  }
  return dir;
}

/** scripts/serve.mjs as its own process, without the caller's PORT and ROTLAB_HOST. */
function runServer(args, env = {}) {
  const base = { ...process.env };
  delete base.PORT;
  delete base.ROTLAB_HOST;
  const child = spawn(process.execPath, [SERVER, ...args], { env: { ...base, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
  const out = { stdout: '', stderr: '' };
  child.stdout.on('data', (d) => (out.stdout += d));
  child.stderr.on('data', (d) => (out.stderr += d));
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal, ...out })));
  return {
    exited,
    /** The URL from the "serving" line, once printed; throws if the server exits first. */
    async url() {
      for (let i = 0; i < 200; i++) {
        const m = out.stdout.match(/^rotlab: serving .* at (http:\S+)$/m);
        if (m) return m[1];
        if (child.exitCode !== null) break;
        await new Promise((r) => setTimeout(r, 25));
      }
      throw new Error(`the server did not start:\n${out.stdout}${out.stderr}`);
    },
    /** Stops it (SIGTERM) and returns its exit and output. */
    async stop() {
      if (child.exitCode === null) child.kill('SIGTERM');
      return exited;
    },
  };
}

test('the page and its files have the right types and strict headers', async () => {
  const page = await get('/');
  assert.equal(page.status, 200);
  assert.equal(page.headers['content-type'], 'text/html; charset=utf-8');
  const csp = page.headers['content-security-policy'];
  for (const directive of ["default-src 'self'", "script-src 'self' 'wasm-unsafe-eval'", "object-src 'none'", "frame-ancestors 'none'", "base-uri 'none'"]) {
    assert.ok(csp.includes(directive), `CSP has ${directive}: ${csp}`);
  }
  assert.doesNotMatch(csp, /unsafe-inline/);
  assert.doesNotMatch(csp, /'unsafe-eval'/);
  assert.equal(page.headers['x-content-type-options'], 'nosniff');
  assert.equal(page.headers['x-frame-options'], 'DENY');
  assert.equal(page.headers['referrer-policy'], 'no-referrer');
  assert.equal(page.headers['cache-control'], 'no-cache');
  assert.ok(page.headers.etag);

  for (const directive of ["worker-src 'self'", "manifest-src 'self'"]) {
    assert.ok(csp.includes(directive), `CSP has ${directive}: ${csp}`);
  }
  const { wasm, js, main, style } = await hashedFiles();
  const hashed = [
    [wasm, 'application/wasm'],
    [js, 'text/javascript; charset=utf-8'],
    [main, 'text/javascript; charset=utf-8'],
    [style, 'text/css; charset=utf-8'],
  ];
  for (const [file, type] of hashed) {
    const res = await get(file);
    assert.equal(res.status, 200, file);
    assert.equal(res.headers['content-type'], type, file);
    assert.equal(res.headers['cache-control'], 'public, max-age=31536000, immutable', `${file} never changes under its name`);
    assert.ok(page.body.includes(`"${file.slice(1)}"`), `index.html names ${file}`);
  }
  for (const plain of ['/main.js', '/style.css', '/rotlab.js', '/rotlab_bg.wasm']) {
    assert.equal((await get(plain)).status, 404, `the build keeps no unhashed ${plain}`);
  }
  assert.ok((await get(main)).body.includes(js.slice(1)), 'main.js imports the hashed glue');
  const worker = await get('/sw.js');
  assert.equal(worker.headers['content-type'], 'text/javascript; charset=utf-8');
  assert.equal(worker.headers['cache-control'], 'no-cache', 'the worker is checked for a new build on every visit');
  assert.ok(worker.body.includes(js.slice(1)) && !worker.body.includes('__BUILD__'), 'sw.js is stamped with the build');
  assert.equal((await get('/manifest.webmanifest')).headers['content-type'], 'application/manifest+json; charset=utf-8');
  assert.equal((await get('/icon-192.png')).headers['content-type'], 'image/png');
});

/** The directives of a policy, in order. */
const directives = (policy) => policy.split(';').map((d) => d.trim()).filter(Boolean);

test("index.html's CSP <meta> is the header's policy, less what only a header can carry", async () => {
  const header = directives((await get('/')).headers['content-security-policy']);
  // frame-ancestors (and report-uri, sandbox) are ignored in a <meta>, with a console error.
  const expected = header.filter((d) => !/^(frame-ancestors|report-uri|sandbox)\b/.test(d));
  assert.ok(expected.length >= 8, `the header has its directives: ${header.join('; ')}`);
  const pages = {
    'web/index.html': await readFile(path.join(REPO, 'web', 'index.html'), 'utf8'),
    'the page served': (await get('/')).body,
  };
  for (const [what, html] of Object.entries(pages)) {
    const metas = [...html.matchAll(/<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]*)"\s*\/?>/gi)];
    assert.equal(metas.length, 1, `${what} has one CSP <meta>`);
    assert.deepEqual(directives(metas[0][1]), expected, `${what}: the <meta> policy, directive by directive, is the header's`);
  }
});

test('compressed copies go to clients that accept them, with Vary', async () => {
  const { wasm } = await hashedFiles();
  const raw = await get(wasm);
  const br = await get(wasm, { headers: { 'Accept-Encoding': 'gzip, deflate, br' } });
  const gz = await get(wasm, { headers: { 'Accept-Encoding': 'gzip' } });
  const refused = await get(wasm, { headers: { 'Accept-Encoding': 'br;q=0, gzip;q=0' } });
  assert.equal(raw.headers['content-encoding'], undefined);
  assert.equal(br.headers['content-encoding'], 'br');
  assert.equal(gz.headers['content-encoding'], 'gzip');
  assert.equal(refused.headers['content-encoding'], undefined);
  assert.ok(br.bytes < gz.bytes && gz.bytes < raw.bytes, `sizes br ${br.bytes} < gzip ${gz.bytes} < raw ${raw.bytes}`);
  assert.equal(Number(br.headers['content-length']), br.bytes);
  assert.equal(br.headers.vary, 'Accept-Encoding');
  assert.equal(br.headers['content-type'], 'application/wasm');
});

test('an unchanged file is answered 304', async () => {
  const first = await get('/sw.js');
  const again = await get('/sw.js', { headers: { 'If-None-Match': first.headers.etag } });
  assert.equal(again.status, 304);
  assert.equal(again.bytes, 0);
});

test('nothing outside the build, no hidden files, only GET and HEAD', async () => {
  for (const p of ['/../package.json', '/%2e%2e/package.json', '/..%2fpackage.json', '/%2e%2e%2f%2e%2e%2fCargo.toml', '/nope.html', '/.gitignore']) {
    assert.equal((await get(p)).status, 404, p);
  }
  assert.equal((await get('/', { method: 'POST' })).status, 405);
  const head = await get('/', { method: 'HEAD' });
  assert.equal(head.status, 200);
  assert.equal(head.bytes, 0);
  assert.ok(head.headers['content-security-policy']);
});

test('a symbolic link inside the root to a file outside it is not followed', async () => {
  await makeTree('outside', { 'secret.txt': 'secret\n', 'dir/secret.txt': 'secret\n' });
  const root = await makeTree('links', {
    'index.html': '<!DOCTYPE html>\n',
    'inside.txt': 'inside\n',
    'out.txt': { link: '../outside/secret.txt' },
    'out-abs.txt': { link: path.join(scratch, 'outside', 'secret.txt') },
    outdir: { link: '../outside/dir' },
    'alias.txt': { link: 'inside.txt' }, // stays inside: served
    'inside.txt.gz': { link: '../outside/secret.txt' }, // a "compressed copy" that leads out
  });
  const s = await startServer({ root });
  try {
    for (const p of ['/out.txt', '/out-abs.txt', '/outdir/secret.txt']) {
      const res = await get(p, { base: s.url });
      assert.equal(res.status, 404, `${p} (a link out of the root): ${res.body}`);
    }
    const alias = await get('/alias.txt', { base: s.url });
    assert.equal(alias.status, 200, 'a link to a file inside the root is served');
    assert.equal(alias.body, 'inside\n');
    const gz = await get('/inside.txt', { base: s.url, headers: { 'Accept-Encoding': 'gzip' } });
    assert.equal(gz.status, 200);
    assert.equal(gz.headers['content-encoding'], undefined, 'no compressed copy that is a link out of the root');
    assert.equal(gz.body, 'inside\n');
  } finally {
    await s.close();
  }
  // The root itself may be a link: what counts is what lies under its real path.
  const linkedRoot = path.join(scratch, 'linked-root');
  await symlink(root, linkedRoot);
  const t = await startServer({ root: linkedRoot });
  try {
    assert.equal((await get('/inside.txt', { base: t.url })).status, 200, 'served from a root that is a link');
    assert.equal((await get('/out.txt', { base: t.url })).status, 404, 'and still nothing out of it');
  } finally {
    await t.close();
  }
});

test('no path with any segment that starts with a dot', async () => {
  const root = await makeTree('hidden', {
    'index.html': '<!DOCTYPE html>\n',
    '.git/config': '[core]\n',
    '.git/index.html': 'hidden\n',
    'sub/.hidden/file.txt': 'hidden\n',
    'sub/file.txt': 'visible\n',
    visible: { link: '.git' }, // a link whose real path is hidden
  });
  const s = await startServer({ root });
  try {
    for (const p of ['/.git/config', '/.git/', '/.git/index.html', '/%2egit/config', '/sub/.hidden/file.txt', '/sub/%2Ehidden/file.txt', '/visible/config']) {
      const res = await get(p, { base: s.url });
      assert.equal(res.status, 404, `${p}: ${res.body}`);
    }
    assert.equal((await get('/sub/file.txt', { base: s.url })).status, 200);
    assert.equal((await get('/', { base: s.url })).status, 200);
  } finally {
    await s.close();
  }
});

test('a malformed request target is answered 400 and logged in one line, even with --quiet', async () => {
  const root = await makeTree('malformed', { 'index.html': '<!DOCTYPE html>\n' });
  const s = runServer(['--root', root, '--port', '0', '--quiet']);
  const base = await s.url();
  const targets = ['/%zz', '/a%00b'];
  let stderr;
  try {
    for (const p of targets) {
      const res = await get(p, { base });
      assert.equal(res.status, 400, `${p}: ${res.body}`);
      assert.equal(res.body, 'bad request\n');
    }
    assert.equal((await get('/', { base })).status, 200, 'and the server goes on serving');
  } finally {
    ({ stderr } = await s.stop());
  }
  const lines = stderr.split('\n').filter(Boolean);
  assert.equal(lines.length, targets.length, `one line per bad request on stderr, got:\n${stderr}`);
  for (const [i, p] of targets.entries()) {
    assert.ok(lines[i].startsWith(`rotlab server: GET ${p} 400 `), `the line names the request: ${lines[i]}`);
  }
  assert.doesNotMatch(stderr, /^\s+at /m, 'no stack trace');
});

test('an empty host or port is refused, not read as every interface or any port', async () => {
  const root = await makeTree('empty-host', { 'index.html': '<!DOCTYPE html>\n' });
  for (const [args, env, message] of [
    [['--port', '0'], { ROTLAB_HOST: '' }, /ROTLAB_HOST is empty/],
    [['--port', '0', '--host', ''], {}, /--host is empty/],
    [['--port', '0'], { ROTLAB_HOST: '  ' }, /ROTLAB_HOST is empty/],
    [[], { PORT: '' }, /PORT must be a whole number/],
  ]) {
    const s = runServer(['--root', root, ...args], env);
    // It should exit at once; a server that starts instead prints its "serving" line.
    const result = await Promise.race([s.exited, s.url().then(() => null, () => s.exited)]);
    if (!result) await s.stop();
    assert.ok(result, `${JSON.stringify({ args, env })}: the server should refuse to start, but it is running`);
    assert.equal(result.code, 2, `exit status for ${JSON.stringify({ args, env })}`);
    assert.match(result.stderr, message);
    assert.equal(result.stdout, '', 'it never says it is serving');
  }
});

test('the address printed is the one bound', async () => {
  const root = await makeTree('bound', { 'index.html': '<!DOCTYPE html>\n' });
  const s = runServer(['--root', root, '--port', '0', '--host', 'localhost']);
  try {
    const url = await s.url();
    // 'localhost' resolves to 127.0.0.1 or ::1: the line gives the one the socket has.
    assert.match(url, /^http:\/\/(127\.0\.0\.1|\[::1\]):[1-9][0-9]*\/$/);
    assert.equal((await get('/', { base: url })).status, 200, `served at ${url}`);
  } finally {
    await s.stop();
  }
});

/** Open file descriptors of this process (the in-process servers run in it). */
const openFds = async () => (await readdir('/proc/self/fd')).length;

/** Starts a GET of `pathname` and hands the response to `onResponse` with the request, without
 * reading the body; resolves with whatever `onResponse` resolves with. */
function startGet(base, pathname, onResponse, agent) {
  const url = new URL(base);
  return new Promise((resolve, reject) => {
    const req = request({ host: url.hostname, port: url.port, path: pathname, agent }, (res) => {
      Promise.resolve(onResponse(res, req)).then(resolve, reject);
    });
    req.on('error', (err) => (err.code === 'ECONNRESET' ? resolve('reset') : reject(err)));
    req.end();
  });
}

const MB = 1024 * 1024;

test('downloads cut short close their files, and the server goes on serving', async () => {
  const root = await makeTree('aborted', { 'index.html': '<!DOCTYPE html>\n' });
  await writeFile(path.join(root, 'big.bin'), Buffer.alloc(8 * MB, 7));
  const own = await startServer({ root });
  try {
    await get('/', { base: own.url }); // the first request opens what the server keeps open
    const before = await openFds();
    for (let i = 0; i < 100; i++) {
      await startGet(own.url, '/big.bin', (res, req) =>
        new Promise((resolve) => {
          let got = 0;
          res.on('data', (chunk) => {
            got += chunk.length;
            if (got >= MB) {
              req.destroy();
              resolve();
            }
          });
          res.on('error', resolve);
        }),
      );
    }
    // The server learns of each close a moment later.
    let after = await openFds();
    for (let i = 0; i < 50 && after > before + 2; i++) {
      await new Promise((r) => setTimeout(r, 100));
      after = await openFds();
    }
    assert.ok(after <= before + 2, `open files before ${before}, after 100 cut downloads ${after}`);
    const res = await get('/big.bin', { base: own.url });
    assert.equal(res.status, 200);
    assert.equal(res.bytes, 8 * MB, 'and a whole download still comes whole');
  } finally {
    await own.close();
  }
});

test('a file that grows or shrinks while it is sent is never sent past its length or short', async () => {
  const root = await makeTree('changing', { 'index.html': '<!DOCTYPE html>\n' });
  const file = path.join(root, 'grows.bin');
  const own = await startServer({ root });
  const agent = new Agent({ keepAlive: true, maxSockets: 1 });
  try {
    // Grows: exactly Content-Length bytes come, and the next request on the same connection is
    // answered as itself (extra bytes would be read as its response).
    await writeFile(file, Buffer.alloc(8 * MB, 1));
    const grown = await startGet(own.url, '/grows.bin', async (res) => {
      res.pause();
      await appendFile(file, Buffer.alloc(2 * MB, 2));
      const chunks = [];
      for await (const chunk of res) chunks.push(chunk);
      return { length: Number(res.headers['content-length']), body: Buffer.concat(chunks) };
    }, agent);
    assert.equal(grown.length, 8 * MB);
    assert.equal(grown.body.length, 8 * MB, 'no byte past Content-Length');
    assert.ok(grown.body.every((b) => b === 1), 'only the bytes the file had when it was opened');
    const next = await startGet(own.url, '/index.html', async (res) => {
      const chunks = [];
      for await (const chunk of res) chunks.push(chunk);
      return { status: res.statusCode, body: Buffer.concat(chunks).toString() };
    }, agent);
    assert.deepEqual(next, { status: 200, body: '<!DOCTYPE html>\n' }, 'the next response on the connection');

    // Shrinks: the response does not end as if whole.
    await writeFile(file, Buffer.alloc(8 * MB, 3));
    const shrunk = await startGet(own.url, '/grows.bin', async (res) => {
      res.pause();
      await truncate(file, 1000);
      let got = 0;
      const ended = await new Promise((resolve) => {
        res.on('data', (chunk) => (got += chunk.length));
        res.on('end', () => resolve(res.complete));
        res.on('error', () => resolve(false));
        res.on('aborted', () => resolve(false));
        res.resume();
      });
      return { complete: ended, got, length: Number(res.headers['content-length']) };
    });
    assert.equal(shrunk.length, 8 * MB);
    assert.ok(shrunk === 'reset' || (!shrunk.complete && shrunk.got < shrunk.length), `a file cut short is not a complete 200: ${JSON.stringify(shrunk)}`);
  } finally {
    agent.destroy();
    await own.close();
  }
});

test('a client that stops reading is cut off after the send timeout', async () => {
  const root = await makeTree('stalled', { 'index.html': '<!DOCTYPE html>\n' });
  await writeFile(path.join(root, 'big.bin'), Buffer.alloc(32 * MB, 5));
  const { createRotlabServer } = await import(SERVER);
  const server = createRotlabServer({ root, sendTimeoutMs: 500 });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  // The server's side of the connection: a client that reads nothing never sees it close.
  const closed = new Promise((resolve) => server.on('connection', (socket) => socket.on('close', resolve)));
  const url = new URL(`http://127.0.0.1:${server.address().port}/big.bin`);
  const req = request({ host: url.hostname, port: url.port, path: url.pathname }, (res) => res.pause());
  req.on('error', () => {});
  req.end();
  try {
    const started = Date.now();
    const gaveUp = new Promise((resolve) => setTimeout(() => resolve('still open'), 10_000));
    const outcome = await Promise.race([closed.then(() => Date.now() - started), gaveUp]);
    assert.notEqual(outcome, 'still open', 'the server closed the connection of a client that reads nothing');
    assert.ok(outcome >= 400, `not before the timeout: ${outcome} ms`);
  } finally {
    req.destroy();
    server.closeAllConnections();
    await new Promise((resolve) => server.close(resolve));
  }
});

test('a target is a path: a leading // names no host', async () => {
  const root = await makeTree('slashes', { 'index.html': '<!DOCTYPE html>\n', 'sub/file.txt': 'sub\n' });
  const own = await startServer({ root });
  try {
    const sub = await get('//sub/file.txt', { base: own.url });
    assert.equal(sub.status, 200, '//sub/file.txt is /sub/file.txt');
    assert.equal(sub.body, 'sub\n');
    assert.equal((await get('//evil.example/index.html', { base: own.url })).status, 404, 'not /index.html of another host');
  } finally {
    await own.close();
  }
});

test('every interface written as IPv6 gets the warning; a long bad target is logged short', async () => {
  const root = await makeTree('warned', { 'index.html': '<!DOCTYPE html>\n' });
  const s = runServer(['--root', root, '--port', '0', '--quiet', '--host', '::ffff:0.0.0.0']);
  let out;
  try {
    const url = await s.url();
    const port = new URL(url).port;
    const long = `/${'%zz'.repeat(5000)}`;
    assert.equal((await get(long, { base: `http://127.0.0.1:${port}/` })).status, 400);
  } finally {
    out = await s.stop();
  }
  assert.match(out.stdout, /every network interface/, `the warning for ::ffff:0.0.0.0:\n${out.stdout}`);
  const lines = out.stderr.split('\n').filter(Boolean);
  assert.equal(lines.length, 1, out.stderr.slice(0, 500));
  assert.ok(lines[0].length < 400, `one short line, not ${lines[0].length} characters`);
  assert.match(lines[0], /\(15001 characters\)/, 'it says how long the target was');
});
