target_sources(narrowgap_framework PRIVATE
  checked_backends.cpp
  descriptor_check.cpp
  elf_check.cpp
  nearest_name.cpp
  plugin_file_name.cpp
  registry.cpp
  search_path.cpp)
