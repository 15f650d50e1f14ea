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
  orientation: {x: -0.705772, y: 0.707831, z: 0.00782819, w: 0.0282935}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_9:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.121004, y: 0.0514188, z: 0.0141609}
  orientation: {x: -0.711346, y: 0.702474, z: 0.0144495, w: -0.0175954}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_10:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.120923, y: 0.0490824, z: 0.0113209}
  orientation: {x: -0.691311, y: 0.7223, z: 0.0183709, w: 0.00579377}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_11:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0719333, y: -0.0130477, z: 0.00381344}
  orientation: {x: 0.490018, y: 0.509287, z: -0.515564, w: 0.484461}
  demonstration: {grasp: "middle of the base, from the side"}
candidate_12:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0671501, y: -0.0137774, z: 0.0065361}
  orientation: {x: 0.524443, y: 0.475002, z: -0.504818, w: 0.494462}
  demonstration: {grasp: "middle of the base, from the side"}
candidate_13:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0716527, y: -0.00976412, z: 0.00636866}
  orientation: {x: 0.487253, y: 0.511844, z: -0.515577, w: 0.484543}
  demonstration: {grasp: "middle of the base, from the side"}
candidate_14:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.06, 0.03, 0.06, 3], DOFs: [0.03]}
  parent_frame_id: ""
  position: {x: 0.020778, y: 0.0208216, z: 0.107648}
  orientation: {x: -0.371956, y: 0.852484, z: 0.140213, w: 0.339501}
  demonstration: {grasp: "corner of the L, 45 degrees"}
candidate_15:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.06, 0.03, 0.06, 3], DOFs: [0.03]}
  parent_frame_id: ""
  position: {x: 0.0170392, y: 0.0190495, z: 0.111263}
  orientation: {x: -0.319492, y: 0.865435, z: 0.120867, w: 0.366522}
  demonstration: {grasp: "corner of the L, 45 degrees"}
candidate_16:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.06, 0.03, 0.06, 3], DOFs: [0.03]}
  parent_frame_id: ""
  position: {x: 0.0180332, y: 0.0224152, z: 0.110828}
  orientation: {x: -0.348153, y: 0.858043, z: 0.133803, w: 0.353057}
  demonstration: {grasp: "corner of the L, 45 degrees"}
candidate_17:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00981941, y: 0.0817185, z: 0.0690077}
  orientation: {x: 0.00553522, y: 0.719824, z: -0.00536114, w: 0.694114}
  demonstration: {grasp: "upright, from the outside"}
candidate_18:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.0113207, y: 0.0814197, z: 0.0721982}
  orientation: {x: 0.00365339, y: 0.689863, z: -0.00399791, w: 0.72392}
  demonstration: {grasp: "upright, from the outside"}
candidate_19:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.0102235, y: 0.079553, z: 0.0721072}
  orientation: {x: -0.00235528, y: 0.722473, z: 0.0036013, w: 0.691386}
  demonstration: {grasp: "upright, from the outside"}
