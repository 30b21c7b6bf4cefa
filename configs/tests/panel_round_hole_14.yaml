# Test set (issue 11): 14 mm round hole in a vertical panel: the sphere fits, the fingers do not.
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
# The hole is a 32-sided polygon circumscribed about the circle (corners at 7.03 mm from the axis),
# in a 94 mm square tile (configs/tests/meshes/round_hole_tile_14.stl); boxes make the rest.
#
# Expected verdict: no_plan, with a reason.
# The 10 mm sphere passes the hole (2 mm clear), so a sphere path exists. The middle fingertip (the
# end effector) is 16.0 mm thick: its 8 mm tip sphere enters a 14 mm hole 4.1 mm, then stops (the
# index is 15.5, the little finger's tip 13.6 but it is 19 mm shorter than the middle finger, and
# the finger row is 45.7 mm broad 10 mm behind the middle tip). p_G is 65 mm past the front face,
# and no route round the 1400 mm panel reaches it. So no plan exists for this manikin; the planner
# must say so and why.
# CAUTION for designers: this is the verdict for this manikin (a 1755 mm man, a 16 mm fingertip),
# not a safety statement: ISO 13857 (Table 4), which covers people from 14 years, asks for at least
# 120 mm behind a 12-20 mm round hole, deeper than p_G here, because smaller fingers do get through.
# task.gap: the hole's outline, 30 to 60 mm behind the back face.
study: panel_round_hole_14
description: "Right hand to a point behind a 14 mm round hole in a guard panel (too small)"

scene:
  obstacles:
    - name: panel_hole_tile  # 14 mm round hole, tile 94 x 94 x 20
      shape: mesh
      file: meshes/round_hole_tile_14.stl
      pose: {position: [490, -230, 1150], rpy: [0, 90, 0]}
    - name: panel_low
      shape: box
      size: [20, 1400, 654]
      pose: {position: [490, -230, 777]}
    - name: panel_high
      shape: box
      size: [20, 1400, 654]
      pose: {position: [490, -230, 1523]}
    - name: panel_side_a
      shape: box
      size: [20, 654, 92]
      pose: {position: [490, -603, 1150]}
    - name: panel_side_b
      shape: box
      size: [20, 654, 92]
      pose: {position: [490, 143, 1150]}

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
    size: [30, 14, 14]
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
  dir: out/tests/panel_round_hole_14
