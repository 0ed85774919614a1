add_subdirectory(uav)
add_subdirectory(grid)
# Bad input files of every world format (docs/bad-input.md).
find_package(PNG REQUIRED)  # the size-limit test writes a large PNG
ompl_mcoa_test(test_worlds_bad_input test_bad_input.cpp LIBS ompl_mcoa_grid ompl_mcoa_uav ompl_mcoa_programs PNG::PNG)
# The size limits in docs/uav.md, docs/grid.md and docs/bad-input.md against their constants.
ompl_mcoa_test(test_worlds_docs_limits test_docs_limits.cpp LIBS ompl_mcoa_grid ompl_mcoa_uav ompl_mcoa_planners)
target_compile_definitions(test_worlds_docs_limits PRIVATE OMPL_MCOA_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# Whole-path objectives in the worlds (docs/objectives.md).
ompl_mcoa_test(test_worlds_path_objectives test_path_objective_worlds.cpp LIBS ompl_mcoa_scenarios)
