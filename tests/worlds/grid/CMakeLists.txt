# Grid world tests.
ompl_mcoa_test(test_grid_validity test_grid_validity.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_map test_grid_map.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_optimum test_grid_optimum.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_scenario test_grid_scenario.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_refiner test_grid_refiner.cpp LIBS ompl_mcoa_grid)
ompl_mcoa_test(test_grid_mcoa test_grid_mcoa.cpp LIBS ompl_mcoa_grid ompl_mcoa_planners)
