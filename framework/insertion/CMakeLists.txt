# narrowgap::insertion: section 4 of the paper. Given the sphere path, the
# manikin, the scene and one thread's backends, plans the hand's insertion
# (insertion_planner.h) from steps each tested alone (insertion_steps.h,
# pose_evaluator.h, reach.h). src/ holds the planner's private parts: the
# per-angle search (angle_search.h), the trimming (trim_and_improve.h), the
# failure reasons (failure_reasons.h) and what they share (search_common.h).
# Knows nothing of study files, plugins' loading or results on disk.
narrowgap_add_layer(insertion
  SOURCES
    src/angle_sampling.cpp
    src/angle_search.cpp
    src/backends.cpp
    src/failure_reasons.cpp
    src/insertion_planner.cpp
    src/insertion_steps.cpp
    src/path_resampling.cpp
    src/pose_evaluator.cpp
    src/reach.cpp
    src/search_common.cpp
    src/trim_and_improve.cpp
  PUBLIC narrowgap::interfaces
  PRIVATE Threads::Threads)
