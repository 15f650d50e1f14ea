// A gripper as the viewer draws it at a candidate, in the TCP frame (docs/domain.md: z approaches the object, x
// closes the fingers). Everything comes from GET /scene (or the viewer page's copy of it, core/web's
// gripper_drawing.hpp): a jaw's boxes are the ones physics collides, a cup's sizes its description's with every default
// applied, and a candidate's parameters are read by the registry's names for them. Nothing is defaulted here. Each
// part is one instanced draw for every candidate.
import * as THREE from 'three';

import { parameterOf, poseOf } from './candidates.js';

// The scene's drawing of gripper type `type`, or null when it has no shape.
export function drawingOf(type, scene) {
  return (scene.grippers && scene.grippers[String(type)]) || null;
}

// The opening the fingers are drawn at: the candidate's grasp width, else the stroke's widest.
export function openingOf(candidate, drawing, scene) {
  const width = parameterOf(candidate, 'grasp_width', scene);
  return width > 0 ? width : drawing.stroke_m[1];
}

function cylinderAlongZ(radius, length) {
  return new THREE.CylinderGeometry(radius, radius, length, 20).rotateX(Math.PI / 2);
}

const translate = (x, y, z) => new THREE.Matrix4().makeTranslation(x, y, z);

// [{name, geometry, local(candidate) -> Matrix4}] for the candidates' gripper type, as `scene` describes it.
export function partsFor(gripperType, scene) {
  const drawing = drawingOf(gripperType, scene);
  if (drawing && drawing.kind === 'parallel_jaw') {
    return drawing.boxes.map((box) => ({
      name: box.part,
      geometry: new THREE.BoxGeometry(...box.size),
      local: (c) => translate(box.centre[0] + (box.opens * openingOf(c, drawing, scene)) / 2, box.centre[1], box.centre[2]),
    }));
  }
  if (drawing && drawing.kind === 'suction_cup') {
    const height = drawing.cup_height_m;
    const radiusOf = (c) => {
      const r = parameterOf(c, 'cup_radius', scene);
      return r > 0 ? r : drawing.lip.length_m / 2;
    };
    const squash = drawing.lip.width_m / drawing.lip.length_m; // an oval lip's short axis is y
    return [
      {
        name: 'cup',
        geometry: cylinderAlongZ(1, height),
        local: (c) => translate(0, 0, -height / 2).multiply(new THREE.Matrix4().makeScale(radiusOf(c), squash * radiusOf(c), 1)),
      },
      {
        name: 'body',
        geometry: cylinderAlongZ(drawing.body_radius_m, drawing.approach_distance_m),
        local: () => translate(0, 0, -height - drawing.approach_distance_m / 2),
      },
    ];
  }
  return [{ name: 'marker', geometry: new THREE.SphereGeometry(0.004, 8, 6), local: () => new THREE.Matrix4() }];
}

export function poseMatrix(pose) {
  const { position: p, orientation: q } = poseOf(pose);
  return new THREE.Matrix4().compose(
    new THREE.Vector3(p[0], p[1], p[2]),
    new THREE.Quaternion(q[0], q[1], q[2], q[3]),
    new THREE.Vector3(1, 1, 1),
  );
}
