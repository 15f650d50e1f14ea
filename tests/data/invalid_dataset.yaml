candidate_0:
  method: {type: 1}
  gripper: {type: 1, parameters: [125, 0.085, 0.14, 0.11, 0.14, 3], DOFs: [0.1]}
  position: {x: 0.0, y: 0.0, z: 0.1}
  orientation: {x: 0.0, y: 0.0, z: 0.0, w: .nan}
candidate_1:
  method: {type: 1}
  gripper: {type: 1, parameters: [125, 0.085], DOFs: []}
  position: {x: 0.0, y: 0.0, z: 0.1}
  orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
candidate_0:
  method: {type: 1}
