# grasp synth configs/synthesis/support_bracket_bellows_suction.yaml
# The support bracket (13 cm) with a 20 mm bellows cup on its flat faces.
plugin: suction
config: {object_mass_kg: 0.3, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: scenes/support_bracket_table/support_bracket.stl
mesh_scale: 0.1
gripper: grippers/small_bellows.yaml
max_candidates: 300
seed: 1
output: support_bracket_bellows_suction.dataset.yaml
