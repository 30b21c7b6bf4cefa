# The environment of every test: the fcl backend's cache of mesh trees in the
# build tree, never the user's ~/.cache/narrowgap.
set(NARROWGAP_TEST_ENVIRONMENT "NARROWGAP_CACHE=${PROJECT_BINARY_DIR}/test-cache")

# narrowgap_add_test(<name> SOURCES <src>... [LIBRARIES <lib>...] [LABELS <label>...])
# A GoogleTest executable registered with CTest, test by test.
function(narrowgap_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  narrowgap_project_target(${name})
  target_compile_definitions(${name} PRIVATE
    NARROWGAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NARROWGAP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${NARROWGAP_TEST_ENVIRONMENT}")
endfunction()
