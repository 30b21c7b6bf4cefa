study: manikin_file
scene:
  obstacles: []
manikin:
  model: ../manikins/stub_manikin.yaml
task:
  goal: [600, 0, 1000]
