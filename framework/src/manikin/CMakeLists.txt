target_sources(narrowgap_framework PRIVATE
  model.cpp
  kinematics.cpp
  body_setup.cpp
  default_manikin.cpp
  standing.cpp
  yaml_reader.cpp
  manikin_file.cpp
  manikin_writer.cpp)
