study: bad_scene_nested
scene: {file: ../scenes/nested_include.yaml}
task:
  goal: [600, 0, 1000]
