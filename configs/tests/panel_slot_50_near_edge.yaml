# Test set (issue 11): horizontal slot 50 x 200 mm whose end is 30 mm from the panel's edge.
#
# The hand (built-in manikin, stature 1755; default_manikin.cpp buildHand/buildArm,
# anthropometry.h):
# fingers together and rigid, the middle fingertip is the end effector. Middle finger 77 mm long,
# 16.0 mm thick distally, 20.1 mm proximally; thinnest finger part 13.6 mm (little, distal). The
# finger row is 60 mm broad at the tips and 75.7 mm at the knuckles; its cross-section at a given
# distance behind the middle fingertip (breadth x thickness, smallest round hole, smallest square
# hole with the row on the diagonal):
#     20 mm: 58.4 x 16.0, round 58.5, square 45.9      45 mm: 67.5 x 20.0, round 67.6, square 53.0
#     25 mm: 62.4 x 16.0, round 62.5, square 48.7      55 mm: 71.7 x 20.1, round 71.7, square 56.4
#     35 mm: 64.3 x 16.0, round 64.4, square 50.0      65 mm: 73.5 x 20.1, round 73.6, square 57.7
# The thumb (22 mm thick, adducted along the index) begins 67 mm behind the middle tip: from there
# the hand is 84-99 mm broad and 22.5-26 mm thick; the palm (88 x 32.9 mm, 99 mm broad with the
# thumb) from 77 mm; the wrist 193 mm behind the tip, the forearm 48 mm thick there, 75 mm near the
# elbow.
#
# Scene: a machine-guard panel, 1400 x 1400 x 20 mm, vertical, front face x = 480, back face x =
# 500, y -360..1040, z 450..1850. The slot is y -330..-130, z 1125..1175: its right (-y) end leaves
# a 30 mm web to the panel's right edge at y = -360. Goal p_G 45 mm behind the back face (x = 545),
# centred on the slot at (y, z) = (-230, 1150), 65 mm past the front face; 615 mm from the right
# shoulder (0, -227, 1436), reachable standing. Round the near edge the sphere's detour is short
# (the goal is 130 mm in from the edge, 45 behind the panel), which is what this case is about: the
# opening, not the edge, is the way in.
#
# Expected verdict: success.
# As for panel_horizontal_slot_45/60: with the fingertip 65 mm past the front face the panel holds
# the fingers 45-65 mm behind the tip, 20.1 mm thick, 73.5 mm broad; in the 50 mm slot they have
# 15 mm each side, their breadth along its 200 mm; palm down or up. The thumb and palm (32.9 mm
# thick, 99 broad with the thumb) fit too if the tip goes deeper, to the gap box's 60 mm behind the
# back face. The 30 mm web is beside the slot's end, 100 mm from its middle: it is not in the
# hand's way.
# task.gap: the slot's outline, 30 to 60 mm behind the back face.
study: panel_slot_50_near_edge
description: "Right hand through a 50 mm horizontal slot whose end is 30 mm from the panel's edge"

scene:
  obstacles:
    - name: panel_low
      shape: box
      size: [20, 1400, 675]
      pose: {position: [490, 340, 787.5]}
    - name: panel_high
      shape: box
      size: [20, 1400, 675]
      pose: {position: [490, 340, 1512.5]}
    - name: panel_side_a
      shape: box
      size: [20, 30, 50]
      pose: {position: [490, -345, 1150]}
    - name: panel_side_b
      shape: box
      size: [20, 1170, 50]
      pose: {position: [490, 455, 1150]}

manikin:
  model: default
  stature: 1755
  position: [0, 0]
  yaw: 0
  posture: standing
  foot_lock: right

task:
  hand: right
  goal: [545, -230, 1150]
  gap:
    center: [545, -230, 1150]
    size: [30, 200, 50]
    rpy: [0, 0, 0]

stack:
  collision: {plugin: fcl}
  ik: {plugin: gradient}
  planner: {plugin: ompl}

parameters:                 # the paper's values, as configs/studies/engine_bay_pipes.yaml
  theta_min: -90
  theta_max: 90
  theta_step: 5
  n1: 10
  n2: 100
  sigma: 10
  sphere_diameter: 10
  preferred_clearance: 15
  waypoint_spacing: 10
  insertion_steps: 20
  repulsive: {eta: 1.0, d_star: 20}
  seed: 1
  threads: 0
  top_n: 3

output:
  dir: out/tests/panel_slot_50_near_edge
