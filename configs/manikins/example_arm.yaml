# A small manikin written out in full (format: docs/manikin_format.md): a trunk
# on a post with two 6-DoF arms and flat hands. It shows every part a manikin
# file has; start from it, or export the built-in model with saveManikinFile().
#
# Units: mm, degrees, kg; comfort weights per radian (per mm for the root
# translations). At q = 0 the manikin stands facing +x, its left on +y, the
# soles on the floor (z = 0), arms by the sides with the palms toward the body.
name: example_arm
stature: 1700

links:
  # The six root joints place and turn the whole manikin; they come first.
  - {name: RootX, joint: RootTranslationX, parent: world, type: prismatic, origin: {xyz: [0, 0, 1000]},
     axis: [1, 0, 0], limits: [-5000, 5000], comfort_weight: 0.005}
  - {name: RootY, joint: RootTranslationY, parent: RootX, type: prismatic, axis: [0, 1, 0], limits: [-5000, 5000],
     comfort_weight: 0.005}
  - {name: RootZ, joint: RootTranslationZ, parent: RootY, type: prismatic, axis: [0, 0, 1], limits: [-1000, 1000],
     comfort_weight: 0.005}
  - {name: RootYaw, joint: RootRotationZ, parent: RootZ, type: revolute, axis: [0, 0, 1], limits: [-360, 360],
     comfort_weight: 5}
  - {name: RootPitch, joint: RootRotationY, parent: RootYaw, type: revolute, axis: [0, 1, 0], limits: [-30, 30],
     comfort_weight: 5}
  - name: Trunk
    joint: RootRotationX
    parent: RootPitch
    type: revolute
    axis: [1, 0, 0]
    limits: [-30, 30]
    comfort_weight: 5
    mass: 45
    com: [0, 0, 150]

  # Right arm: shoulder 200 mm to the right, 430 mm above the root.
  - {name: RightShoulder, joint: JointRightShoulderFlexion, parent: Trunk, type: revolute,
     origin: {xyz: [0, -200, 430]}, axis: [0, -1, 0], limits: [-60, 180], neutral: 10}
  - {name: RightShoulderAbduction, joint: JointRightShoulderAbduction, parent: RightShoulder, type: revolute,
     axis: [-1, 0, 0], limits: [-30, 180], neutral: 10}
  - {name: RightUpperArm, joint: JointRightShoulderRotation, parent: RightShoulderAbduction, type: revolute,
     axis: [0, 0, 1], limits: [-90, 70], comfort_weight: 1.5, mass: 2.1, com: [0, 0, -165]}
  - {name: RightForearm, joint: JointRightElbow, parent: RightUpperArm, type: revolute, origin: {xyz: [0, 0, -285]},
     axis: [0, -1, 0], limits: [0, 150], neutral: 20, comfort_weight: 0.5, mass: 1.3, com: [0, 0, -125]}
  # Pronation (-) and supination (+) about the forearm, -90 to 90 as in the paper.
  - {name: RightWristRotation, joint: JointRightWristRotation, parent: RightForearm, type: revolute,
     origin: {xyz: [0, 0, -270]}, axis: [0, 0, -1], limits: [-90, 90]}
  - {name: RightHand, joint: JointRightWristFlexion, parent: RightWristRotation, type: revolute, axis: [1, 0, 0],
     limits: [-70, 80], comfort_weight: 1.5, mass: 0.5, com: [0, 0, -70]}

  # Left arm: the mirror image (axes of abduction, rotation and wrist turned).
  - {name: LeftShoulder, joint: JointLeftShoulderFlexion, parent: Trunk, type: revolute,
     origin: {xyz: [0, 200, 430]}, axis: [0, -1, 0], limits: [-60, 180], neutral: 10}
  - {name: LeftShoulderAbduction, joint: JointLeftShoulderAbduction, parent: LeftShoulder, type: revolute,
     axis: [1, 0, 0], limits: [-30, 180], neutral: 10}
  - {name: LeftUpperArm, joint: JointLeftShoulderRotation, parent: LeftShoulderAbduction, type: revolute,
     axis: [0, 0, -1], limits: [-90, 70], comfort_weight: 1.5, mass: 2.1, com: [0, 0, -165]}
  - {name: LeftForearm, joint: JointLeftElbow, parent: LeftUpperArm, type: revolute, origin: {xyz: [0, 0, -285]},
     axis: [0, -1, 0], limits: [0, 150], neutral: 20, comfort_weight: 0.5, mass: 1.3, com: [0, 0, -125]}
  - {name: LeftWristRotation, joint: JointLeftWristRotation, parent: LeftForearm, type: revolute,
     origin: {xyz: [0, 0, -270]}, axis: [0, 0, 1], limits: [-90, 90]}
  - {name: LeftHand, joint: JointLeftWristFlexion, parent: LeftWristRotation, type: revolute, axis: [-1, 0, 0],
     limits: [-70, 80], comfort_weight: 1.5, mass: 0.5, com: [0, 0, -70]}

frames:
  # Fingertips at the surface of the finger capsules; the middle one is the end effector.
  - {name: RightMiddleTip, link: RightHand, origin: {xyz: [0, 0, -190]}}
  - {name: RightIndexTip, link: RightHand, origin: {xyz: [16, 0, -182]}}
  - {name: RightRingTip, link: RightHand, origin: {xyz: [-16, 0, -184]}}
  - {name: LeftMiddleTip, link: LeftHand, origin: {xyz: [0, 0, -190]}}
  - {name: LeftIndexTip, link: LeftHand, origin: {xyz: [16, 0, -182]}}
  - {name: LeftRingTip, link: LeftHand, origin: {xyz: [-16, 0, -184]}}
  # Soles on the floor, under where the ankles would be.
  - {name: RightSole, link: Trunk, origin: {xyz: [0, -50, -1000]}}
  - {name: LeftSole, link: Trunk, origin: {xyz: [0, 50, -1000]}}

shapes:
  # Capsules by their core segment (from, to) or by a pose and a length along z.
  - {name: trunk, link: Trunk, type: capsule, radius: 140, from: [0, 0, 80], to: [0, 0, 330]}
  - {name: head, link: Trunk, type: sphere, radius: 100, center: [0, 0, 600]}
  - {name: post, link: Trunk, type: capsule, radius: 100, length: 850, origin: {xyz: [0, 0, -525]}}
  - {name: right_upper_arm, link: RightUpperArm, type: capsule, radius: 45, from: [0, 0, 0], to: [0, 0, -285]}
  - {name: right_forearm, link: RightForearm, type: capsule, radius: 35, from: [0, 0, 0], to: [0, 0, -250]}
  - {name: right_palm_radial, link: RightHand, type: capsule, radius: 16, from: [24, 0, -16], to: [24, 0, -100]}
  - {name: right_palm_ulnar, link: RightHand, type: capsule, radius: 16, from: [-24, 0, -16], to: [-24, 0, -100]}
  - {name: right_index, link: RightHand, type: capsule, radius: 8, from: [16, 0, -100], to: [16, 0, -174]}
  - {name: right_middle, link: RightHand, type: capsule, radius: 8, from: [0, 0, -100], to: [0, 0, -182]}
  - {name: right_ring, link: RightHand, type: capsule, radius: 8, from: [-16, 0, -100], to: [-16, 0, -176]}
  - {name: left_upper_arm, link: LeftUpperArm, type: capsule, radius: 45, from: [0, 0, 0], to: [0, 0, -285]}
  - {name: left_forearm, link: LeftForearm, type: capsule, radius: 35, from: [0, 0, 0], to: [0, 0, -250]}
  - {name: left_palm_radial, link: LeftHand, type: capsule, radius: 16, from: [24, 0, -16], to: [24, 0, -100]}
  - {name: left_palm_ulnar, link: LeftHand, type: capsule, radius: 16, from: [-24, 0, -16], to: [-24, 0, -100]}
  - {name: left_index, link: LeftHand, type: capsule, radius: 8, from: [16, 0, -100], to: [16, 0, -174]}
  - {name: left_middle, link: LeftHand, type: capsule, radius: 8, from: [0, 0, -100], to: [0, 0, -182]}
  - {name: left_ring, link: LeftHand, type: capsule, radius: 8, from: [-16, 0, -100], to: [-16, 0, -176]}

# Which shape pairs self-collision tests: `auto` takes every pair on
# non-adjacent links that is more than 10 mm apart standing and in neutral.
self_pairs: auto

hands:
  right:
    end_effector: RightMiddleTip
    index_tip: RightIndexTip
    ring_tip: RightRingTip
    wrist_rotation: JointRightWristRotation
    shoulder_root: RightShoulder
    hand_thickness: 32
    finger_thickness: 16
  left:
    end_effector: LeftMiddleTip
    index_tip: LeftIndexTip
    ring_tip: LeftRingTip
    wrist_rotation: JointLeftWristRotation
    shoulder_root: LeftShoulder
    hand_thickness: 32
    finger_thickness: 16

feet:
  right: {sole: RightSole}
  left: {sole: LeftSole}
