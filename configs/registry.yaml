# The registry of the dataset standard (docs/domain.md §2): what the numbers in `method/type` and `gripper/type` mean, and
# how to read each gripper type's `gripper/parameters`, and which URDF joint each of `gripper/DOFs` sets (`dof_joints`,
# for drawing a gripper from its URDF). Extend it with your own file (grasp ... --registry FILE):
# a later file adds types and overrides the ones it repeats.
method_types:
  0:
    name: manual
    description: placed by hand in a viewer (thesis §4.1.2.1)
  1:
    name: eigengrasp_annealing
    description: simulated-annealing eigengrasp planner (thesis §4.1.2.2, appendix A.0.3)
  2:
    name: mimic
    description: taught by demonstration with the handler tool (thesis §4.1.3)
  3:
    name: antipodal_sampler
    description: antipodal sampling for parallel-jaw grippers
  4:
    name: suction_sampler
    description: surface contact sampling for suction cups
  5:
    name: surface_sampler
    description: area-uniform surface sampling along the inward normal (the reference synthesis plugin)
  6:
    name: postprocessed
    description: made by a post-processing step from other candidates

gripper_types:
  0:
    name: generic
    description: no parameter layout; parameters are free-form
    extra_parameters: true
  1:
    name: parallel_two_finger
    description: electric parallel-jaw gripper such as the Robotiq 2F-85 / 2F-140 (thesis Snippet 4.1)
    parameters:
      - {name: force, unit: N}
      - {name: velocity, unit: m/s}
      - {name: pre_grasp_width, unit: m}
      - {name: grasp_width, unit: m}
      - {name: release_width, unit: m}
      - {name: grasping_model, unit: ""}
    # Snippet 4.1 carries three more vendor-specific values after the grasping model.
    extra_parameters: true
    # DOF 0 is the finger joint of Robotiq's 2F URDFs (radians; the other finger joints mimic it).
    dof_joints: [finger_joint]
  2:
    name: pneumatic_two_finger
    description: pneumatic parallel gripper driven by the handler tool's relay (e.g. a HGPC-16-A-like gripper)
    parameters:
      - {name: pre_grasp_width, unit: m}
      - {name: grasp_width, unit: m}
      - {name: release_width, unit: m}
    extra_parameters: true
  3:
    name: suction_cup
    description: vacuum suction cup (thesis Snippet 4.4, gripper_id 3)
    parameters:
      - {name: cup_radius, unit: m}
      - {name: approach_distance, unit: m}
    extra_parameters: true
