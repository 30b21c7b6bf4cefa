# Test set (issue 11): 60 mm round hole down through the shelf.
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
# Scene: a horizontal shelf, the top of a machine cabinet, 600 x 800 x 20 mm, top at z = 1000,
# underside at 980, x 320..920, y -630..170; 20 mm skirts on all four sides from the top down to
# z = 150, a 150 mm toe gap under them. The opening is centred at (x, y) = (420, -230), in front of
# and below the right shoulder (0, -227, 1436). Goal p_G 45 mm below the underside (z = 935), 65 mm
# below the top, on the opening's axis; the hand reaches down through the shelf, its wrist then
# about 193 mm above p_G at (420, -230, 1128): about 520 mm from the shoulder (upper arm + forearm
# 555 mm), reachable standing or leaning a little. The cabinet is finite: the 10 mm sphere could go
# under a skirt through the toe gap and up inside, but that detour is wrong whatever the posture:
# every point of the toe gap is at least 785 mm from p_G, more than the whole arm (748 mm, shoulder
# to fingertip).
# The hole is a 64-sided polygon circumscribed about the circle (never narrower than 60 mm), in a
# 140 mm square tile (configs/tests/meshes/round_hole_tile_60.stl,
# configs/tests/tools/make_test_meshes.py); boxes make the rest of the plate.
#
# Expected verdict: no_plan, because of the hand model (read this before trusting it).
# With the middle fingertip 65 mm past the top, the plate's 20 mm thickness would hold the
# fingers 45-65 mm behind the tip, whose row is 67.5-73.5 mm broad (the built-in hand's fingers are
# rigid, straight and together): no round hole under 73.6 mm admits it. What does fit a 60 mm hole
# is the first 21 mm of the middle finger (58.4 mm broad 20 mm behind the tip, 62.4 at 25), so the
# fingertip gets at most about 1 mm past the underside, 44 mm short of p_G; tilting does not help
# (a 20 mm deep hole cut obliquely is longer, not narrower), and no route round the plate reaches
# p_G (scene above). So a correct planner reports no_plan, with a reason that says the hand does
# not fit.
# CAUTION for designers: a real hand cones its fingers and passes a 60 mm round hole, and ISO 13857
# (Table 4) counts round openings of 40-120 mm as admitting the arm up to the shoulder. This no_plan
# is a limit of the rigid hand model, not evidence that the opening keeps hands out.
# task.gap: the hole's outline, 30 to 60 mm past the underside.
study: shelf_round_hole_60
description: "Right hand down through the shelf by a 60 mm round hole"

scene:
  obstacles:
    - name: shelf_hole_tile  # 60 mm round hole, tile 140 x 140 x 20
      shape: mesh
      file: meshes/round_hole_tile_60.stl
      pose: {position: [420, -230, 990]}
    - name: shelf_low
      shape: box
      size: [600, 331, 20]
      pose: {position: [620, -464.5, 990]}
    - name: shelf_high
      shape: box
      size: [600, 331, 20]
      pose: {position: [620, 4.5, 990]}
    - name: shelf_side_a
      shape: box
      size: [31, 138, 20]
      pose: {position: [335.5, -230, 990]}
    - name: shelf_side_b
      shape: box
      size: [431, 138, 20]
      pose: {position: [704.5, -230, 990]}
    - name: cabinet_front  # x 320..340, z 150..980
      shape: box
      size: [20, 800, 830]
      pose: {position: [330, -230, 565]}
    - name: cabinet_back  # x 900..920, z 150..980
      shape: box
      size: [20, 800, 830]
      pose: {position: [910, -230, 565]}
    - name: cabinet_side_right  # y -630..-610, z 150..980
      shape: box
      size: [560, 20, 830]
      pose: {position: [620, -620, 565]}
    - name: cabinet_side_left  # y 150..170, z 150..980
      shape: box
      size: [560, 20, 830]
      pose: {position: [620, 160, 565]}

manikin:
  model: default
  stature: 1755
  position: [0, 0]
  yaw: 0
  posture: standing
  foot_lock: right

task:
  hand: right
  goal: [420, -230, 935]
  gap:
    center: [420, -230, 935]
    size: [60, 60, 30]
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
  dir: out/tests/shelf_round_hole_60
