# Tests of framework/app/src/report: result.glb against an independent glTF
# validator, report.html's content, and the report in a headless browser.
narrowgap_add_test(report_gltf_test
  SOURCES gltf_writer_test.cpp glb_validator.cpp
  LIBRARIES narrowgap::framework nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS unit)

narrowgap_add_test(report_display_scene_test
  SOURCES display_scene_test.cpp
  LIBRARIES narrowgap::framework Eigen3::Eigen
  LABELS unit)

narrowgap_add_test(report_html_test
  SOURCES report_html_test.cpp
  LIBRARIES narrowgap::framework nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS unit)

# report.html and comparison.html in headless Chromium (skipped, exit 77, when
# no Chromium is installed; CI installs it). Screenshots stay in
# <build>/test-out/report-browser.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME report_browser_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
      --narrowgap $<TARGET_FILE:narrowgap> --source ${PROJECT_SOURCE_DIR}
      --out ${PROJECT_BINARY_DIR}/test-out/report-browser)
  set_tests_properties(report_browser_test PROPERTIES SKIP_RETURN_CODE 77 LABELS integration TIMEOUT 900
    ENVIRONMENT "${NARROWGAP_TEST_ENVIRONMENT}")
endif()

narrowgap_add_test(report_output_test
  SOURCES report_output_test.cpp glb_validator.cpp
  LIBRARIES narrowgap::framework nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(report_output_test narrowgap_collision_fcl narrowgap_ik_ceres narrowgap_planner_ompl)
