// Holds the viewer's colours to the exporter's, sample for sample:
//   node match-export.mjs --samples PROGRAM   the C++ colormaps and automatic ranges
//                                             (colormap_samples.cpp)
//   node match-export.mjs --glb FILE.glb      a file imp exported: every vertex's COLOR_0
//                                             is what the viewer's recolouring gives
//   --auto-range (before --glb)               the file's range is automatic: the viewer's
//                                             rule over its _CURVATURE gives it too
// Either or both; exits non-zero on the first kind of mismatch, naming it.

import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { sampleSrgb, srgbToLinear } from '../../docs/viewer/colormaps.js';
import { parseGlb } from '../../docs/viewer/loader.js';
import { autoRange, definedCurvature } from '../../docs/viewer/range.js';
import { recolourSurface } from '../../docs/viewer/recolour.js';

function compareWithProgram(program) {
  const lines = execFileSync(program, { encoding: 'utf8', maxBuffer: 64 << 20 }).trim().split('\n');
  let worst = 0;
  let worstAt = '';
  let count = 0;
  const dataSets = new Map();
  const rangeMismatches = [];
  let ranges = 0;
  for (const line of lines) {
    const fields = line.split(' ');
    let expected;
    let actual;
    if (fields[0] === 'values') {
      dataSets.set(fields[1], fields.slice(2).map(Number));
      continue;
    }
    if (fields[0] === 'range') {
      // The same rule on the same doubles: the very same numbers.
      const [, label, name, lo, hi] = fields;
      const viewer = autoRange(dataSets.get(label), name);
      if (viewer[0] !== Number(lo) || viewer[1] !== Number(hi)) rangeMismatches.push(`${line} (viewer: ${viewer.join(' ')})`);
      ranges += 1;
      continue;
    }
    if (fields[0] === 'map') {
      const [, name, t, ...rgb] = fields;
      expected = rgb.map(Number);
      actual = sampleSrgb(name, Number(t));
    } else if (fields[0] === 'linear') {
      expected = [Number(fields[2])];
      actual = [srgbToLinear(Number(fields[1]))];
    } else {
      throw new Error(`unexpected line from ${program}: "${line}"`);
    }
    count += 1;
    expected.forEach((e, i) => {
      const d = Math.abs(e - actual[i]);
      if (d > worst) {
        worst = d;
        worstAt = `${line} (viewer: ${actual.join(' ')})`;
      }
    });
  }
  console.log(`${count} samples compared with the exporter; largest difference ${worst}`);
  if (count < 5000 || worst > 1e-12) throw new Error(`the viewer's colours differ from the exporter's: ${worstAt}`);
  console.log(`${ranges} automatic ranges over ${dataSets.size} data sets compared with the exporter; ${rangeMismatches.length} differ`);
  if (ranges < 50 || rangeMismatches.length) {
    throw new Error(`the viewer's automatic ranges differ from the exporter's:\n${rangeMismatches.join('\n')}`);
  }
}

async function compareWithFile(file, autoRangeToo) {
  const bytes = readFileSync(file);
  const model = await parseGlb(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), file);
  if (model.surfaces.length === 0) throw new Error(`${file} has no surface with _CURVATURE`);
  const { colormap, range } = model.extras;
  let worst = 0;
  let worstAt = '';
  let vertices = 0;
  let undefinedCount = 0;
  for (const surface of model.surfaces) {
    const { mesh, curvature, undefinedMask } = surface;
    const fileColours = mesh.geometry.getAttribute('color');
    if (!fileColours) throw new Error(`${file}: a surface has _CURVATURE but no COLOR_0`);
    // Recolour as the viewer does with the file's own colormap and range.
    recolourSurface(surface, colormap, range);
    const colours = mesh.geometry.getAttribute('color');
    if (colours === fileColours) throw new Error('recolouring did not replace the file\'s colours');
    for (let i = 0; i < curvature.count; i++) {
      if (undefinedMask?.[i]) undefinedCount += 1;
      const written = [fileColours.getX(i), fileColours.getY(i), fileColours.getZ(i)];
      const recoloured = [colours.getX(i), colours.getY(i), colours.getZ(i)];
      const d = Math.max(...written.map((c, k) => Math.abs(c - recoloured[k])));
      if (d > worst) {
        worst = d;
        worstAt = `vertex ${i}, curvature ${curvature.getX(i)}: file ${written.join(', ')}, viewer ${recoloured.join(', ')}`;
      }
      vertices += 1;
    }
  }
  console.log(`${vertices} vertices of ${file} (${colormap}, range ${range.join(' .. ')}, ` +
    `${undefinedCount} undefined) recoloured; largest difference from COLOR_0 ${worst.toExponential(2)}`);
  const declared = model.extras.undefinedVertices;
  if (declared !== undefined && declared !== undefinedCount) {
    throw new Error(`${file} declares ${declared} undefined vertices; the viewer finds ${undefinedCount}`);
  }
  // _CURVATURE is stored as float while the exporter coloured from doubles: allow for that.
  if (worst > 2e-5) throw new Error(`recolouring ${file} does not reproduce its COLOR_0: ${worstAt}`);
  if (autoRangeToo) {
    // The same rule over the float values, less the vertices marked undefined.
    const rule = autoRange(definedCurvature(model.surfaces), colormap);
    const scale = Math.max(...range.map(Math.abs));
    const off = Math.max(...rule.map((v, k) => Math.abs(v - range[k]))) / scale;
    console.log(`the viewer's automatic range over ${file}'s curvature: ${rule.join(' .. ')}; relative difference ${off.toExponential(2)}`);
    if (!(off <= 1e-6)) throw new Error(`the viewer's automatic range ${rule.join(' .. ')} is not ${file}'s ${range.join(' .. ')}`);
  }
}

const args = process.argv.slice(2);
if (args.length === 0) {
  console.error('usage: node match-export.mjs [--samples PROGRAM] [--auto-range] [--glb FILE.glb]');
  process.exit(2);
}
try {
  let autoRangeToo = false;
  for (let i = 0; i < args.length; i++) {
    if (args[i] === '--samples') compareWithProgram(args[++i]);
    else if (args[i] === '--auto-range') autoRangeToo = true;
    else if (args[i] === '--glb') await compareWithFile(args[++i], autoRangeToo);
    else throw new Error(`unknown argument "${args[i]}"`);
  }
} catch (err) {
  console.error(err.message);
  process.exit(1);
}
