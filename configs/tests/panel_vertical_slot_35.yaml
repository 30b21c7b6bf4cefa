# Test set (issue 11): vertical slot 35 x 200 mm (width x height) in a vertical panel.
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
# Scene: a machine-guard panel, 1400 x 1400 x 20 mm, vertical, its front face at x = 480 and back
# face at x = 500, centred on the opening at (y, z) = (-230, 1150) (panel y -930..470, z 450..1850),
# in front of the right shoulder (0, -227, 1436) of the default manikin standing at the origin,
# facing +x. Goal p_G 45 mm behind the back face (x = 545), 65 mm past the front face,
# centred on the opening; the shoulder-to-goal distance is about 615 mm (arm 748 mm), reachable
# standing. The panel is finite: the 10 mm sphere could go round any edge, but that detour is wrong
# whatever the posture: an arm reaching round an edge crosses the panel's plane outside its outline,
# at least 700 mm from p_G, and the chain shoulder-to-fingertip is 748 mm long, so the shoulder
# itself would have to be within 48 mm of that edge, in the panel's plane; no lean or crouch does
# it.
#
# Expected verdict: success.
# Which part of the hand must pass: with the middle fingertip 65 mm past the front face, the panel's
# 20 mm thickness holds the fingers from 45 to 65 mm behind the tip: 20.0-20.1 mm thick, 67.5-73.5
# mm broad. Laid with the slot (palm vertical, as the hanging hand
# holds it: theta near 0), the fingers' thickness meets the slot's 35 mm:
# 7.4 mm each side; their breadth lies along its 200 mm length. The gap box lets the tip go to
# 60 mm behind the back face (80 past the front): the thumb and the palm's front then enter too, at
# most 32.9 mm thick and 99 mm broad, which still fit (1 mm each side at the palm).
# The fingers may tilt in the slot: a 20.1 mm row crossing a 20 mm thick 35 mm slot at angle a needs
# 20.1 / cos a + 20 tan a <= 35, so a up to about 30 degrees.
# task.gap: the slot's outline, 30 to 60 mm behind the back face.
study: panel_vertical_slot_35
description: "Right hand through a 35 mm vertical slot in a 1400 x 1400 mm guard panel"

scene:
  obstacles:
    - name: panel_low
      shape: box
      size: [20, 1400, 600]
      pose: {position: [490, -230, 750]}
    - name: panel_high
      shape: box
      size: [20, 1400, 600]
      pose: {position: [490, -230, 1550]}
    - name: panel_side_a
      shape: box
      size: [20, 682.5, 200]
      pose: {position: [490, -588.75, 1150]}
    - name: panel_side_b
      shape: box
      size: [20, 682.5, 200]
      pose: {position: [490, 128.75, 1150]}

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
    size: [30, 35, 200]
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
  dir: out/tests/panel_vertical_slot_35
