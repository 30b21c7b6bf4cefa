# Front of a cab-over truck, after Fig. 1 of Li et al. (UD truck headlight bulb replacement):
# the bulb socket sits at the back of the left headlamp unit, in a 70 mm deep cavity under the
# top deck; the hand goes down through a 70 x 140 mm service opening in the deck, behind the unit.
# Not narrow but long: the fingertip ends about 680 mm from the left shoulder, 150 mm below the deck.
#
# World frame (mm): x from the truck's front face (x = 300) toward the cab, y to the truck's left,
# z up, floor at z = 0. The manikin stands at the origin facing +x.
# Drawing and dimensions: docs/studies.md. Included by configs/studies/headlight_bulb.yaml.
obstacles:
  - name: front_bumper               # x 300..440, z 380..820
    shape: box
    size: [140, 2500, 440]
    pose: {position: [370, 0, 600]}
  - name: front_panel                # mesh: grille, lamp surrounds, front strip of the deck; x 300..410, z 820..1120
    shape: mesh
    file: meshes/truck_front_panel.stl
    pose: {position: [300, 0, 820]}
  - name: headlamp_left              # mesh: unit in its window, lens at x 305, rear face at x 410
    shape: mesh
    file: meshes/headlamp_housing.stl
    pose: {position: [410, 420, 960]}
  - name: headlamp_right
    shape: mesh
    file: meshes/headlamp_housing.stl
    pose: {position: [410, -420, 960]}
  - name: bulb_socket_left           # bayonet socket on the back of the unit, x 410..435
    shape: cylinder
    radius: 18
    length: 25
    pose: {position: [422.5, 420, 960], rpy: [0, 90, 0]}
  - name: bulb_socket_right
    shape: cylinder
    radius: 18
    length: 25
    pose: {position: [422.5, -420, 960], rpy: [0, 90, 0]}
  - name: cavity_rear_wall_left      # inner panel behind the cavity, x 480..495
    shape: box
    size: [15, 320, 290]
    pose: {position: [487.5, 420, 965]}
  - name: cavity_rear_wall_right
    shape: box
    size: [15, 320, 290]
    pose: {position: [487.5, -420, 965]}
  # Top deck, z 1110..1120, x 410..1000, with the service opening x 410..480, y 350..490.
  - name: deck_rear                  # x 480..1000
    shape: box
    size: [520, 2500, 10]
    pose: {position: [740, 0, 1115]}
  - name: deck_beside_opening_left   # y 490..1250
    shape: box
    size: [70, 760, 10]
    pose: {position: [445, 870, 1115]}
  - name: deck_beside_opening_right  # y -1250..350
    shape: box
    size: [70, 1600, 10]
    pose: {position: [445, -450, 1115]}
  - name: bay_floor                  # x 440..1000, z 370..380
    shape: box
    size: [560, 2500, 10]
    pose: {position: [720, 0, 375]}
  - name: side_skin_left             # closes the space under the deck at the sides
    shape: box
    size: [720, 20, 750]
    pose: {position: [660, 1260, 745]}
  - name: side_skin_right
    shape: box
    size: [720, 20, 750]
    pose: {position: [660, -1260, 745]}
  - name: cab_front                  # firewall and windscreen, x 1000..1020, up to 2400
    shape: box
    size: [20, 2500, 2030]
    pose: {position: [1010, 0, 1385]}
