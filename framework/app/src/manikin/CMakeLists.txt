target_sources(narrowgap_app PRIVATE
  manikin_file.cpp
  manikin_writer.cpp
  yaml_reader.cpp)
