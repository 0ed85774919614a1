add_subdirectory(uav)
add_subdirectory(grid)

# makeScenario()/builtinScenarios(): every world by name or file (src/worlds/Scenario.cpp).
ompl_mcoa_layer(ompl_mcoa_scenarios Scenario.cpp)
target_link_libraries(ompl_mcoa_scenarios PUBLIC ompl_mcoa_uav)
target_link_libraries(ompl_mcoa_scenarios PUBLIC ompl_mcoa_grid)
