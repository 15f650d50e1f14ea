# Snippet 4.11 without its joints stage (no robot description needed), plus the other geometric heuristics
# of thesis §4.2. Run by scripts/run.sh on the shipped support-bracket demonstrations.
0_depth:
  weight: 1
  distance_threshold: 2
1_roll:
  weight: 150
  min_angle_threshold: -35
  max_angle_threshold: 35
2_euclidean:
  weight: 1
  distance_threshold: 1
3_cog_distance:
  weight: 1
  distance_threshold: 0.15
4_pitch:
  weight: 150
  min_angle_threshold: -35
  max_angle_threshold: 35
5_yaw:
  weight: 150
  min_angle_threshold: -90
  max_angle_threshold: 90
6_workspace:
  ws_base_frame: 'picking_box_center'
  min_azimuth_threshold: -180
  max_azimuth_threshold: 180
  min_polar_threshold: -70
  max_polar_threshold: 70
  min_radius_threshold: 0
  max_radius_threshold: .55
  plot_ws: false
