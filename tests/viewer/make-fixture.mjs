// Writes a small .glb shaped like the ones `imp mesh` exports: a torus (R = 1, r = 0.4,
// axis y) with POSITION, NORMAL, COLOR_0 (linear RGB), _CURVATURE (its exact mean
// curvature) and indices, and the colour legend in asset.extras. It lets the viewer's
// test run where no imp executable is at hand; the CMake test uses a real export.
//
//   node tests/viewer/make-fixture.mjs OUT.glb

import { writeFileSync } from 'node:fs';
import { normalizedValue, sampleSrgb, srgbToLinear } from '../../docs/viewer/colormaps.js';

const R = 1;
const r = 0.4;
const around = 128; // segments around the axis
const tube = 64;    // segments around the tube
const colormap = 'jet';

// Mean curvature of the torus at tube angle v (outward normal; see the reference table).
const meanCurvature = (v) => (1 / r + Math.cos(v) / (R + r * Math.cos(v))) / 2;

export function torusGlb() {
  const count = around * tube;
  const positions = new Float32Array(3 * count);
  const normals = new Float32Array(3 * count);
  const colours = new Float32Array(3 * count);
  const curvature = new Float32Array(count);
  const range = [meanCurvature(Math.PI), meanCurvature(0)];

  for (let i = 0; i < around; i++) {
    const u = (2 * Math.PI * i) / around;
    for (let j = 0; j < tube; j++) {
      const v = (2 * Math.PI * j) / tube;
      const k = i * tube + j;
      const ring = R + r * Math.cos(v);
      positions.set([ring * Math.cos(u), ring * Math.sin(u), r * Math.sin(v)], 3 * k);
      normals.set([Math.cos(v) * Math.cos(u), Math.cos(v) * Math.sin(u), Math.sin(v)], 3 * k);
      curvature[k] = meanCurvature(v);
      const srgb = sampleSrgb(colormap, normalizedValue(curvature[k], ...range));
      colours.set(srgb.map(srgbToLinear), 3 * k);
    }
  }

  const indices = new Uint32Array(6 * count);
  let n = 0;
  for (let i = 0; i < around; i++) {
    for (let j = 0; j < tube; j++) {
      const a = i * tube + j;
      const b = ((i + 1) % around) * tube + j;
      const c = ((i + 1) % around) * tube + ((j + 1) % tube);
      const d = i * tube + ((j + 1) % tube);
      indices.set([a, b, c, a, c, d], n);
      n += 6;
    }
  }

  return assemble({ positions, normals, colours, curvature, indices, extras: { curvature: 'mean', colormap, range, undefined_vertices: 0 } });
}

function assemble({ positions, normals, colours, curvature, indices, extras }) {
  const parts = [positions, normals, colours, curvature, indices];
  const offsets = [];
  let length = 0;
  for (const part of parts) {
    offsets.push(length);
    length += part.byteLength; // every part is a multiple of 4 bytes
  }
  const bin = new Uint8Array(length);
  parts.forEach((part, i) => bin.set(new Uint8Array(part.buffer), offsets[i]));

  const count = curvature.length;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < count; i++) {
    for (let axis = 0; axis < 3; axis++) {
      lo[axis] = Math.min(lo[axis], positions[3 * i + axis]);
      hi[axis] = Math.max(hi[axis], positions[3 * i + axis]);
    }
  }

  const view = (i, target) => ({ buffer: 0, byteOffset: offsets[i], byteLength: parts[i].byteLength, target });
  const json = {
    asset: { version: '2.0', generator: 'imp (viewer test fixture)', extras },
    scene: 0,
    scenes: [{ name: 'torus', nodes: [0] }],
    nodes: [{ name: 'surface', mesh: 0 }],
    meshes: [{
      name: 'surface',
      primitives: [{
        mode: 4,
        attributes: { POSITION: 0, NORMAL: 1, COLOR_0: 2, _CURVATURE: 3 },
        indices: 4,
        material: 0,
      }],
    }],
    materials: [{ name: 'curvature', pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 0.8 } }],
    buffers: [{ byteLength: length }],
    bufferViews: [view(0, 34962), view(1, 34962), view(2, 34962), view(3, 34962), view(4, 34963)],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: 'VEC3', min: lo, max: hi },
      { bufferView: 1, componentType: 5126, count, type: 'VEC3' },
      { bufferView: 2, componentType: 5126, count, type: 'VEC3' },
      { bufferView: 3, componentType: 5126, count, type: 'SCALAR' },
      { bufferView: 4, componentType: 5125, count: indices.length, type: 'SCALAR' },
    ],
  };

  let text = JSON.stringify(json);
  while (text.length % 4 !== 0) text += ' ';
  const jsonBytes = new TextEncoder().encode(text);
  const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true); // "glTF"
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, jsonBytes.length, true);
  dv.setUint32(16, 0x4e4f534a, true); // "JSON"
  out.set(jsonBytes, 20);
  const binAt = 20 + jsonBytes.length;
  dv.setUint32(binAt, bin.length, true);
  dv.setUint32(binAt + 4, 0x004e4942, true); // "BIN\0"
  out.set(bin, binAt + 8);
  return out;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const target = process.argv[2];
  if (!target) {
    console.error('usage: node make-fixture.mjs OUT.glb');
    process.exit(2);
  }
  writeFileSync(target, torusGlb());
}
