# Image files (PGM/PPM/PNM, PNG) for grid maps and height maps: one reader, one size limit.
find_package(PNG REQUIRED)        # libpng-dev
ompl_mcoa_layer(ompl_mcoa_images Image.cpp)
target_link_libraries(ompl_mcoa_images PUBLIC ompl_mcoa_optim PRIVATE PNG::PNG)

add_subdirectory(uav)
add_subdirectory(grid)

# makeScenario()/builtinScenarios(): every world by name or file (src/worlds/Scenario.cpp).
ompl_mcoa_layer(ompl_mcoa_scenarios Scenario.cpp)
target_link_libraries(ompl_mcoa_scenarios PUBLIC ompl_mcoa_uav)
target_link_libraries(ompl_mcoa_scenarios PUBLIC ompl_mcoa_grid)
