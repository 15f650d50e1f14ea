# grasp synth configs/synthesis/support_bracket_surface_sampler.yaml
# Suction-style approaches on the support bracket (13 cm, its STL is in tenths of a metre) with surface_sampler,
# the reference synthesis plugin: no gripper checks, a seed for post-processing.
plugin: surface_sampler
config: {standoff: 0.01, turns: 4, method_type: 5, gripper_type: 3, gripper_parameters: [0.01, 0.05]}
mesh: scenes/support_bracket_table/support_bracket.stl
mesh_scale: 0.1
max_candidates: 400
seed: 1
output: support_bracket.surface_sampler.yaml
