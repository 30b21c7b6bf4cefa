target_sources(narrowgap_app PRIVATE
  effective_yaml.cpp
  limits_reader.cpp
  node_reader.cpp
  overrides.cpp
  scene_reader.cpp
  source_node.cpp
  study.cpp
  study_loader.cpp
  yaml_input.cpp)
