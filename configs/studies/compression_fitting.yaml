# After the second experiment of Li et al.: a compression fitting joins two vertical pipes next to a
# vertical flat surface (a panel); a bracket closes the top of the narrow region, its bottom is open.
# The opening between the fitting's nuts and the panel is 19 mm wide; the right hand goes in with
# its palm vertical. The scene is written inline here (the other shipped studies include theirs
# from configs/scenes/). Dimensions and drawing: docs/studies.md.
study: compression_fitting
description: "Right hand into the 19 mm opening between a compression fitting and a panel, under a bracket"

scene:
  obstacles:
    # --- enclosure (car engine bay; world frame as in engine_bay_pipes: x into the car) -------
    - name: front_crossmember        # x 300..380, top at 850 (a higher front than the SUV of engine_bay_pipes):
      shape: box                     # it hides the opening from the standing fingertip
      size: [80, 1700, 470]
      pose: {position: [340, 0, 615]}
    - name: floor_pan                # z 260..270
      shape: box
      size: [700, 1280, 10]
      pose: {position: [720, 0, 265]}
    - name: fender_liner_right       # y -660..-640, top at 950
      shape: box
      size: [650, 20, 690]
      pose: {position: [700, -650, 605]}
    - name: fender_liner_left
      shape: box
      size: [650, 20, 690]
      pose: {position: [700, 650, 605]}
    - name: bulkhead                 # x 1030..1050
      shape: box
      size: [20, 1300, 700]
      pose: {position: [1040, 0, 610]}
    - name: engine_block             # x 780..1000, y -350..350, z 380..820
      shape: box
      size: [220, 700, 440]
      pose: {position: [890, 0, 600]}
    # --- the flat surface: a vertical panel, its right face (y = -170) toward the fitting ------
    - name: panel                    # x 380..740, y -170..-150, z 720..1000
      shape: box
      size: [360, 20, 280]
      pose: {position: [560, -160, 860]}
    # --- 22 mm pipes, vertical on the axis x = 460, y = -205, each turning back to the bulkhead --
    - name: lower_pipe               # z 620..890
      shape: cylinder
      radius: 11
      length: 270
      pose: {position: [460, -205, 755]}
    - name: lower_pipe_elbow
      shape: sphere
      radius: 11
      pose: {position: [460, -205, 620]}
    - name: lower_pipe_leg           # x 460..1030 at z = 620
      shape: cylinder
      radius: 11
      length: 570
      pose: {position: [745, -205, 620], rpy: [0, 90, 0]}
    - name: upper_pipe               # z 925..978
      shape: cylinder
      radius: 11
      length: 53
      pose: {position: [460, -205, 951.5]}
    - name: upper_pipe_elbow
      shape: sphere
      radius: 11
      pose: {position: [460, -205, 975]}
    - name: upper_pipe_leg           # x 460..1030 at z = 975
      shape: cylinder
      radius: 11
      length: 570
      pose: {position: [745, -205, 975], rpy: [0, 90, 0]}
    # --- the compression coupling: nut, body, nut; flats toward the panel -------------------------
    - name: lower_nut                # 32 across flats, z 880..898; flat face at y = -189
      shape: mesh
      file: ../scenes/meshes/compression_nut.stl
      pose: {position: [460, -205, 889]}
    - name: fitting_body             # 27 across flats, z 898..914; flat face at y = -191.5
      shape: mesh
      file: ../scenes/meshes/compression_body.stl
      pose: {position: [460, -205, 906]}
    - name: upper_nut                # z 914..932
      shape: mesh
      file: ../scenes/meshes/compression_nut.stl
      pose: {position: [460, -205, 923]}
    # --- the bracket holding the upper pipe to the panel closes the top of the opening ----------
    - name: bracket_arm              # x 440..480, y -205..-170, z 944.5..949.5
      shape: box
      size: [40, 35, 5]
      pose: {position: [460, -187.5, 947]}
    - name: bracket_clip             # band round the upper pipe, z 941..953
      shape: cylinder
      radius: 15
      length: 12
      pose: {position: [460, -205, 947]}

manikin:
  model: default
  stature: 1755
  position: [0, 0]
  yaw: 0
  posture: standing
  foot_lock: right

task:
  hand: right
  goal: [460, -179.5, 889]  # p_G: beside the lower nut, mid-way between its flat and the panel
  gap:                      # the opening: nut flats (y -189) to panel (y -170), nut bottom (z 880) to bracket (944)
    center: [460, -179.5, 912]
    size: [37, 19, 64]
    rpy: [0, 0, 0]

stack:
  collision: {plugin: fcl}
  ik: {plugin: gradient}
  planner: {plugin: ompl}

parameters:                 # the paper's values (it searched -90..90 here too, Table 1)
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
  dir: out/compression_fitting
