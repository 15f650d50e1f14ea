# grasp evaluate configs/evaluation/demo_taught_2f140.yaml --dataset DIR/postprocessed.yaml (docs/evaluation.md)
# The grasps `grasp demo --keep DIR` teaches by demonstration on the support bracket, post-processed (each taught
# grasp and its 180° TCP twin), with the Robotiq 2F-140 whose widths the demo's tool carries (Snippet 4.1: pre-grasp
# 140 mm, grasp 110 mm). scripts/run.sh runs it on the demo it has just run; without --dataset this reads that demo's
# output in the build tree. The grasps are stored in the bracket's frame, as its localiser registered it. The part
# floats (support: none), as in the synthesis evaluations; the mass is water's density × the volume.
datasets: [../../build/examples/demo/postprocessed.yaml]
object: {mesh: scenes/support_bracket_table/support_bracket.stl, mesh_scale: 0.1}
gripper: grippers/robotiq_2f_140.yaml
support: none
stages: [prediction, reaching, holding, handling]
trials: 5
seed: 1
friction: [0.2, 1.2]      # graspnetAPI's range
pose_noise: {position_mm: 1.0, rotation_deg: 1.0}
holding: {lift_m: 0.10, hold_s: 3.0, max_slip_mm: 5.0}
handling: {rotation_deg: 30, tug_g: 1.0, tug_s: 0.5}
