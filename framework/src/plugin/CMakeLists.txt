target_sources(narrowgap_framework PRIVATE
  descriptor_check.cpp
  nearest_name.cpp
  registry.cpp
  search_path.cpp)
