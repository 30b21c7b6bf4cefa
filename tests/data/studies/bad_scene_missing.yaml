study: bad_scene_missing
scene:
  file: ../scenes/no_such_scene.yaml
task:
  goal: [600, 0, 1000]
