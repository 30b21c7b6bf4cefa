target_sources(narrowgap_framework PRIVATE
  model.cpp
  kinematics.cpp)
