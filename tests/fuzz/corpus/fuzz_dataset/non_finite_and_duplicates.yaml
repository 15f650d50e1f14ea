candidate_0:
  method: {type: 1}
  gripper: {type: 1, parameters: [1, .nan], DOFs: [-.inf]}
  parent_frame_id: ""
  position: {x: 0, y: 0, z: 0}
  orientation: {x: 0, y: 0, z: 0, w: 0}
candidate_0: {}
candidate_07: {}
