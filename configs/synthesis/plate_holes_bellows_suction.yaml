# grasp synth configs/synthesis/plate_holes_bellows_suction.yaml
# The plate with holes with a 20 mm bellows cup: only near the centre of mass can it hold 0.8 kg, so expect fewer
# than max_candidates and a warning saying so.
plugin: suction
config: {object_mass_kg: 0.8, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: meshes/plate_holes.STL
mesh_scale: 0.001
gripper: grippers/small_bellows.yaml
max_candidates: 300
seed: 1
output: plate_holes_bellows_suction.dataset.yaml
