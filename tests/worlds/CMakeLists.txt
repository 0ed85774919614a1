add_subdirectory(uav)
add_subdirectory(grid)
