# narrowgap::insertion: section 4 of the paper. Given the sphere path, the
# manikin, the scene and one thread's backends, plans the hand's insertion
# (insertion_planner.h) from steps each tested alone (insertion_steps.h,
# pose_evaluator.h, reach.h). Knows nothing of study files, plugins' loading
# or results on disk.
narrowgap_add_layer(insertion
  SOURCES
    src/backends.cpp
    src/insertion_planner.cpp
    src/insertion_steps.cpp
    src/path_resampling.cpp
    src/pose_evaluator.cpp
    src/reach.cpp
  PUBLIC narrowgap::interfaces
  PRIVATE Threads::Threads)
