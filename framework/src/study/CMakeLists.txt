target_sources(narrowgap_framework PRIVATE
  did_you_mean.cpp
  effective_yaml.cpp
  limits_reader.cpp
  node_reader.cpp
  overrides.cpp
  scene_reader.cpp
  source_node.cpp
  study.cpp
  study_loader.cpp
  yaml_input.cpp)
