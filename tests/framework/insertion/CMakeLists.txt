# Tests of framework/insertion: the paper's algorithm, step by step.
narrowgap_add_test(insertion_path_resampling_test
  SOURCES path_resampling_test.cpp
  LIBRARIES narrowgap::framework
  LABELS unit)

# The insertion planner's steps on hand-made worlds (fcl for the distances).
narrowgap_add_test(insertion_steps_test
  SOURCES insertion_steps_test.cpp
  LIBRARIES narrowgap::framework
  LABELS unit)
add_dependencies(insertion_steps_test narrowgap_collision_fcl)

# The planner's stance check (internal: its header is in framework/insertion/src).
narrowgap_add_test(insertion_stance_check_test
  SOURCES stance_check_test.cpp
  LIBRARIES narrowgap::framework
  LABELS unit)
target_include_directories(insertion_stance_check_test PRIVATE ${PROJECT_SOURCE_DIR}/framework/insertion/src)
