# The report's own HTML, CSS and JavaScript, and three.js with its orbit
# controls from Debian's libjs-three, are compiled into the library so that a
# report is one self-contained file that opens from disk with no network.
find_file(NARROWGAP_THREE_JS three.min.js
  PATHS /usr/share/javascript/three /usr/share/javascript/three/build NO_DEFAULT_PATH
  DOC "three.js (r111, Debian's libjs-three) inlined into report.html")
find_file(NARROWGAP_THREE_ORBIT_CONTROLS OrbitControls.js
  PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
  DOC "three.js OrbitControls (Debian's libjs-three) inlined into report.html")
if(NOT NARROWGAP_THREE_JS OR NOT NARROWGAP_THREE_ORBIT_CONTROLS)
  message(FATAL_ERROR "three.js not found: install Debian's libjs-three (scripts/packages.txt), "
                      "or set NARROWGAP_THREE_JS and NARROWGAP_THREE_ORBIT_CONTROLS to three.min.js and OrbitControls.js")
endif()

set(assets_dir ${CMAKE_CURRENT_SOURCE_DIR}/assets)
set(report_assets
  kReportHtml=${assets_dir}/report.html
  kComparisonHtml=${assets_dir}/comparison.html
  kBatchHtml=${assets_dir}/batch.html
  kReportCss=${assets_dir}/report.css
  kChartsJs=${assets_dir}/charts.js
  kViewerJs=${assets_dir}/viewer.js
  kReportJs=${assets_dir}/report.js
  kComparisonJs=${assets_dir}/comparison.js
  kBatchJs=${assets_dir}/batch.js
  kThreeJs=${NARROWGAP_THREE_JS}
  kOrbitControlsJs=${NARROWGAP_THREE_ORBIT_CONTROLS})
set(asset_files)
foreach(pair IN LISTS report_assets)
  string(REGEX REPLACE "^[^=]*=" "" file "${pair}")
  list(APPEND asset_files ${file})
endforeach()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${generated}" "-DASSETS=${report_assets}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${asset_files} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the report's assets"
  VERBATIM)

# The generated source gets its rule from a target of this folder; its objects
# go into the framework library (no link-time target, so nothing to export).
add_library(narrowgap_report_assets OBJECT ${generated})
set_target_properties(narrowgap_report_assets PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_sources(narrowgap_app PRIVATE
  display_scene.cpp
  gltf_writer.cpp
  html_report.cpp
  tessellation.cpp
  viewer_data.cpp
  $<TARGET_OBJECTS:narrowgap_report_assets>)
