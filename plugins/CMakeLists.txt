# One folder per backend, each a run-time loaded plugin library.
add_subdirectory(collision_fcl)
add_subdirectory(ik_ceres)
add_subdirectory(planner_ompl)
add_subdirectory(collision_ode)
add_subdirectory(ik_gradient)
