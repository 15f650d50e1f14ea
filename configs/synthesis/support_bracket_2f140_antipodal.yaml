# grasp synth configs/synthesis/support_bracket_2f140_antipodal.yaml
# The support bracket (13 cm) with a Robotiq 2F-140: its longer stroke and fingers reach across the block's thicker sections.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: scenes/support_bracket_table/support_bracket.stl
mesh_scale: 0.1
gripper: grippers/robotiq_2f_140.yaml
max_candidates: 300
seed: 1
output: support_bracket_2f140_antipodal.dataset.yaml
