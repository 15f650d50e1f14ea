candidate_0: {method: {type: 3}, gripper: {type: 3, parameters: [0.01, 0.05], DOFs: []}, parent_frame_id: "", position: {x: 1, y: 2, z: 3}, orientation: {x: 1e200, y: 1e200, z: 0, w: 0}}
