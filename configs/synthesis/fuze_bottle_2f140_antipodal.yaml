# grasp synth configs/synthesis/fuze_bottle_2f140_antipodal.yaml
# trimesh's Fuze drink bottle (metres) with a Robotiq 2F-140.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: meshes/fuze.ply
mesh_scale: 1.0
gripper: grippers/robotiq_2f_140.yaml
max_candidates: 300
seed: 1
output: fuze_bottle_2f140_antipodal.dataset.yaml
