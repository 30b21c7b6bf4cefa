target_sources(narrowgap_app PRIVATE
  checked_backends.cpp
  descriptor_check.cpp
  elf_check.cpp
  plugin_file_name.cpp
  registry.cpp
  search_path.cpp)
