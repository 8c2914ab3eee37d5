// The web viewer shades and colours sharp edges sharp: on a box turned off the grid, or
// a box with a bore, exported by imp, each face it shows is one even tone up to its
// edges, as the faces' shading and curvature are. Shaded with the edge vertices' one
// mean normal, every triangle that meets an edge bent towards it, a ragged bevel as
// wide as the triangle; coloured with the edge vertices' one curvature (the sharper
// side's), every triangle of the other side that meets the edge took a wedge of that
// side's colour.
//
//   node tests/viewer/creases.mjs --glb TURNED_OR_BORED_BOX.glb [--artifacts DIR]
//
// Exits 77 (skipped) only when chromium is not installed.

import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import {
  browserTooling, checkList, guardedPage, launchChromium, skipStatus, startServer, viewerRoot, waitForViewer,
} from './harness.mjs';
import { objectPixels, readCanvas } from './pixels.mjs';

const viewport = { width: 960, height: 640 };
const background = [0x1c, 0x1e, 0x22];
// A pixel is uneven where its tone differs from a neighbour's two pixels away by more
// than this (8-bit units): across an edge between faces, and wherever a face's shading
// bends. The edges are lines, a few pixels wide; bevels are bands.
const unevenStep = 3;
const unevenShare = 0.025;

function parseArguments(argv) {
  const args = { glb: null, artifacts: null };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--glb') args.glb = argv[++i];
    else if (argv[i] === '--artifacts') args.artifacts = argv[++i];
    else throw new Error(`unknown argument "${argv[i]}"`);
  }
  if (!args.glb) throw new Error('usage: creases.mjs --glb TURNED_OR_BORED_BOX.glb [--artifacts DIR]');
  return args;
}

function unevenPixels(image, pixels) {
  let uneven = 0;
  for (const { x, y, rgb } of pixels) {
    for (const [dx, dy] of [[2, 0], [0, 2]]) {
      if (x + dx >= image.width || y + dy >= image.height) continue;
      const other = image.at(x + dx, y + dy);
      const d = Math.max(...rgb.map((c, k) => Math.abs(c - other[k])));
      if (d > unevenStep) {
        uneven++;
        break;
      }
    }
  }
  return uneven;
}

async function main() {
  const playwright = browserTooling();
  if (!playwright) return skipStatus;
  const args = parseArguments(process.argv.slice(2));
  if (!existsSync(args.glb)) throw new Error(`${args.glb} does not exist`);

  const server = await startServer(viewerRoot, { '/box.glb': path.resolve(args.glb) });
  const browser = await launchChromium(playwright);
  try {
    const { page, outside, errors } = await guardedPage(browser, server.origin, viewport);
    await page.goto(`${server.origin}/index.html?src=/box.glb`);
    const opened = await waitForViewer(page);
    if (opened.state !== 'ready') throw new Error(`the viewer did not open the box: ${opened.status}`);
    await page.mouse.move(1, 1);
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    if (args.artifacts) {
      mkdirSync(args.artifacts, { recursive: true });
      await page.screenshot({ path: path.join(args.artifacts, `${path.basename(args.glb, '.glb')}.png`) });
    }
    const image = await readCanvas(page);
    // Off the outline by 3 pixels, where antialiasing mixes the box and the background.
    const pixels = objectPixels(image, background, 3, 1);
    const uneven = unevenPixels(image, pixels);
    const share = uneven / pixels.length;
    const { failures, check } = checkList();
    check(pixels.length > 0.05 * image.width * image.height, `the box is drawn: ${pixels.length} pixels`);
    check(share < unevenShare,
      `its faces are even up to their edges: ${uneven} of ${pixels.length} pixels (${(100 * share).toFixed(2)}%) ` +
      `differ by more than ${unevenStep} from a neighbour, at most ${100 * unevenShare}%`);
    check(outside.length === 0, `the page requested nothing outside ${server.origin}`);
    check(errors.length === 0, 'the page logged no errors' + (errors.length ? `: ${errors.join(' | ')}` : ''));
    return failures.length ? 1 : 0;
  } finally {
    await browser.close();
    await server.close();
  }
}

main().then((status) => process.exit(status), (err) => {
  console.error(`creases: ${err.message}`);
  process.exit(1);
});
