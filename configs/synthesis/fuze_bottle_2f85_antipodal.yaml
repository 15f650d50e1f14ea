# grasp synth configs/synthesis/fuze_bottle_2f85_antipodal.yaml
# trimesh's Fuze drink bottle (7.3 x 7.4 x 21.5 cm, metres) with a Robotiq 2F-85: around the bottle, close to its 8.5 cm stroke.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: meshes/fuze.ply
mesh_scale: 1.0
gripper: grippers/robotiq_2f_85.yaml
max_candidates: 300
seed: 1
output: fuze_bottle_2f85_antipodal.dataset.yaml
