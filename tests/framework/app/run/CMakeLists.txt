# Tests of framework/app/src/run: a study's run, the result folder, stops.

# End-to-end runs of the shipped studies on the real plugins (reduced
# parameters), checked independently of the planner's own bookkeeping.
narrowgap_add_test(run_study_test
  SOURCES study_run_test.cpp
  LIBRARIES narrowgap::framework nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(run_study_test narrowgap_collision_fcl narrowgap_collision_ode narrowgap_ik_ceres narrowgap_ik_gradient
                 narrowgap_planner_ompl)

narrowgap_add_test(run_benchmark_log_test
  SOURCES benchmark_log_test.cpp
  LIBRARIES narrowgap::framework
  LABELS unit)
target_include_directories(run_benchmark_log_test PRIVATE ${PROJECT_SOURCE_DIR}/framework/app/src/run)

# Output folders (never remove what narrowgap did not write) and stops by
# SIGINT/SIGTERM asked for in the middle of a run or a compare.
narrowgap_add_test(run_output_folder_test
  SOURCES output_folder_test.cpp
  LIBRARIES narrowgap::framework nlohmann_json::nlohmann_json
  LABELS unit)
target_compile_definitions(run_output_folder_test PRIVATE NARROWGAP_TEST_VERSION="${PROJECT_VERSION}")
add_dependencies(run_output_folder_test narrowgap_collision_fcl narrowgap_ik_gradient narrowgap_planner_ompl)
