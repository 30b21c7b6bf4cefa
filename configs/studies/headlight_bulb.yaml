# After Fig. 1 of Li et al. (UD truck headlight bulb replacement): a long reach, not a narrow one.
# The left hand goes down through a service opening in the truck's top deck, behind the left
# headlamp unit, to the bulb socket 150 mm below the deck. Dimensions and drawing: docs/studies.md.
study: headlight_bulb
description: "Left hand down behind a truck headlamp unit to its bulb socket, about 680 mm from the shoulder"

scene: {file: ../scenes/headlight_bulb.yaml}

manikin:
  model: default
  stature: 1755
  position: [0, 0]          # in front of the truck (front face at x = 300), facing it
  yaw: 0
  posture: standing
  foot_lock: left           # the reaching side's foot, as the paper locks the right one for the right hand

task:
  hand: left                # Fig. 1 uses the left hand
  goal: [443, 420, 960]     # p_G: 8 mm behind the socket of the left unit
  gap:                      # the lower part of the 70 mm cavity behind the unit, under the deck opening
    center: [445, 420, 995]
    size: [70, 140, 130]
    rpy: [0, 0, 0]

stack:
  collision: {plugin: fcl}
  ik: {plugin: gradient}
  planner: {plugin: ompl}

parameters:                 # the paper's values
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
  dir: out/headlight_bulb
