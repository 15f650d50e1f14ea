# A foam suction gripper like the Schmalz FM-SW 76x22: an oval 76 x 22 mm foam sealing ring that follows rough and
# uneven surfaces by several millimetres (the suction cup of the thesis' handler tool, Snippet 4.4).
name: FM-SW 76x22-like foam cup
gripper_type: 3            # registry: suction_cup
lip: {length_m: 0.076, width_m: 0.022}
compliance_m: 0.006        # the foam compresses this much and still seals
cup_height_m: 0.022
body_radius_m: 0.045       # the gripper body behind the foam (an oval 90 mm long, taken as a circle)
vacuum_kpa: 60
approach_distance_m: 0.05
friction: 0.6              # foam on a dry part
