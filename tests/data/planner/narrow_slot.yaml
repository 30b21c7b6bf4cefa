# Planner fixture: a wall with a horizontal slot 11 mm high, 120 wide, 60 deep, through the wall.
# The 10 mm sphere S fits (0.5 mm each side, goal 5.5 mm from both faces), so the sphere path
# exists; the built-in manikin's fingers are at least 16 mm thick, so no finger enters: the
# fingertip can reach at most 2.2 mm into the slot and task.gap starts 10 mm inside it.
# Expected: `narrowgap run` ends with status no_plan (exit 3).
study: narrow_slot
description: "Slot narrower than a finger: the sphere passes, the hand cannot (expect no_plan)"

scene:
  obstacles:
    - name: wall_below_slot          # x 450..510, y -320..-80, z 0..994.5
      shape: box
      size: [60, 240, 994.5]
      pose: {position: [480, -200, 497.25]}
    - name: wall_above_slot          # z 1005.5..1150
      shape: box
      size: [60, 240, 144.5]
      pose: {position: [480, -200, 1077.75]}
    - name: wall_left_of_slot        # y -140..-80, z 994.5..1005.5
      shape: box
      size: [60, 60, 11]
      pose: {position: [480, -110, 1000]}
    - name: wall_right_of_slot       # y -320..-260
      shape: box
      size: [60, 60, 11]
      pose: {position: [480, -290, 1000]}

manikin:
  position: [0, 0]
  yaw: 0
  foot_lock: right

task:
  hand: right
  goal: [480, -200, 1000]            # 30 mm into the slot, on its mid-plane
  gap:                               # from 10 mm inside the slot to its back face
    center: [485, -200, 1000]
    size: [50, 120, 11]

stack:
  collision: {plugin: fcl}
  ik: {plugin: ceres}
  planner: {plugin: ompl}

parameters:
  theta_step: 10                     # halves the sweep: the outcome does not depend on it
  seed: 1

output:
  dir: out/narrow_slot
