// `imp view` end to end: the server's file policy over raw HTTP, then the live page in
// headless chromium.
//
//   node tests/viewer/live.mjs --imp PATH/TO/imp
//
// Checks, in order:
//   1. imp view prints its URL on 127.0.0.1; it serves the page, the viewer's files and
//      the mesh, and nothing else: `../`, encoded `%2e%2e/`, absolute paths, the script
//      itself and other methods get no file; a second imp view on its port fails;
//   2. the page shows the coarse mesh, then the full one, and says which;
//   3. an edit of the script (saved by renaming, as editors do) brings a new mesh with
//      more triangles, and the camera the user moved stays where it was;
//   4. a syntax error shows in the page as the terminal prints it (file:line:col, no
//      colour codes) over the last good mesh; fixing it clears it with a new mesh;
//   5. an edit of an imported file brings a new mesh;
//   6. a script with a `param` gets an input for it in the page's panel; a new value
//      there brings a new mesh, a value out of range shows the error, and Defaults
//      goes back; the server takes settings only as JSON;
//   7. SIGINT stops imp view with exit status 0.
// Exits 77 (skipped) only when chromium is not installed.

import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { request } from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { browserTooling, checkList, guardNetwork, launchChromium, skipStatus, viewerRoot } from './harness.mjs';

const { failures, check } = checkList();

// A request with the path sent exactly as given (fetch would normalise `../` away).
function rawRequest(origin, rawPath, method = 'GET') {
  const { hostname, port } = new URL(origin);
  return new Promise((resolve, reject) => {
    const req = request({ hostname, port, path: rawPath, method }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, type: res.headers['content-type'], body: Buffer.concat(chunks) }));
    });
    req.on('error', reject);
    req.end();
  });
}

function postRequest(origin, rawPath, type, body) {
  const { hostname, port } = new URL(origin);
  return new Promise((resolve, reject) => {
    const req = request({ hostname, port, path: rawPath, method: 'POST', headers: { 'Content-Type': type } }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, body: Buffer.concat(chunks).toString() }));
    });
    req.on('error', reject);
    req.end(body);
  });
}

function saveByRename(file, text) {
  writeFileSync(`${file}.new`, text);
  renameSync(`${file}.new`, file);
}

async function startView(imp, script) {
  const child = spawn(imp, ['view', script, '--port', '0', '--cell', '0.05', '--quiet'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stdout = '';
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  const url = await new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      stdout += d;
      const line = stdout.split('\n')[0];
      if (stdout.includes('\n')) resolve(line);
    });
    exited.then(() => reject(new Error(`imp view exited before printing its URL:\n${stderr}`)));
  });
  return { child, url, exited, stderr: () => stderr };
}

async function checkFilePolicy(origin, script) {
  const page = await rawRequest(origin, '/');
  check(page.status === 200 && page.body.toString().includes('imp viewer'), `GET / serves the viewer page (${page.status})`);
  const js = await rawRequest(origin, '/viewer.js');
  check(js.status === 200 && js.type.startsWith('text/javascript'), `GET /viewer.js serves the script (${js.status}, ${js.type})`);
  const three = await rawRequest(origin, '/vendor/three/build/three.module.js');
  check(three.status === 200, `GET /vendor/three/build/three.module.js serves three.js (${three.status})`);

  const outside = [
    '/../CMakeLists.txt',
    '/../../CMakeLists.txt',
    '/vendor/../../../CMakeLists.txt',
    '/%2e%2e/%2e%2e/CMakeLists.txt',
    '/%2E%2E%2F%2E%2E%2FCMakeLists.txt',
    '/vendor/%2e%2e/index.html',
    '/etc/passwd',
    '//etc/passwd',
    `/${path.join(viewerRoot, 'index.html')}`,
    `/${path.relative('/', script)}`,
    `/${path.basename(script)}`,
    '/docs/viewer/index.html',
    '/vendor/',
  ];
  for (const p of outside) {
    const res = await rawRequest(origin, p);
    check(res.status >= 400 && !res.body.toString().includes('cmake_minimum_required') && !res.body.toString().includes('root:'),
      `GET ${p} gets no file (${res.status})`);
  }
  const post = await rawRequest(origin, '/viewer.js', 'POST');
  check(post.status >= 400, `POST /viewer.js is refused (${post.status})`);
}

const pageState = (page) => page.evaluate(() => ({
  mesh: Number(document.body.dataset.liveMesh ?? 0),
  error: document.body.dataset.liveError === 'true',
  errorText: document.getElementById('live-error').textContent,
  live: document.getElementById('live').textContent,
  camera: document.body.dataset.camera,
  triangles: Number((document.getElementById('file-info').textContent.match(/^([\d,]+) triangles/)?.[1] ?? '0').replaceAll(',', '')),
  state: document.body.dataset.state,
}));

async function waitFor(page, what, predicate, timeout = 60000) {
  const start = Date.now();
  let last = null;
  while (Date.now() - start < timeout) {
    last = await pageState(page);
    if (predicate(last)) return last;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`timed out waiting for ${what}; the page: ${JSON.stringify(last)}`);
}

async function main() {
  const playwright = browserTooling();
  if (!playwright) return skipStatus;
  const imp = process.argv[process.argv.indexOf('--imp') + 1];
  if (!imp || !process.argv.includes('--imp')) throw new Error('usage: live.mjs --imp PATH');

  const scratch = mkdtempSync(path.join(os.tmpdir(), 'imp-view-'));
  const script = path.join(scratch, 'main.imp');
  const imported = path.join(scratch, 'size.imp');
  writeFileSync(imported, 'r = 1\n');
  writeFileSync(script, 'import "size.imp"\nsphere(r)\n');
  const view = await startView(imp, script);
  let browser = null;
  try {
    check(/^http:\/\/127\.0\.0\.1:\d+\/\?live$/.test(view.url), `imp view prints its URL on 127.0.0.1 (${view.url})`);
    const origin = new URL(view.url).origin;
    await checkFilePolicy(origin, script);
    const busy = spawnSync(imp, ['view', script, '--port', new URL(origin).port], { encoding: 'utf8', timeout: 20000 });
    check(busy.status === 2 && /cannot listen on 127\.0\.0\.1:\d+/.test(busy.stderr),
      `a second imp view on the same port fails (${busy.status}: ${busy.stderr.trim().split('\n')[0]})`);

    browser = await launchChromium(playwright);
    const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
    const outside = await guardNetwork(context, origin);
    const page = await context.newPage();
    const pageErrors = [];
    page.on('pageerror', (err) => pageErrors.push(err.message));
    // Every stage the page reported, in order.
    await page.addInitScript(() => {
      window.stagesShown = [];
      document.addEventListener('DOMContentLoaded', () => {
        const live = document.getElementById('live');
        new MutationObserver(() => {
          const stage = live.textContent.split('\n')[0];
          if (window.stagesShown.at(-1) !== stage) window.stagesShown.push(stage);
        }).observe(live, { childList: true, characterData: true, subtree: true });
      });
    });
    await page.goto(view.url);

    let s = await waitFor(page, 'the first mesh', (p) => p.mesh >= 1 && p.state === 'ready');
    check(s.triangles > 0 && !s.error, `the page shows a first mesh (${s.triangles} triangles, ${s.live.split('\n')[0]})`);
    s = await waitFor(page, 'the full mesh', (p) => p.state === 'ready' && /^Live: full mesh/.test(p.live));
    check(/^Live: full mesh \(version 2\)$/.test(s.live.split('\n')[0]), `then the full mesh: ${s.live.split('\n')[0]}`);
    const oneSphere = s.triangles;

    // Orbit: the camera leaves the framing the page chose.
    const framed = s.camera;
    await page.mouse.move(400, 300);
    await page.mouse.down();
    await page.mouse.move(300, 250, { steps: 5 });
    await page.mouse.up();
    s = await pageState(page);
    check(s.camera !== framed, `dragging moves the camera (${framed} -> ${s.camera})`);
    const moved = s.camera;

    saveByRename(script, 'import "size.imp"\nsphere(r) | sphere(r).move(3, 0, 0)\n');
    const before = s.mesh;
    s = await waitFor(page, 'the edited mesh', (p) => p.mesh > before && p.state === 'ready' && /full mesh/.test(p.live) && p.triangles !== oneSphere);
    check(s.triangles > 1.8 * oneSphere, `the edit brings a new mesh (version ${s.mesh}, ${oneSphere} -> ${s.triangles} triangles)`);
    check(s.camera === moved, `the camera stays where the user put it (${s.camera})`);
    const stages = await page.evaluate(() => window.stagesShown);
    const coarse = stages.indexOf(`Live: coarse mesh (version ${before + 1})`);
    check(coarse >= 0 && stages.indexOf(`Live: full mesh (version ${before + 2})`) > coarse,
      `the page reported the coarse mesh, then the full one (${stages.join('; ')})`);

    const good = s.mesh;
    saveByRename(script, 'import "size.imp"\nsphere(r) | \n');
    s = await waitFor(page, 'the error', (p) => p.error);
    const terminal = view.stderr();
    check(/main\.imp:\d+:\d+: error: /.test(s.errorText), `the page shows the diagnostic: ${s.errorText.split('\n')[0]}`);
    check(terminal.includes(s.errorText.trim()), 'the terminal printed the same diagnostic');
    check(!s.errorText.includes('\x1b'), 'the diagnostic has no terminal colour codes');
    check(s.mesh === good && s.triangles > oneSphere, 'the last good mesh stays on show under it');

    saveByRename(script, 'import "size.imp"\nsphere(r) | sphere(r).move(0, 3, 0)\n');
    s = await waitFor(page, 'the fix', (p) => !p.error && p.mesh > good && p.state === 'ready');
    check(!s.error && s.errorText === '', `fixing it clears the error (version ${s.mesh})`);

    const fixed = s.mesh;
    writeFileSync(imported, 'r = 0.5\n');
    s = await waitFor(page, 'the mesh after the import changed', (p) => p.mesh > fixed && p.state === 'ready');
    check(true, `an edit of the imported file brings a new mesh (version ${s.mesh})`);

    // Parameters: the panel lists them, and a change there meshes again.
    saveByRename(script, 'param radius = 0.5, min: 0.25, max: 2   # the sphere\'s radius\nsphere(radius)\n');
    const input = page.locator('#parameters input[name="radius"]');
    await input.waitFor({ state: 'visible', timeout: 60000 });
    const idle = (p) => p.state === 'ready' && /full mesh/.test(p.live) && !p.live.includes('meshing');
    s = await waitFor(page, 'the parametric mesh', (p) => p.mesh > fixed && idle(p));
    const small = s.triangles;
    const shown = await page.evaluate(() => ({
      value: document.querySelector('#parameters input[name="radius"]').value,
      min: document.querySelector('#parameters input[name="radius"]').min,
      max: document.querySelector('#parameters input[name="radius"]').max,
      hint: document.querySelector('#parameters .parameter-hint')?.textContent,
    }));
    check(shown.value === '0.5' && shown.min === '0.25' && shown.max === '2' && shown.hint === "the sphere's radius",
      `the panel shows the parameter, its range and description (${JSON.stringify(shown)})`);
    let version = s.mesh;
    await input.fill('1');
    await input.press('Enter');
    s = await waitFor(page, 'the mesh with radius 1', (p) => p.mesh > version && idle(p));
    check(s.triangles > 3 * small, `a new radius in the panel brings a new mesh (${small} -> ${s.triangles} triangles)`);
    version = s.mesh;
    await input.fill('5');
    await input.press('Enter');
    s = await waitFor(page, 'the range error', (p) => p.error);
    check(/-D radius:1:1: error: 5 is above the maximum, 2/.test(s.errorText), `a value out of range shows the error: ${s.errorText.split('\n')[0]}`);
    check(s.mesh === version, 'the last good mesh stays on show under it');
    await page.click('#parameters-reset');
    s = await waitFor(page, 'the default mesh', (p) => !p.error && p.mesh > version && idle(p));
    check(s.triangles === small, `Defaults goes back to the script's radius (${s.triangles} triangles)`);
    const form = await postRequest(origin, '/parameters', 'application/x-www-form-urlencoded', 'radius=2');
    check(form.status === 400, `a form post of settings is refused (${form.status}: ${form.body})`);
    const bad = await postRequest(origin, '/parameters', 'application/json', '{"radius": 2}');
    check(bad.status === 400 && /must be a string/.test(bad.body), `a setting that is not imp text is refused (${bad.status}: ${bad.body})`);

    check(outside.length === 0, `the page asked for nothing outside imp view (${outside.join(', ') || 'none'})`);
    check(pageErrors.length === 0, `the page raised no errors (${pageErrors.join('; ') || 'none'})`);
  } finally {
    await browser?.close();
    view.child.kill('SIGINT');
    const { code, signal } = await view.exited;
    check(code === 0, `SIGINT stops imp view with exit status 0 (${code}, ${signal})`);
    rmSync(scratch, { recursive: true, force: true });
  }
  if (failures.length > 0) {
    console.log(`\n${failures.length} check(s) failed`);
    return 1;
  }
  console.log('\nall checks passed');
  return 0;
}

main().then((status) => process.exit(status), (err) => {
  console.error(err);
  process.exit(1);
});
