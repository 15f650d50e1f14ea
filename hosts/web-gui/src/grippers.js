// A gripper as the viewer draws it at a candidate: a few boxes and cylinders in the TCP frame (docs/domain.md: z
// approaches the object, x closes the fingers), sized from the gripper description when there is one, else from the
// candidate's own parameters. Each part is one instanced draw for every candidate.
import * as THREE from 'three';

const PARALLEL = new Set([1, 2]);
const SUCTION = 3;

// The opening the fingers are drawn at: the grasp width in the parameter layout of configs/registry.yaml.
export function openingOf(candidate, description) {
  const index = candidate.gripper === 1 ? 3 : 1;
  const width = candidate.parameters ? candidate.parameters[index] : undefined;
  if (Number.isFinite(width) && width > 0) return width;
  const stroke = description && description.stroke_m;
  return stroke ? stroke[1] : 0.05;
}

function box(sx, sy, sz) {
  return new THREE.BoxGeometry(sx, sy, sz);
}

function cylinderAlongZ(radius, length) {
  return new THREE.CylinderGeometry(radius, radius, length, 20).rotateX(Math.PI / 2);
}

const translate = (x, y, z) => new THREE.Matrix4().makeTranslation(x, y, z);

// [{name, geometry, local(candidate) -> Matrix4}] for the candidates' gripper type.
export function partsFor(gripperType, description = null) {
  const d = description || {};
  if (PARALLEL.has(gripperType)) {
    const finger = { length_m: 0.06, width_m: 0.022, thickness_m: 0.008, ...(d.finger || {}) };
    const pad = (d.pad && d.pad.length_m) || Math.min(0.03, finger.length_m);
    const palm = { width_m: 0.085, depth_m: 0.05, ...(d.palm || {}) };
    const tipZ = pad / 2;
    const fingerZ = tipZ - finger.length_m / 2;
    const palmZ = tipZ - finger.length_m - palm.depth_m / 2;
    const side = (sign) => (c) => translate(sign * (openingOf(c, d) / 2 + finger.thickness_m / 2), 0, fingerZ);
    return [
      { name: 'finger+', geometry: box(finger.thickness_m, finger.width_m, finger.length_m), local: side(1) },
      { name: 'finger-', geometry: box(finger.thickness_m, finger.width_m, finger.length_m), local: side(-1) },
      {
        name: 'palm',
        geometry: box(palm.width_m, finger.width_m * 1.5, palm.depth_m),
        local: () => translate(0, 0, palmZ),
      },
    ];
  }
  if (gripperType === SUCTION) {
    const height = d.cup_height_m || 0.02;
    const radiusOf = (c) => {
      const r = c.parameters ? c.parameters[0] : undefined;
      if (Number.isFinite(r) && r > 0) return r;
      return (d.lip && d.lip.width_m / 2) || d.cup_radius_m || 0.01;
    };
    return [
      {
        name: 'cup',
        geometry: cylinderAlongZ(1, height),
        local: (c) => translate(0, 0, -height / 2).multiply(new THREE.Matrix4().makeScale(radiusOf(c), radiusOf(c), 1)),
      },
      {
        name: 'stem',
        geometry: cylinderAlongZ(0.006, 0.06),
        local: () => translate(0, 0, -height - 0.03),
      },
    ];
  }
  return [{ name: 'marker', geometry: new THREE.SphereGeometry(0.004, 8, 6), local: () => new THREE.Matrix4() }];
}

export function poseMatrix(pose) {
  const p = pose.position;
  const q = pose.orientation;
  return new THREE.Matrix4().compose(
    new THREE.Vector3(p[0], p[1], p[2]),
    new THREE.Quaternion(q[0], q[1], q[2], q[3]),
    new THREE.Vector3(1, 1, 1),
  );
}
