// The curvature under the mouse: cast a ray from the camera through the pointer, take
// the nearest surface hit, and interpolate _CURVATURE over the hit triangle with its
// barycentric coordinates.

import * as THREE from 'three';

const raycaster = new THREE.Raycaster();

// pointer: normalised device coordinates (x, y in [-1, 1]). `meshes` are all the model's
// meshes, so that one without curvature (a slice plane) in front hides what is behind.
// Returns null unless the nearest hit is a surface, else { value, point (world), local
// (the point in the hit part's coordinates, which imp writes in the script's), surface,
// feature (of the hit triangle's nearest corner: 'edge', 'corner', 'singular' or null) }.
export function curvatureUnderPointer(pointer, camera, surfaces, meshes = surfaces.map((s) => s.mesh)) {
  if (surfaces.length === 0) return null;
  raycaster.setFromCamera(pointer, camera);
  const hit = raycaster.intersectObjects(meshes, false).find((h) => h.face);
  if (!hit) return null;
  const surface = surfaces.find((s) => s.mesh === hit.object);
  if (!surface) return null;
  const inGeometry = hit.object.worldToLocal(hit.point.clone());
  const value = interpolateOnTriangle(hit.object.geometry, surface.curvature, hit.face, inGeometry, surface.undefinedMask);
  const feature = nearestCornerFeature(hit.object.geometry, surface.features, hit.face, inGeometry);
  return { value, point: hit.point, local: partPoint(hit.object, hit.point), surface, feature };
}

const featureNames = [null, 'edge', 'corner', 'singular'];

// What imp marks at the corner of face abc nearest the point (in the geometry's own
// coordinates): 'edge', 'corner', 'singular', or null where it is smooth or unmarked.
export function nearestCornerFeature(geometry, features, face, point) {
  if (!features) return null;
  const position = geometry.getAttribute('position');
  let nearest = face.a;
  let best = Infinity;
  for (const vertex of [face.a, face.b, face.c]) {
    const d = a.fromBufferAttribute(position, vertex).distanceToSquared(point);
    if (d < best) {
      best = d;
      nearest = vertex;
    }
  }
  return featureNames[features.getX(nearest)] ?? null;
}

// A point in the part's coordinates. Quantized positions (KHR_mesh_quantization, as
// `imp mesh --compress` writes them) are integer steps that the mesh's own node scales
// back into the part's frame, its parent's; float positions are in the mesh's frame.
export function partPoint(mesh, worldPoint) {
  const quantized = !(mesh.geometry.getAttribute('position').array instanceof Float32Array);
  const frame = quantized && mesh.parent ? mesh.parent : mesh;
  return frame.worldToLocal(worldPoint.clone());
}

const a = new THREE.Vector3();
const b = new THREE.Vector3();
const c = new THREE.Vector3();
const weights = new THREE.Vector3();

// The attribute's value at a point (in the geometry's own coordinates) on face abc.
// Corners marked in `undefinedMask` take no part; NaN when all three are marked.
export function interpolateOnTriangle(geometry, attribute, face, point, undefinedMask = null) {
  const position = geometry.getAttribute('position');
  a.fromBufferAttribute(position, face.a);
  b.fromBufferAttribute(position, face.b);
  c.fromBufferAttribute(position, face.c);
  // A degenerate triangle has no barycentric frame: its corners count equally.
  if (THREE.Triangle.getBarycoord(point, a, b, c, weights) === null) weights.set(1 / 3, 1 / 3, 1 / 3);
  const corners = [[face.a, weights.x], [face.b, weights.y], [face.c, weights.z]];
  let sum = 0;
  let total = 0;
  for (const [vertex, weight] of corners) {
    if (undefinedMask?.[vertex]) continue;
    sum += weight * attribute.getX(vertex);
    total += weight;
  }
  if (corners.every(([vertex]) => undefinedMask?.[vertex])) return NaN;
  return total > 0 ? sum / total : sum;
}
