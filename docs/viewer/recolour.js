// Recolours surfaces from their per-vertex curvature, without touching the mesh: only
// the colour attribute is rewritten. Colormaps are sRGB; three.js renders with linear
// vertex colours and encodes to sRGB on output, so each colour is linearised here.

import * as THREE from 'three';
import { normalizedValue, sampleSrgb, srgbToLinear } from './colormaps.js';

// Where curvature is undefined (the gradient vanishes: a cone's apex, a crease), imp
// writes 0 into _CURVATURE and colours the vertex this grey (sRGB 0.4, as in
// export/surface_colors.hpp). The viewer keeps those vertices grey.
export const undefinedSrgb = [0.4, 0.4, 0.4];
const undefinedLinear = undefinedSrgb.map(srgbToLinear);

// The linear RGB colour of one curvature value; `defined` false gives the grey.
export function linearColour(value, colormap, [lo, hi], defined = true) {
  if (!defined || !Number.isFinite(value)) return undefinedLinear;
  return sampleSrgb(colormap, normalizedValue(value, lo, hi)).map(srgbToLinear);
}

// Which vertices the file marks undefined: curvature 0 and the undefined grey as colour,
// where the file's own colormap would not give that grey to 0. Null when there are none.
export function findUndefinedVertices(curvature, fileColours, colormap, range) {
  if (!fileColours || fileColours.count !== curvature.count) return null;
  const near = (a, b) => Math.abs(a[0] - b[0]) < 2e-3 && Math.abs(a[1] - b[1]) < 2e-3 && Math.abs(a[2] - b[2]) < 2e-3;
  if (near(linearColour(0, colormap, range), undefinedLinear)) return null;
  let mask = null;
  for (let i = 0; i < curvature.count; i++) {
    if (curvature.getX(i) !== 0) continue;
    const colour = [fileColours.getX(i), fileColours.getY(i), fileColours.getZ(i)];
    if (near(colour, undefinedLinear)) {
      mask ??= new Uint8Array(curvature.count);
      mask[i] = 1;
    }
  }
  return mask;
}

// Recolouring a big mesh live calls for speed: each map is tabulated once in linear RGB,
// finely enough that interpolating the table stays within 1e-6 of linearColour, well
// below what a float colour attribute holds. The step count is a multiple of 160 so that
// every corner of the maps (jet's eighths, hsv's fifths, the tables' 32nds) is a sample.
const tableSteps = 5120;
const tables = new Map();

function linearTable(colormap) {
  let table = tables.get(colormap);
  if (!table) {
    table = new Float64Array(3 * (tableSteps + 1));
    for (let k = 0; k <= tableSteps; k++) {
      table.set(sampleSrgb(colormap, k / tableSteps).map(srgbToLinear), 3 * k);
    }
    tables.set(colormap, table);
  }
  return table;
}

// linearColour through the table, into out[at..at+2].
export function tabulatedLinearColour(value, colormap, range, out, at = 0) {
  if (!Number.isFinite(value)) {
    out[at] = undefinedLinear[0];
    out[at + 1] = undefinedLinear[1];
    out[at + 2] = undefinedLinear[2];
    return out;
  }
  const table = linearTable(colormap);
  const x = normalizedValue(value, range[0], range[1]) * tableSteps;
  const k = Math.min(Math.floor(x), tableSteps - 1);
  const f = x - k;
  for (let c = 0; c < 3; c++) {
    const a = table[3 * k + c];
    out[at + c] = a + f * (table[3 * k + 3 + c] - a);
  }
  return out;
}

export function recolourSurface(surface, colormap, range) {
  const { mesh, curvature, undefinedMask } = surface;
  const geometry = mesh.geometry;
  const colour = ownColourAttribute(geometry, curvature.count);
  const out = colour.array;
  for (let i = 0; i < curvature.count; i++) {
    const value = undefinedMask?.[i] ? NaN : curvature.getX(i);
    tabulatedLinearColour(value, colormap, range, out, 3 * i);
  }
  colour.needsUpdate = true;
  for (const material of [mesh.material].flat()) {
    if (!material.vertexColors) {
      material.vertexColors = true;
      material.needsUpdate = true;
    }
  }
}

// A plain float RGB colour attribute this viewer may overwrite. The file's COLOR_0 may be
// RGBA, normalised integers or interleaved; it is replaced once by one of our own.
const ownAttributes = new WeakSet();

function ownColourAttribute(geometry, count) {
  const existing = geometry.getAttribute('color');
  if (ownAttributes.has(existing) && existing.count === count) return existing;
  const colour = new THREE.BufferAttribute(new Float32Array(3 * count), 3);
  ownAttributes.add(colour);
  geometry.setAttribute('color', colour);
  return colour;
}
