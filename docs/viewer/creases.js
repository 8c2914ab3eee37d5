// Sharp edges shade sharp. A vertex on an edge or corner keeps one normal, the mean of
// its sides', so that the mesh stays one closed surface; shaded smooth, every triangle
// that meets the edge would bend towards that mean, a bevel as wide as the triangle.
// Such triangles lie flat on one side of the edge, so they take their own facet's
// normal instead; the others shade smooth as before.
//
// A vertex is on an edge where imp marked it (_FEATURE > 0), or where the facets
// around it part by more than creaseAngle: imp holds a vertex a hair inside its cell,
// and one held just off an edge is no edge to imp's curvature, but is one to the eye.
//
// Colours likewise: an edge vertex stores one curvature (the sharper side's), so a
// triangle of the other side that meets the edge shaded a wedge of that side's colour
// into its own. A triangle takes its colour from its corners off the edge, where it has
// any.

import { BufferAttribute, ShaderChunk } from 'three';

export const creaseAttribute = 'imp_crease';
const creaseCos = Math.cos((30 * Math.PI) / 180);

// Per vertex of an indexed triangle geometry: 1 on an edge or corner, else 0.
export function creaseFlags(positions, index, features) {
  const count = positions.count;
  const flags = new Float32Array(count);
  if (features) for (let v = 0; v < count; v++) flags[v] = features.getX(v) > 0 ? 1 : 0;
  const xyz = new Float64Array(3 * count);
  for (let v = 0; v < count; v++) {
    xyz[3 * v] = positions.getX(v);
    xyz[3 * v + 1] = positions.getY(v);
    xyz[3 * v + 2] = positions.getZ(v);
  }
  const corners = index.array;
  // The first facet normal seen at each vertex; a later one that parts from it by more
  // than the crease angle marks it. Facets around a smooth vertex all lie within a few
  // degrees of each other.
  const first = new Float32Array(3 * count);
  const seen = new Uint8Array(count);
  for (let t = 0; t + 2 < index.count; t += 3) {
    const a = 3 * corners[t], b = 3 * corners[t + 1], c = 3 * corners[t + 2];
    const ux = xyz[b] - xyz[a], uy = xyz[b + 1] - xyz[a + 1], uz = xyz[b + 2] - xyz[a + 2];
    const wx = xyz[c] - xyz[a], wy = xyz[c + 1] - xyz[a + 1], wz = xyz[c + 2] - xyz[a + 2];
    let nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const length = Math.hypot(nx, ny, nz);
    if (!(length > 0)) continue;
    nx /= length;
    ny /= length;
    nz /= length;
    for (let k = 0; k < 3; k++) {
      const v = corners[t + k];
      if (!seen[v]) {
        seen[v] = 1;
        first[3 * v] = nx;
        first[3 * v + 1] = ny;
        first[3 * v + 2] = nz;
      } else if (nx * first[3 * v] + ny * first[3 * v + 1] + nz * first[3 * v + 2] < creaseCos) {
        flags[v] = 1;
      }
    }
  }
  return flags;
}

const smoothNormal = 'vec3 normal = normalize( vNormal );';
// With DOUBLE_SIDED the chunk turns the normal by faceDirection after this line; the
// facet's normal faces the camera already, so it is turned once beforehand to cancel.
const creaseNormal =
  'vec3 normal = vCrease > 0.0 ? faceDirection * normalize( cross( dFdx( vViewPosition ), dFdy( vViewPosition ) ) )' +
  ' : normalize( vNormal );';

const creaseVaryings = 'varying float vCrease;\nvarying vec4 vOffEdgeColour;\nvarying float vOffEdgeWeight;';
// The corners' colours weighted by being off the edge, and those weights, interpolated:
// their ratio is the colour of the triangle's corners off the edge.
const offEdgeColourVertex = `#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
vOffEdgeWeight = 1.0 - ${creaseAttribute};
vOffEdgeColour = vColor * vOffEdgeWeight;
#endif`;
const offEdgeColourFragment = `#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
diffuseColor *= vOffEdgeWeight > 1e-3 ? vOffEdgeColour / vOffEdgeWeight : vColor;
#endif`;

// Gives a lit mesh's geometry its crease flags and its material the shading that reads
// them. False where the mesh is not indexed triangles with normals.
export function shadeCreasesSharp(mesh, featureName) {
  const geometry = mesh.geometry;
  const positions = geometry.getAttribute('position');
  if (!geometry.index || !positions || !geometry.getAttribute('normal')) return false;
  if (!ShaderChunk.normal_fragment_begin.includes(smoothNormal)) return false;
  const flags = creaseFlags(positions, geometry.index, geometry.getAttribute(featureName));
  geometry.setAttribute(creaseAttribute, new BufferAttribute(flags, 1));
  for (const material of [mesh.material].flat()) {
    material.onBeforeCompile = (shader) => {
      shader.vertexShader = shader.vertexShader
        .replace('#include <common>', `#include <common>\nattribute float ${creaseAttribute};\n${creaseVaryings}`)
        .replace('#include <begin_vertex>', `#include <begin_vertex>\nvCrease = ${creaseAttribute};`)
        .replace('#include <color_vertex>', `#include <color_vertex>\n${offEdgeColourVertex}`);
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', `#include <common>\n${creaseVaryings}`)
        .replace('#include <normal_fragment_begin>', ShaderChunk.normal_fragment_begin.replace(smoothNormal, creaseNormal))
        .replace('#include <color_fragment>', offEdgeColourFragment);
    };
    material.customProgramCacheKey = () => 'imp-creases';
    material.needsUpdate = true;
  }
  return true;
}
