# grasp synth configs/synthesis/fuze_bottle_bellows_suction.yaml
# The Fuze bottle (metres) with a 20 mm bellows cup: its cap and the flatter parts of its body.
plugin: suction
config: {object_mass_kg: 0.3, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: meshes/fuze.ply
mesh_scale: 1.0
gripper: grippers/small_bellows.yaml
max_candidates: 300
seed: 1
output: fuze_bottle_bellows_suction.dataset.yaml
