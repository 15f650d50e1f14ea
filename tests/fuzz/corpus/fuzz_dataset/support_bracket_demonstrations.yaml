# Sample dataset made by scripts/make_sample_dataset.py (demonstration-like, see its docstring).
candidate_0:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.000560123, y: 0.0537996, z: 0.131643}
  orientation: {x: -0.0195126, y: 0.999723, z: -0.00693055, w: -0.0111866}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_1:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.00102825, y: 0.0499944, z: 0.128955}
  orientation: {x: 0.0151651, y: 0.999677, z: -0.00621324, w: 0.01943}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_2:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.00100347, y: 0.0526421, z: 0.130927}
  orientation: {x: -0.00682495, y: 0.999882, z: -0.00181507, w: -0.0136284}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_3:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00270441, y: 0.0517725, z: 0.129466}
  orientation: {x: -0.00574604, y: 0.998528, z: -0.0538449, w: 0.00314614}
  demonstration: {grasp: "top edge of the upright, from above"}
candidate_4:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.00192529, y: 0.0508058, z: 0.128419}
  orientation: {x: -0.999488, y: -0.0175675, z: 0.0145166, w: 0.0224732}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_5:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: -0.00217245, y: 0.050033, z: 0.131612}
  orientation: {x: -0.99989, y: 0.0133593, z: -0.00405811, w: 0.00490596}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_6:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.00163847, y: 0.0494223, z: 0.131252}
  orientation: {x: -0.998806, y: -0.0398842, z: 0.0242458, w: -0.0143906}
  demonstration: {grasp: "top edge of the upright, mirrored"}
candidate_7:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.120902, y: 0.0491632, z: 0.0100881}
  orientation: {x: -0.726645, y: 0.686372, z: -0.0295417, w: 0.00268841}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_8:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.121878, y: 0.0513218, z: 0.0109126}
  orientation: {x: -0.677384, y: 0.73534, z: 0.00488542, w: -0.0200683}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_9:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.120276, y: 0.0508098, z: 0.010238}
  orientation: {x: -0.704351, y: 0.70885, z: -0.0355403, w: -0.0125921}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_10:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.117671, y: 0.0498914, z: 0.0122105}
  orientation: {x: -0.716034, y: 0.697882, z: -0.0122637, w: -0.0102818}
  demonstration: {grasp: "free edge of the base, from above"}
candidate_11:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0698337, y: -0.00843472, z: 0.00396465}
  orientation: {x: 0.480515, y: 0.518864, z: -0.489062, w: 0.510591}
  demonstration: {grasp: "middle of the base, from the side"}
candidate_12:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0692811, y: -0.00945142, z: 0.00388762}
  orientation: {x: 0.528833, y: 0.468862, z: -0.537602, w: 0.459879}
  demonstration: {grasp: "middle of the base, from the side"}
candidate_13:
  method: {type: 2}
  gripper: {type: 1, parameters: [100, 0.05, 0.024, 0.012, 0.024, 3], DOFs: [0.012]}
  parent_frame_id: ""
  position: {x: 0.0699243, y: -0.0097673, z: 0.00612309}
  orientation: {x: 0.511359, y: 0.488076, z: -0.52034, w: 0.479103}
  demonstration: {grasp: "middle of the base, from the side"}
