# Engine bay of a large SUV, after the first experiment of Li et al. (Volvo XC90, Fig. 7 and 8):
# two horizontal pipes in front of the radiator/condenser pack, 32 mm apart surface to surface;
# a collar on the lower pipe and a clamp on the upper one leave an 18 mm gap between them.
# Hood open (hinged at the bulkhead, raised 60 degrees): the bay is reached from above and the front.
#
# World frame (mm): x along the car from its front (the bumper face at x = 300) toward the bulkhead,
# y to the car's left, z up, floor at z = 0. The manikin stands at the origin facing +x.
# Drawing and dimensions: docs/studies.md. Included by configs/studies/engine_bay_pipes.yaml.
obstacles:
  # --- enclosure ---------------------------------------------------------------------------
  - name: front_crossmember          # bumper beam and fascia, x 300..380, top at 800
    shape: box
    size: [80, 1700, 420]
    pose: {position: [340, 0, 590]}
  - name: floor_pan                  # engine undertray, z 260..270
    shape: box
    size: [980, 1280, 10]
    pose: {position: [860, 0, 265]}
  - name: fender_liner_right         # inner wing, y -660..-640, top at 950
    shape: box
    size: [950, 20, 690]
    pose: {position: [850, -650, 605]}
  - name: fender_liner_left
    shape: box
    size: [950, 20, 690]
    pose: {position: [850, 650, 605]}
  - name: bulkhead                   # firewall, x 1330..1350, top (cowl) at 960
    shape: box
    size: [20, 1300, 700]
    pose: {position: [1340, 0, 610]}
  - name: hood                       # open: hinge at (1330, 0, 960), front edge at (780, 0, 1913)
    shape: box
    size: [1100, 1500, 10]
    pose: {position: [1055, 0, 1436.3], rpy: [0, 60, 0]}
  - name: headlamp_right             # x 385..560, y -640..-460, z 720..880
    shape: box
    size: [175, 180, 160]
    pose: {position: [472.5, -550, 800]}
  - name: headlamp_left
    shape: box
    size: [175, 180, 160]
    pose: {position: [472.5, 550, 800]}
  - name: upper_tie_bar              # bonnet lock carrier of the front-end module, x 392..462, z 840..880:
    shape: box                       # hides the gap from below, so that it is seen only from about its height
    size: [70, 760, 40]
    pose: {position: [427, 0, 860]}
  # --- cooling pack and engine ---------------------------------------------------------------
  - name: radiator_condenser         # mesh with fins: x 550..615, y -370..370, z 420..860
    shape: mesh
    file: meshes/radiator_condenser.stl
    pose: {position: [582.5, 0, 640]}
  - name: upper_radiator_support     # x 550..630, z 860..890
    shape: box
    size: [80, 760, 30]
    pose: {position: [590, 0, 875]}
  - name: engine_block               # x 750..1200, y -350..350, z 380..820
    shape: box
    size: [450, 700, 440]
    pose: {position: [975, 0, 600]}
  # --- lower pipe: 40 mm coolant hose across the bay at z = 874, turning back to the engine -------
  - name: lower_pipe
    shape: cylinder
    radius: 20
    length: 840
    pose: {position: [500, 0, 874], rpy: [90, 0, 0]}
  - name: lower_pipe_elbow_right
    shape: sphere
    radius: 20
    pose: {position: [500, -420, 874]}
  - name: lower_pipe_elbow_left
    shape: sphere
    radius: 20
    pose: {position: [500, 420, 874]}
  - name: lower_pipe_leg_right       # x 500..900
    shape: cylinder
    radius: 20
    length: 400
    pose: {position: [700, -420, 874], rpy: [0, 90, 0]}
  - name: lower_pipe_leg_left
    shape: cylinder
    radius: 20
    length: 400
    pose: {position: [700, 420, 874], rpy: [0, 90, 0]}
  - name: lower_pipe_collar          # ring, 7 mm thick, 30 long: top at z = 901
    shape: cylinder
    radius: 27
    length: 30
    pose: {position: [500, -200, 874], rpy: [90, 0, 0]}
  # --- upper pipe: 32 mm A/C line at z = 942 (surfaces 32 mm apart) ----------------------------
  - name: upper_pipe
    shape: cylinder
    radius: 16
    length: 840
    pose: {position: [500, 0, 942], rpy: [90, 0, 0]}
  - name: upper_pipe_elbow_right
    shape: sphere
    radius: 16
    pose: {position: [500, -420, 942]}
  - name: upper_pipe_elbow_left
    shape: sphere
    radius: 16
    pose: {position: [500, 420, 942]}
  - name: upper_pipe_leg_right
    shape: cylinder
    radius: 16
    length: 400
    pose: {position: [700, -420, 942], rpy: [0, 90, 0]}
  - name: upper_pipe_leg_left
    shape: cylinder
    radius: 16
    length: 400
    pose: {position: [700, 420, 942], rpy: [0, 90, 0]}
  - name: upper_pipe_clamp_band      # fastener band, 7 mm thick, 24 wide: bottom at z = 919
    shape: cylinder
    radius: 23
    length: 24
    pose: {position: [500, -200, 942], rpy: [90, 0, 0]}
  - name: upper_pipe_clamp_screw     # screw housing on top of the band, z 964..978
    shape: box
    size: [20, 24, 14]
    pose: {position: [500, -200, 971]}
