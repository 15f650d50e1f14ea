# Sample dataset made by scripts/make_sample_dataset.py (demonstration-like, see its docstring).
candidate_0:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00038382, y: 0.0507671, z: 0.129661}
  orientation: {x: 0.00543777, y: 0.999847, z: 0.00363301, w: 0.0162513}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_1:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.00166788, y: 0.0506362, z: 0.131555}
  orientation: {x: -0.00436632, y: 0.999962, z: -0.00326438, w: -0.00687582}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_2:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00249909, y: 0.0512829, z: 0.13076}
  orientation: {x: -0.00959626, y: 0.999056, z: 0.0306743, w: 0.029236}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_3:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00133442, y: 0.0492977, z: 0.130458}
  orientation: {x: 0.000903145, y: 0.999895, z: 0.0112157, w: -0.00908305}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_4:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.000463055, y: 0.0505912, z: 0.129008}
  orientation: {x: -0.999279, y: -0.030167, z: -0.00908194, w: 0.0211709}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_5:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.000930499, y: 0.0488907, z: 0.129484}
  orientation: {x: -0.999928, y: 0.00180944, z: -0.0110396, w: 0.0043151}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_6:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.000671032, y: 0.0485646, z: 0.129219}
  orientation: {x: -0.999666, y: -0.0212449, z: 0.0141885, w: 0.00396999}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_7:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.12064, y: 0.0477654, z: 0.0120727}
  orientation: {x: -0.722721, y: 0.690223, z: 0.0292895, w: 0.0202256}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_8:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.119841, y: 0.0487741, z: 0.0127461}
  orientation: {x: -0.705772, y: 0.707831, z: 0.00