# grasp synth configs/synthesis/plate_holes_foam_suction.yaml
# trimesh's plate with holes (203 x 305 x 12.7 mm, the STL in millimetres; 0.8 kg of aluminium) with the FM-SW 76x22-like foam cup: the oval must miss the holes.
plugin: suction
config: {object_mass_kg: 0.8, gravity: [0, 0, -1]}   # the part lying as its mesh is modelled
mesh: meshes/plate_holes.STL
mesh_scale: 0.001
gripper: grippers/fm_sw_76x22_like.yaml
max_candidates: 300
seed: 1
output: plate_holes_foam_suction.dataset.yaml
