// End-to-end test of the web viewer in headless chromium: it opens a .glb exported by
// imp and checks what is on screen.
//
//   node tests/viewer/e2e.mjs --glb FILE.glb [--artifacts DIR]
//   node tests/viewer/e2e.mjs --fixture           (a generated torus; for development)
//
// Checks, in order:
//   1. the page opens the file from ?src= and draws it: the canvas is not blank;
//   2. in flat (unlit) mode every object pixel is a colour of the chosen colormap, and
//      the readout under the mouse names the curvature whose colour is under it;
//      the part stands upright (the script's +z is the screen's up) and the readout
//      gives the point in the script's coordinates;
//   3. switching the colormap recolours the object, with the new map's colours, over
//      the automatic range for that map (range.js over the file's curvature);
//   4. a fixed range recolours it too (a range below every value gives the top colour);
//   5. the file picker and drag and drop open files; a missing URL gives a clear error;
//   6. the page asked for nothing outside the local server and logged no errors.
// Exits 77 (skipped) only when chromium is not installed.

import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {
  browserTooling, checkList, guardedPage, launchChromium, skipStatus, startServer, viewerRoot, waitForViewer,
} from './harness.mjs';
import { parseGlb } from '../../docs/viewer/loader.js';
import { automaticRange } from '../../docs/viewer/range.js';
import { undefinedSrgb } from '../../docs/viewer/recolour.js';
import { torusGlb } from './make-fixture.mjs';
import { distanceToRamp, nearestOnRamp, objectPixels, readCanvas } from './pixels.mjs';
import { loadReference, to8bit } from './reference.mjs';

const viewport = { width: 960, height: 640 };
const background = [0x1c, 0x1e, 0x22];
// Vertex colours are interpolated across each triangle (in linear light). Where the
// curvature changes little from vertex to vertex, a pixel is a colour of the map to
// within rounding (jet's sharp corners at cyan and yellow bend it by a few units more);
// where it jumps (a fillet meeting a flat face) a pixel blends two distant colours of
// the map and lies off it. So colours are held to the map where the picture is smooth:
// at pixels whose 5 x 5 neighbourhood differs from them by at most smoothStep.
const smoothStep = 6;           // 8-bit units, per channel
const smoothTolerance = 8;      // a smooth pixel's largest distance from the map
const smoothShare = 0.995;      // share of smooth pixels that must be that close
const smoothMinimum = 0.4;      // smooth pixels, as a share of the object's
const exactTolerance = 4;       // and over all object pixels, blends included,
const exactShare = 0.8;         // this share must lie that close to the map
function parseArguments(argv) {
  const args = { glb: process.env.IMP_VIEWER_GLB || null, artifacts: null, fixture: false, samples: null };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--glb') args.glb = argv[++i];
    else if (argv[i] === '--artifacts') args.artifacts = argv[++i];
    else if (argv[i] === '--fixture') args.fixture = true;
    else if (argv[i] === '--colormap-samples') args.samples = argv[++i];
    else throw new Error(`unknown argument "${argv[i]}"`);
  }
  return args;
}

const { failures, check } = checkList();
let reference = null; // the colormaps pixels are held to (reference.mjs)

async function main() {
  const playwright = browserTooling();
  if (!playwright) return skipStatus;
  const args = parseArguments(process.argv.slice(2));

  let scratch = null;
  if (args.fixture) {
    scratch = mkdtempSync(path.join(os.tmpdir(), 'imp-viewer-'));
    args.glb = path.join(scratch, 'torus.glb');
    writeFileSync(args.glb, torusGlb());
  }
  if (!args.glb) throw new Error('no .glb to open: pass --glb FILE (or --fixture)');
  if (!existsSync(args.glb)) throw new Error(`${args.glb} does not exist`);
  if (args.artifacts) mkdirSync(args.artifacts, { recursive: true });
  reference = loadReference(args.samples);
  console.log(`opening ${args.glb}; colours are checked against ${reference.name}`);

  const server = await startServer(viewerRoot, { '/sample.glb': path.resolve(args.glb) });
  const browser = await launchChromium(playwright);
  try {
    const { page, outside, errors: pageErrors } = await guardedPage(browser, server.origin, viewport);

    await checkViewer(page, server.origin, args);
    await checkOpening(page, server.origin, args.glb, pageErrors);

    check(outside.length === 0, `the page requested nothing outside ${server.origin}` +
      (outside.length ? `; it asked for ${outside.join(', ')}` : ''));
    check(pageErrors.length === 0, 'the page logged no errors' + (pageErrors.length ? `: ${pageErrors.join(' | ')}` : ''));
  } finally {
    await browser.close();
    await server.close();
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  }
  if (failures.length) {
    console.log(`\n${failures.length} check(s) failed`);
    return 1;
  }
  console.log('\nall viewer checks passed');
  return 0;
}

async function checkViewer(page, origin, args) {
  await page.goto(`${origin}/index.html?src=/sample.glb`);
  const opened = await waitForViewer(page);
  if (!check(opened.state === 'ready', `the viewer opens the file from ?src= (status: "${opened.status}")`)) return;
  await page.mouse.move(1, 1); // over the side panel, away from the view

  // 1. Lit, as a user first sees it.
  const lit = await readCanvas(page);
  await save(page, args, 'lit.png');
  const litObject = objectPixels(lit, background, 0, 1);
  check(litObject.length > 0.05 * lit.width * lit.height,
    `the canvas is not blank: ${litObject.length} of ${lit.width * lit.height} pixels show the object`);
  const legendShown = await page.isVisible('#legend');
  check(legendShown, 'the colour legend is shown');

  // 2. Flat colours: pixels are the colormap's colours exactly.
  const fileColormap = await page.inputValue('#colormap');
  await redraw(page, () => page.check('#unlit'));
  const flat = await readCanvas(page);
  await save(page, args, `flat-${fileColormap}.png`);
  const flatObject = objectPixels(flat, background, 2);
  check(flatObject.length > 0.03 * flat.width * flat.height, `flat mode still shows the object (${flatObject.length} interior pixels)`);
  checkOnRamp(flat, flatObject, fileColormap);
  await checkReadout(page, flat, flatObject, fileColormap);
  await checkUpright(page, flatObject, surfaceBounds(readFileSync(args.glb)));

  // 3. Another colormap: the same pixels change, to the new map's colours.
  const otherColormap = fileColormap === 'viridis' ? 'jet' : 'viridis';
  await redraw(page, () => page.selectOption('#colormap', otherColormap));
  const switched = await readCanvas(page);
  await save(page, args, `flat-${otherColormap}.png`);
  const switchedObject = objectPixels(switched, background, 2);
  checkOnRamp(switched, switchedObject, otherColormap);
  const changed = flatObject.filter(({ x, y, rgb }) => {
    const now = switched.at(x, y);
    return Math.max(...rgb.map((c, i) => Math.abs(c - now[i]))) > 12;
  }).length;
  check(changed > 0.9 * flatObject.length,
    `switching ${fileColormap} -> ${otherColormap} changes the object's colours (${changed} of ${flatObject.length} pixels)`);
  const oldRamp = reference.ramp(fileColormap);
  const stillOld = switchedObject.filter(({ rgb }) => distanceToRamp(rgb, oldRamp) <= exactTolerance).length;
  check(stillOld < 0.5 * switchedObject.length,
    `the ${otherColormap} pixels are not ${fileColormap} colours (${stillOld} of ${switchedObject.length} would pass as both)`);
  const bytes = readFileSync(args.glb);
  const model = await parseGlb(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), args.glb);
  const expectedRange = automaticRange(model, otherColormap).map((v) => String(Number(v.toPrecision(6))));
  const shownRange = [await page.inputValue('#range-lo'), await page.inputValue('#range-hi')];
  check(shownRange.join() === expectedRange.join(),
    `${otherColormap} gets its automatic range ${expectedRange.join(' .. ')} (shown: ${shownRange.join(' .. ')})`);
  const legendTitle = await legendColourAt(page, 0.5);
  const expectedLegend = to8bit(reference.at(otherColormap, 0.5));
  check(maxDifference(legendTitle, expectedLegend) <= 3,
    `the legend shows ${otherColormap}: its middle is ${legendTitle} (expected ${expectedLegend})`);

  // 4. A fixed range below every value puts every vertex at the top of the map.
  await page.uncheck('#range-auto');
  await page.fill('#range-lo', '-2000000');
  await redraw(page, () => page.fill('#range-hi', '-1000000'));
  const capped = await readCanvas(page);
  const cappedObject = objectPixels(capped, background, 2);
  const top = to8bit(reference.at(otherColormap, 1));
  checkColours(capped, cappedObject, [top, to8bit(undefinedSrgb)],
    `${otherColormap}'s top colour ${top} for the range [-2e6, -1e6]`);
  await redraw(page, () => page.check('#range-auto'));
  const restored = await readCanvas(page);
  const same = switchedObject.filter(({ x, y, rgb }) => maxDifference(restored.at(x, y), rgb) <= 1).length;
  check(same === switchedObject.length, `"automatic range" restores the automatic range (${same} of ${switchedObject.length} pixels as before)`);
}

// The object's pixels should be colours of the map (or the grey of undefined curvature).
function checkOnRamp(image, pixels, colormap) {
  const colours = [...reference.ramp(colormap), to8bit(undefinedSrgb)];
  checkColours(image, pixels, colours, `${colormap} colours`);
}

function checkColours(image, pixels, colours, what) {
  const n = pixels.length;
  const smooth = pixels.filter((p) => isSmooth(image, p));
  const distances = smooth.map(({ rgb }) => distanceToRamp(rgb, colours));
  const close = distances.filter((d) => d <= smoothTolerance).length;
  const exact = pixels.filter(({ rgb }) => distanceToRamp(rgb, colours) <= exactTolerance).length;
  check(n > 0 && smooth.length >= smoothMinimum * n && close >= smoothShare * smooth.length && exact >= exactShare * n,
    `object pixels are ${what}: ${close} of ${smooth.length} smooth pixels within ${smoothTolerance} ` +
    `(worst ${distances.reduce((a, b) => Math.max(a, b), 0)}); ${exact} of all ${n} within ${exactTolerance}`);
}

function isSmooth(image, { x, y, rgb }) {
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      if (maxDifference(image.at(x + dx, y + dy), rgb) > smoothStep) return false;
    }
  }
  return true;
}

// Hovering a pixel shows the curvature there; the colormap at that value should be the
// pixel's colour.
async function checkReadout(page, image, pixels, colormap) {
  const lo = Number(await page.inputValue('#range-lo'));
  const hi = Number(await page.inputValue('#range-hi'));
  // Pixels spread over the map: ordered by where their colour sits on the ramp.
  const colours = reference.ramp(colormap);
  const placed = pixels.map((p) => ({ ...p, t: nearestOnRamp(p.rgb, colours) })).sort((a, b) => a.t - b.t);
  const picks = [0.1, 0.3, 0.5, 0.7, 0.9].map((f) => placed[Math.floor(f * (placed.length - 1))]);
  let agree = 0;
  const report = [];
  for (const pixel of picks) {
    const { value } = await readoutAt(page, pixel);
    const expected = to8bit(reference.at(colormap, (value - lo) / (hi - lo)));
    const difference = maxDifference(pixel.rgb, expected);
    if (difference <= 12) agree += 1;
    report.push(`${value.toPrecision(4)}: ${pixel.rgb} vs ${expected}`);
  }
  check(agree === picks.length, `the readout's curvature gives the colour under the mouse (${report.join('; ')})`);
}

// What the readout says with the mouse over a canvas pixel: the curvature and the point.
async function readoutAt(page, { x, y }) {
  const view = await page.locator('#view').boundingBox();
  await page.mouse.move(view.x + x + 0.5, view.y + y + 0.5);
  const shown = await page.waitForFunction(() => {
    const { value, point } = document.getElementById('readout').dataset;
    return value !== undefined && point !== undefined && { value: Number(value), point: JSON.parse(point) };
  }, null, { timeout: 10000 }).then((handle) => handle.jsonValue());
  await page.evaluate(() => {
    const readout = document.getElementById('readout');
    delete readout.dataset.value;
    delete readout.dataset.point;
  });
  await page.mouse.move(1, 1);
  return shown;
}

// The box around the curvature surfaces' POSITION in the script's coordinates: imp
// writes those (or, compressed, integer steps that the part's node scales and moves
// back) and turns them upright in a root node.
function surfaceBounds(glb) {
  const json = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  json.meshes.forEach((mesh, index) => {
    const node = json.nodes.find((n) => n.mesh === index) ?? {};
    const scale = node.scale ?? [1, 1, 1];
    const offset = node.translation ?? [0, 0, 0];
    for (const { attributes } of mesh.primitives) {
      if (attributes._CURVATURE === undefined) continue;
      const accessor = json.accessors[attributes.POSITION];
      for (let axis = 0; axis < 3; axis++) {
        min[axis] = Math.min(min[axis], accessor.min[axis] * scale[axis] + offset[axis]);
        max[axis] = Math.max(max[axis], accessor.max[axis] * scale[axis] + offset[axis]);
      }
    }
  });
  return { min, max };
}

// Seen from above, the top of the object on screen is the top of the part (its largest
// z in the script) and the bottom on screen its bottom; a part lying on its side or
// upside down puts other points there. The readout gives them in script coordinates,
// so they lie in the file's box.
async function checkUpright(page, pixels, bounds) {
  const top = pixels.reduce((best, p) => (p.y < best.y ? p : best));
  const bottom = pixels.reduce((best, p) => (p.y > best.y ? p : best));
  const high = (await readoutAt(page, top)).point;
  const low = (await readoutAt(page, bottom)).point;
  const format = (point) => `(${point.map((c) => c.toFixed(3)).join(', ')})`;
  const slack = 1e-4 * Math.max(...bounds.max.map((hi, i) => hi - bounds.min[i]));
  const inBox = (point) => point.every((c, i) => c >= bounds.min[i] - slack && c <= bounds.max[i] + slack);
  const scriptCoordinates = check(inBox(high) && inBox(low),
    `the readout gives script coordinates: ${format(high)} and ${format(low)} lie in the file's box ` +
    `${format(bounds.min)} ... ${format(bounds.max)}`);
  const [zLo, zHi] = [bounds.min[2], bounds.max[2]];
  const height = (point) => (point[2] - zLo) / (zHi - zLo);
  check(scriptCoordinates && height(high) > 0.75 && height(low) < 0.25,
    `the part stands upright: the top of the picture is at z = ${high[2].toFixed(3)}, its bottom at ` +
    `z = ${low[2].toFixed(3)} (the part spans z ${zLo.toFixed(3)} ... ${zHi.toFixed(3)})`);
}

async function checkOpening(page, origin, glbPath, pageErrors) {
  await page.goto(`${origin}/index.html?src=/missing.glb`);
  const missing = await waitForViewer(page);
  check(missing.state === 'error' && /404/.test(missing.status), `a missing ?src= file is reported: "${missing.status}"`);
  pageErrors.splice(0); // that error was asked for (the fetch and its report)

  await page.goto(`${origin}/index.html`);
  const empty = await waitForViewer(page);
  check(empty.state === 'empty', `without ?src= the viewer waits for a file ("${empty.status}")`);
  await page.setInputFiles('#file', glbPath);
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state));
  const picked = await waitForViewer(page);
  check(picked.state === 'ready' && picked.status.includes(path.basename(glbPath)),
    `the file picker opens ${path.basename(glbPath)} ("${picked.status}")`);

  await page.evaluate(async () => {
    const bytes = await (await fetch('/sample.glb')).arrayBuffer();
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], 'dropped.glb', { type: 'model/gltf-binary' }));
    document.getElementById('stage').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => document.body.dataset.state === 'error' ||
    (document.body.dataset.state === 'ready' && document.getElementById('status').textContent.includes('dropped.glb')));
  const dropped = await waitForViewer(page);
  check(dropped.state === 'ready', `a dropped file opens ("${dropped.status}")`);
}

// Runs an action and waits until the page has drawn a new frame.
async function redraw(page, action) {
  const before = await page.evaluate(() => Number(document.body.dataset.frame));
  await action();
  await page.waitForFunction((n) => Number(document.body.dataset.frame) > n, before, { timeout: 60000 });
}

async function legendColourAt(page, t) {
  return page.evaluate((t) => {
    const legend = document.getElementById('legend');
    const ratio = legend.width / parseFloat(legend.style.width);
    // The bar's box in legend.js: left 12, width 18, top 46, height 196 (CSS pixels).
    const x = Math.round((12 + 9) * ratio);
    const y = Math.round((46 + (1 - t) * 196) * ratio);
    return Array.from(legend.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3));
  }, t);
}

async function save(page, args, name) {
  if (args.artifacts) await page.locator('#view').screenshot({ path: path.join(args.artifacts, name) });
}

const maxDifference = (a, b) => Math.max(...a.map((c, i) => Math.abs(c - b[i])));

main().then(
  (status) => process.exit(status),
  (err) => {
    console.error(`viewer test failed: ${err.stack || err}`);
    process.exit(1);
  },
);
