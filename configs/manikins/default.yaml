# The built-in anthropometric manikin as a manikin file (docs/manikin_format.md).
# `model: default` in a study gives the same model; a file like this one lets
# a study change it: another stature, other joint limits, neutral values or
# comfort weights. The model itself is built in
# framework/model/src/manikin/default_manikin.cpp from ANSUR II, Garrett 1970,
# de Leva 1996, Drillis and Contini 1966 and the AAOS ranges of motion.
#
# 46 joints: the root (RootTranslationX/Y/Z in mm, RootRotationZ/Y/X), the
# spine (JointLumbar*, JointThoracic* Flexion/LateralFlexion/Rotation), neck
# and head, and per side: clavicle (Elevation, Protraction), shoulder
# (Flexion, Abduction, Rotation), JointRightElbow, JointRightWristRotation
# (-90 to 90, the paper's pronation/supination), wrist (Flexion, Deviation),
# hip (Flexion, Abduction, Rotation), knee, ankle (Flexion, Inversion).
# Frames: RightMiddleTip (end effector), RightIndexTip, RightRingTip, the Left
# ones, RightSole and LeftSole.
name: default
base: default
stature: 1755          # mm, 1400 to 2100; lengths scale with it, mass with its cube
joints:                # overrides, in degrees (mm for root translations)
  JointRightWristRotation: {limits: [-90, 90], neutral: 0}
  JointLeftWristRotation: {limits: [-90, 90], neutral: 0}
