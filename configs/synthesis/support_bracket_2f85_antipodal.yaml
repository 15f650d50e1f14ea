# grasp synth configs/synthesis/support_bracket_2f85_antipodal.yaml
# The support bracket (trimesh's angle_block, 13 cm: its STL is in tenths of a metre) with a Robotiq 2F-85: antipodal
# grasps on its walls and edges, ranked by epsilon.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: scenes/support_bracket_table/support_bracket.stl
mesh_scale: 0.1
gripper: grippers/robotiq_2f_85.yaml
max_candidates: 200
seed: 1
output: support_bracket.2f85.antipodal.yaml
