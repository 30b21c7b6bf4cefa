study: anchors
defaults: &box {shape: box, size: [50, 50, 50]}
scene:
  obstacles:
    - <<: *box
      pose: {position: [600, 0, 900]}
    - {<<: *box, pose: {position: [600, 100, 900]}}
manikin: {model: default, stature: 1700, position: [0, 0], yaw: 10}
task: {goal: [600, 0, 1000], hand: left}
parameters: {theta_step: 5, insertion_steps: 20, threads: 1}
#--set
manikin.stature=1800
parameters.theta_step=10
