# A pneumatic parallel gripper like the Festo HGPC-16-A the handler tool drives through its relay: 10 mm of stroke
# (5 mm a jaw), here with custom aluminium fingers that open from 20 to 30 mm. No force or speed control, so the
# registry's pneumatic_two_finger layout carries only the three widths.
name: HGPC-16-A-like pneumatic gripper
gripper_type: 2            # registry: pneumatic_two_finger
stroke_m: [0.020, 0.030]
finger: {length_m: 0.040, width_m: 0.012, thickness_m: 0.006}
pad: {length_m: 0.015}
palm: {width_m: 0.060, depth_m: 0.030}
approach_width_multiplier: 1.1
release_width_multiplier: 1.1
min_width_threshold: 0.020
