# object_registration for the demo's scene (README.md beside): the bracket's mesh against the camera's cloud.
model: support_bracket.stl
model_scale: 0.1
scene_file: scene.pcd
camera_to_world:
  position: [0.5, -0.45, 0.55]
  orientation: [0.931807354, 0.0, 0.0, -0.362953242]
min_fitness: 0.6
