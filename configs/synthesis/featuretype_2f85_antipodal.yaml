# grasp synth configs/synthesis/featuretype_2f85_antipodal.yaml
# trimesh's machined featuretype part, in inches (12.7 x 6.4 x 3.5 cm once scaled), with a Robotiq 2F-85.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: meshes/featuretype.ply
mesh_scale: 0.0254
gripper: grippers/robotiq_2f_85.yaml
max_candidates: 300
seed: 1
output: featuretype_2f85_antipodal.dataset.yaml
