target_sources(narrowgap_app PRIVATE
  batch.cpp
  benchmark_log.cpp
  compare.cpp
  interrupt.cpp
  output_folder.cpp
  output_marker.cpp
  output_write.cpp
  progress.cpp
  result_writer.cpp
  stack_runs.cpp
  study_runner.cpp
  study_setup.cpp)
