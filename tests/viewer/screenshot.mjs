// Photographs the web viewer showing a .glb: the page as a user sees it on opening the
// file (the same camera every time), written as a PNG. scripts/screenshot runs this on a
// freshly meshed example to make the README's picture.
//
//   node tests/viewer/screenshot.mjs --glb FILE.glb --out PICTURE.png
//        [--size 1280x800] [--colormap NAME] [--unlit]

import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import {
  chromiumPath, guardNetwork, launchChromium, loadPlaywright, startServer, vendorIsPresent, viewerRoot, waitForViewer,
} from './harness.mjs';

function parseArguments(argv) {
  const args = { glb: null, out: null, width: 1280, height: 800, colormap: null, unlit: false };
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i];
    if (flag === '--glb') args.glb = argv[++i];
    else if (flag === '--out') args.out = argv[++i];
    else if (flag === '--colormap') args.colormap = argv[++i];
    else if (flag === '--unlit') args.unlit = true;
    else if (flag === '--size') {
      const match = /^(\d+)x(\d+)$/.exec(argv[++i] ?? '');
      if (!match) throw new Error('--size takes WIDTHxHEIGHT, e.g. 1280x800');
      [args.width, args.height] = [Number(match[1]), Number(match[2])];
    } else throw new Error(`unknown argument "${flag}"`);
  }
  if (!args.glb || !args.out) throw new Error('usage: screenshot.mjs --glb FILE.glb --out PICTURE.png [--size WxH] [--colormap NAME] [--unlit]');
  return args;
}

async function main() {
  const args = parseArguments(process.argv.slice(2));
  if (!existsSync(chromiumPath)) throw new Error(`${chromiumPath} is not installed: run scripts/bootstrap`);
  const playwright = loadPlaywright();
  if (!playwright) throw new Error('playwright-core is missing from node_modules: run scripts/bootstrap');
  if (!vendorIsPresent()) throw new Error('docs/viewer/vendor/three is missing: run scripts/bootstrap');
  if (!existsSync(args.glb)) throw new Error(`${args.glb} does not exist`);

  // Served under its own name, which the page shows.
  const served = `/${encodeURIComponent(path.basename(args.glb))}`;
  const server = await startServer(viewerRoot, { [decodeURIComponent(served)]: path.resolve(args.glb) });
  const browser = await launchChromium(playwright);
  try {
    const context = await browser.newContext({ viewport: { width: args.width, height: args.height }, deviceScaleFactor: 1 });
    const outside = await guardNetwork(context, server.origin);
    const page = await context.newPage();
    const query = new URLSearchParams({ src: served });
    if (args.colormap) query.set('colormap', args.colormap);
    if (args.unlit) query.set('unlit', '1');
    await page.goto(`${server.origin}/index.html?${query}`);
    const { state, status } = await waitForViewer(page, 120000);
    if (state !== 'ready') throw new Error(`the viewer did not open ${args.glb}: ${status}`);
    if (outside.length) throw new Error(`the page asked for ${outside.join(', ')}`);
    // Let the browser composite the drawn frame before taking the picture.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    mkdirSync(path.dirname(path.resolve(args.out)), { recursive: true });
    await page.screenshot({ path: args.out, animations: 'disabled', caret: 'hide' });
    console.log(`wrote ${args.out} (${args.width}x${args.height}): ${status}`);
  } finally {
    await browser.close();
    await server.close();
  }
}

main().catch((err) => {
  console.error(`screenshot: ${err.message}`);
  process.exit(1);
});
