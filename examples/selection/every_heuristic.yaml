# All ten heuristics of thesis §4.2 on the shipped support-bracket demonstrations: the README's run command runs it
# with the bracket's model (--model support_bracket.stl --model-scale 0.1) and the table-top cloud
# (--cloud table_scene.pcd).
0_depth:
  weight: 1
  distance_threshold: 2
1_euclidean:
  weight: 1
  distance_threshold: 1
2_cog_distance:
  weight: 2
  distance_threshold: 0.3
3_cobb_distance:
  weight: 2
  distance_threshold: 0.3
4_roll:
  weight: 150
  min_angle_threshold: -35
  max_angle_threshold: 35
5_pitch:
  weight: 150
  min_angle_threshold: -60
  max_angle_threshold: 60
6_yaw:
  weight: 150
  min_angle_threshold: -120
  max_angle_threshold: 120
7_workspace:
  ws_base_frame: 'picking_box_center'
  min_azimuth_threshold: -180
  max_azimuth_threshold: 180
  min_polar_threshold: -80
  max_polar_threshold: 80
  min_radius_threshold: 0
  max_radius_threshold: .6
  plot_ws: false
8_joints:
  urdf_file: 'robots/ur5_with_gripper.urdf'
  chain_start: 'base_link'
  chain_end: 'gripper_urdf'
  timeout: 1.0  # a safety cap only: insist bounds the work, so the answer does not depend on the load
  insist: 10
9_collision:
  collision_threshold: 5
  voxel_grid_filter:
    activate: true
    leaf_sizes: [.004, .004, .004]
  collisions:
    show_shapes: false
    gripper_tcp_frame: "gripper"
    shapes:
      0_box:
        position: {x: 0, y: 0.0055, z: 0.0110}
        orientation: {x: 0, y: 0, z: 0, w: 1}
        dimension: {x: 0.020, y: 0.011, z: 0.022}
      1_box:
        position: {x: 0, y: -0.0055, z: 0.0110}
        orientation: {x: 0, y: 0, z: 0, w: 1}
        dimension: {x: 0.020, y: 0.011, z: 0.022}
