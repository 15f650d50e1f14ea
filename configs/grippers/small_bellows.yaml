# A small bellows suction cup (20 mm lip, 1.5 folds) on a 15 mm mount, as fitted to light pick-and-place tools: it
# seals on modestly curved surfaces and tilts a few degrees.
name: 20 mm bellows cup
gripper_type: 3            # registry: suction_cup
lip: {diameter_m: 0.020}
compliance_m: 0.003
cup_height_m: 0.015
body_radius_m: 0.008       # the mount behind the bellows
vacuum_kpa: 60
approach_distance_m: 0.04
friction: 0.5
