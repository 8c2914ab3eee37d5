// Sharp edges shade sharp. A vertex on an edge or corner (_FEATURE > 0) keeps one
// normal, the mean of its sides', so that the mesh stays one closed surface; shaded
// smooth, every triangle that meets the edge would bend towards that mean, a bevel
// as wide as the triangle. Such triangles lie flat on one side of the edge, so they
// take their own facet's normal instead; the others shade smooth as before.

import { ShaderChunk } from 'three';

const smoothNormal = 'vec3 normal = normalize( vNormal );';
// With DOUBLE_SIDED the chunk turns the normal by faceDirection after this line; the
// facet's normal faces the camera already, so it is turned once beforehand to cancel.
const creaseNormal =
  'vec3 normal = vCrease > 0.0 ? faceDirection * normalize( cross( dFdx( vViewPosition ), dFdy( vViewPosition ) ) )' +
  ' : normalize( vNormal );';

// Patches a lit material of a surface whose geometry has the attribute `name`.
export function shadeCreasesSharp(material, name) {
  if (!ShaderChunk.normal_fragment_begin.includes(smoothNormal)) return false;
  material.onBeforeCompile = (shader) => {
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>\nattribute float ${name};\nvarying float vCrease;`)
      .replace('#include <begin_vertex>', `#include <begin_vertex>\nvCrease = ${name} > 0.0 ? 1.0 : 0.0;`);
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', '#include <common>\nvarying float vCrease;')
      .replace('#include <normal_fragment_begin>', ShaderChunk.normal_fragment_begin.replace(smoothNormal, creaseNormal));
  };
  material.customProgramCacheKey = () => 'imp-creases';
  material.needsUpdate = true;
  return true;
}
