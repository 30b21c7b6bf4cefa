# Only the required keys: everything else takes its default.
study: minimal
scene:
  obstacles:
    - shape: box
      size: [100, 100, 100]
      pose: {position: [600, 0, 900]}
task:
  goal: [600, 0, 1000]
