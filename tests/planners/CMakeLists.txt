# Tests of layer planners.
ompl_mcoa_test(test_planners_waypoint_problem test_waypoint_problem.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_planner test_planner.cpp LIBS ompl_mcoa_planners)
