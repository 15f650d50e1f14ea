# grasp evaluate configs/evaluation/plate_holes_bellows_suction.yaml (docs/evaluation.md)
# Runs configs/synthesis/plate_holes_bellows_suction.yaml and judges its dataset (the run is timed:
# Offline-GPT); --dataset FILE judges a dataset made earlier instead.
# trimesh's plate with holes (the STL in millimetres), 0.8 kg, with a 20 mm bellows cup: 18.8 N
# against 7.8 N of weight, so the cup must sit near the centre of mass.
# The mass is the one the synthesis job held the part to (0.8 kg). The part floats (support: none) with gravity
# along the mesh's -z, as the job assumed; the prediction checks the cup's vacuum x area against that weight, the
# trials whether the whole lip seals and holds through the lift, the hold and the handling.
synthesis: ../synthesis/plate_holes_bellows_suction.yaml
object: {mesh: meshes/plate_holes.STL, mesh_scale: 0.001, mass_kg: 0.8, voxels: 80}   # a cup feels the surface: finer voxels than a jaw needs
gripper: grippers/small_bellows.yaml
support: none
stages: [prediction, reaching, holding, handling]
max_candidates: 20        # the first 20 (synthesis writes them in sampling order, not by quality)
trials: 5
seed: 1
friction: [0.2, 1.2]      # graspnetAPI's range
pose_noise: {position_mm: 1.0, rotation_deg: 1.0}
holding: {lift_m: 0.10, hold_s: 3.0, max_slip_mm: 5.0}
handling: {rotation_deg: 30, tug_g: 1.0, tug_s: 0.5}
