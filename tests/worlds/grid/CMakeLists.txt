# Grid world tests.
ompl_mcoa_test(test_grid_validity test_grid_validity.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_map test_grid_map.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_optimum test_grid_optimum.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_scenario test_grid_scenario.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_refiner test_grid_refiner.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_mcoa_plan test_grid_mcoa_plan.cpp LIBS ompl_mcoa_grid nlohmann_json::nlohmann_json)
target_compile_definitions(test_grid_mcoa_plan PRIVATE MCOA_PLAN_EXE="$<TARGET_FILE:mcoa_plan>")
add_dependencies(test_grid_mcoa_plan mcoa_plan)
