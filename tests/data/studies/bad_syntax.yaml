study: bad_syntax
scene:
  obstacles: []
task:
  goal: [600, 0, 1000]
  hand: right: left
