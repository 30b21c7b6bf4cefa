study: seed_overrides
scene:
  obstacles:
    - name: plate
      shape: box
      size: [100, 100, 10]
      pose: {position: [600, 0, 900], rpy: [0, 0, 30]}
    - shape: cylinder
      radius: 20
      length: 80
      pose: {position: [650, 50, 1000]}
task:
  hand: right
  goal: [600, 0, 1000]
#--set
parameters.n1=3
parameters.n2=10
task.goal=[610, 5, 990]
stack.ik.plugin=gradient
scene.obstacles.0.size=[120, 100, 10]
