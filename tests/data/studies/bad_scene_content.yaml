study: bad_scene_content
scene: {file: ../scenes/bad_radius.yaml}
task:
  goal: [600, 0, 1000]
