// Unit tests of the viewer's modules, in Node (node --test): colormaps, the automatic
// range, page options, legend labels, reading a .glb, recolouring and interpolating
// curvature, and the settings the parameter panel posts.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import * as THREE from 'three';
import { colormapNames, isColormap, isDiverging, normalizedValue, ramp, sampleSrgb, srgbToLinear } from '../../docs/viewer/colormaps.js';
import { creaseFlags } from '../../docs/viewer/creases.js';
import { formatValue } from '../../docs/viewer/legend.js';
import { describeStage, meshUrl } from '../../docs/viewer/live.js';
import { curvatureAttribute, featureAttribute, parseGlb } from '../../docs/viewer/loader.js';
import { readOptions } from '../../docs/viewer/options.js';
import { impText, layoutKey, settingFromInput } from '../../docs/viewer/parameters.js';
import { curvatureUnderPointer, interpolateOnTriangle, nearestCornerFeature } from '../../docs/viewer/pick.js';
import { autoRange, automaticRange, definedCurvature } from '../../docs/viewer/range.js';
import { findUndefinedVertices, linearColour, recolourSurface, tabulatedLinearColour, undefinedSrgb } from '../../docs/viewer/recolour.js';
import { torusGlb } from './make-fixture.mjs';

const to8bit = (c) => c.map((v) => Math.round(255 * v));
const close = (actual, expected, tolerance, what) => {
  actual.forEach((v, i) => assert.ok(Math.abs(v - expected[i]) <= tolerance, `${what}: ${actual} vs ${expected}`));
};

test('jet runs dark blue, blue, cyan, yellow, red, dark red', () => {
  close(sampleSrgb('jet', 0), [0, 0, 0.5], 1e-12, 'jet(0)');
  close(sampleSrgb('jet', 0.125), [0, 0, 1], 1e-12, 'jet(1/8)');
  close(sampleSrgb('jet', 0.375), [0, 1, 1], 1e-12, 'jet(3/8)');
  close(sampleSrgb('jet', 0.5), [0.5, 1, 0.5], 1e-12, 'jet(1/2)');
  close(sampleSrgb('jet', 0.625), [1, 1, 0], 1e-12, 'jet(5/8)');
  close(sampleSrgb('jet', 0.875), [1, 0, 0], 1e-12, 'jet(7/8)');
  close(sampleSrgb('jet', 1), [0.5, 0, 0], 1e-12, 'jet(1)');
});

test('hsv sweeps the hue from red to magenta, not back to red', () => {
  close(sampleSrgb('hsv', 0), [1, 0, 0], 1e-12, 'hsv(0)');
  close(sampleSrgb('hsv', 0.2), [1, 1, 0], 1e-12, 'hsv(0.2) yellow');
  close(sampleSrgb('hsv', 0.4), [0, 1, 0], 1e-12, 'hsv(0.4) green');
  close(sampleSrgb('hsv', 0.6), [0, 1, 1], 1e-12, 'hsv(0.6) cyan');
  close(sampleSrgb('hsv', 0.8), [0, 0, 1], 1e-12, 'hsv(0.8) blue');
  close(sampleSrgb('hsv', 1), [1, 0, 1], 1e-12, 'hsv(1) magenta');
  close(sampleSrgb('hsv', 0.1), [1, 0.5, 0], 1e-12, 'hsv(0.1) orange');
});

test('viridis has its published ends and middle', () => {
  assert.deepEqual(to8bit(sampleSrgb('viridis', 0)), [68, 1, 84]);   // #440154
  assert.deepEqual(to8bit(sampleSrgb('viridis', 128 / 255)), [33, 145, 140]); // #21918c, entry 128 of 256
  assert.deepEqual(to8bit(sampleSrgb('viridis', 1)), [253, 231, 37]); // #fde725
});

test('coolwarm goes from blue through grey to red', () => {
  assert.deepEqual(to8bit(sampleSrgb('coolwarm', 0)), [59, 76, 192]);
  assert.deepEqual(to8bit(sampleSrgb('coolwarm', 0.5)), [221, 221, 221]);
  assert.deepEqual(to8bit(sampleSrgb('coolwarm', 1)), [180, 4, 38]);
  // Between samples the table is interpolated: halfway from sample 0 to sample 1.
  close(sampleSrgb('coolwarm', 1 / 64), [63.5 / 255, 83 / 255, 198 / 255], 1e-12, 'coolwarm(1/64)');
});

test('gray is linear in sRGB', () => {
  close(sampleSrgb('gray', 0.25), [0.25, 0.25, 0.25], 1e-15, 'gray(1/4)');
});

test('positions outside [0, 1] clamp, NaN reads as 0, unknown maps are refused', () => {
  for (const name of colormapNames) {
    assert.deepEqual(sampleSrgb(name, -3), sampleSrgb(name, 0));
    assert.deepEqual(sampleSrgb(name, 7), sampleSrgb(name, 1));
    assert.deepEqual(sampleSrgb(name, NaN), sampleSrgb(name, 0));
  }
  assert.equal(isColormap('magma'), false);
  assert.throws(() => sampleSrgb('magma', 0.5), /unknown colormap "magma"/);
});

test('values map into the range linearly and clamp', () => {
  assert.equal(normalizedValue(1.5, 1, 3), 0.25);
  assert.equal(normalizedValue(-10, 1, 3), 0);
  assert.equal(normalizedValue(10, 1, 3), 1);
  assert.equal(ramp('gray', 5).length, 5);
  assert.deepEqual(ramp('gray', 3)[1], [0.5, 0.5, 0.5]);
});

test('sRGB decodes to linear light', () => {
  assert.equal(srgbToLinear(0), 0);
  assert.equal(srgbToLinear(1), 1);
  assert.ok(Math.abs(srgbToLinear(0.5) - 0.21404114048223255) < 1e-12);
  assert.ok(Math.abs(srgbToLinear(0.04) - 0.04 / 12.92) < 1e-15);
});

// The automatic range: the same data and the same numbers as the exporter's test
// (tests/color/color_range_test.cpp).
const near = (actual, expected, tolerance, what) => assert.ok(Math.abs(actual - expected) <= tolerance, `${what}: ${actual} vs ${expected}`);
const sequentialMaps = colormapNames.filter((name) => !isDiverging(name));
const position = ([lo, hi], v) => normalizedValue(v, lo, hi);

test('only coolwarm is diverging', () => {
  assert.deepEqual(colormapNames.filter(isDiverging), ['coolwarm']);
});

test('auto range: the 2nd and 98th percentiles clip outliers; coolwarm takes the 98th of |v|', () => {
  const v = [];
  for (let i = 0; i <= 1000; i++) v.push(1 + i / 1000);
  for (let i = 0; i < 5; i++) v.push(1e6, -1e6);
  const [lo, hi] = autoRange(v, 'viridis');
  near(lo, 1 + 15.2 / 1000, 1e-12, 'lo');
  near(hi, 1 + 984.8 / 1000, 1e-12, 'hi');
  const diverging = autoRange(v, 'coolwarm');
  near(diverging[1], 1 + 989.8 / 1000, 1e-12, 'm');
  assert.equal(diverging[0], -diverging[1]);
});

test('auto range: undefined values are left out', () => {
  const v = [];
  for (let i = 0; i <= 100; i++) v.push(i);
  v.push(NaN, Infinity);
  const [lo, hi] = autoRange(v, 'jet');
  near(lo, 2, 1e-12, 'lo');
  near(hi, 98, 1e-12, 'hi');
  assert.deepEqual(autoRange(v, 'coolwarm'), [-98, 98]);
});

test('auto range: coolwarm is symmetric about zero, sequential maps keep the clipped range', () => {
  const v = [];
  for (let i = 0; i <= 100; i++) v.push(-1 + (4 * i) / 100); // -1 .. 3
  const diverging = autoRange(v, 'coolwarm');
  near(diverging[1], 2.92, 1e-12, 'm');
  assert.equal(diverging[0], -diverging[1]);
  for (const map of sequentialMaps) {
    const [lo, hi] = autoRange(v, map);
    near(lo, -0.92, 1e-12, `${map} lo`);
    near(hi, 2.92, 1e-12, `${map} hi`);
  }
});

test('auto range: coolwarm centres one-signed data on zero too (a saddle is blue)', () => {
  const v = [];
  for (let i = 0; i <= 100; i++) v.push(-3 + (2 * i) / 100); // -3 .. -1
  const diverging = autoRange(v, 'coolwarm');
  near(diverging[0], -2.96, 1e-12, 'lo');
  assert.equal(diverging[1], -diverging[0]);
  for (const x of v) assert.ok(position(diverging, x) < 0.5, `${x} is on the blue side`);
  const [lo, hi] = autoRange(v, 'viridis');
  near(lo, -2.96, 1e-12, 'viridis lo');
  near(hi, -1.04, 1e-12, 'viridis hi');
});

test('auto range: the magnitudes\' percentile sees bumps of both signs', () => {
  const v = new Array(1000).fill(0);
  for (let i = 0; i < 15; i++) {
    v[10 * i] = 5;
    v[10 * i + 1] = -5;
  }
  assert.deepEqual(autoRange(v, 'coolwarm'), [-1, 1]); // one value, 0
  for (let i = 0; i < 7; i++) v[600 + i] = -1e-3; // these move the 2nd percentile off 0
  assert.deepEqual(autoRange(v, 'coolwarm'), [-5, 5]);
});

test('auto range: values that agree to 1e-5 relative are one value', () => {
  // A unit sphere's H as the library computes it: 1 up to float noise of a few 1e-7.
  const sphere = [];
  for (let i = 0; i <= 1000; i++) sphere.push(1 + 2.4e-7 * (((i * 37) % 1001) / 1000 - 0.3));
  const warm = autoRange(sphere, 'coolwarm');
  near(warm[1], 1 + 2.4e-7 * 0.68, 1e-15, 'the 98th percentile');
  assert.equal(warm[0], -warm[1]);
  const jet = autoRange(sphere, 'jet');
  assert.deepEqual(jet, [0, warm[1]]);
  for (const x of sphere) {
    assert.ok(position(warm, x) > 1 - 1e-6, 'coolwarm\'s red');
    assert.ok(position(jet, x) > 1 - 1e-6, 'jet\'s dark red');
  }
  const concave = sphere.map((x) => -0.25 * x);
  const cool = autoRange(concave, 'coolwarm');
  near(cool[0], -0.25 * warm[1], 1e-15, 'concave');
  assert.equal(cool[1], -cool[0]);
  const gray = autoRange(concave, 'gray');
  assert.deepEqual(gray, [cool[0], 0]);
  for (const x of concave) assert.ok(position(gray, x) < 1e-6, 'gray\'s black');
  assert.deepEqual(autoRange(new Array(50).fill(0.5), 'coolwarm'), [-0.5, 0.5]);
  assert.deepEqual(autoRange(new Array(50).fill(0.5), 'viridis'), [0, 0.5]);
  for (const map of ['coolwarm', 'jet']) {
    assert.deepEqual(autoRange(new Array(50).fill(0), map), [-1, 1]);
    assert.deepEqual(autoRange([NaN, NaN, NaN], map), [-1, 1]);
    assert.deepEqual(autoRange([], map), [-1, 1]);
  }
});

test('auto range: values that differ by more than the tolerance span the map', () => {
  const v = [];
  for (let i = 0; i <= 100; i++) v.push(1 + (3e-5 * i) / 100);
  const [lo, hi] = autoRange(v, 'jet');
  near(lo, 1 + 0.06e-5, 1e-15, 'lo');
  near(hi, 1 + 2.94e-5, 1e-15, 'hi');
});

test('the viewer\'s automatic range: the file\'s for maps of its kind, the rule over the curvature for the other', () => {
  const geometry = triangle([0.5, 2, 1]);
  const surface = { mesh: null, curvature: geometry.getAttribute(curvatureAttribute), undefinedMask: new Uint8Array([0, 1, 0]) };
  const model = { surfaces: [surface], extras: { colormap: 'coolwarm', range: [-3, 3], rangeFromFile: true } };
  assert.deepEqual(automaticRange(model, 'coolwarm'), [-3, 3]);
  // The defined values are 0.5 and 1 (the 2 is undefined): on jet, [0.51, 0.99].
  const [lo, hi] = automaticRange(model, 'jet');
  near(lo, 0.51, 1e-12, 'jet lo');
  near(hi, 0.99, 1e-12, 'jet hi');
  const sequentialFile = { surfaces: [surface], extras: { colormap: 'viridis', range: [0, 4], rangeFromFile: true } };
  assert.deepEqual(automaticRange(sequentialFile, 'gray'), [0, 4]);
  assert.deepEqual(automaticRange(sequentialFile, 'coolwarm'), [-0.99, 0.99]);
  const noRange = { surfaces: [surface], extras: { colormap: 'coolwarm', range: [-1, 1], rangeFromFile: false } };
  assert.deepEqual(automaticRange(noRange, 'coolwarm'), [-0.99, 0.99]);
});

test('page options: src, colormap, range and unlit, with bad values reported', () => {
  const good = readOptions('?src=models/a.glb&colormap=viridis&range=-1,2.5&unlit=1');
  assert.deepEqual(good, { src: 'models/a.glb', colormap: 'viridis', range: [-1, 2.5], unlit: true, up: null, live: false, problems: [] });
  assert.equal(readOptions('?live').live, true);
  assert.equal(readOptions('?up=z').up, 'z');
  assert.match(readOptions('?up=x').problems[0], /up must be y or z/);
  const bad = readOptions('?colormap=rainbow&range=3,1&unlit=maybe');
  assert.equal(bad.colormap, null);
  assert.equal(bad.range, null);
  assert.equal(bad.problems.length, 3);
  assert.match(bad.problems[0], /unknown colormap "rainbow"/);
  assert.match(bad.problems[1], /lo < hi/);
  assert.match(readOptions('?range=1').problems[0], /"1"/);
  assert.deepEqual(readOptions('').problems, []);
});

test('live mode: the stage line says which mesh is on show and what imp is doing', () => {
  assert.equal(describeStage({ mesh: 0, stage: '', resolution: 0, busy: 'meshing (coarse)', error: '' }),
    'Live: no mesh yet\nmeshing (coarse)\u2026');
  assert.equal(describeStage({ mesh: 3, stage: 'coarse', resolution: 32, busy: 'meshing (full)', error: '' }),
    'Live: coarse mesh, resolution 32 (version 3)\nmeshing (full)\u2026');
  assert.equal(describeStage({ mesh: 4, stage: 'full', resolution: 0, busy: '', error: '' }), 'Live: full mesh (version 4)');
  assert.equal(meshUrl(4), '/mesh.glb?v=4');
});

test('legend labels are short', () => {
  assert.equal(formatValue(0), '0');
  assert.equal(formatValue(1.23456), '1.23');
  assert.equal(formatValue(-0.0421875), '-0.0422');
  assert.equal(formatValue(123456), '1.23e+5');
  assert.equal(formatValue(0.0000123), '1.23e-5');
});

test('a .glb is read: one curvature surface, the legend from extras, the data extent', async () => {
  const model = await parseGlb(torusGlb().buffer, 'torus.glb');
  assert.equal(model.surfaces.length, 1);
  assert.equal(model.extras.kind, 'mean');
  assert.equal(model.extras.kindLabel, 'mean curvature');
  assert.equal(model.extras.colormap, 'jet');
  // Torus R = 1, r = 0.4: H runs from (1/r - 1/(R - r))/2 to (1/r + 1/(R + r))/2.
  close(model.extras.range, [(2.5 - 1 / 0.6) / 2, (2.5 + 1 / 1.4) / 2], 1e-12, 'range');
  close(model.extent, model.extras.range, 1e-6, 'extent');
  assert.equal(model.surfaces[0].curvature.count, 128 * 64);
  assert.equal(model.surfaces[0].undefinedMask, null);
  assert.deepEqual(model.extras.notes, []);
});

test('an imp file stands upright in y-up three.js, and a pick reads the script\'s coordinates', async () => {
  const model = await parseGlb(torusGlb().buffer, 'torus.glb');
  model.root.updateMatrixWorld(true);
  // The torus lies flat in the script (axis z, tube radius 0.4): in the view it is flat
  // in x and z, 0.8 tall along y.
  const box = new THREE.Box3().setFromObject(model.root);
  close(box.min.toArray(), [-1.4, -0.4, -1.4], 1e-6, 'world box min');
  close(box.max.toArray(), [1.4, 0.4, 1.4], 1e-6, 'world box max');
  // Looking straight down on the tube's top at x = 1: the view's (1, 0.4, 0) is the
  // script's (1, 0, 0.4), where H = (1/r + 0) / 2.
  const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
  camera.position.set(1, 5, 0);
  camera.up.set(0, 0, -1);
  camera.lookAt(1, 0, 0);
  camera.updateMatrixWorld(true);
  const hit = curvatureUnderPointer(new THREE.Vector2(0, 0), camera, model.surfaces, model.meshes);
  assert.ok(hit, 'the ray hits the torus');
  close(hit.point.toArray(), [1, 0.4, 0], 1e-6, 'world point');
  close(hit.local.toArray(), [1, 0, 0.4], 1e-6, 'script point');
  close([hit.value], [1.25], 1e-6, 'curvature');
});

test('bytes that are not glTF give an error naming the file', async () => {
  await assert.rejects(parseGlb(new TextEncoder().encode('solid cube').buffer, 'cube.stl'), /cube\.stl/);
});

// A one-triangle geometry with the given curvature and file colours (linear).
function triangle(curvature, colours) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
  geometry.setAttribute(curvatureAttribute, new THREE.Float32BufferAttribute(curvature, 1));
  if (colours) geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours.flat(), 3));
  return geometry;
}

test('vertices imp marks undefined (0 and grey) are found; a defined 0 is not', () => {
  const grey = undefinedSrgb.map(srgbToLinear);
  const range = [-1, 1];
  const red = linearColour(0, 'jet', range);
  const geometry = triangle([0, 0, 0.5], [grey, red, linearColour(0.5, 'jet', range)]);
  const mask = findUndefinedVertices(geometry.getAttribute(curvatureAttribute), geometry.getAttribute('color'), 'jet', range);
  assert.deepEqual([...mask], [1, 0, 0]);
  // Where the map itself gives 0 that grey, the two cannot be told apart: none is marked.
  const grayMap = triangle([0, 0, 0], [grey, grey, grey]);
  assert.equal(findUndefinedVertices(grayMap.getAttribute(curvatureAttribute), grayMap.getAttribute('color'), 'gray', [-2, 3]), null);
});

test('recolouring writes the linearised colormap colour of each vertex, and grey where undefined', () => {
  const geometry = triangle([-1, 0, 1]);
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial());
  const surface = { mesh, curvature: geometry.getAttribute(curvatureAttribute), undefinedMask: new Uint8Array([0, 1, 0]) };
  recolourSurface(surface, 'viridis', [-1, 1]);
  const colour = geometry.getAttribute('color');
  close([colour.getX(0), colour.getY(0), colour.getZ(0)], sampleSrgb('viridis', 0).map(srgbToLinear), 1e-7, 'vertex 0');
  close([colour.getX(1), colour.getY(1), colour.getZ(1)], undefinedSrgb.map(srgbToLinear), 1e-7, 'vertex 1');
  close([colour.getX(2), colour.getY(2), colour.getZ(2)], sampleSrgb('viridis', 1).map(srgbToLinear), 1e-7, 'vertex 2');
  assert.equal(mesh.material.vertexColors, true);
  // A second pass reuses the attribute.
  recolourSurface(surface, 'gray', [-1, 1]);
  assert.equal(geometry.getAttribute('color'), colour);
  close([colour.getX(2), colour.getY(2), colour.getZ(2)], [1, 1, 1], 1e-7, 'vertex 2, gray');
});

test('curvature is interpolated barycentrically on the hit triangle', () => {
  const geometry = triangle([1, 2, 4]);
  const face = { a: 0, b: 1, c: 2 };
  const attribute = geometry.getAttribute(curvatureAttribute);
  assert.equal(interpolateOnTriangle(geometry, attribute, face, new THREE.Vector3(0, 0, 0)), 1);
  assert.ok(Math.abs(interpolateOnTriangle(geometry, attribute, face, new THREE.Vector3(0.5, 0.5, 0)) - 3) < 1e-12);
  assert.ok(Math.abs(interpolateOnTriangle(geometry, attribute, face, new THREE.Vector3(1 / 3, 1 / 3, 0)) - 7 / 3) < 1e-12);
  // Undefined corners take no part; all undefined reads as NaN.
  const mask = new Uint8Array([0, 0, 1]);
  assert.ok(Math.abs(interpolateOnTriangle(geometry, attribute, face, new THREE.Vector3(0.25, 0.25, 0), mask) - 4 / 3) < 1e-12);
  assert.ok(Number.isNaN(interpolateOnTriangle(geometry, attribute, face, new THREE.Vector3(0.25, 0.25, 0), new Uint8Array([1, 1, 1]))));
});

test('the tabulated colours recolouring uses stay within 1e-6 of the exact ones', () => {
  for (const name of colormapNames) {
    let worst = 0;
    for (let i = 0; i <= 20000; i++) {
      const v = -0.1 + (1.2 * i) / 20000; // past both ends of the range [0, 1] too
      const exact = linearColour(v, name, [0, 1]);
      const fast = tabulatedLinearColour(v, name, [0, 1], [0, 0, 0]);
      worst = Math.max(worst, ...exact.map((c, k) => Math.abs(c - fast[k])));
    }
    assert.ok(worst < 1e-6, `${name}: ${worst}`);
  }
  assert.deepEqual(tabulatedLinearColour(NaN, 'jet', [0, 1], [0, 0, 0]), undefinedSrgb.map(srgbToLinear));
});

test('gradient lines and a slice plane are shown but keep their own colours', async () => {
  const model = await parseGlb(torusGlb({ lines: true, slice: true }).buffer, 'with-extras.glb');
  assert.equal(model.surfaces.length, 1);
  const byName = {};
  model.root.traverse((object) => { if (object.geometry) byName[object.name] = object; });
  assert.ok(byName.gradients?.isLineSegments, 'the LINES primitive becomes line segments');
  assert.ok(byName.slice?.isMesh, 'the slice is a mesh');
  const before = {
    gradients: [...byName.gradients.geometry.getAttribute('color').array],
    slice: [...byName.slice.geometry.getAttribute('color').array],
  };
  recolourSurface(model.surfaces[0], 'viridis', [0, 1]);
  assert.deepEqual([...byName.gradients.geometry.getAttribute('color').array], before.gradients);
  assert.deepEqual([...byName.slice.geometry.getAttribute('color').array], before.slice);
  close(before.slice.slice(0, 3), [0.1, 0.2, 0.9], 1e-7, 'slice corner colour');
});

test('the test server serves its folder and the extra files, and nothing else', async () => {
  const { mkdtempSync, writeFileSync, rmSync } = await import('node:fs');
  const os = await import('node:os');
  const path = await import('node:path');
  const { startServer } = await import('./harness.mjs');
  const folder = mkdtempSync(path.join(os.tmpdir(), 'imp-server-'));
  const outside = mkdtempSync(path.join(os.tmpdir(), 'imp-outside-'));
  writeFileSync(path.join(folder, 'index.html'), '<p>hi</p>');
  writeFileSync(path.join(outside, 'secret.txt'), 'secret');
  writeFileSync(path.join(outside, 'model.glb'), 'glb');
  const server = await startServer(folder, { '/sample.glb': path.join(outside, 'model.glb') });
  try {
    const get = (p, init) => fetch(server.origin + p, init);
    const index = await get('/');
    assert.equal(index.status, 200);
    assert.match(index.headers.get('content-type'), /text\/html/);
    assert.equal(await index.text(), '<p>hi</p>');
    const sample = await get('/sample.glb');
    assert.equal(sample.headers.get('content-type'), 'model/gltf-binary');
    assert.equal(await sample.text(), 'glb');
    const escape = `/..%2f${path.basename(outside)}%2fsecret.txt`;
    assert.notEqual((await get(escape)).status, 200);
    assert.equal((await get('/missing.js')).status, 404);
    assert.equal((await get('/', { method: 'POST' })).status, 405);
  } finally {
    await server.close();
    rmSync(folder, { recursive: true, force: true });
    rmSync(outside, { recursive: true, force: true });
  }
});

test('the parameter panel posts settings as imp source', () => {
  assert.equal(impText(2.5), '2.5');
  assert.equal(impText(true), 'true');
  assert.equal(impText('say "hi" \\ bye'), '"say \\"hi\\" \\\\ bye"');
  assert.equal(impText([1, [2, 'a']]), '[1, [2, "a"]]');
  const number = { name: 'r', type: 'number', value: 2, text: '2' };
  assert.equal(settingFromInput(number, { value: ' 3.25 ' }), '3.25');
  // A string parameter's text is quoted, so that a builtin's name stays text.
  assert.equal(settingFromInput({ name: 's', type: 'string' }, { value: 'sphere' }), '"sphere"');
  assert.equal(settingFromInput({ name: 'b', type: 'bool' }, { checked: false }), 'false');
  const choice = { name: 'c', type: 'string', choices: ['round', 'square'] };
  assert.equal(settingFromInput(choice, { value: '1' }), '"square"');
  assert.equal(settingFromInput({ name: 'v', type: 'vector', text: '[1, 2]' }, { value: '[3, 4]' }), '[3, 4]');
  // New values keep the inputs; another range builds them anew.
  const key = layoutKey([{ ...number, min: 0, max: 5 }]);
  assert.equal(layoutKey([{ ...number, value: 4, text: '4', min: 0, max: 5 }]), key);
  assert.notEqual(layoutKey([{ ...number, min: 0, max: 6 }]), key);
});

test('vertices imp marks on creases: the readout names the nearest corner\'s, the range leaves them out', () => {
  const geometry = triangle([0, 5, -2]);
  geometry.setAttribute(featureAttribute, new THREE.Float32BufferAttribute([0, 1, 2], 1));
  const features = geometry.getAttribute(featureAttribute);
  const face = { a: 0, b: 1, c: 2 };
  assert.equal(nearestCornerFeature(geometry, features, face, new THREE.Vector3(0.1, 0.1, 0)), null);
  assert.equal(nearestCornerFeature(geometry, features, face, new THREE.Vector3(0.8, 0.1, 0)), 'edge');
  assert.equal(nearestCornerFeature(geometry, features, face, new THREE.Vector3(0.1, 0.7, 0)), 'corner');
  assert.equal(nearestCornerFeature(geometry, null, face, new THREE.Vector3(0.8, 0.1, 0)), null);
  const surface = { mesh: null, curvature: geometry.getAttribute(curvatureAttribute), undefinedMask: null, features };
  assert.deepEqual([...definedCurvature([surface])], [0]);
  assert.deepEqual([...definedCurvature([{ ...surface, features: null }])], [0, 5, -2]);
});

test('crease flags: a fold of 90 degrees marks its edge, a flat or gently bent pair nothing', () => {
  // Two triangles on the edge from (0,0,0) to (1,0,0); the second's far corner lifted.
  const flagsFor = (lift, features = null) => {
    const positions = new THREE.BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -Math.cos(lift), Math.sin(lift)]), 3);
    const index = new THREE.BufferAttribute(new Uint16Array([0, 1, 2, 1, 0, 3]), 1);
    return Array.from(creaseFlags(positions, index, features));
  };
  assert.deepEqual(flagsFor(0), [0, 0, 0, 0]);
  assert.deepEqual(flagsFor((10 * Math.PI) / 180), [0, 0, 0, 0]);
  assert.deepEqual(flagsFor(Math.PI / 2), [1, 1, 0, 0]);
  // What imp marked stays marked.
  assert.deepEqual(flagsFor(0, new THREE.BufferAttribute(new Float32Array([0, 0, 2, 0]), 1)), [0, 0, 1, 0]);
});
