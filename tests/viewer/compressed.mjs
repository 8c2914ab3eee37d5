// `imp mesh --compress` against the same mesh uncompressed, both read by the viewer's
// loader (three.js with meshoptimizer's decoder): every vertex of the compressed file is
// a vertex of the plain one, to within the quantization step, with the same curvature
// bit for bit and the same normal to within a byte's step; the triangles are the same
// triangles, wound the same way; the readout's point is the script's.
//
//   node tests/viewer/compressed.mjs PLAIN.glb COMPRESSED.glb

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { curvatureAttribute, parseGlb } from '../../docs/viewer/loader.js';
import { partPoint } from '../../docs/viewer/pick.js';

const [plainPath, compressedPath] = process.argv.slice(2);
const open = async (path) => parseGlb(new Uint8Array(readFileSync(path)).buffer, path);
const plain = await open(plainPath);
const compressed = await open(compressedPath);
assert.equal(plain.surfaces.length, 1);
assert.equal(compressed.surfaces.length, 1);
assert.equal(compressed.triangleCount, plain.triangleCount);
assert.deepEqual(compressed.extras.range, plain.extras.range);

const p = plain.surfaces[0].mesh;
const c = compressed.surfaces[0].mesh;
const positions = c.geometry.getAttribute('position');
assert.ok(positions.array instanceof Uint16Array, 'positions are 16-bit steps');
assert.ok(c.geometry.getAttribute('normal').array instanceof Int8Array, 'normals are bytes');
// The node's uniform scale is the quantization step.
const step = c.scale.x;
assert.ok(step > 0 && c.scale.y === step && c.scale.z === step, `one step on every axis, got ${c.scale.toArray()}`);

// The plain vertices by the step they quantize to.
const plainPositions = p.geometry.getAttribute('position');
const key = (x, y, z) => `${x},${y},${z}`;
const byStep = new Map();
for (let v = 0; v < plainPositions.count; v++) {
  const q = [0, 1, 2].map((axis) => Math.round((plainPositions.getComponent(v, axis) - c.position.getComponent(axis)) / step));
  const k = key(...q);
  if (!byStep.has(k)) byStep.set(k, []);
  byStep.get(k).push(v);
}

const pk = p.geometry.getAttribute(curvatureAttribute);
const ck = c.geometry.getAttribute(curvatureAttribute);
const pn = p.geometry.getAttribute('normal');
const cn = c.geometry.getAttribute('normal');
const plainOf = new Int32Array(positions.count).fill(-1);
let worst = 0;
for (let v = 0; v < positions.count; v++) {
  const candidates = byStep.get(key(positions.getX(v), positions.getY(v), positions.getZ(v))) ?? [];
  const match = candidates.find((u) => pk.getX(u) === ck.getX(v) &&
    Math.hypot(pn.getX(u) - cn.getX(v), pn.getY(u) - cn.getY(v), pn.getZ(u) - cn.getZ(v)) <= Math.sqrt(3) / 127);
  assert.ok(match !== undefined, `compressed vertex ${v} has no plain vertex with its step, curvature and normal`);
  plainOf[v] = match;
  const where = new THREE.Vector3(positions.getX(v), positions.getY(v), positions.getZ(v)).multiplyScalar(step).add(c.position);
  worst = Math.max(worst, where.distanceTo(new THREE.Vector3().fromBufferAttribute(plainPositions, match)));
}
assert.ok(worst <= step * Math.sqrt(3) / 2 * 1.0001, `dequantized positions within half a step (${worst} against ${step})`);

// The same triangles, wound the same way: each as its rotation that starts lowest.
const canonical = (a, b, c3) => {
  const t = [a, b, c3];
  const first = t.indexOf(Math.min(...t));
  return key(t[first], t[(first + 1) % 3], t[(first + 2) % 3]);
};
const triangles = (index, map) => {
  const out = [];
  for (let i = 0; i < index.count; i += 3) out.push(canonical(map(index.getX(i)), map(index.getX(i + 1)), map(index.getX(i + 2))));
  return out.sort();
};
assert.deepEqual(triangles(c.geometry.index, (v) => plainOf[v]), triangles(p.geometry.index, (v) => v));

// The readout reads the script's point: the part's frame, not the steps.
c.updateWorldMatrix(true, false);
p.updateWorldMatrix(true, false);
const v0 = 0;
const world = new THREE.Vector3(positions.getX(v0), positions.getY(v0), positions.getZ(v0)).applyMatrix4(c.matrixWorld);
const script = partPoint(c, world);
const plainPoint = new THREE.Vector3().fromBufferAttribute(plainPositions, plainOf[v0]);
assert.ok(script.distanceTo(plainPoint) <= step, `readout ${script.toArray()} near ${plainPoint.toArray()}`);
const plainWorld = plainPoint.clone().applyMatrix4(p.matrixWorld);
assert.ok(partPoint(p, plainWorld).distanceTo(plainPoint) < 1e-6, 'the plain file reads its own positions');
console.log(`compressed: ${positions.count} vertices and ${compressed.triangleCount} triangles match; step ${step}`);
