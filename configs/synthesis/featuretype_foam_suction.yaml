# grasp synth configs/synthesis/featuretype_foam_suction.yaml
# The machined featuretype part (inches) with the FM-SW 76x22-like foam cup.
plugin: suction
config: {object_mass_kg: 0.2, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: meshes/featuretype.ply
mesh_scale: 0.0254
gripper: grippers/fm_sw_76x22_like.yaml
max_candidates: 300
seed: 1
output: featuretype_foam_suction.dataset.yaml
