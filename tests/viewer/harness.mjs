// What the viewer's browser test and scripts/screenshot share: a tiny static HTTP server
// on 127.0.0.1, Debian's chromium driven by playwright-core, and a guard that fails the
// run if the page asks for anything that is not on that server.

import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const repositoryRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const viewerRoot = path.join(repositoryRoot, 'docs/viewer');
export const chromiumPath = process.env.IMP_CHROMIUM || '/usr/bin/chromium';

// Exit status that ctest reads as "skipped" (SKIP_RETURN_CODE).
export const skipStatus = 77;

const contentTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.txt': 'text/plain; charset=utf-8',
};

// Serves `root` read-only, plus `extra` ({ '/name.glb': '/abs/file.glb' }), on a free
// port of 127.0.0.1. Nothing outside root is reachable; directories are not listed.
export function startServer(root, extra = {}) {
  const server = createServer((request, response) => {
    const fail = (status, text) => {
      response.writeHead(status, { 'content-type': 'text/plain; charset=utf-8' });
      response.end(text);
    };
    if (request.method !== 'GET' && request.method !== 'HEAD') return fail(405, 'read-only server');
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(request.url, 'http://127.0.0.1').pathname);
    } catch {
      return fail(400, 'bad path');
    }
    if (pathname === '/') pathname = '/index.html';
    let file = extra[pathname];
    if (!file) {
      file = path.join(root, path.normalize(pathname));
      if (file !== root && !file.startsWith(root + path.sep)) return fail(403, 'outside the served folder');
    }
    if (!existsSync(file) || !statSync(file).isFile()) return fail(404, `${pathname} not found`);
    response.writeHead(200, {
      'content-type': contentTypes[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
      'content-length': statSync(file).size,
      'cache-control': 'no-store',
    });
    if (request.method === 'HEAD') return response.end();
    createReadStream(file).pipe(response);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      resolve({
        origin: `http://127.0.0.1:${port}`,
        close: () => new Promise((done) => { server.closeAllConnections?.(); server.close(() => done()); }),
      });
    });
  });
}

// playwright-core from the repository's pinned node_modules (scripts/bootstrap puts it
// there); null when it is missing.
export function loadPlaywright() {
  const require = createRequire(path.join(repositoryRoot, 'package.json'));
  try {
    return require('playwright-core');
  } catch {
    return null;
  }
}

// Debian's chromium, headless, without GPU (WebGL runs on SwiftShader), with a fresh
// profile, and with everything that would phone home switched off.
export async function launchChromium(playwright) {
  return playwright.chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--disable-default-apps',
      '--disable-extensions',
      '--metrics-recording-only',
      '--force-color-profile=srgb',
    ],
  });
}

// Aborts and records every request that does not go to `origin`; returns the list.
export async function guardNetwork(context, origin) {
  const outside = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith(origin + '/')) return route.continue();
    outside.push(url);
    return route.abort('blockedbyclient');
  });
  return outside;
}

// Whether the repository has the three.js files the viewer imports (scripts/bootstrap
// copies them into docs/viewer/vendor/).
export function vendorIsPresent() {
  return existsSync(path.join(viewerRoot, 'vendor/three/build/three.module.js'));
}

// What a browser test needs before it starts: playwright-core, with the three.js files
// the viewer imports in place. Null where Debian's chromium is not installed (said on
// the way), and the test exits with skipStatus.
export function browserTooling() {
  if (!existsSync(chromiumPath)) {
    console.log(`SKIP: ${chromiumPath} is not installed (scripts/bootstrap installs Debian's chromium)`);
    return null;
  }
  const playwright = loadPlaywright();
  if (!playwright) throw new Error('playwright-core is missing from node_modules: run scripts/bootstrap');
  if (!vendorIsPresent()) throw new Error('docs/viewer/vendor/three is missing: run scripts/bootstrap');
  return playwright;
}

// A page of a fresh browser context of `viewport` (device scale 1), with requests
// outside `origin` refused and listed in `outside`, and the page's errors and
// console errors listed in `errors`.
export async function guardedPage(browser, origin, viewport) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const outside = await guardNetwork(context, origin);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  return { page, outside, errors };
}

// Checks that print as they go; `failures` keeps the messages of those that failed.
export function checkList() {
  const failures = [];
  return {
    failures,
    check(condition, message) {
      console.log(`${condition ? 'ok  ' : 'FAIL'} ${message}`);
      if (!condition) failures.push(message);
      return condition;
    },
  };
}

// Waits until the page has opened a model (or failed to); returns the state and status.
export async function waitForViewer(page, timeout = 60000) {
  await page.waitForFunction(
    () => ['ready', 'error', 'empty'].includes(document.body.dataset.state),
    null,
    { timeout },
  );
  return page.evaluate(() => ({
    state: document.body.dataset.state,
    status: document.getElementById('status').textContent,
    frame: Number(document.body.dataset.frame),
  }));
}
