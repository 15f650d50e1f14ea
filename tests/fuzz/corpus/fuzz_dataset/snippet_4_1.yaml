candidate_0:
  method:
    type: 1
  gripper:
    type: 1
    parameters: [125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016]
    DOFs: []
  parent_frame_id: ""
  position:
    x: 0.0211
    y: -0.0193
    z: 0.0853
  orientation:
    x: 0.707
    y: 0
    z: 0
    w: 0.707
