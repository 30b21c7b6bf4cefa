# After the first experiment of Li et al., "On motion planning for narrow-clearance assemblies
# using virtual manikins" (Volvo XC90, Fig. 7 and 8): the right hand goes, palm up or down, into
# the 18 mm gap between a collar on the lower pipe and a clamp on the upper pipe, in front of the
# radiator/condenser pack. Dimensions and drawing: docs/studies.md.
study: engine_bay_pipes
description: "Right hand into the 18 mm gap between two pipes next to the radiator of an SUV engine bay"

scene: {file: ../scenes/engine_bay_pipes.yaml}

manikin:
  model: default
  stature: 1755
  position: [0, 0]          # in front of the bumper (x = 300), facing the car
  yaw: 0
  posture: standing
  foot_lock: right          # as in the paper: the right foot keeps its place, may turn

task:
  hand: right
  goal: [500, -200, 910]    # p_G: on the pipes' vertical plane, 27 mm past the collar's front (x = 473)
  gap:                      # between collar top (z 901) and clamp bottom (z 919), over the collar's length
    center: [500, -200, 910]
    size: [54, 30, 18]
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
  dir: out/engine_bay_pipes
