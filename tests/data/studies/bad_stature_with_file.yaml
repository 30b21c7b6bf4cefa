study: bad_stature_with_file
scene:
  obstacles: []
manikin:
  model: ../manikins/stub_manikin.yaml
  stature: 1700
task:
  goal: [600, 0, 1000]
