# libFuzzer targets (NARROWGAP_FUZZ=ON, clang only; instrumentation in
# fuzz/instrument.cmake). Each calls one public reader of the framework; run
# them with scripts/fuzz TARGET SECONDS. docs/reliability.md says what they
# cover and what a campaign found.
function(narrowgap_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE narrowgap::framework)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  narrowgap_project_target(${name})
  set_property(GLOBAL APPEND PROPERTY NARROWGAP_FUZZ_TARGETS ${name})
endfunction()

narrowgap_add_fuzzer(fuzz_study SOURCES study_fuzzer.cpp
  DEFINITIONS NARROWGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
narrowgap_add_fuzzer(fuzz_manikin SOURCES manikin_fuzzer.cpp)
foreach(format stl obj ply)
  narrowgap_add_fuzzer(fuzz_mesh_${format} SOURCES mesh_fuzzer.cpp
    DEFINITIONS NARROWGAP_FUZZ_MESH_EXTENSION=".${format}")
endforeach()

get_property(fuzz_targets GLOBAL PROPERTY NARROWGAP_FUZZ_TARGETS)
add_custom_target(narrowgap_fuzzers)
add_dependencies(narrowgap_fuzzers ${fuzz_targets})
