target_sources(narrowgap_framework PRIVATE
  model.cpp
  kinematics.cpp
  body_setup.cpp
  default_manikin.cpp
  standing.cpp)
