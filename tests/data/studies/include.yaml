# The scene comes from a scene file, named relative to this file.
study: included
scene: {file: ../scenes/pipes.yaml}
task:
  goal: [640, 0, 976]
