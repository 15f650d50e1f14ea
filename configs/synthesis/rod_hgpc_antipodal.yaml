# grasp synth configs/synthesis/rod_hgpc_antipodal.yaml
# trimesh's unitless cylinder (2 x 2 x 8) scaled to a 24 mm rod, 96 mm long, with the HGPC-16-A-like pneumatic gripper (20-30 mm jaws).
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: meshes/cylinder.stl
mesh_scale: 0.012
gripper: grippers/hgpc_16_a_like.yaml
max_candidates: 300
seed: 1
output: rod_hgpc_antipodal.dataset.yaml
