# Tests of framework/app/src/study (and src/messages).
narrowgap_add_test(study_load_test SOURCES load_test.cpp LIBRARIES narrowgap::framework LABELS study)
narrowgap_add_test(study_errors_test SOURCES errors_test.cpp file_errors_test.cpp
  LIBRARIES narrowgap::framework LABELS study)
narrowgap_add_test(study_overrides_test SOURCES overrides_test.cpp LIBRARIES narrowgap::framework LABELS study)
narrowgap_add_test(study_effective_test SOURCES effective_test.cpp LIBRARIES narrowgap::framework LABELS study)
narrowgap_add_test(study_limits_test SOURCES limits_test.cpp LIBRARIES narrowgap::framework LABELS study)
narrowgap_add_test(did_you_mean_test SOURCES did_you_mean_test.cpp LIBRARIES narrowgap::framework LABELS study)
target_include_directories(did_you_mean_test PRIVATE "${PROJECT_SOURCE_DIR}/framework/app/src/messages")
