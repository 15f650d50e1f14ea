# The thesis' Snippet 4.11 as written, but for one value: urdf_param names a URDF file (grasp has no ROS parameter
# server). robots/ur5_with_gripper.urdf is shipped with grasp: a UR5 with a gripper TCP link 'gripper_urdf'.
0_depth:
  weight: 1
  distance_threshold: 2
1_roll:
  weight: 150
  min_angle_threshold: -35
  max_angle_threshold: 35
2_joints:
  chain_start: 'base_link'
  chain_end: 'gripper_urdf'
  timeout: 0.005
  urdf_param: 'robots/ur5_with_gripper.urdf'
  insist: 10
