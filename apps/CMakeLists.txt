# Layer 4: command-line programs.

# mcoa_plan: the main command (docs/uav.md). Generic over Scenario; plot scripts are run from
# the source tree.
add_executable(mcoa_plan mcoa_plan.cpp)
target_link_libraries(mcoa_plan PRIVATE ompl_mcoa_scenarios ompl_mcoa_planners Boost::program_options
                      nlohmann_json::nlohmann_json ompl_mcoa_warnings)
target_compile_definitions(mcoa_plan PRIVATE OMPL_MCOA_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plot")
install(TARGETS mcoa_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
