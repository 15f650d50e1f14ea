# Both operators' demonstrations of the support bracket, merged, de-duplicated, mirrored about the approach axis
# (a two-finger gripper is symmetric), then replicated for the bracket's 2-fold symmetry about its z axis, and
# de-duplicated again. Steps run in the order of their numbers, not of the lines.
output_file_path: support_bracket.postprocessed.yaml
output_log_path: support_bracket.postprocess.log
apm_mode: false
ros_verbosity_level: INFO
pipeline:
  10_LOAD_CANDIDATES:
    model_file_name: support_bracket
    ns_filename_of_candidate: file_
    number_of_files: 2
  20_DISTANCE_FILTER:
    abs_euclidean_distance_threshold: 0.01
    abs_roll_distance_threshold: 20
    abs_pitch_distance_threshold: 20
    abs_yaw_distance_threshold: 20
  40_OBJ_ANGLE_TWIN:
    azimuth: 180
    polar: 0
  30_TCP_ANGLE_TWIN:
    Rz: 180
  50_DISTANCE_FILTER:
    abs_euclidean_distance_threshold: 0.005
    abs_roll_distance_threshold: 10
    abs_pitch_distance_threshold: 10
    abs_yaw_distance_threshold: 10
