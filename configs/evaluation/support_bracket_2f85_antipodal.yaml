# grasp evaluate configs/evaluation/support_bracket_2f85_antipodal.yaml (docs/evaluation.md)
# Runs configs/synthesis/support_bracket_2f85_antipodal.yaml and judges its dataset (the run is timed:
# Offline-GPT); --dataset FILE judges a dataset made earlier instead.
# The support bracket (trimesh's angle_block, 13 cm: its STL is in tenths of a metre) with a Robotiq 2F-85: antipodal
# The part floats (support: none), as in GraspDataGen's protocol: synthesis knows nothing of a table, so this judges
# the grasps themselves; support: table adds the table a cell would have. The mass is water's density × the volume.
synthesis: ../synthesis/support_bracket_2f85_antipodal.yaml
object: {mesh: scenes/support_bracket_table/support_bracket.stl, mesh_scale: 0.1}
gripper: grippers/robotiq_2f_85.yaml
support: none
stages: [prediction, reaching, holding, handling]
max_candidates: 20        # the first 20 (synthesis writes them in sampling order, not by quality)
trials: 5
seed: 1
friction: [0.2, 1.2]      # graspnetAPI's range
pose_noise: {position_mm: 1.0, rotation_deg: 1.0}
holding: {lift_m: 0.10, hold_s: 3.0, max_slip_mm: 5.0}
handling: {rotation_deg: 30, tug_g: 1.0, tug_s: 0.5}
