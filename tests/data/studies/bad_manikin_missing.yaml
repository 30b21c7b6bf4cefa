study: bad_manikin_missing
scene:
  obstacles: []
manikin:
  model: ../manikins/no_such_manikin.yaml
task:
  goal: [600, 0, 1000]
