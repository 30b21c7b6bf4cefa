# Test set (issue 11): 60 mm round hole through the panel.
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
# The hole is a 64-sided polygon circumscribed about the circle (never narrower than 60 mm), in a
# 140 mm square tile (configs/tests/meshes/round_hole_tile_60.stl,
# configs/tests/tools/make_test_meshes.py); boxes make the rest of the plate.
#
# Expected verdict: no_plan, because of the hand model (read this before trusting it).
# With the middle fingertip 65 mm past the front face, the plate's 20 mm thickness would hold the
# fingers 45-65 mm behind the tip, whose row is 67.5-73.5 mm broad (the built-in hand's fingers are
# rigid, straight and together): no round hole under 73.6 mm admits it. What does fit a 60 mm hole
# is the first 21 mm of the middle finger (58.4 mm broad 20 mm behind the tip, 62.4 at 25), so the
# fingertip gets at most about 1 mm past the back face, 44 mm short of p_G; tilting does not help
# (a 20 mm deep hole cut obliquely is longer, not narrower), and no route round the plate reaches
# p_G (scene above). So a correct planner reports no_plan, with a reason that says the hand does
# not fit.
# CAUTION for designers: a real hand cones its fingers and passes a 60 mm round hole, and ISO 13857
# (Table 4) counts round openings of 40-120 mm as admitting the arm up to the shoulder. This no_plan
# is a limit of the rigid hand model, not evidence that the opening keeps hands out.
# task.gap: the hole's outline, 30 to 60 mm past the back face.
study: panel_round_hole_60
description: "Right hand through the panel by a 60 mm round hole"

scene:
  obstacles:
    - name: panel_hole_tile  # 60 mm round hole, tile 140 x 140 x 20
      shape: mesh
      file: meshes/round_hole_tile_60.stl
      pose: {position: [490, -230, 1150], rpy: [0, 90, 0]}
    - name: panel_low
      shape: box
      size: [20, 1400, 631]
      pose: {position: [490, -230, 765.5]}
    - name: panel_high
      shape: box
      size: [20, 1400, 631]
      pose: {position: [490, -230, 1534.5]}
    - name: panel_side_a
      shape: box
      size: [20, 631, 138]
      pose: {position: [490, -614.5, 1150]}
    - name: panel_side_b
      shape: box
      size: [20, 631, 138]
      pose: {position: [490, 154.5, 1150]}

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
    size: [30, 60, 60]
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
  dir: out/tests/panel_round_hole_60
