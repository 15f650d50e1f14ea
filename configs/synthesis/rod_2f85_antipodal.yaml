# grasp synth configs/synthesis/rod_2f85_antipodal.yaml
# The 24 mm rod with a Robotiq 2F-85.
plugin: antipodal
config: {friction: 0.5, approach_samples: 12}
mesh: meshes/cylinder.stl
mesh_scale: 0.012
gripper: grippers/robotiq_2f_85.yaml
max_candidates: 300
seed: 1
output: rod_2f85_antipodal.dataset.yaml
