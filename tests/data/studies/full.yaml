# Every key of the study format, none left at its default.
study: full_study
description: "every key written"

scene:
  floor: false
  obstacles:
    - name: lower_pipe
      shape: cylinder
      radius: 20
      length: 600
      pose:
        position: [600, 0, 950]
        rpy: [0, 90, 0]
    - name: upper_pipe
      shape: capsule
      radius: 15
      length: 500
      pose: {position: [600, 0, 1003], rpy: [0, 90, 10]}
    - name: bracket
      shape: box
      size: [40, 200, 10]
      pose: {position: [700, 0, 1100]}
    - name: knob
      shape: sphere
      radius: 25
      pose: {position: [500, 200, 900]}
    - name: bay
      shape: mesh
      file: ../meshes/cube_ascii.stl    # relative to this file
      scale: 2
      pose: {position: [800, -300, 500], rpy: [10, 20, 30]}
    - name: bay_copy
      shape: mesh
      file: ../meshes/cube_ascii.stl
      scale: 2
      pose: {position: [800, 300, 500]}

manikin:
  model: default
  stature: 1650
  position: [100, -50]
  yaw: 15
  posture: standing
  joints: {JointRightElbow: 30, JointLeftShoulderFlexion: -10}
  foot_lock: both
  balance_margin: 35
  slide_radius: 120

task:
  hand: left
  goal: [640, 0, 976]
  start: [420, -150, 1000]
  gap:
    center: [640, 0, 976]
    size: [60, 200, 18]
    rpy: [0, 0, 5]

stack:
  collision: {plugin: ode, options: {margin: 0.5}}
  ik: gradient
  planner:
    plugin: ompl
    options: {algorithm: RRTConnect, time_limit: 1.5, simplify: true}

parameters:
  theta_min: -60
  theta_max: 45
  theta_step: 7.5
  n1: 5
  n2: 50
  sigma: 4
  sphere_diameter: 8
  preferred_clearance: 12
  waypoint_spacing: 6
  insertion_steps: 15
  repulsive: {eta: 0.5, d_star: 25}
  seed: 42
  threads: 1
  top_n: 2

output:
  dir: out/full_study
  scene_triangles: 50000
  full_resolution_radius: 80
