# One folder per layer; each folder's CMakeLists.txt lists its sources explicitly.
add_subdirectory(optim)
add_subdirectory(planners)
add_subdirectory(worlds)
add_subdirectory(programs)
