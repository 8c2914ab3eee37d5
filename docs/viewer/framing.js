// Where the camera goes when a model opens: always the same three-quarter view from
// above, centred on the model's bounding box, as close as it can be with every vertex
// in sight. The same file therefore always gives the same picture.

import * as THREE from 'three';

const viewDirection = new THREE.Vector3(1, 0.75, 1.25).normalize();
const margin = 1.08;

// Points of every drawn object, in world coordinates.
function* worldPoints(root) {
  root.updateWorldMatrix(true, true);
  const p = new THREE.Vector3();
  const stack = [root];
  while (stack.length) {
    const object = stack.pop();
    stack.push(...object.children);
    const position = object.geometry?.getAttribute?.('position');
    if (!position || !object.visible) continue;
    for (let i = 0; i < position.count; i++) {
      yield p.fromBufferAttribute(position, i).applyMatrix4(object.matrixWorld);
    }
  }
}

// Places `camera` (a PerspectiveCamera with its aspect set) and returns the orbit target,
// or null when there is nothing to look at.
export function frameModel(root, camera) {
  const box = new THREE.Box3().setFromObject(root);
  if (box.isEmpty()) return null;
  const center = box.getCenter(new THREE.Vector3());
  // The camera looks along -forward with y up.
  const forward = viewDirection;
  const right = new THREE.Vector3(0, 1, 0).cross(forward).normalize();
  const up = forward.clone().cross(right);
  const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  const tanH = tanV * camera.aspect;
  const offset = new THREE.Vector3();
  let distance = 0;
  for (const p of worldPoints(root)) {
    offset.subVectors(p, center);
    const depth = offset.dot(forward); // towards the camera
    distance = Math.max(distance, depth + Math.abs(offset.dot(right)) / tanH, depth + Math.abs(offset.dot(up)) / tanV);
  }
  const size = box.getSize(new THREE.Vector3()).length();
  distance = Math.max(distance * margin, size * 1e-3, 1e-6);
  camera.near = Math.max(distance - size, distance / 1000);
  camera.far = distance + size;
  camera.position.copy(center).addScaledVector(forward, distance);
  camera.lookAt(center);
  camera.updateProjectionMatrix();
  return center;
}
