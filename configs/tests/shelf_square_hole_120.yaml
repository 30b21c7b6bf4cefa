# Test set (issue 11): 120 mm square hole down through the shelf.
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
# The square hole is the space between four boxes.
#
# Expected verdict: success.
# With the middle fingertip 65 mm past the top, the plate holds the fingers 45-65 mm behind
# the tip, 73.5 mm broad and 20.1 thick: square to the 120 mm hole that is 23 mm clear each side
# across, 50 mm the other way. If the tip goes to the gap box's deepest (80 mm past the top) the
# thumb and the palm's front enter, 96.3 x 26 mm; the palm itself is 88 x 32.9 (99 mm broad with the
# thumb), the wrist 48 mm: all fit at any wrist angle.
# task.gap: the hole's outline, 30 to 60 mm past the underside.
study: shelf_square_hole_120
description: "Right hand down through the shelf by a 120 mm square hole"

scene:
  obstacles:
    - name: shelf_low
      shape: box
      size: [600, 340, 20]
      pose: {position: [620, -460, 990]}
    - name: shelf_high
      shape: box
      size: [600, 340, 20]
      pose: {position: [620, 0, 990]}
    - name: shelf_side_a
      shape: box
      size: [40, 120, 20]
      pose: {position: [340, -230, 990]}
    - name: shelf_side_b
      shape: box
      size: [440, 120, 20]
      pose: {position: [700, -230, 990]}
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
    size: [120, 120, 30]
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
  dir: out/tests/shelf_square_hole_120
