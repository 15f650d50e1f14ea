# grasp evaluate configs/evaluation/fuze_bottle_2f140_antipodal.yaml (docs/evaluation.md)
# Runs configs/synthesis/fuze_bottle_2f140_antipodal.yaml and judges its dataset (the run is timed:
# Offline-GPT); --dataset FILE judges a dataset made earlier instead.
# trimesh's Fuze drink bottle (metres) with a Robotiq 2F-140.
# The part floats (support: none), as in GraspDataGen's protocol: synthesis knows nothing of a table, so this judges
# the grasps themselves; support: table adds the table a cell would have. The mass is water's density × the volume.
synthesis: ../synthesis/fuze_bottle_2f140_antipodal.yaml
object: {mesh: meshes/fuze.ply, mesh_scale: 1.0}
gripper: grippers/robotiq_2f_140.yaml
support: none
stages: [prediction, reaching, holding, handling]
max_candidates: 20        # the first 20 (synthesis writes them in sampling order, not by quality)
trials: 5
seed: 1
friction: [0.2, 1.2]      # graspnetAPI's range
pose_noise: {position_mm: 1.0, rotation_deg: 1.0}
holding: {lift_m: 0.10, hold_s: 3.0, max_slip_mm: 5.0}
handling: {rotation_deg: 30, tug_g: 1.0, tug_s: 0.5}
