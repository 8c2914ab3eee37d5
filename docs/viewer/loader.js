// Reads an imp .glb into a three.js scene and finds what the viewer recolours: every
// triangle primitive that carries per-vertex _CURVATURE. Other primitives (gradient
// lines, slice planes) keep the colours they were written with.

import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { colormapNames, isColormap } from './colormaps.js';
import { findUndefinedVertices } from './recolour.js';
import { autoRange, definedCurvature } from './range.js';

// three.js lower-cases custom attribute names; glTF requires the leading underscore.
export const curvatureAttribute = '_curvature';
// Where imp marks vertices on creases or singular: 0 smooth, 1 edge, 2 corner, 3 singular.
export const featureAttribute = '_feature';

const curvatureKinds = {
  mean: 'mean curvature',
  gauss: 'Gaussian curvature',
  kmax: 'max principal curvature',
  kmin: 'min principal curvature',
  none: 'no curvature',
};

// Fetches a .glb from a URL; failures name the URL and the HTTP status.
export async function fetchGlb(url) {
  let response;
  try {
    response = await fetch(url);
  } catch (err) {
    throw new Error(`could not fetch ${url}: ${err.message}`);
  }
  if (!response.ok) throw new Error(`could not fetch ${url}: ${response.status} ${response.statusText}`);
  return response.arrayBuffer();
}

// Parses a glTF binary (or JSON glTF) held in memory.
export function parseGlb(buffer, name) {
  // `imp mesh --compress` writes EXT_meshopt_compression.
  const loader = new GLTFLoader().setMeshoptDecoder(MeshoptDecoder);
  const unreadable = (err) => new Error(`${name} is not a readable glTF file: ${err?.message ?? err}`);
  return new Promise((resolve, reject) => {
    const opened = (gltf) => {
      try {
        resolve(describe(gltf, name));
      } catch (err) {
        reject(err);
      }
    };
    // The loader reports some problems through the callback and throws others.
    try {
      loader.parse(buffer, '', opened, (err) => reject(unreadable(err)));
    } catch (err) {
      reject(unreadable(err));
    }
  });
}

function describe(gltf, name) {
  const root = gltf.scene ?? gltf.scenes?.[0];
  if (!root) throw new Error(`${name} has no scene to show`);

  const surfaces = [];
  const meshes = [];
  let triangleCount = 0;
  root.traverse((object) => {
    if (!object.isMesh || !object.geometry) return;
    meshes.push(object);
    const geometry = object.geometry;
    const index = geometry.index;
    triangleCount += (index ? index.count : geometry.attributes.position.count) / 3;
    const curvature = geometry.getAttribute(curvatureAttribute);
    const features = geometry.getAttribute(featureAttribute);
    if (curvature && curvature.itemSize === 1) {
      surfaces.push({ mesh: object, curvature, features: features?.itemSize === 1 && features.count === curvature.count ? features : null });
    }
  });
  if (triangleCount === 0 && surfaces.length === 0) {
    let anything = false;
    root.traverse((object) => { anything ||= object.isLine || object.isPoints; });
    if (!anything) throw new Error(`${name} contains no geometry`);
  }

  const extras = readExtras(gltf.asset?.extras, () => definedCurvature(surfaces));
  for (const surface of surfaces) {
    const fileColours = surface.mesh.geometry.getAttribute('color');
    surface.undefinedMask = findUndefinedVertices(surface.curvature, fileColours, extras.colormap, extras.range);
  }
  const extent = valueExtent(surfaces);
  return { name, root, surfaces, meshes, extras, extent, triangleCount };
}

// The smallest and largest defined curvature over all surfaces.
function valueExtent(surfaces) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const { curvature, undefinedMask } of surfaces) {
    for (let i = 0; i < curvature.count; i++) {
      if (undefinedMask?.[i]) continue;
      const v = curvature.getX(i);
      if (Number.isFinite(v)) {
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
  }
  return lo <= hi ? [lo, hi] : null;
}

// asset.extras as imp writes them, checked; what is missing or malformed falls back to
// what the data says, and the reason is kept to show the user.
function readExtras(raw, curvatureValues) {
  const notes = [];
  const extras = typeof raw === 'object' && raw !== null ? raw : {};

  let kind = extras.curvature;
  if (kind === undefined) kind = 'mean';
  else if (!Object.hasOwn(curvatureKinds, kind)) {
    notes.push(`unknown curvature kind "${kind}"`);
  }

  let colormap = extras.colormap;
  if (colormap === undefined) colormap = 'coolwarm';
  else if (!isColormap(colormap)) {
    notes.push(`unknown colormap "${colormap}", using coolwarm (known: ${colormapNames.join(', ')})`);
    colormap = 'coolwarm';
  }

  let range = extras.range;
  const rangeFromFile =
    Array.isArray(range) && range.length === 2 && range.every(Number.isFinite) && range[0] < range[1];
  if (!rangeFromFile) {
    if (range !== undefined) notes.push('the file\'s range is not [lo, hi]; using the automatic range');
    range = autoRange(curvatureValues(), colormap);
  }

  // How many vertices imp left undefined, when it says.
  const undefinedVertices = Number.isInteger(extras.undefined_vertices) ? extras.undefined_vertices : undefined;
  return { kind, kindLabel: curvatureKinds[kind] ?? String(kind), colormap, range: [...range], rangeFromFile, undefinedVertices, notes };
}
