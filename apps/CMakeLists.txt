# Layer 4: command-line programs.

# mcoa_plan: the main command (docs/uav.md). Generic over Scenario; parse, build, solve and
# report through the programs library (src/programs).
add_executable(mcoa_plan mcoa_plan.cpp)
target_link_libraries(mcoa_plan PRIVATE ompl_mcoa_programs Boost::program_options ompl_mcoa_warnings)
install(TARGETS mcoa_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
