// Writes a small .glb shaped like the ones `imp mesh` exports: a torus (R = 1, r = 0.4,
// axis z) with POSITION, NORMAL, COLOR_0 (linear RGB), _CURVATURE (its exact mean
// curvature) and indices, the colour legend in asset.extras, and the parts under a root
// node that turns the script's z-up to glTF's y-up. It lets the viewer's test run where
// no imp executable is at hand; the CMake test uses a real export.
//
//   node tests/viewer/make-fixture.mjs OUT.glb [--lines] [--slice]

import { writeFileSync } from 'node:fs';
import { normalizedValue, sampleSrgb, srgbToLinear } from '../../docs/viewer/colormaps.js';

const R = 1;
const r = 0.4;
const around = 128; // segments around the axis
const tube = 64;    // segments around the tube
const colormap = 'jet';

// Mean curvature of the torus at tube angle v (outward normal; see the reference table).
const meanCurvature = (v) => (1 / r + Math.cos(v) / (R + r * Math.cos(v))) / 2;

// options.lines: add a LINES primitive of normal vectors (with COLOR_0), as imp's
// gradient display does; options.slice: add a square slice plane through z = 0 coloured
// by its own COLOR_0 and without _CURVATURE. The viewer must leave both as they are.
export function torusGlb(options = {}) {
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

  const parts = [{
    name: 'surface',
    mode: 4,
    attributes: { POSITION: positions, NORMAL: normals, COLOR_0: colours, _CURVATURE: curvature },
    indices,
  }];

  if (options.lines) {
    const every = 97; // a sparse set of vertices
    const m = Math.ceil(count / every);
    const ends = new Float32Array(6 * m);
    const lineColours = new Float32Array(6 * m).fill(0.8);
    for (let i = 0, k = 0; k < count; i++, k += every) {
      for (let axis = 0; axis < 3; axis++) {
        ends[6 * i + axis] = positions[3 * k + axis];
        ends[6 * i + 3 + axis] = positions[3 * k + axis] + 0.1 * normals[3 * k + axis];
      }
    }
    parts.push({ name: 'gradients', mode: 1, attributes: { POSITION: ends, COLOR_0: lineColours } });
  }

  if (options.slice) {
    const h = 1.6;
    parts.push({
      name: 'slice',
      mode: 4,
      attributes: {
        POSITION: new Float32Array([-h, -h, 0, h, -h, 0, h, h, 0, -h, h, 0]),
        NORMAL: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
        COLOR_0: new Float32Array([0.1, 0.2, 0.9, 0.9, 0.2, 0.1, 0.1, 0.9, 0.2, 0.5, 0.5, 0.5]),
      },
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
    });
  }

  return buildGlb(parts, { curvature: 'mean', colormap, range, undefined_vertices: 0 });
}

// A .glb with one named node and mesh per part, all sharing one material, under the
// root node imp writes: -90 degrees about x.
export function buildGlb(parts, extras) {
  const chunks = [];
  const bufferViews = [];
  const accessors = [];
  let length = 0;
  const addAccessor = (data, type, target, withBounds) => {
    bufferViews.push({ buffer: 0, byteOffset: length, byteLength: data.byteLength, target });
    chunks.push(data);
    length += data.byteLength; // every array here is of 4-byte elements
    const width = { SCALAR: 1, VEC3: 3 }[type];
    const accessor = {
      bufferView: bufferViews.length - 1,
      componentType: data instanceof Uint32Array ? 5125 : 5126,
      count: data.length / width,
      type,
    };
    if (withBounds) {
      accessor.min = [0, 1, 2].map((axis) => Math.min(...data.filter((_, i) => i % 3 === axis)));
      accessor.max = [0, 1, 2].map((axis) => Math.max(...data.filter((_, i) => i % 3 === axis)));
    }
    accessors.push(accessor);
    return accessors.length - 1;
  };

  const meshes = parts.map((part) => {
    const attributes = {};
    for (const [name, data] of Object.entries(part.attributes)) {
      attributes[name] = addAccessor(data, name === '_CURVATURE' ? 'SCALAR' : 'VEC3', 34962, name === 'POSITION');
    }
    const primitive = { mode: part.mode, attributes, material: 0 };
    if (part.indices) primitive.indices = addAccessor(part.indices, 'SCALAR', 34963, false);
    return { name: part.name, primitives: [primitive] };
  });

  const json = {
    asset: { version: '2.0', generator: 'imp (viewer test fixture)', extras },
    scene: 0,
    scenes: [{ name: 'torus', nodes: [parts.length] }],
    nodes: [
      ...parts.map((part, i) => ({ name: part.name, mesh: i })),
      { name: 'z-up', rotation: [-Math.SQRT1_2, 0, 0, Math.SQRT1_2], children: parts.map((_, i) => i) },
    ],
    meshes,
    materials: [{ name: 'curvature', pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 0.8 } }],
    buffers: [{ byteLength: length }],
    bufferViews,
    accessors,
  };

  const bin = new Uint8Array(length);
  let at = 0;
  for (const data of chunks) {
    bin.set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength), at);
    at += data.byteLength;
  }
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
    console.error('usage: node make-fixture.mjs OUT.glb [--lines] [--slice]');
    process.exit(2);
  }
  writeFileSync(target, torusGlb({ lines: process.argv.includes('--lines'), slice: process.argv.includes('--slice') }));
}
