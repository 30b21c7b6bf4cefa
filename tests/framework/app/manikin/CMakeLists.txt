# Tests of framework/app/src/manikin: manikin files read and written.
narrowgap_add_test(manikin_file_test
  SOURCES manikin_file_test.cpp
  LIBRARIES narrowgap::framework
  LABELS framework manikin)
target_include_directories(manikin_file_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/framework/model/manikin")
