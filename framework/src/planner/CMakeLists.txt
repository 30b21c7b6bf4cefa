target_sources(narrowgap_framework PRIVATE
  benchmark_log.cpp
  compare.cpp
  insertion_planner.cpp
  interrupt.cpp
  path_resampling.cpp
  insertion_steps.cpp
  output_folder.cpp
  progress.cpp
  reach.cpp
  pose_evaluator.cpp
  result_writer.cpp
  study_runner.cpp
  study_setup.cpp)
