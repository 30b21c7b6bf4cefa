# Planner fixture: the engine bay of configs/studies/engine_bay_pipes.yaml with the goal inside the
# radiator core (a closed mesh). Expected: rejected as bad input before planning (exit 2), the
# message naming task.goal and the obstacle radiator_condenser.
study: goal_in_obstacle
description: "Goal inside the radiator (expect bad input)"

scene: {file: ../../../configs/scenes/engine_bay_pipes.yaml}

manikin:
  position: [0, 0]
  yaw: 0

task:
  hand: right
  goal: [597.5, 0, 640]              # centre of the radiator core (x 586..609, |y| < 330, z 420..860)

stack:
  collision: {plugin: fcl}
  ik: {plugin: ceres}
  planner: {plugin: ompl}

output:
  dir: out/goal_in_obstacle
