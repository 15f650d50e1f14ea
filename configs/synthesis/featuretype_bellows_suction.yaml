# grasp synth configs/synthesis/featuretype_bellows_suction.yaml
# The machined featuretype part (inches) with a 20 mm bellows cup.
plugin: suction
config: {object_mass_kg: 0.2, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: meshes/featuretype.ply
mesh_scale: 0.0254
gripper: grippers/small_bellows.yaml
max_candidates: 300
seed: 1
output: featuretype_bellows_suction.dataset.yaml
