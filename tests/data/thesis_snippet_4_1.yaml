# Snippet 4.1 of the thesis, and a second candidate in flow style.
candidate_0:
  method:
    type: 1
  gripper:
    type: 1
    parameters: [125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016]
    DOFs: [0.16049]
  parent_frame_id: ""
  position:
    x: -0.00563618
    y: -0.0201342
    z: 0.0118393
  orientation:
    x: -0.683578
    y: 0.685041
    z: -0.180015
    w: 0.176166
candidate_1:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.1, 0.06, 0.1, 3], DOFs: [0.06]}
  parent_frame_id: "picking_box_center"
  position: {x: 0.021, y: -0.004, z: 0.133}
  orientation: {x: 1, y: 0, z: 0, w: 0}
