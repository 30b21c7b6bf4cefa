target_sources(narrowgap_framework PRIVATE
  study_runner.cpp)
