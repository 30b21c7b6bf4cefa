# Planner fixture: a bar across the standing manikin's chest, through its torso and both upper arms,
# in front of a wall with an 18 mm slot whose goal is free. Expected: rejected as bad input (exit 2)
# because the initial configuration is not collision free, the message naming the obstacle.
study: start_in_collision
description: "An obstacle through the standing manikin (expect bad input)"

scene:
  obstacles:
    - name: bar_through_body         # x -30..30, y -400..400, z 1170..1230: chest height
      shape: box
      size: [60, 800, 60]
      pose: {position: [0, 0, 1200]}
    - name: wall_below_slot          # x 450..510, z 0..991
      shape: box
      size: [60, 240, 991]
      pose: {position: [480, -200, 495.5]}
    - name: wall_above_slot          # z 1009..1150
      shape: box
      size: [60, 240, 141]
      pose: {position: [480, -200, 1079.5]}

manikin:
  position: [0, 0]
  yaw: 0

task:
  hand: right
  goal: [480, -200, 1000]

stack:
  collision: {plugin: fcl}
  ik: {plugin: ceres}
  planner: {plugin: ompl}

output:
  dir: out/start_in_collision
